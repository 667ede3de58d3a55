# The antsmc_ndo gains the shipped agents were trained on: the first tuning (100 TPE trials, ranges of one
# decade each way), shipped as baselines/tuned/antsmc_ndo.yaml until the retuning; an agent's base keeps them.
# antsmc_ndo tuned by pipe-robot tune on randomized, seeds 30000..30019: trial 76 of 100, objective 1.002 (normalized RMSE 0.5617 + 0.1 x chattering 4.405)
adaptive:
  eta: 679.1199872318786
ndo:
  gain: 53.21321804674965
observer:
  eps: 0.01647791786011373
sliding:
  gamma: 0.4472452473594355
  k1:
  - 28.49471898862124
  - 3.157494904866953
  k2:
  - 1.8549298053009553
  - 2.8180743041704153
  mu: 0.008416492661938968
  phi:
  - 0.07591359220437244
  - 0.18946717341631844
  reaching:
  - 6.0162013616702055
  - 21.141798973575124

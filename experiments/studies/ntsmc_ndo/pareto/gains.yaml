# ntsmc_ndo tuned by pipe-robot tune on randomized, seeds 30000..30019: trial 0 of 100, objective 1.234 (normalized RMSE 0.416 + 0.1 x chattering 8.178)
ndo:
  gain: 40.0
observer:
  eps: 0.01
sliding:
  gamma: 0.6
  k1:
  - 8.0
  - 10.0
  k2:
  - 2.0
  - 2.0
  mu: 0.001
  phi:
  - 0.05
  - 0.1
  reaching:
  - 10.0
  - 15.0
  switching:
  - 3.0
  - 25.0

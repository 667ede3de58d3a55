# ctc tuned by pipe-robot tune on randomized, seeds 30000..30019: trial 352 of 1500, objective 1.31 (normalized RMSE 0.6913 + 0.1 x chattering 6.191)
ctc:
  kd:
  - 43.51352416789501
  - 53.92722312660087
  kp:
  - 4700.673196363833
  - 6182.532502177669
observer:
  eps: 0.008260594936667373

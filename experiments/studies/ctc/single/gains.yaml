# ctc tuned by pipe-robot tune on randomized, seeds 30000..30019: trial 860 of 900, objective 1.314 (normalized RMSE 0.7263 + 0.1 x chattering 5.875)
ctc:
  kd:
  - 35.44710085969884
  - 49.28205511064861
  kp:
  - 3749.752743257485
  - 5387.966171017085
observer:
  eps: 0.007493537154510981

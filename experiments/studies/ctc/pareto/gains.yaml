# ctc tuned by pipe-robot tune on randomized, seeds 30000..30019: trial 93 of 100, objective 2.51 (normalized RMSE 2.217 + 0.1 x chattering 2.923)
ctc:
  kd:
  - 104.86684897985093
  - 125.39640053226782
  kp:
  - 2202.9374490624837
  - 5323.37376914308
observer:
  eps: 0.015338146759063259

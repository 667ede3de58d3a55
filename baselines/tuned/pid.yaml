# pid tuned by pipe-robot tune on randomized, seeds 30000..30019: trial 1814 of 2500, objective 0.9542 (normalized RMSE 0.5134 + 0.1 x chattering 4.408)
observer:
  eps: 0.012148581867549925
pid:
  kd:
  - 1128.057660466332
  - 5.428311588402309
  ki:
  - 798489.8687567201
  - 7846.278383775003
  kp:
  - 54572.49070814947
  - 370.07750068304676

# pid tuned by pipe-robot tune on randomized, seeds 30000..30019: trial 449 of 1500, objective 0.9582 (normalized RMSE 0.5731 + 0.1 x chattering 3.851)
observer:
  eps: 0.013488734604637712
pid:
  kd:
  - 1057.1514063019245
  - 4.5017846696065735
  ki:
  - 1001701.5827020571
  - 5511.709873400501
  kp:
  - 54966.64952995676
  - 309.82075840501926

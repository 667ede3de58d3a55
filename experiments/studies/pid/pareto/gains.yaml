# pid tuned by pipe-robot tune on randomized, seeds 30000..30019: trial 95 of 100, objective 6.702 (normalized RMSE 4.543 + 0.1 x chattering 21.59)
observer:
  eps: 0.006587614119265903
pid:
  kd:
  - 6584.920790072783
  - 9.94081880554737
  ki:
  - 147565.20966684227
  - 2143.385946173389
  kp:
  - 4.920379272629885
  - 134.93467848813512

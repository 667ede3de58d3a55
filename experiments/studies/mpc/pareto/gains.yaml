# mpc tuned by pipe-robot tune on randomized, seeds 30000..30019: trial 68 of 100, objective 3.569 (normalized RMSE 3.315 + 0.1 x chattering 2.547)
mpc:
  horizon: 0.2684776140704495
  position:
  - 7.246771679827336
  - 3.587804692860274
  torque:
  - 0.004899538845583573
  - 0.010004678184921519
  velocity:
  - 0.01394339058962646
  - 0.002938868118248021
observer:
  eps: 0.01098647213861173

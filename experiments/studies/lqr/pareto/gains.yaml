# lqr tuned by pipe-robot tune on randomized, seeds 30000..30019: trial 0 of 100, objective 7.529 (normalized RMSE 7.387 + 0.1 x chattering 1.412)
lqr:
  q_int:
  - 25600.00000000001
  - 90000.0
  q_pos:
  - 7056.000000000001
  - 23800.0
  q_vel:
  - 168.0
  - 329.00000000000006
observer:
  eps: 0.01

# lqr tuned by pipe-robot tune on randomized, seeds 30000..30019: trial 828 of 2500, objective 0.9787 (normalized RMSE 0.5382 + 0.1 x chattering 4.405)
lqr:
  q_int:
  - 3605363049.1564636
  - 13503402260.428247
  q_pos:
  - 3125682.12027146
  - 15082103.500891218
  q_vel:
  - 1325.3600059352866
  - 3805.520670420802
observer:
  eps: 0.01286257172573316

# mpc tuned by pipe-robot tune on randomized, seeds 30000..30019: trial 1497 of 1500, objective 1.397 (normalized RMSE 0.8334 + 0.1 x chattering 5.632)
mpc:
  horizon: 0.013378368614854802
  position:
  - 134360.14705943115
  - 2890.5390170793635
  torque:
  - 0.9225227695534037
  - 1.7815961384413517
  velocity:
  - 0.21063678180483117
  - 0.00821471248858753
observer:
  eps: 0.006191658839683239

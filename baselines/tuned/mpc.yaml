# mpc tuned by pipe-robot tune on randomized, seeds 30000..30019: trial 816 of 900, objective 1.452 (normalized RMSE 0.8307 + 0.1 x chattering 6.209)
mpc:
  horizon: 0.06974406310651327
  position:
  - 239111.8511093261
  - 943.2382450945722
  torque:
  - 2.7180808277103576
  - 0.6934245715157058
  velocity:
  - 0.8254977263800592
  - 0.013302611542699225
observer:
  eps: 0.005856181618308829

# mpc tuned by pipe-robot tune on randomized, seeds 32000..32019: trial 147 of 150, objective 1.69 (normalized RMSE 0.9679 + 0.1 x chattering 7.218)
mpc:
  horizon: 0.48202315313128247
  position:
  - 1343.9145185656544
  - 40.493217280542424
  torque:
  - 0.02001760665713016
  - 0.0498525055809666
  velocity:
  - 0.09779994066392776
  - 0.00020880728579293517
observer:
  eps: 0.005428879326595091

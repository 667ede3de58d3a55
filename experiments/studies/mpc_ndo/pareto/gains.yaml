# mpc_ndo tuned by pipe-robot tune on randomized, seeds 30000..30019: trial 81 of 100, objective 0.9807 (normalized RMSE 0.7755 + 0.1 x chattering 2.052)
mpc:
  horizon: 0.023263300235053214
  position:
  - 1548.806878403782
  - 57.700082588966474
  torque:
  - 2.9792670490814377
  - 2.0669670015187154
  velocity:
  - 0.15015098556754908
  - 0.011163123644094435
ndo:
  gain: 35.438946729548185
observer:
  eps: 0.00726394582949713

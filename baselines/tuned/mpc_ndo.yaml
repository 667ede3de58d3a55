# mpc_ndo tuned by pipe-robot tune on randomized, seeds 30000..30019: trial 1397 of 2500, objective 0.7697 (normalized RMSE 0.4472 + 0.1 x chattering 3.225)
mpc:
  horizon: 0.030317112101692648
  position:
  - 8586.017516493497
  - 159.5033290303737
  torque:
  - 0.2485323660065967
  - 0.15391110650030138
  velocity:
  - 0.05932515308253526
  - 0.012170333489288887
ndo:
  gain: 21.597125616094104
observer:
  eps: 0.009877452197452393

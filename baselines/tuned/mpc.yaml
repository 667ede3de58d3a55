# mpc tuned by pipe-robot tune on randomized, seeds 30000..30019: trial 1543 of 2500, objective 1.394 (normalized RMSE 0.8498 + 0.1 x chattering 5.44)
mpc:
  horizon: 0.0131747656502427
  position:
  - 178947.7272676026
  - 3759.3456271887435
  torque:
  - 1.6228867378959275
  - 2.6311209261616644
  velocity:
  - 0.20176844345515688
  - 0.0037219498144081655
observer:
  eps: 0.005908424990990851

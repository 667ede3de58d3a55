# mpc_ndo tuned by pipe-robot tune on randomized, seeds 30000..30019: trial 754 of 900, objective 0.7727 (normalized RMSE 0.4557 + 0.1 x chattering 3.17)
mpc:
  horizon: 0.03824979096778799
  position:
  - 5235.836874539256
  - 232.38548790397243
  torque:
  - 0.30069197506888523
  - 0.30533779419860957
  velocity:
  - 0.10044324571784874
  - 0.012615836411619995
ndo:
  gain: 24.955358847021124
observer:
  eps: 0.009158109497766966

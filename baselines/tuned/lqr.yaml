# lqr tuned by pipe-robot tune on randomized, seeds 30000..30019: trial 875 of 900, objective 1.452 (normalized RMSE 0.8279 + 0.1 x chattering 6.239)
lqr:
  q_int:
  - 700.3135613378229
  - 2719075.9602305465
  q_pos:
  - 24333848.58024899
  - 60690581.35405699
  q_vel:
  - 156.91906998809614
  - 374.72581035598466
observer:
  eps: 0.010062480702924034

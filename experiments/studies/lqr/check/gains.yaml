# lqr tuned by pipe-robot tune on randomized, seeds 32000..32019: trial 132 of 150, objective 2.186 (normalized RMSE 1.856 + 0.1 x chattering 3.304)
lqr:
  q_int:
  - 7209.278425747188
  - 2657170.1845112294
  q_pos:
  - 659307.7247844485
  - 1952195.2864397024
  q_vel:
  - 24.079199588178007
  - 226.92576927391846
observer:
  eps: 0.0071307301340460755

# lqr tuned by pipe-robot tune on randomized, seeds 32000..32019: trial 123 of 150, objective 1.318 (normalized RMSE 0.568 + 0.1 x chattering 7.504)
lqr:
  q_int:
  - 3753554259.2652206
  - 93677916724.655
  q_pos:
  - 77680006.99010505
  - 125410521.33839309
  q_vel:
  - 37388.2220105513
  - 43019.21218847561
observer:
  eps: 0.01460566298869723

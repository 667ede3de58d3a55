# mpc_ndo tuned by pipe-robot tune on randomized, seeds 32000..32019: trial 81 of 150, objective 0.9637 (normalized RMSE 0.641 + 0.1 x chattering 3.227)
mpc:
  horizon: 0.14782215239059948
  position:
  - 186.91371219319868
  - 36.340794524294736
  torque:
  - 0.09315365465847726
  - 0.023444803848064938
  velocity:
  - 5.228175967179049
  - 0.002598861294198684
ndo:
  gain: 35.55460411092579
observer:
  eps: 0.012384545519288281

# smc tuned by pipe-robot tune on randomized, seeds 32000..32019: trial 67 of 150, objective 3.159 (normalized RMSE 1.256 + 0.1 x chattering 19.03)
observer:
  eps: 0.008704326974109531
sliding:
  k1:
  - 115.09593860392461
  - 572.8889429444163
  phi:
  - 1.869925105971035
  - 0.005894799975362861
  reaching:
  - 121.43155591708995
  - 24.461409253571706
  switching:
  - 1.125416329631635
  - 1.6579015243830382

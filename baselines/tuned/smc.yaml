# smc tuned by pipe-robot tune on randomized, seeds 30000..30019: trial 1553 of 2500, objective 1.851 (normalized RMSE 1.116 + 0.1 x chattering 7.354)
observer:
  eps: 0.011033377343625903
sliding:
  k1:
  - 68.5584399998421
  - 121.55737136956175
  phi:
  - 0.0023338341958357165
  - 4.378816946157693
  reaching:
  - 75.66433592161722
  - 12.04156588523997
  switching:
  - 0.0029837697670135983
  - 380.54651609679723

# smc tuned by pipe-robot tune on randomized, seeds 30000..30019: trial 95 of 100, objective 1.893 (normalized RMSE 1.18 + 0.1 x chattering 7.129)
observer:
  eps: 0.010779712992663752
sliding:
  k1:
  - 63.502733756459186
  - 72.99723039997784
  phi:
  - 0.19639493923974322
  - 0.5083846040765915
  reaching:
  - 68.21570229281357
  - 43.6582599075482
  switching:
  - 0.353089076287161
  - 59.350214643108096

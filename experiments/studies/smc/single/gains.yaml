# smc tuned by pipe-robot tune on randomized, seeds 30000..30019: trial 285 of 300, objective 1.856 (normalized RMSE 1.057 + 0.1 x chattering 7.997)
observer:
  eps: 0.010926213074282109
sliding:
  k1:
  - 80.50082720045508
  - 119.71676586318799
  phi:
  - 0.02103705154607682
  - 5.195638972996812
  reaching:
  - 77.13798376839902
  - 25.956765001955066
  switching:
  - 0.004057156831905946
  - 396.4153539687263

# smc tuned by pipe-robot tune on randomized, seeds 30000..30019: trial 61 of 100, objective 2.148 (normalized RMSE 1.213 + 0.1 x chattering 9.355)
observer:
  eps: 0.01409938405050397
sliding:
  k1:
  - 49.1424762730091
  - 122.498940753558
  phi:
  - 0.12435376930200064
  - 2.2663456274505864
  reaching:
  - 87.63957622937056
  - 15.678544392125794
  switching:
  - 0.20427314609419564
  - 627.1244850464959

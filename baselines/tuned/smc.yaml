# smc tuned by pipe-robot tune on randomized, seeds 30000..30019: trial 439 of 1500, objective 1.852 (normalized RMSE 1.062 + 0.1 x chattering 7.905)
observer:
  eps: 0.01086346098587914
sliding:
  k1:
  - 64.65478288104023
  - 123.1722839248625
  phi:
  - 0.007926161245536892
  - 3.586993553531511
  reaching:
  - 81.7413527298546
  - 37.38594121507899
  switching:
  - 0.0043532607771985515
  - 260.4536946024883

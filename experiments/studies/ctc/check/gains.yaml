# ctc tuned by pipe-robot tune on randomized, seeds 32000..32019: trial 145 of 150, objective 1.762 (normalized RMSE 1.007 + 0.1 x chattering 7.549)
ctc:
  kd:
  - 39.005471513820254
  - 269.55885294994243
  kp:
  - 4797.076951796446
  - 15268.807025817188
observer:
  eps: 0.01162688378521838

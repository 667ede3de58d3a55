# ctc tuned by pipe-robot tune on randomized, seeds 32000..32019: trial 139 of 150, objective 1.488 (normalized RMSE 0.9568 + 0.1 x chattering 5.309)
ctc:
  kd:
  - 42.04001884223863
  - 106.80732181104807
  kp:
  - 4945.226729038819
  - 8912.045212106288
observer:
  eps: 0.012174292016845733

# ctc tuned by pipe-robot tune on randomized, seeds 30000..30019: trial 58 of 100, objective 2.51 (normalized RMSE 2.04 + 0.1 x chattering 4.702)
ctc:
  kd:
  - 6.626644211556004
  - 22.986477797912414
  kp:
  - 756.4869966516438
  - 1447.9447249951654
observer:
  eps: 0.005544511846907298

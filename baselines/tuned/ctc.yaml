# ctc tuned by pipe-robot tune on randomized, seeds 30000..30019: trial 1513 of 2500, objective 1.299 (normalized RMSE 0.7636 + 0.1 x chattering 5.358)
ctc:
  kd:
  - 33.39870790899768
  - 53.00961697283035
  kp:
  - 3956.0518878546322
  - 5996.750475728485
observer:
  eps: 0.009185340387349333

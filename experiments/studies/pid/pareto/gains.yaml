# pid tuned by pipe-robot tune on randomized, seeds 30000..30019: trial 68 of 100, objective 2.971 (normalized RMSE 2.797 + 0.1 x chattering 1.737)
observer:
  eps: 0.024714195170925286
pid:
  kd:
  - 543.8730245114481
  - 1.4354090932217107
  ki:
  - 44766.87544559838
  - 39.62204220951596
  kp:
  - 8906.968218848187
  - 190.0223805214071

# pid tuned by pipe-robot tune on randomized, seeds 32000..32019: trial 117 of 150, objective 1.639 (normalized RMSE 1.121 + 0.1 x chattering 5.186)
observer:
  eps: 0.018597396612588035
pid:
  kd:
  - 820.4672157290424
  - 9.772526050406572
  ki:
  - 3139.553294856696
  - 740.3701837769838
  kp:
  - 123509.39183147633
  - 848.2474783560269

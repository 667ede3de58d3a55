# pid tuned by pipe-robot tune on randomized, seeds 30000..30019: trial 896 of 900, objective 1.526 (normalized RMSE 0.8697 + 0.1 x chattering 6.563)
observer:
  eps: 0.015334631239546762
pid:
  kd:
  - 627.3506881686461
  - 7.880962130966105
  ki:
  - 50387.47410617601
  - 2.564982511288216
  kp:
  - 108688.10169754166
  - 1088.9062384580504

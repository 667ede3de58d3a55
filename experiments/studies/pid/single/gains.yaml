# pid tuned by pipe-robot tune on randomized, seeds 30000..30019: trial 226 of 300, objective 1.724 (normalized RMSE 0.9901 + 0.1 x chattering 7.335)
observer:
  eps: 0.013533956671340578
pid:
  kd:
  - 795.7442319644964
  - 6.171913263587167
  ki:
  - 481.1427364978036
  - 1.892205895937343
  kp:
  - 166098.7833153778
  - 730.4145129723291

# ctc tuned by pipe-robot tune on randomized, seeds 30000..30019: trial 47 of 100, objective 2.313 (normalized RMSE 1.984 + 0.1 x chattering 3.29)
ctc:
  kd:
  - 22.91731995398963
  - 47.3748809793878
  kp:
  - 1098.9720027892179
  - 1661.242077359157
observer:
  eps: 0.00784052197196584

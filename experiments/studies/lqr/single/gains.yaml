# lqr tuned by pipe-robot tune on randomized, seeds 30000..30019: trial 282 of 300, objective 1.579 (normalized RMSE 0.9124 + 0.1 x chattering 6.665)
lqr:
  q_int:
  - 567.8171308648188
  - 6575.228499086841
  q_pos:
  - 22345420.286472507
  - 138381659.12275386
  q_vel:
  - 530.1740555217593
  - 1453.8391144767309
observer:
  eps: 0.010733760762523142

# lqr tuned by pipe-robot tune on randomized, seeds 30000..30019: trial 28 of 100, objective 4.748 (normalized RMSE 4.616 + 0.1 x chattering 1.317)
lqr:
  q_int:
  - 5753.416222740505
  - 1049108.6859974638
  q_pos:
  - 108624.8496039146
  - 118256.16155800199
  q_vel:
  - 144.00804009779517
  - 2917.7138676417644
observer:
  eps: 0.013595134560807643

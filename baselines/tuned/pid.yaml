# pid tuned by pipe-robot tune on randomized, seeds 30000..30019: trial 90 of 100, objective 3.053 (normalized RMSE 2.858 + 0.1 x chattering 1.95)
observer:
  eps: 0.015457345325218273
pid:
  kd:
  - 134.30876136696097
  - 0.6426875201757252
  ki:
  - 9546.264611038469
  - 96.10884136681518
  kp:
  - 15394.245296344703
  - 76.90540228683994

# pid tuned by pipe-robot tune on randomized, seeds 32000..32019: trial 126 of 150, objective 1.037 (normalized RMSE 0.5287 + 0.1 x chattering 5.085)
observer:
  eps: 0.00972510052574418
pid:
  kd:
  - 1527.2778317858022
  - 5.626357329707096
  ki:
  - 920842.5776005613
  - 5999.447460566093
  kp:
  - 45903.13373067946
  - 287.8899618472809

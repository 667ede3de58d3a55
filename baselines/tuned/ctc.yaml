# ctc tuned by pipe-robot tune on randomized, seeds 30000..30019: trial 1122 of 1500, objective 1.301 (normalized RMSE 0.7428 + 0.1 x chattering 5.582)
ctc:
  kd:
  - 35.91406268163637
  - 57.22399398172202
  kp:
  - 4092.9465102340173
  - 6450.99042762881
observer:
  eps: 0.00909614848658883

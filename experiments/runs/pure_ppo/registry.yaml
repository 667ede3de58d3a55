# pure_ppo: the kept runs, weights only. Written by `python -m experiments.registry`;
# headline: means over the held-out test seeds (test_50: docs/learned.md, test_200:
# docs/learned_test200.md): nRMSE, RMSE x [mm], RMSE theta [mrad], chattering [1/s], failed.
family: pure_ppo
runs:
- path: experiments/runs/pure_ppo/seed_0
  sha256: 57079fdf5b6dc5e26150e95b48feb59641848e16f549205b559ee775e7327fff
  command: pipe-robot train --algo ppo --env pure --scenario randomized --out runs/pure_ppo/seed_0 --seed 0 --residual-scale
    0.2 --gain-range 3.0 --opponent antsmc_ndo --amplitude 45.0 1.3 --rate 4500.0 130.0 --decision-period 10 --reward-scale
    0.01 0.05 --smoothness-weight 0.01 --torque-variation-weight 0.0 --caps-temporal-weight 0.0 --caps-spatial-weight 0.0
    --caps-spatial-std 0.05 --history 4 --normalize --eval-freq 200000 --eval-episodes 5 --checkpoint-freq 500000 --no-progress
    --device cpu
  headline:
    test_50:
      nrmse: 0.643
      rmse_x_mm: 0.668
      rmse_theta_mrad: 3.09
      chattering_per_s: 18.9
      failed: 0%
- path: experiments/runs/pure_ppo/seed_1
  sha256: 6eef6c20872086a75699f72ab713f15dd10c63eeae3e2f4e0b2527cbb7362c25
  command: pipe-robot train --algo ppo --env pure --scenario randomized --out runs/pure_ppo/seed_1 --seed 1 --residual-scale
    0.2 --gain-range 3.0 --opponent antsmc_ndo --amplitude 45.0 1.3 --rate 4500.0 130.0 --decision-period 10 --reward-scale
    0.01 0.05 --smoothness-weight 0.01 --torque-variation-weight 0.0 --caps-temporal-weight 0.0 --caps-spatial-weight 0.0
    --caps-spatial-std 0.05 --history 4 --normalize --eval-freq 200000 --eval-episodes 5 --checkpoint-freq 500000 --no-progress
    --device cpu
  headline:
    test_50:
      nrmse: 0.652
      rmse_x_mm: 0.613
      rmse_theta_mrad: 3.46
      chattering_per_s: 16.3
      failed: 0%
- path: experiments/runs/pure_ppo/seed_2
  sha256: db317efc631efea15e11b33c2e3654cd331b01a2bc9ee44ba83d185f4af2f45f
  command: pipe-robot train --algo ppo --env pure --scenario randomized --out runs/pure_ppo/seed_2 --seed 2 --residual-scale
    0.2 --gain-range 3.0 --opponent antsmc_ndo --amplitude 45.0 1.3 --rate 4500.0 130.0 --decision-period 10 --reward-scale
    0.01 0.05 --smoothness-weight 0.01 --torque-variation-weight 0.0 --caps-temporal-weight 0.0 --caps-spatial-weight 0.0
    --caps-spatial-std 0.05 --history 4 --normalize --eval-freq 200000 --eval-episodes 5 --checkpoint-freq 500000 --no-progress
    --device cpu
  headline:
    test_50:
      nrmse: 0.692
      rmse_x_mm: 0.674
      rmse_theta_mrad: 3.55
      chattering_per_s: 17.0
      failed: 0%
- path: experiments/runs/pure_ppo/seed_3
  sha256: a2206f97252b8af488a574a0d862c4d9969de1c26264a4e6e802178ae2dd913c
  command: pipe-robot train --algo ppo --env pure --scenario randomized --out runs/pure_ppo/seed_3 --seed 3 --residual-scale
    0.2 --gain-range 3.0 --opponent antsmc_ndo --amplitude 45.0 1.3 --rate 4500.0 130.0 --decision-period 10 --reward-scale
    0.01 0.05 --smoothness-weight 0.01 --torque-variation-weight 0.0 --caps-temporal-weight 0.0 --caps-spatial-weight 0.0
    --caps-spatial-std 0.05 --history 4 --normalize --eval-freq 200000 --eval-episodes 5 --checkpoint-freq 500000 --no-progress
    --device cpu
  headline:
    test_50:
      nrmse: 0.715
      rmse_x_mm: 0.72
      rmse_theta_mrad: 3.55
      chattering_per_s: 20.0
      failed: 0%
- path: experiments/runs/pure_ppo/seed_4
  sha256: 90846fa57f60a79c948c4d5424f52c3736ed0ceb2a0c006f6c3d65190d8cccb6
  command: pipe-robot train --algo ppo --env pure --scenario randomized --out runs/pure_ppo/seed_4 --seed 4 --residual-scale
    0.2 --gain-range 3.0 --opponent antsmc_ndo --amplitude 45.0 1.3 --rate 4500.0 130.0 --decision-period 10 --reward-scale
    0.01 0.05 --smoothness-weight 0.01 --torque-variation-weight 0.0 --caps-temporal-weight 0.0 --caps-spatial-weight 0.0
    --caps-spatial-std 0.05 --history 4 --normalize --eval-freq 200000 --eval-episodes 5 --checkpoint-freq 500000 --no-progress
    --device cpu
  headline:
    test_50:
      nrmse: 0.683
      rmse_x_mm: 0.712
      rmse_theta_mrad: 3.28
      chattering_per_s: 17.3
      failed: 0%

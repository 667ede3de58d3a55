# residual_ppo_wide128: the kept runs, weights only. Written by `python -m experiments.registry`;
# headline: means over the held-out test seeds (test_50: docs/learned.md, test_200:
# docs/learned_test200.md): nRMSE, RMSE x [mm], RMSE theta [mrad], chattering [1/s], failed.
family: residual_ppo_wide128
runs:
- path: experiments/runs/residual_ppo_wide128/seed_0
  sha256: f88be65a78d279607d2ef29521b60a1f16c298ffd3693a2055c8e2d17b6d4c1a
  command: pipe-robot train --algo ppo --env residual --scenario randomized --out runs/hp_wide/seed_0 --seed 0 --timesteps
    12000000 --residual-scale 1.0 --residual-cutoff 10.0 --residual-filter-order 1 --residual-variation-weight 0.5 --chattering-ratio-weight
    0.0 --estimator-bandwidth 25.0 --estimator observer --base-gains experiments/levers/base_phi_x1.25.yaml --boundary-layer-hold
    1 --gain-range 3.0 --opponent antsmc_ndo --amplitude 45.0 1.3 --rate 4500.0 130.0 --decision-period 5 --reward-scale 0.0007
    0.005 --smoothness-weight 8.0 --quadratic-weight 0.0 --torque-variation-weight 0.0 --caps-temporal-weight 0.0 --caps-spatial-weight
    0.05 --caps-spatial-std 0.05 --history 1 --normalize --eval-freq 500000 --eval-episodes 5 --checkpoint-freq 500000 --no-progress
    --device cpu --hyperparams 'policy_kwargs='"'"'dict(net_arch=[128, 128])'"'"''
  headline:
    test_50:
      nrmse: 0.472
      rmse_x_mm: 0.421
      rmse_theta_mrad: 2.62
      chattering_per_s: 4.3
      failed: 0%
- path: experiments/runs/residual_ppo_wide128/seed_1
  sha256: bde9a8d91ba3b105e0bd1674f728ea2a1a0da394ff002e75ac111a864c2ff92c
  command: pipe-robot train --algo ppo --env residual --scenario randomized --out runs/hp_wide/seed_1 --seed 1 --timesteps
    12000000 --residual-scale 1.0 --residual-cutoff 10.0 --residual-filter-order 1 --residual-variation-weight 0.5 --chattering-ratio-weight
    0.0 --estimator-bandwidth 25.0 --estimator observer --base-gains experiments/levers/base_phi_x1.25.yaml --boundary-layer-hold
    1 --gain-range 3.0 --opponent antsmc_ndo --amplitude 45.0 1.3 --rate 4500.0 130.0 --decision-period 5 --reward-scale 0.0007
    0.005 --smoothness-weight 8.0 --quadratic-weight 0.0 --torque-variation-weight 0.0 --caps-temporal-weight 0.0 --caps-spatial-weight
    0.05 --caps-spatial-std 0.05 --history 1 --normalize --eval-freq 500000 --eval-episodes 5 --checkpoint-freq 500000 --no-progress
    --device cpu --hyperparams 'policy_kwargs='"'"'dict(net_arch=[128, 128])'"'"''
  headline:
    test_50:
      nrmse: 0.493
      rmse_x_mm: 0.434
      rmse_theta_mrad: 2.76
      chattering_per_s: 4.26
      failed: 0%
- path: experiments/runs/residual_ppo_wide128/seed_2
  sha256: c8a9d8873555cac085872616055ac76bc8a967bddbfdaebabd7a744fb76e761c
  command: pipe-robot train --algo ppo --env residual --scenario randomized --out runs/hp_wide/seed_2 --seed 2 --timesteps
    12000000 --residual-scale 1.0 --residual-cutoff 10.0 --residual-filter-order 1 --residual-variation-weight 0.5 --chattering-ratio-weight
    0.0 --estimator-bandwidth 25.0 --estimator observer --base-gains experiments/levers/base_phi_x1.25.yaml --boundary-layer-hold
    1 --gain-range 3.0 --opponent antsmc_ndo --amplitude 45.0 1.3 --rate 4500.0 130.0 --decision-period 5 --reward-scale 0.0007
    0.005 --smoothness-weight 8.0 --quadratic-weight 0.0 --torque-variation-weight 0.0 --caps-temporal-weight 0.0 --caps-spatial-weight
    0.05 --caps-spatial-std 0.05 --history 1 --normalize --eval-freq 500000 --eval-episodes 5 --checkpoint-freq 500000 --no-progress
    --device cpu --hyperparams 'policy_kwargs='"'"'dict(net_arch=[128, 128])'"'"''
  headline:
    test_50:
      nrmse: 0.474
      rmse_x_mm: 0.409
      rmse_theta_mrad: 2.69
      chattering_per_s: 4.15
      failed: 0%
- path: experiments/runs/residual_ppo_wide128/seed_3
  sha256: 87a8243a27916242e1204221d5082782d2a71e526069229de757d3a6c7b52f2a
  command: pipe-robot train --algo ppo --env residual --scenario randomized --out runs/hp_wide/seed_3 --seed 3 --timesteps
    12000000 --residual-scale 1.0 --residual-cutoff 10.0 --residual-filter-order 1 --residual-variation-weight 0.5 --chattering-ratio-weight
    0.0 --estimator-bandwidth 25.0 --estimator observer --base-gains experiments/levers/base_phi_x1.25.yaml --boundary-layer-hold
    1 --gain-range 3.0 --opponent antsmc_ndo --amplitude 45.0 1.3 --rate 4500.0 130.0 --decision-period 5 --reward-scale 0.0007
    0.005 --smoothness-weight 8.0 --quadratic-weight 0.0 --torque-variation-weight 0.0 --caps-temporal-weight 0.0 --caps-spatial-weight
    0.05 --caps-spatial-std 0.05 --history 1 --normalize --eval-freq 500000 --eval-episodes 5 --checkpoint-freq 500000 --no-progress
    --device cpu --hyperparams 'policy_kwargs='"'"'dict(net_arch=[128, 128])'"'"''
  headline:
    test_50:
      nrmse: 0.465
      rmse_x_mm: 0.413
      rmse_theta_mrad: 2.58
      chattering_per_s: 4.36
      failed: 0%
- path: experiments/runs/residual_ppo_wide128/seed_4
  sha256: 23969c9b8cff19e002e49e4f41d4c988cbc6cb27193d033c4426548797a72411
  command: pipe-robot train --algo ppo --env residual --scenario randomized --out runs/hp_wide/seed_4 --seed 4 --timesteps
    12000000 --residual-scale 1.0 --residual-cutoff 10.0 --residual-filter-order 1 --residual-variation-weight 0.5 --chattering-ratio-weight
    0.0 --estimator-bandwidth 25.0 --estimator observer --base-gains experiments/levers/base_phi_x1.25.yaml --boundary-layer-hold
    1 --gain-range 3.0 --opponent antsmc_ndo --amplitude 45.0 1.3 --rate 4500.0 130.0 --decision-period 5 --reward-scale 0.0007
    0.005 --smoothness-weight 8.0 --quadratic-weight 0.0 --torque-variation-weight 0.0 --caps-temporal-weight 0.0 --caps-spatial-weight
    0.05 --caps-spatial-std 0.05 --history 1 --normalize --eval-freq 500000 --eval-episodes 5 --checkpoint-freq 500000 --no-progress
    --device cpu --hyperparams 'policy_kwargs='"'"'dict(net_arch=[128, 128])'"'"''
  headline:
    test_50:
      nrmse: 0.456
      rmse_x_mm: 0.408
      rmse_theta_mrad: 2.52
      chattering_per_s: 4.42
      failed: 0%
- path: experiments/runs/residual_ppo_wide128/seed_5
  sha256: 4d64784f7d3a71c2d836698f1d09ba8da3460e44d5001dfdf1ff78bd23a39579
  command: pipe-robot train --algo ppo --env residual --scenario randomized --out runs/hp_wide/seed_5 --seed 5 --timesteps
    12000000 --residual-scale 1.0 --residual-cutoff 10.0 --residual-filter-order 1 --residual-variation-weight 0.5 --chattering-ratio-weight
    0.0 --estimator-bandwidth 25.0 --estimator observer --base-gains experiments/levers/base_phi_x1.25.yaml --boundary-layer-hold
    1 --gain-range 3.0 --opponent antsmc_ndo --amplitude 45.0 1.3 --rate 4500.0 130.0 --decision-period 5 --reward-scale 0.0007
    0.005 --smoothness-weight 8.0 --quadratic-weight 0.0 --torque-variation-weight 0.0 --caps-temporal-weight 0.0 --caps-spatial-weight
    0.05 --caps-spatial-std 0.05 --history 1 --normalize --eval-freq 500000 --eval-episodes 5 --checkpoint-freq 500000 --no-progress
    --device cpu --hyperparams 'policy_kwargs='"'"'dict(net_arch=[128, 128])'"'"''
  headline:
    test_50:
      nrmse: 0.465
      rmse_x_mm: 0.418
      rmse_theta_mrad: 2.56
      chattering_per_s: 4.44
      failed: 0%
- path: experiments/runs/residual_ppo_wide128/seed_6
  sha256: cff6a9737e96d76caa2cab387cfb48131acbdb7183bd60a20594588d530f0de3
  command: pipe-robot train --algo ppo --env residual --scenario randomized --out runs/hp_wide/seed_6 --seed 6 --timesteps
    12000000 --residual-scale 1.0 --residual-cutoff 10.0 --residual-filter-order 1 --residual-variation-weight 0.5 --chattering-ratio-weight
    0.0 --estimator-bandwidth 25.0 --estimator observer --base-gains experiments/levers/base_phi_x1.25.yaml --boundary-layer-hold
    1 --gain-range 3.0 --opponent antsmc_ndo --amplitude 45.0 1.3 --rate 4500.0 130.0 --decision-period 5 --reward-scale 0.0007
    0.005 --smoothness-weight 8.0 --quadratic-weight 0.0 --torque-variation-weight 0.0 --caps-temporal-weight 0.0 --caps-spatial-weight
    0.05 --caps-spatial-std 0.05 --history 1 --normalize --eval-freq 500000 --eval-episodes 5 --checkpoint-freq 500000 --no-progress
    --device cpu --hyperparams 'policy_kwargs='"'"'dict(net_arch=[128, 128])'"'"''
  headline:
    test_50:
      nrmse: 0.508
      rmse_x_mm: 0.416
      rmse_theta_mrad: 3.0
      chattering_per_s: 4.64
      failed: 0%
- path: experiments/runs/residual_ppo_wide128/seed_7
  sha256: 77ccc639f19a5e8542e5f58554fff644061e15a7d0a05149b116a5a9329a935d
  command: pipe-robot train --algo ppo --env residual --scenario randomized --out runs/hp_wide/seed_7 --seed 7 --timesteps
    12000000 --residual-scale 1.0 --residual-cutoff 10.0 --residual-filter-order 1 --residual-variation-weight 0.5 --chattering-ratio-weight
    0.0 --estimator-bandwidth 25.0 --estimator observer --base-gains experiments/levers/base_phi_x1.25.yaml --boundary-layer-hold
    1 --gain-range 3.0 --opponent antsmc_ndo --amplitude 45.0 1.3 --rate 4500.0 130.0 --decision-period 5 --reward-scale 0.0007
    0.005 --smoothness-weight 8.0 --quadratic-weight 0.0 --torque-variation-weight 0.0 --caps-temporal-weight 0.0 --caps-spatial-weight
    0.05 --caps-spatial-std 0.05 --history 1 --normalize --eval-freq 500000 --eval-episodes 5 --checkpoint-freq 500000 --no-progress
    --device cpu --hyperparams 'policy_kwargs='"'"'dict(net_arch=[128, 128])'"'"''
  headline:
    test_50:
      nrmse: 0.477
      rmse_x_mm: 0.433
      rmse_theta_mrad: 2.6
      chattering_per_s: 4.15
      failed: 0%
- path: experiments/runs/residual_ppo_wide128/seed_8
  sha256: 4ee919801cf21af68a05d579876114fc5e562c6735f2795770285daf781727cd
  command: pipe-robot train --algo ppo --env residual --scenario randomized --out runs/hp_wide/seed_8 --seed 8 --timesteps
    12000000 --residual-scale 1.0 --residual-cutoff 10.0 --residual-filter-order 1 --residual-variation-weight 0.5 --chattering-ratio-weight
    0.0 --estimator-bandwidth 25.0 --estimator observer --base-gains experiments/levers/base_phi_x1.25.yaml --boundary-layer-hold
    1 --gain-range 3.0 --opponent antsmc_ndo --amplitude 45.0 1.3 --rate 4500.0 130.0 --decision-period 5 --reward-scale 0.0007
    0.005 --smoothness-weight 8.0 --quadratic-weight 0.0 --torque-variation-weight 0.0 --caps-temporal-weight 0.0 --caps-spatial-weight
    0.05 --caps-spatial-std 0.05 --history 1 --normalize --eval-freq 500000 --eval-episodes 5 --checkpoint-freq 500000 --no-progress
    --device cpu --hyperparams 'policy_kwargs='"'"'dict(net_arch=[128, 128])'"'"''
  headline:
    test_50:
      nrmse: 0.479
      rmse_x_mm: 0.428
      rmse_theta_mrad: 2.65
      chattering_per_s: 4.21
      failed: 0%
- path: experiments/runs/residual_ppo_wide128/seed_9
  sha256: e6233448e6cea8e0fd2a0957bb8e9d966e6499d88088e8d8992101bb6d823318
  command: pipe-robot train --algo ppo --env residual --scenario randomized --out runs/hp_wide/seed_9 --seed 9 --timesteps
    12000000 --residual-scale 1.0 --residual-cutoff 10.0 --residual-filter-order 1 --residual-variation-weight 0.5 --chattering-ratio-weight
    0.0 --estimator-bandwidth 25.0 --estimator observer --base-gains experiments/levers/base_phi_x1.25.yaml --boundary-layer-hold
    1 --gain-range 3.0 --opponent antsmc_ndo --amplitude 45.0 1.3 --rate 4500.0 130.0 --decision-period 5 --reward-scale 0.0007
    0.005 --smoothness-weight 8.0 --quadratic-weight 0.0 --torque-variation-weight 0.0 --caps-temporal-weight 0.0 --caps-spatial-weight
    0.05 --caps-spatial-std 0.05 --history 1 --normalize --eval-freq 500000 --eval-episodes 5 --checkpoint-freq 500000 --no-progress
    --device cpu --hyperparams 'policy_kwargs='"'"'dict(net_arch=[128, 128])'"'"''
  headline:
    test_50:
      nrmse: 0.489
      rmse_x_mm: 0.446
      rmse_theta_mrad: 2.66
      chattering_per_s: 4.32
      failed: 0%
- path: experiments/runs/residual_ppo_wide128/seed_10
  sha256: dc721f9536cb8d1c06c109c1b6d906319c63b7bdd7d6f52321ef16874bd5dfd7
  command: pipe-robot train --algo ppo --env residual --scenario randomized --out runs/hp_wide/seed_10 --seed 10 --timesteps
    12000000 --residual-scale 1.0 --residual-cutoff 10.0 --residual-filter-order 1 --residual-variation-weight 0.5 --chattering-ratio-weight
    0.0 --estimator-bandwidth 25.0 --estimator observer --base-gains experiments/levers/base_phi_x1.25.yaml --boundary-layer-hold
    1 --gain-range 3.0 --opponent antsmc_ndo --amplitude 45.0 1.3 --rate 4500.0 130.0 --decision-period 5 --reward-scale 0.0007
    0.005 --smoothness-weight 8.0 --quadratic-weight 0.0 --torque-variation-weight 0.0 --caps-temporal-weight 0.0 --caps-spatial-weight
    0.05 --caps-spatial-std 0.05 --history 1 --normalize --eval-freq 500000 --eval-episodes 5 --checkpoint-freq 500000 --no-progress
    --device cpu --hyperparams 'policy_kwargs='"'"'dict(net_arch=[128, 128])'"'"''
  headline:
    test_50:
      nrmse: 0.482
      rmse_x_mm: 0.419
      rmse_theta_mrad: 2.73
      chattering_per_s: 4.63
      failed: 0%
- path: experiments/runs/residual_ppo_wide128/seed_11
  sha256: 0a39a284da96ce809a40e8d0739a7b2dc3c944a443f89c9268b354feb8fbeb9e
  command: pipe-robot train --algo ppo --env residual --scenario randomized --out runs/hp_wide/seed_11 --seed 11 --timesteps
    12000000 --residual-scale 1.0 --residual-cutoff 10.0 --residual-filter-order 1 --residual-variation-weight 0.5 --chattering-ratio-weight
    0.0 --estimator-bandwidth 25.0 --estimator observer --base-gains experiments/levers/base_phi_x1.25.yaml --boundary-layer-hold
    1 --gain-range 3.0 --opponent antsmc_ndo --amplitude 45.0 1.3 --rate 4500.0 130.0 --decision-period 5 --reward-scale 0.0007
    0.005 --smoothness-weight 8.0 --quadratic-weight 0.0 --torque-variation-weight 0.0 --caps-temporal-weight 0.0 --caps-spatial-weight
    0.05 --caps-spatial-std 0.05 --history 1 --normalize --eval-freq 500000 --eval-episodes 5 --checkpoint-freq 500000 --no-progress
    --device cpu --hyperparams 'policy_kwargs='"'"'dict(net_arch=[128, 128])'"'"''
  headline:
    test_50:
      nrmse: 0.494
      rmse_x_mm: 0.423
      rmse_theta_mrad: 2.83
      chattering_per_s: 4.42
      failed: 0%
- path: experiments/runs/residual_ppo_wide128/seed_12
  sha256: 5082a8122e86d6d6b6b4bae372b6da64cd08630ec6f5aa93bef8b87071bc19ca
  command: pipe-robot train --algo ppo --env residual --scenario randomized --out runs/hp_wide/seed_12 --seed 12 --timesteps
    12000000 --residual-scale 1.0 --residual-cutoff 10.0 --residual-filter-order 1 --residual-variation-weight 0.5 --chattering-ratio-weight
    0.0 --estimator-bandwidth 25.0 --estimator observer --base-gains experiments/levers/base_phi_x1.25.yaml --boundary-layer-hold
    1 --gain-range 3.0 --opponent antsmc_ndo --amplitude 45.0 1.3 --rate 4500.0 130.0 --decision-period 5 --reward-scale 0.0007
    0.005 --smoothness-weight 8.0 --quadratic-weight 0.0 --torque-variation-weight 0.0 --caps-temporal-weight 0.0 --caps-spatial-weight
    0.05 --caps-spatial-std 0.05 --history 1 --normalize --eval-freq 500000 --eval-episodes 5 --checkpoint-freq 500000 --no-progress
    --device cpu --hyperparams 'policy_kwargs='"'"'dict(net_arch=[128, 128])'"'"''
  headline:
    test_50:
      nrmse: 0.477
      rmse_x_mm: 0.405
      rmse_theta_mrad: 2.74
      chattering_per_s: 4.42
      failed: 0%
- path: experiments/runs/residual_ppo_wide128/seed_13
  sha256: 30b829b5194bfbc054969d950fb7e430e2c44b365c8277a2736310cf09086d72
  command: pipe-robot train --algo ppo --env residual --scenario randomized --out runs/hp_wide/seed_13 --seed 13 --timesteps
    12000000 --residual-scale 1.0 --residual-cutoff 10.0 --residual-filter-order 1 --residual-variation-weight 0.5 --chattering-ratio-weight
    0.0 --estimator-bandwidth 25.0 --estimator observer --base-gains experiments/levers/base_phi_x1.25.yaml --boundary-layer-hold
    1 --gain-range 3.0 --opponent antsmc_ndo --amplitude 45.0 1.3 --rate 4500.0 130.0 --decision-period 5 --reward-scale 0.0007
    0.005 --smoothness-weight 8.0 --quadratic-weight 0.0 --torque-variation-weight 0.0 --caps-temporal-weight 0.0 --caps-spatial-weight
    0.05 --caps-spatial-std 0.05 --history 1 --normalize --eval-freq 500000 --eval-episodes 5 --checkpoint-freq 500000 --no-progress
    --device cpu --hyperparams 'policy_kwargs='"'"'dict(net_arch=[128, 128])'"'"''
  headline:
    test_50:
      nrmse: 0.477
      rmse_x_mm: 0.411
      rmse_theta_mrad: 2.72
      chattering_per_s: 4.24
      failed: 0%
- path: experiments/runs/residual_ppo_wide128/seed_14
  sha256: 3db1efd343a8f806b950ec7838fefe87b030de68757b7c46401ae58e16c4cfd5
  command: pipe-robot train --algo ppo --env residual --scenario randomized --out runs/hp_wide/seed_14 --seed 14 --timesteps
    12000000 --residual-scale 1.0 --residual-cutoff 10.0 --residual-filter-order 1 --residual-variation-weight 0.5 --chattering-ratio-weight
    0.0 --estimator-bandwidth 25.0 --estimator observer --base-gains experiments/levers/base_phi_x1.25.yaml --boundary-layer-hold
    1 --gain-range 3.0 --opponent antsmc_ndo --amplitude 45.0 1.3 --rate 4500.0 130.0 --decision-period 5 --reward-scale 0.0007
    0.005 --smoothness-weight 8.0 --quadratic-weight 0.0 --torque-variation-weight 0.0 --caps-temporal-weight 0.0 --caps-spatial-weight
    0.05 --caps-spatial-std 0.05 --history 1 --normalize --eval-freq 500000 --eval-episodes 5 --checkpoint-freq 500000 --no-progress
    --device cpu --hyperparams 'policy_kwargs='"'"'dict(net_arch=[128, 128])'"'"''
  headline:
    test_50:
      nrmse: 0.473
      rmse_x_mm: 0.427
      rmse_theta_mrad: 2.6
      chattering_per_s: 4.27
      failed: 0%
- path: experiments/runs/residual_ppo_wide128/seed_15
  sha256: 2b3101578ec301f7c4ea7fdb90f0bd6a97bfb2e942c73a25440191639f775f6a
  command: pipe-robot train --algo ppo --env residual --scenario randomized --out runs/hp_wide/seed_15 --seed 15 --timesteps
    12000000 --residual-scale 1.0 --residual-cutoff 10.0 --residual-filter-order 1 --residual-variation-weight 0.5 --chattering-ratio-weight
    0.0 --estimator-bandwidth 25.0 --estimator observer --base-gains experiments/levers/base_phi_x1.25.yaml --boundary-layer-hold
    1 --gain-range 3.0 --opponent antsmc_ndo --amplitude 45.0 1.3 --rate 4500.0 130.0 --decision-period 5 --reward-scale 0.0007
    0.005 --smoothness-weight 8.0 --quadratic-weight 0.0 --torque-variation-weight 0.0 --caps-temporal-weight 0.0 --caps-spatial-weight
    0.05 --caps-spatial-std 0.05 --history 1 --normalize --eval-freq 500000 --eval-episodes 5 --checkpoint-freq 500000 --no-progress
    --device cpu --hyperparams 'policy_kwargs='"'"'dict(net_arch=[128, 128])'"'"''
  headline:
    test_50:
      nrmse: 0.475
      rmse_x_mm: 0.422
      rmse_theta_mrad: 2.64
      chattering_per_s: 4.24
      failed: 0%
- path: experiments/runs/residual_ppo_wide128/seed_16
  sha256: d3e6e4b5c5037a0d0054171ec31a68667317ab6a365177e9ab01598011f96719
  command: pipe-robot train --algo ppo --env residual --scenario randomized --out runs/hp_wide/seed_16 --seed 16 --timesteps
    12000000 --residual-scale 1.0 --residual-cutoff 10.0 --residual-filter-order 1 --residual-variation-weight 0.5 --chattering-ratio-weight
    0.0 --estimator-bandwidth 25.0 --estimator observer --base-gains experiments/levers/base_phi_x1.25.yaml --boundary-layer-hold
    1 --gain-range 3.0 --opponent antsmc_ndo --amplitude 45.0 1.3 --rate 4500.0 130.0 --decision-period 5 --reward-scale 0.0007
    0.005 --smoothness-weight 8.0 --quadratic-weight 0.0 --torque-variation-weight 0.0 --caps-temporal-weight 0.0 --caps-spatial-weight
    0.05 --caps-spatial-std 0.05 --history 1 --normalize --eval-freq 500000 --eval-episodes 5 --checkpoint-freq 500000 --no-progress
    --device cpu --hyperparams 'policy_kwargs='"'"'dict(net_arch=[128, 128])'"'"''
  headline:
    test_50:
      nrmse: 0.47
      rmse_x_mm: 0.415
      rmse_theta_mrad: 2.63
      chattering_per_s: 4.22
      failed: 0%
- path: experiments/runs/residual_ppo_wide128/seed_17
  sha256: 2b91d23cbb696b2a880bf5039c7eb540ef6c223c40691938acb43726e60221e8
  command: pipe-robot train --algo ppo --env residual --scenario randomized --out runs/hp_wide/seed_17 --seed 17 --timesteps
    12000000 --residual-scale 1.0 --residual-cutoff 10.0 --residual-filter-order 1 --residual-variation-weight 0.5 --chattering-ratio-weight
    0.0 --estimator-bandwidth 25.0 --estimator observer --base-gains experiments/levers/base_phi_x1.25.yaml --boundary-layer-hold
    1 --gain-range 3.0 --opponent antsmc_ndo --amplitude 45.0 1.3 --rate 4500.0 130.0 --decision-period 5 --reward-scale 0.0007
    0.005 --smoothness-weight 8.0 --quadratic-weight 0.0 --torque-variation-weight 0.0 --caps-temporal-weight 0.0 --caps-spatial-weight
    0.05 --caps-spatial-std 0.05 --history 1 --normalize --eval-freq 500000 --eval-episodes 5 --checkpoint-freq 500000 --no-progress
    --device cpu --hyperparams 'policy_kwargs='"'"'dict(net_arch=[128, 128])'"'"''
  headline:
    test_50:
      nrmse: 0.468
      rmse_x_mm: 0.434
      rmse_theta_mrad: 2.51
      chattering_per_s: 4.23
      failed: 0%
- path: experiments/runs/residual_ppo_wide128/seed_18
  sha256: 975fa75fbbc1472c0d7d9db6f7cb274dee7092920d6cdbe62907627a2ed98830
  command: pipe-robot train --algo ppo --env residual --scenario randomized --out runs/hp_wide/seed_18 --seed 18 --timesteps
    12000000 --residual-scale 1.0 --residual-cutoff 10.0 --residual-filter-order 1 --residual-variation-weight 0.5 --chattering-ratio-weight
    0.0 --estimator-bandwidth 25.0 --estimator observer --base-gains experiments/levers/base_phi_x1.25.yaml --boundary-layer-hold
    1 --gain-range 3.0 --opponent antsmc_ndo --amplitude 45.0 1.3 --rate 4500.0 130.0 --decision-period 5 --reward-scale 0.0007
    0.005 --smoothness-weight 8.0 --quadratic-weight 0.0 --torque-variation-weight 0.0 --caps-temporal-weight 0.0 --caps-spatial-weight
    0.05 --caps-spatial-std 0.05 --history 1 --normalize --eval-freq 500000 --eval-episodes 5 --checkpoint-freq 500000 --no-progress
    --device cpu --hyperparams 'policy_kwargs='"'"'dict(net_arch=[128, 128])'"'"''
  headline:
    test_50:
      nrmse: 0.467
      rmse_x_mm: 0.423
      rmse_theta_mrad: 2.56
      chattering_per_s: 4.39
      failed: 0%
- path: experiments/runs/residual_ppo_wide128/seed_19
  sha256: 08b87f9f0223576d3c8f7632c581c5ec5fcd7fb1ff6c7cfc098b10d8eecf58c8
  command: pipe-robot train --algo ppo --env residual --scenario randomized --out runs/hp_wide/seed_19 --seed 19 --timesteps
    12000000 --residual-scale 1.0 --residual-cutoff 10.0 --residual-filter-order 1 --residual-variation-weight 0.5 --chattering-ratio-weight
    0.0 --estimator-bandwidth 25.0 --estimator observer --base-gains experiments/levers/base_phi_x1.25.yaml --boundary-layer-hold
    1 --gain-range 3.0 --opponent antsmc_ndo --amplitude 45.0 1.3 --rate 4500.0 130.0 --decision-period 5 --reward-scale 0.0007
    0.005 --smoothness-weight 8.0 --quadratic-weight 0.0 --torque-variation-weight 0.0 --caps-temporal-weight 0.0 --caps-spatial-weight
    0.05 --caps-spatial-std 0.05 --history 1 --normalize --eval-freq 500000 --eval-episodes 5 --checkpoint-freq 500000 --no-progress
    --device cpu --hyperparams 'policy_kwargs='"'"'dict(net_arch=[128, 128])'"'"''
  headline:
    test_50:
      nrmse: 0.468
      rmse_x_mm: 0.418
      rmse_theta_mrad: 2.59
      chattering_per_s: 4.36
      failed: 0%
- path: experiments/runs/residual_ppo_wide128/seed_20
  sha256: bd52d2591d502685f05e48ba8e8dd4aee1038aa6870e52018e327a978808e8ec
  command: pipe-robot train --algo ppo --env residual --scenario randomized --out runs/hp_wide/seed_20 --seed 20 --timesteps
    12000000 --residual-scale 1.0 --residual-cutoff 10.0 --residual-filter-order 1 --residual-variation-weight 0.5 --chattering-ratio-weight
    0.0 --estimator-bandwidth 25.0 --estimator observer --base-gains experiments/levers/base_phi_x1.25.yaml --boundary-layer-hold
    1 --gain-range 3.0 --opponent antsmc_ndo --amplitude 45.0 1.3 --rate 4500.0 130.0 --decision-period 5 --reward-scale 0.0007
    0.005 --smoothness-weight 8.0 --quadratic-weight 0.0 --torque-variation-weight 0.0 --caps-temporal-weight 0.0 --caps-spatial-weight
    0.05 --caps-spatial-std 0.05 --history 1 --normalize --eval-freq 500000 --eval-episodes 5 --checkpoint-freq 500000 --no-progress
    --device cpu --hyperparams 'policy_kwargs='"'"'dict(net_arch=[128, 128])'"'"''
  headline:
    test_50:
      nrmse: 0.472
      rmse_x_mm: 0.426
      rmse_theta_mrad: 2.59
      chattering_per_s: 4.32
      failed: 0%
- path: experiments/runs/residual_ppo_wide128/seed_21
  sha256: 7ac057b0faed05cf180f6b8e1e16b89645651b98ba0f9a895d618dc99d75225a
  command: pipe-robot train --algo ppo --env residual --scenario randomized --out runs/hp_wide/seed_21 --seed 21 --timesteps
    12000000 --residual-scale 1.0 --residual-cutoff 10.0 --residual-filter-order 1 --residual-variation-weight 0.5 --chattering-ratio-weight
    0.0 --estimator-bandwidth 25.0 --estimator observer --base-gains experiments/levers/base_phi_x1.25.yaml --boundary-layer-hold
    1 --gain-range 3.0 --opponent antsmc_ndo --amplitude 45.0 1.3 --rate 4500.0 130.0 --decision-period 5 --reward-scale 0.0007
    0.005 --smoothness-weight 8.0 --quadratic-weight 0.0 --torque-variation-weight 0.0 --caps-temporal-weight 0.0 --caps-spatial-weight
    0.05 --caps-spatial-std 0.05 --history 1 --normalize --eval-freq 500000 --eval-episodes 5 --checkpoint-freq 500000 --no-progress
    --device cpu --hyperparams 'policy_kwargs='"'"'dict(net_arch=[128, 128])'"'"''
  headline:
    test_50:
      nrmse: 0.471
      rmse_x_mm: 0.433
      rmse_theta_mrad: 2.55
      chattering_per_s: 4.34
      failed: 0%
- path: experiments/runs/residual_ppo_wide128/seed_22
  sha256: 957d80be08d5bf10336350b57a2d430aa9b7fd5a015c2c14c67020e7d942b5ce
  command: pipe-robot train --algo ppo --env residual --scenario randomized --out runs/hp_wide/seed_22 --seed 22 --timesteps
    12000000 --residual-scale 1.0 --residual-cutoff 10.0 --residual-filter-order 1 --residual-variation-weight 0.5 --chattering-ratio-weight
    0.0 --estimator-bandwidth 25.0 --estimator observer --base-gains experiments/levers/base_phi_x1.25.yaml --boundary-layer-hold
    1 --gain-range 3.0 --opponent antsmc_ndo --amplitude 45.0 1.3 --rate 4500.0 130.0 --decision-period 5 --reward-scale 0.0007
    0.005 --smoothness-weight 8.0 --quadratic-weight 0.0 --torque-variation-weight 0.0 --caps-temporal-weight 0.0 --caps-spatial-weight
    0.05 --caps-spatial-std 0.05 --history 1 --normalize --eval-freq 500000 --eval-episodes 5 --checkpoint-freq 500000 --no-progress
    --device cpu --hyperparams 'policy_kwargs='"'"'dict(net_arch=[128, 128])'"'"''
  headline:
    test_50:
      nrmse: 0.456
      rmse_x_mm: 0.412
      rmse_theta_mrad: 2.5
      chattering_per_s: 4.47
      failed: 0%
- path: experiments/runs/residual_ppo_wide128/seed_23
  sha256: 5f58bc60abbfa02e3d2c0fab821954a4cbf5662aa9bc91239ecfef453cf7f908
  command: pipe-robot train --algo ppo --env residual --scenario randomized --out runs/hp_wide/seed_23 --seed 23 --timesteps
    12000000 --residual-scale 1.0 --residual-cutoff 10.0 --residual-filter-order 1 --residual-variation-weight 0.5 --chattering-ratio-weight
    0.0 --estimator-bandwidth 25.0 --estimator observer --base-gains experiments/levers/base_phi_x1.25.yaml --boundary-layer-hold
    1 --gain-range 3.0 --opponent antsmc_ndo --amplitude 45.0 1.3 --rate 4500.0 130.0 --decision-period 5 --reward-scale 0.0007
    0.005 --smoothness-weight 8.0 --quadratic-weight 0.0 --torque-variation-weight 0.0 --caps-temporal-weight 0.0 --caps-spatial-weight
    0.05 --caps-spatial-std 0.05 --history 1 --normalize --eval-freq 500000 --eval-episodes 5 --checkpoint-freq 500000 --no-progress
    --device cpu --hyperparams 'policy_kwargs='"'"'dict(net_arch=[128, 128])'"'"''
  headline:
    test_50:
      nrmse: 0.477
      rmse_x_mm: 0.433
      rmse_theta_mrad: 2.6
      chattering_per_s: 4.29
      failed: 0%
- path: experiments/runs/residual_ppo_wide128/seed_24
  sha256: 4d7814ecdd47677b1153e539a72522cd549d1f32837759934c4f2d619327c8c1
  command: pipe-robot train --algo ppo --env residual --scenario randomized --out runs/hp_wide/seed_24 --seed 24 --timesteps
    12000000 --residual-scale 1.0 --residual-cutoff 10.0 --residual-filter-order 1 --residual-variation-weight 0.5 --chattering-ratio-weight
    0.0 --estimator-bandwidth 25.0 --estimator observer --base-gains experiments/levers/base_phi_x1.25.yaml --boundary-layer-hold
    1 --gain-range 3.0 --opponent antsmc_ndo --amplitude 45.0 1.3 --rate 4500.0 130.0 --decision-period 5 --reward-scale 0.0007
    0.005 --smoothness-weight 8.0 --quadratic-weight 0.0 --torque-variation-weight 0.0 --caps-temporal-weight 0.0 --caps-spatial-weight
    0.05 --caps-spatial-std 0.05 --history 1 --normalize --eval-freq 500000 --eval-episodes 5 --checkpoint-freq 500000 --no-progress
    --device cpu --hyperparams 'policy_kwargs='"'"'dict(net_arch=[128, 128])'"'"''
  headline:
    test_50:
      nrmse: 0.462
      rmse_x_mm: 0.423
      rmse_theta_mrad: 2.51
      chattering_per_s: 4.31
      failed: 0%

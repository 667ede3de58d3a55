# residual_ppo_phi1.25_12m: the kept runs, weights only. Written by `python -m experiments.registry`;
# headline: means over the held-out test seeds (test_50: docs/learned.md, test_200:
# docs/learned_test200.md): nRMSE, RMSE x [mm], RMSE theta [mrad], chattering [1/s], failed.
family: residual_ppo_phi1.25_12m
runs:
- path: experiments/runs/residual_ppo_phi1.25_12m/seed_0
  sha256: 7c80be32ddcec4c14d35edc3d3204f934fa2493a13d7061f577918f7513fb274
  command: pipe-robot train --algo ppo --env residual --scenario randomized --out runs/phi1.25_12m/seed_0 --seed 0 --timesteps
    12000000 --residual-scale 1.0 --residual-cutoff 10.0 --residual-filter-order 1 --residual-variation-weight 0.5 --chattering-ratio-weight
    0.0 --estimator-bandwidth 25.0 --estimator observer --base-gains experiments/levers/base_phi_x1.25.yaml --boundary-layer-hold
    1 --gain-range 3.0 --opponent antsmc_ndo --amplitude 45.0 1.3 --rate 4500.0 130.0 --decision-period 5 --reward-scale 0.0007
    0.005 --smoothness-weight 8.0 --quadratic-weight 0.0 --torque-variation-weight 0.0 --caps-temporal-weight 0.0 --caps-spatial-weight
    0.05 --caps-spatial-std 0.05 --history 1 --normalize --eval-freq 500000 --eval-episodes 5 --checkpoint-freq 500000 --no-progress
    --device cpu
  headline:
    test_50:
      nrmse: 0.471
      rmse_x_mm: 0.426
      rmse_theta_mrad: 2.57
      chattering_per_s: 4.31
      failed: 0%
- path: experiments/runs/residual_ppo_phi1.25_12m/seed_1
  sha256: 5fc826b0ab86a0f1330fad4de5b5856d96a3eff789c2c12817cf7a093e5ca6e4
  command: pipe-robot train --algo ppo --env residual --scenario randomized --out runs/phi1.25_12m/seed_1 --seed 1 --timesteps
    12000000 --residual-scale 1.0 --residual-cutoff 10.0 --residual-filter-order 1 --residual-variation-weight 0.5 --chattering-ratio-weight
    0.0 --estimator-bandwidth 25.0 --estimator observer --base-gains experiments/levers/base_phi_x1.25.yaml --boundary-layer-hold
    1 --gain-range 3.0 --opponent antsmc_ndo --amplitude 45.0 1.3 --rate 4500.0 130.0 --decision-period 5 --reward-scale 0.0007
    0.005 --smoothness-weight 8.0 --quadratic-weight 0.0 --torque-variation-weight 0.0 --caps-temporal-weight 0.0 --caps-spatial-weight
    0.05 --caps-spatial-std 0.05 --history 1 --normalize --eval-freq 500000 --eval-episodes 5 --checkpoint-freq 500000 --no-progress
    --device cpu
  headline:
    test_50:
      nrmse: 0.466
      rmse_x_mm: 0.403
      rmse_theta_mrad: 2.64
      chattering_per_s: 4.22
      failed: 0%
- path: experiments/runs/residual_ppo_phi1.25_12m/seed_2
  sha256: 5f4f1ebf2baa915df68b9d5a96c6c2c037402b7c4dc05b7f53ab069418ad9335
  command: pipe-robot train --algo ppo --env residual --scenario randomized --out runs/phi1.25_12m/seed_2 --seed 2 --timesteps
    12000000 --residual-scale 1.0 --residual-cutoff 10.0 --residual-filter-order 1 --residual-variation-weight 0.5 --chattering-ratio-weight
    0.0 --estimator-bandwidth 25.0 --estimator observer --base-gains experiments/levers/base_phi_x1.25.yaml --boundary-layer-hold
    1 --gain-range 3.0 --opponent antsmc_ndo --amplitude 45.0 1.3 --rate 4500.0 130.0 --decision-period 5 --reward-scale 0.0007
    0.005 --smoothness-weight 8.0 --quadratic-weight 0.0 --torque-variation-weight 0.0 --caps-temporal-weight 0.0 --caps-spatial-weight
    0.05 --caps-spatial-std 0.05 --history 1 --normalize --eval-freq 500000 --eval-episodes 5 --checkpoint-freq 500000 --no-progress
    --device cpu
  headline:
    test_50:
      nrmse: 0.466
      rmse_x_mm: 0.417
      rmse_theta_mrad: 2.57
      chattering_per_s: 4.28
      failed: 0%
- path: experiments/runs/residual_ppo_phi1.25_12m/seed_3
  sha256: 81842941bc767a9abd2ad87a1016e16e124d35778434e5b94828725e227defa5
  command: pipe-robot train --algo ppo --env residual --scenario randomized --out runs/phi1.25_12m/seed_3 --seed 3 --timesteps
    12000000 --residual-scale 1.0 --residual-cutoff 10.0 --residual-filter-order 1 --residual-variation-weight 0.5 --chattering-ratio-weight
    0.0 --estimator-bandwidth 25.0 --estimator observer --base-gains experiments/levers/base_phi_x1.25.yaml --boundary-layer-hold
    1 --gain-range 3.0 --opponent antsmc_ndo --amplitude 45.0 1.3 --rate 4500.0 130.0 --decision-period 5 --reward-scale 0.0007
    0.005 --smoothness-weight 8.0 --quadratic-weight 0.0 --torque-variation-weight 0.0 --caps-temporal-weight 0.0 --caps-spatial-weight
    0.05 --caps-spatial-std 0.05 --history 1 --normalize --eval-freq 500000 --eval-episodes 5 --checkpoint-freq 500000 --no-progress
    --device cpu
  headline:
    test_50:
      nrmse: 0.478
      rmse_x_mm: 0.417
      rmse_theta_mrad: 2.69
      chattering_per_s: 4.34
      failed: 0%
- path: experiments/runs/residual_ppo_phi1.25_12m/seed_4
  sha256: f8d444f83314a269aa7eb189e8aab14c0a42b024fac0350e1b3ea00eb2dfd496
  command: pipe-robot train --algo ppo --env residual --scenario randomized --out runs/phi1.25_12m/seed_4 --seed 4 --timesteps
    12000000 --residual-scale 1.0 --residual-cutoff 10.0 --residual-filter-order 1 --residual-variation-weight 0.5 --chattering-ratio-weight
    0.0 --estimator-bandwidth 25.0 --estimator observer --base-gains experiments/levers/base_phi_x1.25.yaml --boundary-layer-hold
    1 --gain-range 3.0 --opponent antsmc_ndo --amplitude 45.0 1.3 --rate 4500.0 130.0 --decision-period 5 --reward-scale 0.0007
    0.005 --smoothness-weight 8.0 --quadratic-weight 0.0 --torque-variation-weight 0.0 --caps-temporal-weight 0.0 --caps-spatial-weight
    0.05 --caps-spatial-std 0.05 --history 1 --normalize --eval-freq 500000 --eval-episodes 5 --checkpoint-freq 500000 --no-progress
    --device cpu
  headline:
    test_50:
      nrmse: 0.476
      rmse_x_mm: 0.427
      rmse_theta_mrad: 2.62
      chattering_per_s: 4.4
      failed: 0%
- path: experiments/runs/residual_ppo_phi1.25_12m/seed_5
  sha256: 06fbe79856381f49cf747c02dca1250c1210367a849f94cb2401f7003df576df
  command: pipe-robot train --algo ppo --env residual --scenario randomized --out runs/phi1.25_12m/seed_5 --seed 5 --timesteps
    12000000 --residual-scale 1.0 --residual-cutoff 10.0 --residual-filter-order 1 --residual-variation-weight 0.5 --chattering-ratio-weight
    0.0 --estimator-bandwidth 25.0 --estimator observer --base-gains experiments/levers/base_phi_x1.25.yaml --boundary-layer-hold
    1 --gain-range 3.0 --opponent antsmc_ndo --amplitude 45.0 1.3 --rate 4500.0 130.0 --decision-period 5 --reward-scale 0.0007
    0.005 --smoothness-weight 8.0 --quadratic-weight 0.0 --torque-variation-weight 0.0 --caps-temporal-weight 0.0 --caps-spatial-weight
    0.05 --caps-spatial-std 0.05 --history 1 --normalize --eval-freq 500000 --eval-episodes 5 --checkpoint-freq 500000 --no-progress
    --device cpu
  headline:
    test_50:
      nrmse: 0.484
      rmse_x_mm: 0.426
      rmse_theta_mrad: 2.71
      chattering_per_s: 4.4
      failed: 0%
- path: experiments/runs/residual_ppo_phi1.25_12m/seed_6
  sha256: d6cac6c8af70d01c21559e6d033f199741987f0204b9a674735dbbcf80ee6793
  command: pipe-robot train --algo ppo --env residual --scenario randomized --out runs/phi1.25_12m/seed_6 --seed 6 --timesteps
    12000000 --residual-scale 1.0 --residual-cutoff 10.0 --residual-filter-order 1 --residual-variation-weight 0.5 --chattering-ratio-weight
    0.0 --estimator-bandwidth 25.0 --estimator observer --base-gains experiments/levers/base_phi_x1.25.yaml --boundary-layer-hold
    1 --gain-range 3.0 --opponent antsmc_ndo --amplitude 45.0 1.3 --rate 4500.0 130.0 --decision-period 5 --reward-scale 0.0007
    0.005 --smoothness-weight 8.0 --quadratic-weight 0.0 --torque-variation-weight 0.0 --caps-temporal-weight 0.0 --caps-spatial-weight
    0.05 --caps-spatial-std 0.05 --history 1 --normalize --eval-freq 500000 --eval-episodes 5 --checkpoint-freq 500000 --no-progress
    --device cpu
  headline:
    test_50:
      nrmse: 0.481
      rmse_x_mm: 0.431
      rmse_theta_mrad: 2.66
      chattering_per_s: 4.29
      failed: 0%
- path: experiments/runs/residual_ppo_phi1.25_12m/seed_7
  sha256: f3184d40344c35e9b0456f6f6f0f11efa968aa9bc24d19edcc1e1f56d8dcba97
  command: pipe-robot train --algo ppo --env residual --scenario randomized --out runs/phi1.25_12m/seed_7 --seed 7 --timesteps
    12000000 --residual-scale 1.0 --residual-cutoff 10.0 --residual-filter-order 1 --residual-variation-weight 0.5 --chattering-ratio-weight
    0.0 --estimator-bandwidth 25.0 --estimator observer --base-gains experiments/levers/base_phi_x1.25.yaml --boundary-layer-hold
    1 --gain-range 3.0 --opponent antsmc_ndo --amplitude 45.0 1.3 --rate 4500.0 130.0 --decision-period 5 --reward-scale 0.0007
    0.005 --smoothness-weight 8.0 --quadratic-weight 0.0 --torque-variation-weight 0.0 --caps-temporal-weight 0.0 --caps-spatial-weight
    0.05 --caps-spatial-std 0.05 --history 1 --normalize --eval-freq 500000 --eval-episodes 5 --checkpoint-freq 500000 --no-progress
    --device cpu
  headline:
    test_50:
      nrmse: 0.474
      rmse_x_mm: 0.409
      rmse_theta_mrad: 2.7
      chattering_per_s: 4.39
      failed: 0%
- path: experiments/runs/residual_ppo_phi1.25_12m/seed_8
  sha256: ea23796627e08bc44325fadc756acba8c34d77dcf27109375e511a48477df6e7
  command: pipe-robot train --algo ppo --env residual --scenario randomized --out runs/phi1.25_12m/seed_8 --seed 8 --timesteps
    12000000 --residual-scale 1.0 --residual-cutoff 10.0 --residual-filter-order 1 --residual-variation-weight 0.5 --chattering-ratio-weight
    0.0 --estimator-bandwidth 25.0 --estimator observer --base-gains experiments/levers/base_phi_x1.25.yaml --boundary-layer-hold
    1 --gain-range 3.0 --opponent antsmc_ndo --amplitude 45.0 1.3 --rate 4500.0 130.0 --decision-period 5 --reward-scale 0.0007
    0.005 --smoothness-weight 8.0 --quadratic-weight 0.0 --torque-variation-weight 0.0 --caps-temporal-weight 0.0 --caps-spatial-weight
    0.05 --caps-spatial-std 0.05 --history 1 --normalize --eval-freq 500000 --eval-episodes 5 --checkpoint-freq 500000 --no-progress
    --device cpu
  headline:
    test_50:
      nrmse: 0.478
      rmse_x_mm: 0.422
      rmse_theta_mrad: 2.67
      chattering_per_s: 4.4
      failed: 0%
- path: experiments/runs/residual_ppo_phi1.25_12m/seed_9
  sha256: b252940fc6ea3139c9ca46f81c580cd50c8eac442bb027bfdae5fb30b81baa5d
  command: pipe-robot train --algo ppo --env residual --scenario randomized --out runs/phi1.25_12m/seed_9 --seed 9 --timesteps
    12000000 --residual-scale 1.0 --residual-cutoff 10.0 --residual-filter-order 1 --residual-variation-weight 0.5 --chattering-ratio-weight
    0.0 --estimator-bandwidth 25.0 --estimator observer --base-gains experiments/levers/base_phi_x1.25.yaml --boundary-layer-hold
    1 --gain-range 3.0 --opponent antsmc_ndo --amplitude 45.0 1.3 --rate 4500.0 130.0 --decision-period 5 --reward-scale 0.0007
    0.005 --smoothness-weight 8.0 --quadratic-weight 0.0 --torque-variation-weight 0.0 --caps-temporal-weight 0.0 --caps-spatial-weight
    0.05 --caps-spatial-std 0.05 --history 1 --normalize --eval-freq 500000 --eval-episodes 5 --checkpoint-freq 500000 --no-progress
    --device cpu
  headline:
    test_50:
      nrmse: 0.477
      rmse_x_mm: 0.435
      rmse_theta_mrad: 2.6
      chattering_per_s: 4.32
      failed: 0%
- path: experiments/runs/residual_ppo_phi1.25_12m/seed_10
  sha256: 0647abe9123f06930e45cbbce8be9fff706fb02c3cf7dea4507f4eb5a2c86abb
  command: pipe-robot train --algo ppo --env residual --scenario randomized --out runs/phi1.25_12m/seed_10 --seed 10 --timesteps
    12000000 --residual-scale 1.0 --residual-cutoff 10.0 --residual-filter-order 1 --residual-variation-weight 0.5 --chattering-ratio-weight
    0.0 --estimator-bandwidth 25.0 --estimator observer --base-gains experiments/levers/base_phi_x1.25.yaml --boundary-layer-hold
    1 --gain-range 3.0 --opponent antsmc_ndo --amplitude 45.0 1.3 --rate 4500.0 130.0 --decision-period 5 --reward-scale 0.0007
    0.005 --smoothness-weight 8.0 --quadratic-weight 0.0 --torque-variation-weight 0.0 --caps-temporal-weight 0.0 --caps-spatial-weight
    0.05 --caps-spatial-std 0.05 --history 1 --normalize --eval-freq 500000 --eval-episodes 5 --checkpoint-freq 500000 --no-progress
    --device cpu
  headline:
    test_50:
      nrmse: 0.474
      rmse_x_mm: 0.42
      rmse_theta_mrad: 2.64
      chattering_per_s: 4.44
      failed: 0%
- path: experiments/runs/residual_ppo_phi1.25_12m/seed_11
  sha256: e5dc5bc6790f92884a2b40a278e50792dbb572ec33a4f687651fb1230dc2192a
  command: pipe-robot train --algo ppo --env residual --scenario randomized --out runs/phi1.25_12m/seed_11 --seed 11 --timesteps
    12000000 --residual-scale 1.0 --residual-cutoff 10.0 --residual-filter-order 1 --residual-variation-weight 0.5 --chattering-ratio-weight
    0.0 --estimator-bandwidth 25.0 --estimator observer --base-gains experiments/levers/base_phi_x1.25.yaml --boundary-layer-hold
    1 --gain-range 3.0 --opponent antsmc_ndo --amplitude 45.0 1.3 --rate 4500.0 130.0 --decision-period 5 --reward-scale 0.0007
    0.005 --smoothness-weight 8.0 --quadratic-weight 0.0 --torque-variation-weight 0.0 --caps-temporal-weight 0.0 --caps-spatial-weight
    0.05 --caps-spatial-std 0.05 --history 1 --normalize --eval-freq 500000 --eval-episodes 5 --checkpoint-freq 500000 --no-progress
    --device cpu
  headline:
    test_50:
      nrmse: 0.477
      rmse_x_mm: 0.439
      rmse_theta_mrad: 2.58
      chattering_per_s: 4.35
      failed: 0%
- path: experiments/runs/residual_ppo_phi1.25_12m/seed_12
  sha256: 6a13d9923f06e86ddb85093bff5ed93ac16b5ed0c0c63933a2bd5b99b5889085
  command: pipe-robot train --algo ppo --env residual --scenario randomized --out runs/phi1.25_12m/seed_12 --seed 12 --timesteps
    12000000 --residual-scale 1.0 --residual-cutoff 10.0 --residual-filter-order 1 --residual-variation-weight 0.5 --chattering-ratio-weight
    0.0 --estimator-bandwidth 25.0 --estimator observer --base-gains experiments/levers/base_phi_x1.25.yaml --boundary-layer-hold
    1 --gain-range 3.0 --opponent antsmc_ndo --amplitude 45.0 1.3 --rate 4500.0 130.0 --decision-period 5 --reward-scale 0.0007
    0.005 --smoothness-weight 8.0 --quadratic-weight 0.0 --torque-variation-weight 0.0 --caps-temporal-weight 0.0 --caps-spatial-weight
    0.05 --caps-spatial-std 0.05 --history 1 --normalize --eval-freq 500000 --eval-episodes 5 --checkpoint-freq 500000 --no-progress
    --device cpu
  headline:
    test_50:
      nrmse: 0.481
      rmse_x_mm: 0.425
      rmse_theta_mrad: 2.68
      chattering_per_s: 4.51
      failed: 0%
- path: experiments/runs/residual_ppo_phi1.25_12m/seed_13
  sha256: 1d7f325148cb9d0f2b59d980d440b8ec5609b46bc368a673a2d4329bb7136c0b
  command: pipe-robot train --algo ppo --env residual --scenario randomized --out runs/phi1.25_12m/seed_13 --seed 13 --timesteps
    12000000 --residual-scale 1.0 --residual-cutoff 10.0 --residual-filter-order 1 --residual-variation-weight 0.5 --chattering-ratio-weight
    0.0 --estimator-bandwidth 25.0 --estimator observer --base-gains experiments/levers/base_phi_x1.25.yaml --boundary-layer-hold
    1 --gain-range 3.0 --opponent antsmc_ndo --amplitude 45.0 1.3 --rate 4500.0 130.0 --decision-period 5 --reward-scale 0.0007
    0.005 --smoothness-weight 8.0 --quadratic-weight 0.0 --torque-variation-weight 0.0 --caps-temporal-weight 0.0 --caps-spatial-weight
    0.05 --caps-spatial-std 0.05 --history 1 --normalize --eval-freq 500000 --eval-episodes 5 --checkpoint-freq 500000 --no-progress
    --device cpu
  headline:
    test_50:
      nrmse: 0.466
      rmse_x_mm: 0.418
      rmse_theta_mrad: 2.57
      chattering_per_s: 4.39
      failed: 0%
- path: experiments/runs/residual_ppo_phi1.25_12m/seed_14
  sha256: 76a71650a1ff70bcda79fb46be681d75a2fc9826fb0e3d15bc72e3602212b9ce
  command: pipe-robot train --algo ppo --env residual --scenario randomized --out runs/phi1.25_12m/seed_14 --seed 14 --timesteps
    12000000 --residual-scale 1.0 --residual-cutoff 10.0 --residual-filter-order 1 --residual-variation-weight 0.5 --chattering-ratio-weight
    0.0 --estimator-bandwidth 25.0 --estimator observer --base-gains experiments/levers/base_phi_x1.25.yaml --boundary-layer-hold
    1 --gain-range 3.0 --opponent antsmc_ndo --amplitude 45.0 1.3 --rate 4500.0 130.0 --decision-period 5 --reward-scale 0.0007
    0.005 --smoothness-weight 8.0 --quadratic-weight 0.0 --torque-variation-weight 0.0 --caps-temporal-weight 0.0 --caps-spatial-weight
    0.05 --caps-spatial-std 0.05 --history 1 --normalize --eval-freq 500000 --eval-episodes 5 --checkpoint-freq 500000 --no-progress
    --device cpu
  headline:
    test_50:
      nrmse: 0.47
      rmse_x_mm: 0.416
      rmse_theta_mrad: 2.62
      chattering_per_s: 4.29
      failed: 0%
- path: experiments/runs/residual_ppo_phi1.25_12m/seed_15
  sha256: 4540079d36bfba135c5d4f30f9d71de18c4ccb7a2221b9e0d3773d3e452bdd83
  command: pipe-robot train --algo ppo --env residual --scenario randomized --out runs/phi1.25_12m/seed_15 --seed 15 --timesteps
    12000000 --residual-scale 1.0 --residual-cutoff 10.0 --residual-filter-order 1 --residual-variation-weight 0.5 --chattering-ratio-weight
    0.0 --estimator-bandwidth 25.0 --estimator observer --base-gains experiments/levers/base_phi_x1.25.yaml --boundary-layer-hold
    1 --gain-range 3.0 --opponent antsmc_ndo --amplitude 45.0 1.3 --rate 4500.0 130.0 --decision-period 5 --reward-scale 0.0007
    0.005 --smoothness-weight 8.0 --quadratic-weight 0.0 --torque-variation-weight 0.0 --caps-temporal-weight 0.0 --caps-spatial-weight
    0.05 --caps-spatial-std 0.05 --history 1 --normalize --eval-freq 500000 --eval-episodes 5 --checkpoint-freq 500000 --no-progress
    --device cpu
  headline:
    test_50:
      nrmse: 0.49
      rmse_x_mm: 0.438
      rmse_theta_mrad: 2.71
      chattering_per_s: 4.33
      failed: 0%
- path: experiments/runs/residual_ppo_phi1.25_12m/seed_16
  sha256: a2464047b83858795519f13951933c48f254890411e47415cb8515db30cbfd49
  command: pipe-robot train --algo ppo --env residual --scenario randomized --out runs/phi1.25_12m/seed_16 --seed 16 --timesteps
    12000000 --residual-scale 1.0 --residual-cutoff 10.0 --residual-filter-order 1 --residual-variation-weight 0.5 --chattering-ratio-weight
    0.0 --estimator-bandwidth 25.0 --estimator observer --base-gains experiments/levers/base_phi_x1.25.yaml --boundary-layer-hold
    1 --gain-range 3.0 --opponent antsmc_ndo --amplitude 45.0 1.3 --rate 4500.0 130.0 --decision-period 5 --reward-scale 0.0007
    0.005 --smoothness-weight 8.0 --quadratic-weight 0.0 --torque-variation-weight 0.0 --caps-temporal-weight 0.0 --caps-spatial-weight
    0.05 --caps-spatial-std 0.05 --history 1 --normalize --eval-freq 500000 --eval-episodes 5 --checkpoint-freq 500000 --no-progress
    --device cpu
  headline:
    test_50:
      nrmse: 0.472
      rmse_x_mm: 0.422
      rmse_theta_mrad: 2.61
      chattering_per_s: 4.41
      failed: 0%
- path: experiments/runs/residual_ppo_phi1.25_12m/seed_17
  sha256: 06faaf27fd9b46a3fe15902ecddf2d1610ad597ec02c728a261f3ef4344437aa
  command: pipe-robot train --algo ppo --env residual --scenario randomized --out runs/phi1.25_12m/seed_17 --seed 17 --timesteps
    12000000 --residual-scale 1.0 --residual-cutoff 10.0 --residual-filter-order 1 --residual-variation-weight 0.5 --chattering-ratio-weight
    0.0 --estimator-bandwidth 25.0 --estimator observer --base-gains experiments/levers/base_phi_x1.25.yaml --boundary-layer-hold
    1 --gain-range 3.0 --opponent antsmc_ndo --amplitude 45.0 1.3 --rate 4500.0 130.0 --decision-period 5 --reward-scale 0.0007
    0.005 --smoothness-weight 8.0 --quadratic-weight 0.0 --torque-variation-weight 0.0 --caps-temporal-weight 0.0 --caps-spatial-weight
    0.05 --caps-spatial-std 0.05 --history 1 --normalize --eval-freq 500000 --eval-episodes 5 --checkpoint-freq 500000 --no-progress
    --device cpu
  headline:
    test_50:
      nrmse: 0.471
      rmse_x_mm: 0.416
      rmse_theta_mrad: 2.63
      chattering_per_s: 4.37
      failed: 0%
- path: experiments/runs/residual_ppo_phi1.25_12m/seed_18
  sha256: 8f83f8dfa03a058f0516f54fe690506fc9447b5ecede11968618f802982acecb
  command: pipe-robot train --algo ppo --env residual --scenario randomized --out runs/phi1.25_12m/seed_18 --seed 18 --timesteps
    12000000 --residual-scale 1.0 --residual-cutoff 10.0 --residual-filter-order 1 --residual-variation-weight 0.5 --chattering-ratio-weight
    0.0 --estimator-bandwidth 25.0 --estimator observer --base-gains experiments/levers/base_phi_x1.25.yaml --boundary-layer-hold
    1 --gain-range 3.0 --opponent antsmc_ndo --amplitude 45.0 1.3 --rate 4500.0 130.0 --decision-period 5 --reward-scale 0.0007
    0.005 --smoothness-weight 8.0 --quadratic-weight 0.0 --torque-variation-weight 0.0 --caps-temporal-weight 0.0 --caps-spatial-weight
    0.05 --caps-spatial-std 0.05 --history 1 --normalize --eval-freq 500000 --eval-episodes 5 --checkpoint-freq 500000 --no-progress
    --device cpu
  headline:
    test_50:
      nrmse: 0.474
      rmse_x_mm: 0.429
      rmse_theta_mrad: 2.6
      chattering_per_s: 4.38
      failed: 0%
- path: experiments/runs/residual_ppo_phi1.25_12m/seed_19
  sha256: ae4e01c57e0e73dd54d7ece348b9e30bfc149bfc66b496254799a3e267d27ad7
  command: pipe-robot train --algo ppo --env residual --scenario randomized --out runs/phi1.25_12m/seed_19 --seed 19 --timesteps
    12000000 --residual-scale 1.0 --residual-cutoff 10.0 --residual-filter-order 1 --residual-variation-weight 0.5 --chattering-ratio-weight
    0.0 --estimator-bandwidth 25.0 --estimator observer --base-gains experiments/levers/base_phi_x1.25.yaml --boundary-layer-hold
    1 --gain-range 3.0 --opponent antsmc_ndo --amplitude 45.0 1.3 --rate 4500.0 130.0 --decision-period 5 --reward-scale 0.0007
    0.005 --smoothness-weight 8.0 --quadratic-weight 0.0 --torque-variation-weight 0.0 --caps-temporal-weight 0.0 --caps-spatial-weight
    0.05 --caps-spatial-std 0.05 --history 1 --normalize --eval-freq 500000 --eval-episodes 5 --checkpoint-freq 500000 --no-progress
    --device cpu
  headline:
    test_50:
      nrmse: 0.465
      rmse_x_mm: 0.42
      rmse_theta_mrad: 2.55
      chattering_per_s: 4.44
      failed: 0%
- path: experiments/runs/residual_ppo_phi1.25_12m/seed_20
  sha256: 2e59f0b83bdd7c80cd753d3d8094edee6b3d16ac9d24023d7560140368a39280
  command: pipe-robot train --algo ppo --env residual --scenario randomized --out runs/phi1.25_12m/seed_20 --seed 20 --timesteps
    12000000 --residual-scale 1.0 --residual-cutoff 10.0 --residual-filter-order 1 --residual-variation-weight 0.5 --chattering-ratio-weight
    0.0 --estimator-bandwidth 25.0 --estimator observer --base-gains experiments/levers/base_phi_x1.25.yaml --boundary-layer-hold
    1 --gain-range 3.0 --opponent antsmc_ndo --amplitude 45.0 1.3 --rate 4500.0 130.0 --decision-period 5 --reward-scale 0.0007
    0.005 --smoothness-weight 8.0 --quadratic-weight 0.0 --torque-variation-weight 0.0 --caps-temporal-weight 0.0 --caps-spatial-weight
    0.05 --caps-spatial-std 0.05 --history 1 --normalize --eval-freq 500000 --eval-episodes 5 --checkpoint-freq 500000 --no-progress
    --device cpu
  headline:
    test_50:
      nrmse: 0.465
      rmse_x_mm: 0.42
      rmse_theta_mrad: 2.55
      chattering_per_s: 4.2
      failed: 0%
- path: experiments/runs/residual_ppo_phi1.25_12m/seed_21
  sha256: 46c262b1e95d8ba1c16802f2ec08aa347b7eac319d4fec577a8671e1665b62e8
  command: pipe-robot train --algo ppo --env residual --scenario randomized --out runs/phi1.25_12m/seed_21 --seed 21 --timesteps
    12000000 --residual-scale 1.0 --residual-cutoff 10.0 --residual-filter-order 1 --residual-variation-weight 0.5 --chattering-ratio-weight
    0.0 --estimator-bandwidth 25.0 --estimator observer --base-gains experiments/levers/base_phi_x1.25.yaml --boundary-layer-hold
    1 --gain-range 3.0 --opponent antsmc_ndo --amplitude 45.0 1.3 --rate 4500.0 130.0 --decision-period 5 --reward-scale 0.0007
    0.005 --smoothness-weight 8.0 --quadratic-weight 0.0 --torque-variation-weight 0.0 --caps-temporal-weight 0.0 --caps-spatial-weight
    0.05 --caps-spatial-std 0.05 --history 1 --normalize --eval-freq 500000 --eval-episodes 5 --checkpoint-freq 500000 --no-progress
    --device cpu
  headline:
    test_50:
      nrmse: 0.474
      rmse_x_mm: 0.427
      rmse_theta_mrad: 2.6
      chattering_per_s: 4.44
      failed: 0%
- path: experiments/runs/residual_ppo_phi1.25_12m/seed_22
  sha256: 579c24553b53758be6f17fc6c1aaff1fc21ce6be0ab31663aab420f3dc61c88e
  command: pipe-robot train --algo ppo --env residual --scenario randomized --out runs/phi1.25_12m/seed_22 --seed 22 --timesteps
    12000000 --residual-scale 1.0 --residual-cutoff 10.0 --residual-filter-order 1 --residual-variation-weight 0.5 --chattering-ratio-weight
    0.0 --estimator-bandwidth 25.0 --estimator observer --base-gains experiments/levers/base_phi_x1.25.yaml --boundary-layer-hold
    1 --gain-range 3.0 --opponent antsmc_ndo --amplitude 45.0 1.3 --rate 4500.0 130.0 --decision-period 5 --reward-scale 0.0007
    0.005 --smoothness-weight 8.0 --quadratic-weight 0.0 --torque-variation-weight 0.0 --caps-temporal-weight 0.0 --caps-spatial-weight
    0.05 --caps-spatial-std 0.05 --history 1 --normalize --eval-freq 500000 --eval-episodes 5 --checkpoint-freq 500000 --no-progress
    --device cpu
  headline:
    test_50:
      nrmse: 0.474
      rmse_x_mm: 0.431
      rmse_theta_mrad: 2.59
      chattering_per_s: 4.34
      failed: 0%
- path: experiments/runs/residual_ppo_phi1.25_12m/seed_23
  sha256: 24ac5d37b27adefa5c7418a090f60aad3bc02f35841955b11d708bf1159460d1
  command: pipe-robot train --algo ppo --env residual --scenario randomized --out runs/phi1.25_12m/seed_23 --seed 23 --timesteps
    12000000 --residual-scale 1.0 --residual-cutoff 10.0 --residual-filter-order 1 --residual-variation-weight 0.5 --chattering-ratio-weight
    0.0 --estimator-bandwidth 25.0 --estimator observer --base-gains experiments/levers/base_phi_x1.25.yaml --boundary-layer-hold
    1 --gain-range 3.0 --opponent antsmc_ndo --amplitude 45.0 1.3 --rate 4500.0 130.0 --decision-period 5 --reward-scale 0.0007
    0.005 --smoothness-weight 8.0 --quadratic-weight 0.0 --torque-variation-weight 0.0 --caps-temporal-weight 0.0 --caps-spatial-weight
    0.05 --caps-spatial-std 0.05 --history 1 --normalize --eval-freq 500000 --eval-episodes 5 --checkpoint-freq 500000 --no-progress
    --device cpu
  headline:
    test_50:
      nrmse: 0.478
      rmse_x_mm: 0.434
      rmse_theta_mrad: 2.61
      chattering_per_s: 4.3
      failed: 0%
- path: experiments/runs/residual_ppo_phi1.25_12m/seed_24
  sha256: c625759c61148b4295abbe4988be030b792c059fcf6ca559cd25cfec7fcdc14d
  command: pipe-robot train --algo ppo --env residual --scenario randomized --out runs/phi1.25_12m/seed_24 --seed 24 --timesteps
    12000000 --residual-scale 1.0 --residual-cutoff 10.0 --residual-filter-order 1 --residual-variation-weight 0.5 --chattering-ratio-weight
    0.0 --estimator-bandwidth 25.0 --estimator observer --base-gains experiments/levers/base_phi_x1.25.yaml --boundary-layer-hold
    1 --gain-range 3.0 --opponent antsmc_ndo --amplitude 45.0 1.3 --rate 4500.0 130.0 --decision-period 5 --reward-scale 0.0007
    0.005 --smoothness-weight 8.0 --quadratic-weight 0.0 --torque-variation-weight 0.0 --caps-temporal-weight 0.0 --caps-spatial-weight
    0.05 --caps-spatial-std 0.05 --history 1 --normalize --eval-freq 500000 --eval-episodes 5 --checkpoint-freq 500000 --no-progress
    --device cpu
  headline:
    test_50:
      nrmse: 0.469
      rmse_x_mm: 0.426
      rmse_theta_mrad: 2.56
      chattering_per_s: 4.43
      failed: 0%

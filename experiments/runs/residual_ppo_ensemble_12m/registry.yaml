# residual_ppo_ensemble_12m: the kept runs, weights only. Written by `python -m experiments.registry`;
# headline: means over the held-out test seeds (test_50: docs/learned.md, test_200:
# docs/learned_test200.md): nRMSE, RMSE x [mm], RMSE theta [mrad], chattering [1/s], failed.
family: residual_ppo_ensemble_12m
runs:
- path: experiments/runs/residual_ppo_ensemble_12m/ensemble_0
  sha256: af4186a305f2a81c0948b1ef6aad0ab0323d43e3686a6386a8babd66221a4dcc
  command: pipe-robot ensemble experiments/runs/residual_ppo_phi1.25_12m/seed_0 experiments/runs/residual_ppo_phi1.25_12m/seed_1
    experiments/runs/residual_ppo_phi1.25_12m/seed_2 experiments/runs/residual_ppo_phi1.25_12m/seed_3 experiments/runs/residual_ppo_phi1.25_12m/seed_4
    --out experiments/runs/residual_ppo_ensemble_12m/ensemble_0
  headline:
    test_50:
      nrmse: 0.469
      rmse_x_mm: 0.423
      rmse_theta_mrad: 2.57
      chattering_per_s: 4.25
      failed: 0%
    test_200:
      nrmse: 0.442
      rmse_x_mm: 0.347
      rmse_theta_mrad: 2.68
      chattering_per_s: 4.2
      failed: 0%
- path: experiments/runs/residual_ppo_ensemble_12m/ensemble_1
  sha256: 3d63dddf4a42fc6bc330a4b7e4bc94cb1689ca6198e0d764bfc8bf63c30dc8cd
  command: pipe-robot ensemble experiments/runs/residual_ppo_phi1.25_12m/seed_5 experiments/runs/residual_ppo_phi1.25_12m/seed_6
    experiments/runs/residual_ppo_phi1.25_12m/seed_7 experiments/runs/residual_ppo_phi1.25_12m/seed_8 experiments/runs/residual_ppo_phi1.25_12m/seed_9
    --out experiments/runs/residual_ppo_ensemble_12m/ensemble_1
  headline:
    test_50:
      nrmse: 0.468
      rmse_x_mm: 0.418
      rmse_theta_mrad: 2.59
      chattering_per_s: 4.3
      failed: 0%
    test_200:
      nrmse: 0.444
      rmse_x_mm: 0.346
      rmse_theta_mrad: 2.71
      chattering_per_s: 4.24
      failed: 0%
- path: experiments/runs/residual_ppo_ensemble_12m/ensemble_2
  sha256: 130998dcc2c23e4e18f0b20a9fdab95ccb6b606509dcdf88efb4d9af565e2452
  command: pipe-robot ensemble experiments/runs/residual_ppo_phi1.25_12m/seed_10 experiments/runs/residual_ppo_phi1.25_12m/seed_11
    experiments/runs/residual_ppo_phi1.25_12m/seed_12 experiments/runs/residual_ppo_phi1.25_12m/seed_13 experiments/runs/residual_ppo_phi1.25_12m/seed_14
    --out experiments/runs/residual_ppo_ensemble_12m/ensemble_2
  headline:
    test_50:
      nrmse: 0.462
      rmse_x_mm: 0.414
      rmse_theta_mrad: 2.55
      chattering_per_s: 4.33
      failed: 0%
    test_200:
      nrmse: 0.44
      rmse_x_mm: 0.343
      rmse_theta_mrad: 2.68
      chattering_per_s: 4.27
      failed: 0%
- path: experiments/runs/residual_ppo_ensemble_12m/ensemble_3
  sha256: 538005f5e1252f80740ed49b33015233586ab0259be0bf6abde46e6825569509
  command: pipe-robot ensemble experiments/runs/residual_ppo_phi1.25_12m/seed_15 experiments/runs/residual_ppo_phi1.25_12m/seed_16
    experiments/runs/residual_ppo_phi1.25_12m/seed_17 experiments/runs/residual_ppo_phi1.25_12m/seed_18 experiments/runs/residual_ppo_phi1.25_12m/seed_19
    --out experiments/runs/residual_ppo_ensemble_12m/ensemble_3
  headline:
    test_50:
      nrmse: 0.467
      rmse_x_mm: 0.418
      rmse_theta_mrad: 2.58
      chattering_per_s: 4.33
      failed: 0%
    test_200:
      nrmse: 0.441
      rmse_x_mm: 0.344
      rmse_theta_mrad: 2.69
      chattering_per_s: 4.26
      failed: 0%
- path: experiments/runs/residual_ppo_ensemble_12m/ensemble_4
  sha256: 8adc7cb8c3e407aa27d492720dab18fef90d99675de343764072cf6cf6eb1f56
  command: pipe-robot ensemble experiments/runs/residual_ppo_phi1.25_12m/seed_20 experiments/runs/residual_ppo_phi1.25_12m/seed_21
    experiments/runs/residual_ppo_phi1.25_12m/seed_22 experiments/runs/residual_ppo_phi1.25_12m/seed_23 experiments/runs/residual_ppo_phi1.25_12m/seed_24
    --out experiments/runs/residual_ppo_ensemble_12m/ensemble_4
  headline:
    test_50:
      nrmse: 0.462
      rmse_x_mm: 0.416
      rmse_theta_mrad: 2.54
      chattering_per_s: 4.26
      failed: 0%
    test_200:
      nrmse: 0.44
      rmse_x_mm: 0.347
      rmse_theta_mrad: 2.66
      chattering_per_s: 4.22
      failed: 0%

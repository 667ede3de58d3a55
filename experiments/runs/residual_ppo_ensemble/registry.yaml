# residual_ppo_ensemble: the kept runs, weights only. Written by `python -m experiments.registry`;
# headline: means over the held-out test seeds (test_50: docs/learned.md, test_200:
# docs/learned_test200.md): nRMSE, RMSE x [mm], RMSE theta [mrad], chattering [1/s], failed.
family: residual_ppo_ensemble
runs:
- path: experiments/runs/residual_ppo_ensemble/ensemble_0
  sha256: 9049b8d32ac33855f61a76534e61b9f2919464601cbb9887fcdc5181b397e62a
  command: pipe-robot ensemble experiments/runs/residual_ppo_phi1.25/seed_0 experiments/runs/residual_ppo_phi1.25/seed_1 experiments/runs/residual_ppo_phi1.25/seed_2
    experiments/runs/residual_ppo_phi1.25/seed_3 experiments/runs/residual_ppo_phi1.25/seed_4 --out experiments/runs/residual_ppo_ensemble/ensemble_0
  headline:
    test_50:
      nrmse: 0.466
      rmse_x_mm: 0.424
      rmse_theta_mrad: 2.54
      chattering_per_s: 4.32
      failed: 0%
    test_200:
      nrmse: 0.44
      rmse_x_mm: 0.349
      rmse_theta_mrad: 2.66
      chattering_per_s: 4.25
      failed: 0%
- path: experiments/runs/residual_ppo_ensemble/ensemble_1
  sha256: 7eb1edda49148b29cd3482da05933be6ea9c9a33118703cf85a41aeb92dc85fa
  command: pipe-robot ensemble experiments/runs/residual_ppo_phi1.25/seed_5 experiments/runs/residual_ppo_phi1.25/seed_6 experiments/runs/residual_ppo_phi1.25/seed_7
    experiments/runs/residual_ppo_phi1.25/seed_8 experiments/runs/residual_ppo_phi1.25/seed_9 --out experiments/runs/residual_ppo_ensemble/ensemble_1
  headline:
    test_50:
      nrmse: 0.469
      rmse_x_mm: 0.424
      rmse_theta_mrad: 2.57
      chattering_per_s: 4.44
      failed: 0%
    test_200:
      nrmse: 0.441
      rmse_x_mm: 0.345
      rmse_theta_mrad: 2.68
      chattering_per_s: 4.33
      failed: 0%
- path: experiments/runs/residual_ppo_ensemble/ensemble_2
  sha256: 600913ecc330f2183f58aadfbcae38c72b9bd5403cd11eaf29abc2877b00aec7
  command: pipe-robot ensemble experiments/runs/residual_ppo_phi1.25/seed_10 experiments/runs/residual_ppo_phi1.25/seed_11
    experiments/runs/residual_ppo_phi1.25/seed_12 experiments/runs/residual_ppo_phi1.25/seed_13 experiments/runs/residual_ppo_phi1.25/seed_14
    --out experiments/runs/residual_ppo_ensemble/ensemble_2
  headline:
    test_50:
      nrmse: 0.469
      rmse_x_mm: 0.427
      rmse_theta_mrad: 2.56
      chattering_per_s: 4.41
      failed: 0%
    test_200:
      nrmse: 0.442
      rmse_x_mm: 0.347
      rmse_theta_mrad: 2.68
      chattering_per_s: 4.32
      failed: 0%
- path: experiments/runs/residual_ppo_ensemble/ensemble_3
  sha256: cf03f8471e3ad99fc92c3dfc886f491ca094f0bb3cb8168b9b9fed1d167dd1be
  command: pipe-robot ensemble experiments/runs/residual_ppo_phi1.25/seed_15 experiments/runs/residual_ppo_phi1.25/seed_16
    experiments/runs/residual_ppo_phi1.25/seed_17 experiments/runs/residual_ppo_phi1.25/seed_18 experiments/runs/residual_ppo_phi1.25/seed_19
    --out experiments/runs/residual_ppo_ensemble/ensemble_3
  headline:
    test_50:
      nrmse: 0.471
      rmse_x_mm: 0.426
      rmse_theta_mrad: 2.58
      chattering_per_s: 4.34
      failed: 0%
    test_200:
      nrmse: 0.446
      rmse_x_mm: 0.349
      rmse_theta_mrad: 2.71
      chattering_per_s: 4.25
      failed: 0%
- path: experiments/runs/residual_ppo_ensemble/ensemble_4
  sha256: 8bf2f223f606bae661710ddb0c1f6042c78ce81868330c6e497e17b76cd9d46e
  command: pipe-robot ensemble experiments/runs/residual_ppo_phi1.25/seed_20 experiments/runs/residual_ppo_phi1.25/seed_21
    experiments/runs/residual_ppo_phi1.25/seed_22 experiments/runs/residual_ppo_phi1.25/seed_23 experiments/runs/residual_ppo_phi1.25/seed_24
    --out experiments/runs/residual_ppo_ensemble/ensemble_4
  headline:
    test_50:
      nrmse: 0.461
      rmse_x_mm: 0.416
      rmse_theta_mrad: 2.54
      chattering_per_s: 4.37
      failed: 0%
    test_200:
      nrmse: 0.439
      rmse_x_mm: 0.346
      rmse_theta_mrad: 2.66
      chattering_per_s: 4.29
      failed: 0%

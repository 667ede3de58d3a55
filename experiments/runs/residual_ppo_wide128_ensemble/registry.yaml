# residual_ppo_wide128_ensemble: the kept runs, weights only. Written by `python -m experiments.registry`;
# headline: means over the held-out test seeds (test_50: docs/learned.md, test_200:
# docs/learned_test200.md): nRMSE, RMSE x [mm], RMSE theta [mrad], chattering [1/s], failed.
family: residual_ppo_wide128_ensemble
runs:
- path: experiments/runs/residual_ppo_wide128_ensemble/ensemble_0
  sha256: 41f39ee83df6eb94f54d6aaff2f095199756d4511578c8fbe4a89fd8c6868bc1
  command: pipe-robot ensemble experiments/runs/residual_ppo_wide128/seed_0 experiments/runs/residual_ppo_wide128/seed_1 experiments/runs/residual_ppo_wide128/seed_2
    experiments/runs/residual_ppo_wide128/seed_3 experiments/runs/residual_ppo_wide128/seed_4 --out experiments/runs/residual_ppo_wide128_ensemble/ensemble_0
  headline:
    test_50:
      nrmse: 0.458
      rmse_x_mm: 0.401
      rmse_theta_mrad: 2.57
      chattering_per_s: 4.21
      failed: 0%
    test_200:
      nrmse: 0.439
      rmse_x_mm: 0.337
      rmse_theta_mrad: 2.7
      chattering_per_s: 4.16
      failed: 0%
- path: experiments/runs/residual_ppo_wide128_ensemble/ensemble_1
  sha256: 83b2cf875f7dae36854d6466e64866a90eafce419499afae48e61d738199bae4
  command: pipe-robot ensemble experiments/runs/residual_ppo_wide128/seed_5 experiments/runs/residual_ppo_wide128/seed_6 experiments/runs/residual_ppo_wide128/seed_7
    experiments/runs/residual_ppo_wide128/seed_8 experiments/runs/residual_ppo_wide128/seed_9 --out experiments/runs/residual_ppo_wide128_ensemble/ensemble_1
  headline:
    test_50:
      nrmse: 0.468
      rmse_x_mm: 0.419
      rmse_theta_mrad: 2.58
      chattering_per_s: 4.18
      failed: 0%
    test_200:
      nrmse: 0.446
      rmse_x_mm: 0.349
      rmse_theta_mrad: 2.71
      chattering_per_s: 4.13
      failed: 0%
- path: experiments/runs/residual_ppo_wide128_ensemble/ensemble_2
  sha256: 4f6e461b0cef10e22032ce7fff0b9cb3a7dd3c872b6817b9c0d83435c0a068e7
  command: pipe-robot ensemble experiments/runs/residual_ppo_wide128/seed_10 experiments/runs/residual_ppo_wide128/seed_11
    experiments/runs/residual_ppo_wide128/seed_12 experiments/runs/residual_ppo_wide128/seed_13 experiments/runs/residual_ppo_wide128/seed_14
    --out experiments/runs/residual_ppo_wide128_ensemble/ensemble_2
  headline:
    test_50:
      nrmse: 0.463
      rmse_x_mm: 0.399
      rmse_theta_mrad: 2.63
      chattering_per_s: 4.27
      failed: 0%
    test_200:
      nrmse: 0.446
      rmse_x_mm: 0.335
      rmse_theta_mrad: 2.78
      chattering_per_s: 4.22
      failed: 0%
- path: experiments/runs/residual_ppo_wide128_ensemble/ensemble_3
  sha256: f4abeecb05a1768bcf582dd4e3340c00346955d3eb13826b43554345ce5bcd8d
  command: pipe-robot ensemble experiments/runs/residual_ppo_wide128/seed_15 experiments/runs/residual_ppo_wide128/seed_16
    experiments/runs/residual_ppo_wide128/seed_17 experiments/runs/residual_ppo_wide128/seed_18 experiments/runs/residual_ppo_wide128/seed_19
    --out experiments/runs/residual_ppo_wide128_ensemble/ensemble_3
  headline:
    test_50:
      nrmse: 0.467
      rmse_x_mm: 0.424
      rmse_theta_mrad: 2.55
      chattering_per_s: 4.24
      failed: 0%
    test_200:
      nrmse: 0.439
      rmse_x_mm: 0.345
      rmse_theta_mrad: 2.66
      chattering_per_s: 4.18
      failed: 0%
- path: experiments/runs/residual_ppo_wide128_ensemble/ensemble_4
  sha256: 6bd79fe6f255158153c5a38c56b6dec7d718cc41f62fcc4b681f935ecd868a01
  command: pipe-robot ensemble experiments/runs/residual_ppo_wide128/seed_20 experiments/runs/residual_ppo_wide128/seed_21
    experiments/runs/residual_ppo_wide128/seed_22 experiments/runs/residual_ppo_wide128/seed_23 experiments/runs/residual_ppo_wide128/seed_24
    --out experiments/runs/residual_ppo_wide128_ensemble/ensemble_4
  headline:
    test_50:
      nrmse: 0.459
      rmse_x_mm: 0.415
      rmse_theta_mrad: 2.51
      chattering_per_s: 4.28
      failed: 0%
    test_200:
      nrmse: 0.435
      rmse_x_mm: 0.342
      rmse_theta_mrad: 2.64
      chattering_per_s: 4.21
      failed: 0%

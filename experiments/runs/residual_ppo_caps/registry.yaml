# residual_ppo_caps: the kept runs, weights only. Written by `python -m experiments.registry`;
# headline: means over the held-out test seeds (test_50: docs/learned.md, test_200:
# docs/learned_test200.md): nRMSE, RMSE x [mm], RMSE theta [mrad], chattering [1/s], failed.
family: residual_ppo_caps
runs:
- path: experiments/runs/residual_ppo_caps/seed_0
  sha256: 82b32d01773aeb1fad35612265de33e8c637db68874df0e604b2fdc563dca391
  command: pipe-robot train --algo ppo --env residual --scenario randomized --out runs/obs25_sw8_cs0.05/seed_0 --seed 0 --residual-scale
    1.0 --residual-cutoff 10.0 --residual-filter-order 1 --residual-variation-weight 0.5 --chattering-ratio-weight 0.0 --estimator-bandwidth
    25.0 --estimator observer --gain-range 3.0 --opponent antsmc_ndo --amplitude 45.0 1.3 --rate 4500.0 130.0 --decision-period
    5 --reward-scale 0.0007 0.005 --smoothness-weight 8.0 --quadratic-weight 0.0 --torque-variation-weight 0.0 --caps-temporal-weight
    0.0 --caps-spatial-weight 0.05 --caps-spatial-std 0.05 --history 1 --normalize --eval-freq 500000 --eval-episodes 5 --checkpoint-freq
    500000 --no-progress --device cpu
  headline:
    test_50:
      nrmse: 0.475
      rmse_x_mm: 0.422
      rmse_theta_mrad: 2.64
      chattering_per_s: 4.65
      failed: 0%
- path: experiments/runs/residual_ppo_caps/seed_1
  sha256: 5cb58c689f059033e9cec7eebdfa4ea9f8ed647c9846358690223d8a2bf80439
  command: pipe-robot train --algo ppo --env residual --scenario randomized --out runs/obs25_sw8_cs0.05/seed_1 --seed 1 --residual-scale
    1.0 --residual-cutoff 10.0 --residual-filter-order 1 --residual-variation-weight 0.5 --chattering-ratio-weight 0.0 --estimator-bandwidth
    25.0 --estimator observer --gain-range 3.0 --opponent antsmc_ndo --amplitude 45.0 1.3 --rate 4500.0 130.0 --decision-period
    5 --reward-scale 0.0007 0.005 --smoothness-weight 8.0 --quadratic-weight 0.0 --torque-variation-weight 0.0 --caps-temporal-weight
    0.0 --caps-spatial-weight 0.05 --caps-spatial-std 0.05 --history 1 --normalize --eval-freq 500000 --eval-episodes 5 --checkpoint-freq
    500000 --no-progress --device cpu
  headline:
    test_50:
      nrmse: 0.461
      rmse_x_mm: 0.424
      rmse_theta_mrad: 2.49
      chattering_per_s: 4.73
      failed: 0%
- path: experiments/runs/residual_ppo_caps/seed_2
  sha256: 4ce4f52bdc2f3c44dc80de47bf9a20f1c1a7bb9fce0a593abc1488376cd4134c
  command: pipe-robot train --algo ppo --env residual --scenario randomized --out runs/obs25_sw8_cs0.05/seed_2 --seed 2 --residual-scale
    1.0 --residual-cutoff 10.0 --residual-filter-order 1 --residual-variation-weight 0.5 --chattering-ratio-weight 0.0 --estimator-bandwidth
    25.0 --estimator observer --gain-range 3.0 --opponent antsmc_ndo --amplitude 45.0 1.3 --rate 4500.0 130.0 --decision-period
    5 --reward-scale 0.0007 0.005 --smoothness-weight 8.0 --quadratic-weight 0.0 --torque-variation-weight 0.0 --caps-temporal-weight
    0.0 --caps-spatial-weight 0.05 --caps-spatial-std 0.05 --history 1 --normalize --eval-freq 500000 --eval-episodes 5 --checkpoint-freq
    500000 --no-progress --device cpu
  headline:
    test_50:
      nrmse: 0.476
      rmse_x_mm: 0.427
      rmse_theta_mrad: 2.63
      chattering_per_s: 4.53
      failed: 0%
- path: experiments/runs/residual_ppo_caps/seed_3
  sha256: 214111d9f97b863058a7d87feca308415293b1892509fe0f3ec6870841eefd0f
  command: pipe-robot train --algo ppo --env residual --scenario randomized --out runs/obs25_sw8_cs0.05/seed_3 --seed 3 --residual-scale
    1.0 --residual-cutoff 10.0 --residual-filter-order 1 --residual-variation-weight 0.5 --chattering-ratio-weight 0.0 --estimator-bandwidth
    25.0 --estimator observer --gain-range 3.0 --opponent antsmc_ndo --amplitude 45.0 1.3 --rate 4500.0 130.0 --decision-period
    5 --reward-scale 0.0007 0.005 --smoothness-weight 8.0 --quadratic-weight 0.0 --torque-variation-weight 0.0 --caps-temporal-weight
    0.0 --caps-spatial-weight 0.05 --caps-spatial-std 0.05 --history 1 --normalize --eval-freq 500000 --eval-episodes 5 --checkpoint-freq
    500000 --no-progress --device cpu
  headline:
    test_50:
      nrmse: 0.469
      rmse_x_mm: 0.404
      rmse_theta_mrad: 2.67
      chattering_per_s: 4.66
      failed: 0%
- path: experiments/runs/residual_ppo_caps/seed_4
  sha256: b7c4e2d0b15524dda73a1ebacf4e35606d5de7e0b604bdc9a472b11381777f62
  command: pipe-robot train --algo ppo --env residual --scenario randomized --out runs/obs25_sw8_cs0.05/seed_4 --seed 4 --residual-scale
    1.0 --residual-cutoff 10.0 --residual-filter-order 1 --residual-variation-weight 0.5 --chattering-ratio-weight 0.0 --estimator-bandwidth
    25.0 --estimator observer --gain-range 3.0 --opponent antsmc_ndo --amplitude 45.0 1.3 --rate 4500.0 130.0 --decision-period
    5 --reward-scale 0.0007 0.005 --smoothness-weight 8.0 --quadratic-weight 0.0 --torque-variation-weight 0.0 --caps-temporal-weight
    0.0 --caps-spatial-weight 0.05 --caps-spatial-std 0.05 --history 1 --normalize --eval-freq 500000 --eval-episodes 5 --checkpoint-freq
    500000 --no-progress --device cpu
  headline:
    test_50:
      nrmse: 0.466
      rmse_x_mm: 0.42
      rmse_theta_mrad: 2.56
      chattering_per_s: 4.67
      failed: 0%

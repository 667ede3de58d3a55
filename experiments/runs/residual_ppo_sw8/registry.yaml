# residual_ppo_sw8: the kept runs, weights only. Written by `python -m experiments.registry`;
# headline: means over the held-out test seeds (test_50: docs/learned.md, test_200:
# docs/learned_test200.md): nRMSE, RMSE x [mm], RMSE theta [mrad], chattering [1/s], failed.
family: residual_ppo_sw8
runs:
- path: experiments/runs/residual_ppo_sw8/seed_0
  sha256: fa1c9150710f5af5046187b0ded589c9611555d384ae3585f5e416908864d835
  command: pipe-robot train --algo ppo --env residual --scenario randomized --out runs/obs25_sw8/seed_0 --seed 0 --residual-scale
    1.0 --residual-cutoff 10.0 --residual-filter-order 1 --residual-variation-weight 0.5 --chattering-ratio-weight 0.0 --estimator-bandwidth
    25.0 --estimator observer --gain-range 3.0 --opponent antsmc_ndo --amplitude 45.0 1.3 --rate 4500.0 130.0 --decision-period
    5 --reward-scale 0.0007 0.005 --smoothness-weight 8.0 --quadratic-weight 0.0 --torque-variation-weight 0.0 --caps-temporal-weight
    0.0 --caps-spatial-weight 0.0 --caps-spatial-std 0.05 --history 1 --normalize --eval-freq 500000 --eval-episodes 5 --checkpoint-freq
    500000 --no-progress --device cpu
  headline:
    test_50:
      nrmse: 0.465
      rmse_x_mm: 0.419
      rmse_theta_mrad: 2.56
      chattering_per_s: 5.11
      failed: 0%
- path: experiments/runs/residual_ppo_sw8/seed_1
  sha256: c1a943a174695134f51fcd4ab8bc8be7a0e72d6fd318fdd95928cce9dd2d40e3
  command: pipe-robot train --algo ppo --env residual --scenario randomized --out runs/obs25_sw8/seed_1 --seed 1 --residual-scale
    1.0 --residual-cutoff 10.0 --residual-filter-order 1 --residual-variation-weight 0.5 --chattering-ratio-weight 0.0 --estimator-bandwidth
    25.0 --estimator observer --gain-range 3.0 --opponent antsmc_ndo --amplitude 45.0 1.3 --rate 4500.0 130.0 --decision-period
    5 --reward-scale 0.0007 0.005 --smoothness-weight 8.0 --quadratic-weight 0.0 --torque-variation-weight 0.0 --caps-temporal-weight
    0.0 --caps-spatial-weight 0.0 --caps-spatial-std 0.05 --history 1 --normalize --eval-freq 500000 --eval-episodes 5 --checkpoint-freq
    500000 --no-progress --device cpu
  headline:
    test_50:
      nrmse: 0.463
      rmse_x_mm: 0.414
      rmse_theta_mrad: 2.56
      chattering_per_s: 4.74
      failed: 0%
- path: experiments/runs/residual_ppo_sw8/seed_2
  sha256: 9b89d450743552d49c131e58cf0cbd1661e558576b22d89fc88061d16cad4d2c
  command: pipe-robot train --algo ppo --env residual --scenario randomized --out runs/obs25_sw8/seed_2 --seed 2 --residual-scale
    1.0 --residual-cutoff 10.0 --residual-filter-order 1 --residual-variation-weight 0.5 --chattering-ratio-weight 0.0 --estimator-bandwidth
    25.0 --estimator observer --gain-range 3.0 --opponent antsmc_ndo --amplitude 45.0 1.3 --rate 4500.0 130.0 --decision-period
    5 --reward-scale 0.0007 0.005 --smoothness-weight 8.0 --quadratic-weight 0.0 --torque-variation-weight 0.0 --caps-temporal-weight
    0.0 --caps-spatial-weight 0.0 --caps-spatial-std 0.05 --history 1 --normalize --eval-freq 500000 --eval-episodes 5 --checkpoint-freq
    500000 --no-progress --device cpu
  headline:
    test_50:
      nrmse: 0.448
      rmse_x_mm: 0.399
      rmse_theta_mrad: 2.48
      chattering_per_s: 4.96
      failed: 0%
- path: experiments/runs/residual_ppo_sw8/seed_3
  sha256: 7bcc37dd3641aaf2fade336a99cbd4c208ed590c90ad019bc7ae8ab20e133fd8
  command: pipe-robot train --algo ppo --env residual --scenario randomized --out runs/obs25_sw8/seed_3 --seed 3 --residual-scale
    1.0 --residual-cutoff 10.0 --residual-filter-order 1 --residual-variation-weight 0.5 --chattering-ratio-weight 0.0 --estimator-bandwidth
    25.0 --estimator observer --gain-range 3.0 --opponent antsmc_ndo --amplitude 45.0 1.3 --rate 4500.0 130.0 --decision-period
    5 --reward-scale 0.0007 0.005 --smoothness-weight 8.0 --quadratic-weight 0.0 --torque-variation-weight 0.0 --caps-temporal-weight
    0.0 --caps-spatial-weight 0.0 --caps-spatial-std 0.05 --history 1 --normalize --eval-freq 500000 --eval-episodes 5 --checkpoint-freq
    500000 --no-progress --device cpu
  headline:
    test_50:
      nrmse: 0.459
      rmse_x_mm: 0.421
      rmse_theta_mrad: 2.48
      chattering_per_s: 5.12
      failed: 0%
- path: experiments/runs/residual_ppo_sw8/seed_4
  sha256: 283362e75d9b2a9171bc5507372b5473fef6e674fa4101a669df7fce5175b796
  command: pipe-robot train --algo ppo --env residual --scenario randomized --out runs/obs25_sw8/seed_4 --seed 4 --residual-scale
    1.0 --residual-cutoff 10.0 --residual-filter-order 1 --residual-variation-weight 0.5 --chattering-ratio-weight 0.0 --estimator-bandwidth
    25.0 --estimator observer --gain-range 3.0 --opponent antsmc_ndo --amplitude 45.0 1.3 --rate 4500.0 130.0 --decision-period
    5 --reward-scale 0.0007 0.005 --smoothness-weight 8.0 --quadratic-weight 0.0 --torque-variation-weight 0.0 --caps-temporal-weight
    0.0 --caps-spatial-weight 0.0 --caps-spatial-std 0.05 --history 1 --normalize --eval-freq 500000 --eval-episodes 5 --checkpoint-freq
    500000 --no-progress --device cpu
  headline:
    test_50:
      nrmse: 0.472
      rmse_x_mm: 0.429
      rmse_theta_mrad: 2.58
      chattering_per_s: 4.65
      failed: 0%

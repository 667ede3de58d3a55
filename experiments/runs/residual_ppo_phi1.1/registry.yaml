# residual_ppo_phi1.1: the kept runs, weights only. Written by `python -m experiments.registry`;
# headline: means over the held-out test seeds (test_50: docs/learned.md, test_200:
# docs/learned_test200.md): nRMSE, RMSE x [mm], RMSE theta [mrad], chattering [1/s], failed.
family: residual_ppo_phi1.1
runs:
- path: experiments/runs/residual_ppo_phi1.1/seed_0
  sha256: baf5bad7304f53d922f27fcb0c335dc01e64a8cc1ce440c937d3c1cd58fe788b
  command: pipe-robot train --algo ppo --env residual --scenario randomized --out runs/residual_ppo/seed_0 --seed 0 --residual-scale
    1.0 --residual-cutoff 10.0 --residual-filter-order 1 --residual-variation-weight 0.5 --chattering-ratio-weight 0.0 --estimator-bandwidth
    25.0 --estimator observer --base-gains experiments/levers/base_phi_x1.1.yaml --gain-range 3.0 --opponent antsmc_ndo --amplitude
    45.0 1.3 --rate 4500.0 130.0 --decision-period 5 --reward-scale 0.0007 0.005 --smoothness-weight 8.0 --quadratic-weight
    0.0 --torque-variation-weight 0.0 --caps-temporal-weight 0.0 --caps-spatial-weight 0.05 --caps-spatial-std 0.05 --history
    1 --normalize --eval-freq 500000 --eval-episodes 5 --checkpoint-freq 500000 --no-progress --device cpu
  headline:
    test_50:
      nrmse: 0.477
      rmse_x_mm: 0.432
      rmse_theta_mrad: 2.61
      chattering_per_s: 4.51
      failed: 0%
- path: experiments/runs/residual_ppo_phi1.1/seed_1
  sha256: a66304abe035c5c1092e3d7c82a63360bd962d42eb7db5d8cec23a5d55ea0a01
  command: pipe-robot train --algo ppo --env residual --scenario randomized --out runs/residual_ppo/seed_1 --seed 1 --residual-scale
    1.0 --residual-cutoff 10.0 --residual-filter-order 1 --residual-variation-weight 0.5 --chattering-ratio-weight 0.0 --estimator-bandwidth
    25.0 --estimator observer --base-gains experiments/levers/base_phi_x1.1.yaml --gain-range 3.0 --opponent antsmc_ndo --amplitude
    45.0 1.3 --rate 4500.0 130.0 --decision-period 5 --reward-scale 0.0007 0.005 --smoothness-weight 8.0 --quadratic-weight
    0.0 --torque-variation-weight 0.0 --caps-temporal-weight 0.0 --caps-spatial-weight 0.05 --caps-spatial-std 0.05 --history
    1 --normalize --eval-freq 500000 --eval-episodes 5 --checkpoint-freq 500000 --no-progress --device cpu
  headline:
    test_50:
      nrmse: 0.469
      rmse_x_mm: 0.433
      rmse_theta_mrad: 2.53
      chattering_per_s: 4.56
      failed: 0%
- path: experiments/runs/residual_ppo_phi1.1/seed_2
  sha256: 9b9a7ac2bc01f69905930fd5018c469312aec43fc10aaaeb29698854759652fc
  command: pipe-robot train --algo ppo --env residual --scenario randomized --out runs/residual_ppo/seed_2 --seed 2 --residual-scale
    1.0 --residual-cutoff 10.0 --residual-filter-order 1 --residual-variation-weight 0.5 --chattering-ratio-weight 0.0 --estimator-bandwidth
    25.0 --estimator observer --base-gains experiments/levers/base_phi_x1.1.yaml --gain-range 3.0 --opponent antsmc_ndo --amplitude
    45.0 1.3 --rate 4500.0 130.0 --decision-period 5 --reward-scale 0.0007 0.005 --smoothness-weight 8.0 --quadratic-weight
    0.0 --torque-variation-weight 0.0 --caps-temporal-weight 0.0 --caps-spatial-weight 0.05 --caps-spatial-std 0.05 --history
    1 --normalize --eval-freq 500000 --eval-episodes 5 --checkpoint-freq 500000 --no-progress --device cpu
  headline:
    test_50:
      nrmse: 0.478
      rmse_x_mm: 0.434
      rmse_theta_mrad: 2.61
      chattering_per_s: 4.42
      failed: 0%
- path: experiments/runs/residual_ppo_phi1.1/seed_3
  sha256: 25aaddfd32b618e05e552f997d158b89183ddbfce96b1ce64f4b60364024f4c5
  command: pipe-robot train --algo ppo --env residual --scenario randomized --out runs/residual_ppo/seed_3 --seed 3 --residual-scale
    1.0 --residual-cutoff 10.0 --residual-filter-order 1 --residual-variation-weight 0.5 --chattering-ratio-weight 0.0 --estimator-bandwidth
    25.0 --estimator observer --base-gains experiments/levers/base_phi_x1.1.yaml --gain-range 3.0 --opponent antsmc_ndo --amplitude
    45.0 1.3 --rate 4500.0 130.0 --decision-period 5 --reward-scale 0.0007 0.005 --smoothness-weight 8.0 --quadratic-weight
    0.0 --torque-variation-weight 0.0 --caps-temporal-weight 0.0 --caps-spatial-weight 0.05 --caps-spatial-std 0.05 --history
    1 --normalize --eval-freq 500000 --eval-episodes 5 --checkpoint-freq 500000 --no-progress --device cpu
  headline:
    test_50:
      nrmse: 0.485
      rmse_x_mm: 0.435
      rmse_theta_mrad: 2.67
      chattering_per_s: 4.55
      failed: 0%
- path: experiments/runs/residual_ppo_phi1.1/seed_4
  sha256: 5f8e0dfb5949eb44730d20f30e18e8c71beff01766e45b84f7c164b54576967c
  command: pipe-robot train --algo ppo --env residual --scenario randomized --out runs/residual_ppo/seed_4 --seed 4 --residual-scale
    1.0 --residual-cutoff 10.0 --residual-filter-order 1 --residual-variation-weight 0.5 --chattering-ratio-weight 0.0 --estimator-bandwidth
    25.0 --estimator observer --base-gains experiments/levers/base_phi_x1.1.yaml --gain-range 3.0 --opponent antsmc_ndo --amplitude
    45.0 1.3 --rate 4500.0 130.0 --decision-period 5 --reward-scale 0.0007 0.005 --smoothness-weight 8.0 --quadratic-weight
    0.0 --torque-variation-weight 0.0 --caps-temporal-weight 0.0 --caps-spatial-weight 0.05 --caps-spatial-std 0.05 --history
    1 --normalize --eval-freq 500000 --eval-episodes 5 --checkpoint-freq 500000 --no-progress --device cpu
  headline:
    test_50:
      nrmse: 0.473
      rmse_x_mm: 0.426
      rmse_theta_mrad: 2.6
      chattering_per_s: 4.5
      failed: 0%

# residual_ppo_phi1.1_caps0.02: the kept runs, weights only. Written by `python -m experiments.registry`;
# headline: means over the held-out test seeds (test_50: docs/learned.md, test_200:
# docs/learned_test200.md): nRMSE, RMSE x [mm], RMSE theta [mrad], chattering [1/s], failed.
family: residual_ppo_phi1.1_caps0.02
runs:
- path: experiments/runs/residual_ppo_phi1.1_caps0.02/seed_0
  sha256: 3900241d887fe0be043677ddbb657456a8414acc344dcd347c8fcd2669ffbc5b
  command: pipe-robot train --algo ppo --env residual --scenario randomized --out runs/phi1.1_cs0.02/seed_0 --seed 0 --residual-scale
    1.0 --residual-cutoff 10.0 --residual-filter-order 1 --residual-variation-weight 0.5 --chattering-ratio-weight 0.0 --estimator-bandwidth
    25.0 --estimator observer --base-gains experiments/levers/base_phi_x1.1.yaml --gain-range 3.0 --opponent antsmc_ndo --amplitude
    45.0 1.3 --rate 4500.0 130.0 --decision-period 5 --reward-scale 0.0007 0.005 --smoothness-weight 8.0 --quadratic-weight
    0.0 --torque-variation-weight 0.0 --caps-temporal-weight 0.0 --caps-spatial-weight 0.02 --caps-spatial-std 0.05 --history
    1 --normalize --eval-freq 500000 --eval-episodes 5 --checkpoint-freq 500000 --no-progress --device cpu
  headline:
    test_50:
      nrmse: 0.467
      rmse_x_mm: 0.421
      rmse_theta_mrad: 2.57
      chattering_per_s: 4.6
      failed: 0%
- path: experiments/runs/residual_ppo_phi1.1_caps0.02/seed_1
  sha256: bb82fd336a831ee492ebf30525b30672e420bfba826377c6abff701bba72575c
  command: pipe-robot train --algo ppo --env residual --scenario randomized --out runs/phi1.1_cs0.02/seed_1 --seed 1 --residual-scale
    1.0 --residual-cutoff 10.0 --residual-filter-order 1 --residual-variation-weight 0.5 --chattering-ratio-weight 0.0 --estimator-bandwidth
    25.0 --estimator observer --base-gains experiments/levers/base_phi_x1.1.yaml --gain-range 3.0 --opponent antsmc_ndo --amplitude
    45.0 1.3 --rate 4500.0 130.0 --decision-period 5 --reward-scale 0.0007 0.005 --smoothness-weight 8.0 --quadratic-weight
    0.0 --torque-variation-weight 0.0 --caps-temporal-weight 0.0 --caps-spatial-weight 0.02 --caps-spatial-std 0.05 --history
    1 --normalize --eval-freq 500000 --eval-episodes 5 --checkpoint-freq 500000 --no-progress --device cpu
  headline:
    test_50:
      nrmse: 0.462
      rmse_x_mm: 0.424
      rmse_theta_mrad: 2.5
      chattering_per_s: 4.67
      failed: 0%
- path: experiments/runs/residual_ppo_phi1.1_caps0.02/seed_2
  sha256: f5d9911d5bcde7a40dd4e55dfc25a76de9f81b2f0952cdbf675378435562e345
  command: pipe-robot train --algo ppo --env residual --scenario randomized --out runs/phi1.1_cs0.02/seed_2 --seed 2 --residual-scale
    1.0 --residual-cutoff 10.0 --residual-filter-order 1 --residual-variation-weight 0.5 --chattering-ratio-weight 0.0 --estimator-bandwidth
    25.0 --estimator observer --base-gains experiments/levers/base_phi_x1.1.yaml --gain-range 3.0 --opponent antsmc_ndo --amplitude
    45.0 1.3 --rate 4500.0 130.0 --decision-period 5 --reward-scale 0.0007 0.005 --smoothness-weight 8.0 --quadratic-weight
    0.0 --torque-variation-weight 0.0 --caps-temporal-weight 0.0 --caps-spatial-weight 0.02 --caps-spatial-std 0.05 --history
    1 --normalize --eval-freq 500000 --eval-episodes 5 --checkpoint-freq 500000 --no-progress --device cpu
  headline:
    test_50:
      nrmse: 0.469
      rmse_x_mm: 0.431
      rmse_theta_mrad: 2.54
      chattering_per_s: 4.44
      failed: 0%
- path: experiments/runs/residual_ppo_phi1.1_caps0.02/seed_3
  sha256: 849f817775e7de868a42ce26e3616a08e7ddf37675573c5bc9e312bfe515401b
  command: pipe-robot train --algo ppo --env residual --scenario randomized --out runs/phi1.1_cs0.02/seed_3 --seed 3 --residual-scale
    1.0 --residual-cutoff 10.0 --residual-filter-order 1 --residual-variation-weight 0.5 --chattering-ratio-weight 0.0 --estimator-bandwidth
    25.0 --estimator observer --base-gains experiments/levers/base_phi_x1.1.yaml --gain-range 3.0 --opponent antsmc_ndo --amplitude
    45.0 1.3 --rate 4500.0 130.0 --decision-period 5 --reward-scale 0.0007 0.005 --smoothness-weight 8.0 --quadratic-weight
    0.0 --torque-variation-weight 0.0 --caps-temporal-weight 0.0 --caps-spatial-weight 0.02 --caps-spatial-std 0.05 --history
    1 --normalize --eval-freq 500000 --eval-episodes 5 --checkpoint-freq 500000 --no-progress --device cpu
  headline:
    test_50:
      nrmse: 0.483
      rmse_x_mm: 0.43
      rmse_theta_mrad: 2.68
      chattering_per_s: 4.73
      failed: 0%
- path: experiments/runs/residual_ppo_phi1.1_caps0.02/seed_4
  sha256: 37bdfe595fce3a3d93900914560d770e458072b6d8eb2ca77a32caab19f1aab8
  command: pipe-robot train --algo ppo --env residual --scenario randomized --out runs/phi1.1_cs0.02/seed_4 --seed 4 --residual-scale
    1.0 --residual-cutoff 10.0 --residual-filter-order 1 --residual-variation-weight 0.5 --chattering-ratio-weight 0.0 --estimator-bandwidth
    25.0 --estimator observer --base-gains experiments/levers/base_phi_x1.1.yaml --gain-range 3.0 --opponent antsmc_ndo --amplitude
    45.0 1.3 --rate 4500.0 130.0 --decision-period 5 --reward-scale 0.0007 0.005 --smoothness-weight 8.0 --quadratic-weight
    0.0 --torque-variation-weight 0.0 --caps-temporal-weight 0.0 --caps-spatial-weight 0.02 --caps-spatial-std 0.05 --history
    1 --normalize --eval-freq 500000 --eval-episodes 5 --checkpoint-freq 500000 --no-progress --device cpu
  headline:
    test_50:
      nrmse: 0.473
      rmse_x_mm: 0.426
      rmse_theta_mrad: 2.6
      chattering_per_s: 4.61
      failed: 0%

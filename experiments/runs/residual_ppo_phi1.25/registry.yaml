# residual_ppo_phi1.25: the kept runs, weights only. Written by `python -m experiments.registry`;
# headline: means over the held-out test seeds (test_50: docs/learned.md, test_200:
# docs/learned_test200.md): nRMSE, RMSE x [mm], RMSE theta [mrad], chattering [1/s], failed.
family: residual_ppo_phi1.25
runs:
- path: experiments/runs/residual_ppo_phi1.25/seed_0
  sha256: 04202943f045d7e8ed04b8cdacf63251f4977ff5740e2fb082c2f977d64cec32
  command: pipe-robot train --algo ppo --env residual --scenario randomized --out runs/phi1.25/seed_0 --seed 0 --residual-scale
    1.0 --residual-cutoff 10.0 --residual-filter-order 1 --residual-variation-weight 0.5 --chattering-ratio-weight 0.0 --estimator-bandwidth
    25.0 --estimator observer --base-gains experiments/levers/base_phi_x1.25.yaml --gain-range 3.0 --opponent antsmc_ndo --amplitude
    45.0 1.3 --rate 4500.0 130.0 --decision-period 5 --reward-scale 0.0007 0.005 --smoothness-weight 8.0 --quadratic-weight
    0.0 --torque-variation-weight 0.0 --caps-temporal-weight 0.0 --caps-spatial-weight 0.05 --caps-spatial-std 0.05 --history
    1 --normalize --eval-freq 500000 --eval-episodes 5 --checkpoint-freq 500000 --no-progress --device cpu
  headline:
    test_50:
      nrmse: 0.48
      rmse_x_mm: 0.436
      rmse_theta_mrad: 2.62
      chattering_per_s: 4.39
      failed: 0%
- path: experiments/runs/residual_ppo_phi1.25/seed_1
  sha256: 689e14938e6f9c8808e77c342dca0af18c520443226010074054e7a9ddb165d1
  command: pipe-robot train --algo ppo --env residual --scenario randomized --out runs/phi1.25/seed_1 --seed 1 --residual-scale
    1.0 --residual-cutoff 10.0 --residual-filter-order 1 --residual-variation-weight 0.5 --chattering-ratio-weight 0.0 --estimator-bandwidth
    25.0 --estimator observer --base-gains experiments/levers/base_phi_x1.25.yaml --gain-range 3.0 --opponent antsmc_ndo --amplitude
    45.0 1.3 --rate 4500.0 130.0 --decision-period 5 --reward-scale 0.0007 0.005 --smoothness-weight 8.0 --quadratic-weight
    0.0 --torque-variation-weight 0.0 --caps-temporal-weight 0.0 --caps-spatial-weight 0.05 --caps-spatial-std 0.05 --history
    1 --normalize --eval-freq 500000 --eval-episodes 5 --checkpoint-freq 500000 --no-progress --device cpu
  headline:
    test_50:
      nrmse: 0.467
      rmse_x_mm: 0.431
      rmse_theta_mrad: 2.52
      chattering_per_s: 4.52
      failed: 0%
- path: experiments/runs/residual_ppo_phi1.25/seed_2
  sha256: b9705baebfb9dc069362d74ab8b4f9f525135199e33d1ce97172dc3883cea207
  command: pipe-robot train --algo ppo --env residual --scenario randomized --out runs/phi1.25/seed_2 --seed 2 --residual-scale
    1.0 --residual-cutoff 10.0 --residual-filter-order 1 --residual-variation-weight 0.5 --chattering-ratio-weight 0.0 --estimator-bandwidth
    25.0 --estimator observer --base-gains experiments/levers/base_phi_x1.25.yaml --gain-range 3.0 --opponent antsmc_ndo --amplitude
    45.0 1.3 --rate 4500.0 130.0 --decision-period 5 --reward-scale 0.0007 0.005 --smoothness-weight 8.0 --quadratic-weight
    0.0 --torque-variation-weight 0.0 --caps-temporal-weight 0.0 --caps-spatial-weight 0.05 --caps-spatial-std 0.05 --history
    1 --normalize --eval-freq 500000 --eval-episodes 5 --checkpoint-freq 500000 --no-progress --device cpu
  headline:
    test_50:
      nrmse: 0.47
      rmse_x_mm: 0.438
      rmse_theta_mrad: 2.51
      chattering_per_s: 4.32
      failed: 0%
- path: experiments/runs/residual_ppo_phi1.25/seed_3
  sha256: 6d9a991cdc0f798525a33aa2d09a77820d938bd95fa5472e1aa3d66ed0b65844
  command: pipe-robot train --algo ppo --env residual --scenario randomized --out runs/phi1.25/seed_3 --seed 3 --residual-scale
    1.0 --residual-cutoff 10.0 --residual-filter-order 1 --residual-variation-weight 0.5 --chattering-ratio-weight 0.0 --estimator-bandwidth
    25.0 --estimator observer --base-gains experiments/levers/base_phi_x1.25.yaml --gain-range 3.0 --opponent antsmc_ndo --amplitude
    45.0 1.3 --rate 4500.0 130.0 --decision-period 5 --reward-scale 0.0007 0.005 --smoothness-weight 8.0 --quadratic-weight
    0.0 --torque-variation-weight 0.0 --caps-temporal-weight 0.0 --caps-spatial-weight 0.05 --caps-spatial-std 0.05 --history
    1 --normalize --eval-freq 500000 --eval-episodes 5 --checkpoint-freq 500000 --no-progress --device cpu
  headline:
    test_50:
      nrmse: 0.474
      rmse_x_mm: 0.417
      rmse_theta_mrad: 2.66
      chattering_per_s: 4.39
      failed: 0%
- path: experiments/runs/residual_ppo_phi1.25/seed_4
  sha256: e10ca720e82dd08ed42da40ba47156c5d0c0b3aa5f691979758ed28f8b7c38cd
  command: pipe-robot train --algo ppo --env residual --scenario randomized --out runs/phi1.25/seed_4 --seed 4 --residual-scale
    1.0 --residual-cutoff 10.0 --residual-filter-order 1 --residual-variation-weight 0.5 --chattering-ratio-weight 0.0 --estimator-bandwidth
    25.0 --estimator observer --base-gains experiments/levers/base_phi_x1.25.yaml --gain-range 3.0 --opponent antsmc_ndo --amplitude
    45.0 1.3 --rate 4500.0 130.0 --decision-period 5 --reward-scale 0.0007 0.005 --smoothness-weight 8.0 --quadratic-weight
    0.0 --torque-variation-weight 0.0 --caps-temporal-weight 0.0 --caps-spatial-weight 0.05 --caps-spatial-std 0.05 --history
    1 --normalize --eval-freq 500000 --eval-episodes 5 --checkpoint-freq 500000 --no-progress --device cpu
  headline:
    test_50:
      nrmse: 0.476
      rmse_x_mm: 0.429
      rmse_theta_mrad: 2.61
      chattering_per_s: 4.44
      failed: 0%
- path: experiments/runs/residual_ppo_phi1.25/seed_5
  sha256: 47f39c296b8418cc6b3c611a2bb781d7efe8178bebf6c26b09cf8da3a19ee14b
  command: pipe-robot train --algo ppo --env residual --scenario randomized --out runs/phi1.25/seed_5 --seed 5 --residual-scale
    1.0 --residual-cutoff 10.0 --residual-filter-order 1 --residual-variation-weight 0.5 --chattering-ratio-weight 0.0 --estimator-bandwidth
    25.0 --estimator observer --base-gains experiments/levers/base_phi_x1.25.yaml --boundary-layer-hold 1 --gain-range 3.0
    --opponent antsmc_ndo --amplitude 45.0 1.3 --rate 4500.0 130.0 --decision-period 5 --reward-scale 0.0007 0.005 --smoothness-weight
    8.0 --quadratic-weight 0.0 --torque-variation-weight 0.0 --caps-temporal-weight 0.0 --caps-spatial-weight 0.05 --caps-spatial-std
    0.05 --history 1 --normalize --eval-freq 500000 --eval-episodes 5 --checkpoint-freq 500000 --no-progress --device cpu
  headline:
    test_50:
      nrmse: 0.486
      rmse_x_mm: 0.428
      rmse_theta_mrad: 2.72
      chattering_per_s: 4.5
      failed: 0%
- path: experiments/runs/residual_ppo_phi1.25/seed_6
  sha256: 7f62bc31f2d6ab77aaa5ea9c8d5a82d77a7e5b18bd2191476776da954661f5c7
  command: pipe-robot train --algo ppo --env residual --scenario randomized --out runs/phi1.25/seed_6 --seed 6 --residual-scale
    1.0 --residual-cutoff 10.0 --residual-filter-order 1 --residual-variation-weight 0.5 --chattering-ratio-weight 0.0 --estimator-bandwidth
    25.0 --estimator observer --base-gains experiments/levers/base_phi_x1.25.yaml --boundary-layer-hold 1 --gain-range 3.0
    --opponent antsmc_ndo --amplitude 45.0 1.3 --rate 4500.0 130.0 --decision-period 5 --reward-scale 0.0007 0.005 --smoothness-weight
    8.0 --quadratic-weight 0.0 --torque-variation-weight 0.0 --caps-temporal-weight 0.0 --caps-spatial-weight 0.05 --caps-spatial-std
    0.05 --history 1 --normalize --eval-freq 500000 --eval-episodes 5 --checkpoint-freq 500000 --no-progress --device cpu
  headline:
    test_50:
      nrmse: 0.464
      rmse_x_mm: 0.427
      rmse_theta_mrad: 2.51
      chattering_per_s: 4.52
      failed: 0%
- path: experiments/runs/residual_ppo_phi1.25/seed_7
  sha256: fd967b0b9bccf6ccabc3242d4a06e6a5f2257b67840e53ac53481706c05d5039
  command: pipe-robot train --algo ppo --env residual --scenario randomized --out runs/phi1.25/seed_7 --seed 7 --residual-scale
    1.0 --residual-cutoff 10.0 --residual-filter-order 1 --residual-variation-weight 0.5 --chattering-ratio-weight 0.0 --estimator-bandwidth
    25.0 --estimator observer --base-gains experiments/levers/base_phi_x1.25.yaml --boundary-layer-hold 1 --gain-range 3.0
    --opponent antsmc_ndo --amplitude 45.0 1.3 --rate 4500.0 130.0 --decision-period 5 --reward-scale 0.0007 0.005 --smoothness-weight
    8.0 --quadratic-weight 0.0 --torque-variation-weight 0.0 --caps-temporal-weight 0.0 --caps-spatial-weight 0.05 --caps-spatial-std
    0.05 --history 1 --normalize --eval-freq 500000 --eval-episodes 5 --checkpoint-freq 500000 --no-progress --device cpu
  headline:
    test_50:
      nrmse: 0.479
      rmse_x_mm: 0.437
      rmse_theta_mrad: 2.61
      chattering_per_s: 4.37
      failed: 0%
- path: experiments/runs/residual_ppo_phi1.25/seed_8
  sha256: e3d453691eda98d5bc11b01a9f8fab35a65d3fb461fbb6069502474565616bbf
  command: pipe-robot train --algo ppo --env residual --scenario randomized --out runs/phi1.25/seed_8 --seed 8 --residual-scale
    1.0 --residual-cutoff 10.0 --residual-filter-order 1 --residual-variation-weight 0.5 --chattering-ratio-weight 0.0 --estimator-bandwidth
    25.0 --estimator observer --base-gains experiments/levers/base_phi_x1.25.yaml --boundary-layer-hold 1 --gain-range 3.0
    --opponent antsmc_ndo --amplitude 45.0 1.3 --rate 4500.0 130.0 --decision-period 5 --reward-scale 0.0007 0.005 --smoothness-weight
    8.0 --quadratic-weight 0.0 --torque-variation-weight 0.0 --caps-temporal-weight 0.0 --caps-spatial-weight 0.05 --caps-spatial-std
    0.05 --history 1 --normalize --eval-freq 500000 --eval-episodes 5 --checkpoint-freq 500000 --no-progress --device cpu
  headline:
    test_50:
      nrmse: 0.473
      rmse_x_mm: 0.425
      rmse_theta_mrad: 2.6
      chattering_per_s: 4.53
      failed: 0%
- path: experiments/runs/residual_ppo_phi1.25/seed_9
  sha256: 3ac51a3d6e23ee184c7d672a35218ef835c1daa0e83c085c1fb4ce2b9a8a9f61
  command: pipe-robot train --algo ppo --env residual --scenario randomized --out runs/phi1.25/seed_9 --seed 9 --residual-scale
    1.0 --residual-cutoff 10.0 --residual-filter-order 1 --residual-variation-weight 0.5 --chattering-ratio-weight 0.0 --estimator-bandwidth
    25.0 --estimator observer --base-gains experiments/levers/base_phi_x1.25.yaml --boundary-layer-hold 1 --gain-range 3.0
    --opponent antsmc_ndo --amplitude 45.0 1.3 --rate 4500.0 130.0 --decision-period 5 --reward-scale 0.0007 0.005 --smoothness-weight
    8.0 --quadratic-weight 0.0 --torque-variation-weight 0.0 --caps-temporal-weight 0.0 --caps-spatial-weight 0.05 --caps-spatial-std
    0.05 --history 1 --normalize --eval-freq 500000 --eval-episodes 5 --checkpoint-freq 500000 --no-progress --device cpu
  headline:
    test_50:
      nrmse: 0.479
      rmse_x_mm: 0.433
      rmse_theta_mrad: 2.63
      chattering_per_s: 4.51
      failed: 0%
- path: experiments/runs/residual_ppo_phi1.25/seed_10
  sha256: 3de6c28ce7c64f5d12a5a0bab14994ff41e71e62afa77e0fd2bb2af6e3d19a66
  command: pipe-robot train --algo ppo --env residual --scenario randomized --out runs/phi1.25/seed_10 --seed 10 --residual-scale
    1.0 --residual-cutoff 10.0 --residual-filter-order 1 --residual-variation-weight 0.5 --chattering-ratio-weight 0.0 --estimator-bandwidth
    25.0 --estimator observer --base-gains experiments/levers/base_phi_x1.25.yaml --boundary-layer-hold 1 --gain-range 3.0
    --opponent antsmc_ndo --amplitude 45.0 1.3 --rate 4500.0 130.0 --decision-period 5 --reward-scale 0.0007 0.005 --smoothness-weight
    8.0 --quadratic-weight 0.0 --torque-variation-weight 0.0 --caps-temporal-weight 0.0 --caps-spatial-weight 0.05 --caps-spatial-std
    0.05 --history 1 --normalize --eval-freq 500000 --eval-episodes 5 --checkpoint-freq 500000 --no-progress --device cpu
  headline:
    test_50:
      nrmse: 0.478
      rmse_x_mm: 0.424
      rmse_theta_mrad: 2.66
      chattering_per_s: 4.59
      failed: 0%
- path: experiments/runs/residual_ppo_phi1.25/seed_11
  sha256: f5b109b33939e30588e1c2278bd253f71d5368143ed8b57e265549d7a9150d81
  command: pipe-robot train --algo ppo --env residual --scenario randomized --out runs/phi1.25/seed_11 --seed 11 --residual-scale
    1.0 --residual-cutoff 10.0 --residual-filter-order 1 --residual-variation-weight 0.5 --chattering-ratio-weight 0.0 --estimator-bandwidth
    25.0 --estimator observer --base-gains experiments/levers/base_phi_x1.25.yaml --boundary-layer-hold 1 --gain-range 3.0
    --opponent antsmc_ndo --amplitude 45.0 1.3 --rate 4500.0 130.0 --decision-period 5 --reward-scale 0.0007 0.005 --smoothness-weight
    8.0 --quadratic-weight 0.0 --torque-variation-weight 0.0 --caps-temporal-weight 0.0 --caps-spatial-weight 0.05 --caps-spatial-std
    0.05 --history 1 --normalize --eval-freq 500000 --eval-episodes 5 --checkpoint-freq 500000 --no-progress --device cpu
  headline:
    test_50:
      nrmse: 0.482
      rmse_x_mm: 0.43
      rmse_theta_mrad: 2.67
      chattering_per_s: 4.38
      failed: 0%
- path: experiments/runs/residual_ppo_phi1.25/seed_12
  sha256: cd29cd4770931340d6dd37f0fcb38e9e8ac53072fc67d7e4c1fbec900c784172
  command: pipe-robot train --algo ppo --env residual --scenario randomized --out runs/phi1.25/seed_12 --seed 12 --residual-scale
    1.0 --residual-cutoff 10.0 --residual-filter-order 1 --residual-variation-weight 0.5 --chattering-ratio-weight 0.0 --estimator-bandwidth
    25.0 --estimator observer --base-gains experiments/levers/base_phi_x1.25.yaml --boundary-layer-hold 1 --gain-range 3.0
    --opponent antsmc_ndo --amplitude 45.0 1.3 --rate 4500.0 130.0 --decision-period 5 --reward-scale 0.0007 0.005 --smoothness-weight
    8.0 --quadratic-weight 0.0 --torque-variation-weight 0.0 --caps-temporal-weight 0.0 --caps-spatial-weight 0.05 --caps-spatial-std
    0.05 --history 1 --normalize --eval-freq 500000 --eval-episodes 5 --checkpoint-freq 500000 --no-progress --device cpu
  headline:
    test_50:
      nrmse: 0.478
      rmse_x_mm: 0.425
      rmse_theta_mrad: 2.66
      chattering_per_s: 4.42
      failed: 0%
- path: experiments/runs/residual_ppo_phi1.25/seed_13
  sha256: e9b2a36cfaf89802127d06604de32dbbcd55b4353611f677c9d2af80bd487308
  command: pipe-robot train --algo ppo --env residual --scenario randomized --out runs/phi1.25/seed_13 --seed 13 --residual-scale
    1.0 --residual-cutoff 10.0 --residual-filter-order 1 --residual-variation-weight 0.5 --chattering-ratio-weight 0.0 --estimator-bandwidth
    25.0 --estimator observer --base-gains experiments/levers/base_phi_x1.25.yaml --boundary-layer-hold 1 --gain-range 3.0
    --opponent antsmc_ndo --amplitude 45.0 1.3 --rate 4500.0 130.0 --decision-period 5 --reward-scale 0.0007 0.005 --smoothness-weight
    8.0 --quadratic-weight 0.0 --torque-variation-weight 0.0 --caps-temporal-weight 0.0 --caps-spatial-weight 0.05 --caps-spatial-std
    0.05 --history 1 --normalize --eval-freq 500000 --eval-episodes 5 --checkpoint-freq 500000 --no-progress --device cpu
  headline:
    test_50:
      nrmse: 0.471
      rmse_x_mm: 0.433
      rmse_theta_mrad: 2.55
      chattering_per_s: 4.56
      failed: 0%
- path: experiments/runs/residual_ppo_phi1.25/seed_14
  sha256: 6b573428a9582de12b6eb426c142df814634500906daeb527dd5e241689d756c
  command: pipe-robot train --algo ppo --env residual --scenario randomized --out runs/phi1.25/seed_14 --seed 14 --residual-scale
    1.0 --residual-cutoff 10.0 --residual-filter-order 1 --residual-variation-weight 0.5 --chattering-ratio-weight 0.0 --estimator-bandwidth
    25.0 --estimator observer --base-gains experiments/levers/base_phi_x1.25.yaml --boundary-layer-hold 1 --gain-range 3.0
    --opponent antsmc_ndo --amplitude 45.0 1.3 --rate 4500.0 130.0 --decision-period 5 --reward-scale 0.0007 0.005 --smoothness-weight
    8.0 --quadratic-weight 0.0 --torque-variation-weight 0.0 --caps-temporal-weight 0.0 --caps-spatial-weight 0.05 --caps-spatial-std
    0.05 --history 1 --normalize --eval-freq 500000 --eval-episodes 5 --checkpoint-freq 500000 --no-progress --device cpu
  headline:
    test_50:
      nrmse: 0.457
      rmse_x_mm: 0.398
      rmse_theta_mrad: 2.58
      chattering_per_s: 4.44
      failed: 0%
- path: experiments/runs/residual_ppo_phi1.25/seed_15
  sha256: c152feb9aed389f82d3b046bc61a376820f6e1d98093e223c678a7bbf443a58e
  command: pipe-robot train --algo ppo --env residual --scenario randomized --out runs/phi1.25/seed_15 --seed 15 --residual-scale
    1.0 --residual-cutoff 10.0 --residual-filter-order 1 --residual-variation-weight 0.5 --chattering-ratio-weight 0.0 --estimator-bandwidth
    25.0 --estimator observer --base-gains experiments/levers/base_phi_x1.25.yaml --boundary-layer-hold 1 --gain-range 3.0
    --opponent antsmc_ndo --amplitude 45.0 1.3 --rate 4500.0 130.0 --decision-period 5 --reward-scale 0.0007 0.005 --smoothness-weight
    8.0 --quadratic-weight 0.0 --torque-variation-weight 0.0 --caps-temporal-weight 0.0 --caps-spatial-weight 0.05 --caps-spatial-std
    0.05 --history 1 --normalize --eval-freq 500000 --eval-episodes 5 --checkpoint-freq 500000 --no-progress --device cpu
  headline:
    test_50:
      nrmse: 0.479
      rmse_x_mm: 0.433
      rmse_theta_mrad: 2.62
      chattering_per_s: 4.38
      failed: 0%
- path: experiments/runs/residual_ppo_phi1.25/seed_16
  sha256: 0db5aa77101ee502ccef3720c976a5289c67b12feaf5f588b4cc7d14149df692
  command: pipe-robot train --algo ppo --env residual --scenario randomized --out runs/phi1.25/seed_16 --seed 16 --residual-scale
    1.0 --residual-cutoff 10.0 --residual-filter-order 1 --residual-variation-weight 0.5 --chattering-ratio-weight 0.0 --estimator-bandwidth
    25.0 --estimator observer --base-gains experiments/levers/base_phi_x1.25.yaml --boundary-layer-hold 1 --gain-range 3.0
    --opponent antsmc_ndo --amplitude 45.0 1.3 --rate 4500.0 130.0 --decision-period 5 --reward-scale 0.0007 0.005 --smoothness-weight
    8.0 --quadratic-weight 0.0 --torque-variation-weight 0.0 --caps-temporal-weight 0.0 --caps-spatial-weight 0.05 --caps-spatial-std
    0.05 --history 1 --normalize --eval-freq 500000 --eval-episodes 5 --checkpoint-freq 500000 --no-progress --device cpu
  headline:
    test_50:
      nrmse: 0.472
      rmse_x_mm: 0.431
      rmse_theta_mrad: 2.56
      chattering_per_s: 4.36
      failed: 0%
- path: experiments/runs/residual_ppo_phi1.25/seed_17
  sha256: ec3faae01cd78691bfc8704c7a10c75ce23eefb1e8ba7c845f78ea704e51f0ab
  command: pipe-robot train --algo ppo --env residual --scenario randomized --out runs/phi1.25/seed_17 --seed 17 --residual-scale
    1.0 --residual-cutoff 10.0 --residual-filter-order 1 --residual-variation-weight 0.5 --chattering-ratio-weight 0.0 --estimator-bandwidth
    25.0 --estimator observer --base-gains experiments/levers/base_phi_x1.25.yaml --boundary-layer-hold 1 --gain-range 3.0
    --opponent antsmc_ndo --amplitude 45.0 1.3 --rate 4500.0 130.0 --decision-period 5 --reward-scale 0.0007 0.005 --smoothness-weight
    8.0 --quadratic-weight 0.0 --torque-variation-weight 0.0 --caps-temporal-weight 0.0 --caps-spatial-weight 0.05 --caps-spatial-std
    0.05 --history 1 --normalize --eval-freq 500000 --eval-episodes 5 --checkpoint-freq 500000 --no-progress --device cpu
  headline:
    test_50:
      nrmse: 0.482
      rmse_x_mm: 0.427
      rmse_theta_mrad: 2.69
      chattering_per_s: 4.46
      failed: 0%
- path: experiments/runs/residual_ppo_phi1.25/seed_18
  sha256: 2ee7a59ef14a2c7ca0e2f62bf6042ebb8c40f6a5f74b5b368146294cb1c64f6b
  command: pipe-robot train --algo ppo --env residual --scenario randomized --out runs/phi1.25/seed_18 --seed 18 --residual-scale
    1.0 --residual-cutoff 10.0 --residual-filter-order 1 --residual-variation-weight 0.5 --chattering-ratio-weight 0.0 --estimator-bandwidth
    25.0 --estimator observer --base-gains experiments/levers/base_phi_x1.25.yaml --boundary-layer-hold 1 --gain-range 3.0
    --opponent antsmc_ndo --amplitude 45.0 1.3 --rate 4500.0 130.0 --decision-period 5 --reward-scale 0.0007 0.005 --smoothness-weight
    8.0 --quadratic-weight 0.0 --torque-variation-weight 0.0 --caps-temporal-weight 0.0 --caps-spatial-weight 0.05 --caps-spatial-std
    0.05 --history 1 --normalize --eval-freq 500000 --eval-episodes 5 --checkpoint-freq 500000 --no-progress --device cpu
  headline:
    test_50:
      nrmse: 0.485
      rmse_x_mm: 0.42
      rmse_theta_mrad: 2.75
      chattering_per_s: 4.41
      failed: 0%
- path: experiments/runs/residual_ppo_phi1.25/seed_19
  sha256: 6d7770f7415349aefe48e770aeb4ff062d4453e492cf8fe3207a4370ab0175d0
  command: pipe-robot train --algo ppo --env residual --scenario randomized --out runs/phi1.25/seed_19 --seed 19 --residual-scale
    1.0 --residual-cutoff 10.0 --residual-filter-order 1 --residual-variation-weight 0.5 --chattering-ratio-weight 0.0 --estimator-bandwidth
    25.0 --estimator observer --base-gains experiments/levers/base_phi_x1.25.yaml --boundary-layer-hold 1 --gain-range 3.0
    --opponent antsmc_ndo --amplitude 45.0 1.3 --rate 4500.0 130.0 --decision-period 5 --reward-scale 0.0007 0.005 --smoothness-weight
    8.0 --quadratic-weight 0.0 --torque-variation-weight 0.0 --caps-temporal-weight 0.0 --caps-spatial-weight 0.05 --caps-spatial-std
    0.05 --history 1 --normalize --eval-freq 500000 --eval-episodes 5 --checkpoint-freq 500000 --no-progress --device cpu
  headline:
    test_50:
      nrmse: 0.483
      rmse_x_mm: 0.432
      rmse_theta_mrad: 2.67
      chattering_per_s: 4.41
      failed: 0%
- path: experiments/runs/residual_ppo_phi1.25/seed_20
  sha256: 46eb0636d7afb66462f17ed31c1d66e670c69811bd4355c5ce08ed838ada5a4e
  command: pipe-robot train --algo ppo --env residual --scenario randomized --out runs/phi1.25/seed_20 --seed 20 --residual-scale
    1.0 --residual-cutoff 10.0 --residual-filter-order 1 --residual-variation-weight 0.5 --chattering-ratio-weight 0.0 --estimator-bandwidth
    25.0 --estimator observer --base-gains experiments/levers/base_phi_x1.25.yaml --boundary-layer-hold 1 --gain-range 3.0
    --opponent antsmc_ndo --amplitude 45.0 1.3 --rate 4500.0 130.0 --decision-period 5 --reward-scale 0.0007 0.005 --smoothness-weight
    8.0 --quadratic-weight 0.0 --torque-variation-weight 0.0 --caps-temporal-weight 0.0 --caps-spatial-weight 0.05 --caps-spatial-std
    0.05 --history 1 --normalize --eval-freq 500000 --eval-episodes 5 --checkpoint-freq 500000 --no-progress --device cpu
  headline:
    test_50:
      nrmse: 0.47
      rmse_x_mm: 0.439
      rmse_theta_mrad: 2.5
      chattering_per_s: 4.39
      failed: 0%
- path: experiments/runs/residual_ppo_phi1.25/seed_21
  sha256: c4b30bc350c15e0426b12f6c175cca29717dbb2214b313963d2bf73e960bb16c
  command: pipe-robot train --algo ppo --env residual --scenario randomized --out runs/phi1.25/seed_21 --seed 21 --residual-scale
    1.0 --residual-cutoff 10.0 --residual-filter-order 1 --residual-variation-weight 0.5 --chattering-ratio-weight 0.0 --estimator-bandwidth
    25.0 --estimator observer --base-gains experiments/levers/base_phi_x1.25.yaml --boundary-layer-hold 1 --gain-range 3.0
    --opponent antsmc_ndo --amplitude 45.0 1.3 --rate 4500.0 130.0 --decision-period 5 --reward-scale 0.0007 0.005 --smoothness-weight
    8.0 --quadratic-weight 0.0 --torque-variation-weight 0.0 --caps-temporal-weight 0.0 --caps-spatial-weight 0.05 --caps-spatial-std
    0.05 --history 1 --normalize --eval-freq 500000 --eval-episodes 5 --checkpoint-freq 500000 --no-progress --device cpu
  headline:
    test_50:
      nrmse: 0.471
      rmse_x_mm: 0.424
      rmse_theta_mrad: 2.59
      chattering_per_s: 4.47
      failed: 0%
- path: experiments/runs/residual_ppo_phi1.25/seed_22
  sha256: 8477c6d48e74b082474f72564f36a4a84c32011b947e58f40300309d0e675783
  command: pipe-robot train --algo ppo --env residual --scenario randomized --out runs/phi1.25/seed_22 --seed 22 --residual-scale
    1.0 --residual-cutoff 10.0 --residual-filter-order 1 --residual-variation-weight 0.5 --chattering-ratio-weight 0.0 --estimator-bandwidth
    25.0 --estimator observer --base-gains experiments/levers/base_phi_x1.25.yaml --boundary-layer-hold 1 --gain-range 3.0
    --opponent antsmc_ndo --amplitude 45.0 1.3 --rate 4500.0 130.0 --decision-period 5 --reward-scale 0.0007 0.005 --smoothness-weight
    8.0 --quadratic-weight 0.0 --torque-variation-weight 0.0 --caps-temporal-weight 0.0 --caps-spatial-weight 0.05 --caps-spatial-std
    0.05 --history 1 --normalize --eval-freq 500000 --eval-episodes 5 --checkpoint-freq 500000 --no-progress --device cpu
  headline:
    test_50:
      nrmse: 0.477
      rmse_x_mm: 0.431
      rmse_theta_mrad: 2.62
      chattering_per_s: 4.41
      failed: 0%
- path: experiments/runs/residual_ppo_phi1.25/seed_23
  sha256: 10426202feb224b003e0c52bb9a80c22bbee0b3d131597807ff1da3c3466c581
  command: pipe-robot train --algo ppo --env residual --scenario randomized --out runs/phi1.25/seed_23 --seed 23 --residual-scale
    1.0 --residual-cutoff 10.0 --residual-filter-order 1 --residual-variation-weight 0.5 --chattering-ratio-weight 0.0 --estimator-bandwidth
    25.0 --estimator observer --base-gains experiments/levers/base_phi_x1.25.yaml --boundary-layer-hold 1 --gain-range 3.0
    --opponent antsmc_ndo --amplitude 45.0 1.3 --rate 4500.0 130.0 --decision-period 5 --reward-scale 0.0007 0.005 --smoothness-weight
    8.0 --quadratic-weight 0.0 --torque-variation-weight 0.0 --caps-temporal-weight 0.0 --caps-spatial-weight 0.05 --caps-spatial-std
    0.05 --history 1 --normalize --eval-freq 500000 --eval-episodes 5 --checkpoint-freq 500000 --no-progress --device cpu
  headline:
    test_50:
      nrmse: 0.471
      rmse_x_mm: 0.417
      rmse_theta_mrad: 2.63
      chattering_per_s: 4.49
      failed: 0%
- path: experiments/runs/residual_ppo_phi1.25/seed_24
  sha256: 32bde794c76ad8caf32ac9abcbac6a64ff2c539a5d8a858e87c4e0725a3ed472
  command: pipe-robot train --algo ppo --env residual --scenario randomized --out runs/phi1.25/seed_24 --seed 24 --residual-scale
    1.0 --residual-cutoff 10.0 --residual-filter-order 1 --residual-variation-weight 0.5 --chattering-ratio-weight 0.0 --estimator-bandwidth
    25.0 --estimator observer --base-gains experiments/levers/base_phi_x1.25.yaml --boundary-layer-hold 1 --gain-range 3.0
    --opponent antsmc_ndo --amplitude 45.0 1.3 --rate 4500.0 130.0 --decision-period 5 --reward-scale 0.0007 0.005 --smoothness-weight
    8.0 --quadratic-weight 0.0 --torque-variation-weight 0.0 --caps-temporal-weight 0.0 --caps-spatial-weight 0.05 --caps-spatial-std
    0.05 --history 1 --normalize --eval-freq 500000 --eval-episodes 5 --checkpoint-freq 500000 --no-progress --device cpu
  headline:
    test_50:
      nrmse: 0.477
      rmse_x_mm: 0.437
      rmse_theta_mrad: 2.59
      chattering_per_s: 4.4
      failed: 0%

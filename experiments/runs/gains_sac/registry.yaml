# gains_sac: the kept runs, weights only. Written by `python -m experiments.registry`;
# headline: means over the held-out test seeds (test_50: docs/learned.md, test_200:
# docs/learned_test200.md): nRMSE, RMSE x [mm], RMSE theta [mrad], chattering [1/s], failed.
family: gains_sac
runs:
- path: experiments/runs/gains_sac/seed_0
  sha256: d11b6dc615e23904510a598b4dcc169b6a414de11e0442423b0aef3f282413fb
  command: pipe-robot train --algo sac --env gains --scenario randomized --out runs/gains_sac/seed_0 --seed 0 --residual-scale
    0.2 --gain-range 3.0 --opponent antsmc_ndo --amplitude 45.0 1.3 --rate 4500.0 130.0 --decision-period 10 --reward-scale
    0.001 0.005 --smoothness-weight 2.0 --torque-variation-weight 5.0 --caps-temporal-weight 0.0 --caps-spatial-weight 0.0
    --caps-spatial-std 0.05 --history 1 --eval-freq 10000 --eval-episodes 5 --checkpoint-freq 20000 --no-progress --device
    cpu
  headline:
    test_50:
      nrmse: 0.6
      rmse_x_mm: 0.465
      rmse_theta_mrad: 3.67
      chattering_per_s: 4.96
      failed: 0%
- path: experiments/runs/gains_sac/seed_1
  sha256: 0381cf630a82022a2bfa7b730fb166133e3fe173e3af398d458dd0a007f520a6
  command: pipe-robot train --algo sac --env gains --scenario randomized --out runs/gains_sac/seed_1 --seed 1 --residual-scale
    0.2 --gain-range 3.0 --opponent antsmc_ndo --amplitude 45.0 1.3 --rate 4500.0 130.0 --decision-period 10 --reward-scale
    0.001 0.005 --smoothness-weight 2.0 --torque-variation-weight 5.0 --caps-temporal-weight 0.0 --caps-spatial-weight 0.0
    --caps-spatial-std 0.05 --history 1 --eval-freq 10000 --eval-episodes 5 --checkpoint-freq 20000 --no-progress --device
    cpu
  headline:
    test_50:
      nrmse: 0.623
      rmse_x_mm: 0.528
      rmse_theta_mrad: 3.6
      chattering_per_s: 4.47
      failed: 0%
- path: experiments/runs/gains_sac/seed_2
  sha256: 48393e5e465295fb6358539654c92a124a27290ed03690e2212adb1eae45885e
  command: pipe-robot train --algo sac --env gains --scenario randomized --out runs/gains_sac/seed_2 --seed 2 --residual-scale
    0.2 --gain-range 3.0 --opponent antsmc_ndo --amplitude 45.0 1.3 --rate 4500.0 130.0 --decision-period 10 --reward-scale
    0.001 0.005 --smoothness-weight 2.0 --torque-variation-weight 5.0 --caps-temporal-weight 0.0 --caps-spatial-weight 0.0
    --caps-spatial-std 0.05 --history 1 --eval-freq 10000 --eval-episodes 5 --checkpoint-freq 20000 --no-progress --device
    cpu
  headline:
    test_50:
      nrmse: 0.626
      rmse_x_mm: 0.529
      rmse_theta_mrad: 3.62
      chattering_per_s: 4.66
      failed: 0%
- path: experiments/runs/gains_sac/seed_3
  sha256: f82e0f816219c7daca57277479a66b91c9670e687ec3e373449a16d0cfd5a757
  command: pipe-robot train --algo sac --env gains --scenario randomized --out runs/gains_sac/seed_3 --seed 3 --residual-scale
    0.2 --gain-range 3.0 --opponent antsmc_ndo --amplitude 45.0 1.3 --rate 4500.0 130.0 --decision-period 10 --reward-scale
    0.001 0.005 --smoothness-weight 2.0 --torque-variation-weight 5.0 --caps-temporal-weight 0.0 --caps-spatial-weight 0.0
    --caps-spatial-std 0.05 --history 1 --eval-freq 10000 --eval-episodes 5 --checkpoint-freq 20000 --no-progress --device
    cpu
  headline:
    test_50:
      nrmse: 0.625
      rmse_x_mm: 0.583
      rmse_theta_mrad: 3.34
      chattering_per_s: 5.51
      failed: 0%
- path: experiments/runs/gains_sac/seed_4
  sha256: 6c38a4793cec1993f69ac9f0c2ff7cd726b18d7b06da138258f34d5fe3f1d21d
  command: pipe-robot train --algo sac --env gains --scenario randomized --out runs/gains_sac/seed_4 --seed 4 --residual-scale
    0.2 --gain-range 3.0 --opponent antsmc_ndo --amplitude 45.0 1.3 --rate 4500.0 130.0 --decision-period 10 --reward-scale
    0.001 0.005 --smoothness-weight 2.0 --torque-variation-weight 5.0 --caps-temporal-weight 0.0 --caps-spatial-weight 0.0
    --caps-spatial-std 0.05 --history 1 --eval-freq 10000 --eval-episodes 5 --checkpoint-freq 20000 --no-progress --device
    cpu
  headline:
    test_50:
      nrmse: 0.655
      rmse_x_mm: 0.608
      rmse_theta_mrad: 3.51
      chattering_per_s: 4.27
      failed: 0%

# residual_sac: the kept runs, weights only. Written by `python -m experiments.registry`;
# headline: means over the held-out test seeds (test_50: docs/learned.md, test_200:
# docs/learned_test200.md): nRMSE, RMSE x [mm], RMSE theta [mrad], chattering [1/s], failed.
family: residual_sac
runs:
- path: experiments/runs/residual_sac/seed_0
  sha256: 841c3fd6d11556c40824154494bb7842537578cab4c758d82b35117a40976f64
  command: pipe-robot train --algo sac --env residual --scenario randomized --out runs/residual_sac/seed_0 --seed 0 --residual-scale
    0.2 --gain-range 3.0 --opponent antsmc_ndo --amplitude 45.0 1.3 --rate 4500.0 130.0 --decision-period 10 --reward-scale
    0.001 0.005 --smoothness-weight 2.0 --torque-variation-weight 0.0 --caps-temporal-weight 1.0 --caps-spatial-weight 1.0
    --caps-spatial-std 0.01 --history 1 --eval-freq 10000 --eval-episodes 5 --checkpoint-freq 20000 --no-progress --device
    cpu
  headline:
    test_50:
      nrmse: 0.557
      rmse_x_mm: 0.478
      rmse_theta_mrad: 3.18
      chattering_per_s: 4.39
      failed: 0%
- path: experiments/runs/residual_sac/seed_1
  sha256: b2edb4c86439a6e7b8bceb59c957c260eb2cf53e23eb8442e56049d06d4f04f8
  command: pipe-robot train --algo sac --env residual --scenario randomized --out runs/residual_sac/seed_1 --seed 1 --residual-scale
    0.2 --gain-range 3.0 --opponent antsmc_ndo --amplitude 45.0 1.3 --rate 4500.0 130.0 --decision-period 10 --reward-scale
    0.001 0.005 --smoothness-weight 2.0 --torque-variation-weight 0.0 --caps-temporal-weight 1.0 --caps-spatial-weight 1.0
    --caps-spatial-std 0.01 --history 1 --eval-freq 10000 --eval-episodes 5 --checkpoint-freq 20000 --no-progress --device
    cpu
  headline:
    test_50:
      nrmse: 0.58
      rmse_x_mm: 0.491
      rmse_theta_mrad: 3.34
      chattering_per_s: 4.27
      failed: 0%
- path: experiments/runs/residual_sac/seed_2
  sha256: 47c7c8b2253248a3c1571d22130087f7150abfb43edd863cb8601fdab12d66dc
  command: pipe-robot train --algo sac --env residual --scenario randomized --out runs/residual_sac/seed_2 --seed 2 --residual-scale
    0.2 --gain-range 3.0 --opponent antsmc_ndo --amplitude 45.0 1.3 --rate 4500.0 130.0 --decision-period 10 --reward-scale
    0.001 0.005 --smoothness-weight 2.0 --torque-variation-weight 0.0 --caps-temporal-weight 1.0 --caps-spatial-weight 1.0
    --caps-spatial-std 0.01 --history 1 --eval-freq 10000 --eval-episodes 5 --checkpoint-freq 20000 --no-progress --device
    cpu
  headline:
    test_50:
      nrmse: 0.562
      rmse_x_mm: 0.494
      rmse_theta_mrad: 3.15
      chattering_per_s: 4.42
      failed: 0%
- path: experiments/runs/residual_sac/seed_3
  sha256: 3ecc7898c9d529ac5d887712cbc2b5958365a6e0999ac2508ae0590c5af3c6b2
  command: pipe-robot train --algo sac --env residual --scenario randomized --out runs/residual_sac/seed_3 --seed 3 --residual-scale
    0.2 --gain-range 3.0 --opponent antsmc_ndo --amplitude 45.0 1.3 --rate 4500.0 130.0 --decision-period 10 --reward-scale
    0.001 0.005 --smoothness-weight 2.0 --torque-variation-weight 0.0 --caps-temporal-weight 1.0 --caps-spatial-weight 1.0
    --caps-spatial-std 0.01 --history 1 --eval-freq 10000 --eval-episodes 5 --checkpoint-freq 20000 --no-progress --device
    cpu
  headline:
    test_50:
      nrmse: 0.544
      rmse_x_mm: 0.474
      rmse_theta_mrad: 3.07
      chattering_per_s: 4.12
      failed: 0%
- path: experiments/runs/residual_sac/seed_4
  sha256: 0fbf1b72f7bdba590c3bd18083cbd576f3d7ab9180317e293ee8dc69b00492f3
  command: pipe-robot train --algo sac --env residual --scenario randomized --out runs/residual_sac/seed_4 --seed 4 --residual-scale
    0.2 --gain-range 3.0 --opponent antsmc_ndo --amplitude 45.0 1.3 --rate 4500.0 130.0 --decision-period 10 --reward-scale
    0.001 0.005 --smoothness-weight 2.0 --torque-variation-weight 0.0 --caps-temporal-weight 1.0 --caps-spatial-weight 1.0
    --caps-spatial-std 0.01 --history 1 --eval-freq 10000 --eval-episodes 5 --checkpoint-freq 20000 --no-progress --device
    cpu
  headline:
    test_50:
      nrmse: 0.555
      rmse_x_mm: 0.491
      rmse_theta_mrad: 3.1
      chattering_per_s: 4.34
      failed: 0%

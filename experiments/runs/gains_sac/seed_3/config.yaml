config:
  algo: sac
  env: gains
  scenario: randomized
  out: runs/gains_sac/seed_3
  seed: 3
  total_timesteps: null
  residual_scale: 0.2
  residual_cutoff: null
  gain_range: 3.0
  opponent: antsmc_ndo
  amplitude:
  - 45.0
  - 1.3
  rate:
  - 4500.0
  - 130.0
  adversary: null
  decision_period: 10
  reward_scale:
  - 0.001
  - 0.005
  smoothness_weight: 2.0
  torque_variation_weight: 5.0
  caps_temporal_weight: 0.0
  caps_spatial_weight: 0.0
  caps_spatial_std: 0.05
  history: 1
  normalize: false
  eval_freq: 10000
  eval_episodes: 5
  checkpoint_freq: 20000
  resume: false
  progress_bar: false
  device: cpu
  hyperparams: {}
hyperparams:
  learning_rate: 0.0003
  buffer_size: 300000
  batch_size: 256
  learning_starts: 5000
  train_freq: 8
  gradient_steps: 4
  gamma: 0.98
  tau: 0.01
  ent_coef: auto
  policy_kwargs:
    net_arch:
    - 64
    - 64
  n_envs: 8
  policy: MlpPolicy
  action_noise: null
total_timesteps: 1200000
command: pipe-robot train --algo sac --env gains --scenario randomized --out runs/gains_sac/seed_3
  --seed 3 --residual-scale 0.2 --gain-range 3.0 --opponent antsmc_ndo --amplitude
  45.0 1.3 --rate 4500.0 130.0 --decision-period 10 --reward-scale 0.001 0.005 --smoothness-weight
  2.0 --torque-variation-weight 5.0 --caps-temporal-weight 0.0 --caps-spatial-weight
  0.0 --caps-spatial-std 0.05 --history 1 --eval-freq 10000 --eval-episodes 5 --checkpoint-freq
  20000 --no-progress --device cpu
wall_seconds: 1290.7

config:
  algo: ppo
  env: pure
  scenario: randomized
  out: runs/pure_ppo/seed_1
  seed: 1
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
  - 0.01
  - 0.05
  smoothness_weight: 0.01
  torque_variation_weight: 0.0
  caps_temporal_weight: 0.0
  caps_spatial_weight: 0.0
  caps_spatial_std: 0.05
  history: 4
  normalize: true
  eval_freq: 200000
  eval_episodes: 5
  checkpoint_freq: 500000
  resume: false
  progress_bar: false
  device: cpu
  hyperparams: {}
hyperparams:
  n_steps: 64
  batch_size: 4096
  n_epochs: 5
  learning_rate: 0.0003
  gamma: 0.98
  gae_lambda: 0.95
  clip_range: 0.2
  ent_coef: 0.0
  policy_kwargs:
    net_arch:
    - 64
    - 64
  n_envs: 256
  policy: MlpPolicy
  action_noise: null
total_timesteps: 12000000
command: pipe-robot train --algo ppo --env pure --scenario randomized --out runs/pure_ppo/seed_1
  --seed 1 --residual-scale 0.2 --gain-range 3.0 --opponent antsmc_ndo --amplitude
  45.0 1.3 --rate 4500.0 130.0 --decision-period 10 --reward-scale 0.01 0.05 --smoothness-weight
  0.01 --torque-variation-weight 0.0 --caps-temporal-weight 0.0 --caps-spatial-weight
  0.0 --caps-spatial-std 0.05 --history 4 --normalize --eval-freq 200000 --eval-episodes
  5 --checkpoint-freq 500000 --no-progress --device cpu
wall_seconds: 687.6

config:
  algo: ppo
  env: residual
  scenario: randomized
  out: runs/hp_wide/seed_6
  seed: 6
  total_timesteps: 12000000
  residual_scale: 1.0
  residual_cutoff: 10.0
  residual_filter_order: 1
  residual_variation_weight: 0.5
  chattering_ratio_weight: 0.0
  estimator_bandwidth: 25.0
  estimator: observer
  base_gains: experiments/levers/base_phi_x1.25.yaml
  boundary_layer_range: null
  boundary_layer_hold: 1
  gain_range: 3.0
  opponent: antsmc_ndo
  amplitude:
  - 45.0
  - 1.3
  rate:
  - 4500.0
  - 130.0
  adversary: null
  decision_period: 5
  reward_scale:
  - 0.0007
  - 0.005
  smoothness_weight: 8.0
  quadratic_weight: 0.0
  torque_variation_weight: 0.0
  caps_temporal_weight: 0.0
  caps_spatial_weight: 0.05
  caps_spatial_std: 0.05
  full_state: false
  history: 1
  normalize: true
  eval_freq: 500000
  eval_episodes: 5
  checkpoint_freq: 500000
  resume: false
  progress_bar: false
  device: cpu
  hyperparams:
    policy_kwargs: dict(net_arch=[128, 128])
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
    - 128
    - 128
  n_envs: 256
  policy: MlpPolicy
  action_noise: null
total_timesteps: 12000000
command: pipe-robot train --algo ppo --env residual --scenario randomized --out runs/hp_wide/seed_6
  --seed 6 --timesteps 12000000 --residual-scale 1.0 --residual-cutoff 10.0 --residual-filter-order
  1 --residual-variation-weight 0.5 --chattering-ratio-weight 0.0 --estimator-bandwidth
  25.0 --estimator observer --base-gains experiments/levers/base_phi_x1.25.yaml --boundary-layer-hold
  1 --gain-range 3.0 --opponent antsmc_ndo --amplitude 45.0 1.3 --rate 4500.0 130.0
  --decision-period 5 --reward-scale 0.0007 0.005 --smoothness-weight 8.0 --quadratic-weight
  0.0 --torque-variation-weight 0.0 --caps-temporal-weight 0.0 --caps-spatial-weight
  0.05 --caps-spatial-std 0.05 --history 1 --normalize --eval-freq 500000 --eval-episodes
  5 --checkpoint-freq 500000 --no-progress --device cpu --hyperparams 'policy_kwargs='"'"'dict(net_arch=[128,
  128])'"'"''
wall_seconds: 740.4

config:
  algo: sac
  env: pure
  scenario: randomized
  out: runs/sac_long
  seed: 0
  total_timesteps: 1200000
  residual_scale: 0.2
  decision_period: 10
  reward_scale:
  - 0.001
  - 0.005
  smoothness_weight: 1.0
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
command: pipe-robot train --algo sac --env pure --scenario randomized --out runs/sac_long
  --seed 0 --timesteps 1200000 --reward-scale 0.001 0.005
wall_seconds: 487.4

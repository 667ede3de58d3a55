# rl-zoo3's format: one entry per env id. The residual entry acts through the paper's
# controller, the gains entry scales its gains, the pure one acts from scratch. Budgets fit 2
# CPU cores (see README).
PipeRobotResidual-v0:
  n_timesteps: 1200000
  policy: MlpPolicy
  n_envs: 8
  learning_rate: 0.0003
  buffer_size: 300000
  batch_size: 256
  learning_starts: 5000
  train_freq: 8
  gradient_steps: 4
  gamma: 0.98
  tau: 0.01
  ent_coef: auto
  policy_kwargs: "dict(net_arch=[64, 64])"
  # what `pipe-robot train` builds from its defaults (a test keeps them equal)
  env_kwargs:
    scenario: {base: randomized, reward: {scale_x: 0.001, scale_theta: 0.005, smoothness_weight: 2.0}}
    decision_period: 10
    residual_scale: 0.2
  # the residual starts as exactly the base controller, as under `pipe-robot train`
  callback: agents.algos.ZeroResidualStart
PipeRobotGains-v0:
  n_timesteps: 1200000
  policy: MlpPolicy
  n_envs: 8
  learning_rate: 0.0003
  buffer_size: 300000
  batch_size: 256
  learning_starts: 5000
  train_freq: 8
  gradient_steps: 4
  gamma: 0.98
  tau: 0.01
  ent_coef: auto
  policy_kwargs: "dict(net_arch=[64, 64])"
  # what `pipe-robot train` builds from its defaults (a test keeps them equal)
  env_kwargs:
    scenario: {base: randomized, reward: {scale_x: 0.001, scale_theta: 0.005, smoothness_weight: 2.0}}
    decision_period: 10
    gain_range: 3.0
  # the agent starts as exactly the base controller (multipliers of 1), as under `pipe-robot train`
  callback: agents.algos.ZeroResidualStart
PipeRobot-v0:
  n_timesteps: 200000
  policy: MlpPolicy
  n_envs: 8
  learning_rate: 0.0003
  buffer_size: 300000
  batch_size: 256
  learning_starts: 5000
  train_freq: 8
  gradient_steps: 4
  gamma: 0.98
  tau: 0.01
  ent_coef: auto
  policy_kwargs: "dict(net_arch=[64, 64])"
  # what `pipe-robot train` builds from its defaults (a test keeps them equal)
  env_kwargs:
    scenario: {base: randomized, reward: {scale_x: 0.001, scale_theta: 0.005, smoothness_weight: 2.0}}
    decision_period: 10
# the adversary moves the wrench against a fixed controller; it starts as plain SB3 does
PipeRobotAdversary-v0:
  n_timesteps: 200000
  policy: MlpPolicy
  n_envs: 8
  learning_rate: 0.0003
  buffer_size: 300000
  batch_size: 256
  learning_starts: 5000
  train_freq: 8
  gradient_steps: 4
  gamma: 0.98
  tau: 0.01
  ent_coef: auto
  policy_kwargs: "dict(net_arch=[64, 64])"
  # what `pipe-robot train` builds from its defaults (a test keeps them equal)
  env_kwargs:
    scenario: {base: randomized, reward: {scale_x: 0.001, scale_theta: 0.005, smoothness_weight: 2.0}}
    decision_period: 10
    controller: antsmc_ndo
    amplitude: [45.0, 1.3]
    rate: [4500.0, 130.0]

# PPO on 256 native envs, 6M decisions; the shipped residual_ppo adds --normalize --residual-scale 1.0
# --residual-cutoff 10 --reward-scale 0.0007 0.005 --decision-period 5 --smoothness-weight 8
# --residual-variation-weight 0.5 --estimator observer --estimator-bandwidth 25 --caps-spatial-weight 0.05
# --caps-spatial-std 0.05 --base-gains experiments/levers/base_phi_x1.25.yaml and --timesteps 12000000 over the
# 6M default below, and averages five such runs (the README gives its commands)
PipeRobotResidual-v0:
  n_timesteps: 6000000
  policy: MlpPolicy
  n_envs: 256
  n_steps: 64
  batch_size: 4096
  n_epochs: 5
  learning_rate: 0.0003
  gamma: 0.98
  gae_lambda: 0.95
  clip_range: 0.2
  ent_coef: 0.0
  policy_kwargs: "dict(net_arch=[64, 64])"
  # what `pipe-robot train` builds from its defaults (a test keeps them equal)
  env_kwargs:
    scenario: {base: randomized, reward: {scale_x: 0.001, scale_theta: 0.005, smoothness_weight: 2.0}}
    decision_period: 10
    residual_scale: 0.2
  # the residual starts as exactly the base controller, as under `pipe-robot train`
  callback: agents.algos.ZeroResidualStart
PipeRobotGains-v0:
  n_timesteps: 500000
  policy: MlpPolicy
  n_envs: 16
  n_steps: 256
  batch_size: 256
  n_epochs: 10
  learning_rate: 0.0003
  gamma: 0.98
  gae_lambda: 0.95
  clip_range: 0.2
  ent_coef: 0.0
  policy_kwargs: "dict(net_arch=[64, 64])"
  # what `pipe-robot train` builds from its defaults (a test keeps them equal)
  env_kwargs:
    scenario: {base: randomized, reward: {scale_x: 0.001, scale_theta: 0.005, smoothness_weight: 2.0}}
    decision_period: 10
    gain_range: 3.0
  # the agent starts as exactly the base controller (multipliers of 1), as under `pipe-robot train`
  callback: agents.algos.ZeroResidualStart
# the shipped pure_ppo's recipe (with --normalize --history 4 --reward-scale 0.01 0.05
# --smoothness-weight 0.01): 256 native envs, 12M decisions, 10x the residual SAC's
PipeRobot-v0:
  n_timesteps: 12000000
  policy: MlpPolicy
  n_envs: 256
  n_steps: 64
  batch_size: 4096
  n_epochs: 5
  learning_rate: 0.0003
  gamma: 0.98
  gae_lambda: 0.95
  clip_range: 0.2
  ent_coef: 0.0
  policy_kwargs: "dict(net_arch=[64, 64])"
  # what `pipe-robot train` builds from its defaults (a test keeps them equal)
  env_kwargs:
    scenario: {base: randomized, reward: {scale_x: 0.001, scale_theta: 0.005, smoothness_weight: 2.0}}
    decision_period: 10
# the adversary moves the wrench against a fixed controller; it starts as plain SB3 does
PipeRobotAdversary-v0:
  n_timesteps: 500000
  policy: MlpPolicy
  n_envs: 16
  n_steps: 256
  batch_size: 256
  n_epochs: 10
  learning_rate: 0.0003
  gamma: 0.98
  gae_lambda: 0.95
  clip_range: 0.2
  ent_coef: 0.0
  policy_kwargs: "dict(net_arch=[64, 64])"
  # what `pipe-robot train` builds from its defaults (a test keeps them equal)
  env_kwargs:
    scenario: {base: randomized, reward: {scale_x: 0.001, scale_theta: 0.005, smoothness_weight: 2.0}}
    decision_period: 10
    controller: antsmc_ndo
    amplitude: [45.0, 1.3]
    rate: [4500.0, 130.0]

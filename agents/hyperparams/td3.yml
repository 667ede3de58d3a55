PipeRobotResidual-v0:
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
  noise_type: normal
  noise_std: 0.1
  policy_kwargs: "dict(net_arch=[64, 64])"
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
  noise_type: normal
  noise_std: 0.2
  policy_kwargs: "dict(net_arch=[64, 64])"

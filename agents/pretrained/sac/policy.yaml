format: pipe-robot-policy/1
algorithm: sac
env: pure
weights: {file: policy.safetensors, sha256: d503563a4c24301206a542596c48c75126b6bd2caac4cc5d48785fd2469d4763}
network:
  layers: [latent_pi.0, latent_pi.2, mu]
  net_arch: [64, 64]
  activation: relu
  output: tanh
observation:
  shape: [13]
  low: [-3.4028234663852886e+38, -3.4028234663852886e+38, -3.4028234663852886e+38, -3.4028234663852886e+38, -3.4028234663852886e+38,
    -3.4028234663852886e+38, -3.4028234663852886e+38, -3.4028234663852886e+38, -3.4028234663852886e+38, -3.4028234663852886e+38,
    -3.4028234663852886e+38, -3.4028234663852886e+38, -3.4028234663852886e+38]
  high: [3.4028234663852886e+38, 3.4028234663852886e+38, 3.4028234663852886e+38, 3.4028234663852886e+38, 3.4028234663852886e+38,
    3.4028234663852886e+38, 3.4028234663852886e+38, 3.4028234663852886e+38, 3.4028234663852886e+38, 3.4028234663852886e+38,
    3.4028234663852886e+38, 3.4028234663852886e+38, 3.4028234663852886e+38]
  normalization: none
  full_state: false
action:
  shape: [2]
  low: [-1.0, -1.0]
  high: [1.0, 1.0]
decision_period: 10
residual_scale: null
base_controller: null
training:
  command: pipe-robot train --algo sac --env pure --scenario randomized --out runs/sac_long --seed 0 --timesteps 1200000 --reward-scale
    0.001 0.005
  total_timesteps: 1200000
  wall_seconds: 487.4
  scenario: randomized
  seed: 0
  reward_scale: [0.001, 0.005]
  smoothness_weight: 1.0

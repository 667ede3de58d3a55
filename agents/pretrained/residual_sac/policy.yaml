format: pipe-robot-policy/1
algorithm: sac
env: residual
weights: {file: policy.safetensors, sha256: 1d004b7b611fe97294d27abc0187ba2a217fc6f0efba24bfb14de7c4fb4a1d1e}
network:
  layers: [latent_pi.0, latent_pi.2, mu]
  net_arch: [64, 64]
  activation: relu
  output: tanh
observation:
  shape: [23]
  low: [-3.4028234663852886e+38, -3.4028234663852886e+38, -3.4028234663852886e+38, -3.4028234663852886e+38, -3.4028234663852886e+38,
    -3.4028234663852886e+38, -3.4028234663852886e+38, -3.4028234663852886e+38, -3.4028234663852886e+38, -3.4028234663852886e+38,
    -3.4028234663852886e+38, -3.4028234663852886e+38, -3.4028234663852886e+38, -3.4028234663852886e+38, -3.4028234663852886e+38,
    -3.4028234663852886e+38, -3.4028234663852886e+38, -3.4028234663852886e+38, -3.4028234663852886e+38, -3.4028234663852886e+38,
    -3.4028234663852886e+38, -3.4028234663852886e+38, -3.4028234663852886e+38]
  high: [3.4028234663852886e+38, 3.4028234663852886e+38, 3.4028234663852886e+38, 3.4028234663852886e+38, 3.4028234663852886e+38,
    3.4028234663852886e+38, 3.4028234663852886e+38, 3.4028234663852886e+38, 3.4028234663852886e+38, 3.4028234663852886e+38,
    3.4028234663852886e+38, 3.4028234663852886e+38, 3.4028234663852886e+38, 3.4028234663852886e+38, 3.4028234663852886e+38,
    3.4028234663852886e+38, 3.4028234663852886e+38, 3.4028234663852886e+38, 3.4028234663852886e+38, 3.4028234663852886e+38,
    3.4028234663852886e+38, 3.4028234663852886e+38, 3.4028234663852886e+38]
  normalization: none
  full_state: false
action:
  shape: [2]
  low: [-1.0, -1.0]
  high: [1.0, 1.0]
decision_period: 10
residual_scale: 0.2
base_controller:
  name: antsmc_ndo
  gains:
    observer: {a1: 2.0, a2: 1.0, eps: 0.01}
    ndo: {gain: 40.0}
    sliding:
      k1: [8.0, 10.0]
      k2: [2.0, 2.0]
      gamma: 0.6
      mu: 0.001
      reaching: [10.0, 15.0]
      phi: [0.05, 0.1]
      switching: [3.0, 25.0]
    adaptive:
      eta: 100.0
      k_min: 0.0
      k_max: 200.0
      k_init: [0.0, 0.0]
    pid:
      kp: [1682.0, 10.2]
      ki: [2320.0, 15.3]
      kd: [290.0, 1.377]
    ctc:
      kp: [80.0, 150.0]
      kd: [18.0, 25.0]
training:
  command: pipe-robot train --algo sac --env residual --scenario randomized --out runs/residual_sac_long_w2 --seed 0 --timesteps
    1200000 --smoothness-weight 2.0 --reward-scale 0.001 0.005
  total_timesteps: 1200000
  wall_seconds: 659.6
  scenario: randomized
  seed: 0
  reward_scale: [0.001, 0.005]
  smoothness_weight: 2.0

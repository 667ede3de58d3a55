format: pipe-robot-policy/1
algorithm: ppo
env: residual
network:
  layers: [mlp_extractor.policy_net.0, mlp_extractor.policy_net.2, action_net]
  net_arch: [64, 64]
  activation: tanh
  output: clip
observation:
  shape: [27]
  low: [-3.4028234663852886e+38, -3.4028234663852886e+38, -3.4028234663852886e+38, -3.4028234663852886e+38, -3.4028234663852886e+38,
    -3.4028234663852886e+38, -3.4028234663852886e+38, -3.4028234663852886e+38, -3.4028234663852886e+38, -3.4028234663852886e+38,
    -3.4028234663852886e+38, -3.4028234663852886e+38, -3.4028234663852886e+38, -3.4028234663852886e+38, -3.4028234663852886e+38,
    -3.4028234663852886e+38, -3.4028234663852886e+38, -3.4028234663852886e+38, -3.4028234663852886e+38, -3.4028234663852886e+38,
    -3.4028234663852886e+38, -3.4028234663852886e+38, -3.4028234663852886e+38, -3.4028234663852886e+38, -3.4028234663852886e+38,
    -3.4028234663852886e+38, -3.4028234663852886e+38]
  high: [3.4028234663852886e+38, 3.4028234663852886e+38, 3.4028234663852886e+38, 3.4028234663852886e+38, 3.4028234663852886e+38,
    3.4028234663852886e+38, 3.4028234663852886e+38, 3.4028234663852886e+38, 3.4028234663852886e+38, 3.4028234663852886e+38,
    3.4028234663852886e+38, 3.4028234663852886e+38, 3.4028234663852886e+38, 3.4028234663852886e+38, 3.4028234663852886e+38,
    3.4028234663852886e+38, 3.4028234663852886e+38, 3.4028234663852886e+38, 3.4028234663852886e+38, 3.4028234663852886e+38,
    3.4028234663852886e+38, 3.4028234663852886e+38, 3.4028234663852886e+38, 3.4028234663852886e+38, 3.4028234663852886e+38,
    3.4028234663852886e+38, 3.4028234663852886e+38]
  normalization: {kind: mean_std, clip: 10.0, epsilon: 1.0e-08}
  full_state: false
  history: 1
action:
  shape: [2]
  low: [-1.0, -1.0]
  high: [1.0, 1.0]
decision_period: 5
residual_scale: 1.0
residual_cutoff: 10.0
residual_filter_order: 1
estimator_bandwidth: 25.0
estimator: observer
gain_range: null
base_controller:
  name: antsmc_ndo
  gains:
    observer: {a1: 2.0, a2: 1.0, eps: 0.01647791786011373}
    ndo: {gain: 53.21321804674965}
    sliding:
      k1: [28.49471898862124, 3.157494904866953]
      k2: [1.8549298053009553, 2.8180743041704153]
      gamma: 0.4472452473594355
      mu: 0.008416492661938968
      reaching: [6.0162013616702055, 21.141798973575124]
      phi: [0.094892, 0.236834]
      switching: [3.0, 25.0]
    adaptive:
      eta: 679.1199872318786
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
weights: {file: policy.safetensors, sha256: b9b9c5a5813189bc600b223cea98c9d768d37d61a317034cd88d3380df60690f}
ensemble: 5
training:
  members:
  - weights_sha256: d35be356cbad0699ece3491a9c9fd4f843e39b0b7ca5424c9f7e18778d0e0e2b
    checkpoint: model_12000000_steps.zip
    total_timesteps: 12000000
    scenario: randomized
    seed: 0
    reward_scale: [0.0007, 0.005]
    smoothness_weight: 8.0
    quadratic_weight: 0.0
    torque_variation_weight: 0.0
    residual_variation_weight: 0.5
    chattering_ratio_weight: 0.0
    caps_temporal_weight: 0.0
    caps_spatial_weight: 0.05
  - weights_sha256: 96ccec5b2a86149af27f83f24f7fe0806b5cef7787dbdb43f7b9fdc51336ecf2
    checkpoint: model_12000000_steps.zip
    total_timesteps: 12000000
    scenario: randomized
    seed: 1
    reward_scale: [0.0007, 0.005]
    smoothness_weight: 8.0
    quadratic_weight: 0.0
    torque_variation_weight: 0.0
    residual_variation_weight: 0.5
    chattering_ratio_weight: 0.0
    caps_temporal_weight: 0.0
    caps_spatial_weight: 0.05
  - weights_sha256: 3834c17c2bd3c5cebf389a7615c02dc8205b900d84eec865911fe54d7291701d
    checkpoint: model_12000000_steps.zip
    total_timesteps: 12000000
    scenario: randomized
    seed: 2
    reward_scale: [0.0007, 0.005]
    smoothness_weight: 8.0
    quadratic_weight: 0.0
    torque_variation_weight: 0.0
    residual_variation_weight: 0.5
    chattering_ratio_weight: 0.0
    caps_temporal_weight: 0.0
    caps_spatial_weight: 0.05
  - weights_sha256: 8e50c5ac2bf7a3004e81fd093ed3967330403c08da3694f6dfb787d7f798d208
    checkpoint: model_12000000_steps.zip
    total_timesteps: 12000000
    scenario: randomized
    seed: 3
    reward_scale: [0.0007, 0.005]
    smoothness_weight: 8.0
    quadratic_weight: 0.0
    torque_variation_weight: 0.0
    residual_variation_weight: 0.5
    chattering_ratio_weight: 0.0
    caps_temporal_weight: 0.0
    caps_spatial_weight: 0.05
  - weights_sha256: 4cde24eded1a2490ec6abfcd09e78d3c066aec496b6aaa3a2f162166c595485e
    checkpoint: model_12000000_steps.zip
    total_timesteps: 12000000
    scenario: randomized
    seed: 4
    reward_scale: [0.0007, 0.005]
    smoothness_weight: 8.0
    quadratic_weight: 0.0
    torque_variation_weight: 0.0
    residual_variation_weight: 0.5
    chattering_ratio_weight: 0.0
    caps_temporal_weight: 0.0
    caps_spatial_weight: 0.05

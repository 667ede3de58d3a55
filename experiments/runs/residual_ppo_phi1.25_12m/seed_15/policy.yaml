format: pipe-robot-policy/2
algorithm: ppo
env: residual
weights: {file: policy.safetensors, sha256: 4540079d36bfba135c5d4f30f9d71de18c4ccb7a2221b9e0d3773d3e452bdd83}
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
  chattering_rate: false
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
boundary_layer_range: null
boundary_layer_hold: null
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
adversary: null
ensemble: null
training:
  command: pipe-robot train --algo ppo --env residual --scenario randomized --out runs/phi1.25_12m/seed_15 --seed 15 --timesteps
    12000000 --residual-scale 1.0 --residual-cutoff 10.0 --residual-filter-order 1 --residual-variation-weight 0.5 --chattering-ratio-weight
    0.0 --estimator-bandwidth 25.0 --estimator observer --base-gains experiments/levers/base_phi_x1.25.yaml --boundary-layer-hold
    1 --gain-range 3.0 --opponent antsmc_ndo --amplitude 45.0 1.3 --rate 4500.0 130.0 --decision-period 5 --reward-scale 0.0007
    0.005 --smoothness-weight 8.0 --quadratic-weight 0.0 --torque-variation-weight 0.0 --caps-temporal-weight 0.0 --caps-spatial-weight
    0.05 --caps-spatial-std 0.05 --history 1 --normalize --eval-freq 500000 --eval-episodes 5 --checkpoint-freq 500000 --no-progress
    --device cpu
  total_timesteps: 12000000
  scenario: randomized
  seed: 15
  reward_scale: [0.0007, 0.005]
  smoothness_weight: 8.0
  quadratic_weight: 0.0
  torque_variation_weight: 0.0
  residual_variation_weight: 0.5
  chattering_ratio_weight: 0.0
  caps_temporal_weight: 0.0
  caps_spatial_weight: 0.05

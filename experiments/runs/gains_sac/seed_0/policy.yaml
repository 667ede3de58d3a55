format: pipe-robot-policy/2
algorithm: sac
env: gains
weights: {file: policy.safetensors, sha256: d11b6dc615e23904510a598b4dcc169b6a414de11e0442423b0aef3f282413fb}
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
  history: 1
  chattering_rate: false
action:
  shape: [6]
  low: [-1.0, -1.0, -1.0, -1.0, -1.0, -1.0]
  high: [1.0, 1.0, 1.0, 1.0, 1.0, 1.0]
decision_period: 10
residual_scale: null
residual_cutoff: null
residual_filter_order: null
estimator_bandwidth: null
estimator: null
boundary_layer_range: null
boundary_layer_hold: null
gain_range: 3.0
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
      phi: [0.07591359220437244, 0.18946717341631844]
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
  command: pipe-robot train --algo sac --env gains --scenario randomized --out runs/gains_sac/seed_0 --seed 0 --residual-scale
    0.2 --gain-range 3.0 --opponent antsmc_ndo --amplitude 45.0 1.3 --rate 4500.0 130.0 --decision-period 10 --reward-scale
    0.001 0.005 --smoothness-weight 2.0 --torque-variation-weight 5.0 --caps-temporal-weight 0.0 --caps-spatial-weight 0.0
    --caps-spatial-std 0.05 --history 1 --eval-freq 10000 --eval-episodes 5 --checkpoint-freq 20000 --no-progress --device
    cpu
  total_timesteps: 1200000
  scenario: randomized
  seed: 0
  reward_scale: [0.001, 0.005]
  smoothness_weight: 2.0
  torque_variation_weight: 5.0
  caps_temporal_weight: 0.0
  caps_spatial_weight: 0.0

format: pipe-robot-policy/1
algorithm: ppo
env: pure
weights: {file: policy.safetensors, sha256: 4c15d73cd48dc0d996bcaf36cea250300f30c252ea786f978ef9b39238c554a5}
network:
  layers: [mlp_extractor.policy_net.0, mlp_extractor.policy_net.2, action_net]
  net_arch: [64, 64]
  activation: tanh
  output: clip
observation:
  shape: [13]
  low: [-3.4028234663852886e+38, -3.4028234663852886e+38, -3.4028234663852886e+38, -3.4028234663852886e+38, -3.4028234663852886e+38,
    -3.4028234663852886e+38, -3.4028234663852886e+38, -3.4028234663852886e+38, -3.4028234663852886e+38, -3.4028234663852886e+38,
    -3.4028234663852886e+38, -3.4028234663852886e+38, -3.4028234663852886e+38]
  high: [3.4028234663852886e+38, 3.4028234663852886e+38, 3.4028234663852886e+38, 3.4028234663852886e+38, 3.4028234663852886e+38,
    3.4028234663852886e+38, 3.4028234663852886e+38, 3.4028234663852886e+38, 3.4028234663852886e+38, 3.4028234663852886e+38,
    3.4028234663852886e+38, 3.4028234663852886e+38, 3.4028234663852886e+38]
  normalization: {kind: mean_std, clip: 10.0, epsilon: 1.0e-08}
  full_state: false
  history: 1
action:
  shape: [2]
  low: [-1.0, -1.0]
  high: [1.0, 1.0]
decision_period: 10
residual_scale: null
residual_cutoff: null
gain_range: null
base_controller: null
training:
  command: pipe-robot train --algo ppo --env pure --scenario randomized --out runs/pure_ppo_probe/seed_1 --seed 1 --timesteps
    12000000 --residual-scale 0.2 --gain-range 3.0 --decision-period 10 --reward-scale 0.01 0.05 --smoothness-weight 0.01
    --torque-variation-weight 0.0 --history 1 --normalize --eval-freq 200000 --eval-episodes 5 --checkpoint-freq 500000 --no-progress
    --device cpu --hyperparams n_envs=256 n_steps=64 batch_size=4096 n_epochs=5
  total_timesteps: 12000000
  scenario: randomized
  seed: 1
  reward_scale: [0.01, 0.05]
  smoothness_weight: 0.01
  torque_variation_weight: 0.0

name: randomized-worst-1
description: 'worst case of residual_ppo on randomized: rank 1 (episode seed 0)'
nominal:
  robot:
    m_body: 12.0
    m_arm: 2.5
    inertia_arm: 0.015
    l_com: 0.12
    gravity: 9.81
    inclination: 0.5
  coulomb:
  - 20.0
  - 0.5
  viscous:
  - 10.0
  - 0.1
  v_eps: 0.01
plant:
  m_body:
    low: 0.29745739168336754
    high: 0.29745739168336754
    kind: relative
  m_arm:
    low: 0.29568533721771856
    high: 0.29568533721771856
    kind: relative
  inertia_arm:
    low: 0.012258313109966279
    high: 0.012258313109966279
    kind: relative
  l_com:
    low: 0.2999496366254633
    high: 0.2999496366254633
    kind: relative
  inclination:
    low: 0.8181529915710102
    high: 0.8181529915710102
    kind: absolute
  inclination_error:
    low: 0.03128141876109735
    high: 0.03128141876109735
    kind: absolute
friction:
  model: lugre
  coulomb:
  - 25.0
  - 0.625
  static:
  - 37.5
  - 0.94
  stribeck_velocity:
  - 0.001
  - 0.001
  viscous:
  - 10.0
  - 0.1
  bristle_stiffness:
  - 2000000.0
  - 50000.0
  bristle_damping:
  - 5400.0
  - 47.0
  v_eps: 0.005
  scale:
    low: 0.08326470230679384
    high: 0.08326470230679384
    kind: relative
disturbances:
  constant_x:
    low: -9.144219271360605
    high: -9.144219271360605
    kind: absolute
  constant_theta:
    low: -0.26253202053194186
    high: -0.26253202053194186
    kind: absolute
  step_x:
    low: -14.31917667407844
    high: -14.31917667407844
    kind: absolute
  step_theta:
    low: 0.4928536872416083
    high: 0.4928536872416083
    kind: absolute
  step_time:
    low: 7.632331878772359
    high: 7.632331878772359
    kind: absolute
  sine_x:
    low: 7.518936855320816
    high: 7.518936855320816
    kind: absolute
  sine_theta:
    low: 0.2823016857502427
    high: 0.2823016857502427
    kind: absolute
  sine_frequency:
    low: 0.701520278052255
    high: 0.701520278052255
    kind: absolute
  impact_rate: 0.5
  impact_x:
    low: 57.03564214570698
    high: 57.03564214570698
    kind: absolute
  impact_theta:
    low: 1.0749874577950256
    high: 1.0749874577950256
    kind: absolute
  impact_duration:
    low: 0.053647700163249074
    high: 0.053647700163249074
    kind: absolute
  cable_base:
    low: 4.612802257546102
    high: 4.612802257546102
    kind: absolute
  cable_gain:
    low: 6.681858982034833
    high: 6.681858982034833
    kind: absolute
  seam_force:
    low: 8.023964536771183
    high: 8.023964536771183
    kind: absolute
  seam_spacing:
    low: 0.29833663464029575
    high: 0.29833663464029575
    kind: absolute
  seam_width: 0.005
sensors:
  noise_x:
    low: 8.615711811120747e-05
    high: 8.615711811120747e-05
    kind: absolute
  noise_theta:
    low: 0.0006832816317798075
    high: 0.0006832816317798075
    kind: absolute
  resolution_x: 0.0
  resolution_theta: 0.0
actuators:
  tau_max:
  - 250.0
  - 12.0
  time_constant:
    low: 0.004982021547320121
    high: 0.004982021547320121
    kind: absolute
reference:
  kind: sinusoid
  amplitude_x:
    low: 0.1635412639538382
    high: 0.1635412639538382
    kind: absolute
  amplitude_theta:
    low: 0.4555233132833302
    high: 0.4555233132833302
    kind: absolute
  frequency_x:
    low: 0.38585543168998115
    high: 0.38585543168998115
    kind: absolute
  frequency_theta:
    low: 0.7899351232762368
    high: 0.7899351232762368
    kind: absolute
  random_phase: true
  segment_time:
    low: 1.736125524734279
    high: 1.736125524734279
    kind: absolute
  scan_step:
    low: 0.08233057680420604
    high: 0.08233057680420604
    kind: absolute
reward:
  scale_x: 0.01
  scale_theta: 0.05
  effort_weight: 0.01
  smoothness_weight: 0.01
  torque_variation_weight: 0.0
  quadratic_weight: 0.0
initial_error_x:
  low: 3.651967420097244e-05
  high: 3.651967420097244e-05
  kind: absolute
initial_error_theta:
  low: 0.004335245247228656
  high: 0.004335245247228656
  kind: absolute
episode_time: 10.0
control_dt: 0.001
substeps: 10
decision_period: 10
envelope_x: 0.25
envelope_theta: 1.0

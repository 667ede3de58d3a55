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
    low: 0.29464277748615403
    high: 0.29464277748615403
    kind: relative
  m_arm:
    low: 0.17226605481559681
    high: 0.17226605481559681
    kind: relative
  inertia_arm:
    low: -0.008905146662407715
    high: -0.008905146662407715
    kind: relative
  l_com:
    low: 0.24503124778614488
    high: 0.24503124778614488
    kind: relative
  inclination:
    low: 1.5357058596740845
    high: 1.5357058596740845
    kind: absolute
  inclination_error:
    low: 0.000982853888094229
    high: 0.000982853888094229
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
    low: 0.037396288506547914
    high: 0.037396288506547914
    kind: relative
disturbances:
  constant_x:
    low: 1.765354196750362
    high: 1.765354196750362
    kind: absolute
  constant_theta:
    low: 0.3162202776298836
    high: 0.3162202776298836
    kind: absolute
  step_x:
    low: -8.7604261779592
    high: -8.7604261779592
    kind: absolute
  step_theta:
    low: -0.2928678280690739
    high: -0.2928678280690739
    kind: absolute
  step_time:
    low: 1.717455007795291
    high: 1.717455007795291
    kind: absolute
  sine_x:
    low: 1.8423533861991777
    high: 1.8423533861991777
    kind: absolute
  sine_theta:
    low: 0.2137929558116358
    high: 0.2137929558116358
    kind: absolute
  sine_frequency:
    low: 1.7809690097675033
    high: 1.7809690097675033
    kind: absolute
  impact_rate: 0.5
  impact_x:
    low: 48.11604074526484
    high: 48.11604074526484
    kind: absolute
  impact_theta:
    low: 1.689878959479396
    high: 1.689878959479396
    kind: absolute
  impact_duration:
    low: 0.05511650054353165
    high: 0.05511650054353165
    kind: absolute
  cable_base:
    low: 1.6161138047016468
    high: 1.6161138047016468
    kind: absolute
  cable_gain:
    low: 11.75909374600082
    high: 11.75909374600082
    kind: absolute
  seam_force:
    low: 19.99996744352908
    high: 19.99996744352908
    kind: absolute
  seam_spacing:
    low: 0.2270344101821953
    high: 0.2270344101821953
    kind: absolute
  seam_width: 0.005
sensors:
  noise_x:
    low: 9.572173498820313e-05
    high: 9.572173498820313e-05
    kind: absolute
  noise_theta:
    low: 0.0006555875520329867
    high: 0.0006555875520329867
    kind: absolute
  resolution_x: 0.0
  resolution_theta: 0.0
actuators:
  tau_max:
  - 250.0
  - 12.0
  time_constant:
    low: 0.003916872716540155
    high: 0.003916872716540155
    kind: absolute
reference:
  kind: scan
  amplitude_x:
    low: 0.19769435234118166
    high: 0.19769435234118166
    kind: absolute
  amplitude_theta:
    low: 0.45758186949368107
    high: 0.45758186949368107
    kind: absolute
  frequency_x:
    low: 0.39242530760488004
    high: 0.39242530760488004
    kind: absolute
  frequency_theta:
    low: 0.4977349900290907
    high: 0.4977349900290907
    kind: absolute
  random_phase: true
  segment_time:
    low: 1.0666245127255258
    high: 1.0666245127255258
    kind: absolute
  scan_step:
    low: 0.09986828378703042
    high: 0.09986828378703042
    kind: absolute
reward:
  scale_x: 0.01
  scale_theta: 0.05
  effort_weight: 0.01
  smoothness_weight: 0.01
  torque_variation_weight: 0.0
initial_error_x:
  low: 0.0007948251798676233
  high: 0.0007948251798676233
  kind: absolute
initial_error_theta:
  low: -0.03663392870796513
  high: -0.03663392870796513
  kind: absolute
episode_time: 10.0
control_dt: 0.001
substeps: 10
decision_period: 10
envelope_x: 0.25
envelope_theta: 1.0

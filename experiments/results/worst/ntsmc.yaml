name: randomized-worst-1
description: 'worst case of ntsmc on randomized: rank 1 (episode seed 0)'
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
    low: 0.29536212946640145
    high: 0.29536212946640145
    kind: relative
  m_arm:
    low: 0.07960874400089296
    high: 0.07960874400089296
    kind: relative
  inertia_arm:
    low: 0.23044588424832152
    high: 0.23044588424832152
    kind: relative
  l_com:
    low: -0.16731871755231748
    high: -0.16731871755231748
    kind: relative
  inclination:
    low: -1.3827607161884532
    high: -1.3827607161884532
    kind: absolute
  inclination_error:
    low: -0.03477147653165403
    high: -0.03477147653165403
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
    low: 0.2932361883923171
    high: 0.2932361883923171
    kind: relative
disturbances:
  constant_x:
    low: 11.042473343397752
    high: 11.042473343397752
    kind: absolute
  constant_theta:
    low: -0.49972745511278327
    high: -0.49972745511278327
    kind: absolute
  step_x:
    low: 12.271939059333612
    high: 12.271939059333612
    kind: absolute
  step_theta:
    low: -0.43237132631063
    high: -0.43237132631063
    kind: absolute
  step_time:
    low: 6.072073333776538
    high: 6.072073333776538
    kind: absolute
  sine_x:
    low: 8.335336767046156
    high: 8.335336767046156
    kind: absolute
  sine_theta:
    low: 0.038060851684520294
    high: 0.038060851684520294
    kind: absolute
  sine_frequency:
    low: 0.638980762850887
    high: 0.638980762850887
    kind: absolute
  impact_rate: 0.5
  impact_x:
    low: 36.436117366886705
    high: 36.436117366886705
    kind: absolute
  impact_theta:
    low: 0.5349614510528794
    high: 0.5349614510528794
    kind: absolute
  impact_duration:
    low: 0.06558327830610576
    high: 0.06558327830610576
    kind: absolute
  cable_base:
    low: 1.3731682616667629
    high: 1.3731682616667629
    kind: absolute
  cable_gain:
    low: 18.585893212055485
    high: 18.585893212055485
    kind: absolute
  seam_force:
    low: 5.41514354521355
    high: 5.41514354521355
    kind: absolute
  seam_spacing:
    low: 0.3592634733875988
    high: 0.3592634733875988
    kind: absolute
  seam_width: 0.005
sensors:
  noise_x:
    low: 1.0069861644411167e-05
    high: 1.0069861644411167e-05
    kind: absolute
  noise_theta:
    low: 0.0005071376325914805
    high: 0.0005071376325914805
    kind: absolute
  resolution_x: 0.0
  resolution_theta: 0.0
actuators:
  tau_max:
  - 250.0
  - 12.0
  time_constant:
    low: 0.0009542509696164636
    high: 0.0009542509696164636
    kind: absolute
reference:
  kind: min_jerk
  amplitude_x:
    low: 0.18724669568012003
    high: 0.18724669568012003
    kind: absolute
  amplitude_theta:
    low: 0.4310411530459466
    high: 0.4310411530459466
    kind: absolute
  frequency_x:
    low: 0.39986998098859805
    high: 0.39986998098859805
    kind: absolute
  frequency_theta:
    low: 0.6984325656706114
    high: 0.6984325656706114
    kind: absolute
  random_phase: true
  segment_time:
    low: 1.5038817621291436
    high: 1.5038817621291436
    kind: absolute
  scan_step:
    low: 0.02288320666830919
    high: 0.02288320666830919
    kind: absolute
reward:
  scale_x: 0.01
  scale_theta: 0.05
  effort_weight: 0.01
  smoothness_weight: 0.01
  torque_variation_weight: 0.0
  quadratic_weight: 0.0
initial_error_x:
  low: 0.0022398861511473247
  high: 0.0022398861511473247
  kind: absolute
initial_error_theta:
  low: -0.012837489764517873
  high: -0.012837489764517873
  kind: absolute
episode_time: 10.0
control_dt: 0.001
substeps: 10
decision_period: 10
envelope_x: 0.25
envelope_theta: 1.0

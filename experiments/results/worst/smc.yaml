name: randomized-worst-1
description: 'worst case of smc on randomized: rank 1 (episode seed 0)'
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
    low: 0.2313661538393536
    high: 0.2313661538393536
    kind: relative
  m_arm:
    low: -0.19480352927168004
    high: -0.19480352927168004
    kind: relative
  inertia_arm:
    low: 0.20651166784569402
    high: 0.20651166784569402
    kind: relative
  l_com:
    low: -0.18277628528562034
    high: -0.18277628528562034
    kind: relative
  inclination:
    low: -1.5700040176698007
    high: -1.5700040176698007
    kind: absolute
  inclination_error:
    low: -0.021879443438567684
    high: -0.021879443438567684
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
    low: 0.299857176610599
    high: 0.299857176610599
    kind: relative
disturbances:
  constant_x:
    low: 13.831879397850557
    high: 13.831879397850557
    kind: absolute
  constant_theta:
    low: -0.49828420276165053
    high: -0.49828420276165053
    kind: absolute
  step_x:
    low: 19.504129973178557
    high: 19.504129973178557
    kind: absolute
  step_theta:
    low: -0.41493183875809897
    high: -0.41493183875809897
    kind: absolute
  step_time:
    low: 5.476598171135251
    high: 5.476598171135251
    kind: absolute
  sine_x:
    low: 9.124642391879261
    high: 9.124642391879261
    kind: absolute
  sine_theta:
    low: 0.03832954699936204
    high: 0.03832954699936204
    kind: absolute
  sine_frequency:
    low: 0.5151538753919843
    high: 0.5151538753919843
    kind: absolute
  impact_rate: 0.5
  impact_x:
    low: 37.018746883056465
    high: 37.018746883056465
    kind: absolute
  impact_theta:
    low: 0.8207256749694014
    high: 0.8207256749694014
    kind: absolute
  impact_duration:
    low: 0.04055617777418749
    high: 0.04055617777418749
    kind: absolute
  cable_base:
    low: 2.5040578036387737
    high: 2.5040578036387737
    kind: absolute
  cable_gain:
    low: 5.368402355670519
    high: 5.368402355670519
    kind: absolute
  seam_force:
    low: 8.054086501861988
    high: 8.054086501861988
    kind: absolute
  seam_spacing:
    low: 0.37226490913380395
    high: 0.37226490913380395
    kind: absolute
  seam_width: 0.005
sensors:
  noise_x:
    low: 9.729487177088133e-05
    high: 9.729487177088133e-05
    kind: absolute
  noise_theta:
    low: 0.0007958960218409625
    high: 0.0007958960218409625
    kind: absolute
  resolution_x: 0.0
  resolution_theta: 0.0
actuators:
  tau_max:
  - 250.0
  - 12.0
  time_constant:
    low: 0.0006620139639765255
    high: 0.0006620139639765255
    kind: absolute
reference:
  kind: multisine
  amplitude_x:
    low: 0.10116645515357625
    high: 0.10116645515357625
    kind: absolute
  amplitude_theta:
    low: 0.15260984002329775
    high: 0.15260984002329775
    kind: absolute
  frequency_x:
    low: 0.37695974633490115
    high: 0.37695974633490115
    kind: absolute
  frequency_theta:
    low: 0.2132378022356407
    high: 0.2132378022356407
    kind: absolute
  random_phase: true
  segment_time:
    low: 1.3313487656199858
    high: 1.3313487656199858
    kind: absolute
  scan_step:
    low: 0.0970160375746031
    high: 0.0970160375746031
    kind: absolute
reward:
  scale_x: 0.01
  scale_theta: 0.05
  effort_weight: 0.01
  smoothness_weight: 0.01
  torque_variation_weight: 0.0
  quadratic_weight: 0.0
initial_error_x:
  low: -0.0013587512835260074
  high: -0.0013587512835260074
  kind: absolute
initial_error_theta:
  low: -0.019634511945805136
  high: -0.019634511945805136
  kind: absolute
episode_time: 10.0
control_dt: 0.001
substeps: 10
decision_period: 10
envelope_x: 0.25
envelope_theta: 1.0

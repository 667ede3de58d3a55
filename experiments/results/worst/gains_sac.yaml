name: randomized-worst-1
description: 'worst case of gains_sac on randomized: rank 1 (episode seed 0)'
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
    low: 0.27533858422764407
    high: 0.27533858422764407
    kind: relative
  m_arm:
    low: 0.2831893131533511
    high: 0.2831893131533511
    kind: relative
  inertia_arm:
    low: -0.1297622413359791
    high: -0.1297622413359791
    kind: relative
  l_com:
    low: 0.06651078344631745
    high: 0.06651078344631745
    kind: relative
  inclination:
    low: -1.5501873574720066
    high: -1.5501873574720066
    kind: absolute
  inclination_error:
    low: 0.02657088048498439
    high: 0.02657088048498439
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
    low: 0.29981570406332264
    high: 0.29981570406332264
    kind: relative
disturbances:
  constant_x:
    low: 14.8629335037302
    high: 14.8629335037302
    kind: absolute
  constant_theta:
    low: 0.49836356287529826
    high: 0.49836356287529826
    kind: absolute
  step_x:
    low: 19.09701554017908
    high: 19.09701554017908
    kind: absolute
  step_theta:
    low: 0.3281578690893199
    high: 0.3281578690893199
    kind: absolute
  step_time:
    low: 5.694018211602925
    high: 5.694018211602925
    kind: absolute
  sine_x:
    low: 0.0014210846254739064
    high: 0.0014210846254739064
    kind: absolute
  sine_theta:
    low: 0.09516134847365365
    high: 0.09516134847365365
    kind: absolute
  sine_frequency:
    low: 1.7276635098642987
    high: 1.7276635098642987
    kind: absolute
  impact_rate: 0.5
  impact_x:
    low: 42.75646203043333
    high: 42.75646203043333
    kind: absolute
  impact_theta:
    low: 1.735226564204378
    high: 1.735226564204378
    kind: absolute
  impact_duration:
    low: 0.0721692218405929
    high: 0.0721692218405929
    kind: absolute
  cable_base:
    low: 0.1354926252340066
    high: 0.1354926252340066
    kind: absolute
  cable_gain:
    low: 5.503347925702863
    high: 5.503347925702863
    kind: absolute
  seam_force:
    low: 19.015236399656878
    high: 19.015236399656878
    kind: absolute
  seam_spacing:
    low: 0.4247699843764067
    high: 0.4247699843764067
    kind: absolute
  seam_width: 0.005
sensors:
  noise_x:
    low: 3.908801599542433e-05
    high: 3.908801599542433e-05
    kind: absolute
  noise_theta:
    low: 0.0003795984872051289
    high: 0.0003795984872051289
    kind: absolute
  resolution_x: 0.0
  resolution_theta: 0.0
actuators:
  tau_max:
  - 250.0
  - 12.0
  time_constant:
    low: 0.0025956758541743207
    high: 0.0025956758541743207
    kind: absolute
reference:
  kind: multisine
  amplitude_x:
    low: 0.1983280771527508
    high: 0.1983280771527508
    kind: absolute
  amplitude_theta:
    low: 0.3657581176292215
    high: 0.3657581176292215
    kind: absolute
  frequency_x:
    low: 0.2904438220626428
    high: 0.2904438220626428
    kind: absolute
  frequency_theta:
    low: 0.5564685785596257
    high: 0.5564685785596257
    kind: absolute
  random_phase: true
  segment_time:
    low: 1.8664018356470093
    high: 1.8664018356470093
    kind: absolute
  scan_step:
    low: 0.0817300873897374
    high: 0.0817300873897374
    kind: absolute
reward:
  scale_x: 0.01
  scale_theta: 0.05
  effort_weight: 0.01
  smoothness_weight: 0.01
  torque_variation_weight: 0.0
  quadratic_weight: 0.0
initial_error_x:
  low: 0.00475088845028031
  high: 0.00475088845028031
  kind: absolute
initial_error_theta:
  low: 0.04460410206497814
  high: 0.04460410206497814
  kind: absolute
episode_time: 10.0
control_dt: 0.001
substeps: 10
decision_period: 10
envelope_x: 0.25
envelope_theta: 1.0

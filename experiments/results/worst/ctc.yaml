name: randomized-worst-1
description: 'worst case of ctc on randomized: rank 1 (episode seed 0)'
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
    low: 0.2894818955639911
    high: 0.2894818955639911
    kind: relative
  m_arm:
    low: 0.2895491270309322
    high: 0.2895491270309322
    kind: relative
  inertia_arm:
    low: -0.2656304938691279
    high: -0.2656304938691279
    kind: relative
  l_com:
    low: -0.045325466465893915
    high: -0.045325466465893915
    kind: relative
  inclination:
    low: -1.5692551546865168
    high: -1.5692551546865168
    kind: absolute
  inclination_error:
    low: -0.00017581393485776448
    high: -0.00017581393485776448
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
    low: 0.23747952404541056
    high: 0.23747952404541056
    kind: relative
disturbances:
  constant_x:
    low: 13.502774382504157
    high: 13.502774382504157
    kind: absolute
  constant_theta:
    low: -0.16439481121189237
    high: -0.16439481121189237
    kind: absolute
  step_x:
    low: 11.919549571373459
    high: 11.919549571373459
    kind: absolute
  step_theta:
    low: 0.277191586988941
    high: 0.277191586988941
    kind: absolute
  step_time:
    low: 6.042120454529508
    high: 6.042120454529508
    kind: absolute
  sine_x:
    low: 8.833026032903328
    high: 8.833026032903328
    kind: absolute
  sine_theta:
    low: 0.1335156363948582
    high: 0.1335156363948582
    kind: absolute
  sine_frequency:
    low: 2.998270511378226
    high: 2.998270511378226
    kind: absolute
  impact_rate: 0.5
  impact_x:
    low: 58.92057043501593
    high: 58.92057043501593
    kind: absolute
  impact_theta:
    low: 0.8261223799830635
    high: 0.8261223799830635
    kind: absolute
  impact_duration:
    low: 0.04299150989636566
    high: 0.04299150989636566
    kind: absolute
  cable_base:
    low: 4.295616809707468
    high: 4.295616809707468
    kind: absolute
  cable_gain:
    low: 16.456279682443533
    high: 16.456279682443533
    kind: absolute
  seam_force:
    low: 15.54258987044151
    high: 15.54258987044151
    kind: absolute
  seam_spacing:
    low: 0.3543057067285521
    high: 0.3543057067285521
    kind: absolute
  seam_width: 0.005
sensors:
  noise_x:
    low: 5.2731285405745614e-05
    high: 5.2731285405745614e-05
    kind: absolute
  noise_theta:
    low: 2.261612661068138e-06
    high: 2.261612661068138e-06
    kind: absolute
  resolution_x: 0.0
  resolution_theta: 0.0
actuators:
  tau_max:
  - 250.0
  - 12.0
  time_constant:
    low: 0.0024869863178397784
    high: 0.0024869863178397784
    kind: absolute
reference:
  kind: sinusoid
  amplitude_x:
    low: 0.18504226154153097
    high: 0.18504226154153097
    kind: absolute
  amplitude_theta:
    low: 0.13254106662945622
    high: 0.13254106662945622
    kind: absolute
  frequency_x:
    low: 0.3534311029868342
    high: 0.3534311029868342
    kind: absolute
  frequency_theta:
    low: 0.5585567145653384
    high: 0.5585567145653384
    kind: absolute
  random_phase: true
  segment_time:
    low: 2.2560073594363885
    high: 2.2560073594363885
    kind: absolute
  scan_step:
    low: 0.09976198718824834
    high: 0.09976198718824834
    kind: absolute
reward:
  scale_x: 0.01
  scale_theta: 0.05
  effort_weight: 0.01
  smoothness_weight: 0.01
  torque_variation_weight: 0.0
  quadratic_weight: 0.0
initial_error_x:
  low: 0.004063672869970089
  high: 0.004063672869970089
  kind: absolute
initial_error_theta:
  low: -0.038859618451459736
  high: -0.038859618451459736
  kind: absolute
episode_time: 10.0
control_dt: 0.001
substeps: 10
decision_period: 10
envelope_x: 0.25
envelope_theta: 1.0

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
    low: 0.21642189154306707
    high: 0.21642189154306707
    kind: relative
  m_arm:
    low: 0.11776374765267023
    high: 0.11776374765267023
    kind: relative
  inertia_arm:
    low: -0.03862574495569776
    high: -0.03862574495569776
    kind: relative
  l_com:
    low: -0.26501574551798085
    high: -0.26501574551798085
    kind: relative
  inclination:
    low: -1.5434772955908154
    high: -1.5434772955908154
    kind: absolute
  inclination_error:
    low: -0.030447878909971318
    high: -0.030447878909971318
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
    low: 0.2466355715916962
    high: 0.2466355715916962
    kind: relative
disturbances:
  constant_x:
    low: 14.783056807404389
    high: 14.783056807404389
    kind: absolute
  constant_theta:
    low: -0.35842772449377375
    high: -0.35842772449377375
    kind: absolute
  step_x:
    low: 17.677452751337768
    high: 17.677452751337768
    kind: absolute
  step_theta:
    low: 0.0672466100937068
    high: 0.0672466100937068
    kind: absolute
  step_time:
    low: 1.000592118963219
    high: 1.000592118963219
    kind: absolute
  sine_x:
    low: 3.447861299872246
    high: 3.447861299872246
    kind: absolute
  sine_theta:
    low: 0.03972172392506102
    high: 0.03972172392506102
    kind: absolute
  sine_frequency:
    low: 2.4445143314386346
    high: 2.4445143314386346
    kind: absolute
  impact_rate: 0.5
  impact_x:
    low: 25.55170721457195
    high: 25.55170721457195
    kind: absolute
  impact_theta:
    low: 0.6644251821708242
    high: 0.6644251821708242
    kind: absolute
  impact_duration:
    low: 0.026904415452733373
    high: 0.026904415452733373
    kind: absolute
  cable_base:
    low: 0.4141902334343331
    high: 0.4141902334343331
    kind: absolute
  cable_gain:
    low: 10.89966598059311
    high: 10.89966598059311
    kind: absolute
  seam_force:
    low: 6.526416657572174
    high: 6.526416657572174
    kind: absolute
  seam_spacing:
    low: 0.2900403331431655
    high: 0.2900403331431655
    kind: absolute
  seam_width: 0.005
sensors:
  noise_x:
    low: 3.8151573398450616e-05
    high: 3.8151573398450616e-05
    kind: absolute
  noise_theta:
    low: 0.0009988329897976616
    high: 0.0009988329897976616
    kind: absolute
  resolution_x: 0.0
  resolution_theta: 0.0
actuators:
  tau_max:
  - 250.0
  - 12.0
  time_constant:
    low: 0.001253333327418622
    high: 0.001253333327418622
    kind: absolute
reference:
  kind: multisine
  amplitude_x:
    low: 0.16722185709293957
    high: 0.16722185709293957
    kind: absolute
  amplitude_theta:
    low: 0.14285921315675726
    high: 0.14285921315675726
    kind: absolute
  frequency_x:
    low: 0.37148863734147564
    high: 0.37148863734147564
    kind: absolute
  frequency_theta:
    low: 0.5272117092953413
    high: 0.5272117092953413
    kind: absolute
  random_phase: true
  segment_time:
    low: 2.1905254928905027
    high: 2.1905254928905027
    kind: absolute
  scan_step:
    low: 0.09078108970336624
    high: 0.09078108970336624
    kind: absolute
reward:
  scale_x: 0.01
  scale_theta: 0.05
  effort_weight: 0.01
  smoothness_weight: 0.01
  torque_variation_weight: 0.0
  quadratic_weight: 0.0
initial_error_x:
  low: 0.004342679480133745
  high: 0.004342679480133745
  kind: absolute
initial_error_theta:
  low: -0.009137393728854339
  high: -0.009137393728854339
  kind: absolute
episode_time: 10.0
control_dt: 0.001
substeps: 10
decision_period: 10
envelope_x: 0.25
envelope_theta: 1.0

name: randomized-worst-1
description: 'worst case of residual_sac on randomized: rank 1 (episode seed 0)'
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
    low: 0.2608540316542067
    high: 0.2608540316542067
    kind: relative
  m_arm:
    low: 0.2968182780419421
    high: 0.2968182780419421
    kind: relative
  inertia_arm:
    low: -0.038130416876777706
    high: -0.038130416876777706
    kind: relative
  l_com:
    low: 0.051402331779474064
    high: 0.051402331779474064
    kind: relative
  inclination:
    low: -1.5462086211814314
    high: -1.5462086211814314
    kind: absolute
  inclination_error:
    low: -0.0037844135400740345
    high: -0.0037844135400740345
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
    low: 0.29607863913564997
    high: 0.29607863913564997
    kind: relative
disturbances:
  constant_x:
    low: 10.156593566362204
    high: 10.156593566362204
    kind: absolute
  constant_theta:
    low: -0.39478689906542314
    high: -0.39478689906542314
    kind: absolute
  step_x:
    low: 15.37740822712292
    high: 15.37740822712292
    kind: absolute
  step_theta:
    low: 0.4570847192245766
    high: 0.4570847192245766
    kind: absolute
  step_time:
    low: 4.652332275523797
    high: 4.652332275523797
    kind: absolute
  sine_x:
    low: 5.368885865022996
    high: 5.368885865022996
    kind: absolute
  sine_theta:
    low: 0.28846076416242605
    high: 0.28846076416242605
    kind: absolute
  sine_frequency:
    low: 0.5109264399251705
    high: 0.5109264399251705
    kind: absolute
  impact_rate: 0.5
  impact_x:
    low: 53.674738091226395
    high: 53.674738091226395
    kind: absolute
  impact_theta:
    low: 1.7099011866637488
    high: 1.7099011866637488
    kind: absolute
  impact_duration:
    low: 0.05419391117318878
    high: 0.05419391117318878
    kind: absolute
  cable_base:
    low: 2.7396171712171338
    high: 2.7396171712171338
    kind: absolute
  cable_gain:
    low: 9.921307977830763
    high: 9.921307977830763
    kind: absolute
  seam_force:
    low: 9.189449981874358
    high: 9.189449981874358
    kind: absolute
  seam_spacing:
    low: 0.4978143082854982
    high: 0.4978143082854982
    kind: absolute
  seam_width: 0.005
sensors:
  noise_x:
    low: 2.8848757181787795e-05
    high: 2.8848757181787795e-05
    kind: absolute
  noise_theta:
    low: 0.0008775555535921742
    high: 0.0008775555535921742
    kind: absolute
  resolution_x: 0.0
  resolution_theta: 0.0
actuators:
  tau_max:
  - 250.0
  - 12.0
  time_constant:
    low: 0.0021034813405619774
    high: 0.0021034813405619774
    kind: absolute
reference:
  kind: sinusoid
  amplitude_x:
    low: 0.17760385291723446
    high: 0.17760385291723446
    kind: absolute
  amplitude_theta:
    low: 0.17783733313917688
    high: 0.17783733313917688
    kind: absolute
  frequency_x:
    low: 0.38568289749200113
    high: 0.38568289749200113
    kind: absolute
  frequency_theta:
    low: 0.752142307829023
    high: 0.752142307829023
    kind: absolute
  random_phase: true
  segment_time:
    low: 2.1162896668918325
    high: 2.1162896668918325
    kind: absolute
  scan_step:
    low: 0.04305868373869189
    high: 0.04305868373869189
    kind: absolute
reward:
  scale_x: 0.01
  scale_theta: 0.05
  effort_weight: 0.01
  smoothness_weight: 0.01
  torque_variation_weight: 0.0
  quadratic_weight: 0.0
initial_error_x:
  low: 0.004110696955804038
  high: 0.004110696955804038
  kind: absolute
initial_error_theta:
  low: -0.02979467510015056
  high: -0.02979467510015056
  kind: absolute
episode_time: 10.0
control_dt: 0.001
substeps: 10
decision_period: 10
envelope_x: 0.25
envelope_theta: 1.0

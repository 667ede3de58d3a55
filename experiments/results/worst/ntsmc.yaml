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
    low: 0.29716176716628656
    high: 0.29716176716628656
    kind: relative
  m_arm:
    low: 0.08112231766883315
    high: 0.08112231766883315
    kind: relative
  inertia_arm:
    low: 0.28692251927571527
    high: 0.28692251927571527
    kind: relative
  l_com:
    low: -0.28587192373687204
    high: -0.28587192373687204
    kind: relative
  inclination:
    low: -1.5707954222573124
    high: -1.5707954222573124
    kind: absolute
  inclination_error:
    low: -0.013577419051149939
    high: -0.013577419051149939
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
    low: 0.14862118502477206
    high: 0.14862118502477206
    kind: relative
disturbances:
  constant_x:
    low: 14.941573807652372
    high: 14.941573807652372
    kind: absolute
  constant_theta:
    low: -0.4850161051072941
    high: -0.4850161051072941
    kind: absolute
  step_x:
    low: 17.401409099838247
    high: 17.401409099838247
    kind: absolute
  step_theta:
    low: -0.17109479772961694
    high: -0.17109479772961694
    kind: absolute
  step_time:
    low: 6.079834406196261
    high: 6.079834406196261
    kind: absolute
  sine_x:
    low: 4.579985230256253
    high: 4.579985230256253
    kind: absolute
  sine_theta:
    low: 0.15786584247096155
    high: 0.15786584247096155
    kind: absolute
  sine_frequency:
    low: 0.7657055464259637
    high: 0.7657055464259637
    kind: absolute
  impact_rate: 0.5
  impact_x:
    low: 41.16299606797932
    high: 41.16299606797932
    kind: absolute
  impact_theta:
    low: 1.622911546541461
    high: 1.622911546541461
    kind: absolute
  impact_duration:
    low: 0.07995444256334745
    high: 0.07995444256334745
    kind: absolute
  cable_base:
    low: 3.622139462025115
    high: 3.622139462025115
    kind: absolute
  cable_gain:
    low: 10.017437134273136
    high: 10.017437134273136
    kind: absolute
  seam_force:
    low: 7.984072469503802
    high: 7.984072469503802
    kind: absolute
  seam_spacing:
    low: 0.450181813705097
    high: 0.450181813705097
    kind: absolute
  seam_width: 0.005
sensors:
  noise_x:
    low: 6.269439153103208e-05
    high: 6.269439153103208e-05
    kind: absolute
  noise_theta:
    low: 0.0005075084930225732
    high: 0.0005075084930225732
    kind: absolute
  resolution_x: 0.0
  resolution_theta: 0.0
actuators:
  tau_max:
  - 250.0
  - 12.0
  time_constant:
    low: 0.0019699033678472117
    high: 0.0019699033678472117
    kind: absolute
reference:
  kind: sinusoid
  amplitude_x:
    low: 0.13612760227171994
    high: 0.13612760227171994
    kind: absolute
  amplitude_theta:
    low: 0.19049380087783566
    high: 0.19049380087783566
    kind: absolute
  frequency_x:
    low: 0.33481893719660183
    high: 0.33481893719660183
    kind: absolute
  frequency_theta:
    low: 0.37083700478193937
    high: 0.37083700478193937
    kind: absolute
  random_phase: true
  segment_time:
    low: 2.2919976102287913
    high: 2.2919976102287913
    kind: absolute
  scan_step:
    low: 0.05157750464014882
    high: 0.05157750464014882
    kind: absolute
reward:
  scale_x: 0.01
  scale_theta: 0.05
  effort_weight: 0.01
  smoothness_weight: 0.01
  torque_variation_weight: 0.0
  quadratic_weight: 0.0
initial_error_x:
  low: -0.004981698954718392
  high: -0.004981698954718392
  kind: absolute
initial_error_theta:
  low: -0.02479425618720334
  high: -0.02479425618720334
  kind: absolute
episode_time: 10.0
control_dt: 0.001
substeps: 10
decision_period: 10
envelope_x: 0.25
envelope_theta: 1.0

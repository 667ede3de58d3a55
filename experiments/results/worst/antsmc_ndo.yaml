name: randomized-worst-1
description: 'worst case of antsmc_ndo on randomized: rank 1 (episode seed 0)'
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
    low: 0.2837392614207401
    high: 0.2837392614207401
    kind: relative
  m_arm:
    low: 0.04462958106663223
    high: 0.04462958106663223
    kind: relative
  inertia_arm:
    low: -0.2559596055108849
    high: -0.2559596055108849
    kind: relative
  l_com:
    low: 0.10724991701110514
    high: 0.10724991701110514
    kind: relative
  inclination:
    low: 1.568958000486556
    high: 1.568958000486556
    kind: absolute
  inclination_error:
    low: -0.005437875209978783
    high: -0.005437875209978783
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
    low: 0.2121965824343534
    high: 0.2121965824343534
    kind: relative
disturbances:
  constant_x:
    low: -10.330869382045012
    high: -10.330869382045012
    kind: absolute
  constant_theta:
    low: 0.29307827787903673
    high: 0.29307827787903673
    kind: absolute
  step_x:
    low: -19.155045629107377
    high: -19.155045629107377
    kind: absolute
  step_theta:
    low: -0.10672341431483895
    high: -0.10672341431483895
    kind: absolute
  step_time:
    low: 5.4126017065257
    high: 5.4126017065257
    kind: absolute
  sine_x:
    low: 7.175773925335516
    high: 7.175773925335516
    kind: absolute
  sine_theta:
    low: 0.03406429983047853
    high: 0.03406429983047853
    kind: absolute
  sine_frequency:
    low: 0.6899096116242402
    high: 0.6899096116242402
    kind: absolute
  impact_rate: 0.5
  impact_x:
    low: 36.92381863580037
    high: 36.92381863580037
    kind: absolute
  impact_theta:
    low: 1.4934546584646204
    high: 1.4934546584646204
    kind: absolute
  impact_duration:
    low: 0.07812275587667267
    high: 0.07812275587667267
    kind: absolute
  cable_base:
    low: 4.987349813998806
    high: 4.987349813998806
    kind: absolute
  cable_gain:
    low: 19.940084616343395
    high: 19.940084616343395
    kind: absolute
  seam_force:
    low: 14.937353032954652
    high: 14.937353032954652
    kind: absolute
  seam_spacing:
    low: 0.27480179360438434
    high: 0.27480179360438434
    kind: absolute
  seam_width: 0.005
sensors:
  noise_x:
    low: 3.601581896468139e-05
    high: 3.601581896468139e-05
    kind: absolute
  noise_theta:
    low: 0.0003528696528436781
    high: 0.0003528696528436781
    kind: absolute
  resolution_x: 0.0
  resolution_theta: 0.0
actuators:
  tau_max:
  - 250.0
  - 12.0
  time_constant:
    low: 0.004157992020818275
    high: 0.004157992020818275
    kind: absolute
reference:
  kind: scan
  amplitude_x:
    low: 0.1307028838720925
    high: 0.1307028838720925
    kind: absolute
  amplitude_theta:
    low: 0.4127548483531539
    high: 0.4127548483531539
    kind: absolute
  frequency_x:
    low: 0.19918448439264502
    high: 0.19918448439264502
    kind: absolute
  frequency_theta:
    low: 0.6331210661454088
    high: 0.6331210661454088
    kind: absolute
  random_phase: true
  segment_time:
    low: 1.2443223358332163
    high: 1.2443223358332163
    kind: absolute
  scan_step:
    low: 0.09971408738145564
    high: 0.09971408738145564
    kind: absolute
reward:
  scale_x: 0.01
  scale_theta: 0.05
  effort_weight: 0.01
  smoothness_weight: 0.01
  torque_variation_weight: 0.0
  quadratic_weight: 0.0
initial_error_x:
  low: 0.002098177704336651
  high: 0.002098177704336651
  kind: absolute
initial_error_theta:
  low: 0.0467660140314259
  high: 0.0467660140314259
  kind: absolute
episode_time: 10.0
control_dt: 0.001
substeps: 10
decision_period: 10
envelope_x: 0.25
envelope_theta: 1.0

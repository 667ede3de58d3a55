name: randomized-worst-1
description: 'worst case of mpc on randomized: rank 1 (episode seed 0)'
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
    low: 0.29960081050884996
    high: 0.29960081050884996
    kind: relative
  m_arm:
    low: 0.2999839685757996
    high: 0.2999839685757996
    kind: relative
  inertia_arm:
    low: -0.01736300588553441
    high: -0.01736300588553441
    kind: relative
  l_com:
    low: 0.11719191038953425
    high: 0.11719191038953425
    kind: relative
  inclination:
    low: -1.5587502897662757
    high: -1.5587502897662757
    kind: absolute
  inclination_error:
    low: -0.004862260928119668
    high: -0.004862260928119668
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
    low: 0.09967715070860467
    high: 0.09967715070860467
    kind: relative
disturbances:
  constant_x:
    low: 14.844390011966311
    high: 14.844390011966311
    kind: absolute
  constant_theta:
    low: -0.11094929973059664
    high: -0.11094929973059664
    kind: absolute
  step_x:
    low: 3.2792883156701045
    high: 3.2792883156701045
    kind: absolute
  step_theta:
    low: 0.4490687622636915
    high: 0.4490687622636915
    kind: absolute
  step_time:
    low: 7.2753061031753665
    high: 7.2753061031753665
    kind: absolute
  sine_x:
    low: 9.968642061760992
    high: 9.968642061760992
    kind: absolute
  sine_theta:
    low: 0.18123119132240983
    high: 0.18123119132240983
    kind: absolute
  sine_frequency:
    low: 0.5014810684911837
    high: 0.5014810684911837
    kind: absolute
  impact_rate: 0.5
  impact_x:
    low: 20.01209407347716
    high: 20.01209407347716
    kind: absolute
  impact_theta:
    low: 0.6923390607110288
    high: 0.6923390607110288
    kind: absolute
  impact_duration:
    low: 0.054116679266152434
    high: 0.054116679266152434
    kind: absolute
  cable_base:
    low: 3.19822295179851
    high: 3.19822295179851
    kind: absolute
  cable_gain:
    low: 19.591183256250638
    high: 19.591183256250638
    kind: absolute
  seam_force:
    low: 12.647588634453134
    high: 12.647588634453134
    kind: absolute
  seam_spacing:
    low: 0.30303075288618403
    high: 0.30303075288618403
    kind: absolute
  seam_width: 0.005
sensors:
  noise_x:
    low: 9.37858146486483e-05
    high: 9.37858146486483e-05
    kind: absolute
  noise_theta:
    low: 0.0005219195133717865
    high: 0.0005219195133717865
    kind: absolute
  resolution_x: 0.0
  resolution_theta: 0.0
actuators:
  tau_max:
  - 250.0
  - 12.0
  time_constant:
    low: 0.002524959219092533
    high: 0.002524959219092533
    kind: absolute
reference:
  kind: sinusoid
  amplitude_x:
    low: 0.1989362698089443
    high: 0.1989362698089443
    kind: absolute
  amplitude_theta:
    low: 0.5733753738404652
    high: 0.5733753738404652
    kind: absolute
  frequency_x:
    low: 0.3926585741314397
    high: 0.3926585741314397
    kind: absolute
  frequency_theta:
    low: 0.3152400952121893
    high: 0.3152400952121893
    kind: absolute
  random_phase: true
  segment_time:
    low: 2.080241741392876
    high: 2.080241741392876
    kind: absolute
  scan_step:
    low: 0.03015507529058594
    high: 0.03015507529058594
    kind: absolute
reward:
  scale_x: 0.01
  scale_theta: 0.05
  effort_weight: 0.01
  smoothness_weight: 0.01
  torque_variation_weight: 0.0
  quadratic_weight: 0.0
initial_error_x:
  low: 0.0008926206406730409
  high: 0.0008926206406730409
  kind: absolute
initial_error_theta:
  low: -0.006675357339444368
  high: -0.006675357339444368
  kind: absolute
episode_time: 10.0
control_dt: 0.001
substeps: 10
decision_period: 10
envelope_x: 0.25
envelope_theta: 1.0

name: randomized-worst-1
description: 'worst case of pid on randomized: rank 1 (episode seed 0)'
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
    low: 0.2793472695661717
    high: 0.2793472695661717
    kind: relative
  m_arm:
    low: 0.26256766448650953
    high: 0.26256766448650953
    kind: relative
  inertia_arm:
    low: 0.02506194611140178
    high: 0.02506194611140178
    kind: relative
  l_com:
    low: 0.020266949139139623
    high: 0.020266949139139623
    kind: relative
  inclination:
    low: -1.5707960072187557
    high: -1.5707960072187557
    kind: absolute
  inclination_error:
    low: 0.031898106584750334
    high: 0.031898106584750334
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
    low: 0.13314928670476522
    high: 0.13314928670476522
    kind: relative
disturbances:
  constant_x:
    low: 11.287533754252777
    high: 11.287533754252777
    kind: absolute
  constant_theta:
    low: 0.3521375540901557
    high: 0.3521375540901557
    kind: absolute
  step_x:
    low: 19.890888908392753
    high: 19.890888908392753
    kind: absolute
  step_theta:
    low: -0.4151057269848719
    high: -0.4151057269848719
    kind: absolute
  step_time:
    low: 3.206723234436402
    high: 3.206723234436402
    kind: absolute
  sine_x:
    low: 8.244102426520003
    high: 8.244102426520003
    kind: absolute
  sine_theta:
    low: 0.19388172007067359
    high: 0.19388172007067359
    kind: absolute
  sine_frequency:
    low: 1.6788705705952087
    high: 1.6788705705952087
    kind: absolute
  impact_rate: 0.5
  impact_x:
    low: 48.385393465444906
    high: 48.385393465444906
    kind: absolute
  impact_theta:
    low: 1.8861487622354458
    high: 1.8861487622354458
    kind: absolute
  impact_duration:
    low: 0.07982375029032765
    high: 0.07982375029032765
    kind: absolute
  cable_base:
    low: 2.3678969524689424
    high: 2.3678969524689424
    kind: absolute
  cable_gain:
    low: 15.483671704787216
    high: 15.483671704787216
    kind: absolute
  seam_force:
    low: 9.905079565988302
    high: 9.905079565988302
    kind: absolute
  seam_spacing:
    low: 0.25818998900741635
    high: 0.25818998900741635
    kind: absolute
  seam_width: 0.005
sensors:
  noise_x:
    low: 6.31326658652988e-05
    high: 6.31326658652988e-05
    kind: absolute
  noise_theta:
    low: 4.6738131035651865e-05
    high: 4.6738131035651865e-05
    kind: absolute
  resolution_x: 0.0
  resolution_theta: 0.0
actuators:
  tau_max:
  - 250.0
  - 12.0
  time_constant:
    low: 0.0038321739083256607
    high: 0.0038321739083256607
    kind: absolute
reference:
  kind: sinusoid
  amplitude_x:
    low: 0.19997328042965778
    high: 0.19997328042965778
    kind: absolute
  amplitude_theta:
    low: 0.4783012181064842
    high: 0.4783012181064842
    kind: absolute
  frequency_x:
    low: 0.3919635548177923
    high: 0.3919635548177923
    kind: absolute
  frequency_theta:
    low: 0.313587853521706
    high: 0.313587853521706
    kind: absolute
  random_phase: true
  segment_time:
    low: 1.069721110610637
    high: 1.069721110610637
    kind: absolute
  scan_step:
    low: 0.05092214713779863
    high: 0.05092214713779863
    kind: absolute
reward:
  scale_x: 0.01
  scale_theta: 0.05
  effort_weight: 0.01
  smoothness_weight: 0.01
  torque_variation_weight: 0.0
  quadratic_weight: 0.0
initial_error_x:
  low: 0.0010176267448129264
  high: 0.0010176267448129264
  kind: absolute
initial_error_theta:
  low: 0.042741238123483696
  high: 0.042741238123483696
  kind: absolute
episode_time: 10.0
control_dt: 0.001
substeps: 10
decision_period: 10
envelope_x: 0.25
envelope_theta: 1.0

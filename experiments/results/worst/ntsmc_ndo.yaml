name: randomized-worst-1
description: 'worst case of ntsmc_ndo on randomized: rank 1 (episode seed 0)'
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
    low: 0.2938290513819916
    high: 0.2938290513819916
    kind: relative
  m_arm:
    low: 0.042040513382558986
    high: 0.042040513382558986
    kind: relative
  inertia_arm:
    low: 0.21430108610650106
    high: 0.21430108610650106
    kind: relative
  l_com:
    low: 0.282411102318647
    high: 0.282411102318647
    kind: relative
  inclination:
    low: -1.5102498324215803
    high: -1.5102498324215803
    kind: absolute
  inclination_error:
    low: 0.017405403991587187
    high: 0.017405403991587187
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
    low: 0.29885545611211267
    high: 0.29885545611211267
    kind: relative
disturbances:
  constant_x:
    low: -4.116331942172659
    high: -4.116331942172659
    kind: absolute
  constant_theta:
    low: -0.020462446398549328
    high: -0.020462446398549328
    kind: absolute
  step_x:
    low: -5.489938652888446
    high: -5.489938652888446
    kind: absolute
  step_theta:
    low: 0.3419654422052659
    high: 0.3419654422052659
    kind: absolute
  step_time:
    low: 3.422405530977205
    high: 3.422405530977205
    kind: absolute
  sine_x:
    low: 4.8201665783287595
    high: 4.8201665783287595
    kind: absolute
  sine_theta:
    low: 0.09535302268896063
    high: 0.09535302268896063
    kind: absolute
  sine_frequency:
    low: 0.6592060555623964
    high: 0.6592060555623964
    kind: absolute
  impact_rate: 0.5
  impact_x:
    low: 53.72561162787508
    high: 53.72561162787508
    kind: absolute
  impact_theta:
    low: 1.660807420148395
    high: 1.660807420148395
    kind: absolute
  impact_duration:
    low: 0.04195647306103497
    high: 0.04195647306103497
    kind: absolute
  cable_base:
    low: 0.047496769897319074
    high: 0.047496769897319074
    kind: absolute
  cable_gain:
    low: 11.370982184976333
    high: 11.370982184976333
    kind: absolute
  seam_force:
    low: 11.175449267972601
    high: 11.175449267972601
    kind: absolute
  seam_spacing:
    low: 0.217752269239437
    high: 0.217752269239437
    kind: absolute
  seam_width: 0.005
sensors:
  noise_x:
    low: 5.7494673236948736e-05
    high: 5.7494673236948736e-05
    kind: absolute
  noise_theta:
    low: 0.00018232808964871832
    high: 0.00018232808964871832
    kind: absolute
  resolution_x: 0.0
  resolution_theta: 0.0
actuators:
  tau_max:
  - 250.0
  - 12.0
  time_constant:
    low: 0.0031858987532072634
    high: 0.0031858987532072634
    kind: absolute
reference:
  kind: multisine
  amplitude_x:
    low: 0.1988190968699176
    high: 0.1988190968699176
    kind: absolute
  amplitude_theta:
    low: 0.10533021131549
    high: 0.10533021131549
    kind: absolute
  frequency_x:
    low: 0.38937295514434456
    high: 0.38937295514434456
    kind: absolute
  frequency_theta:
    low: 0.2043348331582101
    high: 0.2043348331582101
    kind: absolute
  random_phase: true
  segment_time:
    low: 2.4821138215877157
    high: 2.4821138215877157
    kind: absolute
  scan_step:
    low: 0.09069586532071607
    high: 0.09069586532071607
    kind: absolute
reward:
  scale_x: 0.01
  scale_theta: 0.05
  effort_weight: 0.01
  smoothness_weight: 0.01
  torque_variation_weight: 0.0
  quadratic_weight: 0.0
initial_error_x:
  low: 0.0008273288936315433
  high: 0.0008273288936315433
  kind: absolute
initial_error_theta:
  low: 0.013857916145355129
  high: 0.013857916145355129
  kind: absolute
episode_time: 10.0
control_dt: 0.001
substeps: 10
decision_period: 10
envelope_x: 0.25
envelope_theta: 1.0

name: randomized-worst-1
description: 'worst case of residual_ppo on randomized: rank 1 (episode seed 0)'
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
    low: 0.29998650604836846
    high: 0.29998650604836846
    kind: relative
  m_arm:
    low: 0.22513489381588941
    high: 0.22513489381588941
    kind: relative
  inertia_arm:
    low: 0.15941062209125145
    high: 0.15941062209125145
    kind: relative
  l_com:
    low: 0.203248365642329
    high: 0.203248365642329
    kind: relative
  inclination:
    low: 1.544635251157167
    high: 1.544635251157167
    kind: absolute
  inclination_error:
    low: -0.01477621722556055
    high: -0.01477621722556055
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
    low: 0.008406151405132345
    high: 0.008406151405132345
    kind: relative
disturbances:
  constant_x:
    low: -7.128148999561673
    high: -7.128148999561673
    kind: absolute
  constant_theta:
    low: -0.4144649746661735
    high: -0.4144649746661735
    kind: absolute
  step_x:
    low: -9.385603783969994
    high: -9.385603783969994
    kind: absolute
  step_theta:
    low: -0.1937155946173481
    high: -0.1937155946173481
    kind: absolute
  step_time:
    low: 1.0026267753635032
    high: 1.0026267753635032
    kind: absolute
  sine_x:
    low: 9.135169069943714
    high: 9.135169069943714
    kind: absolute
  sine_theta:
    low: 0.16972965838483148
    high: 0.16972965838483148
    kind: absolute
  sine_frequency:
    low: 1.7875171330385098
    high: 1.7875171330385098
    kind: absolute
  impact_rate: 0.5
  impact_x:
    low: 42.05424095007656
    high: 42.05424095007656
    kind: absolute
  impact_theta:
    low: 0.8343685020058875
    high: 0.8343685020058875
    kind: absolute
  impact_duration:
    low: 0.07904844877931645
    high: 0.07904844877931645
    kind: absolute
  cable_base:
    low: 4.397068192431218
    high: 4.397068192431218
    kind: absolute
  cable_gain:
    low: 19.14143960421501
    high: 19.14143960421501
    kind: absolute
  seam_force:
    low: 15.263646830732558
    high: 15.263646830732558
    kind: absolute
  seam_spacing:
    low: 0.40360904580673646
    high: 0.40360904580673646
    kind: absolute
  seam_width: 0.005
sensors:
  noise_x:
    low: 6.10795577703616e-05
    high: 6.10795577703616e-05
    kind: absolute
  noise_theta:
    low: 0.0007641359378308326
    high: 0.0007641359378308326
    kind: absolute
  resolution_x: 0.0
  resolution_theta: 0.0
actuators:
  tau_max:
  - 250.0
  - 12.0
  time_constant:
    low: 0.0015276269346599684
    high: 0.0015276269346599684
    kind: absolute
reference:
  kind: multisine
  amplitude_x:
    low: 0.19998942948966247
    high: 0.19998942948966247
    kind: absolute
  amplitude_theta:
    low: 0.5822816071714125
    high: 0.5822816071714125
    kind: absolute
  frequency_x:
    low: 0.2955188331919704
    high: 0.2955188331919704
    kind: absolute
  frequency_theta:
    low: 0.3122539220631361
    high: 0.3122539220631361
    kind: absolute
  random_phase: true
  segment_time:
    low: 1.2711013830949982
    high: 1.2711013830949982
    kind: absolute
  scan_step:
    low: 0.06111194600636044
    high: 0.06111194600636044
    kind: absolute
reward:
  scale_x: 0.01
  scale_theta: 0.05
  effort_weight: 0.01
  smoothness_weight: 0.01
  torque_variation_weight: 0.0
  quadratic_weight: 0.0
initial_error_x:
  low: -0.0045049563229682755
  high: -0.0045049563229682755
  kind: absolute
initial_error_theta:
  low: -0.025108458190688344
  high: -0.025108458190688344
  kind: absolute
episode_time: 10.0
control_dt: 0.001
substeps: 10
decision_period: 10
envelope_x: 0.25
envelope_theta: 1.0

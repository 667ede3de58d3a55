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
    low: 0.27792495917285814
    high: 0.27792495917285814
    kind: relative
  m_arm:
    low: 0.0772131267976699
    high: 0.0772131267976699
    kind: relative
  inertia_arm:
    low: -0.23651751824101055
    high: -0.23651751824101055
    kind: relative
  l_com:
    low: -0.11652626603101993
    high: -0.11652626603101993
    kind: relative
  inclination:
    low: -1.3710152585509052
    high: -1.3710152585509052
    kind: absolute
  inclination_error:
    low: 0.030243486624915876
    high: 0.030243486624915876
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
    low: 0.2639533905371347
    high: 0.2639533905371347
    kind: relative
disturbances:
  constant_x:
    low: 13.322893539143518
    high: 13.322893539143518
    kind: absolute
  constant_theta:
    low: -0.31121547184441184
    high: -0.31121547184441184
    kind: absolute
  step_x:
    low: 19.882145818572397
    high: 19.882145818572397
    kind: absolute
  step_theta:
    low: -0.21658830278629765
    high: -0.21658830278629765
    kind: absolute
  step_time:
    low: 5.777450996394076
    high: 5.777450996394076
    kind: absolute
  sine_x:
    low: 6.128067522687818
    high: 6.128067522687818
    kind: absolute
  sine_theta:
    low: 0.21356423090470641
    high: 0.21356423090470641
    kind: absolute
  sine_frequency:
    low: 2.1905755062564207
    high: 2.1905755062564207
    kind: absolute
  impact_rate: 0.5
  impact_x:
    low: 57.481465313948526
    high: 57.481465313948526
    kind: absolute
  impact_theta:
    low: 1.3722910432736395
    high: 1.3722910432736395
    kind: absolute
  impact_duration:
    low: 0.07702553689852647
    high: 0.07702553689852647
    kind: absolute
  cable_base:
    low: 4.117690960165564
    high: 4.117690960165564
    kind: absolute
  cable_gain:
    low: 17.944463923480644
    high: 17.944463923480644
    kind: absolute
  seam_force:
    low: 17.790646538154185
    high: 17.790646538154185
    kind: absolute
  seam_spacing:
    low: 0.4600570313296883
    high: 0.4600570313296883
    kind: absolute
  seam_width: 0.005
sensors:
  noise_x:
    low: 4.356428686448511e-05
    high: 4.356428686448511e-05
    kind: absolute
  noise_theta:
    low: 0.0008402464140022935
    high: 0.0008402464140022935
    kind: absolute
  resolution_x: 0.0
  resolution_theta: 0.0
actuators:
  tau_max:
  - 250.0
  - 12.0
  time_constant:
    low: 0.0034389308377074093
    high: 0.0034389308377074093
    kind: absolute
reference:
  kind: multisine
  amplitude_x:
    low: 0.19547539908881212
    high: 0.19547539908881212
    kind: absolute
  amplitude_theta:
    low: 0.5639467183140328
    high: 0.5639467183140328
    kind: absolute
  frequency_x:
    low: 0.35726296725606754
    high: 0.35726296725606754
    kind: absolute
  frequency_theta:
    low: 0.6244925433611763
    high: 0.6244925433611763
    kind: absolute
  random_phase: true
  segment_time:
    low: 2.997856212449529
    high: 2.997856212449529
    kind: absolute
  scan_step:
    low: 0.08979117883646416
    high: 0.08979117883646416
    kind: absolute
reward:
  scale_x: 0.01
  scale_theta: 0.05
  effort_weight: 0.01
  smoothness_weight: 0.01
  torque_variation_weight: 0.0
  quadratic_weight: 0.0
initial_error_x:
  low: -0.0035394362238139166
  high: -0.0035394362238139166
  kind: absolute
initial_error_theta:
  low: 0.029111515887384226
  high: 0.029111515887384226
  kind: absolute
episode_time: 10.0
control_dt: 0.001
substeps: 10
decision_period: 10
envelope_x: 0.25
envelope_theta: 1.0

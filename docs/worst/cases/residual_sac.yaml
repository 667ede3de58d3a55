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
    low: 0.29545788826233094
    high: 0.29545788826233094
    kind: relative
  m_arm:
    low: 0.299622361121277
    high: 0.299622361121277
    kind: relative
  inertia_arm:
    low: -0.2833776634645979
    high: -0.2833776634645979
    kind: relative
  l_com:
    low: 0.25512132626082235
    high: 0.25512132626082235
    kind: relative
  inclination:
    low: 1.5599393229548695
    high: 1.5599393229548695
    kind: absolute
  inclination_error:
    low: 0.00976883781783855
    high: 0.00976883781783855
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
    low: 0.08548892965265315
    high: 0.08548892965265315
    kind: relative
disturbances:
  constant_x:
    low: -9.159092996100878
    high: -9.159092996100878
    kind: absolute
  constant_theta:
    low: 0.3602831263344981
    high: 0.3602831263344981
    kind: absolute
  step_x:
    low: -16.839241199645237
    high: -16.839241199645237
    kind: absolute
  step_theta:
    low: 0.06969069442884168
    high: 0.06969069442884168
    kind: absolute
  step_time:
    low: 1.0655663592880782
    high: 1.0655663592880782
    kind: absolute
  sine_x:
    low: 7.815355917035115
    high: 7.815355917035115
    kind: absolute
  sine_theta:
    low: 0.26708147317114744
    high: 0.26708147317114744
    kind: absolute
  sine_frequency:
    low: 1.8128341356041942
    high: 1.8128341356041942
    kind: absolute
  impact_rate: 0.5
  impact_x:
    low: 51.374114946050106
    high: 51.374114946050106
    kind: absolute
  impact_theta:
    low: 1.5080300043542787
    high: 1.5080300043542787
    kind: absolute
  impact_duration:
    low: 0.03703135053194309
    high: 0.03703135053194309
    kind: absolute
  cable_base:
    low: 0.8986035401748562
    high: 0.8986035401748562
    kind: absolute
  cable_gain:
    low: 5.000105517708717
    high: 5.000105517708717
    kind: absolute
  seam_force:
    low: 8.685528184497958
    high: 8.685528184497958
    kind: absolute
  seam_spacing:
    low: 0.4929520610974312
    high: 0.4929520610974312
    kind: absolute
  seam_width: 0.005
sensors:
  noise_x:
    low: 4.187973259124952e-05
    high: 4.187973259124952e-05
    kind: absolute
  noise_theta:
    low: 0.0005598094538158234
    high: 0.0005598094538158234
    kind: absolute
  resolution_x: 0.0
  resolution_theta: 0.0
actuators:
  tau_max:
  - 250.0
  - 12.0
  time_constant:
    low: 0.000937187931201216
    high: 0.000937187931201216
    kind: absolute
reference:
  kind: scan
  amplitude_x:
    low: 0.17803380857406537
    high: 0.17803380857406537
    kind: absolute
  amplitude_theta:
    low: 0.2925500788506863
    high: 0.2925500788506863
    kind: absolute
  frequency_x:
    low: 0.18689149711520203
    high: 0.18689149711520203
    kind: absolute
  frequency_theta:
    low: 0.43689954239747897
    high: 0.43689954239747897
    kind: absolute
  random_phase: true
  segment_time:
    low: 1.2256103925244637
    high: 1.2256103925244637
    kind: absolute
  scan_step:
    low: 0.09078969595953588
    high: 0.09078969595953588
    kind: absolute
reward:
  scale_x: 0.01
  scale_theta: 0.05
  effort_weight: 0.01
  smoothness_weight: 0.01
  torque_variation_weight: 0.0
initial_error_x:
  low: 0.004805227868805111
  high: 0.004805227868805111
  kind: absolute
initial_error_theta:
  low: -0.0031091267421466257
  high: -0.0031091267421466257
  kind: absolute
episode_time: 10.0
control_dt: 0.001
substeps: 10
decision_period: 10
envelope_x: 0.25
envelope_theta: 1.0

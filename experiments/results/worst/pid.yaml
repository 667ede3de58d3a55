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
    low: 0.2936565191811947
    high: 0.2936565191811947
    kind: relative
  m_arm:
    low: 0.18636241362498435
    high: 0.18636241362498435
    kind: relative
  inertia_arm:
    low: -0.16204283321052235
    high: -0.16204283321052235
    kind: relative
  l_com:
    low: 0.14653545700673315
    high: 0.14653545700673315
    kind: relative
  inclination:
    low: -1.5618334978015356
    high: -1.5618334978015356
    kind: absolute
  inclination_error:
    low: -0.02181193894046105
    high: -0.02181193894046105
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
    low: 0.24393061734871307
    high: 0.24393061734871307
    kind: relative
disturbances:
  constant_x:
    low: 14.845449492538844
    high: 14.845449492538844
    kind: absolute
  constant_theta:
    low: -0.2896216580302241
    high: -0.2896216580302241
    kind: absolute
  step_x:
    low: 19.304158327744403
    high: 19.304158327744403
    kind: absolute
  step_theta:
    low: 0.195963255088074
    high: 0.195963255088074
    kind: absolute
  step_time:
    low: 1.200746532195361
    high: 1.200746532195361
    kind: absolute
  sine_x:
    low: 4.862735026157298
    high: 4.862735026157298
    kind: absolute
  sine_theta:
    low: 0.020497421522866505
    high: 0.020497421522866505
    kind: absolute
  sine_frequency:
    low: 0.7401066671372459
    high: 0.7401066671372459
    kind: absolute
  impact_rate: 0.5
  impact_x:
    low: 48.291444649731915
    high: 48.291444649731915
    kind: absolute
  impact_theta:
    low: 1.9754878134378542
    high: 1.9754878134378542
    kind: absolute
  impact_duration:
    low: 0.035612298499640004
    high: 0.035612298499640004
    kind: absolute
  cable_base:
    low: 3.813870391175991
    high: 3.813870391175991
    kind: absolute
  cable_gain:
    low: 6.9087730809815655
    high: 6.9087730809815655
    kind: absolute
  seam_force:
    low: 19.58036495989981
    high: 19.58036495989981
    kind: absolute
  seam_spacing:
    low: 0.367129481825633
    high: 0.367129481825633
    kind: absolute
  seam_width: 0.005
sensors:
  noise_x:
    low: 4.915372538111548e-05
    high: 4.915372538111548e-05
    kind: absolute
  noise_theta:
    low: 0.000590074094647596
    high: 0.000590074094647596
    kind: absolute
  resolution_x: 0.0
  resolution_theta: 0.0
actuators:
  tau_max:
  - 250.0
  - 12.0
  time_constant:
    low: 0.004273046139270677
    high: 0.004273046139270677
    kind: absolute
reference:
  kind: min_jerk
  amplitude_x:
    low: 0.18124083010088365
    high: 0.18124083010088365
    kind: absolute
  amplitude_theta:
    low: 0.5870318498607427
    high: 0.5870318498607427
    kind: absolute
  frequency_x:
    low: 0.38009875169912777
    high: 0.38009875169912777
    kind: absolute
  frequency_theta:
    low: 0.4044173609360345
    high: 0.4044173609360345
    kind: absolute
  random_phase: true
  segment_time:
    low: 2.5419617619447905
    high: 2.5419617619447905
    kind: absolute
  scan_step:
    low: 0.057563418109638345
    high: 0.057563418109638345
    kind: absolute
reward:
  scale_x: 0.01
  scale_theta: 0.05
  effort_weight: 0.01
  smoothness_weight: 0.01
  torque_variation_weight: 0.0
  quadratic_weight: 0.0
initial_error_x:
  low: 0.004694703161419557
  high: 0.004694703161419557
  kind: absolute
initial_error_theta:
  low: 0.02556655296649192
  high: 0.02556655296649192
  kind: absolute
episode_time: 10.0
control_dt: 0.001
substeps: 10
decision_period: 10
envelope_x: 0.25
envelope_theta: 1.0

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
    low: 0.2993942681921659
    high: 0.2993942681921659
    kind: relative
  m_arm:
    low: 0.0651746857755564
    high: 0.0651746857755564
    kind: relative
  inertia_arm:
    low: 0.0005920441387863851
    high: 0.0005920441387863851
    kind: relative
  l_com:
    low: 0.2998436364107217
    high: 0.2998436364107217
    kind: relative
  inclination:
    low: 1.5133401883947237
    high: 1.5133401883947237
    kind: absolute
  inclination_error:
    low: -0.0053123944410308
    high: -0.0053123944410308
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
    low: -0.16436485736212314
    high: -0.16436485736212314
    kind: relative
disturbances:
  constant_x:
    low: -14.367358698714177
    high: -14.367358698714177
    kind: absolute
  constant_theta:
    low: -0.46959154515096374
    high: -0.46959154515096374
    kind: absolute
  step_x:
    low: -19.96228629207496
    high: -19.96228629207496
    kind: absolute
  step_theta:
    low: -0.47359950842474546
    high: -0.47359950842474546
    kind: absolute
  step_time:
    low: 4.878674976205291
    high: 4.878674976205291
    kind: absolute
  sine_x:
    low: 0.884401951665932
    high: 0.884401951665932
    kind: absolute
  sine_theta:
    low: 0.08840466433113268
    high: 0.08840466433113268
    kind: absolute
  sine_frequency:
    low: 0.9170856835208829
    high: 0.9170856835208829
    kind: absolute
  impact_rate: 0.5
  impact_x:
    low: 35.30089067440637
    high: 35.30089067440637
    kind: absolute
  impact_theta:
    low: 0.8440366331845175
    high: 0.8440366331845175
    kind: absolute
  impact_duration:
    low: 0.07953448882179179
    high: 0.07953448882179179
    kind: absolute
  cable_base:
    low: 0.10132737188625292
    high: 0.10132737188625292
    kind: absolute
  cable_gain:
    low: 8.29755499796073
    high: 8.29755499796073
    kind: absolute
  seam_force:
    low: 12.084266691964025
    high: 12.084266691964025
    kind: absolute
  seam_spacing:
    low: 0.31355877030613427
    high: 0.31355877030613427
    kind: absolute
  seam_width: 0.005
sensors:
  noise_x:
    low: 2.3375518338332624e-07
    high: 2.3375518338332624e-07
    kind: absolute
  noise_theta:
    low: 0.00023220906387036607
    high: 0.00023220906387036607
    kind: absolute
  resolution_x: 0.0
  resolution_theta: 0.0
actuators:
  tau_max:
  - 250.0
  - 12.0
  time_constant:
    low: 0.001461145817974769
    high: 0.001461145817974769
    kind: absolute
reference:
  kind: min_jerk
  amplitude_x:
    low: 0.19686453804234005
    high: 0.19686453804234005
    kind: absolute
  amplitude_theta:
    low: 0.430656759400711
    high: 0.430656759400711
    kind: absolute
  frequency_x:
    low: 0.2229612057759544
    high: 0.2229612057759544
    kind: absolute
  frequency_theta:
    low: 0.798173442827143
    high: 0.798173442827143
    kind: absolute
  random_phase: true
  segment_time:
    low: 1.087708004966019
    high: 1.087708004966019
    kind: absolute
  scan_step:
    low: 0.09978501454817604
    high: 0.09978501454817604
    kind: absolute
reward:
  scale_x: 0.01
  scale_theta: 0.05
  effort_weight: 0.01
  smoothness_weight: 0.01
  torque_variation_weight: 0.0
  quadratic_weight: 0.0
initial_error_x:
  low: -0.004328836677835457
  high: -0.004328836677835457
  kind: absolute
initial_error_theta:
  low: 0.03916351387900212
  high: 0.03916351387900212
  kind: absolute
episode_time: 10.0
control_dt: 0.001
substeps: 10
decision_period: 10
envelope_x: 0.25
envelope_theta: 1.0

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
    low: 0.26761398289440347
    high: 0.26761398289440347
    kind: relative
  m_arm:
    low: 0.054647735685358745
    high: 0.054647735685358745
    kind: relative
  inertia_arm:
    low: 0.08018985569115183
    high: 0.08018985569115183
    kind: relative
  l_com:
    low: -0.20476402527007853
    high: -0.20476402527007853
    kind: relative
  inclination:
    low: -1.3498626894608459
    high: -1.3498626894608459
    kind: absolute
  inclination_error:
    low: 0.032269302878933794
    high: 0.032269302878933794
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
    low: 0.07610067023792588
    high: 0.07610067023792588
    kind: relative
disturbances:
  constant_x:
    low: 14.683816380048917
    high: 14.683816380048917
    kind: absolute
  constant_theta:
    low: -0.35826682632695195
    high: -0.35826682632695195
    kind: absolute
  step_x:
    low: 18.827818712628414
    high: 18.827818712628414
    kind: absolute
  step_theta:
    low: 0.2823900775728764
    high: 0.2823900775728764
    kind: absolute
  step_time:
    low: 7.327644692085448
    high: 7.327644692085448
    kind: absolute
  sine_x:
    low: 9.969820334466357
    high: 9.969820334466357
    kind: absolute
  sine_theta:
    low: 0.2502725719055912
    high: 0.2502725719055912
    kind: absolute
  sine_frequency:
    low: 0.501598889804705
    high: 0.501598889804705
    kind: absolute
  impact_rate: 0.5
  impact_x:
    low: 57.710349747795775
    high: 57.710349747795775
    kind: absolute
  impact_theta:
    low: 0.7664851652156379
    high: 0.7664851652156379
    kind: absolute
  impact_duration:
    low: 0.034529061446980994
    high: 0.034529061446980994
    kind: absolute
  cable_base:
    low: 2.601713818219107
    high: 2.601713818219107
    kind: absolute
  cable_gain:
    low: 9.612260456085721
    high: 9.612260456085721
    kind: absolute
  seam_force:
    low: 18.813367226578425
    high: 18.813367226578425
    kind: absolute
  seam_spacing:
    low: 0.3402951555087429
    high: 0.3402951555087429
    kind: absolute
  seam_width: 0.005
sensors:
  noise_x:
    low: 8.557573490339048e-05
    high: 8.557573490339048e-05
    kind: absolute
  noise_theta:
    low: 0.0005142959127549624
    high: 0.0005142959127549624
    kind: absolute
  resolution_x: 0.0
  resolution_theta: 0.0
actuators:
  tau_max:
  - 250.0
  - 12.0
  time_constant:
    low: 0.0009843033888196951
    high: 0.0009843033888196951
    kind: absolute
reference:
  kind: sinusoid
  amplitude_x:
    low: 0.06058586881926933
    high: 0.06058586881926933
    kind: absolute
  amplitude_theta:
    low: 0.44354205298199467
    high: 0.44354205298199467
    kind: absolute
  frequency_x:
    low: 0.24307254798660652
    high: 0.24307254798660652
    kind: absolute
  frequency_theta:
    low: 0.5865890624252054
    high: 0.5865890624252054
    kind: absolute
  random_phase: true
  segment_time:
    low: 2.245452242146084
    high: 2.245452242146084
    kind: absolute
  scan_step:
    low: 0.023776029099977676
    high: 0.023776029099977676
    kind: absolute
reward:
  scale_x: 0.01
  scale_theta: 0.05
  effort_weight: 0.01
  smoothness_weight: 0.01
  torque_variation_weight: 0.0
  quadratic_weight: 0.0
initial_error_x:
  low: 0.0027131406793189147
  high: 0.0027131406793189147
  kind: absolute
initial_error_theta:
  low: -0.034906997333020884
  high: -0.034906997333020884
  kind: absolute
episode_time: 10.0
control_dt: 0.001
substeps: 10
decision_period: 10
envelope_x: 0.25
envelope_theta: 1.0

name: randomized-worst-1
description: 'worst case of smc on randomized: rank 1 (episode seed 0)'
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
    low: -0.2689292444705451
    high: -0.2689292444705451
    kind: relative
  m_arm:
    low: 0.28663616693160116
    high: 0.28663616693160116
    kind: relative
  inertia_arm:
    low: -0.19668954593513394
    high: -0.19668954593513394
    kind: relative
  l_com:
    low: 0.27832626967268376
    high: 0.27832626967268376
    kind: relative
  inclination:
    low: 1.4124885516877637
    high: 1.4124885516877637
    kind: absolute
  inclination_error:
    low: 0.0095246058743901
    high: 0.0095246058743901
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
    low: 0.1947174414171522
    high: 0.1947174414171522
    kind: relative
disturbances:
  constant_x:
    low: 12.827317251077954
    high: 12.827317251077954
    kind: absolute
  constant_theta:
    low: -0.3949620255850328
    high: -0.3949620255850328
    kind: absolute
  step_x:
    low: 15.756466770216633
    high: 15.756466770216633
    kind: absolute
  step_theta:
    low: -0.45004173570611095
    high: -0.45004173570611095
    kind: absolute
  step_time:
    low: 1.1263187728656723
    high: 1.1263187728656723
    kind: absolute
  sine_x:
    low: 2.1433555015710404
    high: 2.1433555015710404
    kind: absolute
  sine_theta:
    low: 0.28542147999219225
    high: 0.28542147999219225
    kind: absolute
  sine_frequency:
    low: 2.31216243488831
    high: 2.31216243488831
    kind: absolute
  impact_rate: 0.5
  impact_x:
    low: 30.79348669561775
    high: 30.79348669561775
    kind: absolute
  impact_theta:
    low: 1.5566828906521704
    high: 1.5566828906521704
    kind: absolute
  impact_duration:
    low: 0.0468946394765654
    high: 0.0468946394765654
    kind: absolute
  cable_base:
    low: 0.7376989848179356
    high: 0.7376989848179356
    kind: absolute
  cable_gain:
    low: 9.880119516311577
    high: 9.880119516311577
    kind: absolute
  seam_force:
    low: 13.796815512630975
    high: 13.796815512630975
    kind: absolute
  seam_spacing:
    low: 0.3985020494022202
    high: 0.3985020494022202
    kind: absolute
  seam_width: 0.005
sensors:
  noise_x:
    low: 4.017979461119296e-05
    high: 4.017979461119296e-05
    kind: absolute
  noise_theta:
    low: 2.2405865134837385e-05
    high: 2.2405865134837385e-05
    kind: absolute
  resolution_x: 0.0
  resolution_theta: 0.0
actuators:
  tau_max:
  - 250.0
  - 12.0
  time_constant:
    low: 0.00179172158219856
    high: 0.00179172158219856
    kind: absolute
reference:
  kind: multisine
  amplitude_x:
    low: 0.07286476861965513
    high: 0.07286476861965513
    kind: absolute
  amplitude_theta:
    low: 0.18072620760334385
    high: 0.18072620760334385
    kind: absolute
  frequency_x:
    low: 0.39008191531064784
    high: 0.39008191531064784
    kind: absolute
  frequency_theta:
    low: 0.30884184991818997
    high: 0.30884184991818997
    kind: absolute
  random_phase: true
  segment_time:
    low: 2.9939498857324596
    high: 2.9939498857324596
    kind: absolute
  scan_step:
    low: 0.05393021252927803
    high: 0.05393021252927803
    kind: absolute
reward:
  scale_x: 0.01
  scale_theta: 0.05
  effort_weight: 0.01
  smoothness_weight: 0.01
  torque_variation_weight: 0.0
  quadratic_weight: 0.0
initial_error_x:
  low: -0.002386412584340596
  high: -0.002386412584340596
  kind: absolute
initial_error_theta:
  low: -0.042016899006435
  high: -0.042016899006435
  kind: absolute
episode_time: 10.0
control_dt: 0.001
substeps: 10
decision_period: 10
envelope_x: 0.25
envelope_theta: 1.0

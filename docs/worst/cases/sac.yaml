name: randomized-worst-1
description: 'worst case of sac on randomized: rank 1 (episode seed 0)'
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
    low: -0.1814928373830918
    high: -0.1814928373830918
    kind: relative
  m_arm:
    low: -0.2978299947029674
    high: -0.2978299947029674
    kind: relative
  inertia_arm:
    low: -0.29917194160353494
    high: -0.29917194160353494
    kind: relative
  l_com:
    low: -0.29998975201096184
    high: -0.29998975201096184
    kind: relative
  inclination:
    low: 1.341751860767387
    high: 1.341751860767387
    kind: absolute
  inclination_error:
    low: -0.007289318454030205
    high: -0.007289318454030205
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
    low: -0.2611568600801799
    high: -0.2611568600801799
    kind: relative
disturbances:
  constant_x:
    low: 10.017361299587538
    high: 10.017361299587538
    kind: absolute
  constant_theta:
    low: -0.43256027582303835
    high: -0.43256027582303835
    kind: absolute
  step_x:
    low: 10.275151556568108
    high: 10.275151556568108
    kind: absolute
  step_theta:
    low: 0.021663322301679
    high: 0.021663322301679
    kind: absolute
  step_time:
    low: 2.2550884626066128
    high: 2.2550884626066128
    kind: absolute
  sine_x:
    low: 8.752422031115183
    high: 8.752422031115183
    kind: absolute
  sine_theta:
    low: 0.019553074646322353
    high: 0.019553074646322353
    kind: absolute
  sine_frequency:
    low: 0.5173442484634073
    high: 0.5173442484634073
    kind: absolute
  impact_rate: 0.5
  impact_x:
    low: 44.6743984132534
    high: 44.6743984132534
    kind: absolute
  impact_theta:
    low: 1.8606352284698604
    high: 1.8606352284698604
    kind: absolute
  impact_duration:
    low: 0.07346316089277674
    high: 0.07346316089277674
    kind: absolute
  cable_base:
    low: 1.5596087281004456
    high: 1.5596087281004456
    kind: absolute
  cable_gain:
    low: 10.540170255028853
    high: 10.540170255028853
    kind: absolute
  seam_force:
    low: 9.319235423672312
    high: 9.319235423672312
    kind: absolute
  seam_spacing:
    low: 0.32329374823431684
    high: 0.32329374823431684
    kind: absolute
  seam_width: 0.005
sensors:
  noise_x:
    low: 1.7995649653722157e-06
    high: 1.7995649653722157e-06
    kind: absolute
  noise_theta:
    low: 0.0008799975344691502
    high: 0.0008799975344691502
    kind: absolute
  resolution_x: 0.0
  resolution_theta: 0.0
actuators:
  tau_max:
  - 250.0
  - 12.0
  time_constant:
    low: 2.1815298328181186e-05
    high: 2.1815298328181186e-05
    kind: absolute
reference:
  kind: sinusoid
  amplitude_x:
    low: 0.16401942066096015
    high: 0.16401942066096015
    kind: absolute
  amplitude_theta:
    low: 0.47582343759341184
    high: 0.47582343759341184
    kind: absolute
  frequency_x:
    low: 0.36436815181599136
    high: 0.36436815181599136
    kind: absolute
  frequency_theta:
    low: 0.7493663759121347
    high: 0.7493663759121347
    kind: absolute
  random_phase: true
  segment_time:
    low: 2.4681036281700086
    high: 2.4681036281700086
    kind: absolute
  scan_step:
    low: 0.03804809634190182
    high: 0.03804809634190182
    kind: absolute
reward:
  scale_x: 0.01
  scale_theta: 0.05
  effort_weight: 0.01
  smoothness_weight: 0.01
  torque_variation_weight: 0.0
initial_error_x:
  low: -0.004689911393851418
  high: -0.004689911393851418
  kind: absolute
initial_error_theta:
  low: -0.02602930863984068
  high: -0.02602930863984068
  kind: absolute
episode_time: 10.0
control_dt: 0.001
substeps: 10
decision_period: 10
envelope_x: 0.25
envelope_theta: 1.0

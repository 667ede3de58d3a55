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
    low: 0.25628970787958344
    high: 0.25628970787958344
    kind: relative
  m_arm:
    low: 0.20442632043023917
    high: 0.20442632043023917
    kind: relative
  inertia_arm:
    low: 0.0031006656334781058
    high: 0.0031006656334781058
    kind: relative
  l_com:
    low: 0.2535750591370934
    high: 0.2535750591370934
    kind: relative
  inclination:
    low: -1.4136663301184411
    high: -1.4136663301184411
    kind: absolute
  inclination_error:
    low: -0.014237027017296785
    high: -0.014237027017296785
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
    low: 0.2958727719333754
    high: 0.2958727719333754
    kind: relative
disturbances:
  constant_x:
    low: 10.46759832707097
    high: 10.46759832707097
    kind: absolute
  constant_theta:
    low: -0.2913792836124104
    high: -0.2913792836124104
    kind: absolute
  step_x:
    low: 19.92535601044161
    high: 19.92535601044161
    kind: absolute
  step_theta:
    low: 0.028772037738469702
    high: 0.028772037738469702
    kind: absolute
  step_time:
    low: 4.218793747079776
    high: 4.218793747079776
    kind: absolute
  sine_x:
    low: 6.155385808161449
    high: 6.155385808161449
    kind: absolute
  sine_theta:
    low: 0.2563104092466527
    high: 0.2563104092466527
    kind: absolute
  sine_frequency:
    low: 1.7176098483639848
    high: 1.7176098483639848
    kind: absolute
  impact_rate: 0.5
  impact_x:
    low: 21.68497621517033
    high: 21.68497621517033
    kind: absolute
  impact_theta:
    low: 1.6268476168162067
    high: 1.6268476168162067
    kind: absolute
  impact_duration:
    low: 0.04996888051158807
    high: 0.04996888051158807
    kind: absolute
  cable_base:
    low: 1.4617975614633449e-05
    high: 1.4617975614633449e-05
    kind: absolute
  cable_gain:
    low: 13.767875018293106
    high: 13.767875018293106
    kind: absolute
  seam_force:
    low: 18.950814057836688
    high: 18.950814057836688
    kind: absolute
  seam_spacing:
    low: 0.440218409791321
    high: 0.440218409791321
    kind: absolute
  seam_width: 0.005
sensors:
  noise_x:
    low: 7.990419439855562e-05
    high: 7.990419439855562e-05
    kind: absolute
  noise_theta:
    low: 0.0004747189721476101
    high: 0.0004747189721476101
    kind: absolute
  resolution_x: 0.0
  resolution_theta: 0.0
actuators:
  tau_max:
  - 250.0
  - 12.0
  time_constant:
    low: 0.002447424894834056
    high: 0.002447424894834056
    kind: absolute
reference:
  kind: multisine
  amplitude_x:
    low: 0.19552290667162286
    high: 0.19552290667162286
    kind: absolute
  amplitude_theta:
    low: 0.22986106981962964
    high: 0.22986106981962964
    kind: absolute
  frequency_x:
    low: 0.3783566016230452
    high: 0.3783566016230452
    kind: absolute
  frequency_theta:
    low: 0.6290861660750431
    high: 0.6290861660750431
    kind: absolute
  random_phase: true
  segment_time:
    low: 2.054644513820321
    high: 2.054644513820321
    kind: absolute
  scan_step:
    low: 0.0958977113024901
    high: 0.0958977113024901
    kind: absolute
reward:
  scale_x: 0.01
  scale_theta: 0.05
  effort_weight: 0.01
  smoothness_weight: 0.01
  torque_variation_weight: 0.0
  quadratic_weight: 0.0
initial_error_x:
  low: 0.003763500705850394
  high: 0.003763500705850394
  kind: absolute
initial_error_theta:
  low: 0.03857194680781882
  high: 0.03857194680781882
  kind: absolute
episode_time: 10.0
control_dt: 0.001
substeps: 10
decision_period: 10
envelope_x: 0.25
envelope_theta: 1.0

name: randomized-worst-1
description: 'worst case of mpc_ndo on randomized: rank 1 (episode seed 0)'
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
    low: -0.24841846870039894
    high: -0.24841846870039894
    kind: relative
  m_arm:
    low: 0.16935769621772695
    high: 0.16935769621772695
    kind: relative
  inertia_arm:
    low: -0.14092170403294393
    high: -0.14092170403294393
    kind: relative
  l_com:
    low: 0.2635579824856194
    high: 0.2635579824856194
    kind: relative
  inclination:
    low: -1.3651774200759088
    high: -1.3651774200759088
    kind: absolute
  inclination_error:
    low: 0.008909153486508059
    high: 0.008909153486508059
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
    low: 0.14675602047612707
    high: 0.14675602047612707
    kind: relative
disturbances:
  constant_x:
    low: 13.743156054353307
    high: 13.743156054353307
    kind: absolute
  constant_theta:
    low: 0.47654540996858563
    high: 0.47654540996858563
    kind: absolute
  step_x:
    low: -7.39333904821121
    high: -7.39333904821121
    kind: absolute
  step_theta:
    low: 0.4642845791818446
    high: 0.4642845791818446
    kind: absolute
  step_time:
    low: 3.8076305839022178
    high: 3.8076305839022178
    kind: absolute
  sine_x:
    low: 9.781947822511396
    high: 9.781947822511396
    kind: absolute
  sine_theta:
    low: 0.28655043888506515
    high: 0.28655043888506515
    kind: absolute
  sine_frequency:
    low: 1.7517690024411614
    high: 1.7517690024411614
    kind: absolute
  impact_rate: 0.5
  impact_x:
    low: 59.76231488376109
    high: 59.76231488376109
    kind: absolute
  impact_theta:
    low: 0.9111331926731941
    high: 0.9111331926731941
    kind: absolute
  impact_duration:
    low: 0.06763199505714185
    high: 0.06763199505714185
    kind: absolute
  cable_base:
    low: 1.0405364219689117
    high: 1.0405364219689117
    kind: absolute
  cable_gain:
    low: 8.968981819555971
    high: 8.968981819555971
    kind: absolute
  seam_force:
    low: 16.257001506540643
    high: 16.257001506540643
    kind: absolute
  seam_spacing:
    low: 0.3619530582078876
    high: 0.3619530582078876
    kind: absolute
  seam_width: 0.005
sensors:
  noise_x:
    low: 3.571114209080412e-05
    high: 3.571114209080412e-05
    kind: absolute
  noise_theta:
    low: 2.0680678341578697e-05
    high: 2.0680678341578697e-05
    kind: absolute
  resolution_x: 0.0
  resolution_theta: 0.0
actuators:
  tau_max:
  - 250.0
  - 12.0
  time_constant:
    low: 0.003361326415637175
    high: 0.003361326415637175
    kind: absolute
reference:
  kind: multisine
  amplitude_x:
    low: 0.163075703810803
    high: 0.163075703810803
    kind: absolute
  amplitude_theta:
    low: 0.5418753052102749
    high: 0.5418753052102749
    kind: absolute
  frequency_x:
    low: 0.39959134981362465
    high: 0.39959134981362465
    kind: absolute
  frequency_theta:
    low: 0.773702141269949
    high: 0.773702141269949
    kind: absolute
  random_phase: true
  segment_time:
    low: 1.4067271619734822
    high: 1.4067271619734822
    kind: absolute
  scan_step:
    low: 0.05557578322779963
    high: 0.05557578322779963
    kind: absolute
reward:
  scale_x: 0.01
  scale_theta: 0.05
  effort_weight: 0.01
  smoothness_weight: 0.01
  torque_variation_weight: 0.0
  quadratic_weight: 0.0
initial_error_x:
  low: -0.0024753913835332307
  high: -0.0024753913835332307
  kind: absolute
initial_error_theta:
  low: 0.0015255107953494468
  high: 0.0015255107953494468
  kind: absolute
episode_time: 10.0
control_dt: 0.001
substeps: 10
decision_period: 10
envelope_x: 0.25
envelope_theta: 1.0

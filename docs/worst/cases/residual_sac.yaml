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
    low: 0.2962023566924414
    high: 0.2962023566924414
    kind: relative
  m_arm:
    low: 0.1685518820952528
    high: 0.1685518820952528
    kind: relative
  inertia_arm:
    low: -0.1036524294717745
    high: -0.1036524294717745
    kind: relative
  l_com:
    low: 0.14970148056912447
    high: 0.14970148056912447
    kind: relative
  inclination:
    low: 1.5248276107432779
    high: 1.5248276107432779
    kind: absolute
  inclination_error:
    low: -0.01590721541932627
    high: -0.01590721541932627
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
    low: 0.21401553205357265
    high: 0.21401553205357265
    kind: relative
disturbances:
  constant_x:
    low: 2.1898777089927464
    high: 2.1898777089927464
    kind: absolute
  constant_theta:
    low: -0.4560596979912717
    high: -0.4560596979912717
    kind: absolute
  step_x:
    low: 16.915309831502505
    high: 16.915309831502505
    kind: absolute
  step_theta:
    low: 0.4765791379348767
    high: 0.4765791379348767
    kind: absolute
  step_time:
    low: 2.506296724818861
    high: 2.506296724818861
    kind: absolute
  sine_x:
    low: 0.4515164758098442
    high: 0.4515164758098442
    kind: absolute
  sine_theta:
    low: 0.02723008902544195
    high: 0.02723008902544195
    kind: absolute
  sine_frequency:
    low: 1.599083820914323
    high: 1.599083820914323
    kind: absolute
  impact_rate: 0.5
  impact_x:
    low: 49.17907549937444
    high: 49.17907549937444
    kind: absolute
  impact_theta:
    low: 0.8146176184245832
    high: 0.8146176184245832
    kind: absolute
  impact_duration:
    low: 0.07029524047081816
    high: 0.07029524047081816
    kind: absolute
  cable_base:
    low: 3.988594625620116
    high: 3.988594625620116
    kind: absolute
  cable_gain:
    low: 16.75609255112198
    high: 16.75609255112198
    kind: absolute
  seam_force:
    low: 6.059227795595348
    high: 6.059227795595348
    kind: absolute
  seam_spacing:
    low: 0.4452512677175789
    high: 0.4452512677175789
    kind: absolute
  seam_width: 0.005
sensors:
  noise_x:
    low: 1.5457658819264918e-05
    high: 1.5457658819264918e-05
    kind: absolute
  noise_theta:
    low: 1.3447840900011795e-07
    high: 1.3447840900011795e-07
    kind: absolute
  resolution_x: 0.0
  resolution_theta: 0.0
actuators:
  tau_max:
  - 250.0
  - 12.0
  time_constant:
    low: 0.0010396125308220635
    high: 0.0010396125308220635
    kind: absolute
reference:
  kind: scan
  amplitude_x:
    low: 0.08503082426049166
    high: 0.08503082426049166
    kind: absolute
  amplitude_theta:
    low: 0.5441301637501131
    high: 0.5441301637501131
    kind: absolute
  frequency_x:
    low: 0.36288819330233746
    high: 0.36288819330233746
    kind: absolute
  frequency_theta:
    low: 0.6515514227055249
    high: 0.6515514227055249
    kind: absolute
  random_phase: true
  segment_time:
    low: 1.001531072759917
    high: 1.001531072759917
    kind: absolute
  scan_step:
    low: 0.09068392212278899
    high: 0.09068392212278899
    kind: absolute
reward:
  scale_x: 0.01
  scale_theta: 0.05
  effort_weight: 0.01
  smoothness_weight: 0.01
  torque_variation_weight: 0.0
initial_error_x:
  low: -0.0014794761130383968
  high: -0.0014794761130383968
  kind: absolute
initial_error_theta:
  low: -0.022595183563861972
  high: -0.022595183563861972
  kind: absolute
episode_time: 10.0
control_dt: 0.001
substeps: 10
decision_period: 10
envelope_x: 0.25
envelope_theta: 1.0

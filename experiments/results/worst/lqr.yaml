name: randomized-worst-1
description: 'worst case of lqr on randomized: rank 1 (episode seed 0)'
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
    low: 0.2922531640297335
    high: 0.2922531640297335
    kind: relative
  m_arm:
    low: 0.10299424442001703
    high: 0.10299424442001703
    kind: relative
  inertia_arm:
    low: -0.2516763486335883
    high: -0.2516763486335883
    kind: relative
  l_com:
    low: -0.18507046678443187
    high: -0.18507046678443187
    kind: relative
  inclination:
    low: -1.5634012886160873
    high: -1.5634012886160873
    kind: absolute
  inclination_error:
    low: 0.010821702376307064
    high: 0.010821702376307064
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
    low: 0.23242729402678636
    high: 0.23242729402678636
    kind: relative
disturbances:
  constant_x:
    low: 14.93466790553822
    high: 14.93466790553822
    kind: absolute
  constant_theta:
    low: -0.2791707860108039
    high: -0.2791707860108039
    kind: absolute
  step_x:
    low: 19.749651134241866
    high: 19.749651134241866
    kind: absolute
  step_theta:
    low: -0.287321883488907
    high: -0.287321883488907
    kind: absolute
  step_time:
    low: 2.7833427004365374
    high: 2.7833427004365374
    kind: absolute
  sine_x:
    low: 0.5772878616514199
    high: 0.5772878616514199
    kind: absolute
  sine_theta:
    low: 0.17400393744601322
    high: 0.17400393744601322
    kind: absolute
  sine_frequency:
    low: 0.5457800055322334
    high: 0.5457800055322334
    kind: absolute
  impact_rate: 0.5
  impact_x:
    low: 58.076551445474195
    high: 58.076551445474195
    kind: absolute
  impact_theta:
    low: 1.3889447744170975
    high: 1.3889447744170975
    kind: absolute
  impact_duration:
    low: 0.044906362421904863
    high: 0.044906362421904863
    kind: absolute
  cable_base:
    low: 3.9385417157943774
    high: 3.9385417157943774
    kind: absolute
  cable_gain:
    low: 19.004470381659644
    high: 19.004470381659644
    kind: absolute
  seam_force:
    low: 6.570912645827148
    high: 6.570912645827148
    kind: absolute
  seam_spacing:
    low: 0.20106288761870783
    high: 0.20106288761870783
    kind: absolute
  seam_width: 0.005
sensors:
  noise_x:
    low: 7.808140955106368e-05
    high: 7.808140955106368e-05
    kind: absolute
  noise_theta:
    low: 1.0979843030757391e-05
    high: 1.0979843030757391e-05
    kind: absolute
  resolution_x: 0.0
  resolution_theta: 0.0
actuators:
  tau_max:
  - 250.0
  - 12.0
  time_constant:
    low: 0.0029447582192873648
    high: 0.0029447582192873648
    kind: absolute
reference:
  kind: multisine
  amplitude_x:
    low: 0.19946057517384025
    high: 0.19946057517384025
    kind: absolute
  amplitude_theta:
    low: 0.12292431719312258
    high: 0.12292431719312258
    kind: absolute
  frequency_x:
    low: 0.39671868812712097
    high: 0.39671868812712097
    kind: absolute
  frequency_theta:
    low: 0.714897578276156
    high: 0.714897578276156
    kind: absolute
  random_phase: true
  segment_time:
    low: 2.305415622417475
    high: 2.305415622417475
    kind: absolute
  scan_step:
    low: 0.07347457634931547
    high: 0.07347457634931547
    kind: absolute
reward:
  scale_x: 0.01
  scale_theta: 0.05
  effort_weight: 0.01
  smoothness_weight: 0.01
  torque_variation_weight: 0.0
  quadratic_weight: 0.0
initial_error_x:
  low: -0.0019922373272401616
  high: -0.0019922373272401616
  kind: absolute
initial_error_theta:
  low: -0.002687557239026292
  high: -0.002687557239026292
  kind: absolute
episode_time: 10.0
control_dt: 0.001
substeps: 10
decision_period: 10
envelope_x: 0.25
envelope_theta: 1.0

name: randomized-worst-1
description: 'worst case of mpc on randomized: rank 1 (episode seed 0)'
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
    low: 0.2886092886144717
    high: 0.2886092886144717
    kind: relative
  m_arm:
    low: -0.18337469981950083
    high: -0.18337469981950083
    kind: relative
  inertia_arm:
    low: -0.09624026596192053
    high: -0.09624026596192053
    kind: relative
  l_com:
    low: -0.2571914822749364
    high: -0.2571914822749364
    kind: relative
  inclination:
    low: -1.4985823646640581
    high: -1.4985823646640581
    kind: absolute
  inclination_error:
    low: 0.033142471790660676
    high: 0.033142471790660676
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
    low: 1.2155941534586212e-05
    high: 1.2155941534586212e-05
    kind: relative
disturbances:
  constant_x:
    low: 14.767116581316277
    high: 14.767116581316277
    kind: absolute
  constant_theta:
    low: -0.22077154010298933
    high: -0.22077154010298933
    kind: absolute
  step_x:
    low: 4.427645564051652
    high: 4.427645564051652
    kind: absolute
  step_theta:
    low: -0.43947533310182374
    high: -0.43947533310182374
    kind: absolute
  step_time:
    low: 1.794903260982417
    high: 1.794903260982417
    kind: absolute
  sine_x:
    low: 0.6819772170126776
    high: 0.6819772170126776
    kind: absolute
  sine_theta:
    low: 0.08148922338323251
    high: 0.08148922338323251
    kind: absolute
  sine_frequency:
    low: 2.9536976254178873
    high: 2.9536976254178873
    kind: absolute
  impact_rate: 0.5
  impact_x:
    low: 57.69323586598531
    high: 57.69323586598531
    kind: absolute
  impact_theta:
    low: 0.5529325823872074
    high: 0.5529325823872074
    kind: absolute
  impact_duration:
    low: 0.03286910879339866
    high: 0.03286910879339866
    kind: absolute
  cable_base:
    low: 4.982297118858126
    high: 4.982297118858126
    kind: absolute
  cable_gain:
    low: 14.941879165008837
    high: 14.941879165008837
    kind: absolute
  seam_force:
    low: 7.091571620375983
    high: 7.091571620375983
    kind: absolute
  seam_spacing:
    low: 0.42342380725619516
    high: 0.42342380725619516
    kind: absolute
  seam_width: 0.005
sensors:
  noise_x:
    low: 7.000388909988493e-05
    high: 7.000388909988493e-05
    kind: absolute
  noise_theta:
    low: 0.00027552210095092524
    high: 0.00027552210095092524
    kind: absolute
  resolution_x: 0.0
  resolution_theta: 0.0
actuators:
  tau_max:
  - 250.0
  - 12.0
  time_constant:
    low: 0.004998106773038862
    high: 0.004998106773038862
    kind: absolute
reference:
  kind: multisine
  amplitude_x:
    low: 0.19986021273056453
    high: 0.19986021273056453
    kind: absolute
  amplitude_theta:
    low: 0.288936798727111
    high: 0.288936798727111
    kind: absolute
  frequency_x:
    low: 0.34831562148509204
    high: 0.34831562148509204
    kind: absolute
  frequency_theta:
    low: 0.7973708778989816
    high: 0.7973708778989816
    kind: absolute
  random_phase: true
  segment_time:
    low: 2.6808458395079073
    high: 2.6808458395079073
    kind: absolute
  scan_step:
    low: 0.020129480551101392
    high: 0.020129480551101392
    kind: absolute
reward:
  scale_x: 0.01
  scale_theta: 0.05
  effort_weight: 0.01
  smoothness_weight: 0.01
  torque_variation_weight: 0.0
  quadratic_weight: 0.0
initial_error_x:
  low: 0.0006723778588665595
  high: 0.0006723778588665595
  kind: absolute
initial_error_theta:
  low: 0.02034443781221759
  high: 0.02034443781221759
  kind: absolute
episode_time: 10.0
control_dt: 0.001
substeps: 10
decision_period: 10
envelope_x: 0.25
envelope_theta: 1.0

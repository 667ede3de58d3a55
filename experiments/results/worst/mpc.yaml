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
    low: 0.2496073903896205
    high: 0.2496073903896205
    kind: relative
  m_arm:
    low: -0.048072463156136835
    high: -0.048072463156136835
    kind: relative
  inertia_arm:
    low: 0.2841896542447742
    high: 0.2841896542447742
    kind: relative
  l_com:
    low: -0.16111258065076273
    high: -0.16111258065076273
    kind: relative
  inclination:
    low: -1.5584423308262403
    high: -1.5584423308262403
    kind: absolute
  inclination_error:
    low: 0.008265831760225606
    high: 0.008265831760225606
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
    low: 0.2508234706283103
    high: 0.2508234706283103
    kind: relative
disturbances:
  constant_x:
    low: 14.587834140910399
    high: 14.587834140910399
    kind: absolute
  constant_theta:
    low: -0.11824710113199244
    high: -0.11824710113199244
    kind: absolute
  step_x:
    low: 15.194080131059842
    high: 15.194080131059842
    kind: absolute
  step_theta:
    low: -0.061849330117296764
    high: -0.061849330117296764
    kind: absolute
  step_time:
    low: 1.298381598288148
    high: 1.298381598288148
    kind: absolute
  sine_x:
    low: 8.90245215646697
    high: 8.90245215646697
    kind: absolute
  sine_theta:
    low: 0.15643277345050471
    high: 0.15643277345050471
    kind: absolute
  sine_frequency:
    low: 2.4572927032093013
    high: 2.4572927032093013
    kind: absolute
  impact_rate: 0.5
  impact_x:
    low: 53.63720884554722
    high: 53.63720884554722
    kind: absolute
  impact_theta:
    low: 1.6004229114723632
    high: 1.6004229114723632
    kind: absolute
  impact_duration:
    low: 0.036474092397023296
    high: 0.036474092397023296
    kind: absolute
  cable_base:
    low: 0.8701856139299355
    high: 0.8701856139299355
    kind: absolute
  cable_gain:
    low: 6.725183725480509
    high: 6.725183725480509
    kind: absolute
  seam_force:
    low: 13.545502347651547
    high: 13.545502347651547
    kind: absolute
  seam_spacing:
    low: 0.264787681921061
    high: 0.264787681921061
    kind: absolute
  seam_width: 0.005
sensors:
  noise_x:
    low: 4.0885625399804595e-05
    high: 4.0885625399804595e-05
    kind: absolute
  noise_theta:
    low: 0.0003384941086475823
    high: 0.0003384941086475823
    kind: absolute
  resolution_x: 0.0
  resolution_theta: 0.0
actuators:
  tau_max:
  - 250.0
  - 12.0
  time_constant:
    low: 0.0019960580305878567
    high: 0.0019960580305878567
    kind: absolute
reference:
  kind: multisine
  amplitude_x:
    low: 0.19826771530310172
    high: 0.19826771530310172
    kind: absolute
  amplitude_theta:
    low: 0.5920569983513193
    high: 0.5920569983513193
    kind: absolute
  frequency_x:
    low: 0.34374344016637565
    high: 0.34374344016637565
    kind: absolute
  frequency_theta:
    low: 0.48754767592436365
    high: 0.48754767592436365
    kind: absolute
  random_phase: true
  segment_time:
    low: 2.973757936824639
    high: 2.973757936824639
    kind: absolute
  scan_step:
    low: 0.04456355954030154
    high: 0.04456355954030154
    kind: absolute
reward:
  scale_x: 0.01
  scale_theta: 0.05
  effort_weight: 0.01
  smoothness_weight: 0.01
  torque_variation_weight: 0.0
  quadratic_weight: 0.0
initial_error_x:
  low: 4.4962984958492325e-05
  high: 4.4962984958492325e-05
  kind: absolute
initial_error_theta:
  low: 0.021145003180896987
  high: 0.021145003180896987
  kind: absolute
episode_time: 10.0
control_dt: 0.001
substeps: 10
decision_period: 10
envelope_x: 0.25
envelope_theta: 1.0

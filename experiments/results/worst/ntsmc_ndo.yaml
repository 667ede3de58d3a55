name: randomized-worst-1
description: 'worst case of ntsmc_ndo on randomized: rank 1 (episode seed 0)'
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
    low: 0.299501312776512
    high: 0.299501312776512
    kind: relative
  m_arm:
    low: -0.0707998931428307
    high: -0.0707998931428307
    kind: relative
  inertia_arm:
    low: 0.2489060124749088
    high: 0.2489060124749088
    kind: relative
  l_com:
    low: 0.2853793472654706
    high: 0.2853793472654706
    kind: relative
  inclination:
    low: 1.4788548443179574
    high: 1.4788548443179574
    kind: absolute
  inclination_error:
    low: 0.022914618000290564
    high: 0.022914618000290564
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
    low: 0.12862583655224713
    high: 0.12862583655224713
    kind: relative
disturbances:
  constant_x:
    low: -14.24259977186526
    high: -14.24259977186526
    kind: absolute
  constant_theta:
    low: 0.3244381731776972
    high: 0.3244381731776972
    kind: absolute
  step_x:
    low: -19.991675491689513
    high: -19.991675491689513
    kind: absolute
  step_theta:
    low: 0.010889402665045789
    high: 0.010889402665045789
    kind: absolute
  step_time:
    low: 4.281889649732571
    high: 4.281889649732571
    kind: absolute
  sine_x:
    low: 0.5994768205624776
    high: 0.5994768205624776
    kind: absolute
  sine_theta:
    low: 0.2502760588731692
    high: 0.2502760588731692
    kind: absolute
  sine_frequency:
    low: 2.0865726771753983
    high: 2.0865726771753983
    kind: absolute
  impact_rate: 0.5
  impact_x:
    low: 50.50760346214515
    high: 50.50760346214515
    kind: absolute
  impact_theta:
    low: 0.5242396336929055
    high: 0.5242396336929055
    kind: absolute
  impact_duration:
    low: 0.03388971716576833
    high: 0.03388971716576833
    kind: absolute
  cable_base:
    low: 4.3417863208715834
    high: 4.3417863208715834
    kind: absolute
  cable_gain:
    low: 14.34875841000318
    high: 14.34875841000318
    kind: absolute
  seam_force:
    low: 13.341599915893838
    high: 13.341599915893838
    kind: absolute
  seam_spacing:
    low: 0.4911784511042407
    high: 0.4911784511042407
    kind: absolute
  seam_width: 0.005
sensors:
  noise_x:
    low: 3.51599818876204e-05
    high: 3.51599818876204e-05
    kind: absolute
  noise_theta:
    low: 0.0004441406252830539
    high: 0.0004441406252830539
    kind: absolute
  resolution_x: 0.0
  resolution_theta: 0.0
actuators:
  tau_max:
  - 250.0
  - 12.0
  time_constant:
    low: 0.002786102139466285
    high: 0.002786102139466285
    kind: absolute
reference:
  kind: multisine
  amplitude_x:
    low: 0.18929226903085805
    high: 0.18929226903085805
    kind: absolute
  amplitude_theta:
    low: 0.13834294365877256
    high: 0.13834294365877256
    kind: absolute
  frequency_x:
    low: 0.308945244319475
    high: 0.308945244319475
    kind: absolute
  frequency_theta:
    low: 0.7986839872175089
    high: 0.7986839872175089
    kind: absolute
  random_phase: true
  segment_time:
    low: 1.3634749765397087
    high: 1.3634749765397087
    kind: absolute
  scan_step:
    low: 0.09979971757397396
    high: 0.09979971757397396
    kind: absolute
reward:
  scale_x: 0.01
  scale_theta: 0.05
  effort_weight: 0.01
  smoothness_weight: 0.01
  torque_variation_weight: 0.0
  quadratic_weight: 0.0
initial_error_x:
  low: 0.0017976812045071965
  high: 0.0017976812045071965
  kind: absolute
initial_error_theta:
  low: 0.037624208565898695
  high: 0.037624208565898695
  kind: absolute
episode_time: 10.0
control_dt: 0.001
substeps: 10
decision_period: 10
envelope_x: 0.25
envelope_theta: 1.0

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
    low: 0.2721147087561034
    high: 0.2721147087561034
    kind: relative
  m_arm:
    low: 0.23520808061097792
    high: 0.23520808061097792
    kind: relative
  inertia_arm:
    low: 0.22127479426975855
    high: 0.22127479426975855
    kind: relative
  l_com:
    low: 0.2612551499263443
    high: 0.2612551499263443
    kind: relative
  inclination:
    low: -1.4429591723078212
    high: -1.4429591723078212
    kind: absolute
  inclination_error:
    low: -0.03418639725874904
    high: -0.03418639725874904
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
    low: 0.2718806652996592
    high: 0.2718806652996592
    kind: relative
disturbances:
  constant_x:
    low: 13.484963822879553
    high: 13.484963822879553
    kind: absolute
  constant_theta:
    low: -0.40570271232884203
    high: -0.40570271232884203
    kind: absolute
  step_x:
    low: -18.293351726517
    high: -18.293351726517
    kind: absolute
  step_theta:
    low: -0.4997149545170539
    high: -0.4997149545170539
    kind: absolute
  step_time:
    low: 7.950814780718455
    high: 7.950814780718455
    kind: absolute
  sine_x:
    low: 6.154096420174653
    high: 6.154096420174653
    kind: absolute
  sine_theta:
    low: 0.09973627317697528
    high: 0.09973627317697528
    kind: absolute
  sine_frequency:
    low: 1.7762742900415964
    high: 1.7762742900415964
    kind: absolute
  impact_rate: 0.5
  impact_x:
    low: 50.078522757636215
    high: 50.078522757636215
    kind: absolute
  impact_theta:
    low: 0.6171594535426618
    high: 0.6171594535426618
    kind: absolute
  impact_duration:
    low: 0.07962218350849994
    high: 0.07962218350849994
    kind: absolute
  cable_base:
    low: 4.350460140467575
    high: 4.350460140467575
    kind: absolute
  cable_gain:
    low: 11.514050160002853
    high: 11.514050160002853
    kind: absolute
  seam_force:
    low: 19.893177597027673
    high: 19.893177597027673
    kind: absolute
  seam_spacing:
    low: 0.20812091865594134
    high: 0.20812091865594134
    kind: absolute
  seam_width: 0.005
sensors:
  noise_x:
    low: 4.9016139446398615e-05
    high: 4.9016139446398615e-05
    kind: absolute
  noise_theta:
    low: 6.997590434110177e-06
    high: 6.997590434110177e-06
    kind: absolute
  resolution_x: 0.0
  resolution_theta: 0.0
actuators:
  tau_max:
  - 250.0
  - 12.0
  time_constant:
    low: 0.004902435935471642
    high: 0.004902435935471642
    kind: absolute
reference:
  kind: multisine
  amplitude_x:
    low: 0.18575656558729503
    high: 0.18575656558729503
    kind: absolute
  amplitude_theta:
    low: 0.10339825058911474
    high: 0.10339825058911474
    kind: absolute
  frequency_x:
    low: 0.39948587290839366
    high: 0.39948587290839366
    kind: absolute
  frequency_theta:
    low: 0.7987397024705796
    high: 0.7987397024705796
    kind: absolute
  random_phase: true
  segment_time:
    low: 2.108407798569149
    high: 2.108407798569149
    kind: absolute
  scan_step:
    low: 0.020346473267900633
    high: 0.020346473267900633
    kind: absolute
reward:
  scale_x: 0.01
  scale_theta: 0.05
  effort_weight: 0.01
  smoothness_weight: 0.01
  torque_variation_weight: 0.0
  quadratic_weight: 0.0
initial_error_x:
  low: 0.0034241207546409852
  high: 0.0034241207546409852
  kind: absolute
initial_error_theta:
  low: -0.013990848761880503
  high: -0.013990848761880503
  kind: absolute
episode_time: 10.0
control_dt: 0.001
substeps: 10
decision_period: 10
envelope_x: 0.25
envelope_theta: 1.0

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
    low: 0.29786878954472856
    high: 0.29786878954472856
    kind: relative
  m_arm:
    low: -0.29279606488253934
    high: -0.29279606488253934
    kind: relative
  inertia_arm:
    low: -0.010899079094361108
    high: -0.010899079094361108
    kind: relative
  l_com:
    low: -0.2175473491245477
    high: -0.2175473491245477
    kind: relative
  inclination:
    low: -1.4936464344451101
    high: -1.4936464344451101
    kind: absolute
  inclination_error:
    low: -0.017038479224063877
    high: -0.017038479224063877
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
    low: 0.2923502953219453
    high: 0.2923502953219453
    kind: relative
disturbances:
  constant_x:
    low: 11.839380015649926
    high: 11.839380015649926
    kind: absolute
  constant_theta:
    low: -0.1250273511319151
    high: -0.1250273511319151
    kind: absolute
  step_x:
    low: 8.248779760126695
    high: 8.248779760126695
    kind: absolute
  step_theta:
    low: -0.4553694481707651
    high: -0.4553694481707651
    kind: absolute
  step_time:
    low: 4.6114562537954065
    high: 4.6114562537954065
    kind: absolute
  sine_x:
    low: 0.07513411513598137
    high: 0.07513411513598137
    kind: absolute
  sine_theta:
    low: 0.2211003969314622
    high: 0.2211003969314622
    kind: absolute
  sine_frequency:
    low: 0.5799881896477832
    high: 0.5799881896477832
    kind: absolute
  impact_rate: 0.5
  impact_x:
    low: 41.278355603135275
    high: 41.278355603135275
    kind: absolute
  impact_theta:
    low: 1.6162879411824225
    high: 1.6162879411824225
    kind: absolute
  impact_duration:
    low: 0.05257837106886494
    high: 0.05257837106886494
    kind: absolute
  cable_base:
    low: 3.1967269325956837
    high: 3.1967269325956837
    kind: absolute
  cable_gain:
    low: 9.585315008762809
    high: 9.585315008762809
    kind: absolute
  seam_force:
    low: 5.056583766583768
    high: 5.056583766583768
    kind: absolute
  seam_spacing:
    low: 0.307645828001907
    high: 0.307645828001907
    kind: absolute
  seam_width: 0.005
sensors:
  noise_x:
    low: 3.545912918881164e-05
    high: 3.545912918881164e-05
    kind: absolute
  noise_theta:
    low: 0.0006122302088599001
    high: 0.0006122302088599001
    kind: absolute
  resolution_x: 0.0
  resolution_theta: 0.0
actuators:
  tau_max:
  - 250.0
  - 12.0
  time_constant:
    low: 0.001481084074630486
    high: 0.001481084074630486
    kind: absolute
reference:
  kind: multisine
  amplitude_x:
    low: 0.18659902006758144
    high: 0.18659902006758144
    kind: absolute
  amplitude_theta:
    low: 0.5955697627974943
    high: 0.5955697627974943
    kind: absolute
  frequency_x:
    low: 0.34698664720296296
    high: 0.34698664720296296
    kind: absolute
  frequency_theta:
    low: 0.6238885314987672
    high: 0.6238885314987672
    kind: absolute
  random_phase: true
  segment_time:
    low: 2.9769760794179696
    high: 2.9769760794179696
    kind: absolute
  scan_step:
    low: 0.060687524817375244
    high: 0.060687524817375244
    kind: absolute
reward:
  scale_x: 0.01
  scale_theta: 0.05
  effort_weight: 0.01
  smoothness_weight: 0.01
  torque_variation_weight: 0.0
  quadratic_weight: 0.0
initial_error_x:
  low: -0.004803862657362613
  high: -0.004803862657362613
  kind: absolute
initial_error_theta:
  low: -0.03677797865913915
  high: -0.03677797865913915
  kind: absolute
episode_time: 10.0
control_dt: 0.001
substeps: 10
decision_period: 10
envelope_x: 0.25
envelope_theta: 1.0

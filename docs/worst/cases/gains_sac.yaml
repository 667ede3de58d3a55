name: randomized-worst-1
description: 'worst case of gains_sac on randomized: rank 1 (episode seed 0)'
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
    low: 0.2333178284059007
    high: 0.2333178284059007
    kind: relative
  m_arm:
    low: 0.29154053363564975
    high: 0.29154053363564975
    kind: relative
  inertia_arm:
    low: 0.20546638782662469
    high: 0.20546638782662469
    kind: relative
  l_com:
    low: 0.29480390034849885
    high: 0.29480390034849885
    kind: relative
  inclination:
    low: 0.4954245146103138
    high: 0.4954245146103138
    kind: absolute
  inclination_error:
    low: -0.003531773517166145
    high: -0.003531773517166145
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
    low: -0.23305363154914027
    high: -0.23305363154914027
    kind: relative
disturbances:
  constant_x:
    low: -11.811777642640536
    high: -11.811777642640536
    kind: absolute
  constant_theta:
    low: -0.4978812944437136
    high: -0.4978812944437136
    kind: absolute
  step_x:
    low: -6.743281385531244
    high: -6.743281385531244
    kind: absolute
  step_theta:
    low: -0.14590136477676202
    high: -0.14590136477676202
    kind: absolute
  step_time:
    low: 1.9084000901135947
    high: 1.9084000901135947
    kind: absolute
  sine_x:
    low: 1.3332130521155297
    high: 1.3332130521155297
    kind: absolute
  sine_theta:
    low: 0.26634464748989445
    high: 0.26634464748989445
    kind: absolute
  sine_frequency:
    low: 1.3233658713247007
    high: 1.3233658713247007
    kind: absolute
  impact_rate: 0.5
  impact_x:
    low: 38.775367266940954
    high: 38.775367266940954
    kind: absolute
  impact_theta:
    low: 1.7299075753046345
    high: 1.7299075753046345
    kind: absolute
  impact_duration:
    low: 0.049167601866618636
    high: 0.049167601866618636
    kind: absolute
  cable_base:
    low: 4.9961545815268105
    high: 4.9961545815268105
    kind: absolute
  cable_gain:
    low: 5.435272148062807
    high: 5.435272148062807
    kind: absolute
  seam_force:
    low: 14.384006490504634
    high: 14.384006490504634
    kind: absolute
  seam_spacing:
    low: 0.21624029019910382
    high: 0.21624029019910382
    kind: absolute
  seam_width: 0.005
sensors:
  noise_x:
    low: 3.522014615506806e-05
    high: 3.522014615506806e-05
    kind: absolute
  noise_theta:
    low: 0.000999947846903705
    high: 0.000999947846903705
    kind: absolute
  resolution_x: 0.0
  resolution_theta: 0.0
actuators:
  tau_max:
  - 250.0
  - 12.0
  time_constant:
    low: 0.004908738132573758
    high: 0.004908738132573758
    kind: absolute
reference:
  kind: min_jerk
  amplitude_x:
    low: 0.1949811918584789
    high: 0.1949811918584789
    kind: absolute
  amplitude_theta:
    low: 0.36493752519900224
    high: 0.36493752519900224
    kind: absolute
  frequency_x:
    low: 0.3835806977641386
    high: 0.3835806977641386
    kind: absolute
  frequency_theta:
    low: 0.7689212721320109
    high: 0.7689212721320109
    kind: absolute
  random_phase: true
  segment_time:
    low: 1.684901435520402
    high: 1.684901435520402
    kind: absolute
  scan_step:
    low: 0.07303263234785408
    high: 0.07303263234785408
    kind: absolute
reward:
  scale_x: 0.01
  scale_theta: 0.05
  effort_weight: 0.01
  smoothness_weight: 0.01
  torque_variation_weight: 0.0
initial_error_x:
  low: -0.003763092549083835
  high: -0.003763092549083835
  kind: absolute
initial_error_theta:
  low: -0.03288992075780489
  high: -0.03288992075780489
  kind: absolute
episode_time: 10.0
control_dt: 0.001
substeps: 10
decision_period: 10
envelope_x: 0.25
envelope_theta: 1.0

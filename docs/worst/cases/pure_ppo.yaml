name: randomized-worst-1
description: 'worst case of pure_ppo on randomized: rank 1 (episode seed 0)'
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
    low: 0.19897235685859876
    high: 0.19897235685859876
    kind: relative
  m_arm:
    low: 0.014091376597688887
    high: 0.014091376597688887
    kind: relative
  inertia_arm:
    low: 0.11000985292602428
    high: 0.11000985292602428
    kind: relative
  l_com:
    low: 0.27948000066554696
    high: 0.27948000066554696
    kind: relative
  inclination:
    low: -1.5684912498277197
    high: -1.5684912498277197
    kind: absolute
  inclination_error:
    low: -0.027314454561448008
    high: -0.027314454561448008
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
    low: 0.2234597509139909
    high: 0.2234597509139909
    kind: relative
disturbances:
  constant_x:
    low: 14.442418375871075
    high: 14.442418375871075
    kind: absolute
  constant_theta:
    low: 0.09263963788077678
    high: 0.09263963788077678
    kind: absolute
  step_x:
    low: -8.193692061127072
    high: -8.193692061127072
    kind: absolute
  step_theta:
    low: 0.2708149902462931
    high: 0.2708149902462931
    kind: absolute
  step_time:
    low: 7.891446900892106
    high: 7.891446900892106
    kind: absolute
  sine_x:
    low: 5.105493201430801
    high: 5.105493201430801
    kind: absolute
  sine_theta:
    low: 0.04541732628904316
    high: 0.04541732628904316
    kind: absolute
  sine_frequency:
    low: 0.991159158780961
    high: 0.991159158780961
    kind: absolute
  impact_rate: 0.5
  impact_x:
    low: 59.68157702758113
    high: 59.68157702758113
    kind: absolute
  impact_theta:
    low: 1.6076105300713874
    high: 1.6076105300713874
    kind: absolute
  impact_duration:
    low: 0.07153366748191378
    high: 0.07153366748191378
    kind: absolute
  cable_base:
    low: 0.6162654185009004
    high: 0.6162654185009004
    kind: absolute
  cable_gain:
    low: 13.074840504109696
    high: 13.074840504109696
    kind: absolute
  seam_force:
    low: 19.502045986469604
    high: 19.502045986469604
    kind: absolute
  seam_spacing:
    low: 0.40924025344327913
    high: 0.40924025344327913
    kind: absolute
  seam_width: 0.005
sensors:
  noise_x:
    low: 8.530414000947932e-05
    high: 8.530414000947932e-05
    kind: absolute
  noise_theta:
    low: 0.0007521842686675391
    high: 0.0007521842686675391
    kind: absolute
  resolution_x: 0.0
  resolution_theta: 0.0
actuators:
  tau_max:
  - 250.0
  - 12.0
  time_constant:
    low: 0.0005337711466138182
    high: 0.0005337711466138182
    kind: absolute
reference:
  kind: multisine
  amplitude_x:
    low: 0.1826709003025161
    high: 0.1826709003025161
    kind: absolute
  amplitude_theta:
    low: 0.38000528446662096
    high: 0.38000528446662096
    kind: absolute
  frequency_x:
    low: 0.3997307220166194
    high: 0.3997307220166194
    kind: absolute
  frequency_theta:
    low: 0.6113228397736581
    high: 0.6113228397736581
    kind: absolute
  random_phase: true
  segment_time:
    low: 2.7318965850551207
    high: 2.7318965850551207
    kind: absolute
  scan_step:
    low: 0.0354938798255849
    high: 0.0354938798255849
    kind: absolute
reward:
  scale_x: 0.01
  scale_theta: 0.05
  effort_weight: 0.01
  smoothness_weight: 0.01
  torque_variation_weight: 0.0
initial_error_x:
  low: -0.0013086532808822297
  high: -0.0013086532808822297
  kind: absolute
initial_error_theta:
  low: 0.020455956064151376
  high: 0.020455956064151376
  kind: absolute
episode_time: 10.0
control_dt: 0.001
substeps: 10
decision_period: 10
envelope_x: 0.25
envelope_theta: 1.0

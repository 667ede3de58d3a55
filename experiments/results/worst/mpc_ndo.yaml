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
    low: 0.289929093401227
    high: 0.289929093401227
    kind: relative
  m_arm:
    low: 0.21774015234857397
    high: 0.21774015234857397
    kind: relative
  inertia_arm:
    low: 0.09246639744272045
    high: 0.09246639744272045
    kind: relative
  l_com:
    low: 0.2172909831502257
    high: 0.2172909831502257
    kind: relative
  inclination:
    low: 1.5272958994052748
    high: 1.5272958994052748
    kind: absolute
  inclination_error:
    low: 0.019394601195479685
    high: 0.019394601195479685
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
    low: 0.2670990370901772
    high: 0.2670990370901772
    kind: relative
disturbances:
  constant_x:
    low: -9.249927855654114
    high: -9.249927855654114
    kind: absolute
  constant_theta:
    low: -0.07750632959199721
    high: -0.07750632959199721
    kind: absolute
  step_x:
    low: 10.603311003336692
    high: 10.603311003336692
    kind: absolute
  step_theta:
    low: -0.0417494952745292
    high: -0.0417494952745292
    kind: absolute
  step_time:
    low: 3.621040163047152
    high: 3.621040163047152
    kind: absolute
  sine_x:
    low: 6.389733093640083
    high: 6.389733093640083
    kind: absolute
  sine_theta:
    low: 0.07616134461574918
    high: 0.07616134461574918
    kind: absolute
  sine_frequency:
    low: 2.8525745759178154
    high: 2.8525745759178154
    kind: absolute
  impact_rate: 0.5
  impact_x:
    low: 57.01374746819396
    high: 57.01374746819396
    kind: absolute
  impact_theta:
    low: 0.533190989894762
    high: 0.533190989894762
    kind: absolute
  impact_duration:
    low: 0.029976511953677884
    high: 0.029976511953677884
    kind: absolute
  cable_base:
    low: 3.6935061207927316
    high: 3.6935061207927316
    kind: absolute
  cable_gain:
    low: 7.094652395833418
    high: 7.094652395833418
    kind: absolute
  seam_force:
    low: 14.334690866571934
    high: 14.334690866571934
    kind: absolute
  seam_spacing:
    low: 0.36722611692692986
    high: 0.36722611692692986
    kind: absolute
  seam_width: 0.005
sensors:
  noise_x:
    low: 9.276976067318346e-05
    high: 9.276976067318346e-05
    kind: absolute
  noise_theta:
    low: 0.0001982570457178271
    high: 0.0001982570457178271
    kind: absolute
  resolution_x: 0.0
  resolution_theta: 0.0
actuators:
  tau_max:
  - 250.0
  - 12.0
  time_constant:
    low: 0.003293491437764374
    high: 0.003293491437764374
    kind: absolute
reference:
  kind: scan
  amplitude_x:
    low: 0.07154860585243843
    high: 0.07154860585243843
    kind: absolute
  amplitude_theta:
    low: 0.5967846012095238
    high: 0.5967846012095238
    kind: absolute
  frequency_x:
    low: 0.2837377373437182
    high: 0.2837377373437182
    kind: absolute
  frequency_theta:
    low: 0.7893379296394976
    high: 0.7893379296394976
    kind: absolute
  random_phase: true
  segment_time:
    low: 1.5752931944750146
    high: 1.5752931944750146
    kind: absolute
  scan_step:
    low: 0.09206800756901193
    high: 0.09206800756901193
    kind: absolute
reward:
  scale_x: 0.01
  scale_theta: 0.05
  effort_weight: 0.01
  smoothness_weight: 0.01
  torque_variation_weight: 0.0
  quadratic_weight: 0.0
initial_error_x:
  low: -0.004858430406717356
  high: -0.004858430406717356
  kind: absolute
initial_error_theta:
  low: -0.04332883888795228
  high: -0.04332883888795228
  kind: absolute
episode_time: 10.0
control_dt: 0.001
substeps: 10
decision_period: 10
envelope_x: 0.25
envelope_theta: 1.0

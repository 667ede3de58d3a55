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
    low: 0.2911400601062553
    high: 0.2911400601062553
    kind: relative
  m_arm:
    low: 0.2188083727170354
    high: 0.2188083727170354
    kind: relative
  inertia_arm:
    low: 0.07858879956421777
    high: 0.07858879956421777
    kind: relative
  l_com:
    low: -0.24571362344997638
    high: -0.24571362344997638
    kind: relative
  inclination:
    low: -1.382802938962865
    high: -1.382802938962865
    kind: absolute
  inclination_error:
    low: -0.029622745596942848
    high: -0.029622745596942848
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
    low: 0.29425755160517447
    high: 0.29425755160517447
    kind: relative
disturbances:
  constant_x:
    low: 14.96374596073225
    high: 14.96374596073225
    kind: absolute
  constant_theta:
    low: 0.21198419527845835
    high: 0.21198419527845835
    kind: absolute
  step_x:
    low: 19.022016326566657
    high: 19.022016326566657
    kind: absolute
  step_theta:
    low: -0.4844812318120887
    high: -0.4844812318120887
    kind: absolute
  step_time:
    low: 3.446051402679326
    high: 3.446051402679326
    kind: absolute
  sine_x:
    low: 2.9344201951832014
    high: 2.9344201951832014
    kind: absolute
  sine_theta:
    low: 0.023237467974811903
    high: 0.023237467974811903
    kind: absolute
  sine_frequency:
    low: 0.5254949157178778
    high: 0.5254949157178778
    kind: absolute
  impact_rate: 0.5
  impact_x:
    low: 58.572186805429624
    high: 58.572186805429624
    kind: absolute
  impact_theta:
    low: 1.644489920296293
    high: 1.644489920296293
    kind: absolute
  impact_duration:
    low: 0.056827922164026795
    high: 0.056827922164026795
    kind: absolute
  cable_base:
    low: 2.9418062941203256
    high: 2.9418062941203256
    kind: absolute
  cable_gain:
    low: 11.328781443379157
    high: 11.328781443379157
    kind: absolute
  seam_force:
    low: 16.991528246058365
    high: 16.991528246058365
    kind: absolute
  seam_spacing:
    low: 0.2329079445479968
    high: 0.2329079445479968
    kind: absolute
  seam_width: 0.005
sensors:
  noise_x:
    low: 1.9614532387956202e-05
    high: 1.9614532387956202e-05
    kind: absolute
  noise_theta:
    low: 0.0009184606821858235
    high: 0.0009184606821858235
    kind: absolute
  resolution_x: 0.0
  resolution_theta: 0.0
actuators:
  tau_max:
  - 250.0
  - 12.0
  time_constant:
    low: 0.003330374097550573
    high: 0.003330374097550573
    kind: absolute
reference:
  kind: sinusoid
  amplitude_x:
    low: 0.18192978318012903
    high: 0.18192978318012903
    kind: absolute
  amplitude_theta:
    low: 0.11333633761534719
    high: 0.11333633761534719
    kind: absolute
  frequency_x:
    low: 0.3991633797713302
    high: 0.3991633797713302
    kind: absolute
  frequency_theta:
    low: 0.7704571563797391
    high: 0.7704571563797391
    kind: absolute
  random_phase: true
  segment_time:
    low: 2.9981482127936
    high: 2.9981482127936
    kind: absolute
  scan_step:
    low: 0.08377672842677639
    high: 0.08377672842677639
    kind: absolute
reward:
  scale_x: 0.01
  scale_theta: 0.05
  effort_weight: 0.01
  smoothness_weight: 0.01
  torque_variation_weight: 0.0
  quadratic_weight: 0.0
initial_error_x:
  low: -0.0010639868445256181
  high: -0.0010639868445256181
  kind: absolute
initial_error_theta:
  low: -0.0014175568047617437
  high: -0.0014175568047617437
  kind: absolute
episode_time: 10.0
control_dt: 0.001
substeps: 10
decision_period: 10
envelope_x: 0.25
envelope_theta: 1.0

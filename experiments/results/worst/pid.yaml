name: randomized-worst-1
description: 'worst case of pid on randomized: rank 1 (episode seed 0)'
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
    low: 0.286562448789272
    high: 0.286562448789272
    kind: relative
  m_arm:
    low: -0.10639788428433608
    high: -0.10639788428433608
    kind: relative
  inertia_arm:
    low: -0.15002579080578257
    high: -0.15002579080578257
    kind: relative
  l_com:
    low: -0.10844682077557152
    high: -0.10844682077557152
    kind: relative
  inclination:
    low: -1.5441632449928022
    high: -1.5441632449928022
    kind: absolute
  inclination_error:
    low: 0.021815602513769454
    high: 0.021815602513769454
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
    low: -0.09232676077487928
    high: -0.09232676077487928
    kind: relative
disturbances:
  constant_x:
    low: 5.364785254699786
    high: 5.364785254699786
    kind: absolute
  constant_theta:
    low: -0.4459890640900301
    high: -0.4459890640900301
    kind: absolute
  step_x:
    low: -3.8581558446850224
    high: -3.8581558446850224
    kind: absolute
  step_theta:
    low: -0.48478938516603276
    high: -0.48478938516603276
    kind: absolute
  step_time:
    low: 6.508691029502988
    high: 6.508691029502988
    kind: absolute
  sine_x:
    low: 9.295626783599944
    high: 9.295626783599944
    kind: absolute
  sine_theta:
    low: 0.0008194396372964431
    high: 0.0008194396372964431
    kind: absolute
  sine_frequency:
    low: 0.5484704433295762
    high: 0.5484704433295762
    kind: absolute
  impact_rate: 0.5
  impact_x:
    low: 35.701751894044705
    high: 35.701751894044705
    kind: absolute
  impact_theta:
    low: 0.524966488636834
    high: 0.524966488636834
    kind: absolute
  impact_duration:
    low: 0.0629546762951999
    high: 0.0629546762951999
    kind: absolute
  cable_base:
    low: 3.764379037655832
    high: 3.764379037655832
    kind: absolute
  cable_gain:
    low: 16.9646395679881
    high: 16.9646395679881
    kind: absolute
  seam_force:
    low: 19.951229337766392
    high: 19.951229337766392
    kind: absolute
  seam_spacing:
    low: 0.49807092882856424
    high: 0.49807092882856424
    kind: absolute
  seam_width: 0.005
sensors:
  noise_x:
    low: 9.988416467335145e-05
    high: 9.988416467335145e-05
    kind: absolute
  noise_theta:
    low: 3.762022286399223e-05
    high: 3.762022286399223e-05
    kind: absolute
  resolution_x: 0.0
  resolution_theta: 0.0
actuators:
  tau_max:
  - 250.0
  - 12.0
  time_constant:
    low: 0.004986091988563765
    high: 0.004986091988563765
    kind: absolute
reference:
  kind: multisine
  amplitude_x:
    low: 0.18950953649838992
    high: 0.18950953649838992
    kind: absolute
  amplitude_theta:
    low: 0.46102215776552535
    high: 0.46102215776552535
    kind: absolute
  frequency_x:
    low: 0.39633580536088064
    high: 0.39633580536088064
    kind: absolute
  frequency_theta:
    low: 0.49623313811576164
    high: 0.49623313811576164
    kind: absolute
  random_phase: true
  segment_time:
    low: 1.256004932717461
    high: 1.256004932717461
    kind: absolute
  scan_step:
    low: 0.03351261152813663
    high: 0.03351261152813663
    kind: absolute
reward:
  scale_x: 0.01
  scale_theta: 0.05
  effort_weight: 0.01
  smoothness_weight: 0.01
  torque_variation_weight: 0.0
  quadratic_weight: 0.0
initial_error_x:
  low: 0.004977534113530842
  high: 0.004977534113530842
  kind: absolute
initial_error_theta:
  low: 0.038197701341016174
  high: 0.038197701341016174
  kind: absolute
episode_time: 10.0
control_dt: 0.001
substeps: 10
decision_period: 10
envelope_x: 0.25
envelope_theta: 1.0

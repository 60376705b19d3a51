# drake_cpg MLR parameters, from `drake-cpg train`
curvatures: [0.0, 0.5, 1.0, 2.0]
policies:
- frequency_scale: 1.05
  step_amplitude: 0.9780287149696139
  turn: 0.0
  lateral_sway: 0.9462890696320827
  arm_swing: 1.0
  torso_pitch: -0.014737375234074868
  knee_bend: 0.0
  gyro_pitch_gain: 0.05
  gyro_roll_gain: 0.05
  heading_gain: 6.0
  phase_reset_gain: 1.0
- frequency_scale: 1.0
  step_amplitude: 0.9685875785150627
  turn: 0.5467836562534405
  lateral_sway: 1.1
  arm_swing: 1.0
  torso_pitch: -0.029255323641684206
  knee_bend: 0.0
  gyro_pitch_gain: 0.05
  gyro_roll_gain: 0.05
  heading_gain: 4.0
  phase_reset_gain: 1.0
- frequency_scale: 0.95
  step_amplitude: 0.9938609367515692
  turn: 1.093567312506881
  lateral_sway: 0.875965028988542
  arm_swing: 1.0
  torso_pitch: -0.06466243311863601
  knee_bend: 0.0
  gyro_pitch_gain: 0.05
  gyro_roll_gain: 0.05
  heading_gain: 6.0
  phase_reset_gain: 1.0
- frequency_scale: 1.0
  step_amplitude: 1.0
  turn: 2.1871346250137615
  lateral_sway: 1.0
  arm_swing: 1.0
  torso_pitch: 0.0
  knee_bend: 0.0
  gyro_pitch_gain: 0.05
  gyro_roll_gain: 0.05
  heading_gain: 5.0
  phase_reset_gain: 1.0

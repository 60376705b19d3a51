# drake_cpg MLR parameters, from `drake-cpg train`
curvatures: [0.0, 0.5, 1.0, 2.0]
policies:
- frequency_scale: 0.9162701839716522
  step_amplitude: 1.2862199239524545
  turn: 0.0
  lateral_sway: 1.3782629456760898
  arm_swing: 1.0
  torso_pitch: -0.08488755830079889
  knee_bend: 0.0
  gyro_pitch_gain: 0.05
  gyro_roll_gain: 0.05
  heading_gain: 5.352514533897837
  phase_reset_gain: 1.0
- frequency_scale: 1.1227545448063236
  step_amplitude: 1.1948324740284435
  turn: 0.26828540451456284
  lateral_sway: 0.7946599357925499
  arm_swing: 1.0
  torso_pitch: 0.03519114362548542
  knee_bend: 0.0
  gyro_pitch_gain: 0.05
  gyro_roll_gain: 0.05
  heading_gain: 5.165339112409364
  phase_reset_gain: 1.0
- frequency_scale: 1.0
  step_amplitude: 1.0
  turn: 1.088248787818816
  lateral_sway: 1.0
  arm_swing: 1.0
  torso_pitch: 0.0
  knee_bend: 0.0
  gyro_pitch_gain: 0.05
  gyro_roll_gain: 0.05
  heading_gain: 5.0
  phase_reset_gain: 1.0
- frequency_scale: 1.0
  step_amplitude: 1.0
  turn: 2.176497575637632
  lateral_sway: 1.0
  arm_swing: 1.0
  torso_pitch: 0.0
  knee_bend: 0.0
  gyro_pitch_gain: 0.05
  gyro_roll_gain: 0.05
  heading_gain: 5.0
  phase_reset_gain: 1.0

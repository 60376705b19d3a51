# drake_cpg MLR parameters, from `drake-cpg train`
curvatures: [0.0, 0.5, 1.0, 2.0]
speeds: []
speed_limits: []
gaits:
  networks: []
  crossfades: []
policies:
- frequency_scale: 1.0
  step_amplitude: 1.0
  turn: 0.0
  lateral_sway: 0.9
  arm_swing: 1.0
  torso_pitch: -0.02999999999999997
  knee_bend: 0.0
  gyro_pitch_gain: 0.05
  gyro_roll_gain: 0.05
  heading_gain: 6.0
  phase_reset_gain: 1.0
- frequency_scale: 1.0
  step_amplitude: 1.0
  turn: 0.5207166573962642
  lateral_sway: 1.0
  arm_swing: 1.0
  torso_pitch: 0.0
  knee_bend: 0.0
  gyro_pitch_gain: 0.05
  gyro_roll_gain: 0.05
  heading_gain: 5.0
  phase_reset_gain: 1.0
- frequency_scale: 1.05
  step_amplitude: 1.1
  turn: 1.0414333147925285
  lateral_sway: 0.9
  arm_swing: 1.0
  torso_pitch: -0.02999999999999997
  knee_bend: 0.0
  gyro_pitch_gain: 0.05
  gyro_roll_gain: 0.05
  heading_gain: 5.0
  phase_reset_gain: 1.0
- frequency_scale: 1.0
  step_amplitude: 1.0
  turn: 2.0828666295850566
  lateral_sway: 1.0
  arm_swing: 1.0
  torso_pitch: 0.0
  knee_bend: 0.0
  gyro_pitch_gain: 0.05
  gyro_roll_gain: 0.05
  heading_gain: 5.0
  phase_reset_gain: 1.0

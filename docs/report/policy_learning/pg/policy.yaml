# drake_cpg MLR parameters, from `drake-cpg train`
curvatures: [0.0, 0.5, 1.0, 2.0]
policies:
- frequency_scale: 1.0413580185170237
  step_amplitude: 1.1238362350368296
  turn: 0.0
  lateral_sway: 1.0848583905969567
  arm_swing: 1.0
  torso_pitch: -0.02854543863202247
  knee_bend: 0.0
  gyro_pitch_gain: 0.05
  gyro_roll_gain: 0.05
  heading_gain: 7.480014778279605
  phase_reset_gain: 1.0
- frequency_scale: 1.0
  step_amplitude: 1.1973507908309249
  turn: 0.24412439390940843
  lateral_sway: 0.9
  arm_swing: 1.0
  torso_pitch: 0.02026655856046944
  knee_bend: 0.0
  gyro_pitch_gain: 0.05
  gyro_roll_gain: 0.05
  heading_gain: 4.0
  phase_reset_gain: 1.0
- frequency_scale: 1.05
  step_amplitude: 1.0707859313557553
  turn: 0.9538974221829095
  lateral_sway: 0.8125381915809856
  arm_swing: 1.0
  torso_pitch: -0.03079149615107185
  knee_bend: 0.0
  gyro_pitch_gain: 0.05
  gyro_roll_gain: 0.05
  heading_gain: 4.0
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

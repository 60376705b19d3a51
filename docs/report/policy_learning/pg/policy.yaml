# drake_cpg MLR parameters, from `drake-cpg train`
curvatures: [0.0, 0.5, 1.0, 2.0]
policies:
- frequency_scale: 1.1116086521945099
  step_amplitude: 1.2530942941889422
  turn: 0.0
  lateral_sway: 1.231949716198819
  arm_swing: 1.0
  torso_pitch: -0.037032298545014386
  knee_bend: 0.0
  gyro_pitch_gain: 0.05
  gyro_roll_gain: 0.05
  heading_gain: 4.8843537128145
  phase_reset_gain: 1.0
- frequency_scale: 1.0504484910726997
  step_amplitude: 1.0687938011011315
  turn: 0.5207166573962643
  lateral_sway: 0.9540891046215996
  arm_swing: 1.0
  torso_pitch: -0.0454768748361255
  knee_bend: 0.0
  gyro_pitch_gain: 0.05
  gyro_roll_gain: 0.05
  heading_gain: 5.0
  phase_reset_gain: 1.0
- frequency_scale: 0.9944391456573793
  step_amplitude: 1.07874479301356
  turn: 0.858960551975688
  lateral_sway: 0.9287409676109593
  arm_swing: 1.0
  torso_pitch: -0.05059112412417399
  knee_bend: 0.0
  gyro_pitch_gain: 0.05
  gyro_roll_gain: 0.05
  heading_gain: 6.0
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

# drake_cpg MLR parameters, from `drake-cpg train`
# drake-cpg train --init straight --curvatures 0,0.5,-0.5,1,-1,2,-2 --learn turn,heading_gain --rollouts-per-iteration 6 --iterations 7 --episode-s 10 --workers 2 --learner pg (at commit 6e5333b; docs/mlr.md, Results)
curvatures: [0.0, 0.5, 1.0, 2.0]
policies:
- frequency_scale: 1.0
  step_amplitude: 1.0
  turn: 0.0
  lateral_sway: 1.0
  arm_swing: 1.0
  torso_pitch: 0.0
  knee_bend: 0.0
  gyro_pitch_gain: 0.05
  gyro_roll_gain: 0.05
  heading_gain: 6.000000000000001
  phase_reset_gain: 1.0
- frequency_scale: 1.0
  step_amplitude: 1.0
  turn: 0.4853286059603503
  lateral_sway: 1.0
  arm_swing: 1.0
  torso_pitch: 0.0
  knee_bend: 0.0
  gyro_pitch_gain: 0.05
  gyro_roll_gain: 0.05
  heading_gain: 7.235314259887481
  phase_reset_gain: 1.0
- frequency_scale: 1.0
  step_amplitude: 1.0
  turn: 0.9474894541836094
  lateral_sway: 1.0
  arm_swing: 1.0
  torso_pitch: 0.0
  knee_bend: 0.0
  gyro_pitch_gain: 0.05
  gyro_roll_gain: 0.05
  heading_gain: 4.688738046568018
  phase_reset_gain: 1.0
- frequency_scale: 1.0
  step_amplitude: 1.0
  turn: 1.9242640687119286
  lateral_sway: 1.0
  arm_swing: 1.0
  torso_pitch: 0.0
  knee_bend: 0.0
  gyro_pitch_gain: 0.05
  gyro_roll_gain: 0.05
  heading_gain: 2.4142135623730954
  phase_reset_gain: 1.0

# drake_cpg MLR parameters, from `drake-cpg train`
# drake-cpg train --init straight --curvatures 0,0.5,-0.5,1,-1,2,-2 --learn turn,heading_gain --rollouts-per-iteration 6 --iterations 7 --episode-s 10 --workers 2 --learner pg (at commit b7e6521; docs/mlr.md, Results)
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
  turn: 0.7298214931977851
  lateral_sway: 1.0
  arm_swing: 1.0
  torso_pitch: 0.0
  knee_bend: 0.0
  gyro_pitch_gain: 0.05
  gyro_roll_gain: 0.05
  heading_gain: 2.1426333222124856
  phase_reset_gain: 1.0
- frequency_scale: 1.0
  step_amplitude: 1.0
  turn: 1.1145732040717498
  lateral_sway: 1.0
  arm_swing: 1.0
  torso_pitch: 0.0
  knee_bend: 0.0
  gyro_pitch_gain: 0.05
  gyro_roll_gain: 0.05
  heading_gain: 6.374621959134025
  phase_reset_gain: 1.0
- frequency_scale: 1.0
  step_amplitude: 1.0
  turn: 2.2189338210764182
  lateral_sway: 1.0
  arm_swing: 1.0
  torso_pitch: 0.0
  knee_bend: 0.0
  gyro_pitch_gain: 0.05
  gyro_roll_gain: 0.05
  heading_gain: 1.680210338100334
  phase_reset_gain: 1.0

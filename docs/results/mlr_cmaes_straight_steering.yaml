# drake_cpg MLR parameters, from `drake-cpg train`
# drake-cpg train --init straight --curvatures 0,0.5,-0.5,1,-1,2,-2 --learn turn,heading_gain --rollouts-per-iteration 6 --iterations 7 --episode-s 10 --workers 2 --learner cmaes (at commit b7e6521; docs/mlr.md, Results)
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
  heading_gain: 12.582073885663007
  phase_reset_gain: 1.0
- frequency_scale: 1.0
  step_amplitude: 1.0
  turn: 0.4008421471404944
  lateral_sway: 1.0
  arm_swing: 1.0
  torso_pitch: 0.0
  knee_bend: 0.0
  gyro_pitch_gain: 0.05
  gyro_roll_gain: 0.05
  heading_gain: 15.467610883121557
  phase_reset_gain: 1.0
- frequency_scale: 1.0
  step_amplitude: 1.0
  turn: 0.9004224051821903
  lateral_sway: 1.0
  arm_swing: 1.0
  torso_pitch: 0.0
  knee_bend: 0.0
  gyro_pitch_gain: 0.05
  gyro_roll_gain: 0.05
  heading_gain: 7.175003093657524
  phase_reset_gain: 1.0
- frequency_scale: 1.0
  step_amplitude: 1.0
  turn: 2.4852963129077112
  lateral_sway: 1.0
  arm_swing: 1.0
  torso_pitch: 0.0
  knee_bend: 0.0
  gyro_pitch_gain: 0.05
  gyro_roll_gain: 0.05
  heading_gain: 4.3604296009539345
  phase_reset_gain: 1.0

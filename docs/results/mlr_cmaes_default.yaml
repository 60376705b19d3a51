# drake_cpg MLR parameters, from `drake-cpg train`
# drake-cpg train --episode-s 10 --workers 2 --curvatures 0,0.5,-0.5,1,-1 --rollouts-per-iteration 8 --iterations 7 --learner cmaes (at commit aec94cb; docs/mlr.md, Results)
curvatures: [0.0, 0.5, 1.0, 2.0]
policies:
- frequency_scale: 1.4090565382858224
  step_amplitude: 0.6619171777065049
  turn: 0.0
  lateral_sway: 0.4590118188584014
  arm_swing: 1.0
  torso_pitch: 0.02378765689758361
  knee_bend: 0.0
  gyro_pitch_gain: 0.05
  gyro_roll_gain: 0.05
  heading_gain: 5.147726622770361
  phase_reset_gain: 1.0
- frequency_scale: 1.0548799190721745
  step_amplitude: 0.7868891674904294
  turn: 0.033032715413539915
  lateral_sway: 1.0691614164663439
  arm_swing: 1.0
  torso_pitch: 0.05750667603613496
  knee_bend: 0.0
  gyro_pitch_gain: 0.05
  gyro_roll_gain: 0.05
  heading_gain: 19.28227904845447
  phase_reset_gain: 1.0
- frequency_scale: 1.0
  step_amplitude: 1.0
  turn: 1.1746807235382088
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
  turn: 2.3493614470764177
  lateral_sway: 1.0
  arm_swing: 1.0
  torso_pitch: 0.0
  knee_bend: 0.0
  gyro_pitch_gain: 0.05
  gyro_roll_gain: 0.05
  heading_gain: 5.0
  phase_reset_gain: 1.0

# drake_cpg MLR parameters, from `drake-cpg train`
# drake-cpg train --episode-s 10 --workers 2 --curvatures 0,0.5,-0.5,1,-1,2,-2 --rollouts-per-iteration 6 --iterations 7 --init straight --learner cmaes (at commit aec94cb; docs/mlr.md, Results)
curvatures: [0.0, 0.5, 1.0, 2.0]
policies:
- frequency_scale: 0.6125237279606908
  step_amplitude: 0.7030179178179227
  turn: 0.0
  lateral_sway: 1.5958260407380351
  arm_swing: 1.0
  torso_pitch: 0.14252011793627778
  knee_bend: 0.0
  gyro_pitch_gain: 0.05
  gyro_roll_gain: 0.05
  heading_gain: 4.713758565434601
  phase_reset_gain: 1.0
- frequency_scale: 0.9458904616207271
  step_amplitude: 0.6468842782214841
  turn: 0.1255251938856441
  lateral_sway: 0.9427936873479366
  arm_swing: 1.0
  torso_pitch: 0.06407436926541582
  knee_bend: 0.0
  gyro_pitch_gain: 0.05
  gyro_roll_gain: 0.05
  heading_gain: 4.111794145420211
  phase_reset_gain: 1.0
- frequency_scale: 1.3205869248278397
  step_amplitude: 0.032540994941680536
  turn: -0.4470356388344099
  lateral_sway: 0.1209869362017797
  arm_swing: 1.0
  torso_pitch: 0.05490513907383998
  knee_bend: 0.0
  gyro_pitch_gain: 0.05
  gyro_roll_gain: 0.05
  heading_gain: 14.052896847015132
  phase_reset_gain: 1.0
- frequency_scale: 0.9914736492551449
  step_amplitude: 0.6908161101107365
  turn: 1.3911346020547048
  lateral_sway: 0.4893982989497546
  arm_swing: 1.0
  torso_pitch: -0.05767695042758292
  knee_bend: 0.0
  gyro_pitch_gain: 0.05
  gyro_roll_gain: 0.05
  heading_gain: 1.3509492725087344
  phase_reset_gain: 1.0

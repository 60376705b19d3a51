# drake_cpg MLR parameters, from `drake-cpg train`
# drake-cpg train --episode-s 10 --workers 2 --curvatures 0,0.5,-0.5,1,-1 --rollouts-per-iteration 8 --iterations 7 --learner pg (at commit aec94cb; docs/mlr.md, Results)
curvatures: [0.0, 0.5, 1.0, 2.0]
policies:
- frequency_scale: 1.1619724309506752
  step_amplitude: 0.8279593222684757
  turn: 0.0
  lateral_sway: 0.9694819731746583
  arm_swing: 1.0
  torso_pitch: -0.0018741155041182567
  knee_bend: 0.0
  gyro_pitch_gain: 0.05
  gyro_roll_gain: 0.05
  heading_gain: 5.022282257560305
  phase_reset_gain: 1.0
- frequency_scale: 1.0
  step_amplitude: 0.901423118538824
  turn: 0.5873403617691046
  lateral_sway: 1.0521869153621255
  arm_swing: 1.0
  torso_pitch: -0.046441023016541016
  knee_bend: 0.0
  gyro_pitch_gain: 0.05
  gyro_roll_gain: 0.05
  heading_gain: 5.599585568678636
  phase_reset_gain: 1.0
- frequency_scale: 1.0
  step_amplitude: 0.9
  turn: 0.8746807235382086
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
  turn: 2.3493614470764177
  lateral_sway: 1.0
  arm_swing: 1.0
  torso_pitch: 0.0
  knee_bend: 0.0
  gyro_pitch_gain: 0.05
  gyro_roll_gain: 0.05
  heading_gain: 5.0
  phase_reset_gain: 1.0

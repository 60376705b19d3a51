# drake_cpg MLR parameters, from `drake-cpg train`
# drake-cpg train --init straight --curvatures 0,0.5,-0.5,1,-1,2,-2 --learn turn,heading_gain --rollouts-per-iteration 6 --iterations 7 --episode-s 10 --workers 2 --learner cmaes (at commit 6e5333b plus the one-entry CMA-ES fix; docs/mlr.md, Results)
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
  heading_gain: 17.643649105495825
  phase_reset_gain: 1.0
- frequency_scale: 1.0
  step_amplitude: 1.0
  turn: 0.8005557787033619
  lateral_sway: 1.0
  arm_swing: 1.0
  torso_pitch: 0.0
  knee_bend: 0.0
  gyro_pitch_gain: 0.05
  gyro_roll_gain: 0.05
  heading_gain: 14.069545194661758
  phase_reset_gain: 1.0
- frequency_scale: 1.0
  step_amplitude: 1.0
  turn: 1.0173324026399841
  lateral_sway: 1.0
  arm_swing: 1.0
  torso_pitch: 0.0
  knee_bend: 0.0
  gyro_pitch_gain: 0.05
  gyro_roll_gain: 0.05
  heading_gain: 14.570443072290535
  phase_reset_gain: 1.0
- frequency_scale: 1.0
  step_amplitude: 1.0
  turn: 2.0513787463655584
  lateral_sway: 1.0
  arm_swing: 1.0
  torso_pitch: 0.0
  knee_bend: 0.0
  gyro_pitch_gain: 0.05
  gyro_roll_gain: 0.05
  heading_gain: 3.9086383097947786
  phase_reset_gain: 1.0

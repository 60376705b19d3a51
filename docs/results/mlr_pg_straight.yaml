# drake_cpg MLR parameters, from `drake-cpg train`
# drake-cpg train --episode-s 10 --workers 2 --config STEP.yaml --curvatures 0,0.5,-0.5,1,-1,2,-2 --rollouts-per-iteration 6 --iterations 7 --init straight --learner pg, STEP.yaml: learner_options: {step: 0.2} (at commit aec94cb; docs/mlr.md, Results)
curvatures: [0.0, 0.5, 1.0, 2.0]
policies:
- frequency_scale: 0.9448436764857524
  step_amplitude: 0.6790986609537177
  turn: 0.0
  lateral_sway: 1.2025396023068102
  arm_swing: 1.0
  torso_pitch: 0.06114295779285872
  knee_bend: 0.0
  gyro_pitch_gain: 0.05
  gyro_roll_gain: 0.05
  heading_gain: 4.904070006868207
  phase_reset_gain: 1.0
- frequency_scale: 1.088943927239287
  step_amplitude: 0.8224019097816108
  turn: 0.6252986465673498
  lateral_sway: 0.6718925251592462
  arm_swing: 1.0
  torso_pitch: 0.004162705298695335
  knee_bend: 0.0
  gyro_pitch_gain: 0.05
  gyro_roll_gain: 0.05
  heading_gain: 4.320659575533968
  phase_reset_gain: 1.0
- frequency_scale: 0.8953687155642833
  step_amplitude: 0.8451454539821741
  turn: 0.0
  lateral_sway: 1.0303474050645047
  arm_swing: 1.0
  torso_pitch: 0.0584992452322175
  knee_bend: 0.0
  gyro_pitch_gain: 0.05
  gyro_roll_gain: 0.05
  heading_gain: 3.251101235996414
  phase_reset_gain: 1.0
- frequency_scale: 0.7510506971628728
  step_amplitude: 0.5506717496079949
  turn: 0.36700281450087235
  lateral_sway: 1.132965443211519
  arm_swing: 1.0
  torso_pitch: 0.013769511926557676
  knee_bend: 0.0
  gyro_pitch_gain: 0.05
  gyro_roll_gain: 0.05
  heading_gain: 3.904396482756421
  phase_reset_gain: 1.0

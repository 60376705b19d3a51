# drake_cpg MLR parameters, from `drake-cpg train`
# drake-cpg train --speeds 0.1,0.15,0.2,0.25,0.3 --curvatures 0,0.5,1 --iterations 4 --rollouts-per-iteration 8 --workers 2 --seed 0 (at commit 0676ac9, one speed row per training speed; docs/mlr.md, Results)
curvatures: [0.0, 0.5, 1.0, 2.0]
speeds: [0.04953663036140977, 0.1, 0.15, 0.2, 0.25, 0.3]
speed_limits: [0.3031259061271517, 0.3031259061271517, 0.3031259061271517, 0.15257277981683912]
gaits:
  networks: [slow, default, fast]
  crossfades:
  - [0.09907326072281954, 0.15257277981683912]
  - [0.15257277981683912, 0.3031259061271517]
policies:
- frequency_scale: 1.0
  step_amplitude: 0.5
  turn: 0.0
  lateral_sway: 1.0
  arm_swing: 1.0
  torso_pitch: 0.0
  knee_bend: 0.0
  gyro_pitch_gain: 0.05
  gyro_roll_gain: 0.05
  heading_gain: 5.0
  phase_reset_gain: 1.0
- frequency_scale: 1.0
  step_amplitude: 0.5
  turn: 0.5210882820116874
  lateral_sway: 1.0
  arm_swing: 1.0
  torso_pitch: 0.0
  knee_bend: 0.0
  gyro_pitch_gain: 0.05
  gyro_roll_gain: 0.05
  heading_gain: 5.0
  phase_reset_gain: 1.0
- frequency_scale: 1.0
  step_amplitude: 0.5
  turn: 1.0421765640233749
  lateral_sway: 1.0
  arm_swing: 1.0
  torso_pitch: 0.0
  knee_bend: 0.0
  gyro_pitch_gain: 0.05
  gyro_roll_gain: 0.05
  heading_gain: 5.0
  phase_reset_gain: 1.0
- frequency_scale: 1.0
  step_amplitude: 0.5
  turn: 2.0843531280467498
  lateral_sway: 1.0
  arm_swing: 1.0
  torso_pitch: 0.0
  knee_bend: 0.0
  gyro_pitch_gain: 0.05
  gyro_roll_gain: 0.05
  heading_gain: 5.0
  phase_reset_gain: 1.0
- frequency_scale: 1.0919489581334951
  step_amplitude: 1.0
  turn: 0.0
  lateral_sway: 1.0851648756495762
  arm_swing: 1.0
  torso_pitch: -0.03061884599924336
  knee_bend: 0.0
  gyro_pitch_gain: 0.05
  gyro_roll_gain: 0.05
  heading_gain: 5.941869523390953
  phase_reset_gain: 1.0
- frequency_scale: 1.05
  step_amplitude: 1.1
  turn: 0.5210818400723367
  lateral_sway: 0.9
  arm_swing: 1.0
  torso_pitch: -0.02999999999999997
  knee_bend: 0.0
  gyro_pitch_gain: 0.05
  gyro_roll_gain: 0.05
  heading_gain: 5.0
  phase_reset_gain: 1.0
- frequency_scale: 1.0178971479961563
  step_amplitude: 1.2133673725663863
  turn: 0.7623531538241783
  lateral_sway: 0.9970978651466083
  arm_swing: 1.0
  torso_pitch: -0.02999999999999997
  knee_bend: 0.0
  gyro_pitch_gain: 0.05
  gyro_roll_gain: 0.05
  heading_gain: 6.0
  phase_reset_gain: 1.0
- frequency_scale: 1.0
  step_amplitude: 1.0
  turn: 2.0843273602893473
  lateral_sway: 1.0
  arm_swing: 1.0
  torso_pitch: 0.0
  knee_bend: 0.0
  gyro_pitch_gain: 0.05
  gyro_roll_gain: 0.05
  heading_gain: 5.0
  phase_reset_gain: 1.0
- frequency_scale: 1.05
  step_amplitude: 1.1
  turn: 0.0
  lateral_sway: 0.9
  arm_swing: 1.0
  torso_pitch: -0.02999999999999997
  knee_bend: 0.0
  gyro_pitch_gain: 0.05
  gyro_roll_gain: 0.05
  heading_gain: 6.0
  phase_reset_gain: 1.0
- frequency_scale: 1.140843415416711
  step_amplitude: 0.9612746117862468
  turn: 0.3874853587130209
  lateral_sway: 0.883589210458226
  arm_swing: 1.0
  torso_pitch: -0.02999999999999997
  knee_bend: 0.0
  gyro_pitch_gain: 0.05
  gyro_roll_gain: 0.05
  heading_gain: 5.19954219121134
  phase_reset_gain: 1.0
- frequency_scale: 1.0059402765423044
  step_amplitude: 0.9681921490036459
  turn: 1.0032577576840929
  lateral_sway: 1.0884869168276545
  arm_swing: 1.0
  torso_pitch: -0.009390889386588885
  knee_bend: 0.0
  gyro_pitch_gain: 0.05
  gyro_roll_gain: 0.05
  heading_gain: 4.392171761790021
  phase_reset_gain: 1.0
- frequency_scale: 1.0
  step_amplitude: 1.0
  turn: 2.082938066429864
  lateral_sway: 1.0
  arm_swing: 1.0
  torso_pitch: 0.0
  knee_bend: 0.0
  gyro_pitch_gain: 0.05
  gyro_roll_gain: 0.05
  heading_gain: 5.0
  phase_reset_gain: 1.0
- frequency_scale: 1.012318693003934
  step_amplitude: 1.1144950509542366
  turn: 0.0
  lateral_sway: 0.7786719897477061
  arm_swing: 1.0
  torso_pitch: -0.02509610186187533
  knee_bend: 0.0
  gyro_pitch_gain: 0.05
  gyro_roll_gain: 0.05
  heading_gain: 6.113191216871437
  phase_reset_gain: 1.0
- frequency_scale: 1.0
  step_amplitude: 1.0
  turn: 0.5187042790913375
  lateral_sway: 1.0
  arm_swing: 1.0
  torso_pitch: 0.0
  knee_bend: 0.0
  gyro_pitch_gain: 0.05
  gyro_roll_gain: 0.05
  heading_gain: 5.0
  phase_reset_gain: 1.0
- frequency_scale: 0.9560180974279158
  step_amplitude: 1.1604723858396435
  turn: 0.9573060704062213
  lateral_sway: 1.053925619894376
  arm_swing: 1.0
  torso_pitch: -0.01744251950608161
  knee_bend: 0.0
  gyro_pitch_gain: 0.05
  gyro_roll_gain: 0.05
  heading_gain: 6.025577451281654
  phase_reset_gain: 1.0
- frequency_scale: 1.0
  step_amplitude: 1.0
  turn: 2.07481711636535
  lateral_sway: 1.0
  arm_swing: 1.0
  torso_pitch: 0.0
  knee_bend: 0.0
  gyro_pitch_gain: 0.05
  gyro_roll_gain: 0.05
  heading_gain: 5.0
  phase_reset_gain: 1.0
- frequency_scale: 0.9215051579313037
  step_amplitude: 1.0908114178426949
  turn: 0.0
  lateral_sway: 1.0
  arm_swing: 1.0
  torso_pitch: 0.09004977066016034
  knee_bend: 0.0
  gyro_pitch_gain: 0.05
  gyro_roll_gain: 0.05
  heading_gain: 5.86001003583257
  phase_reset_gain: 1.0
- frequency_scale: 1.05
  step_amplitude: 1.1
  turn: 0.38315768289175534
  lateral_sway: 0.8724645709789818
  arm_swing: 1.0
  torso_pitch: -0.002656808683033418
  knee_bend: 0.0
  gyro_pitch_gain: 0.05
  gyro_roll_gain: 0.05
  heading_gain: 4.192688490469175
  phase_reset_gain: 1.0
- frequency_scale: 1.002017826861293
  step_amplitude: 1.0823780988415677
  turn: 0.7528709014113804
  lateral_sway: 1.2067803357700728
  arm_swing: 1.0
  torso_pitch: -0.02032246105198232
  knee_bend: 0.0
  gyro_pitch_gain: 0.05
  gyro_roll_gain: 0.05
  heading_gain: 3.9804693310309336
  phase_reset_gain: 1.0
- frequency_scale: 1.0
  step_amplitude: 1.0
  turn: 2.0663980395700134
  lateral_sway: 1.0
  arm_swing: 1.0
  torso_pitch: 0.0
  knee_bend: 0.0
  gyro_pitch_gain: 0.05
  gyro_roll_gain: 0.05
  heading_gain: 5.0
  phase_reset_gain: 1.0
- frequency_scale: 0.913646702719682
  step_amplitude: 1.1695905033538663
  turn: 0.0
  lateral_sway: 0.9283041117473423
  arm_swing: 1.0
  torso_pitch: -0.03477696726115054
  knee_bend: 0.0
  gyro_pitch_gain: 0.05
  gyro_roll_gain: 0.05
  heading_gain: 5.882575199197064
  phase_reset_gain: 1.0
- frequency_scale: 0.9957184095229048
  step_amplitude: 1.1506126840211877
  turn: 0.5145117528918823
  lateral_sway: 1.0
  arm_swing: 1.0
  torso_pitch: -0.007691101242469467
  knee_bend: 0.0
  gyro_pitch_gain: 0.05
  gyro_roll_gain: 0.05
  heading_gain: 6.0
  phase_reset_gain: 1.0
- frequency_scale: 1.0
  step_amplitude: 1.0
  turn: 0.7290235057837644
  lateral_sway: 0.9
  arm_swing: 1.0
  torso_pitch: 0.030000000000000027
  knee_bend: 0.0
  gyro_pitch_gain: 0.05
  gyro_roll_gain: 0.05
  heading_gain: 6.0
  phase_reset_gain: 1.0
- frequency_scale: 1.0
  step_amplitude: 1.0
  turn: 2.05804701156753
  lateral_sway: 1.0
  arm_swing: 1.0
  torso_pitch: 0.0
  knee_bend: 0.0
  gyro_pitch_gain: 0.05
  gyro_roll_gain: 0.05
  heading_gain: 5.0
  phase_reset_gain: 1.0

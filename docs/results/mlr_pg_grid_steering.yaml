# drake_cpg MLR parameters, from `drake-cpg train`
# drake-cpg train --speeds 0.1,0.15,0.2,0.25,0.3 --curvatures 0,0.5,1 --iterations 4 --rollouts-per-iteration 8 --learn turn,heading_gain,lateral_sway,torso_pitch --workers 2 --seed 0 --scenario-text '{velocity_penalty: 5.0, episode: {hldu: {lateral_gain: 4.0, heading_gain: 3.0}}}' (at commit c2411b9; docs/mlr.md, Results)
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
- frequency_scale: 1.0
  step_amplitude: 1.0
  turn: 0.0
  lateral_sway: 0.8013968699245126
  arm_swing: 1.0
  torso_pitch: 0.0
  knee_bend: 0.0
  gyro_pitch_gain: 0.05
  gyro_roll_gain: 0.05
  heading_gain: 8.235965405137923
  phase_reset_gain: 1.0
- frequency_scale: 1.0
  step_amplitude: 1.0
  turn: 0.2210818400723369
  lateral_sway: 0.9047483652496113
  arm_swing: 1.0
  torso_pitch: -0.014729832480958216
  knee_bend: 0.0
  gyro_pitch_gain: 0.05
  gyro_roll_gain: 0.05
  heading_gain: 5.223144220437447
  phase_reset_gain: 1.0
- frequency_scale: 1.0
  step_amplitude: 1.0
  turn: 0.49633010348193984
  lateral_sway: 0.8050311571776103
  arm_swing: 1.0
  torso_pitch: -0.017389130374025008
  knee_bend: 0.0
  gyro_pitch_gain: 0.05
  gyro_roll_gain: 0.05
  heading_gain: 5.497991950496574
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
- frequency_scale: 1.0
  step_amplitude: 1.0
  turn: 0.0
  lateral_sway: 0.7386761344214323
  arm_swing: 1.0
  torso_pitch: -0.04349936399404841
  knee_bend: 0.0
  gyro_pitch_gain: 0.05
  gyro_roll_gain: 0.05
  heading_gain: 7.155932462031957
  phase_reset_gain: 1.0
- frequency_scale: 1.0
  step_amplitude: 1.0
  turn: 0.2207345166074659
  lateral_sway: 0.7432987739922804
  arm_swing: 1.0
  torso_pitch: -0.04767767855346783
  knee_bend: 0.0
  gyro_pitch_gain: 0.05
  gyro_roll_gain: 0.05
  heading_gain: 5.0
  phase_reset_gain: 1.0
- frequency_scale: 1.0
  step_amplitude: 1.0
  turn: 0.7414690332149321
  lateral_sway: 0.8858733127818618
  arm_swing: 1.0
  torso_pitch: -0.05256591147182643
  knee_bend: 0.0
  gyro_pitch_gain: 0.05
  gyro_roll_gain: 0.05
  heading_gain: 5.149211325436705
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
- frequency_scale: 1.0
  step_amplitude: 1.0
  turn: 0.0
  lateral_sway: 0.867835561984857
  arm_swing: 1.0
  torso_pitch: 0.0
  knee_bend: 0.0
  gyro_pitch_gain: 0.05
  gyro_roll_gain: 0.05
  heading_gain: 6.5010849850738435
  phase_reset_gain: 1.0
- frequency_scale: 1.0
  step_amplitude: 1.0
  turn: 0.22535934971382732
  lateral_sway: 0.7005030175661908
  arm_swing: 1.0
  torso_pitch: 0.0
  knee_bend: 0.0
  gyro_pitch_gain: 0.05
  gyro_roll_gain: 0.05
  heading_gain: 6.660031609488708
  phase_reset_gain: 1.0
- frequency_scale: 1.0
  step_amplitude: 1.0
  turn: 0.7638776835069123
  lateral_sway: 0.9
  arm_swing: 1.0
  torso_pitch: 0.0
  knee_bend: 0.0
  gyro_pitch_gain: 0.05
  gyro_roll_gain: 0.05
  heading_gain: 5.412516328419304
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
- frequency_scale: 1.0
  step_amplitude: 1.0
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
  step_amplitude: 1.0
  turn: 0.8165995098925043
  lateral_sway: 0.7614301459564572
  arm_swing: 1.0
  torso_pitch: 0.07719007621918794
  knee_bend: 0.0
  gyro_pitch_gain: 0.05
  gyro_roll_gain: 0.05
  heading_gain: 6.993225323558969
  phase_reset_gain: 1.0
- frequency_scale: 1.0
  step_amplitude: 1.0
  turn: 0.7331990197850065
  lateral_sway: 1.1
  arm_swing: 1.0
  torso_pitch: 0.0
  knee_bend: 0.0
  gyro_pitch_gain: 0.05
  gyro_roll_gain: 0.05
  heading_gain: 4.0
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
- frequency_scale: 1.0
  step_amplitude: 1.0
  turn: 0.0
  lateral_sway: 1.0399395668141214
  arm_swing: 1.0
  torso_pitch: 0.056783622470748085
  knee_bend: 0.0
  gyro_pitch_gain: 0.05
  gyro_roll_gain: 0.05
  heading_gain: 4.636438157345007
  phase_reset_gain: 1.0
- frequency_scale: 1.0
  step_amplitude: 1.0
  turn: 0.21451175289188207
  lateral_sway: 1.1
  arm_swing: 1.0
  torso_pitch: 0.030000000000000027
  knee_bend: 0.0
  gyro_pitch_gain: 0.05
  gyro_roll_gain: 0.05
  heading_gain: 4.0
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

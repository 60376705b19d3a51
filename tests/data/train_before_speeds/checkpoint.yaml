config_digest: 351c45eec7fe276b07efeeb595e96f2d12407bb8f378df219e9785f3686be1b3
config: "curvatures: [0.0, 1.0]\nspeed: 0.2\nlearner: pg\niterations: 2\nrollouts_per_iteration:\
  \ 3\nlearned: [turn, heading_gain, step_amplitude, frequency_scale, lateral_sway,\
  \ torso_pitch]\nlearner_options: {}\ninit: default\nseed: 0\nvelocity_penalty: 0.5\n\
  episode:\n  world:\n    plant:\n      time_step: 0.002\n      use_sampled_output_ports:\
  \ true\n      penetration_allowance: 0.001\n      stiction_tolerance: 0.0001\n \
  \     contact_model: point\n      discrete_contact_approximation: sap\n      sap_near_rigid_threshold:\
  \ 1.0\n      contact_surface_representation: polygon\n      adjacent_bodies_collision_filters:\
  \ true\n    friction: 1.0\n    contact:\n      point_stiffness: 500000.0\n     \
  \ relaxation_time: 0.05\n      hunt_crossley_dissipation: 50.0\n    terrain:\n \
  \     kind: flat\n      roughness_m: 0.005\n      tile_m: 0.05\n      start_m: 0.3\n\
  \      length_m: 5.0\n      width_m: 1.2\n      seed: 0\n    slope_deg: 0.0\n  \
  \  motors: dc\n  llj:\n    mode: implicit_pd\n    legs:\n      kp: 100.0\n     \
  \ kd: 5.0\n      ki: 50.0\n    leg_roll:\n      kp: 100.0\n      kd: 8.0\n     \
  \ ki: 50.0\n    arms:\n      kp: 30.0\n      kd: 1.0\n      ki: 10.0\n    head:\n\
  \      kp: 20.0\n      kd: 1.0\n      ki: 5.0\n    overrides: {}\n    anti_windup_rate:\
  \ 1.0\n  path:\n    kind: straight\n    radius: 1.0\n    turn: left\n    speed:\
  \ 0.2\n    arc_angle: 2.0\n    waypoints: []\n  policy:\n    frequency_scale: 1.0\n\
  \    step_amplitude: 1.0\n    turn: 0.0\n    lateral_sway: 1.0\n    arm_swing: 1.0\n\
  \    torso_pitch: 0.0\n    knee_bend: 0.0\n    gyro_pitch_gain: 0.05\n    gyro_roll_gain:\
  \ 0.05\n    heading_gain: 5.0\n    phase_reset_gain: 1.0\n  use_default_turn: true\n\
  \  feedback_pathways: true\n  balance:\n    slope_gain: 0.8\n    uphill_gain: 0.5\n\
  \    slope_time_constant_s: 0.25\n    cop_pitch_gain: 0.0\n    cop_roll_gain: 0.0\n\
  \    cop_time_constant_s: 2.0\n    flat_fraction: 0.1\n    swing_level_gain: 1.5\n\
  \    attitude_time_constant_s: 2.0\n    limit_rad: 0.2\n  sensor_noise:\n    gyro_radps:\
  \ 0.0\n    accelerometer_mps2: 0.0\n    fsr_N: 0.0\n    delay_s: 0.0\n    seed:\
  \ 0\n  cpg_discrete: true\n  cpg_network: ''\n  gaits: []\n  onset_s: 1.0\n  sensor_period_s:\
  \ 0.01\n  hldu:\n    mode: ground-truth\n    lateral_gain: 0.0\n    heading_gain:\
  \ 0.0\n    lookahead_m: 0.0\n    period_s: 0.01\n    lateral_noise_m: 0.0\n    heading_noise_rad:\
  \ 0.0\n    seed: 0\n    search_curvature: 1.5\n    camera:\n      camera: CameraBottom\n\
  \      width: 160\n      height: 120\n      rate_hz: 10.0\n    vision:\n      min_redness:\
  \ 0.5\n      min_pixels: 40\n      min_extent_m: 0.3\n      max_range_m: 2.0\n \
  \     outlier_m: 0.05\n      weight_radius_m: 0.12\n      memory_s: 3.0\n      memory_points:\
  \ 40\n  camera_record: ''\n  push:\n    impulse_Ns: 0.0\n    start_s: 1.0\n    duration_s:\
  \ 0.1\n    direction_deg: 0.0\n  payoff:\n    w_smoothness: 0.2\n    w_precision:\
  \ 0.4\n    w_speed: 0.4\n    gyro_ref: 1.0\n    force_rate_ref: 60.0\n    lateral_ref:\
  \ 0.05\n    fall_penalty: 1.0\n  simulation_duration: 1.0\n  log_period_s: 0.01\n\
  \  simulator:\n    integration_scheme: runge_kutta2\n    max_step_size: 0.02\n \
  \   accuracy: 0.0001\n    use_error_control: false\n    start_time: 0.0\n    target_realtime_rate:\
  \ 0.0\n    publish_every_time_step: false\n"
iteration: 2
learners:
  '0.0':
    learner: pg
    x0:
    - 5.0
    - 1.0
    - 1.0
    - 1.0
    - 0.0
    lower:
    - 0.0
    - 0.0
    - 0.5
    - 0.0
    - -0.3
    upper:
    - 20.0
    - 2.0
    - 1.5
    - 2.0
    - 0.3
    seed: 0
    options:
      perturbation: 0.05
      step: 0.1
      rollouts: 3
      evaluate_policy: true
    history:
    - candidates:
      - - 5.0
        - 1.0
        - 1.0
        - 1.0
        - 0.0
      - - 6.0
        - 1.0
        - 1.0
        - 0.9
        - -0.02999999999999997
      - - 4.0
        - 0.9
        - 0.95
        - 0.9
        - 0.030000000000000027
      payoffs:
      - 0.5176753290555106
      - 0.5632708340054389
      - 0.3372403102330215
    - candidates:
      - - 6.414213562373094
        - 1.0
        - 1.0
        - 1.0
        - -0.04242640687119281
      - - 6.414213562373094
        - 1.1
        - 1.0
        - 1.0
        - -0.012426406871192841
      - - 7.414213562373094
        - 1.0
        - 1.0
        - 1.0
        - -0.012426406871192841
      payoffs:
      - 0.5485782586545948
      - 0.5326486367212684
      - 0.5276246785311557
  '1.0':
    learner: pg
    x0:
    - 1.0414333147925283
    - 5.0
    - 1.0
    - 1.0
    - 1.0
    - 0.0
    lower:
    - -3.0
    - 0.0
    - 0.0
    - 0.5
    - 0.0
    - -0.3
    upper:
    - 3.0
    - 20.0
    - 2.0
    - 1.5
    - 2.0
    - 0.3
    seed: 1
    options:
      perturbation: 0.05
      step: 0.1
      rollouts: 3
      evaluate_policy: true
    history:
    - candidates:
      - - 1.0414333147925285
        - 5.0
        - 1.0
        - 1.0
        - 1.0
        - 0.0
      - - 1.0414333147925285
        - 5.0
        - 1.1
        - 1.05
        - 0.9
        - -0.02999999999999997
      - - 1.3414333147925284
        - 6.0
        - 0.9
        - 0.95
        - 1.1
        - 0.0
      payoffs:
      - 0.5114922992042935
      - 0.5710962612544831
      - 0.4893107887183154
    - candidates:
      - - 1.0414333147925285
        - 5.0
        - 1.1154700538379252
        - 1.0577350269189627
        - 0.8845299461620748
        - 0.0
      - - 0.7414333147925283
        - 6.0
        - 1.015470053837925
        - 1.0577350269189627
        - 0.8845299461620748
        - 0.0
      - - 0.7414333147925283
        - 4.0
        - 1.2154700538379253
        - 1.1077350269189625
        - 0.9845299461620748
        - 0.0
      payoffs:
      - 0.5070101111443608
      - 0.5116486708423944
      - 0.5233679286104935
records:
- iteration: 0
  knot: 0.0
  candidate: 0
  curvature: 0.0
  entries:
  - 5.0
  - 1.0
  - 1.0
  - 1.0
  - 0.0
  objective: 0.5176753290555106
  total: 0.5176753290555106
  smoothness: 0.3523407940103574
  precision: 0.875099837699015
  speed: 0.2429180879345828
  velocity_penalty: 0.0
  max_velocity_ratio: 0.8303785550170305
  fell: false
  error: null
- iteration: 0
  knot: 0.0
  candidate: 1
  curvature: 0.0
  entries:
  - 6.0
  - 1.0
  - 1.0
  - 0.9
  - -0.02999999999999997
  objective: 0.5632708340054389
  total: 0.5632708340054389
  smoothness: 0.36053150846092963
  precision: 0.9262452030225273
  speed: 0.30166612776060486
  velocity_penalty: 0.0
  max_velocity_ratio: 0.8232350159089218
  fell: false
  error: null
- iteration: 0
  knot: 0.0
  candidate: 2
  curvature: 0.0
  entries:
  - 4.0
  - 0.9
  - 0.95
  - 0.9
  - 0.030000000000000027
  objective: 0.3372403102330215
  total: 0.3372403102330215
  smoothness: 0.22592605025340895
  precision: 0.730137750455849
  speed: 0.0
  velocity_penalty: 0.0
  max_velocity_ratio: 0.6790550309324177
  fell: false
  error: null
- iteration: 0
  knot: 1.0
  candidate: 0
  curvature: 1.0
  entries:
  - 1.0414333147925285
  - 5.0
  - 1.0
  - 1.0
  - 1.0
  - 0.0
  objective: 0.5114922992042935
  total: 0.5114922992042935
  smoothness: 0.32753483188884097
  precision: 0.8798832012733268
  speed: 0.2350801307929864
  velocity_penalty: 0.0
  max_velocity_ratio: 0.8806336779441488
  fell: false
  error: null
- iteration: 0
  knot: 1.0
  candidate: 1
  curvature: 1.0
  entries:
  - 1.0414333147925285
  - 5.0
  - 1.1
  - 1.05
  - 0.9
  - -0.02999999999999997
  objective: 0.5710962612544831
  total: 0.5794738767082637
  smoothness: 0.31740513399872355
  precision: 0.9263338669948255
  speed: 0.3636482577764718
  velocity_penalty: 0.008377615453780574
  max_velocity_ratio: 1.0167552309075611
  fell: false
  error: null
- iteration: 0
  knot: 1.0
  candidate: 2
  curvature: 1.0
  entries:
  - 1.3414333147925284
  - 6.0
  - 0.9
  - 0.95
  - 1.1
  - 0.0
  objective: 0.4893107887183154
  total: 0.4893107887183154
  smoothness: 0.354021556856941
  precision: 0.8816247250677246
  speed: 0.16464146829959336
  velocity_penalty: 0.0
  max_velocity_ratio: 0.652697266930073
  fell: false
  error: null
- iteration: 1
  knot: 0.0
  candidate: 0
  curvature: 0.0
  entries:
  - 6.414213562373094
  - 1.0
  - 1.0
  - 1.0
  - -0.04242640687119281
  objective: 0.5485782586545948
  total: 0.5485782586545948
  smoothness: 0.2824171215137859
  precision: 0.9142759667346734
  speed: 0.3159611191449204
  velocity_penalty: 0.0
  max_velocity_ratio: 0.92560397731867
  fell: false
  error: null
- iteration: 1
  knot: 0.0
  candidate: 1
  curvature: 0.0
  entries:
  - 6.414213562373094
  - 1.1
  - 1.0
  - 1.0
  - -0.012426406871192841
  objective: 0.5326486367212684
  total: 0.5326486367212684
  smoothness: 0.25312994949078066
  precision: 0.8802713162764729
  speed: 0.3247853007813075
  velocity_penalty: 0.0
  max_velocity_ratio: 0.8760797282038987
  fell: false
  error: null
- iteration: 1
  knot: 0.0
  candidate: 2
  curvature: 0.0
  entries:
  - 7.414213562373094
  - 1.0
  - 1.0
  - 1.0
  - -0.012426406871192841
  objective: 0.5276246785311557
  total: 0.5276246785311557
  smoothness: 0.2701872647341166
  precision: 0.8692138435854839
  speed: 0.31475422037534695
  velocity_penalty: 0.0
  max_velocity_ratio: 0.8471212445504708
  fell: false
  error: null
- iteration: 1
  knot: 1.0
  candidate: 0
  curvature: 1.0
  entries:
  - 1.0414333147925285
  - 5.0
  - 1.1154700538379252
  - 1.0577350269189627
  - 0.8845299461620748
  - 0.0
  objective: 0.5070101111443608
  total: 0.5213385232291535
  smoothness: 0.3238733890843482
  precision: 0.9013190958633048
  speed: 0.24009051766740475
  velocity_penalty: 0.014328412084792741
  max_velocity_ratio: 1.0286568241695855
  fell: false
  error: null
- iteration: 1
  knot: 1.0
  candidate: 1
  curvature: 1.0
  entries:
  - 0.7414333147925283
  - 6.0
  - 1.015470053837925
  - 1.0577350269189627
  - 0.8845299461620748
  - 0.0
  objective: 0.5116486708423944
  total: 0.5116486708423944
  smoothness: 0.32456635931878036
  precision: 0.9006229791394768
  speed: 0.21621551830711905
  velocity_penalty: 0.0
  max_velocity_ratio: 0.9490132460460898
  fell: false
  error: null
- iteration: 1
  knot: 1.0
  candidate: 2
  curvature: 1.0
  entries:
  - 0.7414333147925283
  - 4.0
  - 1.2154700538379253
  - 1.1077350269189625
  - 0.9845299461620748
  - 0.0
  objective: 0.5233679286104935
  total: 0.5484316733017093
  smoothness: 0.2807577112284135
  precision: 0.8639943335956599
  speed: 0.3667059940444064
  velocity_penalty: 0.02506374469121575
  max_velocity_ratio: 1.0501274893824315
  fell: false
  error: null
evaluations:
  initial:
    '0.0':
      objective: 0.5176753290555106
      total: 0.5176753290555106
      smoothness: 0.3523407940103574
      precision: 0.875099837699015
      speed: 0.2429180879345828
      velocity_penalty: 0.0
      max_velocity_ratio: 0.8303785550170305
      fell: false
      error: null
    '1.0':
      objective: 0.5114922992042912
      total: 0.5114922992042912
      smoothness: 0.3275348318888367
      precision: 0.8798832012733252
      speed: 0.23508013079298418
      velocity_penalty: 0.0
      max_velocity_ratio: 0.8806336779441489
      fell: false
      error: null
  final:
    '0.0':
      objective: 0.5632708340054389
      total: 0.5632708340054389
      smoothness: 0.36053150846092963
      precision: 0.9262452030225273
      speed: 0.30166612776060486
      velocity_penalty: 0.0
      max_velocity_ratio: 0.8232350159089218
      fell: false
      error: null
    '1.0':
      objective: 0.5710962612544831
      total: 0.5794738767082637
      smoothness: 0.31740513399872355
      precision: 0.9263338669948255
      speed: 0.3636482577764718
      velocity_penalty: 0.008377615453780574
      max_velocity_ratio: 1.0167552309075611
      fell: false
      error: null
wall_s: 8.662209636004263
# sha256 b3c86062024be777108db8393141ab91035c595a9893d540caf959894cff8567

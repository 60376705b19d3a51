# Named walking scenarios (WalkScenario: every key in docs/configuration.md), picked the way
# Drake's examples/hardware_sim picks its own:
#
#   drake-cpg walk --scenario-file examples/scenarios.yaml --scenario-name OneOfEverything
#   drake-cpg walk --scenario-file examples/scenarios.yaml --scenario-name Default \
#       --scenario-text '{simulation_duration: 5, world: {slope_deg: 2}}'
#
# A short flag writes the same keys after both (`--duration 5` is {simulation_duration: 5}).
# tests/test_cli_scenario.py walks every scenario in this file for a fraction of a second.

# The defaults: 20 s straight at 0.15 m/s on the three basic gaits the hand-designed MLR
# blends by speed, steered by ground truth.
Default: {}

# One of everything the walk offers: NAO's camera steering it along a spline, noisy and
# delayed IMU and FSR readings, the balance reflexes with the CoP reflex on, rough ground on a
# slope, a push from the right, the continuous CPG layer integrated by the Simulator, a
# per-motor PID override, a policy and a stop ramp of its own and other payoff weights.
# (`camera_record`, a folder of the camera's frames, is left out: a smoke run should write
# nothing.)
OneOfEverything:
  simulation_duration: 4.0
  log_period_s: 0.02
  world:
    plant: {time_step: 0.001}
    friction: 0.9
    slope_deg: 1.0
    contact: {point_stiffness: 5.0e+5, relaxation_time: 0.05}
    terrain: {kind: rough, roughness_m: 0.002, tile_m: 0.05, start_m: 0.3, length_m: 1.5,
              width_m: 0.8, seed: 3}
  llj:
    overrides:
      LKneePitch: {kp: 110.0, kd: 5.0, ki: 50.0}
  path:
    kind: spline
    speed: 0.18
    waypoints: [[0, 0], [0.5, 0.05], [1.0, 0.2], [1.5, 0.3]]
  policy: {step_amplitude: 1.05, knee_bend: 0.02, heading_gain: 4.0}
  feedback_pathways: true
  balance: {cop_pitch_gain: 0.3, cop_roll_gain: 0.3}
  sensor_noise: {gyro_radps: 0.01, accelerometer_mps2: 0.05, fsr_N: 0.5, delay_s: 0.002,
                 seed: 3}
  cpg_discrete: false
  onset_s: 1.0
  stop_s: 0.8
  hldu:
    mode: vision
    search_curvature: 1.5
    camera: {camera: CameraBottom, width: 160, height: 120, rate_hz: 10.0}
    vision: {memory_s: 3.0, weight_radius_m: 0.12}
  push: {impulse_Ns: 0.5, start_s: 2.5, duration_s: 0.1, direction_deg: 90.0}
  payoff: {w_smoothness: 0.3, w_precision: 0.4, w_speed: 0.3}
  simulator: {integration_scheme: runge_kutta2, max_step_size: 0.02, use_error_control: false}

# An arc of 1 m walked by an MLR given by its knots (what `drake-cpg train` writes as
# DIR/policy.yaml), steered by ground truth with noisy perception.
MlrOnAnArc:
  simulation_duration: 6.0
  path: {kind: arc, radius: 1.0, turn: left}
  mlr:
    curvatures: [0.0, 0.5, 1.0, 2.0]
    policies: [{}, {turn: 0.5}, {turn: 1.0}, {turn: 2.0}]
  hldu: {lateral_noise_m: 0.01, heading_noise_rad: 0.02, seed: 1}

"""The HLDU's decisions: the steering law and its clip, the search when the path is lost, and
its seeded perception noise; the system alone, inputs fixed, one update at a time."""

import numpy as np
import pytest

from drake_cpg.errors import InputError
from drake_cpg.hldu.decision import SPEED_FILTER_S, Hldu, HlduConfig, steer, stop_speed
from drake_cpg.hldu.paths import MIN_TURN_RADIUS_M, PathSpec

LIMIT = 1.0 / MIN_TURN_RADIUS_M  # the tightest curvature the HLDU commands, 1/m
STATE_SIZE = 13  # [qw qx qy qz x y z, velocities]: the HLDU reads the pose only


def _pose(x: float, y: float, yaw: float = 0.0) -> np.ndarray:
    state = np.zeros(STATE_SIZE)
    state[:4] = [np.cos(yaw / 2), 0.0, 0.0, np.sin(yaw / 2)]
    state[4:6] = x, y
    return state


def _update(hldu: Hldu, context, steps: int = 1) -> None:
    for _ in range(steps):
        context.SetDiscreteState(hldu.EvalUniquePeriodicDiscreteUpdate(context))


def _ground_truth(config: HlduConfig, pose: np.ndarray, path: PathSpec | None = None):
    hldu = Hldu(path or PathSpec(), config, STATE_SIZE)
    context = hldu.CreateDefaultContext()
    hldu.nao_state_input.FixValue(context, pose)
    return hldu, context


def test_the_steering_law_and_its_clip():
    c = HlduConfig()
    # κ_ahead − k_y e_y − k_ψ e_ψ within the clip: 0.5 − 4·0.05 − 3·(−0.1) = 0.6
    assert steer(0.5, 0.05, -0.1, c) == pytest.approx(0.6)
    # Far off the path the command is the tightest turn back, never tighter.
    assert steer(0.0, 1.0, 0.0, c) == -LIMIT  # 1 m left of the path: turn right
    assert steer(0.0, -1.0, 0.0, c) == LIMIT
    assert steer(2.0, 0.0, -1.0, c) == LIMIT  # the path's own curvature plus a heading error
    assert steer(-2.0, 0.0, 1.0, c) == -LIMIT


def test_the_system_commands_the_clipped_turn_back_to_the_path():
    hldu, context = _ground_truth(HlduConfig(), _pose(0.5, 0.1))
    _update(hldu, context)
    kappa, speed = hldu.command_output.Eval(context)
    assert kappa == pytest.approx(-4.0 * 0.1) and speed == PathSpec().speed
    assert hldu.path_errors_output.Eval(context) == pytest.approx([0.1, 0.0, 0.0])
    hldu.nao_state_input.FixValue(context, _pose(1.0, 2.0))  # 2 m left of the path
    _update(hldu, context)
    assert hldu.command_output.Eval(context)[0] == -LIMIT


def _vision(config: HlduConfig):
    hldu = Hldu(PathSpec(kind="arc", radius=1.0), config)
    return hldu, hldu.CreateDefaultContext()


@pytest.mark.parametrize("lateral, last_kappa, side", [
    (0.1, 0.0, -1.0),  # last seen with the robot left of the path: it lies right, turn right
    (-0.1, 0.0, 1.0),  # right of it: turn left
    (0.0, -0.3, -1.0),  # on it: keep turning the way the last command turned
    (0.0, 0.0, 1.0),  # on it and straight: left
])
def test_lost_it_searches_towards_where_the_path_was_last_seen(lateral, last_kappa, side):
    config = HlduConfig(mode="vision", lateral_gain=0.0, heading_gain=0.0)
    hldu, context = _vision(config)
    hldu.path_estimate_input.FixValue(context, [lateral, 0.02, last_kappa])  # κ_cmd = κ_ahead
    hldu.path_lost_input.FixValue(context, [0.0])
    _update(hldu, context)
    assert hldu.command_output.Eval(context)[0] == pytest.approx(last_kappa)
    # The vision loses the path; what it estimates then means nothing (NaN).
    hldu.path_estimate_input.FixValue(context, [np.nan, np.nan, np.nan])
    hldu.path_lost_input.FixValue(context, [1.0])
    _update(hldu, context, steps=3)
    assert hldu.command_output.Eval(context)[0] == side * config.search_curvature
    # It reports the errors it last saw, and that it is searching.
    assert hldu.path_errors_output.Eval(context) == pytest.approx([lateral, 0.02, 1.0])
    # Found again: it steers by the estimate at once.
    hldu.path_estimate_input.FixValue(context, [0.0, 0.0, 0.4])
    hldu.path_lost_input.FixValue(context, [0.0])
    _update(hldu, context)
    assert hldu.command_output.Eval(context)[0] == pytest.approx(0.4)
    assert hldu.path_errors_output.Eval(context)[2] == 0.0


def _perceived(config: HlduConfig, steps: int) -> np.ndarray:
    """The lateral and heading errors the HLDU perceives at a fixed pose, update by update."""
    hldu, context = _ground_truth(config, _pose(0.5, 0.1, 0.05))
    out = []
    for _ in range(steps):
        _update(hldu, context)
        out.append(hldu.path_errors_output.Eval(context)[:2].copy())
    return np.array(out)


def test_perception_noise_is_seeded_and_of_its_standard_deviation():
    noisy = HlduConfig(lateral_noise_m=0.02, heading_noise_rad=0.05, seed=3)
    truth = _perceived(HlduConfig(), 1)[0]
    assert truth == pytest.approx([0.1, 0.05])
    a, b = _perceived(noisy, 400), _perceived(noisy, 400)
    np.testing.assert_array_equal(a, b)  # the same seed: the same draws
    other = HlduConfig(lateral_noise_m=0.02, heading_noise_rad=0.05, seed=4)
    assert not np.allclose(_perceived(other, 400), a)
    error = a - truth
    assert np.abs(error.mean(axis=0)).max() < 3 * 0.05 / np.sqrt(400)  # unbiased
    assert error.std(axis=0) == pytest.approx([0.02, 0.05], rel=0.15)
    assert abs(np.corrcoef(error[:-1, 0], error[1:, 0])[0, 1]) < 0.25  # fresh each update (5σ)
    assert abs(np.corrcoef(error[:, 0], error[:, 1])[0, 1]) < 0.25  # and apart for each error


def test_perception_noise_depends_on_the_seed_and_the_step_only():
    # A run reset to a step draws what the first run drew at that step: the noise does not
    # depend on what the HLDU perceived before (a rollout reset gives the same walk).
    config = HlduConfig(lateral_noise_m=0.02, seed=7)
    first = _perceived(config, 10)
    hldu, context = _ground_truth(config, _pose(0.5, 0.1, 0.05))
    state = context.get_discrete_state_vector().CopyToVector()
    state[5] = 6  # the step counter
    context.SetDiscreteState(state)
    _update(hldu, context)
    assert hldu.path_errors_output.Eval(context)[0] == first[6, 0]


def test_waypoint_speeds_are_commanded_where_the_robot_is():
    # A speed read by waypoint index instead of arc length, or the path's constant speed
    # instead of its waypoints', changes these. Along the x axis arc length is x.
    # (No run-on allowance and no pacing: the test walks 10 m/s, and the stop and the pace
    # are other tests'.)
    path = PathSpec(kind="spline", waypoints=[[0, 0, 0.1], [1, 0, 0.3], [3, 0, 0.2]])
    hldu, context = _ground_truth(HlduConfig(stop_coast_s=0.0, speed_rate=10.0),
                                  _pose(0.0, 0.0), path)
    assert hldu.command_output.Eval(context)[1] == pytest.approx(0.1)
    speeds = {}
    for x in np.arange(0.1, 3.55, 0.1):  # walked along: the HLDU tracks its progress
        hldu.nao_state_input.FixValue(context, _pose(x, 0.0))
        _update(hldu, context)
        speeds[round(x, 1)] = hldu.command_output.Eval(context)[1]
    assert [speeds[x] for x in (0.5, 2.0)] == pytest.approx([0.2, 0.25], abs=1e-3)
    assert speeds[3.5] == 0.0  # past the end: stopped
    # The vision mode does not know how far along it is: refused, not the first speed kept.
    with pytest.raises(InputError, match="waypoint speeds need the ground-truth HLDU"):
        Hldu(path, HlduConfig(mode="vision"))


def test_the_stop_profile_falls_monotonically_to_zero_at_the_end():
    # A profile with a wrong sign, a square root of a negative distance (NaN past the end) or
    # without the path's own cap would show.
    remaining = np.linspace(2.0, -0.5, 501)
    v = stop_speed(0.2, remaining, 0.1)
    assert np.all(np.isfinite(v)) and np.all(np.diff(v) <= 0)
    assert v[0] == 0.2 and np.all(v[remaining <= 0] == 0.0)
    assert v[remaining > 1e-3].min() > 0
    # Its kinematics: at d = v²/(2a) it reaches the path's speed.
    assert stop_speed(0.3, 0.3**2 / (2 * 0.1), 0.1) == pytest.approx(0.3)


def _walk_straight(config: HlduConfig, path: PathSpec, speed: float, seconds: float):
    """The ground-truth HLDU as the robot walks the x axis at `speed` m/s: (t, x, v_cmd)."""
    hldu, context = _ground_truth(config, _pose(0.0, 0.0), path)
    rows = []
    for k in range(round(seconds / config.period_s)):
        t = k * config.period_s
        context.SetTime(t)
        x = min(speed * t, 2.0)  # and stops at x = 2 m
        hldu.nao_state_input.FixValue(context, _pose(x, 0.0))
        _update(hldu, context)
        rows.append((t, x, hldu.command_output.Eval(context)[1]))
    return np.array(rows)


def test_the_command_falls_to_zero_a_run_on_before_the_end_and_stays_there():
    # A robot walking at 0.2 m/s towards the end of a 2 m line: the command falls to 0 where
    # the end is v̂ · stop_coast_s ahead (v̂ = 0.2 once the filter has settled), not at the
    # end (an overshoot by the run-on), and stays 0 though the robot is then short of it.
    config = HlduConfig(stop_coast_s=0.5)
    t, x, v = _walk_straight(config, PathSpec(length=2.0, speed=0.2), 0.2, 14.0).T
    first = int(np.argmax(v == 0.0))
    assert first > 0 and np.all(v[first:] == 0.0)
    assert x[first] == pytest.approx(2.0 - 0.2 * 0.5, abs=0.01)
    assert np.all(np.diff(v[:first]) <= 1e-12)  # it decelerated into the stop
    assert v[round(2 * SPEED_FILTER_S / config.period_s)] == pytest.approx(0.2)
    # An endless line: the path's speed all along, whatever the robot's progress.
    _, _, endless = _walk_straight(config, PathSpec(speed=0.2), 0.2, 14.0).T
    assert np.all(endless == 0.2)


def test_a_change_of_the_path_speed_is_paced_and_the_stop_is_not():
    # A spline whose speed jumps 0.1 → 0.25 m/s within 0.1 m, walked at 0.2 m/s. Unpaced, the
    # command would rise in 0.5 s; paced at 0.1 m/s², in 1.5 s, and no faster per update. The
    # stop must keep its own law: paced too, the command would reach the end later (measured:
    # a stop 3 cm off instead of 2).
    config = HlduConfig(speed_rate=0.1)
    path = PathSpec(kind="spline", waypoints=[[0, 0, 0.1], [0.5, 0, 0.1], [0.6, 0, 0.25],
                                              [2, 0, 0.25]])
    t, x, v = _walk_straight(config, path, 0.2, 14.0).T
    first = int(np.argmax(v == 0.0))
    rises = np.diff(v[:first])
    assert rises.max() == pytest.approx(0.1 * config.period_s)
    leaves, full = t[np.argmax(v > 0.1 + 1e-9)], t[np.argmax(v >= 0.25 - 1e-9)]
    assert x[np.argmax(v > 0.1 + 1e-9)] == pytest.approx(0.5, abs=0.01)
    assert full - leaves == pytest.approx(1.5, abs=0.02)
    assert x[first] == pytest.approx(2.0 - 0.2 * config.stop_coast_s, abs=0.01)
    # Before its last update to 0 the stop law's sqrt(2 a d) falls faster than any pace.
    assert (-rises).max() > 5 * 0.1 * config.period_s


def test_the_command_falls_to_zero_at_the_stop_time_in_either_mode():
    config = HlduConfig(stop_at_s=1.0)
    t, _, v = _walk_straight(config, PathSpec(speed=0.2), 0.2, 2.0).T
    assert np.all(v[t < 1.0] == 0.2) and np.all(v[t >= 1.0] == 0.0)
    vision = Hldu(PathSpec(), HlduConfig(mode="vision", stop_at_s=0.5))
    context = vision.CreateDefaultContext()
    vision.path_estimate_input.FixValue(context, [0.0, 0.0, 0.0])
    vision.path_lost_input.FixValue(context, [0.0])
    context.SetTime(0.5)
    _update(vision, context)
    assert vision.command_output.Eval(context)[1] == 0.0
    # A stop at 0 s: standing from the start.
    assert Hldu(PathSpec(), HlduConfig(stop_at_s=0.0), STATE_SIZE).start_command(
        PathSpec())[1] == 0.0

"""The teacher gait's pattern generator: footsteps, ZMP preview, swing, IK, period, bad input."""

import dataclasses
import math

import numpy as np
import pytest

from drake_cpg.errors import InputError
from drake_cpg.gait import GaitParams, arc_params, desired_state_trajectory, make_teacher_gait
from drake_cpg.gait.footsteps import (
    LEFT,
    RIGHT,
    Timing,
    foot_trajectories,
    plan_footsteps,
    walking_line,
    zmp_point,
    zmp_reference,
)
from drake_cpg.gait.ik import NaoIk
from drake_cpg.gait.preview import preview_gains, track_zmp
from drake_cpg.gait.teacher import arm_swing, joint_limits
from drake_cpg.hldu.paths import fit_circle
from drake_cpg.io import load_yaml_typed
from drake_cpg.nao.joints import JOINTS, MOTORS, SOLES
from drake_cpg.nao.world import GRAVITY

SHORT = GaitParams(num_steps=8, settle_time=0.4, final_time=0.5)


@pytest.fixture(scope="module")
def gait():
    return make_teacher_gait(SHORT)


@pytest.fixture(scope="module")
def arc_gait():
    return make_teacher_gait(dataclasses.replace(SHORT, curvature=2.0))


# --- LIPM preview control --------------------------------------------------------------------

def test_preview_com_tracks_a_zmp_step_and_obeys_the_cart_table_relation():
    dt, zc = 0.01, 0.267
    t = np.arange(400) * dt
    ref = np.where(t < 1.0, 0.0, 0.05)[:, None]
    states, zmp = track_zmp(ref, dt, zc, horizon=1.6)
    c, cdd = states[:, 0, 0], states[:, 2, 0]
    # The model's ZMP is the cart-table one, and it matches the CoM's own second difference.
    np.testing.assert_allclose(zmp[:, 0], c - zc / GRAVITY * cdd, atol=1e-12)
    fd = np.diff(c, 2) / dt**2
    np.testing.assert_allclose(c[1:-1] - zc / GRAVITY * fd, zmp[1:-1, 0], atol=2e-3)
    # Tracking: the preview anticipates the step; the ZMP settles on the reference, the CoM too.
    assert np.abs(zmp[:, 0] - ref[:, 0]).mean() < 3e-3
    assert abs(zmp[-1, 0] - 0.05) < 1e-4 and abs(c[-1] - 0.05) < 1e-4
    assert c[95] > 1e-3  # the CoM starts moving before the reference does


def test_preview_gains_fade_within_the_horizon():
    g = preview_gains(0.01, 0.267, 1.6)
    assert len(g.preview) == 160
    assert g.integral > 0
    assert abs(g.preview[-1]) < 1e-3 * abs(g.preview).max()


# --- footsteps, ZMP reference, swing ----------------------------------------------------------

def test_straight_footsteps_alternate_right_first_at_the_step_width():
    steps = plan_footsteps(6, 0.05, 0.1, 0.0)
    assert list(steps.swing) == [RIGHT, LEFT, RIGHT, LEFT, RIGHT, LEFT]
    np.testing.assert_allclose(steps.start, [[0, 0.05, 0], [0, -0.05, 0]])
    np.testing.assert_allclose(steps.target[:, 0], [0.05, 0.10, 0.15, 0.20, 0.25, 0.25])
    np.testing.assert_allclose(steps.target[:, 1], 0.05 * np.array([-1, 1, -1, 1, -1, 1]))


@pytest.mark.parametrize("radius", [0.5, 1.0, -2.0])
def test_footsteps_on_an_arc_have_its_curvature(radius):
    L, w, n = 0.06, 0.1, 40
    steps = plan_footsteps(n, L, w, L / radius)
    line = walking_line(n, L, L / radius)
    centre, r = fit_circle(line[:, :2])
    np.testing.assert_allclose([*centre, r], [0, radius, abs(radius)], atol=1e-9)
    np.testing.assert_allclose(np.diff(line[:-1, 2]), L / radius)  # each step turns by L/R
    # Each foot lands on its own circle: the inner one w/2 closer to the centre.
    dist = np.linalg.norm(steps.target[:, :2] - centre, axis=1)
    inner = LEFT if radius > 0 else RIGHT
    want = np.where(steps.swing == inner, abs(radius) - w / 2, abs(radius) + w / 2)
    np.testing.assert_allclose(dist, want, atol=1e-9)


def test_zmp_reference_sits_on_the_stance_foot_in_single_support():
    steps = plan_footsteps(4, 0.05, 0.1, 0.0)
    timing = Timing(settle=0.5, period=0.25, double_support=0.0625, final=0.5)
    t = np.array([0.0, 0.5 + 0.1, 0.75 + 0.2, 1.5 + 0.5])
    ref = zmp_reference(steps, timing, t, 0.015, 0.015)
    np.testing.assert_allclose(ref[0], [0.015, 0.0])  # between the feet, 15 mm forward
    np.testing.assert_allclose(ref[1], [0.015, 0.05 - 0.015])  # step 1: on the left, inward
    np.testing.assert_allclose(ref[2], [0.05 + 0.015, -0.05 + 0.015])  # step 2: on the right
    np.testing.assert_allclose(ref[3], [0.15 + 0.015, 0.0])  # feet closed at x = 0.15
    np.testing.assert_allclose(zmp_point(steps.start, np.array([LEFT, RIGHT]), 0.0, 0.01),
                               [[0, 0.04], [0, -0.04]])


def test_swing_foot_lifts_smoothly_and_the_stance_foot_stays_put():
    steps = plan_footsteps(4, 0.05, 0.1, 0.0)
    timing = Timing(settle=0.5, period=0.25, double_support=0.0625, final=0.5)
    t = np.arange(0, 2.0, 0.001)
    feet, yaw = foot_trajectories(steps, timing, t, 0.02, landing=0.2)
    z = feet[..., 2]
    assert z.min() >= 0 and abs(z.max() - 0.02) < 1e-5
    step1 = (t >= 0.5) & (t < 0.75)
    assert np.all(z[step1, LEFT] == 0) and np.all(np.diff(feet[step1, LEFT, 0]) == 0)
    assert np.all(z[(t >= 0.5) & (t < 0.5625), RIGHT] == 0)  # double support: both down
    # Smooth: bounded acceleration (no jumps in position or rate), and the lift leads the
    # advance (no scuffing).
    assert np.abs(np.diff(feet, 2, axis=0)).max() / 0.001**2 < 40.0  # m/s²
    lifting = step1 & (feet[:, RIGHT, 0] > 1e-4) & (feet[:, RIGHT, 0] < 0.025)
    assert np.all(z[lifting, RIGHT] > 0.5 * feet[lifting, RIGHT, 0])
    # Landing: over the last 20 % of the single support the sole is over its footstep and
    # only comes down.
    landing = (t >= 0.75 - 0.2 * 0.1875) & (t < 0.75)
    np.testing.assert_allclose(feet[landing, RIGHT, :2], [[0.05, -0.05]] * landing.sum())
    assert np.all(np.diff(z[landing, RIGHT]) <= 0) and z[landing, RIGHT][0] > 0.005


def test_arms_swing_in_anti_phase_with_the_legs():
    feet = np.zeros((2, 2, 3))
    feet[0, 1, 0] = 0.06  # right foot ahead
    feet[1, 0, 0] = 0.06  # left foot ahead
    d = arm_swing(feet, np.zeros((2, 2)), 0.06, 0.2)
    np.testing.assert_allclose(d, [[-0.2, 0.2], [0.2, -0.2]])  # left arm forward (pitch −)


# --- the teacher gait -------------------------------------------------------------------------

def test_ik_meets_its_targets_within_limits_with_the_hip_yaw_pitch_coupled(gait, arc_gait):
    ik = NaoIk()
    plant, ctx = ik.plant, ik.context
    lo, hi = joint_limits(ik)
    for g in (gait, arc_gait):
        joints = g.positions[:, ik.q_index]
        assert np.all((joints >= lo) & (joints <= hi))
        np.testing.assert_array_equal(joints[:, JOINTS.index("LHipYawPitch")],
                                      joints[:, JOINTS.index("RHipYawPitch")])
        for i in range(0, len(g.times), 37):
            plant.SetPositions(ctx, g.positions[i])
            np.testing.assert_allclose(plant.CalcCenterOfMassPositionInWorld(ctx), g.com[i],
                                       atol=1e-6)
            for f, sole in enumerate(SOLES):
                X = plant.CalcRelativeTransform(ctx, plant.world_frame(),
                                                plant.GetFrameByName(sole))
                np.testing.assert_allclose(X.translation(), g.feet[i, f], atol=1e-6)
                yaw = np.arctan2(X.rotation().matrix()[1, 0], X.rotation().matrix()[0, 0])
                assert abs(yaw - g.feet_yaw[i, f]) < 1e-6
            z_torso = plant.EvalBodyPoseInWorld(ctx, plant.GetBodyByName("torso")).rotation()
            assert abs(z_torso.matrix()[2, 2] - 1) < 1e-9  # level
    # Turning uses the shared hip yaw-pitch; walking straight leaves it near 0.
    hyp = MOTORS.index("LHipYawPitch")
    assert np.abs(arc_gait.motor_angles[:, hyp]).max() > 5 * np.abs(gait.motor_angles[:, hyp]).max()


def test_gait_is_deterministic(gait):
    again = make_teacher_gait(SHORT)
    np.testing.assert_array_equal(again.motor_angles, gait.motor_angles)
    np.testing.assert_array_equal(again.positions, gait.positions)


def test_period_is_two_steps_and_periodic():
    gait = make_teacher_gait(dataclasses.replace(SHORT, num_steps=16))
    p = gait.period()
    assert p.duration == pytest.approx(2 * SHORT.step_period)
    assert p.t[0] == 0 and p.t[-1] == pytest.approx(p.duration)
    assert p.angles.shape == (len(p.t), len(MOTORS))
    assert np.abs(p.angles[0] - p.angles[-1]).max() < 1e-3
    assert np.abs(p.rates[0] - p.rates[-1]).max() < 0.05
    # The legs move a lot within it, and the arms swing.
    assert np.ptp(p.angles[:, MOTORS.index("LKneePitch")]) > 0.2
    assert np.ptp(p.angles[:, MOTORS.index("LShoulderPitch")]) > 0.2
    need = 9 + math.ceil(SHORT.preview_horizon / SHORT.step_period)
    with pytest.raises(InputError, match=f"num_steps >= {need}"):
        make_teacher_gait(SHORT).period()


def test_rates_are_the_derivative_and_the_trajectory_reproduces_the_samples(gait):
    # Each sample interval's mean rate is the angle change over it.
    r, dt = gait.motor_rates, np.diff(gait.times)[:, None]
    mean_rate = np.diff(gait.motor_angles, axis=0) / dt
    assert np.abs(mean_rate - (r[1:] + r[:-1]) / 2).max() < 0.1 * np.abs(r).max()
    for kind in ("cubic", "foh"):
        traj = desired_state_trajectory(gait, kind)
        assert traj.rows() == 2 * len(MOTORS)
        i = len(gait.times) // 3
        x = traj.value(gait.times[i]).ravel()
        np.testing.assert_allclose(x, np.concatenate([gait.motor_angles[i],
                                                      gait.motor_rates[i]]), atol=1e-9)
    cubic = desired_state_trajectory(gait)
    t = gait.times[100] + 0.004
    np.testing.assert_allclose(cubic.EvalDerivative(t, 1)[:25], cubic.value(t)[25:], atol=1e-9)
    with pytest.raises(InputError, match="cubic or foh"):
        desired_state_trajectory(gait, "linear")


def test_initial_positions_stand_on_the_ground(gait):
    q0 = gait.initial_positions
    np.testing.assert_allclose(q0[:4], [1, 0, 0, 0], atol=1e-9)
    assert np.all(gait.feet[0, :, 2] == 0)
    assert np.abs(gait.motor_rates[0]).max() < 1e-9


# --- bad input --------------------------------------------------------------------------------

@pytest.mark.parametrize("change, message", [
    (dict(step_length=0.3), "step 1 .*_sole target.*step_length"),
    (dict(step_length=0.1), "step 2 .*l_sole"),
    (dict(com_height=0.35), "settling.*com_height"),
    (dict(com_height=0.2), "settling.*LKneePitch .* upper limit"),
])
def test_unreachable_gait_is_refused_before_simulating(change, message):
    with pytest.raises(InputError, match=f"unreachable gait at {message}"):
        make_teacher_gait(dataclasses.replace(SHORT, **change))


@pytest.mark.parametrize("field, value", [
    ("step_period", -0.25), ("step_width", 0.0), ("com_height", float("nan")),
    ("double_support_ratio", 1.0), ("num_steps", 0), ("swing_height", -0.01),
])
def test_bad_parameters_name_the_field(field, value):
    with pytest.raises(InputError, match=field):
        dataclasses.replace(GaitParams(), **{field: value}).validate()


def test_params_load_from_yaml(tmp_path):
    f = tmp_path / "gait.yaml"
    f.write_text("step_length: 0.05\ncurvature: 1.0\nnum_steps: 12\n")
    p = load_yaml_typed(f, GaitParams)
    assert (p.step_length, p.curvature, p.num_steps) == (0.05, 1.0, 12)
    f.write_text("stride: 0.05\n")
    with pytest.raises(InputError, match="stride"):
        load_yaml_typed(f, GaitParams)
    assert arc_params(-0.5).curvature == -2.0
    with pytest.raises(InputError, match="radius"):
        arc_params(0.0)

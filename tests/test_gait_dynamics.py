"""The plan's whole-body dynamics (gait.dynamics): multibody ZMP, joint torques, servo offsets,
and the teacher's multibody ZMP correction (GaitParams.zmp_passes)."""

import dataclasses

import numpy as np
import pytest

from drake_cpg.errors import InputError
from drake_cpg.gait import GaitParams, make_teacher_gait
from drake_cpg.gait.dynamics import multibody_zmp, plan_dynamics, servo_offsets
from drake_cpg.gait.ik import NaoIk
from drake_cpg.nao.joints import MOTORS
from drake_cpg.nao.world import GRAVITY

QUICK = GaitParams(num_steps=8, settle_time=0.4, final_time=0.5, step_period=0.27,
                   step_length=0.08, com_height=0.255, swing_cruise=0.7,
                   double_support_ratio=0.05, landing_ratio=0.0)
ARMS = [j for j, m in enumerate(MOTORS) if "Shoulder" in m or "Elbow" in m or "Wrist" in m]


@pytest.fixture(scope="module")
def ik():
    return NaoIk()


@pytest.fixture(scope="module")
def quick():
    return make_teacher_gait(QUICK)


def _held(gait, i, n=5):
    """The gait's frame i held still for n samples: (t, positions, feet)."""
    return (np.arange(n) * 0.01, np.repeat(gait.positions[i:i + 1], n, axis=0),
            np.repeat(gait.feet[i:i + 1], n, axis=0))


def _gravity_torques(ik, q):
    """(25,) the joint torques (N·m, MOTORS order) that hold gravity off each joint."""
    p, ctx = ik.plant, ik.context
    p.SetPositions(ctx, q)
    p.SetVelocities(ctx, np.zeros(p.num_velocities()))
    return -p.CalcGravityGeneralizedForces(ctx)[ik.motor_velocities]


def test_a_still_pose_has_its_zmp_under_the_com_and_carries_its_weight(ik, quick):
    p, ctx = ik.plant, ik.context
    single = int(np.argmax(quick.feet[:, 1, 2] > 0.005))  # the right foot in the air
    for i in (0, single):
        t, q, feet = _held(quick, i)
        d = plan_dynamics(ik, t, q, feet)
        p.SetPositions(ctx, q[0])
        com = p.CalcCenterOfMassPositionInWorld(ctx, [ik.model])
        np.testing.assert_allclose(d.zmp, np.tile(com[:2], (len(t), 1)), atol=1e-9)
        np.testing.assert_allclose(multibody_zmp(ik, t, q), d.zmp, atol=1e-12)
        weight = p.CalcTotalMass(ctx, [ik.model]) * GRAVITY
        np.testing.assert_allclose(d.sole_force.sum(axis=1), weight, rtol=1e-9)
        np.testing.assert_allclose(d.rates, 0.0, atol=1e-12)
        np.testing.assert_allclose(d.commands, d.torques, atol=1e-12)  # no back-EMF at rest
        # The arms touch nothing: each joint holds exactly the gravity below it.
        np.testing.assert_allclose(d.torques[:, ARMS], np.tile(_gravity_torques(ik, q[0])[ARMS],
                                                               (len(t), 1)), atol=1e-9)
    # On one foot the lifted leg touches nothing either; its torques are gravity's alone.
    lifted = [j for j, m in enumerate(MOTORS) if m.startswith("R") and m[1:4] in ("Kne", "Ank")]
    np.testing.assert_allclose(d.torques[0, lifted], _gravity_torques(ik, q[0])[lifted],
                               atol=1e-9)
    assert np.isnan(d.sole_cop[0, 1]).all() and d.sole_force[0, 1] == 0.0


def test_the_swing_legs_momentum_moves_the_zmp_and_the_correction_brings_it_back(quick):
    steps = (quick.times > quick.step_times[2]) & (quick.times < quick.step_times[-2])
    ik = NaoIk()
    error = np.abs(multibody_zmp(ik, quick.times, quick.positions) - quick.zmp_reference)[steps]
    assert error[:, 0].max() > 0.05  # the quick swing pushes the real ZMP off the plan's
    corrected = make_teacher_gait(dataclasses.replace(QUICK, zmp_passes=1))
    error1 = np.abs(multibody_zmp(ik, corrected.times, corrected.positions)
                    - corrected.zmp_reference)[steps]
    assert error1[:, 0].max() < 0.6 * error[:, 0].max()
    assert np.sqrt((error1 ** 2).mean()) < 0.7 * np.sqrt((error ** 2).mean())
    assert not np.allclose(corrected.com, quick.com)  # by moving the planned CoM


def test_servo_offsets_hold_a_constant_torque_and_lead_a_ramp_by_its_slope_over_ki():
    dt, kp, kd, ki = 0.01, np.array([100.0, 30.0]), np.array([5.0, 1.0]), np.array([50.0, 10.0])
    t = np.arange(4000) * dt  # 40 s: the slow root, ≈ ki/kp, is 0.33 1/s for the second
    constant = np.tile([2.0, -0.5], (len(t), 1))
    delta, rate = servo_offsets(constant, dt, kp, kd, ki)
    np.testing.assert_allclose(delta, 0.0, atol=1e-12)
    np.testing.assert_allclose(rate, 0.0, atol=1e-12)
    slope = np.array([1.5, -0.4])  # N·m/s
    delta, rate = servo_offsets(t[:, None] * slope, dt, kp, kd, ki)
    # kd·δ̈ + kp·δ̇ + ki·δ = τ̇: a ramp's offset settles at slope / ki.
    np.testing.assert_allclose(delta[-1], slope / ki, rtol=1e-3)
    # and its rate at 0, but for the torque's rise within one sample, not yet integrated.
    assert np.all(np.abs(rate[-1]) <= np.abs(slope) * dt / kd)


def test_servo_compensation_leads_the_loaded_joints_only(quick):
    led = make_teacher_gait(dataclasses.replace(QUICK, servo_compensation=True))
    np.testing.assert_array_equal(led.positions, quick.positions)  # the plan is the same
    lead = np.abs(led.motor_angles - quick.motor_angles).max(axis=0)
    assert lead[MOTORS.index("LKneePitch")] > 0.005  # a stance knee gives way ≈ τ/kp
    # The head carries almost no load about its yaw (only the body's yaw accelerations).
    assert lead[MOTORS.index("HeadYaw")] < 0.01 * lead[MOTORS.index("LKneePitch")]


@pytest.mark.parametrize("value", [-1, 1.5, 6])
def test_zmp_passes_must_be_a_small_whole_number(value):
    with pytest.raises(InputError, match="zmp_passes"):
        GaitParams(zmp_passes=value).validate()

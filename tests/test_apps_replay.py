"""The teacher gait replayed through the LLJ on the simulated NAO."""

import numpy as np
import pytest

from drake_cpg.apps.replay import replay_teacher
from drake_cpg.errors import InputError
from drake_cpg.gait import GaitParams, arc_params, make_teacher_gait
from drake_cpg.nao.joints import MOTORS
from drake_cpg.sim.metrics import torso_pose


def test_short_replay_walks_forward_from_the_gaits_first_frame():
    gait = make_teacher_gait(GaitParams(num_steps=10, settle_time=0.4))
    r = replay_teacher(gait, duration=3.0)
    s = r.summary
    assert not s["fell"]
    # Open loop it walks most of its plan (the DC motors lag its fastest swings).
    assert s["distance_m"] > 0.25 and s["forward_speed_mps"] > 0.7 * s["planned_speed_mps"]
    assert abs(s["final_pose"][1]) < 0.05
    # The plant starts where the gait does: at rest on the first frame, tracking it.
    n = len(MOTORS)
    x0 = r.logs["estimated_state"][0]
    np.testing.assert_allclose(x0[:n], gait.motor_angles[0], atol=2e-3)
    np.testing.assert_allclose(r.logs["plant_state"][0, :7], gait.initial_positions[:7],
                               atol=2e-3)
    assert set(s) >= {"fell", "distance_m", "forward_speed_mps", "final_pose", "heading_rad",
                      "max_velocity_ratio", "realtime_factor", "generation_time_s"}


def test_torso_pose_reads_yaw_from_the_quaternion():
    a = 0.3
    state = np.array([[np.cos(a / 2), 0, 0, np.sin(a / 2), 1.0, 2.0, 0.3]])
    np.testing.assert_allclose(torso_pose(state), [[1.0, 2.0, a]])


def test_bad_duration_is_refused():
    gait = make_teacher_gait(GaitParams(num_steps=2, settle_time=0.1, final_time=0.1))
    with pytest.raises(InputError, match="duration"):
        replay_teacher(gait, duration=-1.0)


@pytest.mark.slow
def test_twenty_seconds_straight_without_falling():
    s = replay_teacher(GaitParams(), duration=20.0).summary
    assert not s["fell"]
    assert s["forward_speed_mps"] >= 0.15
    assert abs(s["lateral_drift_m"]) < 0.1 * s["distance_m"]


@pytest.mark.slow
def test_arc_of_one_metre_is_fitted_within_a_quarter():
    s = replay_teacher(arc_params(1.0, GaitParams(num_steps=60)), duration=15.0).summary
    assert not s["fell"]
    assert abs(s["fitted_radius_m"] - 1.0) < 0.25

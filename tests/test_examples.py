"""The examples a researcher copies, at tiny settings: each must run and show what it says."""

import sys
from pathlib import Path

import numpy as np
import pytest

from drake_cpg.nao.joints import MOTORS

ROOT = Path(__file__).resolve().parents[1]


def _example(name):
    sys.path.insert(0, str(ROOT / "examples"))
    try:
        return __import__(name)
    finally:
        sys.path.pop(0)


def test_own_oscillator_rocks_nao_at_its_frequency():
    logs = _example("own_oscillator").run(frequency_hz=1.5, amplitude_rad=0.06, duration=2.0)
    roll = logs["desired_state"][:, MOTORS.index("LHipRoll")]
    roll = roll - roll.mean()
    ups = logs.t[1:][(roll[:-1] < 0) & (roll[1:] >= 0)]
    assert np.diff(ups).mean() == pytest.approx(1 / 1.5, rel=0.03)
    y = logs["plant_state"][:, 5]
    assert y.max() - y.min() > 0.01  # the torso does sway sideways
    assert logs["plant_state"][:, 6].min() > 0.25  # and stays up


def test_vision_waypoints_walks_by_the_camera_and_records_it(tmp_path):
    frames = tmp_path / "frames"
    summary = _example("vision_waypoints").run(duration=1.0, frames=str(frames),
                                               plot=str(tmp_path / "v.png"))
    assert not summary["fell"] and summary["vision"]["frames"] == 10
    assert summary["vision"]["lost_frames"] == 0
    assert len(list(frames.glob("*.png"))) >= 9 and (tmp_path / "v.png").exists()


def test_linearize_finds_a_stable_joint_loop_and_cpg_cycle():
    example = _example("linearize")
    assert example.joint_loop_poles().real.max() < 0
    mult = np.abs(example.cpg_multipliers(joints=()))  # the rhythm alone: CI's short setting
    assert mult[0] == pytest.approx(1.0, abs=1e-3)  # the phase along the cycle
    assert mult[1:].max() < 0.5  # every other direction contracts within a period

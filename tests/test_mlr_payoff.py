import numpy as np
import pytest

from drake_cpg.errors import InputError
from drake_cpg.hldu.paths import PathSpec, sample
from drake_cpg.mlr.payoff import PayoffConfig, payoff

W = 52.0


def _trial(v=0.2, lateral=0.0, gyro_amp=0.0, n=501, T=5.0):
    t = np.linspace(0, T, n)
    xy = np.stack([v * t, np.full(n, lateral)], 1)
    gyro = np.zeros((n, 3))
    gyro[:, 0] = gyro_amp * np.sin(2 * np.pi * 2 * t)
    return t, xy, gyro, np.full(n, W)


def test_perfect_trial_scores_one():
    t, xy, gyro, f = _trial()
    p = payoff(t, xy, gyro, f, PathSpec(speed=0.2), W)
    assert p == pytest.approx({"smoothness": 1.0, "precision": 1.0, "speed": 1.0, "total": 1.0,
                               "fell": False})


def test_each_term_moves_on_its_own_and_stays_in_bounds():
    base = payoff(*_trial(), PathSpec(speed=0.2), W)
    wobbly = payoff(*_trial(gyro_amp=1.0), PathSpec(speed=0.2), W)
    off = payoff(*_trial(lateral=0.05), PathSpec(speed=0.2), W)
    slow = payoff(*_trial(v=0.1), PathSpec(speed=0.2), W)
    assert wobbly["smoothness"] < base["smoothness"] and wobbly["precision"] == 1.0
    assert off["precision"] == pytest.approx(np.exp(-1.0)) and off["speed"] == 1.0
    assert slow["speed"] == pytest.approx(0.5) and slow["precision"] == 1.0
    for p in (wobbly, off, slow):
        assert all(0.0 <= p[k] <= 1.0 for k in ("smoothness", "precision", "speed"))


@pytest.mark.parametrize("v, expected", [(0.2, 1.0), (0.1, 0.5), (0.3, 0.5), (0.25, 0.75),
                                         (0.4, 0.0), (0.5, 0.0), (-0.1, 0.0)])
def test_the_speed_term_rewards_the_commanded_speed_neither_slower_nor_faster(v, expected):
    # A clip of v / v_cmd at 1 scored a walk at 0.3 or 0.5 m/s as one at the commanded 0.2.
    assert payoff(*_trial(v=v), PathSpec(speed=0.2), W)["speed"] == pytest.approx(expected)


def test_stumbling_costs_smoothness():
    t, xy, gyro, f = _trial()
    f = f.copy()
    f[::25] = 0.0  # the feet leave the ground now and then: impacts
    stumbling = payoff(t, xy, gyro, f, PathSpec(speed=0.2), W)["smoothness"]
    config = PayoffConfig()
    rate = W / (t[1] - t[0]) / W  # one body weight lost and regained within a sample
    rho = np.sqrt(2 * rate**2 / 25)  # two such jumps every 25 samples
    assert stumbling == pytest.approx(np.exp(-rho / config.force_rate_ref), rel=0.05)
    assert stumbling < 0.7


def test_fall_is_penalised_and_scored_before_the_fall():
    t, xy, gyro, f = _trial()
    p = payoff(t, xy, gyro, f, PathSpec(speed=0.2), W, fell_at=2.0)
    assert p["fell"] and p["total"] == pytest.approx(1.0 - PayoffConfig().fall_penalty)


def test_arc_trial():
    path = PathSpec("arc", 1.0, speed=0.2)
    t = np.linspace(0, 5, 300)
    xy = sample(path, 0.2 * t)
    p = payoff(t, xy, np.zeros((300, 3)), np.full(300, W), path, W)
    assert p["precision"] == pytest.approx(1.0) and p["speed"] == pytest.approx(1.0, abs=1e-6)


def test_weights_must_sum_to_one():
    with pytest.raises(InputError, match="sum to 1"):
        PayoffConfig(w_speed=0.9).validate()

import numpy as np
import pytest

from drake_cpg.errors import InputError
from drake_cpg.hldu.paths import (
    PathSpec,
    fit_circle,
    heading_error,
    lateral_error,
    progress,
    sample,
)


@pytest.mark.parametrize("path", [PathSpec(), PathSpec("arc", 0.7, "left"),
                                  PathSpec("arc", 1.5, "right")])
def test_points_on_the_path_have_zero_error_and_their_arc_length(path):
    s = np.linspace(0, 3.0, 50)
    xy = sample(path, s)
    assert lateral_error(path, xy) == pytest.approx(np.zeros_like(s), abs=1e-12)
    assert progress(path, xy) == pytest.approx(s, abs=1e-9)
    yaw = path.curvature * s
    assert heading_error(path, xy, yaw) == pytest.approx(np.zeros_like(s), abs=1e-9)


def test_lateral_error_is_positive_to_the_left():
    assert lateral_error(PathSpec(), [[1.0, 0.2]])[0] == pytest.approx(0.2)
    left = PathSpec("arc", 1.0, "left")
    assert lateral_error(left, [[0.0, 0.1]])[0] == pytest.approx(0.1)  # inside: left
    right = PathSpec("arc", 1.0, "right")
    assert lateral_error(right, [[0.0, 0.1]])[0] == pytest.approx(0.1)  # outside: left


def test_progress_keeps_counting_over_laps():
    path = PathSpec("arc", 0.5)
    s = np.linspace(0, 3 * 2 * np.pi * 0.5, 400)
    assert progress(path, sample(path, s))[-1] == pytest.approx(s[-1], rel=1e-9)


def test_fit_circle():
    rng = np.random.default_rng(3)
    th = np.linspace(0, 1.5, 100)
    xy = np.stack([2 + 1.3 * np.cos(th), -1 + 1.3 * np.sin(th)], 1) + rng.normal(0, 1e-3, (100, 2))
    c, r = fit_circle(xy)
    assert r == pytest.approx(1.3, rel=0.01) and c == pytest.approx([2, -1], abs=0.02)
    assert fit_circle(np.stack([np.linspace(0, 1, 10), np.zeros(10)], 1))[1] > 1e6


@pytest.mark.parametrize("spec, msg", [(PathSpec("spiral"), "path must be"),
                                       (PathSpec("arc", 0.0), "radius"),
                                       (PathSpec("arc", float("nan")), "radius"),
                                       (PathSpec("arc", 1.0, "up"), "turn")])
def test_bad_paths(spec, msg):
    with pytest.raises(InputError, match=msg):
        spec.validate()


def test_bad_positions_shape():
    with pytest.raises(InputError, match=r"\(N, 2\)"):
        lateral_error(PathSpec(), np.zeros(3))

"""The MLR's hand-designed mapping from a path command to the policy vector."""

import numpy as np
import pytest

from drake_cpg.cpg.network import LcpgnnSet
from drake_cpg.cpg.persistence import load_network
from drake_cpg.errors import InputError
from drake_cpg.mlr.mapping import GaitFigures, default_turn, gait_weights

GAIT = GaitFigures(taught_curvature=0.9, speed_mps=0.17)


def test_turn_is_one_at_the_taught_curvature_and_mirrors_for_right_turns():
    assert default_turn(0.9, GAIT) == pytest.approx(1.0)
    assert default_turn(-0.45, GAIT) == pytest.approx(-0.5)
    assert default_turn(0.0, GAIT) == 0.0


def test_gait_figures_come_from_the_network_metrics():
    packaged = GaitFigures.of(load_network())
    assert 0.5 < 1.0 / packaged.taught_curvature < 2.0 and packaged.speed_mps > 0.1
    # The CPG's own measured speed is preferred to the teacher's.
    net = LcpgnnSet(metrics={"taught_curvature": 1.1, "teacher_speed_mps": 0.18,
                             "cpg_speed_mps": 0.16})
    assert GaitFigures.of(net) == GaitFigures(1.1, 0.16)
    with pytest.raises(InputError, match="no taught_curvature"):
        GaitFigures.of(LcpgnnSet(metrics={"teacher_speed_mps": 0.18}))
    assert GaitFigures.of(LcpgnnSet(metrics={"taught_curvature": 1.1,
                                             "teacher_speed_mps": 0.18})).speed_mps == 0.18


@pytest.mark.parametrize("metrics", [{}, {"cpg_speed_mps": 0.0}, {"teacher_speed_mps": -0.1},
                                     {"cpg_speed_mps": float("nan"), "teacher_speed_mps": 0.2}])
def test_a_network_without_a_walking_speed_is_refused(metrics):
    # It returned speed 0 silently: the MLR then commands no yaw rate on any curve.
    with pytest.raises(InputError, match="no walking speed"):
        GaitFigures.of(LcpgnnSet(metrics={"taught_curvature": 1.1, **metrics}))


def test_the_walk_refuses_such_a_network_in_one_line(tmp_path, capsys):
    from drake_cpg.cli import main
    from drake_cpg.cpg.persistence import save

    net = load_network()
    del net.metrics["cpg_speed_mps"]
    net.metrics.pop("teacher_speed_mps", None)
    save(net, tmp_path / "net.yaml")
    assert main(["walk", "--cpg", str(tmp_path / "net.yaml"), "--duration", "0.1"]) == 2
    err = capsys.readouterr().err.strip()
    assert len(err.splitlines()) == 1 and "no walking speed" in err, err


def test_gait_weights_are_tents_between_the_gaits_speeds():
    # An off-by-one crossfade, or a fade read from the wrong end, moves a weight off these.
    speeds = np.array([0.1, 0.15, 0.3])
    fades = [[0.1, 0.15], [0.15, 0.3]]
    for sigma, expected in ((0.05, [1, 0, 0]), (0.1, [1, 0, 0]), (0.125, [0.5, 0.5, 0]),
                            (0.15, [0, 1, 0]), (0.2, [0, 2 / 3, 1 / 3]), (0.3, [0, 0, 1]),
                            (0.4, [0, 0, 1])):
        np.testing.assert_allclose(gait_weights(sigma, fades), expected, atol=1e-12)
    # Between the slowest and the fastest gait's speeds the blend walks the stimulation.
    for sigma in np.linspace(0.1, 0.3, 9):
        assert gait_weights(sigma, fades) @ speeds == pytest.approx(sigma)


def test_a_switch_is_a_crossfade_of_no_width():
    np.testing.assert_array_equal(gait_weights(0.1199, [[0.12, 0.12]]), [1.0, 0.0])
    np.testing.assert_array_equal(gait_weights(0.12, [[0.12, 0.12]]), [0.0, 1.0])


def test_blended_figures_are_exact_for_one_gait():
    other = GaitFigures(taught_curvature=1.0, speed_mps=0.3)
    assert GaitFigures.blend([GAIT, other], [1.0, 0.0]) == GAIT
    assert GaitFigures.blend([GAIT, other], [0.5, 0.5]) == GaitFigures(0.95, 0.235)

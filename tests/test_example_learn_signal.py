"""examples/learn_signal.py, run on its short synthetic recording."""

import importlib.util
from pathlib import Path

import pytest

EXAMPLE = Path(__file__).resolve().parents[1] / "examples" / "learn_signal.py"


def load_example():
    spec = importlib.util.spec_from_file_location("learn_signal", EXAMPLE)
    module = importlib.util.module_from_spec(spec)
    spec.loader.exec_module(module)
    return module


def test_learn_regenerate_and_speed_up(tmp_path):
    figures = load_example().run(out_dir=tmp_path)
    assert figures["frequency_hz"] == pytest.approx(1.3, rel=1e-3)
    assert figures["relative_rms_error"] < 0.01
    # omega_0 x 1.5 online: same waveform, time-compressed, and no jump at the switch.
    assert figures["speedup_waveform_error"] < 0.02
    assert figures["switch_step_ratio"] < 1.6  # a step at most the speed-up's own growth
    for name in ("recorded.csv", "net.yaml", "learn_signal.png"):
        assert (tmp_path / name).is_file()

"""The layering rule (tools/check_layers.py): the package keeps it, and the checker sees each
kind of break when one is planted."""

import importlib.util
from pathlib import Path

ROOT = Path(__file__).resolve().parents[1]
_spec = importlib.util.spec_from_file_location("check_layers", ROOT / "tools" / "check_layers.py")
check_layers = importlib.util.module_from_spec(_spec)
_spec.loader.exec_module(check_layers)


def test_the_package_keeps_the_layering_rule():
    bad, parts = check_layers.violations(ROOT)
    assert bad == [] and parts >= 12


def _tree(tmp_path, files: dict[str, str]) -> Path:
    for name, text in files.items():
        path = tmp_path / "drake_cpg" / name
        path.parent.mkdir(parents=True, exist_ok=True)
        path.write_text(text)
    return tmp_path


def test_each_kind_of_break_is_reported(tmp_path, capsys):
    root = _tree(tmp_path, {
        "nao/world.py": "from drake_cpg.cpg import layer\n",  # the bottom layer reaches up
        "sim/runtime.py": "import drake_cpg.nao.world\n",  # the runtime knows a layer
        "cpg/layer.py": "from drake_cpg.apps.walk import WalkScenario\n",  # a layer, a scenario
        "mlr/system.py": "from drake_cpg.hldu import paths\n",
        "hldu/paths.py": "from drake_cpg.mlr.system import MlrPolicy\n",  # a circle
        "bench/walk.py": "from drake_cpg.cli import main\n",  # the benchmarks know the CLI
        "plugins/x.py": "from drake_cpg.io import atomic_write\n",  # a part with no rank
        "apps/walk.py": "from drake_cpg.cpg.layer import CpgLayer\nfrom .walk_metrics import x\n",
    })
    bad, _ = check_layers.violations(root)
    text = "\n".join(bad)
    for expected in ("nao/world.py: imports drake_cpg.cpg", "sim/runtime.py: imports "
                     "drake_cpg.nao.world", "cpg/layer.py: imports drake_cpg.apps.walk",
                     "bench/walk.py: imports drake_cpg.cli", "circle: hldu -> mlr -> hldu",
                     "drake_cpg.plugins has no rank"):
        assert expected in text, text
    assert "apps/walk.py" not in text  # downward and relative imports are allowed
    assert check_layers.main(root) == 1
    assert "upward import" in capsys.readouterr().out

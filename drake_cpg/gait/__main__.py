"""Replays the teacher gait and prints its summary as one JSON line.

    python -m drake_cpg.gait [--duration S] [--time-step DT] [--set NAME=VALUE ...]

`--set` overrides GaitParams fields (e.g. `--set curvature=1.0 --set num_steps=40`).
"""

import argparse
import json
import sys

from drake_cpg.errors import InputError
from drake_cpg.gait.params import GaitParams
from drake_cpg.gait.replay import replay_teacher
from drake_cpg.io import load_yaml_typed
from drake_cpg.nao.world import WorldConfig


def main(argv: list[str] | None = None) -> int:
    parser = argparse.ArgumentParser(prog="python -m drake_cpg.gait", description=__doc__)
    parser.add_argument("--duration", type=float, default=None,
                        help="simulated s (default: the whole gait)")
    parser.add_argument("--time-step", type=float, default=1e-3, help="plant time step, s")
    parser.add_argument("--set", action="append", default=[], metavar="NAME=VALUE",
                        help="override a GaitParams field")
    args = parser.parse_args(argv)
    try:
        pairs = [s.split("=", 1) for s in args.set]
        if any(len(p) != 2 for p in pairs):
            raise InputError("--set takes NAME=VALUE")
        params = load_yaml_typed(None, GaitParams,
                                 data="\n".join(f"{k}: {v}" for k, v in pairs) or "{}")
        world = WorldConfig()
        world.plant.time_step = args.time_step
        result = replay_teacher(params, world=world, duration=args.duration)
    except InputError as e:
        print(f"error: {e}", file=sys.stderr)
        return 2
    print(json.dumps(result.summary))
    return 1 if result.summary["fell"] else 0


if __name__ == "__main__":
    sys.exit(main())

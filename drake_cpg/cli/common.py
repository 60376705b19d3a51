"""Argument helpers shared by the subcommands."""

from __future__ import annotations

import json
import math
from pathlib import Path

from drake_cpg.errors import InputError


def add_world_args(p) -> None:
    p.add_argument("--duration", type=float, metavar="S", help="simulated time, s")
    p.add_argument("--time-step", type=float, metavar="DT", help="plant time step, s")
    p.add_argument("--slope-deg", type=float, metavar="A", help="ground slope, deg (±45)")
    p.add_argument("--friction", type=float, metavar="MU", help="sole–ground friction")
    p.add_argument("--push-ns", type=float, metavar="P",
                   help="push the torso forward by P N·s (constant force over 0.1 s)")
    p.add_argument("--push-at", type=float, metavar="T", help="push start time, s (default 1)")
    p.add_argument("--config", metavar="FILE.yaml", help="scenario YAML (flags override it)")


def add_output_args(p) -> None:
    p.add_argument("--meshcat", action="store_true", help="serve Meshcat live (prints the URL)")
    p.add_argument("--record", metavar="OUT.html", help="write a self-contained Meshcat replay")
    p.add_argument("--plot", metavar="OUT.png", help="write a PNG of the run's traces")
    p.add_argument("--json", action="store_true",
                   help="print the summary as one JSON object on the last line")


def apply_world_args(args, scenario) -> None:
    """Copies the world flags that were given onto `scenario` (which has world, push and
    simulation_duration)."""
    if args.duration is not None:
        scenario.simulation_duration = args.duration
    if args.time_step is not None:
        scenario.world.plant.time_step = args.time_step
    if args.slope_deg is not None:
        scenario.world.slope_deg = args.slope_deg
    if args.friction is not None:
        scenario.world.friction = args.friction
    if args.push_ns is not None:
        scenario.push.impulse_Ns = args.push_ns
    if args.push_at is not None:
        scenario.push.start_s = args.push_at


def check_output_path(path: str | None, suffix: str, flag: str) -> None:
    if path is None:
        return
    p = Path(path)
    if p.suffix.lower() != suffix:
        raise InputError(f"{flag} expects a {suffix} file, got {path!r}")
    if p.is_dir():
        raise InputError(f"{flag} {path!r} is a directory")


def print_summary(summary: dict, as_json: bool) -> None:
    if as_json:
        print(json.dumps(_jsonable(summary)))
        return
    for k, v in summary.items():
        print(f"{k:>30}: {v:.4g}" if isinstance(v, float) else f"{k:>30}: {v}")


def _jsonable(v):
    if isinstance(v, dict):
        return {k: _jsonable(x) for k, x in v.items()}
    if isinstance(v, (list, tuple)):
        return [_jsonable(x) for x in v]
    if isinstance(v, float) and not math.isfinite(v):
        return None
    return v

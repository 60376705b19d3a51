"""`make bench`: each layer contributes sections of measured rows; this module runs them and
writes docs/benchmarks.md with the machine and the date.

A section provider is a function `(quick: bool) -> list[Section]`, named in PROVIDERS as
"module:function". `quick` shortens every run (for tests of the bench machinery itself).
"""

from __future__ import annotations

import datetime as _dt
import importlib
import os
import platform
from dataclasses import dataclass, field

PROVIDERS = (
    "drake_cpg.nao.benchmarks:sections",
    "drake_cpg.cpg.benchmarks:sections",
    "drake_cpg.walk_benchmarks:sections",
)


@dataclass
class Section:
    """One table of docs/benchmarks.md."""

    title: str
    columns: list[str]
    rows: list[list[str]]
    # Scalar figures for `bench --json`, keyed by a stable snake_case name.
    figures: dict[str, float] = field(default_factory=dict)
    notes: str = ""

    def markdown(self) -> str:
        head = "| " + " | ".join(self.columns) + " |"
        rule = "|" + "|".join("---" for _ in self.columns) + "|"
        body = ["| " + " | ".join(str(c) for c in r) + " |" for r in self.rows]
        text = "\n".join([f"## {self.title}", "", head, rule, *body])
        return text + (f"\n\n{self.notes}" if self.notes else "")


def machine_line() -> str:
    from importlib.metadata import version

    cpu = platform.processor() or platform.machine()
    try:
        with open("/proc/cpuinfo") as f:
            names = [ln.split(":", 1)[1].strip() for ln in f if ln.startswith("model name")]
        cpu = names[0] if names else cpu
    except OSError:
        pass
    return (f"{cpu}, {os.cpu_count()} cores, Python {platform.python_version()}, "
            f"drake {version('drake')}, {platform.system()}")


def run_all(quick: bool = False, only: list[str] | None = None) -> list[Section]:
    sections: list[Section] = []
    for spec in PROVIDERS:
        module, func = spec.split(":")
        if only and not any(o in module for o in only):
            continue
        try:
            provider = getattr(importlib.import_module(module), func)
        except ModuleNotFoundError:
            continue  # a layer not built yet contributes nothing
        sections.extend(provider(quick))
    return sections


def render(sections: list[Section], command: str) -> str:
    today = _dt.date.today().isoformat()
    parts = [
        "# Benchmarks",
        "",
        f"Measured {today} on {machine_line()}.",
        f"Printed by `{command}`; every figure below comes from that one run.",
    ]
    parts += ["", *[s.markdown() + "\n" for s in sections]]
    return "\n".join(parts)

"""What the MLR knows of the taught gaits, its hand-designed turn (docs/walking.md), and how
its stimulation level weighs the basic gaits (docs/mlr.md, "Speed"):

    turn = κ / κ_taught

κ (1/m, + left) is the path's curvature, κ_taught the curvature the taught arc really walked.
The MLR knows the CPG only through these figures of each taught gait (`GaitFigures.of(set)`
reads them from its metrics); drake_cpg.mlr.system builds the MLR on them.

The gaits are ordered slow to fast, and a crossfade [a, b] (m/s) lies between each gait and
the next. At stimulation σ the next gait's weight is clip((σ − a)/(b − a), 0, 1) across its
crossfade, and a gait alone between them: a crossfade with a = b is a switch. Crossfades from
one gait's speed to the next one's (the default) blend so that Σ u_g v_g = σ.
"""

import math
from collections.abc import Sequence
from dataclasses import dataclass

import numpy as np

from drake_cpg.errors import InputError


@dataclass(frozen=True)
class GaitFigures:
    """What the MLR's mapping needs to know of the taught gait."""

    taught_curvature: float  # 1/m, curvature walked with turn = 1
    speed_mps: float  # straight speed at the default policy, m/s

    @staticmethod
    def of(network_set) -> "GaitFigures":
        """From a learned set's metrics: `taught_curvature` and the CPG's own measured speed
        (`cpg_speed_mps`; the teacher's before the CPG was measured). A set without either
        is refused: the MLR's yaw-rate command is curvature × speed."""
        m = network_set.metrics
        taught = m.get("taught_curvature", 0.0)
        if not taught or not math.isfinite(taught):
            raise InputError("the CPG network has no taught_curvature: re-teach it to walk arcs")
        speed = m.get("cpg_speed_mps", m.get("teacher_speed_mps"))
        if speed is None or not math.isfinite(speed) or speed <= 0:
            raise InputError(f"the CPG network has no walking speed (metrics cpg_speed_mps or "
                             f"teacher_speed_mps > 0, got {speed!r}): re-teach it "
                             f"(drake-cpg teach)")
        return GaitFigures(float(taught), float(speed))

    @staticmethod
    def blend(figures: Sequence["GaitFigures"], weights) -> "GaitFigures":
        """The figures of gaits blended with `weights` (one per gait, summing to 1). One gait
        at weight 1 gives its own figures exactly."""
        w = np.asarray(weights, dtype=float)
        if len(figures) == 1:
            return figures[0]
        return GaitFigures(float(w @ [f.taught_curvature for f in figures]),
                           float(w @ [f.speed_mps for f in figures]))


def default_turn(curvature: float, gait: GaitFigures) -> float:
    """The policy's turn for a path of `curvature` (1/m, + left): 1 at the taught curvature."""
    return curvature / gait.taught_curvature


def gait_weights(stimulation: float, crossfades: Sequence[Sequence[float]]) -> np.ndarray:
    """The weights (len(crossfades) + 1, slow to fast) of the basic gaits at `stimulation`
    (m/s): the module docstring's crossfades."""
    u = np.zeros(len(crossfades) + 1)
    for g, (a, b) in enumerate(crossfades):
        if stimulation < b:
            lam = (stimulation - a) / (b - a) if stimulation > a else 0.0
            u[g], u[g + 1] = 1.0 - lam, lam
            return u
    u[-1] = 1.0
    return u

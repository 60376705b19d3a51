"""What the MLR knows of the taught gait, and its hand-designed turn (docs/walking.md):

    turn = κ / κ_taught

κ (1/m, + left) is the path's curvature, κ_taught the curvature the taught arc really walked.
The MLR knows the CPG only through these figures of the taught gait (`GaitFigures.of(set)`
reads them from its metrics); drake_cpg.mlr.system builds the MLR on them.
"""

import math
from dataclasses import dataclass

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


def default_turn(curvature: float, gait: GaitFigures) -> float:
    """The policy's turn for a path of `curvature` (1/m, + left): 1 at the taught curvature."""
    return curvature / gait.taught_curvature

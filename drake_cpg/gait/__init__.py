"""The teacher gait: a LIPM / ZMP-preview walking pattern with whole-body IK for the NAO, and its
replay through the LLJ (docs/gait.md)."""

from drake_cpg.gait.params import GaitParams, arc_params
from drake_cpg.gait.replay import MakeTeacherDiagram, ReplayResult, replay_teacher, walk_summary
from drake_cpg.gait.teacher import (
    GaitPeriod,
    TeacherGait,
    desired_state_trajectory,
    make_teacher_gait,
)

__all__ = ["GaitParams", "arc_params", "GaitPeriod", "TeacherGait", "make_teacher_gait",
           "desired_state_trajectory", "replay_teacher", "ReplayResult", "MakeTeacherDiagram",
           "walk_summary"]

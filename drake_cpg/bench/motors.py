"""Benchmark rows of NAO's motors against their datasheet (docs/nao-model.md, "Motors"): each
joint held at full command through the LLJ, fixed base, no gravity, against loads of 0, ¼, ½
and ¾ of its stall torque."""

from __future__ import annotations

import numpy as np

from drake_cpg.bench import Section
from drake_cpg.llj.builders import motor_test
from drake_cpg.nao.motors import motor_table

# One joint per motor and reduction, and the one motor that drives both HipYawPitch joints.
JOINTS = ("LKneePitch", "LHipRoll", "LShoulderPitch", "LShoulderRoll", "LWristYaw",
          "LHipYawPitch")
LOADS = (0.25, 0.5, 0.75)


def sections(quick: bool) -> list[Section]:
    joints = JOINTS[:1] if quick else JOINTS
    rows, figures = [], {}
    for name in joints:
        m = motor_table()[name]
        _, free = motor_test(name, 0.0)
        speeds = [motor_test(name, f, duration=0.1)[1][-1] for f in LOADS]
        # The torque–speed line through the loaded runs, read at rest: the stall torque.
        stall = np.polyfit(speeds, np.array(LOADS) * m.stall_torque, 1)[1]
        rows.append([name, m.model, f"{m.no_load_speed:.3f}",
                     f"{free.max():.3f} ({free.max() / m.no_load_speed - 1:+.1%})",
                     f"{speeds[1] / m.no_load_speed:.3f}", f"{m.stall_torque:.3f}",
                     f"{stall:.3f} ({stall / m.stall_torque - 1:+.1%})"])
        figures[f"no_load_speed_ratio_{name}"] = free.max() / m.no_load_speed
        figures[f"stall_torque_ratio_{name}"] = stall / m.stall_torque
    return [Section(
        title="Motors against their datasheet",
        columns=["joint", "motor", "no-load speed (table), rad/s", "peak speed, no load",
                 "speed at ½ stall torque / no-load", "stall torque (table), N·m",
                 "stall torque from the torque–speed line"],
        rows=rows, figures=figures,
        notes="Each joint at full command through the LLJ (its desired angle far beyond its "
              "farther limit), fixed-base NAO, gravity off, against an opposing torque of a "
              "fraction of its stall torque (`drake_cpg.llj.builders.motor_test`). The arms "
              "reach half speed more slowly (J/b of 30–40 ms): that column is read after "
              "0.1 s.")]

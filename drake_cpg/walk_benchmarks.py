"""Benchmark rows of the walking controller: cost against the bare plant, the CPG against its
teacher, and the feedback pathways on vs off under pushes, slopes and low friction."""

import dataclasses
import time

import numpy as np
from pydrake.systems.analysis import Simulator
from pydrake.systems.primitives import TrajectorySource
from pydrake.trajectories import PiecewisePolynomial

from drake_cpg.benchmarks import Section
from drake_cpg.cpg.signals import make_signal, relative_rms_error
from drake_cpg.diagrams import MakeBarePlantDiagram
from drake_cpg.gait.teacher import make_teacher_gait
from drake_cpg.nao.joints import MOTORS
from drake_cpg.teach import TeachConfig
from drake_cpg.walk import WalkScenario, load_network, run_walk

PUSHES_NS = (0.5, 1.0, 1.5, 2.0, 2.5, 3.0)  # forward pushes tried while walking, N·s


def cost_section(duration: float) -> Section:
    scenario = WalkScenario(simulation_duration=duration)
    walk = run_walk(scenario)
    # The bare plant replays the same desired motor state from a TrajectorySource.
    logs = walk.logs
    source = TrajectorySource(PiecewisePolynomial.FirstOrderHold(logs.t, logs["desired_state"].T))
    bare = MakeBarePlantDiagram(scenario.world, scenario.llj, source)
    plant = bare.GetSubsystemByName("nao_plant")
    plant.SetDefaultPositions(logs["plant_state"][0][:plant.num_positions()])
    sim = Simulator(bare)
    sim.Initialize()
    start = time.perf_counter()
    sim.AdvanceTo(duration, interruptible=False)
    bare_rtf = duration / (time.perf_counter() - start)
    walk_rtf = walk.summary["realtime_factor"]
    return Section(
        title="Walking: the whole controller vs the bare plant",
        columns=["diagram", "realtime factor", "cost vs bare plant"],
        rows=[["bare plant replaying the CPG's targets (TrajectorySource, all C++)",
               f"{bare_rtf:.2f}×", "1.00"],
              ["CPG layer + LLJ + sensors + loggers", f"{walk_rtf:.2f}×",
               f"{bare_rtf / walk_rtf:.2f}"]],
        figures={"walk_realtime_factor": walk_rtf, "bare_plant_realtime_factor": bare_rtf},
        notes=f"{duration:g} s of straight walking at the default 1 ms step, measured in one run.",
    )


def teacher_section(duration: float) -> Section:
    net = load_network()
    period_s = net.metrics["gait_period_s"]
    walk = run_walk(WalkScenario(simulation_duration=duration, feedback_pathways=False), net=net)
    teacher = make_teacher_gait(TeachConfig().gait).period()
    # The CPG's free-running targets over its last periods against one teacher period.
    logs = walk.logs
    keep = logs.t >= logs.t[-1] - 4 * period_s
    t = logs.t[keep]
    grid = np.linspace(t[0], t[-1], 400 * 4)
    regenerated = np.array([np.interp(grid, t, logs["desired_state"][keep, j])
                            for j in range(len(MOTORS))])
    moving = [j for j in range(len(MOTORS)) if np.ptp(teacher.angles[:, j]) > 1e-4]
    reference = make_signal(np.concatenate([teacher.t[:-1], teacher.t[:-1] + period_s,
                                            [2 * period_s]]),
                            np.hstack([teacher.angles[:-1, moving].T,
                                       teacher.angles[:-1, moving].T,
                                       teacher.angles[-1:, moving].T]),
                            [MOTORS[j] for j in moving])
    errors = relative_rms_error(grid, regenerated[moving], reference, period_s)
    speed, teacher_speed = walk.summary["forward_speed_mps"], net.metrics["teacher_speed_mps"]
    worst = int(np.argmax(errors))
    return Section(
        title="The CPG walk against its teacher",
        columns=["figure", "teacher", "CPG (feedback off)", "difference"],
        rows=[["forward speed (m/s)", f"{teacher_speed:.3f}", f"{speed:.3f}",
               f"{(speed - teacher_speed) / teacher_speed:+.1%}"],
              ["joint targets, relative RMS (worst joint)", "—",
               f"{errors[worst]:.2%} ({MOTORS[moving[worst]]})", "—"]],
        figures={"cpg_speed_mps": speed, "teacher_speed_mps": teacher_speed,
                 "cpg_joint_relative_rms_max": float(errors.max())},
        notes=(f"{duration:g} s walks. Joint error: the CPG layer's targets over its last two "
               "periods against the teacher's (best phase shift), per moving joint, RMS over "
               "the teacher's RMS about its mean."),
    )


def _survives(feedback: bool, duration: float, **world) -> bool:
    scenario = WalkScenario(simulation_duration=duration, feedback_pathways=feedback)
    for key, value in world.items():
        if key == "push_ns":
            scenario.push = dataclasses.replace(scenario.push, impulse_Ns=value, start_s=3.0)
        else:
            setattr(scenario.world, key, value)
    return not run_walk(scenario).summary["fell"]


def largest_push(feedback: bool, duration: float, pushes=PUSHES_NS) -> float:
    survived = 0.0
    for p in pushes:
        if not _survives(feedback, duration, push_ns=p):
            break
        survived = p
    return survived


def feedback_section(duration: float, quick: bool) -> Section:
    pushes = PUSHES_NS[:2] if quick else PUSHES_NS
    conditions = [("slope_deg", s) for s in ((3.0,) if quick else (-6.0, -3.0, 3.0, 6.0))] + \
        [("friction", m) for m in ((0.5,) if quick else (0.6, 0.4, 0.3))]
    rows = [[f"walks {duration:g} s on flat ground, no push",
             *("yes" if _survives(fb, duration) else "no" for fb in (True, False))],
            ["largest forward push survived (N·s, 0.1 s at t = 3 s)",
             *(f"{largest_push(fb, duration, pushes):g}" for fb in (True, False))]]
    figures = {"push_survived_feedback_on_Ns": float(rows[1][1]),
               "push_survived_feedback_off_Ns": float(rows[1][2])}
    for key, value in conditions:
        label = f"slope {value:+g}°" if key == "slope_deg" else f"friction μ = {value:g}"
        ok = [_survives(fb, duration, **{key: value}) for fb in (True, False)]
        rows.append([f"{label}: walks {duration:g} s without falling",
                     *("yes" if o else "no" for o in ok)])
    return Section(
        title="Feedback pathways on vs off",
        columns=["test", "feedback on", "feedback off"], rows=rows, figures=figures,
        notes=("Straight walks with the default policy. Pushes are tried in increasing order "
               f"({', '.join(f'{p:g}' for p in pushes)} N·s); the figure is the largest "
               "survived before the first fall (0: the first one already fells it)."),
    )


def sections(quick: bool) -> list[Section]:
    duration = 3.0 if quick else 12.0
    return [cost_section(duration), teacher_section(duration),
            feedback_section(4.0 if quick else 8.0, quick)]

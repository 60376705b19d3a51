"""The robustness table: for the default policy walking straight, each perturbation's ladder
climbed with the feedback pathways (gyro, foot pressure, balance reflexes) on and off, and the
largest rung survived on every seed.

A rung is survived when no seed's walk falls; the ladder stops at the first rung that is not.
The seed moves what is random in a rung: the push's instant (3 s + 0.13 s·seed: other phases
of the gait), the tiles of rough ground, the noise draws. Slopes, friction and a delay alone
have nothing random: one walk decides their rung.
"""

import dataclasses
import multiprocessing
import os
from collections.abc import Callable
from concurrent.futures import ProcessPoolExecutor
from dataclasses import dataclass

from drake_cpg.apps.walk import WalkScenario, run_walk
from drake_cpg.bench import Section
from drake_cpg.nao.disturbances import DIRECTIONS
from drake_cpg.sim.runtime import progress_bar

# Five seeds: a margin that holds on the seeds it was tuned on only (0–2) is not one.
SEEDS = (0, 1, 2, 3, 4)


def _push(direction: str):
    def apply(s: WalkScenario, value: float, seed: int) -> None:
        s.push = dataclasses.replace(s.push, impulse_Ns=value, start_s=3.0 + 0.13 * seed,
                                     direction_deg=DIRECTIONS[direction])
    return apply


def _slope(s, value, seed):
    s.world.slope_deg = value


def _friction(s, value, seed):
    s.world.friction = value


def _rough(s, value, seed):
    s.world.terrain = dataclasses.replace(s.world.terrain, kind="rough",
                                          roughness_m=value / 1000, seed=seed)


def _noise(field: str, scale: float = 1.0, **fixed):
    def apply(s, value, seed):
        s.sensor_noise = dataclasses.replace(s.sensor_noise, seed=seed,
                                             **{field: value * scale}, **fixed)
    return apply


@dataclass(frozen=True)
class Ladder:
    label: str  # with the unit
    rungs: tuple[float, ...]  # in order of difficulty
    apply: Callable  # (scenario, rung, seed) → None
    seeded: bool

    def scenario(self, rung: float, seed: int, feedback: bool, duration: float
                 ) -> WalkScenario:
        s = WalkScenario(simulation_duration=duration, feedback_pathways=feedback)
        self.apply(s, rung, seed)
        s.validate()
        return s


LADDERS = (
    Ladder("slope uphill (°)", (2.0, 3.0, 4.0, 5.0, 6.0, 8.0), _slope, False),
    Ladder("slope downhill (°)", (-2.0, -3.0, -4.0, -5.0, -6.0, -8.0), _slope, False),
    *(Ladder(f"push {d} (N·s, 0.1 s)", rungs, _push(d), True) for d, rungs in (
        ("forward", (0.5, 1.0, 1.5, 2.0, 2.5, 3.0)),
        ("backward", (0.5, 1.0, 1.5, 2.0, 2.5, 3.0)),
        ("left", (0.25, 0.5, 0.75, 1.0, 1.25, 1.5)),
        ("right", (0.25, 0.5, 0.75, 1.0, 1.25, 1.5)))),
    Ladder("friction μ", (0.8, 0.6, 0.4, 0.3, 0.2), _friction, False),
    Ladder("roughness (mm)", (2.5, 5.0, 7.5, 10.0), _rough, True),
    Ladder("gyro noise (rad/s)", (0.01, 0.02, 0.05, 0.1, 0.2), _noise("gyro_radps"), True),
    Ladder("gyro noise, readings 20 ms late (rad/s)", (0.01, 0.02, 0.05, 0.1, 0.2),
           _noise("gyro_radps", delay_s=0.02), True),
    Ladder("FSR noise (N)", (0.5, 1.0, 2.0, 5.0, 10.0), _noise("fsr_N"), True),
    Ladder("sensor delay (ms)", (10.0, 20.0, 30.0, 40.0, 60.0), _noise("delay_s", 1e-3),
           False),
)


def _falls(trial: tuple) -> bool:
    # (LADDERS index, rung, seed, feedback, duration): what a worker can be sent (pydrake's
    # config objects do not pickle) and builds its scenario from.
    index, *rest = trial
    return bool(run_walk(LADDERS[index].scenario(*rest)).summary["fell"])


def climb(ladder: Ladder, feedback: bool, duration: float, pool, bar=None,
          seeds=SEEDS) -> tuple[float | None, float | None]:
    """(the largest rung survived on every seed or None, the first rung failed or None)."""
    survived = None
    index = [ld.label for ld in LADDERS].index(ladder.label)
    for rung in ladder.rungs:
        fell = list(pool.map(_falls, [(index, rung, seed, feedback, duration)
                                      for seed in (seeds if ladder.seeded else seeds[:1])]))
        if bar is not None:
            bar.update(1)
        if any(fell):
            return survived, rung
        survived = rung
    return survived, None


def _cell(survived, failed) -> str:
    text = "none" if survived is None else f"{survived:g}"
    if failed is None:
        return f"**{text}** (top)"
    return f"{text} (falls at {failed:g})"


def robust_section(quick: bool) -> Section:
    duration = 2.0 if quick else 20.0
    ladders = LADDERS[:2] if quick else LADDERS
    if quick:
        ladders = [dataclasses.replace(ladder, rungs=ladder.rungs[:1]) for ladder in ladders]
    seeds = SEEDS[:1] if quick else SEEDS
    workers = min(len(seeds), os.cpu_count() or 1)
    rows, figures = [], {}
    fork = multiprocessing.get_context("fork")
    with ProcessPoolExecutor(workers, mp_context=fork) as pool, progress_bar(
            None, total=2 * sum(len(ld.rungs) for ld in ladders), desc="robustness",
            unit="rung") as bar:
        for ladder in ladders:
            cells = []
            for feedback in (True, False):
                survived, failed = climb(ladder, feedback, duration, pool, bar, seeds)
                cells.append(_cell(survived, failed))
                key = ladder.label.split(" (")[0].replace(" ", "_").replace("μ", "mu")
                figures[f"robust_{key}_{'on' if feedback else 'off'}"] = (
                    float("nan") if survived is None else survived)
            rows.append([ladder.label, *cells])
    return Section(
        title="Robustness: the largest perturbation survived",
        columns=["perturbation", "pathways on", "pathways off"], rows=rows, figures=figures,
        notes=(f"Straight {duration:g} s walks with the default policy; a rung is survived "
               f"when none of its seeds ({', '.join(map(str, seeds))}) falls, and the ladder "
               "stops at the first rung that is not (bench/robust.py lists the rungs; **top**: "
               "the last rung survived). The seed moves the push's instant by 0.13 s steps "
               "(other gait phases), the tiles and the noise draws; slopes, friction and "
               "delays are one deterministic walk. Pathways: gyro → ankles, heading, feet → "
               "rhythm, and the balance reflexes (drake_cpg.cpg.balance); off: none."),
    )


def sections(quick: bool) -> list[Section]:
    return [robust_section(quick)]

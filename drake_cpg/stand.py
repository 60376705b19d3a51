"""NAO standing under the LLJ: the scenario, the run, its figures and its summary."""

# No `from __future__ import annotations` here: yaml_load_typed reads the dataclasses' field
# types at run time, and string annotations would hide them.


import copy
import math
import time
from dataclasses import dataclass, field

import numpy as np
from pydrake.systems.analysis import ApplySimulatorConfig, Simulator, SimulatorConfig

from drake_cpg.diagrams import MakeStandingDiagram, PushConfig
from drake_cpg.errors import InputError
from drake_cpg.io import require_finite
from drake_cpg.llj.pid import LljConfig
from drake_cpg.nao.joints import MOTORS, motor_velocity_limits
from drake_cpg.nao.world import WorldConfig

FALL_HEIGHT_M = 0.2  # torso origin below this: fallen
FALL_TILT_DEG = 60.0  # torso z axis further than this from the ground normal: fallen


def check_run(duration: float, world: WorldConfig) -> None:
    """The checks every simulated run shares: its duration and a discrete plant's world."""
    require_finite("duration", duration, positive=True, hi=3600.0)
    if world.plant.time_step <= 0:
        raise InputError(f"time step must be > 0, got {world.plant.time_step:g}")
    require_finite("time step", world.plant.time_step, positive=True, hi=0.02)
    world.validate()


@dataclass
class StandScenario:
    """Everything a standing run needs; loads from YAML (unknown keys fail)."""

    world: WorldConfig = field(default_factory=WorldConfig)
    llj: LljConfig = field(default_factory=LljConfig)
    push: PushConfig = field(default_factory=PushConfig)
    # Simulated time, s.
    simulation_duration: float = 5.0
    # Integrates the LLJ's integral state between plant steps; max_step_size is capped at the
    # plant time step. Explicit Euler at the plant step is exact here (the integrand only
    # changes at plant steps) and the cheapest.
    simulator: SimulatorConfig = field(default_factory=lambda: SimulatorConfig(
        integration_scheme="explicit_euler", max_step_size=1e-3, use_error_control=False))

    def validate(self) -> None:
        check_run(self.simulation_duration, self.world)
        self.llj.validate()
        self.push.validate()


@dataclass
class RunLogs:
    """Logged signals (rows = samples), every LOG_PERIOD s."""

    t: np.ndarray
    signals: dict[str, np.ndarray]

    def __getitem__(self, name: str) -> np.ndarray:
        return self.signals[name]


def torso_height_and_tilt(plant_state: np.ndarray) -> tuple[np.ndarray, np.ndarray]:
    """Torso origin height (m) and tilt from the ground normal (deg) per sample of a floating-base
    plant state log [qw qx qy qz x y z ...]."""
    q = np.atleast_2d(plant_state)
    qx, qy = q[:, 1], q[:, 2]
    cos_tilt = np.clip(1.0 - 2.0 * (qx**2 + qy**2), -1.0, 1.0)
    return q[:, 6], np.degrees(np.arccos(cos_tilt))


def torso_pose(plant_state: np.ndarray) -> np.ndarray:
    """(N, 3) torso x, y (m) and yaw (rad, unwrapped) from a plant state log."""
    q = np.atleast_2d(plant_state)
    w, x, y, z = q[:, 0], q[:, 1], q[:, 2], q[:, 3]
    yaw = np.unwrap(np.arctan2(2 * (w * z + x * y), 1 - 2 * (y**2 + z**2)))
    return np.column_stack([q[:, 4], q[:, 5], yaw])


def fall_time(t: np.ndarray, plant_state: np.ndarray) -> float | None:
    """Time (s) of the first sample fallen (torso too low or too tilted), None if it stood."""
    height, tilt = torso_height_and_tilt(plant_state)
    down = np.flatnonzero((height < FALL_HEIGHT_M) | (tilt > FALL_TILT_DEG))
    return float(t[down[0]]) if down.size else None


def simulate(built, scenario_duration: float, simulator: SimulatorConfig,
             time_step: float, realtime: bool = False) -> tuple[RunLogs, float]:
    """Runs a built diagram (with .diagram and .logs) from its defaults; returns the logs and
    the wall time of AdvanceTo.
    `realtime` paces the run at wall-clock speed, for a person watching Meshcat."""
    sim = Simulator(built.diagram)
    config = copy.copy(simulator)
    config.max_step_size = min(config.max_step_size, time_step)
    if realtime:
        config.target_realtime_rate = 1.0
    ApplySimulatorConfig(config, sim)
    sim.Initialize()
    start = time.perf_counter()
    sim.AdvanceTo(scenario_duration, interruptible=False)
    wall = time.perf_counter() - start
    root = sim.get_context()
    signals, t = {}, None
    for name, sink in built.logs.items():
        log = sink.FindLog(root)
        t = log.sample_times()
        signals[name] = log.data().T.copy()
    return RunLogs(t=t, signals=signals), wall


@dataclass
class StandResult:
    logs: RunLogs
    summary: dict


def run_stand(scenario: StandScenario, meshcat=None, realtime: bool = False) -> StandResult:
    """Builds and simulates the standing diagram; summarises what happened."""
    scenario.validate()
    built = MakeStandingDiagram(scenario.world, scenario.llj, scenario.push, meshcat)
    logs, wall = simulate(built, scenario.simulation_duration, scenario.simulator,
                          scenario.world.plant.time_step, realtime)
    return StandResult(logs, summarise(logs, scenario.simulation_duration, wall))


def summarise(logs: RunLogs, duration: float, wall: float) -> dict:
    n = len(MOTORS)
    height, tilt = torso_height_and_tilt(logs["plant_state"])
    last = logs.t >= logs.t[-1] - 1.0
    fsr_total = logs["fsr_forces"].sum(axis=1)
    tracking = np.abs(logs["desired_state"][:, :n] - logs["estimated_state"][:, :n])
    return {
        "fell": fall_time(logs.t, logs["plant_state"]) is not None,
        "duration_s": float(duration),
        "min_torso_height_m": float(height.min()),
        "max_torso_tilt_deg": float(tilt.max()),
        "foot_force_total_N": float(fsr_total[last].mean()),
        "max_joint_tracking_error_rad": float(tracking.max()),
        "worst_tracked_joint": MOTORS[int(tracking.max(axis=0).argmax())],
        "max_velocity_ratio": max_velocity_ratio(logs),
        "realtime_factor": float(duration / wall) if wall > 0 else math.inf,
    }


def max_velocity_ratio(logs: RunLogs) -> float:
    """Largest |motor speed| / its limit over the run (the plant does not enforce the limits)."""
    n = len(MOTORS)
    return float((np.abs(logs["estimated_state"][:, n:]) / motor_velocity_limits()).max())


def plot_stand(logs: RunLogs, path) -> None:
    """Sensor traces of a standing run: torso height and tilt, gyro, accelerometer, foot forces,
    centres of pressure."""
    from drake_cpg.viz import new_figure, save_figure

    height, tilt = torso_height_and_tilt(logs["plant_state"])
    fig, ax = new_figure(5)
    t = logs.t
    ax[0].plot(t, height * 100, label="torso height (cm)")
    ax[0].plot(t, tilt, label="tilt (deg)")
    for i, c in enumerate("xyz"):
        ax[1].plot(t, logs["gyro"][:, i], label=f"gyro {c}")
        ax[2].plot(t, logs["accelerometer"][:, i], label=f"accel {c}")
    ax[1].set_ylabel("rad/s")
    ax[2].set_ylabel("m/s²")
    ax[3].plot(t, logs["foot_forces"][:, 0], label="left sole")
    ax[3].plot(t, logs["foot_forces"][:, 1], label="right sole")
    ax[3].plot(t, logs["fsr_forces"].sum(axis=1), "k--", lw=1, label="sum of 8 FSRs")
    ax[3].set_ylabel("N")
    cop = logs["center_of_pressure"] * 1000
    for i, lbl in enumerate(("left x", "left y", "right x", "right y")):
        ax[4].plot(t, cop[:, i], label=f"CoP {lbl}")
    ax[4].set_ylabel("mm")
    ax[4].set_xlabel("time (s)")
    for a in ax:
        a.grid(alpha=0.3)
        a.legend(loc="upper right", fontsize=7, ncol=4)
    ax[0].set_title("NAO standing: IMU and foot-pressure sensors")
    save_figure(fig, path)

"""NAO walking under the CPG layer: the scenario, the walking diagram, the run.

    policy (MLR) ─▶ cpg ─▶ llj ─▶ nao_plant ─▶ imu, foot_pressure ─▶ (10 ms hold) ─▶ cpg
                                     └──────▶ joint_encoders ─────────────────────▶ llj

Sensors reach the CPG layer through zero-order holds at NAO's 100 Hz sensor rate (the rate its
own motion loop reads them), so the foot-pressure system runs at 100 Hz, not at every step.
"""

# No `from __future__ import annotations`: WalkScenario is loaded by yaml_load_typed.

import dataclasses
import math
from dataclasses import dataclass, field
from importlib import resources
from pathlib import Path

import numpy as np
from pydrake.geometry import Meshcat
from pydrake.systems.analysis import SimulatorConfig
from pydrake.systems.framework import Diagram, DiagramBuilder
from pydrake.systems.primitives import ConstantVectorSource, ZeroOrderHold

from drake_cpg.cpg import persistence
from drake_cpg.cpg.layer import CpgLayer
from drake_cpg.cpg.network import LcpgnnSet
from drake_cpg.diagrams import (
    AddMeshcat,
    AddNaoWithLlj,
    ConnectDesiredState,
    PushConfig,
    TorsoPush,
    add_logs,
)
from drake_cpg.errors import InputError
from drake_cpg.hldu.paths import PathSpec, sample
from drake_cpg.io import require_finite
from drake_cpg.llj.pid import LljConfig
from drake_cpg.mlr.payoff import PayoffConfig
from drake_cpg.mlr.policy import Policy
from drake_cpg.nao.joints import MOTORS
from drake_cpg.nao.world import NaoHandles, WorldConfig, set_default_stance
from drake_cpg.stand import RunLogs, check_run, simulate
from drake_cpg.viz import draw_path
from drake_cpg.walk_metrics import summarise_walk

DEFAULT_NETWORK = "data/default_cpg.yaml"  # package data of drake_cpg, `drake-cpg teach` writes it


def default_network_path() -> Path:
    return Path(str(resources.files("drake_cpg").joinpath(DEFAULT_NETWORK)))


def load_network(path: str = "") -> LcpgnnSet:
    """A CPG network set from `path`, or the packaged default when path is empty."""
    return persistence.load(path or default_network_path())


def default_turn(curvature: float, net: LcpgnnSet) -> float:
    """The documented default mapping from a path's curvature (1/m, + left) to the policy's
    turn: proportional, 1 at the curvature the taught arc really walked."""
    taught = net.metrics.get("taught_curvature", 0.0)
    if not taught or not math.isfinite(taught):
        raise InputError("the CPG network has no taught_curvature: re-teach it to walk arcs")
    return curvature / taught


@dataclass
class WalkScenario:
    """Everything a walking run needs; loads from YAML (unknown keys fail)."""

    world: WorldConfig = field(default_factory=WorldConfig)
    llj: LljConfig = field(default_factory=LljConfig)
    path: PathSpec = field(default_factory=PathSpec)
    # The policy vector. Its turn is added to the default mapping from the path's curvature
    # (default_turn below) unless use_default_turn is false.
    policy: Policy = field(default_factory=Policy)
    use_default_turn: bool = True
    # Gyro and foot-pressure pathways into the CPG layer.
    feedback_pathways: bool = True
    # The learned CPG network set (YAML); empty: the packaged default.
    cpg_network: str = ""
    # The gait's onset (s): the oscillations ramp up from the mean posture.
    onset_s: float = 1.0
    # Sample period of the sensors fed to the CPG (s): NAO reads them at 100 Hz.
    sensor_period_s: float = 0.01
    push: PushConfig = field(default_factory=PushConfig)
    payoff: PayoffConfig = field(default_factory=PayoffConfig)
    # Simulated time, s.
    simulation_duration: float = 20.0
    # Integrates the o-neurons and the LLJ integral; max_step_size is capped at the plant step.
    # Second-order Runge–Kutta keeps the fastest harmonics on their limit cycles (explicit
    # Euler inflates their radius at millisecond steps).
    simulator: SimulatorConfig = field(default_factory=lambda: SimulatorConfig(
        integration_scheme="runge_kutta2", max_step_size=1e-3, use_error_control=False))

    def validate(self) -> None:
        check_run(self.simulation_duration, self.world)
        require_finite("onset_s", self.onset_s, nonnegative=True, hi=60.0)
        require_finite("sensor_period_s", self.sensor_period_s, positive=True, hi=0.1)
        self.llj.validate()
        self.path.validate()
        self.policy.validate()
        self.push.validate()
        self.payoff.validate()


def effective_policy(scenario: WalkScenario, net: LcpgnnSet) -> Policy:
    """The policy the CPG layer gets: the scenario's, plus the default turn for the path."""
    policy = scenario.policy
    if scenario.use_default_turn and scenario.path.curvature != 0.0:
        turn = policy.turn + default_turn(scenario.path.curvature, net)
        policy = dataclasses.replace(policy, turn=turn).validate()
    return policy


def nominal_speed(net: LcpgnnSet, policy: Policy) -> float:
    """Speed the learned gait is expected to walk at under `policy` (m/s): its measured speed
    (the teacher's before it was measured), scaled by step length and tempo."""
    measured = net.metrics.get("cpg_speed_mps", net.metrics.get("teacher_speed_mps", 0.0))
    return measured * policy.step_amplitude * policy.frequency_scale


@dataclass
class WalkingDiagram:
    diagram: Diagram
    nao: NaoHandles
    cpg: CpgLayer
    policy: Policy
    logs: dict = field(default_factory=dict)


def MakeWalkingDiagram(scenario: WalkScenario, meshcat: Meshcat | None = None,
                       net: LcpgnnSet | None = None) -> WalkingDiagram:
    """CPG layer → LLJ → NAO with the sensors fed back; NAO starts standing in the CPG's mean
    posture. Exports nothing; logs as MakeStandingDiagram, with desired_state from the CPG."""
    net = net or load_network(scenario.cpg_network)
    policy = effective_policy(scenario, net)
    builder = DiagramBuilder()
    nao, sensors, llj = AddNaoWithLlj(builder, scenario.world, scenario.llj)
    cpg = builder.AddNamedSystem("cpg", CpgLayer(net, scenario.feedback_pathways,
                                                 scenario.onset_s))
    mlr = builder.AddNamedSystem("mlr_policy", ConstantVectorSource(policy.vector()))
    builder.Connect(mlr.get_output_port(), cpg.policy_input)
    yaw_rate = scenario.path.curvature * nominal_speed(net, policy)
    command = builder.AddNamedSystem("yaw_rate_command", ConstantVectorSource([yaw_rate]))
    builder.Connect(command.get_output_port(), cpg.yaw_rate_command_input)
    for name, port, cpg_input in (("gyro_hold", sensors.gyro, cpg.gyro_input),
                                  ("foot_forces_hold", sensors.foot_forces,
                                   cpg.foot_forces_input)):
        hold = builder.AddNamedSystem(name, ZeroOrderHold(scenario.sensor_period_s,
                                                          port.size()))
        builder.Connect(port, hold.get_input_port())
        builder.Connect(hold.get_output_port(), cpg_input)
    # Targets are held over each plant step, as the robot's motion loop sends them: the LLJ's
    # integrator stages then reuse one CPG evaluation per step.
    command_hold = builder.AddNamedSystem("command_hold", ZeroOrderHold(
        scenario.world.plant.time_step, 2 * len(MOTORS)))
    builder.Connect(cpg.desired_state_output, command_hold.get_input_port())
    ConnectDesiredState(builder, nao, llj, command_hold.get_output_port())
    if scenario.push.impulse_Ns != 0.0:
        pusher = builder.AddNamedSystem("torso_push", TorsoPush(nao, scenario.push))
        builder.Connect(pusher.get_output_port(), nao.plant.get_applied_spatial_force_input_port())
    if meshcat is not None:
        AddMeshcat(builder, nao, meshcat)
        reach = scenario.simulation_duration * nominal_speed(net, policy) * 1.2 + 0.3
        draw_path(meshcat, sample(scenario.path, np.linspace(0.0, reach, 400)))
    logs = add_logs(builder, nao, sensors, {"desired_state": cpg.desired_state_output,
                                            "rhythm_phase": cpg.rhythm_phase_output})
    # Start in the posture the CPG commands at t = 0 (its offsets, before the onset).
    ctx = cpg.CreateDefaultContext()
    cpg.policy_input.FixValue(ctx, policy.vector())
    cpg.gyro_input.FixValue(ctx, np.zeros(3))
    cpg.foot_forces_input.FixValue(ctx, np.zeros(2))
    cpg.yaw_rate_command_input.FixValue(ctx, [0.0])
    q0 = cpg.desired_state_output.Eval(ctx)[:len(MOTORS)]
    set_default_stance(nao.plant, nao.model, dict(zip(MOTORS, q0, strict=True)))
    return WalkingDiagram(builder.Build(), nao, cpg, policy, logs)


@dataclass
class WalkResult:
    logs: RunLogs
    summary: dict
    policy: Policy


def run_walk(scenario: WalkScenario, meshcat: Meshcat | None = None, realtime: bool = False,
             net: LcpgnnSet | None = None) -> WalkResult:
    """Builds and simulates the walking diagram; summarises what happened."""
    scenario.validate()
    built = MakeWalkingDiagram(scenario, meshcat, net)
    logs, wall = simulate(built, scenario.simulation_duration, scenario.simulator,
                          scenario.world.plant.time_step, realtime)
    summary = summarise_walk(logs, scenario.path, scenario.simulation_duration, wall,
                             scenario.payoff, settle_s=scenario.onset_s + 1.0)
    return WalkResult(logs, summary, built.policy)

"""Wiring: the functions that put layers together in a DiagramBuilder.

Every subsystem is named; exported ports are `<layer>.<port>`:

    MakeStandingDiagram:  constant desired pose ─▶ llj ─▶ nao_plant ─▶ sensors ─▶ llj
    MakeJointLoopDiagram: the same loop on a continuous, fixed-base plant, for Linearize
"""

# No `from __future__ import annotations` here: yaml_load_typed reads the dataclasses' field
# types at run time, and string annotations would hide them.


import dataclasses
from dataclasses import dataclass, field

import numpy as np
from pydrake.common.value import AbstractValue
from pydrake.geometry import Meshcat, MeshcatVisualizer, MeshcatVisualizerParams, Role
from pydrake.math import RigidTransform
from pydrake.multibody.math import SpatialForce
from pydrake.multibody.plant import ExternallyAppliedSpatialForce, MultibodyPlantConfig
from pydrake.systems.framework import Diagram, DiagramBuilder, LeafSystem, OutputPort
from pydrake.systems.primitives import ConstantVectorSource, LogVectorOutput, VectorLogSink

from drake_cpg.io import require_finite
from drake_cpg.llj.pid import JointPid, LljConfig
from drake_cpg.nao.joints import MOTORS, TORSO
from drake_cpg.nao.sensors import AddJointEncoders, AddNaoSensors, NaoSensors
from drake_cpg.nao.world import AddNao, NaoHandles, WorldConfig, motor_stand_pose

LOG_PERIOD = 0.01  # s, sampling period of the diagrams' loggers


@dataclass
class PushConfig:
    """A push on the torso: a constant force over a short window, forward (+x of the ground)."""

    impulse_Ns: float = 0.0  # N·s; 0 disables the push
    start_s: float = 1.0  # s
    duration_s: float = 0.1  # s

    def validate(self) -> None:
        require_finite("push impulse", self.impulse_Ns)
        require_finite("push start", self.start_s, nonnegative=True)
        require_finite("push duration", self.duration_s, positive=True)


class TorsoPush(LeafSystem):
    """Output applied_spatial_force: [ExternallyAppliedSpatialForce] on the torso, force
    impulse/duration (N) along the ground's +x during [start, start + duration), else none."""

    def __init__(self, nao: NaoHandles, push: PushConfig):
        super().__init__()
        self._body = nao.plant.GetBodyByName(TORSO, nao.model).index()
        self._push = push
        # The allocator's one element fixes the port's type to std::vector<...>.
        self.DeclareAbstractOutputPort(
            "applied_spatial_force",
            lambda: AbstractValue.Make([ExternallyAppliedSpatialForce()]), self.CalcForce)

    def CalcForce(self, context, output):
        p, t = self._push, context.get_time()
        forces = []
        if p.start_s <= t < p.start_s + p.duration_s:
            f = ExternallyAppliedSpatialForce()
            f.body_index = self._body
            f.F_Bq_W = SpatialForce(np.zeros(3), np.array([p.impulse_Ns / p.duration_s, 0, 0]))
            forces.append(f)
        output.set_value(forces)


@dataclass
class LljHandles:
    pid: JointPid
    desired_state: object  # the input port that takes the desired motor state


def AddLlj(builder: DiagramBuilder, nao: NaoHandles, estimated_state: OutputPort,
           config: LljConfig) -> LljHandles:
    """Adds the LLJ PID between a desired motor state (connect `desired_state`) and the plant.

    In "implicit_pd" mode the plant was built with the P and D gains (see AddNao's pd_gains);
    the desired state then fans out to the plant's desired-state port as well.
    """
    kp, kd, ki = config.gains()
    pid = builder.AddNamedSystem("llj", JointPid(
        kp, kd, ki, nao.effort_limits(), config.mode, config.anti_windup_rate))
    builder.Connect(estimated_state, pid.estimated_state_input)
    builder.Connect(pid.control_output, nao.plant.get_actuation_input_port(nao.model))
    return LljHandles(pid=pid, desired_state=pid.desired_state_input)


def ConnectDesiredState(builder: DiagramBuilder, nao: NaoHandles, llj: LljHandles,
                        port: OutputPort) -> None:
    """Feeds a desired motor state (2·25: rad then rad/s) to the LLJ (and to the plant's implicit
    PD when the LLJ runs in implicit_pd mode)."""
    builder.Connect(port, llj.desired_state)
    if llj.pid.mode == "implicit_pd":
        builder.Connect(port, nao.plant.get_desired_state_input_port(nao.model))


def AddNaoWithLlj(builder: DiagramBuilder, world: WorldConfig, llj: LljConfig
                  ) -> tuple[NaoHandles, NaoSensors, LljHandles]:
    kp, kd, _ = llj.gains()
    nao = AddNao(builder, world, pd_gains=(kp, kd) if llj.mode == "implicit_pd" else None)
    sensors = AddNaoSensors(builder, nao)
    return nao, sensors, AddLlj(builder, nao, sensors.estimated_state, llj)


def AddMeshcat(builder: DiagramBuilder, nao: NaoHandles, meshcat: Meshcat) -> None:
    """Illustration geometry in Meshcat, and the collision geometry in a hidden layer."""
    MeshcatVisualizer.AddToBuilder(builder, nao.scene_graph, meshcat,
                                   MeshcatVisualizerParams(role=Role.kIllustration))
    MeshcatVisualizer.AddToBuilder(
        builder, nao.scene_graph, meshcat,
        MeshcatVisualizerParams(role=Role.kProximity, prefix="collision", visible_by_default=False))


@dataclass
class StandingDiagram:
    diagram: Diagram
    nao: NaoHandles
    sensors: NaoSensors
    llj: LljHandles
    logs: dict[str, VectorLogSink] = field(default_factory=dict)


def MakeStandingDiagram(world: WorldConfig, llj: LljConfig, push: PushConfig | None = None,
                        meshcat: Meshcat | None = None) -> StandingDiagram:
    """NAO holding its standing pose through the LLJ, sensors logged every LOG_PERIOD.

    Logs: plant_state (plant state), desired_state, estimated_state, gyro, accelerometer,
    fsr_forces, foot_forces, center_of_pressure.
    """
    builder = DiagramBuilder()
    nao, sensors, llj_h = AddNaoWithLlj(builder, world, llj)
    desired = np.concatenate([motor_stand_pose(), np.zeros(len(MOTORS))])
    source = builder.AddNamedSystem("desired_pose", ConstantVectorSource(desired))
    ConnectDesiredState(builder, nao, llj_h, source.get_output_port())
    if push is not None and push.impulse_Ns != 0.0:
        push.validate()
        pusher = builder.AddNamedSystem("torso_push", TorsoPush(nao, push))
        builder.Connect(pusher.get_output_port(), nao.plant.get_applied_spatial_force_input_port())
    if meshcat is not None:
        AddMeshcat(builder, nao, meshcat)
    logs = add_logs(builder, nao, sensors, {"desired_state": source.get_output_port()})
    return StandingDiagram(builder.Build(), nao, sensors, llj_h, logs)


def add_logs(builder, nao: NaoHandles, sensors: NaoSensors, extra: dict) -> dict:
    ports = {
        "plant_state": nao.plant.get_state_output_port(),
        "estimated_state": sensors.estimated_state,
        "gyro": sensors.gyro,
        "accelerometer": sensors.accelerometer,
        "fsr_forces": sensors.fsr_forces,
        "foot_forces": sensors.foot_forces,
        "center_of_pressure": sensors.center_of_pressure,
        **extra,
    }
    logs = {}
    for name, port in ports.items():
        logs[name] = LogVectorOutput(port, builder, LOG_PERIOD)
        logs[name].set_name(f"log_{name}")
    return logs


@dataclass
class JointLoopDiagram:
    diagram: Diagram
    nao: NaoHandles
    pid: JointPid


def MakeJointLoopDiagram(llj: LljConfig | None = None, *, time_step: float = 0.0,
                         desired: np.ndarray | None = None, torso_height: float = 1.0
                         ) -> JointLoopDiagram:
    """The LLJ loop around a fixed-base NAO (torso welded `torso_height` m above the ground, out
    of contact) holding `desired` (motor state, 2·25; default: the standing pose).

    time_step 0 (default) gives the system to Linearize: a continuous plant, the PID in explicit
    mode (a continuous plant has no implicit PD) and RHipYawPitch welded at its stance angle 0
    (the coupler constraint needs a discrete plant). A time step > 0 gives the loop as simulated,
    in the LLJ's own mode.
    """
    llj = llj or LljConfig()
    if time_step == 0:
        llj = dataclasses.replace(llj, mode="explicit")
        world = WorldConfig(plant=MultibodyPlantConfig(time_step=0.0,
                                                       discrete_contact_approximation=""))
    else:
        world = WorldConfig()
        world.plant.time_step = time_step
    builder = DiagramBuilder()
    kp, kd, _ = llj.gains()
    nao = AddNao(builder, world, weld_torso=RigidTransform([0, 0, torso_height]),
                 pd_gains=(kp, kd) if llj.mode == "implicit_pd" else None)
    llj_h = AddLlj(builder, nao, AddJointEncoders(builder, nao), llj)
    if desired is None:
        desired = np.concatenate([motor_stand_pose(), np.zeros(len(MOTORS))])
    source = builder.AddNamedSystem("desired_pose", ConstantVectorSource(desired))
    ConnectDesiredState(builder, nao, llj_h, source.get_output_port())
    builder.ExportOutput(nao.plant.get_state_output_port(), "nao.state")
    return JointLoopDiagram(builder.Build(), nao, llj_h.pid)


def joint_loop_equilibrium(loop: JointLoopDiagram):
    """A root context of the joint loop at its standing equilibrium: joints at the desired pose,
    at rest, and the PID integral holding exactly the gravity torques."""
    diagram, plant = loop.diagram, loop.nao.plant
    context = diagram.CreateDefaultContext()
    plant_context = plant.GetMyMutableContextFromRoot(context)
    # Default positions are the stance; gravity torque on each motor joint is what s must hold.
    tau_g = plant.CalcGravityGeneralizedForces(plant_context)
    B = plant.MakeActuationMatrix()  # v = B u
    s_star = -np.linalg.lstsq(B, tau_g, rcond=None)[0]
    loop.pid.set_integral(context, s_star)
    return context


def MakeBarePlantDiagram(world: WorldConfig, llj: LljConfig, source: LeafSystem) -> Diagram:
    """The reference for overhead figures: the same plant, time step and implicit PD gains, fed
    the desired motor state (2·25) by a C++ `source` (ConstantVectorSource, TrajectorySource),
    with no sensors, no LLJ system and no Python in the loop."""
    builder = DiagramBuilder()
    kp, kd, _ = llj.gains()
    nao = AddNao(builder, world, pd_gains=(kp, kd))
    builder.AddNamedSystem("desired_state", source)
    builder.Connect(source.get_output_port(), nao.plant.get_desired_state_input_port(nao.model))
    zero = builder.AddNamedSystem("zero_torque", ConstantVectorSource(np.zeros(len(MOTORS))))
    builder.Connect(zero.get_output_port(), nao.plant.get_actuation_input_port(nao.model))
    return builder.Build()

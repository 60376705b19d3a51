"""NAO's joint motors: voltage-limited brushed DC motors behind their gear trains.

At full voltage a DC motor's torque falls linearly with its speed, from the stall torque at
rest to zero at the no-load speed (the back-EMF cancels the supply). Through a reduction N of
efficiency η, at the joint:

    τ = clip(τ_cmd, ±τ_stall) − b·ω,   τ_stall = η·N·τ_stall,motor,   ω_0 = ω_0,motor / N,
    b = τ_stall / ω_0

so the back-EMF is a viscous damping b at the joint and the voltage limit an effort limit on
the command: the model NAO (models/nao/nao.urdf) carries b as joint damping and τ_stall as
the actuator's effort limit, which MultibodyPlant applies (SAP: implicitly, with the implicit
PD) at no cost per step. A joint driven by its own motor therefore never outruns ω_0; only
an outside force (gravity, an impact, a fall) can back-drive it faster.

Figures: models/nao/motors.yaml (Aldebaran's NAO H25 motor documentation, V3.3), with the facts
table's gear reductions. docs/nao-model.md, "Motors", has the table and the tests.

`WorldConfig.motors` picks "dc" (this model, the default) or "ideal": the facts table's effort
limits and no damping, a torque source that no speed limits (the model before).
"""

from __future__ import annotations

import math
from dataclasses import dataclass
from functools import cache

import numpy as np

from drake_cpg.nao.joints import MOTORS, joint_facts, model_path

MOTOR_MODELS = ("dc", "ideal")
MOTORS_YAML = "nao/motors.yaml"


@dataclass(frozen=True)
class Motor:
    """One joint's drive, at the joint (after the gear)."""

    joint: str
    model: str  # the DC motor's model name, or "facts" (the hands)
    stall_torque: float  # N·m, efficiency included
    no_load_speed: float  # rad/s

    @property
    def damping(self) -> float:
        """Back-EMF damping at the joint, N·m·s/rad."""
        return self.stall_torque / self.no_load_speed


@cache
def motor_table() -> dict[str, Motor]:
    """Every motor's figures at its joint, by joint name (MOTORS order)."""
    from pydrake.common.yaml import yaml_load

    data = yaml_load(filename=str(model_path(MOTORS_YAML)))
    eta = float(data["gear_efficiency"])
    facts = joint_facts()
    table = {}
    for name in MOTORS:
        j = facts[name]
        model = data["joints"].get(name)
        if model is None:  # the hands: the facts' own figures
            table[name] = Motor(name, "facts", float(j["effort_Nm"]), float(j["velocity_rad_s"]))
            continue
        m, n = data["motors"][model], float(j["gear_reduction"])
        table[name] = Motor(name, model, eta * n * m["stall_torque_mNm"] * 1e-3,
                            m["no_load_rpm"] * 2 * math.pi / 60 / n)
    return table


def stall_torques() -> np.ndarray:
    """(25,) stall torques at the joints (N·m), MOTORS order."""
    return np.array([m.stall_torque for m in motor_table().values()])


def no_load_speeds() -> np.ndarray:
    """(25,) no-load speeds at the joints (rad/s), MOTORS order."""
    return np.array([m.no_load_speed for m in motor_table().values()])


def back_emf_damping(motors: str = "dc") -> np.ndarray:
    """(25,) the joints' back-EMF damping b (N·m·s/rad), MOTORS order, under the motor model
    `motors` (WorldConfig.motors): zero for ideal motors."""
    if motors == "ideal":
        return np.zeros(len(MOTORS))
    return np.array([m.damping for m in motor_table().values()])


def ideal_effort_limits() -> np.ndarray:
    """(25,) the facts table's torque limits (N·m), MOTORS order: the "ideal" motors."""
    facts = joint_facts()
    return np.array([float(facts[m]["effort_Nm"]) for m in MOTORS])


__all__ = ["MOTOR_MODELS", "Motor", "motor_table", "stall_torques", "no_load_speeds",
           "back_emf_damping", "ideal_effort_limits"]

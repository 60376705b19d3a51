"""NAO joint and motor names, their order in every vector of the project, and the facts table.

Vector layouts (everywhere in drake_cpg, in this order):

| index | motor (25)       | joint (26)       |
|------:|------------------|------------------|
| 0     | HeadYaw          | HeadYaw          |
| 1     | HeadPitch        | HeadPitch        |
| 2–7   | LShoulderPitch, LShoulderRoll, LElbowYaw, LElbowRoll, LWristYaw, LHand | same |
| 8–13  | LHipYawPitch, LHipRoll, LHipPitch, LKneePitch, LAnklePitch, LAnkleRoll | same |
| 14    | —                | RHipYawPitch (follows LHipYawPitch: one motor drives both) |
| 14–18 / 15–19 | RHipRoll, RHipPitch, RKneePitch, RAnklePitch, RAnkleRoll | same |
| 19–24 / 20–25 | RShoulderPitch, RShoulderRoll, RElbowYaw, RElbowRoll, RWristYaw, RHand | same |

This is NAOqi's body-joint order. Motor vectors (desired angles, torques, gains) have 25 entries:
the joint order without RHipYawPitch. Angles in rad, rates in rad/s, torques in N·m.
"""

from __future__ import annotations

from functools import cache
from importlib import resources
from pathlib import Path

JOINTS: tuple[str, ...] = (
    "HeadYaw", "HeadPitch",
    "LShoulderPitch", "LShoulderRoll", "LElbowYaw", "LElbowRoll", "LWristYaw", "LHand",
    "LHipYawPitch", "LHipRoll", "LHipPitch", "LKneePitch", "LAnklePitch", "LAnkleRoll",
    "RHipYawPitch", "RHipRoll", "RHipPitch", "RKneePitch", "RAnklePitch", "RAnkleRoll",
    "RShoulderPitch", "RShoulderRoll", "RElbowYaw", "RElbowRoll", "RWristYaw", "RHand",
)
# RHipYawPitch has no motor of its own: a coupler constraint ties it to LHipYawPitch.
COUPLED_JOINT = "RHipYawPitch"
COUPLED_TO = "LHipYawPitch"
MOTORS: tuple[str, ...] = tuple(j for j in JOINTS if j != COUPLED_JOINT)


def mirror(motor: str) -> tuple[str, float]:
    """The motor that mirrors `motor` across the sagittal plane, and the sign that maps its
    angle: roll and yaw axes flip, pitch axes do not. HipYawPitch is one motor for both legs
    and mirrors onto itself."""
    if motor.endswith("HipYawPitch") or motor[0] not in "LR":
        return motor, 1.0
    other = ("R" if motor[0] == "L" else "L") + motor[1:]
    flips = ("Roll", "Yaw")
    return other, (-1.0 if any(f in motor for f in flips) else 1.0)


# The eight force-sensitive resistors, in the order of every foot-pressure vector:
# left foot front-left, front-right, rear-left, rear-right, then the right foot likewise.
FSRS: tuple[str, ...] = (
    "LFsrFL", "LFsrFR", "LFsrRL", "LFsrRR",
    "RFsrFL", "RFsrFR", "RFsrRL", "RFsrRR",
)
FEET: tuple[str, str] = ("l_ankle", "r_ankle")
SOLES: tuple[str, str] = ("l_sole", "r_sole")
TORSO = "torso"
IMU_GYRO_FRAME = "ImuTorsoGyrometer_frame"
IMU_ACCEL_FRAME = "ImuTorsoAccelerometer_frame"

MODEL_URDF = "nao/nao.urdf"
FACTS_YAML = "nao/nao_h25_v50.yaml"


def model_path(name: str = MODEL_URDF) -> Path:
    """Path of a file of the packaged NAO model (works after a non-editable install too)."""
    return Path(str(resources.files("drake_cpg.models").joinpath(name)))


@cache
def facts() -> dict:
    """The NAO H25 V5.0 facts table (links, joints, limits, sensor frames) as a dict."""
    from pydrake.common.yaml import yaml_load

    return yaml_load(filename=str(model_path(FACTS_YAML)))


def joint_facts() -> dict[str, dict]:
    return {j["name"]: j for j in facts()["joints"]}


def motor_velocity_limits():
    """(25,) velocity limits (rad/s) of the motors, MOTORS order."""
    import numpy as np

    by_name = joint_facts()
    return np.array([by_name[m]["velocity_rad_s"] for m in MOTORS])


def motor_velocity_ratio(motor_rates) -> float:
    """Largest |motor speed| / its limit (the motor's no-load speed) over samples (N, 25)
    rad/s. The DC motors (drake_cpg.nao.motors) keep it at 1 or below by their own torque;
    ideal motors do not."""
    import numpy as np

    return float((np.abs(np.atleast_2d(motor_rates)) / motor_velocity_limits()).max())


# A joint faster than this × its no-load speed was driven by an outside force (gravity in a
# fall, an impact): its own motor cannot do it.
OVERSPEED_RATIO = 1.02


def overspeed(t, motor_rates, ratio: float = OVERSPEED_RATIO) -> dict | None:
    """When the motors ran faster than `ratio` × their no-load speed over samples t (N,) s,
    rates (N, 25) rad/s: None if never; else the first such sample (`from_s`, `motor`) and
    the fastest (`peak_s`, `peak_motor`, `peak_ratio`)."""
    import numpy as np

    r = np.abs(np.atleast_2d(motor_rates)) / motor_velocity_limits()
    over = np.argwhere(r > ratio)
    if not over.size:
        return None
    (i, j), (pi, pj) = over[0], np.unravel_index(np.argmax(r), r.shape)
    return {"from_s": float(t[i]), "motor": MOTORS[j], "peak_s": float(t[pi]),
            "peak_motor": MOTORS[pj], "peak_ratio": float(r[pi, pj])}

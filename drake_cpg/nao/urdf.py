"""Writes the project's NAO model (models/nao/nao.urdf) from the facts table.

Run `python -m drake_cpg.nao.urdf` after changing the facts or the geometry below; a test checks
that the committed URDF is what this module writes.

Modelling choices (see docs/nao-model.md):
- links, joints, limits, masses and inertias are the facts table's, untouched;
- visual geometry is primitive (boxes, capsules, spheres); collision geometry is, under each
  sole, four spheres of radius SOLE_SPHERE_RADIUS at the FSR positions and four at the corners
  of the foot plate (SOLE, 160 × 88 mm), RIM_GAP higher (their contact forces make the
  foot-pressure readings), plus a torso box and a head sphere so falls look like falls;
- one actuator per motor, a voltage-limited DC motor (drake_cpg.nao.motors): its stall torque
  is the effort limit and its back-EMF the joint's damping; RHipYawPitch carries a URDF <mimic>
  of LHipYawPitch, which Drake turns into a coupler constraint on SAP plants, and no damping of
  its own (the one motor's acts through the coupler);
- each actuator has the reflected inertia of its motor's rotor, ROTOR_INERTIA × gear², which
  keeps explicit torque control stable at millisecond steps and gives the near-massless gripper
  joints a physical inertia.
"""

from __future__ import annotations

import math
import sys
from dataclasses import dataclass
from xml.sax.saxutils import quoteattr

from drake_cpg.io import atomic_write
from drake_cpg.nao.joints import COUPLED_JOINT, COUPLED_TO, FSRS, facts, model_path
from drake_cpg.nao.motors import motor_table

SOLE_SPHERE_RADIUS = 0.005  # m
# Height of the foot plate's rim above the FSRs' contact plane (m): a flat foot stands on its
# FSRs, and one tipped over its FSRs' front or rear edge by more than ≈ 2° (a side: 4–6°)
# lands on its plate's corners.
RIM_GAP = 0.001
# Rotor inertia of a NAO joint motor, kg·m², referred to the motor shaft. With the facts' gear
# reductions it reflects 4.9e-3 kg·m² at the 201:1 leg joints (the figure that drake-notes found
# to stabilise explicit torque control) and 2.1e-3 at the 131:1 ones.
ROTOR_INERTIA = 1.2e-7

WHITE = (0.93, 0.93, 0.92, 1.0)
GREY = (0.35, 0.36, 0.38, 1.0)
BLUE = (0.15, 0.35, 0.75, 1.0)
ORANGE = (0.95, 0.5, 0.1, 1.0)


@dataclass(frozen=True)
class Shape:
    """A primitive: kind is box (size), sphere (radius) or capsule (radius, length along z)."""

    kind: str
    dims: tuple[float, ...]
    xyz: tuple[float, float, float] = (0.0, 0.0, 0.0)
    rpy: tuple[float, float, float] = (0.0, 0.0, 0.0)
    color: tuple[float, float, float, float] = WHITE


_ALONG_X = (0.0, math.pi / 2, 0.0)
# The foot plate in the ankle frame; the left foot's, mirrored for the right (symmetric in y).
SOLE = Shape("box", (0.16, 0.088, 0.012), (0.02, 0.0, -0.037))


def _mirror(shapes: list[Shape]) -> list[Shape]:
    return [Shape(s.kind, s.dims, (s.xyz[0], -s.xyz[1], s.xyz[2]), s.rpy, s.color) for s in shapes]


_LEFT_VISUALS: dict[str, list[Shape]] = {
    "Pelvis": [Shape("sphere", (0.018,), color=GREY)],
    "Hip": [Shape("sphere", (0.022,), color=GREY)],
    "Thigh": [Shape("capsule", (0.029, 0.06), (0.0, 0.0, -0.05))],
    "Tibia": [Shape("capsule", (0.026, 0.065), (0.0, 0.0, -0.052)),
              Shape("sphere", (0.02,), color=GREY)],
    "AnklePitch": [Shape("sphere", (0.019,), color=GREY)],
    "_ankle": [Shape("box", (0.055, 0.05, 0.03), (0.005, 0.0, -0.022)), SOLE],
    "Shoulder": [Shape("sphere", (0.022,), color=GREY)],
    "Bicep": [Shape("capsule", (0.024, 0.07), (0.055, 0.0, 0.0), _ALONG_X)],
    "Elbow": [Shape("sphere", (0.019,), color=GREY)],
    "ForeArm": [Shape("capsule", (0.021, 0.03), (0.03, 0.0, 0.0), _ALONG_X)],
    "_wrist": [Shape("box", (0.06, 0.028, 0.045), (0.045, 0.0, 0.0)),
               Shape("sphere", (0.012,), (0.075, 0.0, -0.01), color=GREY)],
}


def _visuals() -> dict[str, list[Shape]]:
    out = {
        "torso": [Shape("box", (0.075, 0.12, 0.17), (-0.008, 0.0, 0.035)),
                  Shape("box", (0.012, 0.06, 0.06), (0.03, 0.0, 0.06), color=BLUE)],
        "Neck": [Shape("capsule", (0.014, 0.02), (0.0, 0.0, -0.012), color=GREY)],
        "Head": [Shape("sphere", (0.06,), (-0.004, 0.0, 0.055)),
                 Shape("sphere", (0.009,), (0.05871, 0.0, 0.06364), color=GREY),
                 Shape("sphere", (0.009,), (0.05071, 0.0, 0.01774), color=GREY),
                 Shape("sphere", (0.011,), (0.045, 0.028, 0.047), color=ORANGE),
                 Shape("sphere", (0.011,), (0.045, -0.028, 0.047), color=ORANGE)],
    }
    for suffix, shapes in _LEFT_VISUALS.items():
        left = f"l{suffix}" if suffix.startswith("_") else f"L{suffix}"
        right = f"r{suffix}" if suffix.startswith("_") else f"R{suffix}"
        out[left] = shapes
        out[right] = _mirror(shapes)
    return out


def _collisions() -> dict[str, list[tuple[str, Shape]]]:
    out: dict[str, list[tuple[str, Shape]]] = {
        "torso": [("torso_collision", Shape("box", (0.075, 0.12, 0.17), (-0.008, 0.0, 0.035)))],
        "Head": [("head_collision", Shape("sphere", (0.06,), (-0.004, 0.0, 0.055)))],
    }
    # A foot tipped beyond its FSRs' rectangle (100 × 50 mm) rests on its plate's corners:
    # without them a 1 N·s forward push left the walk spinning on one FSR sphere, and it fell
    # (docs/nao-model.md). A rim 0.5 mm high or flush slowed the teacher's open-loop replay
    # (0.12 m/s at 0.5 mm). Each sphere touches its plane from above.
    (length, width, _), (cx, cy, _) = SOLE.dims, SOLE.xyz
    frames = {f["name"]: f for f in facts()["frames"]}
    r = SOLE_SPHERE_RADIUS
    for fsr in FSRS:
        f = frames[f"{fsr}_frame"]
        x, y, z = f["xyz_m"]
        front, left = fsr.endswith(("FL", "FR")), fsr.endswith(("FL", "RL"))
        corner = (cx + (1 if front else -1) * (length / 2 - r),
                  cy + (1 if left else -1) * (width / 2 - r), z + r + RIM_GAP)
        out.setdefault(f["parent"], []).extend([
            (f"{fsr}_collision", Shape("sphere", (r,), (x, y, z + r))),
            (f"{fsr}_rim_collision", Shape("sphere", (r,), corner))])
    return out


def _f(v: float) -> str:
    return f"{v:.9g}"


def _vec(v) -> str:
    return " ".join(_f(x) for x in v)


def _geometry(s: Shape) -> str:
    if s.kind == "box":
        return f'<box size="{_vec(s.dims)}"/>'
    if s.kind == "sphere":
        return f'<sphere radius="{_f(s.dims[0])}"/>'
    if s.kind == "capsule":
        return f'<drake:capsule radius="{_f(s.dims[0])}" length="{_f(s.dims[1])}"/>'
    raise ValueError(f"unknown shape kind {s.kind!r}")


def _origin(s: Shape) -> str:
    return f'<origin xyz="{_vec(s.xyz)}" rpy="{_vec(s.rpy)}"/>'


def urdf_text() -> str:
    """The URDF of the NAO model, as a string."""
    data = facts()
    visuals, collisions, motors = _visuals(), _collisions(), motor_table()
    lines = [
        '<?xml version="1.0"?>',
        "<!-- Written by drake_cpg.nao.urdf from nao_h25_v50.yaml; do not edit by hand. -->",
        '<robot name="nao" xmlns:drake="http://drake.mit.edu">',
    ]
    for name, link in data["links"].items():
        ine = link["inertia_kgm2"]
        lines += [
            f"  <link name={quoteattr(name)}>",
            "    <inertial>",
            f'      <origin xyz="{_vec(link["com_m"])}" rpy="0 0 0"/>',
            f'      <mass value="{_f(link["mass_kg"])}"/>',
            f'      <inertia ixx="{_f(ine["ixx"])}" ixy="{_f(ine["ixy"])}" ixz="{_f(ine["ixz"])}"'
            f' iyy="{_f(ine["iyy"])}" iyz="{_f(ine["iyz"])}" izz="{_f(ine["izz"])}"/>',
            "    </inertial>",
        ]
        for i, s in enumerate(visuals.get(name, [])):
            lines += [
                f'    <visual name="{name}_visual{i}">',
                f"      {_origin(s)}",
                f"      <geometry>{_geometry(s)}</geometry>",
                f'      <material><color rgba="{_vec(s.color)}"/></material>',
                "    </visual>",
            ]
        for cname, s in collisions.get(name, []):
            lines += [
                f'    <collision name="{cname}">',
                f"      {_origin(s)}",
                f"      <geometry>{_geometry(s)}</geometry>",
                "    </collision>",
            ]
        lines.append("  </link>")
    for j in data["joints"]:
        motor = motors.get(j["name"])
        effort = motor.stall_torque if motor else j["effort_Nm"]
        lines += [
            f'  <joint name="{j["name"]}" type="revolute">',
            f'    <parent link="{j["parent"]}"/>',
            f'    <child link="{j["child"]}"/>',
            f'    <origin xyz="{_vec(j["xyz_m"])}" rpy="{_vec(j["rpy_rad"])}"/>',
            f'    <axis xyz="{_vec(j["axis"])}"/>',
            f'    <limit lower="{_f(j["lower_rad"])}" upper="{_f(j["upper_rad"])}"'
            f' effort="{_f(effort)}" velocity="{_f(j["velocity_rad_s"])}"/>',
        ]
        if motor:
            lines.append(f'    <dynamics damping="{_f(motor.damping)}"/>')
        if j["name"] == COUPLED_JOINT:
            assert j.get("mimics") == COUPLED_TO
            lines.append(f'    <mimic joint="{COUPLED_TO}" multiplier="1" offset="0"/>')
        lines.append("  </joint>")
    for name, (link, xyz, rpy) in _frames_on_links(data).items():
        lines.append(f'  <frame name="{name}" link="{link}" xyz="{_vec(xyz)}" rpy="{_vec(rpy)}"/>')
    for j in _motor_joints(data):
        lines += [
            f'  <transmission name="{j["name"]}_transmission">',
            "    <type>transmission_interface/SimpleTransmission</type>",
            f'    <joint name="{j["name"]}">',
            "      <hardwareInterface>EffortJointInterface</hardwareInterface>",
            "    </joint>",
            f'    <actuator name="{j["name"]}">',
            f'      <drake:rotor_inertia value="{_f(ROTOR_INERTIA)}"/>',
            f'      <drake:gear_ratio value="{_f(j["gear_reduction"])}"/>',
            "    </actuator>",
            "  </transmission>",
        ]
    lines.append("</robot>")
    return "\n".join(lines) + "\n"


def _frames_on_links(data: dict) -> dict[str, tuple[str, tuple, tuple]]:
    """Sensor frames re-expressed on their link: URDF frames hang from links, while the facts
    hang the cameras' optical frames from the camera frames."""
    from pydrake.math import RigidTransform, RollPitchYaw

    frames = {f["name"]: f for f in data["frames"]}

    def on_link(name: str) -> tuple[str, RigidTransform]:
        f = frames[name]
        X = RigidTransform(RollPitchYaw(f["rpy_rad"]), f["xyz_m"])
        if f["parent"] in frames:
            link, X_LP = on_link(f["parent"])
            return link, X_LP @ X
        return f["parent"], X

    out = {}
    for name in frames:
        link, X = on_link(name)
        out[name] = (link, tuple(X.translation()), tuple(RollPitchYaw(X.rotation()).vector()))
    return out


def _motor_joints(data: dict) -> list[dict]:
    """Joints with a motor, in the project's motor order (drake_cpg.nao.joints.MOTORS)."""
    from drake_cpg.nao.joints import MOTORS

    by_name = {j["name"]: j for j in data["joints"]}
    return [by_name[m] for m in MOTORS]


def main() -> int:
    path = model_path()
    atomic_write(path, urdf_text())
    print(f"wrote {path}")
    return 0


if __name__ == "__main__":
    sys.exit(main())

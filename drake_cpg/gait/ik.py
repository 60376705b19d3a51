"""Whole-body inverse kinematics of the NAO: Newton's method on the project's own plant.

Per frame, unknowns: the torso's spatial displacement (6: rotation vector and translation, world
frame) and the eleven leg joints, the two HipYawPitch joints being one variable (one motor drives
both; their Jacobian columns are summed). Tasks, 17 equations, square:

    c(q) − c*                          whole-body CoM (3)
    log(R*_F R_F(q)ᵀ), p*_F − p_F(q)   each sole F pose (2 × 6)
    (R_T(q) e_z)_{x, y}                torso roll and pitch level (2); its yaw is free

    J Δ = −r,  Δ ↦ q (rotation vector applied to the torso's orientation, angles added),

iterated from the previous frame's solution until |r|∞ < NEWTON_TOL. Arms and head are set
beforehand (they move the CoM, so the legs compensate them).
"""

from __future__ import annotations

from dataclasses import dataclass

import numpy as np
from pydrake.common.eigen_geometry import AngleAxis, Quaternion
from pydrake.math import RigidTransform, RollPitchYaw, RotationMatrix
from pydrake.multibody.tree import JacobianWrtVariable
from pydrake.systems.framework import DiagramBuilder

from drake_cpg.nao.joints import COUPLED_JOINT, COUPLED_TO, JOINTS, MOTORS, SOLES, TORSO
from drake_cpg.nao.world import AddNao

LEG_JOINTS: tuple[str, ...] = tuple(
    j for j in JOINTS if any(p in j for p in ("Hip", "Knee", "Ankle")) and j != COUPLED_JOINT)
TASKS: tuple[str, ...] = ("CoM", "l_sole", "r_sole", "torso level")
_TASK_ROWS = (slice(0, 3), slice(3, 9), slice(9, 15), slice(15, 17))
NEWTON_TOL = 1e-10  # |r|∞ to stop iterating (m, rad)
MAX_ITERATIONS = 15


@dataclass
class IkFrame:
    """Targets of one frame (world frame, m and rad)."""

    com: np.ndarray  # (3,)
    soles: tuple[RigidTransform, RigidTransform]  # left, right


class NaoIk:
    """Newton IK on a kinematic copy of the simulated NAO (same model, same default pose)."""

    def __init__(self):
        nao = AddNao(DiagramBuilder())
        self.plant, self.model = nao.plant, nao.model
        self.context = self.plant.CreateDefaultContext()
        p = self.plant
        self._world = p.world_frame()
        self._soles = [p.GetFrameByName(s, self.model) for s in SOLES]
        self.torso = p.GetBodyByName(TORSO, self.model)
        joint = {n: p.GetJointByName(n, self.model) for n in JOINTS}
        self.q_index = np.array([joint[n].position_start() for n in JOINTS])  # JOINTS → q
        v_leg = [joint[n].velocity_start() for n in LEG_JOINTS]
        self._q_leg = np.array([joint[n].position_start() for n in LEG_JOINTS])
        self._q_coupled = joint[COUPLED_JOINT].position_start()
        self._leader = LEG_JOINTS.index(COUPLED_TO)
        # Floating base: q = [quaternion wxyz, position], v = [ω_W, v_W] (their indices).
        self._q_base = self.torso.floating_positions_start()
        self.base_velocities = self.torso.floating_velocities_start_in_v() + np.arange(6)
        self._v_leg = np.array(v_leg)
        self._v_coupled = joint[COUPLED_JOINT].velocity_start()
        self.motor_velocities = np.array(  # MOTORS → v
            [joint[n].velocity_start() for n in MOTORS])

    def default_positions(self) -> np.ndarray:
        return self.plant.GetDefaultPositions()

    def residual_and_jacobian(self, q: np.ndarray, frame: IkFrame
                              ) -> tuple[np.ndarray, np.ndarray]:
        p, ctx, wv = self.plant, self.context, JacobianWrtVariable.kV
        p.SetPositions(ctx, q)
        r = np.empty(17)
        J = np.zeros((17, p.num_velocities()))
        r[:3] = p.CalcCenterOfMassPositionInWorld(ctx, [self.model]) - frame.com
        J[:3] = p.CalcJacobianCenterOfMassTranslationalVelocity(ctx, [self.model], wv,
                                                                  self._world, self._world)
        for i, (sole, target) in enumerate(zip(self._soles, frame.soles, strict=True)):
            X = p.CalcRelativeTransform(ctx, self._world, sole)
            rows = slice(3 + 6 * i, 9 + 6 * i)
            # Error as current − target: rotation vector of R_F R*ᵀ, then the position gap.
            aa = AngleAxis((X.rotation() @ target.rotation().inverse()).matrix())
            r[rows] = np.concatenate([aa.angle() * aa.axis(),
                                      X.translation() - target.translation()])
            J[rows] = p.CalcJacobianSpatialVelocity(ctx, wv, sole, np.zeros(3), self._world,
                                                    self._world)
        z = p.EvalBodyPoseInWorld(ctx, self.torso).rotation().col(2)
        r[15:] = z[:2]
        # ż = ω × z; the torso's ω is the floating base's first three velocities.
        J[15:, self.base_velocities[:3]] = -_skew(z)[:2]
        cols = np.concatenate([self.base_velocities, self._v_leg])
        Jr = J[:, cols]
        Jr[:, 6 + self._leader] += J[:, self._v_coupled]  # one HipYawPitch variable
        return r, Jr

    def apply(self, q: np.ndarray, delta: np.ndarray) -> np.ndarray:
        """q displaced by delta (17,): torso rotation vector and translation (world), legs."""
        q = q.copy()
        b = self._q_base
        R = RotationMatrix(Quaternion(q[b:b + 4] / np.linalg.norm(q[b:b + 4])))
        angle = np.linalg.norm(delta[:3])
        if angle > 0:
            R = RotationMatrix(AngleAxis(angle, delta[:3] / angle)) @ R
        q[b:b + 4] = R.ToQuaternion().wxyz()
        q[b + 4:b + 7] += delta[3:6]
        q[self._q_leg] += delta[6:]
        q[self._q_coupled] = q[self._q_leg[self._leader]]
        return q

    def solve(self, q0: np.ndarray, frame: IkFrame) -> tuple[np.ndarray, np.ndarray]:
        """(q, residual (17,)) by Newton from q0."""
        q = q0
        for _ in range(MAX_ITERATIONS):
            r, J = self.residual_and_jacobian(q, frame)
            if np.abs(r).max() < NEWTON_TOL:
                break
            try:
                delta = np.linalg.solve(J, -r)
            except np.linalg.LinAlgError:  # singular (a straight knee): least squares
                delta = np.linalg.lstsq(J, -r, rcond=None)[0]
            q = self.apply(q, np.clip(delta, -0.2, 0.2))
        else:
            r, _ = self.residual_and_jacobian(q, frame)
        return q, r


def task_errors(residual: np.ndarray) -> dict[str, float]:
    """Largest |error| per task (m or rad) of a residual."""
    return {name: float(np.abs(residual[rows]).max())
            for name, rows in zip(TASKS, _TASK_ROWS, strict=True)}


def sole_pose(position: np.ndarray, yaw: float) -> RigidTransform:
    """A sole frame lying flat at `position`, heading `yaw`."""
    return RigidTransform(RollPitchYaw(0.0, 0.0, yaw), position)


def _skew(v: np.ndarray) -> np.ndarray:
    return np.array([[0, -v[2], v[1]], [v[2], 0, -v[0]], [-v[1], v[0], 0]])

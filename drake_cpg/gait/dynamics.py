"""The whole-body dynamics of a planned walk: its multibody ZMP, and the torques and motor
commands its joints need.

The cart-table model plans the CoM alone; the swing leg's and the arms' momentum move the real
ZMP away from it, the more the quicker the steps. Given the plan's positions q(t) (sampled
every Δt), velocities and accelerations come from a clamped cubic spline through them
(qdot mapped to v by the plant), and MultibodyPlant's inverse dynamics gives the generalized
force the motion needs, τ_id = M(q)v̇ + C(q, v)v − τ_g(q). Its six floating-base rows are the
wrench the ground must supply (torque about the torso origin and force, world frame):

    ZMP:  p_x = −τ_O,y / f_z,   p_y = τ_O,x / f_z,   τ_O = τ_base + p_torso × f

(Kajita et al., "Biped walking pattern generation by using preview control of zero-moment
point", ICRA 2003, doi:10.1109/ROBOT.2003.1241826, §IV: this multibody ZMP fed back through a
second preview stage corrects the CoM; `drake_cpg.gait.teacher` does that.)

The joint torques follow once that wrench is shared between the soles on the ground: the one
stance sole takes all of it; in double support the soles share it in proportion to how near
the ZMP is to each (the weighted least-norm split, weights the shares). A motor turning at ω
must be commanded u = τ + b·ω (b its back-EMF damping) and saturates at its stall torque
(docs/nao-model.md, "Motors"): `motor_load` = |u| / τ_stall > 1 is a plan the motor cannot
follow, and feedback needs what is left below 1.

`servo_offsets` is what the joint servos (the LLJ's PID) need on top of the plan to give those
torques while tracking it exactly: with the joint on its plan, the servo's error is the offset
δ, its integral torque s follows ṡ = ki·δ, and its torque kp·δ + kd·δ̇ + s must be the plan's τ:

    kd·δ̇ = τ − s − kp·δ,   ṡ = ki·δ,   δ(0) = 0,  s(0) = τ(0)

(a stable linear filter of τ: roots of kd·λ² + kp·λ + ki). Commanding the plan plus δ cancels
the servos' compliance: under single-support loads the stance hip roll alone gives way by
τ/kp ≈ 0.03 rad at kp = 100, enough to move the CoM 6 mm towards the swing foot.
"""

from __future__ import annotations

from dataclasses import dataclass

import numpy as np
from pydrake.multibody.tree import JacobianWrtVariable, MultibodyForces
from scipy.interpolate import CubicSpline
from scipy.signal import cont2discrete

from drake_cpg.gait.ik import NaoIk
from drake_cpg.nao.joints import COUPLED_JOINT, COUPLED_TO, MOTORS, SOLES
from drake_cpg.nao.motors import back_emf_damping, stall_torques

# A sole lower than this (m) above the ground is on it.
ON_GROUND_M = 1e-6


@dataclass
class PlanDynamics:
    """The dynamics of a plan at its samples (M of them)."""

    zmp: np.ndarray  # (M, 2) m, multibody ZMP (world)
    torques: np.ndarray  # (M, 25) N·m, motor joint torques, MOTORS order (HipYawPitch: both)
    rates: np.ndarray  # (M, 25) rad/s, motor joint speeds
    commands: np.ndarray  # (M, 25) N·m, motor commands u = τ + b·ω
    sole_cop: np.ndarray  # (M, 2, 2) m, each loaded sole's centre of pressure in its own
    #                       frame (x forward, y left); NaN where it carries < 1 N
    sole_force: np.ndarray  # (M, 2) N, each sole's normal force

    @property
    def motor_load(self) -> np.ndarray:
        """(M, 25) |u| / τ_stall: the share of each motor's voltage the plan takes."""
        return np.abs(self.commands) / stall_torques()


def _velocities(ik: NaoIk, t: np.ndarray, positions: np.ndarray
                ) -> tuple[np.ndarray, np.ndarray]:
    """(v, v̇) (M, nv) from plant positions (M, nq) through a clamped cubic spline."""
    p, ctx = ik.plant, ik.context
    qdot = CubicSpline(t, positions, bc_type="clamped")(t, 1)
    v = np.empty((len(t), p.num_velocities()))
    for i in range(len(t)):
        p.SetPositions(ctx, positions[i])
        v[i] = p.MapQDotToVelocity(ctx, qdot[i])
    return v, CubicSpline(t, v, bc_type="clamped")(t, 1)


def multibody_zmp(ik: NaoIk, t: np.ndarray, positions: np.ndarray) -> np.ndarray:
    """(M, 2) ZMP (m, world) of the whole-body motion through plant positions (M, nq) at t."""
    return _dynamics(ik, t, positions, None)[0]


def plan_dynamics(ik: NaoIk, t: np.ndarray, positions: np.ndarray,
                  feet: np.ndarray) -> PlanDynamics:
    """The module docstring's quantities for plant positions (M, nq) at times t, the soles on
    the ground where their planned positions feet (M, 2, 3) (left, right, m) are lower than
    ON_GROUND_M."""
    zmp, rest = _dynamics(ik, t, positions, feet)
    torques, rates, cop, force = rest
    return PlanDynamics(zmp=zmp, torques=torques, rates=rates,
                        commands=torques + back_emf_damping() * rates, sole_cop=cop,
                        sole_force=force)


def servo_offsets(torques: np.ndarray, dt: float, kp, kd, ki) -> tuple[np.ndarray, np.ndarray]:
    """(δ, δ̇) (M, n): the offsets (rad, rad/s) by which servos of gains kp, kd, ki (n,) must
    lead a plan whose joints need `torques` (M, n) (N·m), sampled every dt, to track it
    (module docstring). Exact for torques held over each sample."""
    kp, kd, ki = (np.broadcast_to(np.asarray(g, dtype=float), torques.shape[1:]) for g in
                  (kp, kd, ki))
    delta, rate = np.zeros_like(torques), np.zeros_like(torques)
    for j in range(torques.shape[1]):
        A = np.array([[-kp[j] / kd[j], -1.0 / kd[j]], [ki[j], 0.0]])
        B = np.array([[1.0 / kd[j]], [0.0]])
        Ad, Bd, *_ = cont2discrete((A, B, np.eye(2), np.zeros((2, 1))), dt)
        x = np.array([0.0, torques[0, j]])
        for i, tau in enumerate(torques[:, j]):
            delta[i, j] = x[0]
            rate[i, j] = (tau - x[1] - kp[j] * x[0]) / kd[j]
            x = Ad @ x + Bd[:, 0] * tau
    return delta, rate


def _dynamics(ik: NaoIk, t, positions, feet):
    p, ctx, world = ik.plant, ik.context, ik.plant.world_frame()
    v, vdot = _velocities(ik, t, positions)
    forces = MultibodyForces(p)
    base = ik.base_velocities
    m = len(t)
    zmp = np.empty((m, 2))
    joints = feet is not None
    if joints:
        soles = [p.GetFrameByName(s, ik.model) for s in SOLES]
        v_motor = ik.motor_velocities
        v_coupled = p.GetJointByName(COUPLED_JOINT, ik.model).velocity_start()
        coupled_to = MOTORS.index(COUPLED_TO)
        torques, rates = np.empty((m, len(MOTORS))), v[:, v_motor]
        cop, force = np.full((m, 2, 2), np.nan), np.zeros((m, 2))
    for i in range(m):
        p.SetPositions(ctx, positions[i])
        p.SetVelocities(ctx, v[i])
        tau = p.CalcInverseDynamics(ctx, vdot[i], forces) - p.CalcGravityGeneralizedForces(ctx)
        torque, f = tau[base[:3]], tau[base[3:]]
        torque_o = torque + np.cross(p.EvalBodyPoseInWorld(ctx, ik.torso).translation(), f)
        zmp[i] = (-torque_o[1] / f[2], torque_o[0] / f[2])
        if not joints:
            continue
        on = [s for s in range(2) if feet[i, s, 2] < ON_GROUND_M]
        J = np.vstack([p.CalcJacobianSpatialVelocity(ctx, JacobianWrtVariable.kV, soles[s],
                                                     np.zeros(3), world, world) for s in on])
        share = np.repeat(_shares(zmp[i], feet[i, on, :2]), 6)
        A = J[:, base].T  # the soles' wrenches (world, at the sole origins) → the base's
        wrench = share * (A.T @ np.linalg.solve((A * share) @ A.T, tau[base]))
        joint_tau = tau - J.T @ wrench
        torques[i] = joint_tau[v_motor]
        torques[i, coupled_to] += joint_tau[v_coupled]  # one motor drives both
        for n, s in enumerate(on):
            R = p.CalcRelativeTransform(ctx, world, soles[s]).rotation().matrix()
            moment, push = R.T @ wrench[6 * n:6 * n + 3], R.T @ wrench[6 * n + 3:6 * n + 6]
            force[i, s] = push[2]
            if push[2] >= 1.0:
                cop[i, s] = (-moment[1] / push[2], moment[0] / push[2])
    if not joints:
        return zmp, None
    return zmp, (torques, rates, cop, force)


def _shares(zmp: np.ndarray, soles: np.ndarray) -> np.ndarray:
    """Load shares (n,) of the n (1 or 2) soles at (n, 2) on the ground: by the ZMP's place
    between two of them (nearer, more), never below 5 %."""
    if len(soles) == 1:
        return np.ones(1)
    gap = soles[1] - soles[0]
    along = np.clip(np.dot(zmp - soles[0], gap) / np.dot(gap, gap), 0.05, 0.95)
    return np.array([1.0 - along, along])

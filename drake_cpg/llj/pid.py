"""LLJ — the Low Level Joint layer: one PID per motor, within NAO's motor limits.

    e = q_d − q,   ė = v_d − v
    u = kp·e + kd·ė + s,          u_sat = clip(u, ±τ_max)
    ṡ = ki·e + k_aw·(u_sat − u)   (integral torque s, N·m, with back-calculation anti-windup)

Two ways to run it, chosen by measurement (docs/llj.md):
- "implicit_pd" (default, discrete plants): P and D are the plant's implicit PD controllers
  (JointActuator gains + the plant's desired-state port), which SAP integrates implicitly and so
  stay stable with NAO's light, stiff joints at kd = 5; this system adds the integral s as a
  feed-forward torque. SAP clamps the sum to the motors' effort limits.
- "explicit": this system outputs the whole saturated PID torque. Used on continuous plants
  (linearisation, stability analysis) and wherever the loop must be one differentiable system.
In both, a motor already past its velocity limit gets no torque that would speed it up further.
"""

# No `from __future__ import annotations` here: yaml_load_typed reads the dataclasses' field
# types at run time, and string annotations would hide them.


from dataclasses import dataclass, field

import numpy as np
from pydrake.autodiffutils import AutoDiffXd
from pydrake.systems.framework import LeafSystem_
from pydrake.systems.scalar_conversion import TemplateSystem

from drake_cpg.errors import InputError
from drake_cpg.io import require_finite
from drake_cpg.nao.joints import MOTORS

MODES = ("implicit_pd", "explicit")


@dataclass
class PidGains:
    kp: float = 100.0  # proportional gain, N·m/rad
    kd: float = 5.0  # derivative gain, N·m·s/rad
    ki: float = 50.0  # integral gain, N·m/(rad·s)


@dataclass
class LljConfig:
    """Joint PID gains by limb, with per-motor overrides (MOTORS names)."""

    # "implicit_pd" or "explicit" (see the module docstring).
    mode: str = "implicit_pd"
    legs: PidGains = field(default_factory=PidGains)
    arms: PidGains = field(default_factory=lambda: PidGains(kp=30.0, kd=1.0, ki=10.0))
    head: PidGains = field(default_factory=lambda: PidGains(kp=20.0, kd=1.0, ki=5.0))
    overrides: dict[str, PidGains] = field(default_factory=dict)
    # Back-calculation anti-windup rate k_aw, 1/s: how fast the integral bleeds off while the
    # output is saturated.
    anti_windup_rate: float = 20.0

    def validate(self) -> None:
        if self.mode not in MODES:
            raise InputError(f"llj.mode must be one of {', '.join(MODES)}, got {self.mode!r}")
        unknown = sorted(set(self.overrides) - set(MOTORS))
        if unknown:
            raise InputError(f"llj.overrides: unknown motor(s) {', '.join(unknown)}")
        for name, g in [("legs", self.legs), ("arms", self.arms), ("head", self.head),
                        *self.overrides.items()]:
            for k in ("kp", "kd", "ki"):
                require_finite(f"llj.{name}.{k}", getattr(g, k), nonnegative=True)
        require_finite("llj.anti_windup_rate", self.anti_windup_rate, nonnegative=True)

    def gains(self) -> tuple[np.ndarray, np.ndarray, np.ndarray]:
        """(kp, kd, ki), each (25,) in MOTORS order."""
        self.validate()
        rows = [self.overrides.get(m) or self._limb(m) for m in MOTORS]
        return tuple(np.array([getattr(g, k) for g in rows]) for k in ("kp", "kd", "ki"))

    def _limb(self, motor: str) -> PidGains:
        if motor.startswith("Head"):
            return self.head
        if any(p in motor for p in ("Hip", "Knee", "Ankle")):
            return self.legs
        return self.arms


def saturate(u, limit):
    """clip(u, −limit, limit); minimum/maximum are several times faster than np.clip on
    25-vectors and work on AutoDiffXd arrays too."""
    return np.minimum(np.maximum(u, -limit), limit)


def pid_torque(e, edot, s, kp, kd, tau_max):
    """Unsaturated and saturated PID torque (N·m) for errors e (rad), ė (rad/s), integral s."""
    u = kp * e + kd * edot + s
    return u, saturate(u, tau_max)


def velocity_cut(u, v, v_max):
    """Zeroes torque that would further accelerate a motor already past its velocity limit."""
    return np.where((np.abs(v) > v_max) & (u * v > 0), 0.0 * u, u)


@TemplateSystem.define("JointPid_", T_list=(float, AutoDiffXd))
def JointPid_(T):
    class Impl(LeafSystem_[T]):
        """One PID per motor (n motors, MOTORS order on the NAO).

        Input  desired_state (2n): desired angles (rad) then desired rates (rad/s).
        Input  estimated_state (2n): encoder angles (rad) then rates (rad/s).
        Output control (n, N·m): "explicit": the saturated PID torque; "implicit_pd": the
               integral torque s only (the plant adds its implicit P and D and clamps the sum).
        State  s (n, N·m): the integral torque.
        """

        def _construct(self, kp, kd, ki, effort_limits, velocity_limits, mode="implicit_pd",
                       anti_windup_rate=20.0, converter=None):
            super().__init__(converter)
            if mode not in MODES:
                raise InputError(f"JointPid mode must be one of {MODES}, got {mode!r}")
            arrays = [np.asarray(a, dtype=float).ravel()
                      for a in (kp, kd, ki, effort_limits, velocity_limits)]
            n = arrays[0].size
            if any(a.size != n for a in arrays):
                raise InputError("JointPid gains and limits must all have one entry per motor")
            self._kp, self._kd, self._ki, self._tau_max, self._v_max = arrays
            self._mode = mode
            self._k_aw = float(anti_windup_rate) * (self._ki > 0)
            self._n = n
            self.desired_state_input = self.DeclareVectorInputPort("desired_state", 2 * n)
            self.estimated_state_input = self.DeclareVectorInputPort("estimated_state", 2 * n)
            self.DeclareContinuousState(n)
            self.control_output = self.DeclareVectorOutputPort(
                "control", n, self.CalcControl,
                {self.all_input_ports_ticket(), self.all_state_ticket()})

        def _construct_copy(self, other, converter=None):
            Impl._construct(self, other._kp, other._kd, other._ki, other._tau_max, other._v_max,
                            other._mode, 0.0, converter=converter)
            self._k_aw = other._k_aw

        @property
        def num_motors(self) -> int:
            return self._n

        @property
        def mode(self) -> str:
            return self._mode

        def _terms(self, context):
            """Position error, integral, joint rates, PID torque and its saturation."""
            n = self._n
            xd = self.desired_state_input.Eval(context)
            x = self.estimated_state_input.Eval(context)
            s = context.get_continuous_state_vector().CopyToVector()
            e = xd[:n] - x[:n]
            u, u_sat = pid_torque(e, xd[n:] - x[n:], s, self._kp, self._kd, self._tau_max)
            return e, s, x[n:], u, u_sat

        def DoCalcTimeDerivatives(self, context, derivatives):
            e, _, _, u, u_sat = self._terms(context)
            derivatives.get_mutable_vector().SetFromVector(
                self._ki * e + self._k_aw * (u_sat - u))

        def CalcControl(self, context, output):
            if self._mode == "explicit":
                _, _, v, _, out = self._terms(context)
            else:  # the plant adds P and D; only the integral is ours
                v = self.estimated_state_input.Eval(context)[self._n:]
                out = saturate(context.get_continuous_state_vector().CopyToVector(),
                               self._tau_max)
            output.SetFromVector(velocity_cut(out, v, self._v_max))

    return Impl


JointPid = JointPid_[None]

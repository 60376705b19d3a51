"""The CPG layer of the walking controller: a learned LCPGNN set driving all 25 motors from one
shared rhythm, modulated by the MLR's policy vector, with gyro and foot-pressure feedback.

One network per motor (named as the motor; a motor that does not move in the taught gait has
a network of zero amplitude), plus networks that are not motors:

- `turn:<motor>`: that motor's trajectory on the taught left arc minus the straight one (at
  least `turn:LHipYawPitch`, the turning motor; the hip pitch and roll joints that compensate
  its tilted axis change as much). The policy's `turn` scales these patterns. A negative turn
  plays the mirror arc: each motor takes its mirror motor's pattern (left ↔ right; roll and yaw
  change sign) half a gait cycle later, and harmonic k of a pattern shifted by π is multiplied
  by (−1)^k.
- `load_balance`: the taught (f_L − f_R)/(f_L + f_R), the weight carried by the left minus the
  right sole, over the cycle: the layer's expectation of what the feet will feel.

Motor targets (rad), with Q_j the output of network j at oscillation scale s_j (network.py),
ramp ρ(t) = smoothstep(t / onset) the gait onset, T_m the turn pattern of motor m and m' its
mirror motor with sign σ_m:

    q_m = Q_m(s_m ρ) + posture_m + turn⁺ ρ T_m(θ) + turn⁻ ρ σ_m T_m'(θ + π) + feedback_m
    s = step_amplitude (hip, knee, ankle pitch), lateral_sway (hip and ankle roll),
        arm_swing (arms), 1 otherwise
    posture: torso_pitch on both hip pitches; knee_bend on the knees, −½ of it on hip and
             ankle pitch (the feet stay parallel to the torso)

Feedback pathways (switchable, gains from the policy vector):

    gyro → posture:   Δ ankle pitch = k_pitch ω_y,   Δ ankle roll = k_roll ω_x
    gyro → heading:   ψ' = ω_z − ρ ω_cmd,   turn ← turn − k_heading ψ
    feet → rhythm:    ω₀ ← ω₀ + k_phase (c − ĉ(θ)) ∂ĉ/∂θ,   c = measured load balance

The last line is gradient descent of the rhythm's phase on ½(c − ĉ(θ))²: the rhythm is pulled
towards the phase at which the expected foot loading matches the measured one (entrainment by
contact, in the spirit of phase resetting). It is off while neither foot carries weight.
"""

import math
from dataclasses import dataclass

import numpy as np
from pydrake.autodiffutils import AutoDiffXd
from pydrake.common.value import AbstractValue
from pydrake.systems.framework import BasicVector_, LeafSystem_, ValueProducer
from pydrake.systems.scalar_conversion import TemplateSystem

from drake_cpg.cpg import network
from drake_cpg.cpg.oneuron import phase
from drake_cpg.errors import InputError
from drake_cpg.mlr.policy import NAMES as POLICY_NAMES
from drake_cpg.nao.joints import MOTORS

TURN_PREFIX = "turn:"
TURN_MOTOR = "LHipYawPitch"  # the motor that turns; its pattern must be taught
LOAD_NETWORK = "load_balance"
SAGITTAL = ("LHipPitch", "LKneePitch", "LAnklePitch", "RHipPitch", "RKneePitch", "RAnklePitch")
ROLL = ("LHipRoll", "LAnkleRoll", "RHipRoll", "RAnkleRoll")
ARMS = tuple(m for m in MOTORS if m[1:].startswith(("Shoulder", "Elbow", "Wrist", "Hand")))
MIN_LOAD_N = 5.0  # below this total sole force the feet tell nothing about the phase
P = {name: i for i, name in enumerate(POLICY_NAMES)}


def mirror(motor: str) -> tuple[str, float]:
    """The motor that mirrors `motor` across the sagittal plane, and the sign that maps its
    angle: roll and yaw axes flip, pitch axes do not. HipYawPitch is one motor for both legs
    and mirrors onto itself."""
    if motor.endswith("HipYawPitch") or motor[0] not in "LR":
        return motor, 1.0
    other = ("R" if motor[0] == "L" else "L") + motor[1:]
    flips = ("Roll", "Yaw")
    return other, (-1.0 if any(f in motor for f in flips) else 1.0)


def smoothstep(u):
    u = min(max(u, 0.0), 1.0)
    return u * u * (3.0 - 2.0 * u)


@dataclass
class LayerStructure:
    """Index arrays that turn a network set into motor targets (built once per system)."""

    motor_network: np.ndarray  # (25,) network index of each motor
    turn_left: np.ndarray  # (25,) network index of each motor's turn pattern, −1 for none
    turn_right: np.ndarray  # (25,) network index of its mirror motor's pattern, −1 for none
    turn_sign: np.ndarray  # (25,) sign applied to the mirror pattern
    load: int  # network index of the expected load balance
    scale_class: np.ndarray  # (M,) 0 none, 1 sagittal, 2 roll, 3 arms
    neuron_sign: np.ndarray  # (K,) (−1)^R_i: the half-cycle shift of each harmonic
    hip_pitch: np.ndarray  # motor indices
    knee: np.ndarray
    ankle_pitch: np.ndarray
    ankle_roll: np.ndarray


def layer_structure(net: network.LcpgnnSet) -> LayerStructure:
    names = net.names
    missing = [m for m in (*MOTORS, TURN_PREFIX + TURN_MOTOR, LOAD_NETWORK) if m not in names]
    if missing:
        raise InputError(f"the CPG network set lacks network(s) {', '.join(missing)}")
    turned = [n[len(TURN_PREFIX):] for n in names if n.startswith(TURN_PREFIX)]
    unknown = [m for m in turned if m not in MOTORS]
    if unknown:
        raise InputError(f"turn networks for unknown motor(s) {', '.join(unknown)}")
    lonely = [m for m in turned if mirror(m)[0] not in turned]
    if lonely:
        raise InputError(f"turn network(s) without their mirror motor's: {', '.join(lonely)}")

    def turn_index(motor):
        name = TURN_PREFIX + motor
        return names.index(name) if name in names else -1
    ratios = np.array([u.ratio for n in net.networks for u in n.neurons])
    if np.any(np.abs(ratios - np.round(ratios)) > 1e-9):
        raise InputError("the CPG layer needs integer frequency ratios (a two-stage network)")
    cls = np.zeros(len(names), dtype=int)
    for group, k in ((SAGITTAL, 1), (ROLL, 2), (ARMS, 3)):
        cls[[names.index(m) for m in group]] = k

    def motors(*joints):
        return np.array([MOTORS.index(j) for j in joints])

    return LayerStructure(
        motor_network=np.array([names.index(m) for m in MOTORS]),
        turn_left=np.array([turn_index(m) for m in MOTORS]),
        turn_right=np.array([turn_index(mirror(m)[0]) for m in MOTORS]),
        turn_sign=np.array([mirror(m)[1] for m in MOTORS]),
        load=names.index(LOAD_NETWORK), scale_class=cls,
        neuron_sign=np.where(np.round(ratios).astype(int) % 2 == 0, 1.0, -1.0),
        hip_pitch=motors("LHipPitch", "RHipPitch"), knee=motors("LKneePitch", "RKneePitch"),
        ankle_pitch=motors("LAnklePitch", "RAnklePitch"),
        ankle_roll=motors("LAnkleRoll", "RAnkleRoll"),
    )


@TemplateSystem.define("CpgLayer_", T_list=(float, AutoDiffXd))
def CpgLayer_(T):

    class Impl(LeafSystem_[T]):
        """The LCPGNN set as the walking CPG layer (see the module docstring).

        Input  policy (11): the policy vector (drake_cpg.mlr.policy, table of names and units).
        Input  gyro (3, rad/s): torso angular velocity (IMU gyro frame).
        Input  foot_forces (2, N): total normal force on the left and right sole.
        Input  yaw_rate_command (1, rad/s): the yaw rate the path asks for (curvature × speed).
        Output desired_state (50): motor targets (rad) then their rates (rad/s), MOTORS order.
        Output rhythm_phase (1, rad): phase of the rhythm (network 0's first neuron).
        State  [x (K), y (K), ψ]: the o-neurons, then the integrated heading error (rad).
        """

        def _construct(self, network_set: network.LcpgnnSet, feedback: bool = True,
                       onset_s: float = 1.0, converter=None):
            LeafSystem_[T].__init__(self, converter)
            self.network_set = network.validate(network_set)
            self.feedback = bool(feedback)
            self.onset_s = float(onset_s)
            if not (math.isfinite(self.onset_s) and self.onset_s >= 0):
                raise InputError(f"onset must be >= 0 s, got {onset_s!r}")
            self.arrays = a = network.arrays(network_set)
            self.structure = st = layer_structure(network_set)
            K = a.num_neurons
            sqrt_mu = math.sqrt(network_set.oscillator.mu)
            # Output weights: wave_j = Σ_i W_ji x_i is network j's oscillating part.
            self._W = a.membership * a.amplitude / sqrt_mu
            # Turn patterns per motor: (25, K) weights and (25,) offsets, left and mirrored.
            has_l, has_r = st.turn_left >= 0, st.turn_right >= 0
            turn_l = np.where(has_l[:, None], self._W[st.turn_left], 0.0)
            self._turn_l_off = np.where(has_l, a.offset[st.turn_left], 0.0)
            turn_r = np.where(has_r[:, None], self._W[st.turn_right] * st.neuron_sign,
                              0.0) * st.turn_sign[:, None]
            self._turn_r_off = np.where(has_r, a.offset[st.turn_right], 0.0) * st.turn_sign
            self._load_w = self._W[st.load]
            # One product gives every wave and its rate: rows [motor waves; left turn; right
            # turn] against the columns [x, ẋ].
            self._readout = np.vstack([self._W[st.motor_network], turn_l, turn_r])
            # On the cycle x_i = √μ cos(R_i θ − φ_i): ∂x_i/∂θ = −R_i y_i.
            self._load_slope_w = -self._load_w * a.ratio
            self.policy_input = self.DeclareVectorInputPort("policy", len(POLICY_NAMES))
            self.gyro_input = self.DeclareVectorInputPort("gyro", 3)
            self.foot_forces_input = self.DeclareVectorInputPort("foot_forces", 2)
            self.yaw_rate_command_input = self.DeclareVectorInputPort("yaw_rate_command", 1)
            self.DeclareContinuousState(BasicVector_[T](
                np.concatenate([network.locked_state(network_set), [0.0]])))
            # Derivatives and the rate output share the right-hand side of one context.
            self._rhs_cache = self.DeclareCacheEntry(
                "network_rhs", ValueProducer(allocate=lambda: AbstractValue.Make(np.zeros(2 * K)),
                                             calc=self._calc_rhs),
                {self.all_input_ports_ticket(), self.all_state_ticket(), self.time_ticket()})
            self.desired_state_output = self.DeclareVectorOutputPort(
                "desired_state", 2 * len(MOTORS), self.CalcDesiredState,
                {self.all_input_ports_ticket(), self.all_state_ticket(), self.time_ticket()})
            self.rhythm_phase_output = self.DeclareVectorOutputPort(
                "rhythm_phase", 1, self.CalcPhase, {self.all_state_ticket()})

        def _construct_copy(self, other, converter=None):
            Impl._construct(self, other.network_set, other.feedback, other.onset_s,
                            converter=converter)

        # --- the pieces of the module docstring's equations ---------------------------------

        def _ramp(self, context) -> float:
            t = float(_value(context.get_time()))
            return 1.0 if t >= self.onset_s else smoothstep(t / self.onset_s)

        def _split(self, context):
            s = context.get_continuous_state_vector().CopyToVector()
            K = self.arrays.num_neurons
            return s[:K], s[K:2 * K], s[2 * K]

        def _turn(self, policy, psi):
            turn = policy[P["turn"]]
            if self.feedback:
                turn = turn - policy[P["heading_gain"]] * psi
            return np.minimum(np.maximum(turn, -3.0), 3.0)

        def _omega0(self, context, x, y, policy, ramp):
            omega = self.network_set.frequency * policy[P["frequency_scale"]]
            if not self.feedback:
                return omega
            f = self.foot_forces_input.Eval(context)
            total = f[0] + f[1]
            if total < MIN_LOAD_N:
                return omega
            expected = self.arrays.offset[self.structure.load] + ramp * (self._load_w @ x)
            slope = ramp * (self._load_slope_w @ y)
            correction = policy[P["phase_reset_gain"]] * ((f[0] - f[1]) / total - expected) * slope
            limit = 0.5 * omega
            return omega + np.minimum(np.maximum(correction, -limit), limit)

        def _calc_rhs(self, context, value):
            x, y, _ = self._split(context)
            policy = self.policy_input.Eval(context)
            a = self.arrays
            osc = self.network_set.oscillator
            omega0 = self._omega0(context, x, y, policy, self._ramp(context))
            dx, dy = network.network_rhs(x, y, omega0, a, a.bias, a.phase_offset, osc)
            value.set_value(np.concatenate([dx, dy]))

        def DoCalcTimeDerivatives(self, context, derivatives):
            rhs = self._rhs_cache.Eval(context)
            dpsi = 0.0
            if self.feedback:
                # The command ramps in with the gait: no yaw is asked of a robot not yet walking.
                dpsi = self.gyro_input.Eval(context)[2] - self._ramp(context) * \
                    self.yaw_rate_command_input.Eval(context)[0]
            derivatives.get_mutable_vector().SetFromVector(np.concatenate([rhs, [dpsi]]))

        def CalcDesiredState(self, context, output):
            x, _, psi = self._split(context)
            K = self.arrays.num_neurons
            dx = self._rhs_cache.Eval(context)[:K]
            policy = self.policy_input.Eval(context)
            ramp = self._ramp(context)
            a, st = self.arrays, self.structure
            n = len(MOTORS)
            scale = (np.array([1.0, policy[P["step_amplitude"]], policy[P["lateral_sway"]],
                               policy[P["arm_swing"]]])[st.scale_class] * ramp)[st.motor_network]
            waves = self._readout @ np.stack([x, dx], axis=1)  # (3·25, 2)
            # Turning: the taught pattern, or its mirror half a cycle later.
            turn = self._turn(policy, psi)
            left, right = np.maximum(turn, 0.0) * ramp, np.maximum(-turn, 0.0) * ramp
            q = (a.offset[st.motor_network] + scale * waves[:n, 0]
                 + left * (self._turn_l_off + waves[n:2 * n, 0])
                 + right * (self._turn_r_off + waves[2 * n:, 0]))
            qd = scale * waves[:n, 1] + left * waves[n:2 * n, 1] + right * waves[2 * n:, 1]
            # Posture.
            bend = policy[P["knee_bend"]]
            q[st.hip_pitch] += policy[P["torso_pitch"]] - 0.5 * bend
            q[st.knee] += bend
            q[st.ankle_pitch] -= 0.5 * bend
            if self.feedback:
                gyro = self.gyro_input.Eval(context)
                q[st.ankle_pitch] += policy[P["gyro_pitch_gain"]] * gyro[1]
                q[st.ankle_roll] += policy[P["gyro_roll_gain"]] * gyro[0]
            output.SetFromVector(np.concatenate([q, qd]))

        def CalcPhase(self, context, output):
            x, y, _ = self._split(context)
            output.SetFromVector([phase(x[:1], y[:1])[0]])

    return Impl


def _value(t):
    return t.value() if isinstance(t, AutoDiffXd) else t


CpgLayer = CpgLayer_[None]

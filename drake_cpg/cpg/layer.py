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

    gyro → posture:   Δ ankle pitch = k_pitch g_y,   Δ ankle roll = k_roll g_x,
                      g' = (ω_xy − g) / τ_g  (the torso roll and pitch rates, low-passed)
    gyro → heading:   ψ' = ω_z − ρ ω_cmd,   turn ← clip(turn − k_heading ψ, ±3)
                      (ψ stops integrating into the clip: anti-windup)
    feet → rhythm:    ω₀ ← ω₀ + clip(k_phase (c − ĉ(θ)) ∂ĉ/∂θ, ±ω₀/2),  c = measured load balance

The desired rates q̇ the layer outputs are the exact time derivative of q (oscillators, onset
ramp, heading-driven turn, filtered gyro), so the LLJ's D term does not brake the pattern.

The last line is gradient descent of the rhythm's phase on ½(c − ĉ(θ))²: the rhythm is pulled
towards the phase at which the expected foot loading matches the measured one (entrainment by
contact, in the spirit of phase resetting). It is off while neither foot carries weight.
"""

import math
from dataclasses import dataclass

import numba
import numpy as np
from pydrake.autodiffutils import AutoDiffXd
from pydrake.common.value import AbstractValue
from pydrake.systems.framework import BasicVector_, LeafSystem_, ValueProducer
from pydrake.systems.scalar_conversion import TemplateSystem

from drake_cpg.cpg import network
from drake_cpg.cpg.compiled import kernel
from drake_cpg.cpg.network import oscillators_rhs
from drake_cpg.cpg.oneuron import phase
from drake_cpg.errors import InputError
from drake_cpg.mlr.policy import NAMES as POLICY_NAMES
from drake_cpg.mlr.policy import Policy
from drake_cpg.nao.joints import MOTORS

TURN_PREFIX = "turn:"
TURN_MOTOR = "LHipYawPitch"  # the motor that turns; its pattern must be taught
LOAD_NETWORK = "load_balance"
SAGITTAL = ("LHipPitch", "LKneePitch", "LAnklePitch", "RHipPitch", "RKneePitch", "RAnklePitch")
ROLL = ("LHipRoll", "LAnkleRoll", "RHipRoll", "RAnkleRoll")
ARMS = tuple(m for m in MOTORS if m[1:].startswith(("Shoulder", "Elbow", "Wrist", "Hand")))
MIN_LOAD_N = 5.0  # below this total sole force the feet tell nothing about the phase
TURN_LIMIT = 3.0  # |turn| at most: three times the taught arc's curvature
# Time constant of the low-pass on the gyro's roll and pitch rates that drive the ankles (s):
# the 100 Hz samples become a continuous signal with a defined rate, and noise is damped.
GYRO_FILTER_S = 0.02
# Neurons whose amplitude is below this (rad) are not integrated: a network of zero amplitude
# holds its offset without neurons. A thousandth of NAO's encoder resolution (≈ 1.5 mrad).
SILENT_RAD = 1e-6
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


# Policy entries by index, for the kernels (drake_cpg.mlr.policy, table of names and units).
FREQUENCY_SCALE, STEP_AMPLITUDE, TURN = P["frequency_scale"], P["step_amplitude"], P["turn"]
LATERAL_SWAY, ARM_SWING = P["lateral_sway"], P["arm_swing"]
TORSO_PITCH, KNEE_BEND = P["torso_pitch"], P["knee_bend"]
GYRO_PITCH_GAIN, GYRO_ROLL_GAIN = P["gyro_pitch_gain"], P["gyro_roll_gain"]
HEADING_GAIN, PHASE_RESET_GAIN = P["heading_gain"], P["phase_reset_gain"]


@dataclass
class LayerReadout:
    """Everything fixed about a network set as the walking layer, as the kernels take it
    (built once per system)."""

    net: network.LcpgnnSet
    arrays: network.NetworkArrays  # of the integrated neurons (network.audible_neurons)
    kept: np.ndarray  # their indices among the set's neurons
    structure: LayerStructure
    # The running-mode oscillators (network.oscillators_rhs's arguments after x, y, ω₀).
    oscillators: tuple
    # Expected load balance ĉ = offset + Σ_k w_k x_{i_k} and its slope along the cycle
    # −Σ_k w_k R_{i_k} y_{i_k}: (i, w, w·R, offset).
    load: tuple
    # The targets: 75 readout rows [motor waves; left turn; right turn] as sparse rows
    # (row start, neuron index, weight: wave = Σ weight · x), then per motor the offset, the
    # left and mirrored turn offsets and the policy scale class (0 none, 1 step, 2 sway,
    # 3 arms), and the posture joints (hip pitch, knee, ankle pitch, ankle roll pairs).
    targets: tuple


def layer_readout(net: network.LcpgnnSet) -> LayerReadout:
    full = network.arrays(net)
    kept = network.audible_neurons(full, SILENT_RAD)
    a = network.subset(full, kept)
    st = layer_structure(net)
    W = a.membership * a.amplitude / math.sqrt(net.oscillator.mu)
    has_l, has_r = st.turn_left >= 0, st.turn_right >= 0
    turn_l = np.where(has_l[:, None], W[st.turn_left], 0.0)
    turn_r = np.where(has_r[:, None], W[st.turn_right] * st.neuron_sign[kept], 0.0) \
        * st.turn_sign[:, None]
    rows = np.vstack([W[st.motor_network], turn_l, turn_r])
    nonzero = [np.flatnonzero(row) for row in rows]
    start = np.concatenate([[0], np.cumsum([len(i) for i in nonzero])]).astype(np.int64)
    index = np.concatenate(nonzero).astype(np.int64)
    weight = np.concatenate([row[i] for row, i in zip(rows, nonzero, strict=True)])
    load_i = np.flatnonzero(W[st.load]).astype(np.int64)
    load_w = W[st.load][load_i]
    return LayerReadout(
        net=net, arrays=a, kept=kept, structure=st,
        oscillators=network.oscillator_arrays(a, a.bias, a.phase_offset, net.oscillator),
        load=(load_i, load_w, load_w * a.ratio[load_i], float(a.offset[st.load])),
        targets=(start, index, weight, a.offset[st.motor_network].astype(float),
                 np.where(has_l, a.offset[st.turn_left], 0.0),
                 np.where(has_r, a.offset[st.turn_right], 0.0) * st.turn_sign,
                 st.scale_class[st.motor_network].astype(np.int64),
                 *(i.astype(np.int64) for i in (st.hip_pitch, st.knee, st.ankle_pitch,
                                                st.ankle_roll))),
    )


def layer_state(r: LayerReadout, theta0: float = 0.0, psi: float = 0.0,
                g=(0.0, 0.0)) -> np.ndarray:
    """The layer's state [x, y, ψ, g] with its neurons on the locked cycle at root phase
    theta0 (rad)."""
    xy = network.locked_state(r.net, theta0).reshape(2, -1)[:, r.kept]
    return np.concatenate([xy.ravel(), [psi], g])


@numba.njit(cache=True)
def onset_ramp(t, onset_s):
    """ρ(t) = smoothstep(t / onset) and its rate ρ' (1/s)."""
    if onset_s <= 0 or t >= onset_s:
        return 1.0, 0.0
    u = max(t / onset_s, 0.0)
    return u * u * (3.0 - 2.0 * u), 6.0 * u * (1.0 - u) / onset_s


@kernel
def layer_rhs_kernel(s, t, policy, gyro, feet, yaw_cmd, feedback, onset_s, frequency,
                     oscillators, load, ds):
    """Writes ṡ, s = [x, y, ψ, g], into ds; returns the turn after heading feedback and its
    clip, and the turn's rate (module docstring)."""
    K = (s.shape[0] - 3) // 2
    ramp = onset_ramp(t, onset_s)[0]
    # Rhythm frequency, with foot-loading entrainment, clipped to ±ω₀/2.
    omega = frequency * policy[FREQUENCY_SCALE]
    total = feet[0] + feet[1]
    if feedback and total >= MIN_LOAD_N:
        index, weight, weight_ratio, offset = load
        expected, slope = offset, 0.0 * omega
        for k in range(index.shape[0]):
            expected = expected + ramp * weight[k] * s[index[k]]
            slope = slope - ramp * weight_ratio[k] * s[K + index[k]]
        correction = policy[PHASE_RESET_GAIN] * ((feet[0] - feet[1]) / total - expected) \
            * slope
        if correction > 0.5 * omega:
            correction = 0.5 * omega
        elif correction < -0.5 * omega:
            correction = -0.5 * omega
        omega = omega + correction
    ratio, rhythm_of, cos_bias, sin_bias, source, target, weight_c, cos_psi, sin_psi, tau, \
        gamma, mu, integer_ratios = oscillators
    oscillators_rhs(s[:K], s[K:2 * K], omega, ratio, rhythm_of, cos_bias, sin_bias, source,
                    target, weight_c, cos_psi, sin_psi, tau, gamma, mu, integer_ratios,
                    ds[:K], ds[K:2 * K])
    # Heading: the yaw-rate error integrates into a turn correction, clipped to ±TURN_LIMIT;
    # while clipped, ψ does not wind further into the clip (conditional integration).
    k_heading = policy[HEADING_GAIN] if feedback else 0.0 * omega
    unclipped = policy[TURN] - k_heading * s[2 * K]
    dpsi = gyro[2] - ramp * yaw_cmd if feedback else 0.0 * omega
    turn, dturn = unclipped, -k_heading * dpsi
    if unclipped > TURN_LIMIT:
        turn, dturn = TURN_LIMIT + 0.0 * omega, 0.0 * omega
        if dpsi < 0:
            dpsi = 0.0 * omega
    elif unclipped < -TURN_LIMIT:
        turn, dturn = -TURN_LIMIT + 0.0 * omega, 0.0 * omega
        if dpsi > 0:
            dpsi = 0.0 * omega
    ds[2 * K] = dpsi
    ds[2 * K + 1] = (gyro[0] - s[2 * K + 1]) / GYRO_FILTER_S
    ds[2 * K + 2] = (gyro[1] - s[2 * K + 2]) / GYRO_FILTER_S
    return turn, dturn


@kernel
def layer_targets_kernel(s, ds, turn, dturn, t, policy, feedback, onset_s, targets, out):
    """Writes the motor targets q (25, rad) and their rates q̇ (25, rad/s) into out, at the
    state s whose rate is ds and turn (turn, dturn): q̇ is the exact time derivative of q
    along the trajectory (the oscillators', the onset ramp's, the heading-driven turn's, the
    filtered gyro's; inputs held between samples)."""
    K = (s.shape[0] - 3) // 2
    start, index, weight, offset, left_offset, right_offset, scale_class, hip_pitch, knee, \
        ankle_pitch, ankle_roll = targets
    ramp, dramp = onset_ramp(t, onset_s)
    n = offset.shape[0]
    # (amount, rate) of the taught pattern and of its mirror.
    zero = 0.0 * turn
    left, dleft, right, dright = zero, zero, zero, zero
    if turn > 0:
        left, dleft = turn, dturn
    elif turn < 0:
        right, dright = -turn, -dturn
    scales = (1.0 + zero, policy[STEP_AMPLITUDE], policy[LATERAL_SWAY], policy[ARM_SWING])
    for m in range(n):
        wave = np.empty_like(s[:6])  # value and rate of the motor, left and right rows
        for row in range(3):
            v, dv = zero, zero
            r = row * n + m
            for k in range(start[r], start[r + 1]):
                v = v + weight[k] * s[index[k]]
                dv = dv + weight[k] * ds[index[k]]
            wave[2 * row], wave[2 * row + 1] = v, dv
        scale = scales[scale_class[m]]
        pattern_l = left_offset[m] + wave[2]
        pattern_r = right_offset[m] + wave[4]
        out[m] = (offset[m] + scale * ramp * wave[0] + left * ramp * pattern_l
                  + right * ramp * pattern_r)
        out[n + m] = (scale * (dramp * wave[0] + ramp * wave[1])
                      + (dleft * ramp + left * dramp) * pattern_l + left * ramp * wave[3]
                      + (dright * ramp + right * dramp) * pattern_r + right * ramp * wave[5])
    bend = policy[KNEE_BEND]
    for side in range(2):
        out[hip_pitch[side]] = out[hip_pitch[side]] + policy[TORSO_PITCH] - 0.5 * bend
        out[knee[side]] = out[knee[side]] + bend
        out[ankle_pitch[side]] = out[ankle_pitch[side]] - 0.5 * bend
        if feedback:
            out[ankle_pitch[side]] = out[ankle_pitch[side]] + policy[GYRO_PITCH_GAIN] * \
                s[2 * K + 2]
            out[ankle_roll[side]] = out[ankle_roll[side]] + policy[GYRO_ROLL_GAIN] * \
                s[2 * K + 1]
            out[n + ankle_pitch[side]] = out[n + ankle_pitch[side]] + \
                policy[GYRO_PITCH_GAIN] * ds[2 * K + 2]
            out[n + ankle_roll[side]] = out[n + ankle_roll[side]] + \
                policy[GYRO_ROLL_GAIN] * ds[2 * K + 1]


# The inputs the discrete layer samples and holds, at the end of its state:
# gyro (3), foot forces (2), policy (11), yaw-rate command (1).
HELD_INPUTS = 3 + 2 + len(POLICY_NAMES) + 1


@kernel
def layer_step_kernel(s, t, h, fresh, sampled, feedback, onset_s, frequency, oscillators,
                      load, targets, s_next, out):
    """One step of the discrete layer (CpgLayer, time_step h). s = [x, y, ψ, g, held inputs
    (HELD_INPUTS)]. `sampled`: the inputs were sampled at t (`fresh`, same layout), and held
    from now on. Heun's step of the layer from s at t, the inputs held over it, into s_next;
    the targets at the step's start into out, from the inputs held before it (a hold sampling
    at the same instant as the target hold outputs its previous sample then)."""
    n = s.shape[0] - HELD_INPUTS
    core, held = s[:n], s[n:]
    inputs = fresh if sampled else held
    gyro, feet, policy, yaw_cmd = inputs[:3], inputs[3:5], inputs[5:-1], inputs[-1]
    k1 = np.empty_like(core)
    turn, dturn = layer_rhs_kernel(core, t, policy, gyro, feet, yaw_cmd, feedback, onset_s,
                                   frequency, oscillators, load, k1)
    if sampled:
        before = np.empty_like(core)
        turn, dturn = layer_rhs_kernel(core, t, held[5:-1], held[:3], held[3:5], held[-1],
                                       feedback, onset_s, frequency, oscillators, load, before)
        layer_targets_kernel(core, before, turn, dturn, t, held[5:-1], feedback, onset_s,
                             targets, out)
    else:
        layer_targets_kernel(core, k1, turn, dturn, t, policy, feedback, onset_s, targets, out)
    mid = np.empty_like(core)
    for i in range(n):
        mid[i] = core[i] + h * k1[i]
    k2 = np.empty_like(core)
    layer_rhs_kernel(mid, t + h, policy, gyro, feet, yaw_cmd, feedback, onset_s, frequency,
                     oscillators, load, k2)
    for i in range(n):
        s_next[i] = core[i] + 0.5 * h * (k1[i] + k2[i])
    for i in range(HELD_INPUTS):
        s_next[n + i] = inputs[i]


@kernel
def layer_period_kernel(s, k0, h, steps, fresh, feedback, onset_s, frequency, oscillators,
                        load, targets, s_next, period):
    """`steps` steps of layer_step_kernel from s at plant step k0 (time k0·h), the inputs
    sampled at the first (`fresh`) and held over the others: the discrete layer over one
    sensor period (CpgLayer). Into s_next the state after them; into period a row per step:
    the targets at its start (2·25), the rhythm neuron's (x, y) after it."""
    K = (s.shape[0] - HELD_INPUTS - 3) // 2
    width = period.shape[0] // steps
    a, b = np.empty_like(s), np.empty_like(s)
    for i in range(s.shape[0]):
        a[i] = s[i]
    for j in range(steps):
        row = j * width
        layer_step_kernel(a, (k0 + j) * h, h, fresh, j == 0, feedback, onset_s, frequency,
                          oscillators, load, targets, b, period[row:row + width - 2])
        period[row + width - 2] = b[0]
        period[row + width - 1] = b[K]
        a, b = b, a
    for i in range(s.shape[0]):
        s_next[i] = a[i]


def _warm_up(r: LayerReadout, steps: int) -> None:
    """Compiles (or loads from numba's cache) the kernels for the argument types a simulation
    passes (the discrete layer's `steps` per sensor period), so that the first steps of a run
    do not pay for it: ~1 s once per process."""
    policy = Policy().vector()
    s = layer_state(r)
    ds, turn, dturn = layer_rhs(r, s, 0.0, policy, np.zeros(3), np.zeros(2), 0.0, True, 1.0)
    layer_targets(r, s, ds, turn, dturn, 0.0, policy, True, 1.0)
    full = held_state(r, policy, 0.0)
    full.setflags(write=False)  # the discrete layer reads its state through read-only views
    fresh = full[-HELD_INPUTS:].copy()  # and its inputs from a writable array
    layer_period_kernel.compiled(full, 0, 1e-3, steps, fresh, True, 1.0, r.net.frequency,
                                 r.oscillators, r.load, r.targets, np.empty_like(full),
                                 np.empty(steps * (2 * len(MOTORS) + 2)))


def held_state(r: LayerReadout, policy, yaw_rate: float) -> np.ndarray:
    """The discrete layer's start state: the locked cycle, and the inputs held at t = 0 (silent
    sensors, the policy and the yaw-rate command the run starts with)."""
    return np.concatenate([layer_state(r), np.zeros(5), policy, [yaw_rate]])


def layer_rhs(r: LayerReadout, s, t: float, policy, gyro, feet, yaw_cmd, feedback: bool,
              onset_s: float):
    """(ṡ, turn, turn rate) of the layer's state s = [x (K), y (K), ψ, g (2)]."""
    ds = np.empty_like(s)
    turn, dturn = layer_rhs_kernel(s, float(t), policy, gyro, feet, yaw_cmd, feedback,
                                   onset_s, r.net.frequency, r.oscillators, r.load, ds)
    return ds, turn, dturn


def layer_targets(r: LayerReadout, s, ds, turn, dturn, t: float, policy, feedback: bool,
                  onset_s: float) -> np.ndarray:
    """[q (25), q̇ (25)] at state s with rates (ds, turn, dturn) from layer_rhs."""
    out = np.empty(2 * len(MOTORS), dtype=s.dtype)
    layer_targets_kernel(s, ds, turn, dturn, float(t), policy, feedback, onset_s, r.targets,
                         out)
    return out


@TemplateSystem.define("CpgLayer_", T_list=(float, AutoDiffXd))
def CpgLayer_(T):

    class Impl(LeafSystem_[T]):
        """The LCPGNN set as the walking CPG layer (see the module docstring).

        Input  policy (11): the policy vector (drake_cpg.mlr.policy, table of names and units).
        Input  gyro (3, rad/s): torso angular velocity (IMU gyro frame).
        Input  foot_forces (2, N): total normal force on the left and right sole.
        Input  yaw_rate_command (1, rad/s): the yaw rate the path asks for (curvature × speed).
        Output desired_state (50): motor targets (rad) then their exact rates (rad/s), MOTORS
               order.
        Output rhythm_phase (1, rad): phase of the rhythm (network 0's first neuron).
        State  s = [x (K), y (K), ψ (rad), g (2, rad/s)]: the o-neurons, the integrated
               heading error, the low-passed torso roll and pitch rates (gyro x, y).

        time_step 0: s is continuous state, integrated by the Simulator; desired_state is
        computed from it (direct feedthrough from the inputs). This is the system to
        linearise; the walk puts zero-order holds on its sensor inputs (sensor_period) and on
        its targets (the plant step).
        time_step h > 0: the same layer with those holds inside. s is discrete state advanced
        once per h by one step of second-order Runge–Kutta (Heun), the step the Simulator's
        runge_kutta2 takes at max_step_size h; all four inputs are sampled every
        sensor_period (a multiple of h: NAO's 100 Hz motion cycle) and held, at the end of
        that state. The inputs being held between samples, the layer's course over a sensor
        period is known at its sample: one update there takes all its steps (one compiled
        call), keeping the targets computed at each step's start, and desired_state holds
        each over its plant step (from time and state: no update). Its targets are those of
        the continuous layer behind holds on its inputs and its targets, to rounding, for one
        Python update per sensor period and one output evaluation per step, instead of one
        call per integrator stage and per output (docs/walking.md).
        """

        def _construct(self, network_set: network.LcpgnnSet, feedback: bool = True,
                       onset_s: float = 1.0, time_step: float = 0.0, initial_policy=None,
                       sensor_period: float = 0.01, converter=None):
            LeafSystem_[T].__init__(self, converter)
            self.network_set = network.validate(network_set)
            self.feedback = bool(feedback)
            self.onset_s = float(onset_s)
            if not (math.isfinite(self.onset_s) and self.onset_s >= 0):
                raise InputError(f"onset must be >= 0 s, got {onset_s!r}")
            self.time_step = float(time_step)
            if not (math.isfinite(self.time_step) and self.time_step >= 0):
                raise InputError(f"CPG time step must be >= 0 s, got {time_step!r}")
            self.sensor_period = float(sensor_period)
            if self.time_step > 0:
                ratio = self.sensor_period / self.time_step
                if not (math.isfinite(ratio) and ratio >= 1 and abs(ratio - round(ratio)) < 1e-9):
                    raise InputError(f"the sensor period ({sensor_period!r} s) must be a whole "
                                     f"number of CPG time steps ({time_step!r} s)")
                self._sensor_steps = round(ratio)
            self.initial_policy = (np.asarray(initial_policy, dtype=float)
                                   if initial_policy is not None else None)
            self.readout = layer_readout(network_set)
            # The float instance calls the compiled kernel directly.
            self._period_kernel = (layer_period_kernel.compiled if T is float
                                   else layer_period_kernel.python)
            if T is float and self.time_step > 0:
                _warm_up(self.readout, self._sensor_steps)
            self.arrays = self.readout.arrays
            K = self.arrays.num_neurons
            self._K = K
            self.policy_input = self.DeclareVectorInputPort("policy", len(POLICY_NAMES))
            self.gyro_input = self.DeclareVectorInputPort("gyro", 3)
            self.foot_forces_input = self.DeclareVectorInputPort("foot_forces", 2)
            self.yaw_rate_command_input = self.DeclareVectorInputPort("yaw_rate_command", 1)
            s0 = layer_state(self.readout)
            n = 2 * len(MOTORS)
            if self.time_step == 0:
                self.DeclareContinuousState(BasicVector_[T](s0))
                self._rates_cache = self.DeclareCacheEntry(
                    "layer_rhs", ValueProducer(
                        allocate=lambda: AbstractValue.Make(None), calc=self._calc_rates),
                    {self.all_input_ports_ticket(), self.all_state_ticket(),
                     self.time_ticket()})
                self.desired_state_output = self.DeclareVectorOutputPort(
                    "desired_state", n, self.CalcDesiredState,
                    {self.all_input_ports_ticket(), self.all_state_ticket(),
                     self.time_ticket()})
                phase_prerequisites = {self.all_state_ticket()}
            else:
                policy0 = (self.initial_policy if self.initial_policy is not None
                           else Policy().vector())
                # s after the latest sensor period, and that period (layer_period_kernel).
                self._state_index = self.DeclareDiscreteState(BasicVector_[T](
                    held_state(self.readout, policy0, 0.0)))
                self._period_index = self.DeclareDiscreteState(BasicVector_[T](
                    self._start_period(policy0)))
                self._static = (self.readout.net.frequency, self.readout.oscillators,
                                self.readout.load, self.readout.targets)
                self.DeclarePeriodicDiscreteUpdateEvent(self.sensor_period, 0.0, self._step)
                phase_prerequisites = {self.time_ticket(),
                                       self.discrete_state_ticket(self._period_index)}
                self.desired_state_output = self.DeclareVectorOutputPort(
                    "desired_state", n, self.CalcHeldTargets, phase_prerequisites)
            self.rhythm_phase_output = self.DeclareVectorOutputPort(
                "rhythm_phase", 1, self.CalcPhase, phase_prerequisites)

        def start_targets(self, policy) -> np.ndarray:
            """The desired motor state (50) the layer commands at t = 0 under `policy`: its
            offsets and posture, before the onset, with the sensors still silent."""
            s0 = layer_state(self.readout)
            rates = layer_rhs(self.readout, s0, 0.0, policy, np.zeros(3), np.zeros(2), 0.0,
                              self.feedback, self.onset_s)
            return layer_targets(self.readout, s0, *rates, 0.0, policy, self.feedback,
                                 self.onset_s)

        def SetStart(self, context, policy, yaw_rate: float) -> None:
            """Starts a context of the discrete layer under another policy and yaw-rate
            command than initial_policy: its held inputs and its targets at t = 0."""
            policy = np.asarray(policy, dtype=float)
            context.SetDiscreteState(self._state_index,
                                     held_state(self.readout, policy, yaw_rate))
            context.SetDiscreteState(self._period_index, self._start_period(policy))

        def _start_period(self, policy) -> np.ndarray:
            """The period before t = 0, every row the start targets and the start state's
            rhythm neuron."""
            s0 = layer_state(self.readout)
            row = np.concatenate([self.start_targets(policy), s0[[0, self._K]]])
            return np.tile(row, self._sensor_steps)

        def _row(self, context) -> np.ndarray:
            """The latest period's row for the context's time t: that of the step from
            t − h, the latest step taken (periods start at multiples of sensor_period)."""
            period = context.get_discrete_state(self._period_index).get_value()
            width = len(period) // self._sensor_steps
            start = (round(_value(context.get_time()) / self.time_step) - 1) \
                % self._sensor_steps * width
            return period[start:start + width]

        def _construct_copy(self, other, converter=None):
            Impl._construct(self, other.network_set, other.feedback, other.onset_s,
                            other.time_step, other.initial_policy, other.sensor_period,
                            converter=converter)

        def _state(self, context):
            """[x, y, ψ, g] of the continuous layer."""
            return context.get_continuous_state_vector().CopyToVector()

        def _calc_rates(self, context, value):
            value.set_value(layer_rhs(
                self.readout, self._state(context), _value(context.get_time()),
                self.policy_input.Eval(context), self.gyro_input.Eval(context),
                self.foot_forces_input.Eval(context),
                self.yaw_rate_command_input.Eval(context)[0], self.feedback, self.onset_s))

        def DoCalcTimeDerivatives(self, context, derivatives):
            if self.time_step > 0:  # Drake calls it whether or not there is continuous state
                return
            derivatives.get_mutable_vector().SetFromVector(self._rates_cache.Eval(context)[0])

        def CalcDesiredState(self, context, output):
            output.SetFromVector(layer_targets(
                self.readout, self._state(context), *self._rates_cache.Eval(context),
                _value(context.get_time()), self.policy_input.Eval(context), self.feedback,
                self.onset_s))

        def CalcHeldTargets(self, context, output):
            output.SetFromVector(self._row(context)[:-2])

        def _step(self, context, discrete_state):
            # The kernel reads the state and writes the next one and the period through views
            # of the context's memory: no copies.
            fresh = np.concatenate([
                self.gyro_input.Eval(context), self.foot_forces_input.Eval(context),
                self.policy_input.Eval(context), self.yaw_rate_command_input.Eval(context)])
            self._period_kernel(
                context.get_discrete_state(self._state_index).get_value(),
                round(_value(context.get_time()) / self.time_step), self.time_step,
                self._sensor_steps, fresh, self.feedback, self.onset_s, *self._static,
                discrete_state.get_mutable_vector(self._state_index).get_mutable_value(),
                discrete_state.get_mutable_vector(self._period_index).get_mutable_value())

        def CalcPhase(self, context, output):
            xy = (self._row(context)[-2:] if self.time_step > 0
                  else self._state(context)[[0, self._K]])
            output.SetFromVector(phase(xy[:1], xy[1:]))

    return Impl


def _value(t) -> float:
    return float(t.value() if isinstance(t, AutoDiffXd) else t)


CpgLayer = CpgLayer_[None]

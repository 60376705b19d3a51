"""The walking CPG layer: motor mapping, policy modulation, turn mirroring, feedback."""

import math

import numpy as np
import pytest
from pydrake.systems.primitives import FirstOrderTaylorApproximation

from drake_cpg.cpg import network
from drake_cpg.cpg.layer import LOAD_NETWORK, TURN_PREFIX, CpgLayer, mirror
from drake_cpg.errors import InputError
from drake_cpg.mlr.policy import Policy
from drake_cpg.nao.joints import MOTORS

OMEGA = 2 * math.pi * 2.0


def _net(name, offset, a1, a2=0.0, phase2=0.3):
    return network.OutputNetwork(name=name, offset=offset, neurons=[
        network.Neuron(1.0, a1, 0.0), network.Neuron(2.0, a2, phase2)])


def _set():
    nets = [_net(m, 0.01 * i, 0.1 + 0.01 * i) for i, m in enumerate(MOTORS)]
    nets += [_net(TURN_PREFIX + "LHipYawPitch", 0.05, 0.1, 0.04),
             _net(TURN_PREFIX + "LHipRoll", 0.02, 0.03, 0.0),
             _net(TURN_PREFIX + "RHipRoll", -0.01, 0.05, 0.0),
             _net(LOAD_NETWORK, 0.0, 0.8)]
    return network.network_set(OMEGA, nets, [0.0] * len(nets), method="two-stage")


def _context(layer, t=5.0, policy=None, gyro=(0, 0, 0), feet=(26.0, 26.0), yaw_cmd=0.0):
    ctx = layer.CreateDefaultContext()
    ctx.SetTime(t)
    layer.policy_input.FixValue(ctx, (policy or Policy()).vector())
    layer.gyro_input.FixValue(ctx, np.array(gyro, dtype=float))
    layer.foot_forces_input.FixValue(ctx, np.array(feet, dtype=float))
    layer.yaw_rate_command_input.FixValue(ctx, [yaw_cmd])
    return ctx


def test_onset_starts_at_the_offsets_and_reaches_the_taught_pattern():
    layer = CpgLayer(_set(), feedback=False, onset_s=1.0)
    q0 = layer.desired_state_output.Eval(_context(layer, t=0.0))[:25]
    assert q0 == pytest.approx([0.01 * i for i in range(25)])
    q = layer.desired_state_output.Eval(_context(layer, t=2.0))[:25]
    # Locked state at phase 0: x = cos(0) for the fundamental, cos(−0.3) for the harmonic.
    expected = [0.01 * i + 0.1 + 0.01 * i for i in range(25)]
    hyp = MOTORS.index("LHipYawPitch")
    mask = np.arange(25) != hyp
    assert np.asarray(q)[mask] == pytest.approx(np.asarray(expected)[mask])


def test_policy_scales_the_right_joints():
    base = CpgLayer(_set(), feedback=False)
    ref = base.desired_state_output.Eval(_context(base))[:25]
    big = base.desired_state_output.Eval(_context(base, policy=Policy(step_amplitude=2.0)))[:25]
    knee, roll = MOTORS.index("LKneePitch"), MOTORS.index("LHipRoll")
    wave_knee = ref[knee] - 0.01 * knee
    assert big[knee] - 0.01 * knee == pytest.approx(2 * wave_knee)
    assert big[roll] == pytest.approx(ref[roll])
    bent = base.desired_state_output.Eval(_context(base, policy=Policy(knee_bend=0.1)))[:25]
    assert bent[knee] - ref[knee] == pytest.approx(0.1)
    assert bent[MOTORS.index("LAnklePitch")] - ref[MOTORS.index("LAnklePitch")] == \
        pytest.approx(-0.05)


def test_negative_turn_is_the_mirror_pattern_half_a_cycle_later():
    layer = CpgLayer(_set(), feedback=False)
    hyp, lroll, rroll = (MOTORS.index(m) for m in ("LHipYawPitch", "LHipRoll", "RHipRoll"))

    def q(turn):
        return layer.desired_state_output.Eval(_context(layer, policy=Policy(turn=turn)))

    straight, left, right = q(0.0), q(1.0), q(-1.0)
    # At phase 0 the hip yaw-pitch pattern is 0.05 + 0.1 cos 0 + 0.04 cos(−0.3); half a cycle
    # later its fundamental changes sign and its second harmonic does not.
    assert left[hyp] - straight[hyp] == pytest.approx(0.05 + 0.1 + 0.04 * math.cos(0.3))
    assert right[hyp] - straight[hyp] == pytest.approx(0.05 - 0.1 + 0.04 * math.cos(0.3))
    # Roll joints take the other side's pattern, sign flipped.
    assert left[lroll] - straight[lroll] == pytest.approx(0.02 + 0.03)
    assert right[lroll] - straight[lroll] == pytest.approx(-(-0.01 - 0.05))
    assert right[rroll] - straight[rroll] == pytest.approx(-(0.02 - 0.03))
    # Motors without a turn pattern do not move.
    knee = MOTORS.index("LKneePitch")
    assert right[knee] == pytest.approx(straight[knee])


def test_mirror_motors():
    assert mirror("LHipRoll") == ("RHipRoll", -1.0)
    assert mirror("RKneePitch") == ("LKneePitch", 1.0)
    assert mirror("LHipYawPitch") == ("LHipYawPitch", 1.0)
    assert mirror("HeadYaw") == ("HeadYaw", 1.0)


def test_gyro_feedback_only_when_switched_on():
    on, off = CpgLayer(_set(), feedback=True), CpgLayer(_set(), feedback=False)
    ap = MOTORS.index("LAnklePitch")
    for layer, gain in ((on, Policy().gyro_pitch_gain), (off, 0.0)):
        still = layer.desired_state_output.Eval(_context(layer))[ap]
        tilted = layer.desired_state_output.Eval(_context(layer, gyro=(0, 0.5, 0)))[ap]
        assert tilted - still == pytest.approx(gain * 0.5)


def test_heading_error_integrates_the_yaw_rate_error():
    layer = CpgLayer(_set(), feedback=True)
    d = layer.EvalTimeDerivatives(_context(layer, gyro=(0, 0, 0.3), yaw_cmd=0.1)).CopyToVector()
    assert d[-1] == pytest.approx(0.2)


def _phase_rate(layer, theta0, feet):
    ctx = _context(layer, feet=feet)
    ctx.SetContinuousState(np.concatenate([network.locked_state(layer.network_set, theta0),
                                           [0.0]]))
    K = layer.arrays.num_neurons
    x, y = ctx.get_continuous_state_vector().CopyToVector()[[0, K]]
    dx, dy = layer.EvalTimeDerivatives(ctx).CopyToVector()[[0, K]]
    return (x * dy - y * dx) / (x * x + y * y)  # θ' of the rhythm neuron


def test_foot_loading_entrains_the_rhythm():
    layer = CpgLayer(_set(), feedback=True)
    # At θ = π/2 the expected load balance 0.8 cos θ is 0 and falling. Weight on the left
    # (+1) means the rhythm is early in its cycle: it must slow down; on the right, speed up.
    free = _phase_rate(layer, math.pi / 2, feet=(0.0, 0.0))  # airborne: no information
    assert free == pytest.approx(OMEGA, rel=1e-6)
    assert _phase_rate(layer, math.pi / 2, feet=(52.0, 0.0)) < OMEGA - 0.5
    assert _phase_rate(layer, math.pi / 2, feet=(0.0, 52.0)) > OMEGA + 0.5
    off = CpgLayer(_set(), feedback=False)
    assert _phase_rate(off, math.pi / 2, feet=(52.0, 0.0)) == pytest.approx(OMEGA, rel=1e-6)


def test_scalar_conversion_and_taylor_approximation():
    layer = CpgLayer(_set(), feedback=True)
    ctx = _context(layer)
    approx = FirstOrderTaylorApproximation(layer, ctx)
    n = layer.num_continuous_states()
    assert approx.A().shape == (n, n) and np.all(np.isfinite(approx.A()))


def test_missing_networks_are_refused():
    nets = [_net(m, 0.0, 0.1) for m in MOTORS]
    bad = network.network_set(OMEGA, nets, method="two-stage")
    with pytest.raises(InputError, match="turn:LHipYawPitch"):
        CpgLayer(bad)
    lonely = nets + [_net(TURN_PREFIX + "LHipYawPitch", 0, 0.1),
                     _net(TURN_PREFIX + "LAnkleRoll", 0, 0.1), _net(LOAD_NETWORK, 0, 0.5)]
    with pytest.raises(InputError, match="mirror motor's: LAnkleRoll"):
        CpgLayer(network.network_set(OMEGA, lonely, method="two-stage"))

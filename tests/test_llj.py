"""The LLJ joint PID: numerics, step response, limits, scalar conversion and Linearize."""

import numpy as np
import pytest
from pydrake.autodiffutils import AutoDiffXd
from pydrake.systems.analysis import ApplySimulatorConfig, Simulator
from pydrake.systems.framework import InputPortSelection, OutputPortSelection
from pydrake.systems.primitives import Linearize

from drake_cpg.apps.stand import StandScenario
from drake_cpg.errors import InputError
from drake_cpg.llj.builders import MakeJointLoopDiagram, joint_loop_equilibrium
from drake_cpg.llj.pid import JointPid, LljConfig, PidGains
from drake_cpg.nao.joints import MOTORS
from drake_cpg.nao.world import motor_stand_pose


def test_gains_by_limb_and_override():
    cfg = LljConfig(overrides={"LKneePitch": PidGains(kp=1.0, kd=2.0, ki=3.0)})
    kp, kd, ki = cfg.gains()
    assert kp.shape == (25,)
    assert kp[MOTORS.index("LKneePitch")] == 1.0 and ki[MOTORS.index("LKneePitch")] == 3.0
    assert kp[MOTORS.index("RKneePitch")] == cfg.legs.kp
    assert kp[MOTORS.index("HeadYaw")] == cfg.head.kp
    assert kp[MOTORS.index("LWristYaw")] == cfg.arms.kp


@pytest.mark.parametrize("cfg, message", [
    (LljConfig(mode="magic"), "llj.mode"),
    (LljConfig(overrides={"Tail": PidGains()}), "unknown motor"),
    (LljConfig(legs=PidGains(kp=-1.0)), "llj.legs.kp"),
    (LljConfig(arms=PidGains(kd=float("nan"))), "llj.arms.kd"),
])
def test_bad_gains_are_refused(cfg, message):
    with pytest.raises(InputError, match=message):
        cfg.validate()


def test_each_motor_gets_its_own_gains_limit_and_anti_windup():
    # Two motors with different gains and limits, one within its limit, one saturated below:
    # a gain or a limit handed to the other motor, a swapped kp and kd, or a saturation of the
    # wrong sign in the diagram's sparse matrices changes one of these numbers.
    pid = JointPid(kp=[10.0, 20.0], kd=[0.5, 1.0], ki=[5.0, 7.0], effort_limits=[3.0, 2.5],
                   mode="explicit", anti_windup_rate=20.0)
    ctx = pid.CreateDefaultContext()
    pid.desired_state_input.FixValue(ctx, [0.3, -0.5, 1.0, 0.0])  # q_d (2), v_d (2)
    pid.estimated_state_input.FixValue(ctx, [0.2, 0.5, 0.0, 0.5])  # q (2), v (2)
    pid.set_integral(ctx, [0.2, 0.1])
    # e = [0.1, −1], ė = [1, −0.5]: u = [1 + 0.5 + 0.2, −20 − 0.5 + 0.1] = [1.7, −20.4]
    assert pid.control_output.Eval(ctx) == pytest.approx([1.7, -2.5])
    # ṡ = ki·e + k_aw·(u_sat − u) = [0.5, −7 + 20·(−2.5 + 20.4)]
    assert pid.EvalTimeDerivatives(ctx).CopyToVector() == pytest.approx([0.5, 351.0])


def _single_pid(mode, ki=5.0):
    return JointPid([10.0], [1.0], [ki], [3.0], mode, 20.0)


def _fixed(pid, desired, estimated, s):
    ctx = pid.CreateDefaultContext()
    pid.desired_state_input.FixValue(ctx, desired)
    pid.estimated_state_input.FixValue(ctx, estimated)
    pid.set_integral(ctx, [s])
    return ctx


def test_anti_windup_bleeds_the_integral_when_saturated():
    pid = _single_pid("explicit")
    # 10 N·m wanted, 3 N·m available: ṡ = ki·e + k_aw·(u_sat − u) = 5 + 20·(3 − 12) < 0.
    ctx = _fixed(pid, [1.0, 0.0], [0.0, 0.0], 2.0)
    assert pid.EvalTimeDerivatives(ctx).CopyToVector()[0] == pytest.approx(5.0 - 180.0)
    assert pid.control_output.Eval(ctx)[0] == pytest.approx(3.0)
    # Not saturated: a plain integrator, and the full PID torque out.
    ctx = _fixed(pid, [0.01, 0.2], [0.0, 0.0], 0.1)
    assert pid.EvalTimeDerivatives(ctx).CopyToVector()[0] == pytest.approx(0.05)
    assert pid.control_output.Eval(ctx)[0] == pytest.approx(0.1 + 0.2 + 0.1)


def test_implicit_mode_outputs_only_the_integral():
    pid = _single_pid("implicit_pd")
    assert pid.control_output.Eval(_fixed(pid, [0.5, 0.0], [0.0, 0.0], 0.7))[0] == \
        pytest.approx(0.7)
    assert pid.control_output.Eval(_fixed(pid, [0.5, 0.0], [0.0, 0.0], 7.0))[0] == \
        pytest.approx(3.0)


def test_no_integral_without_integral_gain():
    pid = _single_pid("explicit", ki=0.0)
    ctx = _fixed(pid, [1.0, 0.0], [0.0, 0.0], 0.0)
    assert pid.EvalTimeDerivatives(ctx).CopyToVector()[0] == 0.0


def test_scalar_conversion_keeps_everything():
    ad = _single_pid("explicit").ToAutoDiffXd()
    ctx = ad.CreateDefaultContext()
    ad.GetInputPort("desired_state").FixValue(ctx, [AutoDiffXd(1.0), AutoDiffXd(0.0)])
    ad.GetInputPort("estimated_state").FixValue(ctx, [AutoDiffXd(0.0), AutoDiffXd(0.0)])
    ctx.SetContinuousState([AutoDiffXd(2.0)])
    assert ad.EvalTimeDerivatives(ctx).CopyToVector()[0].value() == pytest.approx(-175.0)


def test_mismatched_sizes_are_refused():
    with pytest.raises(InputError, match="one entry per motor"):
        JointPid([1.0, 2.0], [1.0], [1.0], [1.0])


def test_knee_step_response():
    desired = np.concatenate([motor_stand_pose(), np.zeros(25)])
    k = MOTORS.index("LKneePitch")
    desired[k] += 0.2
    loop = MakeJointLoopDiagram(time_step=1e-3, desired=desired)
    sim = Simulator(loop.diagram)
    ApplySimulatorConfig(StandScenario().simulator, sim)
    plant = loop.nao.plant
    knee = plant.GetJointByName("LKneePitch")
    response = []
    for t in (0.05, 0.3, 2.0):
        sim.AdvanceTo(t)
        response.append(knee.get_angle(plant.GetMyContextFromRoot(sim.get_context()))
                        - motor_stand_pose()[k])
    # Torque-limited rise (3 N·m), then the integral takes out the steady error.
    assert 0.05 < response[0] < 0.19
    assert abs(response[1] - 0.2) < 0.01
    assert abs(response[2] - 0.2) < 2e-3
    torque = loop.pid.control_output.Eval(loop.pid.GetMyContextFromRoot(sim.get_context()))
    assert np.abs(torque).max() <= plant.GetJointActuatorByName("LKneePitch").effort_limit()


def test_joint_loop_linearises_and_is_stable_at_the_standing_pose():
    loop = MakeJointLoopDiagram()
    context = joint_loop_equilibrium(loop)
    linear = Linearize(loop.diagram, context, InputPortSelection.kNoInput,
                       OutputPortSelection.kNoOutput, equilibrium_check_tolerance=1e-8)
    A = linear.A()
    assert A.shape == (75, 75)  # 25 joint angles, 25 rates, 25 integrals
    eig = np.linalg.eigvals(A)
    assert eig.real.max() < 0

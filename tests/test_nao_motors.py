"""The DC motor model against its datasheet: no-load speed, stall torque and the line between,
measured on the simulated joint held at full command through the LLJ (fixed-base NAO, no
gravity: the motor's only load is the one the test applies)."""

import numpy as np
import pytest
from pydrake.systems.framework import DiagramBuilder

from drake_cpg.errors import InputError
from drake_cpg.llj.builders import motor_test
from drake_cpg.nao.joints import MOTORS, motor_velocity_limits, overspeed
from drake_cpg.nao.motors import ideal_effort_limits, motor_table, no_load_speeds
from drake_cpg.nao.world import AddNao, WorldConfig

ETA = 0.8  # models/nao/motors.yaml
# Aldebaran's joint figures (NAO H25 motors V3.3: "without the ratio efficiency"), an
# independent check of the table's arithmetic: (joint, no-load rad/s, stall N·m).
DATASHEET = [("LKneePitch", 6.40, 7.78), ("LHipRoll", 4.16, 11.97),
             ("LShoulderPitch", 8.27, 2.27), ("LShoulderRoll", 7.19, 2.61)]
# One joint per motor and reduction, and the one motor that drives two joints.
TESTED = ["LKneePitch", "LHipRoll", "LShoulderPitch", "LShoulderRoll", "LWristYaw",
          "LHipYawPitch"]


@pytest.mark.parametrize(("joint", "speed", "stall"), DATASHEET)
def test_table_gives_the_datasheets_joint_figures(joint, speed, stall):
    m = motor_table()[joint]
    assert m.no_load_speed == pytest.approx(speed, rel=3e-3)
    assert m.stall_torque == pytest.approx(ETA * stall, rel=3e-3)


def test_no_load_speeds_are_the_facts_velocity_limits():
    # A motor type or reduction assigned to the wrong joint breaks this.
    assert no_load_speeds() == pytest.approx(motor_velocity_limits(), rel=5e-3)


def _run(joint: str, load_fraction: float, motors: str = "dc", duration: float = 0.25):
    return motor_test(joint, load_fraction, WorldConfig(motors=motors), duration=duration)


@pytest.mark.parametrize("joint", TESTED)
def test_a_free_joint_reaches_its_no_load_speed(joint):
    _, rate = _run(joint, 0.0)
    assert rate.max() == pytest.approx(motor_table()[joint].no_load_speed, rel=0.05)


@pytest.mark.parametrize("joint", TESTED)
def test_a_blocked_joint_gives_its_stall_torque(joint):
    # Against 95 % of the stall torque it still advances, against 105 % it is driven back:
    # the torque it gives at rest is the stall torque within 5 %.
    _, under = _run(joint, 0.95, duration=0.1)
    _, over = _run(joint, 1.05, duration=0.1)
    assert under[-1] > 0 > over[-1]


def test_torque_falls_linearly_with_speed():
    joint = "LKneePitch"
    _, rate = _run(joint, 0.5)
    assert rate[-1] == pytest.approx(0.5 * motor_table()[joint].no_load_speed, rel=0.05)


def test_ideal_motors_outrun_the_no_load_speed_with_the_facts_torque_limits():
    _, rate = _run("LKneePitch", 0.0, motors="ideal")
    assert rate.max() > 1.5 * motor_table()["LKneePitch"].no_load_speed
    nao = AddNao(DiagramBuilder(), WorldConfig(motors="ideal"))
    limits = [nao.plant.GetJointActuatorByName(m).effort_limit() for m in MOTORS]
    assert limits == pytest.approx(ideal_effort_limits())


def test_unknown_motor_model_is_refused():
    with pytest.raises(InputError, match="motors must be one of dc, ideal"):
        WorldConfig(motors="servo").validate()


def test_overspeed_names_when_and_which_motor_ran_past_its_no_load_speed():
    t = np.array([0.0, 0.01, 0.02, 0.03])
    rates = np.zeros((4, len(MOTORS)))
    knee, hip = MOTORS.index("LKneePitch"), MOTORS.index("RHipRoll")
    w = motor_velocity_limits()
    rates[1, knee] = 1.01 * w[knee]  # within the 2 % a motor's own torque may reach
    rates[2, hip] = -1.05 * w[hip]  # back-driven, either way
    rates[3, knee] = 1.2 * w[knee]
    assert overspeed(t, rates[:2]) is None
    assert overspeed(t, rates) == {"from_s": 0.02, "motor": "RHipRoll", "peak_s": 0.03,
                                   "peak_motor": "LKneePitch", "peak_ratio": pytest.approx(1.2)}

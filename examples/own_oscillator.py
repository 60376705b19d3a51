"""Plug in your own oscillator: a Hopf oscillator, written as a small Drake system, rocks NAO
from foot to foot through the LLJ, in place of the learned CPG layer.

    python examples/own_oscillator.py --frequency 1.0 --amplitude 0.06 --duration 5

The oscillator's state (x, y) goes round a circle of radius √μ at ω rad/s from any start:
    x' = γ(μ − r²) x − ω y,   y' = γ(μ − r²) y + ω x
and x drives hip and ankle roll in opposite senses, so the legs stay parallel while the body
shifts sideways over them. Any system with a 50-vector desired_state output (motor angles,
then their rates, MOTORS order) can take its place.
"""

import argparse
import math

import numpy as np
from pydrake.systems.analysis import ApplySimulatorConfig, Simulator
from pydrake.systems.framework import BasicVector, LeafSystem

from drake_cpg.llj.builders import MakeTrackingDiagram, llj_simulator_config
from drake_cpg.llj.pid import LljConfig
from drake_cpg.nao.joints import MOTORS
from drake_cpg.nao.world import WorldConfig, motor_stand_pose
from drake_cpg.sim.runtime import fixed_step_config

ROLL = {"LHipRoll": 1.0, "RHipRoll": 1.0, "LAnkleRoll": -1.0, "RAnkleRoll": -1.0}


class HopfSway(LeafSystem):
    """Output desired_state (50): the standing pose plus amplitude·x/√μ (rad) on hip roll and
    −amplitude·x/√μ on ankle roll, and the exact rates (rad/s). State (x, y)."""

    def __init__(self, frequency_hz: float, amplitude_rad: float, mu: float = 1.0,
                 gamma: float = 5.0):
        super().__init__()
        self.omega, self.amplitude, self.mu, self.gamma = (2 * math.pi * frequency_hz,
                                                           amplitude_rad, mu, gamma)
        # On the cycle at x = 0: the robot starts upright and moving.
        self.DeclareContinuousState(BasicVector([0.0, math.sqrt(mu)]))
        self.pose = motor_stand_pose()
        self.DeclareVectorOutputPort("desired_state", 2 * len(MOTORS), self.CalcDesired,
                                     {self.all_state_ticket()})

    def _rates(self, x, y):
        g = self.gamma * (self.mu - x * x - y * y)
        return g * x - self.omega * y, g * y + self.omega * x

    def DoCalcTimeDerivatives(self, context, derivatives):
        x, y = context.get_continuous_state_vector().CopyToVector()
        derivatives.get_mutable_vector().SetFromVector(self._rates(x, y))

    def CalcDesired(self, context, output: BasicVector):
        x, y = context.get_continuous_state_vector().CopyToVector()
        dx, _ = self._rates(x, y)
        scale = self.amplitude / math.sqrt(self.mu)
        q, dq = self.pose.copy(), np.zeros(len(MOTORS))
        for motor, sign in ROLL.items():
            q[MOTORS.index(motor)] += sign * scale * x
            dq[MOTORS.index(motor)] = sign * scale * dx
        output.SetFromVector(np.concatenate([q, dq]))


def run(frequency_hz: float = 1.0, amplitude_rad: float = 0.06, duration: float = 5.0):
    """Simulates NAO swaying; returns the logs (drake_cpg.sim.runtime.RunLogs)."""
    world = WorldConfig()
    built = MakeTrackingDiagram(world, LljConfig(), HopfSway(frequency_hz, amplitude_rad),
                                "hopf_sway")
    simulator = Simulator(built.diagram)
    ApplySimulatorConfig(fixed_step_config(llj_simulator_config(), world.plant.time_step),
                         simulator)
    simulator.AdvanceTo(duration)
    return built.logs.read(simulator.get_context())


def main() -> None:
    parser = argparse.ArgumentParser(description=__doc__.split("\n\n")[0])
    parser.add_argument("--frequency", type=float, default=1.0, help="Hz")
    parser.add_argument("--amplitude", type=float, default=0.06, help="rad")
    parser.add_argument("--duration", type=float, default=5.0, help="s")
    args = parser.parse_args()
    logs = run(args.frequency, args.amplitude, args.duration)
    y = logs["plant_state"][:, 5]  # torso y, m
    loaded = logs["foot_forces"].sum(axis=1) > 1.0  # the first sample: not yet in contact
    left = logs["foot_forces"][loaded, 0] / logs["foot_forces"][loaded].sum(axis=1)
    print(f"torso sways ±{(y.max() - y.min()) / 2 * 100:.1f} cm; the left foot carries "
          f"{left.min():.0%} to {left.max():.0%} of the weight")


if __name__ == "__main__":
    main()

"""The package's pybind11 shortcut for Python systems (drake_cpg.sim.python_systems)."""

from pydrake.systems.analysis import ApplySimulatorConfig, Simulator, SimulatorConfig
from pydrake.systems.framework import (
    BasicVector,
    DiagramBuilder,
    EventStatus,
    LeafSystem,
    PublishEvent,
    WitnessFunctionDirection,
)

import drake_cpg  # noqa: F401  (applies it)


class Quiet(LeafSystem):
    """x' = −1, no witness functions: the class pybind11 caches "no override" for."""

    def __init__(self):
        super().__init__()
        self.DeclareContinuousState(BasicVector([1.0]))

    def DoCalcTimeDerivatives(self, context, derivatives):
        derivatives.get_mutable_vector().SetAtIndex(0, -1.0)


class Falling(LeafSystem):
    """x' = −1 from x = 1, with a witness function on x that records when x crosses 0."""

    def __init__(self):
        super().__init__()
        self.DeclareContinuousState(BasicVector([1.0]))
        self.crossings = []
        self._witness = self.MakeWitnessFunction(
            "x crosses zero", WitnessFunctionDirection.kCrossesZero,
            lambda context: context.get_continuous_state_vector()[0],
            PublishEvent(self._record))

    def _record(self, context, event):
        self.crossings.append(context.get_time())
        return EventStatus.Succeeded()

    def DoCalcTimeDerivatives(self, context, derivatives):
        derivatives.get_mutable_vector().SetAtIndex(0, -1.0)

    def DoGetWitnessFunctions(self, context):
        return [self._witness]


def _simulate(system, duration: float) -> None:
    simulator = Simulator(system)
    ApplySimulatorConfig(SimulatorConfig(integration_scheme="runge_kutta3", accuracy=1e-6),
                         simulator)
    simulator.get_mutable_context().SetAccuracy(1e-6)  # witness isolation reads it there
    simulator.AdvanceTo(duration)


def test_a_python_system_still_declares_its_own_witness_functions():
    """The shortcut gives LeafSystem a C++ DoGetWitnessFunctions so that pybind11 caches "no
    override" per class; a class that defines its own must still be asked, also beside and
    after one without (a cache per base class would skip it), and its witness must trigger
    once, at x = 0, t = 1 s."""
    _simulate(Quiet(), 0.1)
    builder = DiagramBuilder()
    builder.AddSystem(Quiet())
    falling = builder.AddSystem(Falling())
    _simulate(builder.Build(), 2.0)
    assert len(falling.crossings) == 1
    assert abs(falling.crossings[0] - 1.0) < 1e-3

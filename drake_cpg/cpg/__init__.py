"""Learner-CPG neural networks (LCPGNN): o-neurons, two-stage learning, the PCPG baseline,
persistence and limit-cycle analysis. See docs/cpg.md.

For the walking layer: `LcpgnnSystem(load(path))` is the running-mode Drake system of a
learned set (ports in its docstring); `bilateral_set` builds the left/right, arm/leg motif.
"""

from drake_cpg.cpg.network import (
    Coupling,
    LcpgnnSet,
    Neuron,
    OscillatorConfig,
    OutputNetwork,
    bilateral_set,
    network_set,
)
from drake_cpg.cpg.persistence import load, save

__all__ = ["Coupling", "LcpgnnSet", "Neuron", "OscillatorConfig", "OutputNetwork",
           "bilateral_set", "network_set", "load", "save"]

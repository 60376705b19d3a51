"""System-level analysis: linearise the LLJ + NAO joint loop at its standing equilibrium with
Drake's Linearize, and compute the Floquet multipliers of the learned walking CPG's limit cycle.

    python examples/linearize.py --joints LHipPitch LKneePitch

The multipliers come from the monodromy matrix, the AutoDiff derivative of one period of the
CPG's flow (drake_cpg.cpg.analysis): a minute for the rhythm and three joints, so the example
analyses the rhythm network with the joints asked for, not all 39 networks.
"""

import argparse

import numpy as np
from pydrake.systems.framework import InputPortSelection, OutputPortSelection
from pydrake.systems.primitives import Linearize

from drake_cpg.cpg.analysis import analyze, part
from drake_cpg.cpg.persistence import load_network
from drake_cpg.llj.builders import MakeJointLoopDiagram, joint_loop_equilibrium


def joint_loop_poles() -> np.ndarray:
    """Eigenvalues (1/s) of the fixed-base joint loop (25 angles, rates, PID integrals)
    linearised at the standing pose with the integrals holding gravity."""
    loop = MakeJointLoopDiagram()
    context = joint_loop_equilibrium(loop)
    linear = Linearize(loop.diagram, context, InputPortSelection.kNoInput,
                       OutputPortSelection.kNoOutput, equilibrium_check_tolerance=1e-8)
    return np.linalg.eigvals(linear.A())


def cpg_multipliers(joints=("LHipPitch",)) -> np.ndarray:
    """Floquet multipliers of the packaged walking CPG's limit cycle restricted to its rhythm
    network (network 0, to which every other is coupled) and the networks of `joints`, by
    decreasing modulus (one is 1: the phase along the cycle)."""
    return analyze(part(load_network(), joints)).multipliers


def main() -> None:
    parser = argparse.ArgumentParser(description=__doc__.split("\n\n")[0])
    parser.add_argument("--joints", nargs="+", default=["LHipPitch"], help="CPG networks")
    args = parser.parse_args()
    poles = joint_loop_poles()
    print(f"joint loop: {len(poles)} poles, slowest real part {poles.real.max():.3g} 1/s, "
          f"fastest {poles.real.min():.3g} 1/s")
    mult = np.abs(cpg_multipliers(args.joints))
    print(f"walking CPG: {len(mult)} Floquet multipliers, |μ| largest {mult[0]:.6f} "
          f"(the phase), next {mult[1]:.4f}")


if __name__ == "__main__":
    main()

"""Figures of learning runs: teaching against regenerated trajectories, and the basic frequency's
convergence."""

import numpy as np

from drake_cpg.cpg.signals import alignment
from drake_cpg.sim.viz import new_figure, save_figure


def learning_figure(signal, result, path, columns: list[str] | None = None) -> None:
    """Teaching vs regenerated trajectories (aligned on the best shift) of `columns` (default:
    all) and the learned frequency over teaching time."""
    shown = [signal.names.index(c) for c in columns] if columns else range(len(signal.names))
    M = len(shown)
    fig, axes = new_figure(M + 1, size=(8.0, 2.2), sharex=False)
    t_reg, q_reg = result.regeneration
    period = 2 * np.pi / result.network.frequency
    tau = np.linspace(0, 2 * period, 400)
    teach = signal.at(signal.time[0] + tau)
    start = alignment(t_reg, q_reg, signal, period)[1] if t_reg.size else 0.0
    for row, j in enumerate(shown):
        name, ax = signal.names[j], axes[row]
        ax.plot(tau, teach[j], "k-", lw=2, label="teaching")
        if t_reg.size:
            ax.plot(tau, np.interp(start + tau, t_reg, q_reg[j]), "r--",
                    label=f"regenerated ({result.errors[j]:.2%})")
        ax.set_ylabel(name)
        ax.legend(loc="upper right", fontsize=8)
    axes[M - 1].set_xlabel("time (s): two periods; regeneration free-running, best shift")
    ax = axes[M]
    tr = result.frequency_trace
    if tr.size:
        ax.plot(tr[0], tr[1] / (2 * np.pi), "b.-")
    ax.set_xlabel("teaching time (s)")
    ax.set_ylabel("basic frequency (Hz)")
    fig.tight_layout()
    save_figure(fig, path)

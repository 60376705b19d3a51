"""Figures of learning runs (matplotlib, Agg backend, written atomically)."""

import io

import matplotlib

matplotlib.use("Agg")
import matplotlib.pyplot as plt  # noqa: E402
import numpy as np  # noqa: E402

from drake_cpg.cpg.signals import alignment  # noqa: E402
from drake_cpg.io import atomic_write  # noqa: E402


def save_figure(fig, path) -> None:
    buf = io.BytesIO()
    fig.savefig(buf, format="png", dpi=110)
    plt.close(fig)
    atomic_write(path, buf.getvalue())


def learning_figure(signal, result, path) -> None:
    """Teaching vs regenerated trajectories (aligned on the best shift) and the learned
    frequency over teaching time."""
    M = len(signal.names)
    fig, axes = plt.subplots(M + 1, 1, figsize=(8, 2.2 * (M + 1)), squeeze=False)
    t_reg, q_reg = result.regeneration
    period = 2 * np.pi / result.network.frequency
    tau = np.linspace(0, 2 * period, 400)
    teach = signal.at(signal.time[0] + tau)
    start = alignment(t_reg, q_reg, signal, period)[1] if t_reg.size else 0.0
    for j, name in enumerate(signal.names):
        ax = axes[j, 0]
        ax.plot(tau, teach[j], "k-", lw=2, label="teaching")
        if t_reg.size:
            ax.plot(tau, np.interp(start + tau, t_reg, q_reg[j]), "r--",
                    label=f"regenerated ({result.errors[j]:.2%})")
        ax.set_ylabel(name)
        ax.legend(loc="upper right", fontsize=8)
    axes[M - 1, 0].set_xlabel("time (s): two periods; regeneration free-running, best shift")
    ax = axes[M, 0]
    tr = result.frequency_trace
    if tr.size:
        ax.plot(tr[0], tr[1] / (2 * np.pi), "b.-")
    ax.set_xlabel("teaching time (s)")
    ax.set_ylabel("basic frequency (Hz)")
    fig.tight_layout()
    save_figure(fig, path)

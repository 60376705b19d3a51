"""`make bench` section: two-stage learning vs the PCPG baseline on the same signals, the same
teaching replay and the same integrator (drake_cpg.cpg.train)."""

import math

import numpy as np

from drake_cpg.bench import Section
from drake_cpg.cpg import learning, pcpg, train
from drake_cpg.cpg.signals import TeachingSignal, make_signal

FREQUENCY_HZ = 1.3


def benchmark_signals(duration: float = 20.0, seed: int = 0) -> dict[str, TeachingSignal]:
    """The four benchmark teaching signals at 1.3 Hz, 200 samples/s."""
    t = np.arange(0.0, duration, 0.005)
    w = 2 * math.pi * FREQUENCY_HZ * t
    gait = gait_signal(t, 5)
    rng = np.random.default_rng(seed)
    noise = 0.005 * np.std(gait) * rng.standard_normal(t.size)
    return {
        "sine": make_signal(t, 0.4 * np.sin(w) + 0.1, ["sine"]),
        "gait-like (5 harmonics, 2nd dominant)": make_signal(t, gait, ["gait"]),
        "square-ish (tanh 3 sin)": make_signal(t, 0.3 * np.tanh(3 * np.sin(w)), ["square"]),
        "gait-like + 0.5 % noise": make_signal(t, gait + noise, ["noisy"]),
    }


def gait_signal(t: np.ndarray, harmonics: int, seed: int = 0) -> np.ndarray:
    """Gait-like: `harmonics` harmonics of FREQUENCY_HZ, the second dominant, seeded phases."""
    rng = np.random.default_rng(seed)
    amps = 0.3 / np.arange(1, harmonics + 1) ** 1.2
    amps[1] = 1.0
    ph = rng.uniform(0, 2 * math.pi, harmonics)
    w = 2 * math.pi * FREQUENCY_HZ * t
    return 0.3 * sum(a * np.sin((k + 1) * w + p) for k, (a, p) in enumerate(zip(amps, ph,
                                                                               strict=True)))


def targets(quick: bool = False) -> Section:
    """The issue's done-when figures, measured (quick: the 8-harmonic gait signal only)."""
    from drake_cpg.cpg import analysis

    t = np.arange(0.0, 8.0 if quick else 12.0, 0.005)
    rows, figures = [], {}
    sine = train.learn_two_stage(make_signal(t, 0.4 * np.sin(2 * math.pi * FREQUENCY_HZ * t)))
    f_err = abs(sine.frequency_hz - FREQUENCY_HZ) / FREQUENCY_HZ
    rows.append(["1.3 Hz sine: frequency error", "< 0.1 %", f"{f_err:.1e}"])
    rows.append(["1.3 Hz sine: relative RMS error", "< 0.5 %", f"{sine.errors.max():.4%}"])
    figures.update(sine_frequency_error=f_err, sine_error=float(sine.errors.max()))
    worst_f, worst_e, worst_kick = 0.0, 0.0, 0.0
    for h in ([8] if quick else range(2, 9)):
        r = train.learn_two_stage(make_signal(t, gait_signal(t, h)))
        worst_f = max(worst_f, abs(r.frequency_hz - FREQUENCY_HZ) / FREQUENCY_HZ)
        worst_e = max(worst_e, float(r.errors.max()))
        worst_kick = max(worst_kick, float(analysis.kick_recovery(r.network, kick=0.5)[0]))
    rows.append(["gait-like, 2-8 harmonics, 2nd dominant: fundamental error (worst)",
                 "< 0.2 %", f"{worst_f:.1e}"])
    rows.append(["gait-like, 2-8 harmonics: relative RMS error (worst)", "< 2 %",
                 f"{worst_e:.3%}"])
    rows.append(["kicked by half an amplitude: periods back within 1 % of the cycle (worst)",
                 "< 3", f"{worst_kick:.2f}"])
    figures.update(gait_frequency_error=worst_f, gait_error=worst_e,
                   kick_recovery_periods=worst_kick)
    return Section(title="CPG learning: done-when targets", columns=["quantity", "target",
                                                                     "measured"],
                   rows=rows, figures=figures,
                   notes=f"{t[-1]:.0f} s teaching signals at 200 samples/s. The online "
                         "frequency change "
                         "is measured by examples/learn_signal.py (speedup_waveform_error).")


def _fmt(periods: float | None, limit: float) -> str:
    return f"{periods:.1f}" if periods is not None else f"> {limit:g} (not reached)"


def sections(quick: bool) -> list[Section]:
    return [targets(quick), comparison(quick)]


def comparison(quick: bool) -> Section:
    """Two-stage learning against PCPG on the benchmark signals (quick: two signals, PCPG
    stopped at 4 periods)."""
    max_periods = 4.0 if quick else 300.0
    rows, figures = [], {}
    sigs = benchmark_signals(duration=8.0 if quick else 20.0)
    keys = ("sine", "gait", "square", "noisy")
    for key, (name, sig) in list(zip(keys, sigs.items(), strict=True))[:2 if quick else 4]:
        two = train.learn_two_stage(sig, learning.TwoStageConfig())  # stops by itself
        one = train.learn_pcpg(sig, pcpg.PcpgConfig(), max_periods, stop_at_target=True)
        f_err = abs(two.frequency_hz - FREQUENCY_HZ) / FREQUENCY_HZ
        ratio = ((one.periods_to_1pct or max_periods) / two.periods_to_1pct
                 if two.periods_to_1pct else math.nan)
        rows.append([name, _fmt(two.periods_to_1pct, max_periods), f"{two.learn_wall_s:.2f}",
                     f"{two.errors.max():.3%}", f"{f_err:.1e}",
                     _fmt(one.periods_to_1pct, max_periods), f"{one.learn_wall_s:.1f}",
                     f"{one.errors.max():.2%}",
                     f"{'>= ' if one.periods_to_1pct is None else ''}{ratio:.1f}"])
        figures[f"two_stage_periods_to_1pct_{key}"] = float(two.periods_to_1pct or math.nan)
        figures[f"two_stage_wall_s_{key}"] = two.learn_wall_s
        figures[f"two_stage_error_{key}"] = float(two.errors.max())
        figures[f"two_stage_frequency_error_{key}"] = f_err
        figures[f"pcpg_periods_to_1pct_{key}"] = float(one.periods_to_1pct or math.nan)
        figures[f"pcpg_wall_s_{key}"] = one.learn_wall_s
        figures[f"period_ratio_{key}"] = float(ratio)
    notes = (f"Teaching signals at {FREQUENCY_HZ} Hz, 200 samples/s, replayed cyclically; both "
             f"methods integrated by Drake's RK3 (accuracy {train.SIMULATOR.accuracy:g}). "
             "Periods to 1 %: teaching periods consumed until free-running regeneration "
             "(learning off) matched the signal within 1 % relative RMS over two periods; "
             "PCPG is scored every period up to 10, then every ~10 %. PCPG: "
             "Righetti & Ijspeert's settings (8 neurons, epsilon 0.9, eta 0.5, tau 2), initial "
             "frequencies seeded around the coarse rhythm; stopped at 1 % or "
             f"{max_periods:g} periods. Wall time: learning only.")
    return Section(
        title="CPG learning: two-stage vs PCPG" + (" (quick)" if quick else ""),
        columns=["signal", "two-stage periods to 1 %", "two-stage wall (s)",
                 "two-stage error", "frequency error", "PCPG periods to 1 %",
                 "PCPG wall (s)", "PCPG error at stop", "period ratio"],
        rows=rows, figures=figures, notes=notes)

"""Teaching signals: CSV reading with validation, the coarse period estimate, detrending and
the regeneration error.

The coarse period is the first deep dip of the cumulative-mean-normalised difference function
of the YIN pitch estimator (A. de Cheveigne, H. Kawahara, "YIN, a fundamental frequency
estimator for speech and music", J. Acoust. Soc. Am. 111(4):1917-1930, 2002.
doi:10.1121/1.1458024). The difference function compares the signal with itself one lag
later, so the fundamental period gives a dip even when a harmonic carries most of the power,
and the smallest lag with a deep dip is the fundamental rather than a multiple of it.
"""

from __future__ import annotations

import csv
import math
from dataclasses import dataclass, replace
from pathlib import Path

import numpy as np
from scipy.interpolate import CubicSpline
from scipy.optimize import minimize_scalar

from drake_cpg.errors import InputError

MIN_SAMPLES = 16
YIN_THRESHOLD = 0.15  # a dip below this counts as "the signal repeats at this lag"


@dataclass
class TeachingSignal:
    """Samples of one or more teaching trajectories on a common, strictly increasing time base."""

    time: np.ndarray  # (n,) s
    values: np.ndarray  # (M, n), one row per column (output units, e.g. rad)
    names: list[str]
    replay: float = 0.0  # length replayed cyclically (s); 0: the whole file

    @property
    def duration(self) -> float:
        return float(self.time[-1] - self.time[0])

    @property
    def replay_length(self) -> float:
        return self.replay or self.duration

    def at(self, t) -> np.ndarray:
        """(M, len(t)) values by linear interpolation, replayed cyclically: time t maps to
        time[0] + (t - time[0]) mod replay_length."""
        tau = self.time[0] + np.mod(np.asarray(t, dtype=float) - self.time[0],
                                    self.replay_length)
        return np.array([np.interp(tau, self.time, v) for v in self.values])


def make_signal(time, values, names: list[str] | None = None) -> TeachingSignal:
    """Validates samples given as arrays (values (n,) or (M, n))."""
    t = np.asarray(time, dtype=float)
    v = np.atleast_2d(np.asarray(values, dtype=float))
    names = names or [f"q{j}" for j in range(v.shape[0])]
    if t.ndim != 1 or v.shape[1] != t.size or len(names) != v.shape[0]:
        raise InputError(f"time has {t.size} samples but values have shape {v.shape}")
    if t.size < MIN_SAMPLES:
        raise InputError(f"only {t.size} samples; at least {MIN_SAMPLES} are needed")
    if not np.all(np.isfinite(t)):
        raise InputError("time column holds NaN or inf")
    bad = np.argwhere(~np.isfinite(v))
    if bad.size:
        j, i = bad[0]
        raise InputError(f"column {names[j]!r} holds NaN or inf (row {i + 1} of the data)")
    steps = np.diff(t)
    if np.any(steps <= 0):
        i = int(np.argmax(steps <= 0))
        raise InputError(f"time is not strictly increasing at data row {i + 2} "
                         f"({t[i]:g} then {t[i + 1]:g})")
    for j, name in enumerate(names):
        if np.ptp(v[j]) <= 1e-9 * max(1.0, float(np.max(np.abs(v[j])))):
            raise InputError(f"column {name!r} is constant: nothing to learn")
    return TeachingSignal(time=t, values=v, names=list(names))


def whole_periods(signal: TeachingSignal, period: float) -> TeachingSignal:
    """The signal replayed over the largest whole number of periods it holds, so the replay
    wraps without a phase jump."""
    n = math.floor(signal.duration / period * (1 + 1e-9))
    if n < 2:
        raise InputError(f"the signal holds {signal.duration / period:.2f} periods of "
                         f"{period:.4g} s: fewer than two periods")
    return replace(signal, replay=n * period)


def read_csv(path: str | Path, columns: list[str] | None = None) -> TeachingSignal:
    """Reads a CSV with a header row: time (s) first, then one column per trajectory."""
    p = Path(path)
    if not p.is_file():
        raise InputError(f"signal file not found: {p}")
    try:
        with open(p, newline="") as f:
            rows = [r for r in csv.reader(f) if r and any(c.strip() for c in r)]
    except (OSError, UnicodeDecodeError, csv.Error) as e:
        raise InputError(f"cannot read {p}: {e}") from None
    if len(rows) < 2:
        raise InputError(f"{p} needs a header row and data rows")
    header = [h.strip() for h in rows[0]]
    if len(header) < 2:
        raise InputError(f"{p} needs a time column and at least one signal column")
    wanted = columns or header[1:]
    for name in wanted:
        if name not in header[1:]:
            raise InputError(f"unknown column {name!r}; the file has {', '.join(header[1:])}")
    data = np.empty((len(rows) - 1, len(header)))
    for i, row in enumerate(rows[1:], start=2):
        if len(row) != len(header):
            raise InputError(f"{p} line {i}: {len(row)} cells, the header has {len(header)}")
        for k, cell in enumerate(row):
            try:
                data[i - 2, k] = float(cell)
            except ValueError:
                raise InputError(f"{p} line {i}, column {header[k]!r}: "
                                 f"{cell.strip()!r} is not a number") from None
    idx = [header.index(n) for n in wanted]
    return make_signal(data[:, 0], data[:, idx].T, list(wanted))


def resample(signal: TeachingSignal):
    """(t, values) on a uniform grid over the file (non-uniform samples interpolated)."""
    m = int(np.clip(4 * signal.time.size, 4096, 100_000))
    t = np.linspace(signal.time[0], signal.time[-1], m)
    return t, np.array([np.interp(t, signal.time, v) for v in signal.values])


def _cmndf(v: np.ndarray, max_lag: int) -> np.ndarray:
    """YIN's cumulative-mean-normalised difference d'(tau), tau = 0..max_lag (samples)."""
    n = v.size
    d = np.array([np.mean((v[: n - tau] - v[tau:]) ** 2) for tau in range(max_lag + 1)])
    d[0] = 0.0
    cum = np.cumsum(d[1:]) / np.arange(1, max_lag + 1)
    out = np.ones(max_lag + 1)
    out[1:] = d[1:] / np.maximum(cum, 1e-300)
    return out


def estimate_period(signal: TeachingSignal) -> float:
    """Coarse fundamental period (s) shared by all columns, from YIN's first deep dip.

    Raises InputError when no column repeats within half the file (fewer than two periods,
    or not oscillating)."""
    # No detrending: differences cancel a DC offset exactly, and a slow drift only adds a
    # smooth (drift * lag)^2 term (a linear fit over non-whole periods would bend the signal).
    t, v = resample(signal)
    dt = t[1] - t[0]
    # Coarse grid for the search, then parabolic refinement on the fine grid.
    step = max(1, t.size // 2000)
    vc, dtc = v[:, ::step], dt * step
    max_lag = vc.shape[1] // 2
    if max_lag < 4:
        raise InputError("too few samples to find a period")
    periods, clarity = [], []
    for j in range(v.shape[0]):
        d = _cmndf(vc[j], max_lag)
        below = np.flatnonzero(d[2:] < YIN_THRESHOLD) + 2
        if below.size == 0:
            periods.append(math.nan)
            clarity.append(float(np.min(d[2:])))
            continue
        k = below[0]
        while k + 1 <= max_lag and d[k + 1] < d[k]:
            k += 1  # walk to the bottom of that dip
        if k >= max_lag:
            periods.append(math.nan)
            clarity.append(float(d[k]))
            continue
        a, b, c = d[k - 1], d[k], d[k + 1]
        shift = 0.5 * (a - c) / (a - 2 * b + c) if (a - 2 * b + c) > 0 else 0.0
        periods.append((k + shift) * dtc)
        clarity.append(float(b))
    if all(math.isnan(p) for p in periods):
        raise InputError("the signal does not repeat within half its duration: it holds fewer "
                         "than two periods or does not oscillate")
    # The shared fundamental is the longest of the columns' periods (a column may hold only a
    # harmonic of it).
    return float(np.nanmax(periods))


def moving_average(t: np.ndarray, v: np.ndarray, width: float, period: float) -> np.ndarray:
    """Centred moving average of `width` seconds over uniform samples t, rows of v.

    The ends are padded with the samples one `period` away (the signal repeats), so a
    one-period average keeps only the DC offset and slow drift, and the ends are not bent."""
    dt = t[1] - t[0]
    w = max(1, int(round(width / dt)))
    shift = int(round(period / dt))
    left, right = w // 2, w - 1 - w // 2
    if v.shape[1] < shift + w:
        raise InputError("the signal holds fewer than two periods")
    padded = np.concatenate([v[:, shift - left:shift], v, v[:, -shift:-shift + right or None]],
                            axis=1)
    c = np.cumsum(np.pad(padded, ((0, 0), (1, 0))), axis=1)
    return (c[:, w:] - c[:, :-w]) / w


def relative_rms_error(time: np.ndarray, regenerated: np.ndarray, signal: TeachingSignal,
                       period: float) -> np.ndarray:
    """Per-column errors of `alignment` (the scored regeneration error)."""
    return alignment(time, regenerated, signal, period)[0]


def alignment(time: np.ndarray, regenerated: np.ndarray, signal: TeachingSignal,
              period: float) -> tuple[np.ndarray, float]:
    """Per column: RMS of regenerated minus teaching over two periods, divided by the teaching
    signal's RMS about its mean.

    `regenerated` (M, n) is sampled uniformly at `time` over at least three periods; its last
    three periods are searched for the two-period window that best matches the first two
    periods of the file (a free-running oscillator keeps an arbitrary phase), so frequency
    errors still show as drift within the window. Returns (errors, start time of the window
    in `time`)."""
    dt = time[1] - time[0]
    n2 = int(round(2 * period / dt))
    n_shift = int(round(period / dt))
    if time.size < n2 + n_shift:
        raise ValueError("regeneration shorter than three periods")
    tau = dt * np.arange(n2)
    ref = signal.at(signal.time[0] + tau)
    scale = np.sqrt(np.mean((signal.values - signal.values.mean(axis=1, keepdims=True)) ** 2,
                            axis=1))
    start = time[-(n2 + n_shift)]
    spline = CubicSpline(time, regenerated, axis=1)

    def err(shift):  # per-column mean squared error at a time shift (s)
        return np.mean((spline(start + shift + tau) - ref) ** 2, axis=1)

    # One shift for all columns (they share a rhythm): grid search, then refine in between.
    coarse = np.array([err(k * dt).sum() for k in range(n_shift + 1)])
    k = int(np.argmin(coarse))
    lo, hi = max(k - 1, 0) * dt, min(k + 1, n_shift) * dt
    best = minimize_scalar(lambda s: err(s).sum(), bounds=(lo, hi), method="bounded",
                           options={"xatol": dt * 1e-4}).x
    return np.sqrt(err(best)) / scale, float(start + best)

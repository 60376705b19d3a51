"""What a walking run achieved, from its logs: pose, distance, speed, path error, payoff, and
where it stopped."""

import math

import numpy as np

from drake_cpg.errors import InputError
from drake_cpg.hldu.paths import (
    PathSpec,
    fit_circle,
    heading_error,
    lateral_error,
    path_length,
    progress,
    sample,
)
from drake_cpg.mlr.payoff import PayoffConfig, payoff
from drake_cpg.nao.joints import MOTORS, facts, motor_velocity_ratio, overspeed
from drake_cpg.nao.world import GRAVITY
from drake_cpg.sim.metrics import fall_time, torso_pose
from drake_cpg.sim.runtime import RunLogs
from drake_cpg.sim.viz import save_figure

# The torso is at rest once it stays this close to where it ends (m): more than its sway in a
# stand (millimetres), less than a step.
REST_RADIUS_M = 0.01


def summarise_walk(logs: RunLogs, path: PathSpec, duration: float, wall: float,
                   payoff_config: PayoffConfig | None = None, settle_s: float = 1.0) -> dict:
    """The walk's figures. Speed, path error and circle fit use the samples after `settle_s`
    (gait onset) and before a fall."""
    t, state = logs.t, logs["plant_state"]
    pose = torso_pose(state)
    xy, yaw = pose[:, :2], pose[:, 2]
    fell_at = fall_time(t, state)
    upright = t < fell_at if fell_at is not None else np.ones_like(t, dtype=bool)
    walking = upright & (t >= min(settle_s, t[-1] / 2))
    tw, xyw = t[walking], xy[walking]
    s = progress(path, xyw)
    span = float(tw[-1] - tw[0]) if len(tw) > 1 else 0.0
    lateral = lateral_error(path, xyw)
    radius = math.inf
    if path.kind == "arc" and len(xyw) > 10:
        radius = fit_circle(xyw)[1]
    foot_total = logs["foot_forces"].sum(axis=1)
    return {
        "fell": fell_at is not None,
        "fell_at_s": fell_at,
        "duration_s": float(duration),
        "distance_m": float(np.linalg.norm(np.diff(xy[upright], axis=0), axis=1).sum()),
        "forward_speed_mps": float((s[-1] - s[0]) / span) if span > 0 else 0.0,
        "final_pose": [float(xy[-1, 0]), float(xy[-1, 1]), float(yaw[-1])],
        "lateral_rmse_m": float(np.sqrt(np.mean(lateral**2))) if len(lateral) else math.nan,
        "lateral_drift_m": float(lateral[-1]) if len(lateral) else math.nan,
        "fitted_radius_m": radius if path.kind == "arc" else None,
        "payoff": payoff(t, xy, logs["gyro"], foot_total, path,
                         facts()["total_mass_kg"] * GRAVITY,
                         fell_at, payoff_config),
        "max_velocity_ratio": motor_velocity_ratio(logs["estimated_state"][:, len(MOTORS):]),
        "overspeed": overspeed(logs.t, logs["estimated_state"][:, len(MOTORS):]),
        "realtime_factor": float(duration / wall) if wall > 0 else math.inf,
    }


def stop_summary(logs: RunLogs, path: PathSpec, stop_at_s: float | None = None,
                 period_s: float = 0.01) -> dict | None:
    """Where the robot stopped against where it should have, once the HLDU's commanded speed
    fell to 0 (None if it never did):

    - kind: "time" if it fell at `stop_at_s` (within the HLDU's `period_s`), else "end" (the
      path's end);
    - commanded_xy (m): the path's end, or the torso's position when the command fell;
    - stopped_xy (m): the torso's position at the end of the run, or at its fall;
    - error_m: their distance; command_zero_s: when the command fell;
    - at_s: when the torso came to rest (within REST_RADIUS_M of stopped_xy from then on);
      stood_s: how long it stood from then (to the end of the run, or the fall);
    - fell_after: whether it fell after the command fell.
    """
    t, state = logs.t, logs["plant_state"]
    zero = np.flatnonzero(logs["command"][:, 1] <= 0.0)
    if not zero.size:
        return None
    i = int(zero[0])
    xy = torso_pose(state)[:, :2]
    fell_at = fall_time(t, state)
    last = int(np.searchsorted(t, fell_at)) if fell_at is not None else len(t) - 1
    last = max(last, i)
    at_end = stop_at_s is None or t[i] < stop_at_s - period_s
    commanded = sample(path, [path_length(path)])[0] if at_end else xy[i]
    stopped = xy[last]
    away = np.flatnonzero(np.linalg.norm(xy[i:last + 1] - stopped, axis=1) > REST_RADIUS_M)
    rest = i + (int(away[-1]) + 1 if away.size else 0)
    return {
        "kind": "end" if at_end else "time",
        "commanded_xy": [float(v) for v in commanded],
        "stopped_xy": [float(v) for v in stopped],
        "error_m": float(np.linalg.norm(stopped - commanded)),
        "command_zero_s": float(t[i]),
        "at_s": float(t[rest]),
        "stood_s": float(t[last] - t[rest]),
        "fell_after": fell_at is not None and fell_at >= t[i],
    }


def vision_summary(logs: RunLogs, path: PathSpec, period_s: float, frames: int,
                   render_s: float, processing_s: float, from_s: float = 0.0) -> dict:
    """How well the camera saw the path: its estimates against the plant's ground truth at
    the instants they describe (the estimate of the update at k·P describes the robot at k·P,
    drake_cpg.hldu.vision.PathVision; a log at k·P holds the value from before that update,
    the next one the value it set), over the frames from `from_s` on that saw the
    path (the walk scores them from its settling time, as its other figures); the frames lost
    (path_lost) over the whole run; the wall time per frame of rendering and processing."""
    t, state = logs.t, logs["plant_state"]
    pose = torso_pose(state)
    s = progress(path, pose[:, :2])
    k = np.arange(2, int(t[-1] / period_s))
    held = np.minimum(np.searchsorted(t, k * period_s + 1e-9), len(t) - 1)
    taken = np.minimum(np.searchsorted(t, k * period_s - 1e-9), len(t) - 1)
    saw = logs["vision_lost"][held, 0] < 0.5
    seen = saw & (k * period_s >= from_s - 1e-9)
    estimate = logs["vision_estimate"][held][seen]
    lateral = lateral_error(path, pose[taken, :2][seen], s=s[taken][seen])
    heading = heading_error(path, pose[taken, :2][seen], pose[taken, 2][seen], s=s[taken][seen])

    def rms(e):
        return float(np.sqrt(np.mean(e**2))) if e.size else math.nan

    per_frame = 1e3 / max(frames, 1)
    return {
        "frames": int(frames), "lost_frames": int((~saw).sum()), "scored_from_s": from_s,
        "lateral_estimate_rmse_m": rms(estimate[:, 0] - lateral),
        "heading_estimate_rmse_deg": math.degrees(rms(np.angle(np.exp(
            1j * (estimate[:, 1] - heading))))),
        "ms_per_frame": (render_s + processing_s) * per_frame,
        "render_ms_per_frame": render_s * per_frame,
        "processing_ms_per_frame": processing_s * per_frame,
    }


def plot_walk(logs: RunLogs, path: PathSpec, path_out, joints: list[int] | None = None,
              title: str = "NAO walking") -> None:
    """Top-down torso path with the commanded one; desired and measured joint angles."""
    joints = joints if joints is not None else [MOTORS.index(m) for m in (
        "LHipPitch", "LKneePitch", "LAnklePitch", "LHipRoll", "LHipYawPitch", "RShoulderPitch")]
    from matplotlib.figure import Figure

    fig = Figure(figsize=(12, 7))
    grid = fig.add_gridspec(len(joints), 2, width_ratios=[1.1, 1.4])
    top = fig.add_subplot(grid[:, 0])
    _top_down(top, logs, path)
    top.set_title(title)
    desired, measured = logs["desired_state"], logs["estimated_state"]
    ax = None
    for row, j in enumerate(joints):
        ax = fig.add_subplot(grid[row, 1], sharex=ax)
        ax.plot(logs.t, desired[:, j], lw=1, label="desired")
        ax.plot(logs.t, measured[:, j], lw=1, label="measured")
        ax.set_ylabel(f"{MOTORS[j]}\n(rad)", fontsize=7)
        ax.tick_params(labelsize=7)
        ax.grid(alpha=0.3)
        if row == 0:
            ax.legend(loc="upper right", fontsize=7, ncol=2)
    ax.set_xlabel("time (s)")
    save_figure(fig, path_out)


def achieved_speed(t, s, window_s: float = 1.0) -> tuple[np.ndarray, np.ndarray]:
    """The robot's speed along the path over the last `window_s` (a gait cycle or two, over
    which the torso's sway within a step averages out), from its progress s (m) sampled at
    uniform times t (s): (times from t[0] + window_s on, speeds m/s)."""
    t, s = np.asarray(t, dtype=float), np.asarray(s, dtype=float)
    if t.shape != s.shape or t.ndim != 1:
        raise InputError(f"times and progress must be two arrays of one length, got shapes "
                         f"{t.shape} and {s.shape}")
    w = round(window_s / (t[1] - t[0])) if len(t) > 1 else 0
    if not 0 < w < len(t):
        raise InputError(f"a {window_s:g} s window needs a log longer than it, with at least "
                         f"two samples; got {len(t)} samples over {t[-1] - t[0]:g} s")
    return t[w:], (s[w:] - s[:-w]) / (t[w:] - t[:-w])


def plot_speed_profile(logs: RunLogs, path: PathSpec, path_out,
                       title: str = "NAO: commanded and achieved speed") -> None:
    """The commanded speed (the HLDU's) and the achieved one (over the last second) against
    time, beside the top-down torso path with the commanded one."""
    from matplotlib.figure import Figure

    fig = Figure(figsize=(12, 4.5))
    grid = fig.add_gridspec(1, 2, width_ratios=[1.6, 1.0])
    ax, top = fig.add_subplot(grid[0, 0]), fig.add_subplot(grid[0, 1])
    xy = logs["plant_state"][:, 4:6]
    ax.plot(logs.t, logs["command"][:, 1], "k--", lw=1.2, label="commanded (HLDU)")
    ax.plot(*achieved_speed(logs.t, progress(path, xy)), lw=2,
            label="achieved (progress over the last 1 s)")
    ax.set_ylim(bottom=0.0)
    ax.set_xlabel("time (s)")
    ax.set_ylabel("speed along the path (m/s)")
    ax.grid(alpha=0.3)
    ax.legend(loc="best", fontsize=8)
    ax.set_title(title)
    _top_down(top, logs, path)
    save_figure(fig, path_out)


def _top_down(ax, logs: RunLogs, path: PathSpec) -> None:
    """The torso's path from above against the commanded one (to its end, or a little past
    the torso's reach)."""
    xy = logs["plant_state"][:, 4:6]
    end = path_length(path)
    if end == math.inf:
        end = max(0.5, float(progress(path, xy).max()) * 1.1)
    ref = sample(path, np.linspace(0, end, 400))
    ax.plot(ref[:, 0], ref[:, 1], "k--", lw=1, label="commanded path")
    ax.plot(xy[:, 0], xy[:, 1], lw=2, label="torso")
    ax.plot(xy[-1, 0], xy[-1, 1], "o")
    ax.set_aspect("equal", adjustable="datalim")
    ax.set_xlabel("x (m)")
    ax.set_ylabel("y (m)")
    ax.grid(alpha=0.3)
    ax.legend(loc="best", fontsize=8)

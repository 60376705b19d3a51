"""NAO follows a path of your own waypoints by its own camera: a spline through them is laid on
the ground as a red strip, the HLDU steers from what the camera sees of it.

    python examples/vision_waypoints.py --duration 20 --frames frames/
"""

import argparse

from drake_cpg.apps.walk import WalkScenario, run_walk
from drake_cpg.apps.walk_metrics import plot_walk
from drake_cpg.hldu.paths import PathSpec

WAYPOINTS = [[0.0, 0.0], [1.0, 0.3], [2.0, -0.2], [3.0, 0.2], [4.0, 0.0]]  # m, ground frame


def run(waypoints=WAYPOINTS, duration: float = 20.0, frames: str = "",
        plot: str | None = None) -> dict:
    """Walks the spline through `waypoints` with vision feedback; `frames`: a directory for
    what the camera saw (the detected strip marked). Returns the run's summary, with the
    vision figures under "vision"."""
    scenario = WalkScenario(path=PathSpec(kind="spline", waypoints=waypoints),
                            simulation_duration=duration, camera_record=frames)
    scenario.hldu.mode = "vision"
    result = run_walk(scenario)
    if plot:
        plot_walk(result.logs, scenario.path, plot, title="NAO on a spline, by vision")
    return result.summary


def main() -> None:
    parser = argparse.ArgumentParser(description=__doc__)
    parser.add_argument("--duration", type=float, default=20.0)
    parser.add_argument("--frames", default="", help="directory for the camera's frames")
    parser.add_argument("--plot", default="vision_spline.png")
    args = parser.parse_args()
    summary = run(duration=args.duration, frames=args.frames, plot=args.plot)
    print({k: summary[k] for k in ("fell", "forward_speed_mps", "lateral_rmse_m")},
          {k: summary["vision"][k] for k in ("lateral_estimate_rmse_m",
                                             "heading_estimate_rmse_deg", "ms_per_frame")})


if __name__ == "__main__":
    main()

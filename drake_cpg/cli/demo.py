"""`drake-cpg demo`: the main job on embedded defaults (for now: NAO standing, then pushed)."""

from __future__ import annotations

from pathlib import Path


def add_parser(sub) -> None:
    p = sub.add_parser("demo", help="run the demo on embedded defaults, write replay and plots")
    p.add_argument("--out", default="out", help="output folder (default: out)")
    p.add_argument("--duration", type=float, default=5.0, help="simulated time, s")
    p.set_defaults(func=run)


def run(args) -> int:
    from drake_cpg.cli.common import print_summary
    from drake_cpg.stand import StandScenario, plot_stand, run_stand
    from drake_cpg.viz import make_meshcat, recording

    out = Path(args.out)
    scenario = StandScenario(simulation_duration=args.duration)
    scenario.push.impulse_Ns = 1.0
    scenario.validate()
    meshcat = make_meshcat(live=False)
    html, png = out / "stand.html", out / "stand.png"
    with recording(meshcat, html):
        result = run_stand(scenario, meshcat)
    plot_stand(result.logs, png)
    print_summary(result.summary, as_json=False)
    print(f"wrote {html} (open in a browser) and {png}")
    return 0

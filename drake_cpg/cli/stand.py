"""`drake-cpg stand`: NAO holds its standing pose under the LLJ, optionally pushed."""

from __future__ import annotations

from drake_cpg.cli.common import (
    add_output_args,
    add_world_args,
    apply_world_args,
    check_output_path,
    print_summary,
)


def add_parser(sub) -> None:
    p = sub.add_parser("stand", help="keep NAO standing (LLJ PID), report sensors and falls",
                       description="Simulate NAO standing under the joint PID layer. "
                       "Exit 2 on bad input.")
    add_world_args(p)
    add_output_args(p)
    p.set_defaults(func=run)


def run(args) -> int:
    from drake_cpg.io import load_yaml_typed
    from drake_cpg.stand import StandScenario, plot_stand, run_stand
    from drake_cpg.viz import hold_for_viewer, make_meshcat, recording

    check_output_path(args.record, ".html", "--record")
    check_output_path(args.plot, ".png", "--plot")
    scenario = load_yaml_typed(args.config, StandScenario) if args.config else StandScenario()
    apply_world_args(args, scenario)
    scenario.validate()
    meshcat = make_meshcat(live=args.meshcat) if (args.meshcat or args.record) else None
    with recording(meshcat, args.record):
        result = run_stand(scenario, meshcat, realtime=args.meshcat)
    if args.plot:
        plot_stand(result.logs, args.plot)
    print_summary(result.summary, args.json)
    if args.meshcat:
        hold_for_viewer(meshcat)
    return 0

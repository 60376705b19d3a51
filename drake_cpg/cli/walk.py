"""`drake-cpg walk`: NAO walks a straight line or an arc under the CPG layer."""

from drake_cpg.cli.common import (
    add_output_args,
    add_world_args,
    apply_world_args,
    check_output_path,
    print_summary,
)


def add_parser(sub) -> None:
    p = sub.add_parser("walk", help="walk NAO along a path with the CPG layer",
                       description="Simulate NAO walking under CPG → LLJ with the sensors fed "
                       "back. Arcs get the default curvature → turn mapping, to which a "
                       "policy's own turn is added (scenario use_default_turn: false turns it "
                       "off). Exit 2 on bad input.")
    add_world_args(p)
    p.add_argument("--path", choices=("straight", "arc"), help="commanded path")
    p.add_argument("--radius", type=float, metavar="R", help="arc radius, m (> 0)")
    p.add_argument("--turn", choices=("left", "right"), help="arc direction (default left)")
    p.add_argument("--speed", type=float, metavar="V", help="commanded speed, m/s (payoff)")
    p.add_argument("--policy", metavar="FILE.yaml", help="policy vector (drake_cpg.mlr.policy)")
    p.add_argument("--set", action="append", default=[], metavar="NAME=VALUE",
                   help="set one policy parameter (repeatable)")
    p.add_argument("--feedback-pathways", choices=("on", "off"),
                   help="gyro and foot-pressure feedback into the CPG (default on)")
    p.add_argument("--cpg", metavar="NET.yaml", help="learned CPG network set "
                   "(default: the packaged one)")
    add_output_args(p)
    p.set_defaults(func=run)


def scenario_from_args(args):
    from drake_cpg.io import load_yaml_typed
    from drake_cpg.mlr.policy import Policy
    from drake_cpg.walk import WalkScenario

    scenario = load_yaml_typed(args.config, WalkScenario) if args.config else WalkScenario()
    apply_world_args(args, scenario)
    if args.path is not None:
        scenario.path.kind = args.path
    if args.radius is not None:
        scenario.path.radius = args.radius
    if args.turn is not None:
        scenario.path.turn = args.turn
    if args.speed is not None:
        scenario.path.speed = args.speed
    if args.policy:
        scenario.policy = load_yaml_typed(args.policy, Policy)
    scenario.policy = scenario.policy.with_settings(args.set)
    if args.feedback_pathways is not None:
        scenario.feedback_pathways = args.feedback_pathways == "on"
    if args.cpg:
        scenario.cpg_network = args.cpg
    scenario.validate()
    return scenario


def run(args) -> int:
    from drake_cpg.viz import hold_for_viewer, make_meshcat, recording
    from drake_cpg.walk import run_walk
    from drake_cpg.walk_metrics import plot_walk

    check_output_path(args.record, ".html", "--record")
    check_output_path(args.plot, ".png", "--plot")
    scenario = scenario_from_args(args)
    meshcat = make_meshcat(live=args.meshcat) if (args.meshcat or args.record) else None
    with recording(meshcat, args.record):
        result = run_walk(scenario, meshcat, realtime=args.meshcat)
    if args.plot:
        plot_walk(result.logs, scenario.path, args.plot)
    print_summary(result.summary, args.json)
    if args.meshcat:
        hold_for_viewer(meshcat)
    return 0

"""`drake-cpg walk`: NAO walks a path under the four layers, HLDU → MLR → CPG → LLJ."""

from drake_cpg.cli import common, scenario
from drake_cpg.cli.scenario import Shorthand
from drake_cpg.errors import InputError
from drake_cpg.hldu.paths import KINDS, MIN_TURN_RADIUS_M


def _policy_file(path: str) -> dict:
    """--policy: a policy vector (written to `policy`) or an MLR parameter file (to `mlr`)."""
    from drake_cpg.cpg.policy import Policy
    from drake_cpg.io import load_yaml_typed
    from drake_cpg.mlr.system import MlrParams

    key, schema = ("mlr", MlrParams) if _is_mlr_file(path) else ("policy", Policy)
    return {key: _as_yaml_data(load_yaml_typed(path, schema))}


def _as_yaml_data(value):
    """A dataclass as the plain YAML data it dumps to (every field)."""
    from pydrake.common.yaml import yaml_dump_typed, yaml_load

    return yaml_load(data=yaml_dump_typed(value))


def _settings(items: list[str]) -> dict:
    """--set NAME=VALUE ...: policy entries (checked by name and bounds)."""
    from drake_cpg.cpg.policy import Policy

    policy = Policy().with_settings(items)
    return {f"policy.{name}": getattr(policy, name)
            for name in (item.partition("=")[0].strip() for item in items)}


def _camera_size(text: str) -> dict:
    width, _, height = text.lower().partition("x")
    try:
        return {"hldu.camera.width": int(width), "hldu.camera.height": int(height)}
    except ValueError:
        raise InputError(f"--camera-size takes WIDTHxHEIGHT in pixels, got {text!r}") from None


def _waypoints(path: str) -> dict:
    from drake_cpg.hldu.paths import load_waypoints

    return {"path.waypoints": load_waypoints(path).tolist()}


SHORTHANDS = (
    scenario.DURATION, *scenario.WORLD,
    scenario.seed("world.terrain.seed", "sensor_noise.seed", "hldu.seed"),
    Shorthand("--path", ("path.kind",), "commanded path (default straight)",
              {"choices": KINDS}),
    Shorthand("--waypoints", ("path.waypoints",), "spline waypoints, m: `waypoints: [[0, 0], "
              "[x, y], ...]` (docs/hldu.md)", {"metavar": "FILE.yaml"}, _waypoints),
    Shorthand("--radius", ("path.radius",), f"arc or s-curve radius, m (> 0; s-curve >= "
              f"{MIN_TURN_RADIUS_M:g})", {"type": float, "metavar": "R"}),
    Shorthand("--turn", ("path.turn",), "arc direction, an s-curve's first turn (default "
              "left)", {"choices": ("left", "right")}),
    Shorthand("--length", ("path.length",), "where a straight line or an arc ends, m (> 0): "
              "the robot stops there and stands", {"type": float, "metavar": "L"}),
    Shorthand("--stop-at", ("hldu.stop_at_s",), "the commanded speed falls to 0 at this time, "
              "s (0 to the duration): the robot stops and stands",
              {"type": float, "metavar": "S"}),
    Shorthand("--speed", ("path.speed",), "commanded speed, m/s: the payoff's, and with "
              "--gaits what the MLR walks", {"type": float, "metavar": "V"}),
    Shorthand("--policy", ("policy", "mlr"), "a policy vector (drake_cpg.cpg.policy: the "
              "hand-designed MLR is built around it), or an MLR parameter file (`curvatures:` "
              "and `policies:`, as `drake-cpg train` writes DIR/policy.yaml)",
              {"metavar": "FILE.yaml"}, _policy_file),
    Shorthand("--set", ("policy.NAME",), "set one policy parameter (repeatable)",
              {"action": "append", "default": [], "metavar": "NAME=VALUE"}, _settings),
    Shorthand("--feedback-pathways", ("feedback_pathways",), "gyro and foot-pressure "
              "feedback into the CPG and its balance reflexes (default on)",
              {"choices": ("on", "off")}, lambda v: {"feedback_pathways": v == "on"}),
    Shorthand("--imu-noise", ("sensor_noise.gyro_radps",), "white noise on the gyro, rad/s "
              "(standard deviation, fresh every sensor period)",
              {"type": float, "metavar": "SIGMA"}),
    Shorthand("--fsr-noise", ("sensor_noise.fsr_N",), "white noise on each FSR, N",
              {"type": float, "metavar": "SIGMA"}),
    Shorthand("--sensor-delay-ms", ("sensor_noise.delay_s",), "delay of the IMU and FSR "
              "readings, ms (whole plant steps)", {"type": float, "metavar": "D"},
              lambda ms: {"sensor_noise.delay_s": ms / 1000.0}),
    Shorthand("--cpg", ("cpg_network",), "walk one CPG at its own pace whatever --speed: the "
              "packaged CPG of a basic gait (slow, default or fast: docs/gait.md), or a "
              "learned network set file", {"metavar": "NAME|NET.yaml"}),
    Shorthand("--gaits", ("gaits",), "the basic gaits the hand-designed MLR blends by the "
              "commanded speed, slow to fast (default slow,default,fast: docs/mlr.md, Speed)",
              {"metavar": "NAME,NAME"}, lambda text: {"gaits": text.split(",")}),
    Shorthand("--feedback", ("hldu.mode",), "where the HLDU sees the robot relative to the "
              "path: the plant's pose (default) or NAO's own camera",
              {"choices": ("ground-truth", "vision")}),
    Shorthand("--camera-size", ("hldu.camera.width", "hldu.camera.height"), "camera "
              "resolution, px (default 160x120)", {"metavar": "WxH"}, _camera_size),
    Shorthand("--camera-record", ("camera_record",), "write what the camera saw, the "
              "detected strip drawn on it, as PNG frames (with --feedback vision)",
              {"metavar": "DIR"}),
)


def add_parser(sub) -> None:
    p = sub.add_parser("walk", help="walk NAO along a path under the four layers",
                       description="Simulate NAO walking a path laid on the ground: the HLDU "
                       "steers (from the plant's pose, or from NAO's camera), the MLR maps its "
                       "command to the policy, the CPG layer generates the joint targets, the "
                       "LLJ tracks them; every sensor is fed back. The scenario: "
                       "--scenario-file, --scenario-name, --scenario-text, then the short "
                       "flags, each a shorthand for the scenario keys in brackets. Exit 2 on "
                       "bad input.")
    scenario.add_scenario_args(p, "WalkScenario", SHORTHANDS)
    p.add_argument("--diagram", metavar="OUT.svg", help="write a picture of the walking "
                   "diagram (Graphviz) and exit")
    common.add_output_args(p)
    p.set_defaults(func=run)


def scenario_from_args(args):
    from drake_cpg.apps.walk import WalkScenario

    if args.set and args.policy and _is_mlr_file(args.policy):
        raise InputError("--set changes a policy vector, not an MLR parameter file")
    walk = scenario.load_from_args(args, WalkScenario, SHORTHANDS)
    walk.validate()
    return walk


def _is_mlr_file(path: str) -> bool:
    """Whether a YAML file holds MLR parameters (top-level `curvatures`) rather than one policy
    vector; a missing or malformed file is left to the typed loader to report."""
    from pydrake.common.yaml import yaml_load

    try:
        data = yaml_load(filename=path)
    except Exception:  # noqa: BLE001 - the typed load below names the problem in one line
        return False
    return isinstance(data, dict) and "curvatures" in data


def run(args) -> int:
    from drake_cpg.apps.walk import MakeWalkingDiagram, run_walk

    if args.diagram:
        from drake_cpg.sim.viz import save_diagram

        save_diagram(MakeWalkingDiagram(scenario_from_args(args)).diagram, args.diagram)
        print(f"wrote {args.diagram}")
        return 0
    from drake_cpg.apps.walk_metrics import plot_walk

    return common.run_scenario(
        args, scenario_from_args, run_walk,
        lambda result, scenario, path: plot_walk(result.logs, scenario.path, path))

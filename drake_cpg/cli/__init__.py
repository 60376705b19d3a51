"""The `drake-cpg` command line: one subcommand per module in this package.

Each subcommand module defines `add_parser(subparsers)`, which registers its parser and sets
`func` to a callable taking the parsed arguments and returning an exit code. Bad input raises
InputError: printed as one line on stderr, exit 2, no traceback.
"""

from __future__ import annotations

import argparse
import importlib
import sys

from drake_cpg.errors import InputError

# Modules of drake_cpg.cli that each add one subcommand, in --help order.
SUBCOMMANDS = ("demo", "stand", "walk", "train", "teach", "learn", "analyze_cpg", "bench",
               "report", "reference")


def build_parser() -> argparse.ArgumentParser:
    parser = argparse.ArgumentParser(
        prog="drake-cpg",
        description="Teach a simulated NAO to walk with Learner-CPG networks on Drake.",
    )
    sub = parser.add_subparsers(dest="command", required=True, metavar="COMMAND")
    for name in SUBCOMMANDS:
        importlib.import_module(f"drake_cpg.cli.{name}").add_parser(sub)
    return parser


def main(argv: list[str] | None = None) -> int:
    parser = build_parser()
    args = parser.parse_args(argv)
    try:
        return int(args.func(args) or 0)
    except InputError as e:
        print(f"drake-cpg {args.command}: error: {e}", file=sys.stderr)
        return 2
    except OSError as e:  # an output folder that cannot be written, a full disk
        print(f"drake-cpg {args.command}: error: {e.strerror or e}: {e.filename or ''}",
              file=sys.stderr)
        return 2
    except KeyboardInterrupt:
        print(f"drake-cpg {args.command}: interrupted", file=sys.stderr)
        return 130


if __name__ == "__main__":
    sys.exit(main())

"""The ``rbtools`` command line: rover answers without writing Python.

``rbtools <command> [--rover FILE] [--json] ...``; ``rbtools <command> --help`` lists the
options, each with its unit in the name (``--step-height-mm``) or in the help.  The
rover comes from a rover file (``rovers/paper.toml``, the paper's rover, by default;
see :mod:`rbtools.files.rover`).  Output is a table, or JSON with ``--json`` (units in
the keys); either states the modelling assumptions of the answer, in one line
``assumptions: ...`` or under the key ``"assumptions"`` (:class:`rbtools.Assumptions`).
Bad input exits with status 2 and one line naming the parameter; no traceback.

The package: :data:`COMMANDS`, the registry of the commands, names the module of each;
a module adds its commands' parsers (``add_parser(subparsers, name, ...)``) and runs
them (``cmd_<name>(args)``), and :func:`main` imports only the module of the command it
runs.  The options several commands share are in :mod:`rbtools.cli.options`, what they
read from the command line (the rover, the ground) in :mod:`rbtools.cli.inputs`, and
tables, JSON and the error line in :mod:`rbtools.cli.output`.
"""

from __future__ import annotations

import argparse
import importlib
import sys
from collections.abc import Collection, Sequence
from typing import NamedTuple

import rbtools as rb
from rbtools.cli.options import (
    DIRECTIONS,
    DISPARITY_MAX,
    DURATION_MAX_S,
    DURATION_MIN_S,
    HEIGHT_MAX_M,
    SWEEP_MAX,
    SWEEP_POINTS_MAX,
    WEIGHT_MAX_N,
    Number,
    UserError,
    common_options,
    finite,
    spelled,
)
from rbtools.cli.output import (
    EXIT_STALE,
    EXIT_USER_ERROR,
    JSON_ZERO,
    dumps,
    error_message,
    jsonable,
    table,
)
from rbtools.kernels.freshness import GeneratedArtifactError

__all__ = [
    "COMMANDS",
    "DIRECTIONS",
    "DISPARITY_MAX",
    "DURATION_MAX_S",
    "DURATION_MIN_S",
    "EXIT_STALE",
    "EXIT_USER_ERROR",
    "HEIGHT_MAX_M",
    "JSON_ZERO",
    "SWEEP_MAX",
    "SWEEP_POINTS_MAX",
    "WEIGHT_MAX_N",
    "Number",
    "UserError",
    "build_parser",
    "dumps",
    "finite",
    "jsonable",
    "main",
    "spelled",
    "table",
]

#: the name of :func:`rbtools.cli.options.finite` in rbtools 0.1's single module
_finite = finite


class Command(NamedTuple):
    """An entry of :data:`COMMANDS`."""

    module: str  #: the module of rbtools.cli that adds its parser and runs it
    summary: str  #: its line in ``rbtools --help``


#: the commands, in the order ``rbtools --help`` lists them
COMMANDS: dict[str, Command] = {
    "rover": Command("maintain", "show the rover of a rover file (SI and file units)"),
    "pose": Command("half", "pose of the suspension on given ground (Eqs. 2-7)"),
    "loads": Command("half", "static wheel loads on given ground (Tables II-III, Fig. 10)"),
    "climb": Command("climb", "phase-by-phase grip margins for a step (Eqs. 10-21)"),
    "reproduce": Command(
        "maintain", "write the reproduction report (reports/index.md and index.html)"
    ),
    "derive-check": Command(
        "maintain", "is generated/ what `make derive` would write now? (exit 1 if stale)"
    ),
    "min-preload": Command(
        "preload", "minimum spring preload to start climbing a step (Section 6, Eq. 10)"
    ),
    "optimise": Command(
        "preload", "spring preload (and drives) maximising the smallest grip margin of a climb"
    ),
    "simulate": Command(
        "simulate", "drive the six-wheel rover into a step in MuJoCo (Section 6, Figs. 27-34)"
    ),
    "climbable-height": Command(
        "climb", "highest step the rover can start to climb with a given friction (mm)"
    ),
    "min-friction": Command(
        "climb", "smallest friction coefficient to start each phase of climbing a step"
    ),
    "stability": Command(
        "full",
        "tip-over stability of the whole rover: force-angle margins and tip-over slopes",
    ),
    "turn": Command(
        "full",
        "skid-steer turn of the whole rover (in place or on a radius), and the preload "
        "that eases it",
    ),
    "sweep": Command(
        "sweep", "every metric over a design of experiments (grid, Latin hypercube, Sobol)"
    ),
    "design": Command("design", "optimise the rover's geometry and write a short design report"),
}

#: rbtools 0.1's names of the single-module command line that now live in a command's
#: module (module: names), found here on first use (PEP 562) without importing them all
_MOVED = {
    "inputs": ("load_rover", "PROFILE_MAX_POINTS"),
    "maintain": ("cmd_rover", "cmd_reproduce", "cmd_derive_check"),
    "half": ("cmd_pose", "cmd_loads"),
    "climb": ("CLIMB_DRIVE_N", "cmd_climb", "cmd_climbable_height", "cmd_min_friction"),
    "preload": ("cmd_min_preload", "cmd_optimise"),
    "full": (
        "TIP_DIRECTIONS",
        "PAPER_FULL_ROVER_FILE",
        "TURN_PRELOAD_MAX_NM",
        "load_full_rover",
        "cmd_stability",
        "cmd_turn",
    ),
    "simulate": ("cmd_simulate",),
    "sweep": ("cmd_sweep",),
    "design": ("cmd_design",),
}


def __getattr__(name: str):
    """A name of :data:`_MOVED`, from its module (imported on first use)."""
    for module, names in _MOVED.items():
        if name in names:
            return getattr(importlib.import_module(f"rbtools.cli.{module}"), name)
    raise AttributeError(f"module {__name__!r} has no attribute {name!r}")


# -- argument parsing -------------------------------------------------------------------
class _Parser(argparse.ArgumentParser):
    """An ArgumentParser whose errors are one line naming the option; no abbreviations
    (``--preload-nm`` must never be read as ``--preload-nmm``)."""

    def __init__(self, *args, **kwargs):
        kwargs["allow_abbrev"] = False
        super().__init__(*args, **kwargs)

    def error(self, message: str):  # noqa: D401 - argparse API
        message = " ".join(message.split())
        self.exit(EXIT_USER_ERROR, f"{self.prog}: error: {message} (see `{self.prog} --help`)\n")


def build_parser(only: Collection[str] | None = None) -> argparse.ArgumentParser:
    """The ``rbtools`` argument parser: every subcommand with its options, or with
    ``only`` just those commands' (the others listed by name and summary, for
    ``rbtools --help`` and the errors, their modules not imported)."""
    common = common_options()
    ap = _Parser(
        prog="rbtools",
        description="Statics, traction and design of rocker-bogie rover suspensions "
        "(Cosenza et al., Robotica 2023). Units: mm, deg, N, N*mm as the option names say.",
        epilog="Run `rbtools COMMAND --help` for the options of each command.",
    )
    ap.add_argument("--version", action="version", version=f"rbtools {rb.__version__}")
    sub = ap.add_subparsers(dest="command", metavar="COMMAND", parser_class=_Parser)
    sub.required = True
    for name, command in COMMANDS.items():
        if only is None or name in only:
            module = importlib.import_module(f"rbtools.cli.{command.module}")
            module.add_parser(sub, name, parents=[common], help=command.summary)
        else:
            sub.add_parser(name, help=command.summary)
    return ap


def _named(argv: Sequence[str]) -> set[str]:
    """The command ``argv`` names: its first word that is not an option (the top level
    takes no option with a value), if that is a command."""
    first = next((a for a in argv if not a.startswith("-")), None)
    return {first} if first in COMMANDS else set()


# -- entry point --------------------------------------------------------------------------
def main(argv: Sequence[str] | None = None) -> int:
    """Run the command line; returns the exit status (0 ok, 1 stale/failed check,
    2 bad input)."""
    argv = list(sys.argv[1:] if argv is None else argv)
    parser = build_parser(only=_named(argv))
    args = parser.parse_args(argv)
    prog = f"rbtools {args.command}"
    try:
        return int(args.func(args) or 0)
    # user errors, and a broken or edited generated/: one line, no traceback
    except (ValueError, FileNotFoundError, GeneratedArtifactError) as exc:
        print(f"{prog}: error: {error_message(exc, parser, argv)}", file=sys.stderr)
        return EXIT_USER_ERROR
    except KeyboardInterrupt:
        print(f"{prog}: interrupted", file=sys.stderr)
        return 130
    except BrokenPipeError:  # output piped into `head` and closed
        sys.stderr.close()
        return 0

"""The ``rbtools`` command line: rover answers without writing Python.

``rbtools <command> [--rover FILE] [--json] ...``; ``rbtools <command> --help`` lists the
options, each with its unit in the name (``--step-height-mm``) or in the help.  The
rover comes from a rover file (``rovers/paper.toml``, the paper's rover, by default;
see :mod:`rbtools.files.rover`).  Output is a table, or JSON with ``--json`` (units in
the keys); either states the modelling assumptions of the answer, in one line
``assumptions: ...`` or under the key ``"assumptions"`` (:class:`rbtools.Assumptions`).
Bad input exits with status 2 and one line naming the parameter; no traceback.
"""

from __future__ import annotations

import argparse
import dataclasses
import json
import math
import os
import stat
import sys
from collections.abc import Sequence
from decimal import Decimal
from enum import Enum
from pathlib import Path

import numpy as np

import rbtools as rb
from rbtools import assumptions as asm
from rbtools.assumptions import Assumptions
from rbtools.files.full_rover import has_full_table, read_full_rover_file
from rbtools.files.rover import PAPER_ROVER_FILE, Friction, RoverFileError, load_rover_file
from rbtools.full.model import (
    FULL_WHEELS,
    FullRover,
    full_pose,
    full_static_reactions,
    preload_schedule,
    tip_over,
)
from rbtools.full.model import stability as full_stability
from rbtools.full.model import turning as full_turning
from rbtools.full.step import STATICS as FULL_STEP_STATICS
from rbtools.kernels.freshness import GeneratedArtifactError
from rbtools.pose import WHEELS, Pose
from rbtools.rover import LIMITS, h_max
from rbtools.statics import reactions_on_slope, slope_limits
from rbtools.step.contact import wheel_torque
from rbtools.step.phase import Direction
from rbtools.step.preload import DRIVE_RULES, optimise_preload
from rbtools.traction import DRIVE_MAX, FRICTION_MAX

DIRECTIONS = tuple(d.value for d in Direction)
#: the directions of ``stability``'s tip-over slopes (where the ground falls)
TIP_DIRECTIONS = ("left", "right", "forward", "backward")
#: the whole-rover commands' default rover file
PAPER_FULL_ROVER_FILE = PAPER_ROVER_FILE.with_name("paper_full.toml")
#: ``turn``: the upper end of the preloads scanned by default (N*m), preload_schedule's
TURN_PRELOAD_MAX_NM = 0.1

EXIT_USER_ERROR = 2
#: ``climb``'s drive forces (N) of every phase without --drive-n or --drive-X-n
CLIMB_DRIVE_N = (0.5, 0.5, 0.5)
EXIT_STALE = 1

# -- the limits of the command line (docs/reliability.md) --------------------------------
#: points of a sweep (``--sweep-* FROM TO N``): N is a whole number in [2, SWEEP_MAX]
SWEEP_MAX = 10_000
#: the longest simulated time of ``simulate`` (s), given or by default
DURATION_MAX_S = 600.0
#: the shortest (s): two samples of the time series (0.01 s apart)
DURATION_MIN_S = 0.02
#: the largest contact height |h| (m), so that heights keep their precision (1e-13 m)
HEIGHT_MAX_M = 1e3
#: the largest weight ``--weight-n`` (N): rbtools.rover.LIMITS allow 4e9 N
WEIGHT_MAX_N = 1e10
#: the largest ``--max-disparity`` (dimensionless; 2 already allows any split)
DISPARITY_MAX = 1e3
#: JSON output: a float within this of zero is written 0.0 (round-off such as -4.4e-16)
JSON_ZERO = 1e-12


class UserError(ValueError):
    """Bad input from the command line (reported in one line, exit status 2)."""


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


def _parse_float(text: str) -> float:
    try:
        v = float(text)
    except ValueError:
        raise argparse.ArgumentTypeError(f"{text!r} is not a number") from None
    if not math.isfinite(v):
        raise argparse.ArgumentTypeError(f"{text!r} is not a finite number")
    return v


class Number:
    """An argparse type: a finite number within ``[lo, hi]`` (ends excluded with
    ``lo_open``/``hi_open``) in the unit of the option, returned in SI: multiplied by
    ``10**exp`` as an exact decimal shift (``13.5`` N*mm gives ``0.0135`` N*m, as the
    rover files do), or converted from degrees with ``deg=True``."""

    def __init__(
        self,
        lo: float,
        hi: float,
        unit: str = "",
        exp: int = 0,
        lo_open: bool = False,
        hi_open: bool = False,
        deg: bool = False,
        what: str = "",
    ):
        self.lo, self.hi, self.unit, self.exp = lo, hi, unit, exp
        self.lo_open, self.hi_open, self.deg, self.what = lo_open, hi_open, deg, what
        self.__name__ = "number"  # argparse names the type in some messages

    def range_text(self) -> str:
        lo = "(" if self.lo_open else "["
        hi = ")" if self.hi_open else "]"
        unit = f" {self.unit}" if self.unit else ""
        return f"{lo}{self.lo:g}, {self.hi:g}{hi}{unit}"

    def __call__(self, text: str) -> float:
        v = _parse_float(text)
        below = v <= self.lo if self.lo_open else v < self.lo
        above = v >= self.hi if self.hi_open else v > self.hi
        if below or above:
            what = f"{self.what} " if self.what else ""
            raise argparse.ArgumentTypeError(
                f"{text} is out of range: {what}must lie in {self.range_text()}"
            )
        if self.deg:
            return math.radians(v)
        if self.exp:
            return float(Decimal(repr(v)).scaleb(self.exp))
        return v


def _finite(text: str) -> float:
    """Any finite number (sweep entries, checked by the command)."""
    return _parse_float(text)


class _Store(argparse.Action):
    """``store`` that also records the spelling the user wrote (``--preload-nm`` or
    ``--preload-nmm``), so errors after parsing name the option as written."""

    def __call__(self, parser, namespace, values, option_string=None):
        setattr(namespace, self.dest, values)
        spelled = dict(getattr(namespace, "spelled", None) or {})
        spelled[self.dest] = option_string
        namespace.spelled = spelled


def spelled(args, dest: str, default: str) -> str:
    """The option the user wrote for ``dest`` (``default`` when none was given)."""
    return (getattr(args, "spelled", None) or {}).get(dest, default)


def _unit_options(
    g,
    dest: str,
    spellings: Sequence[tuple[str, Number]],
    metavar,
    help: str,
    nargs=None,
) -> None:
    """One quantity written in either of two units: mutually exclusive options storing
    the SI value in ``dest`` (the first spelling carries the help)."""
    mx = g.add_mutually_exclusive_group()
    first = spellings[0][0]
    for i, (opt, typ) in enumerate(spellings):
        mx.add_argument(
            opt,
            dest=dest,
            type=typ,
            nargs=nargs,
            metavar=metavar,
            default=None,
            action=_Store,
            help=help if i == 0 else f"the same in {typ.unit} (instead of {first})",
        )


def _common() -> argparse.ArgumentParser:
    p = argparse.ArgumentParser(add_help=False, allow_abbrev=False)
    g = p.add_argument_group("rover and output")
    g.add_argument(
        "--rover",
        metavar="FILE",
        type=Path,
        default=None,
        help="rover file (TOML, units in the keys); default: the paper's rover, rovers/paper.toml",
    )
    g.add_argument("--json", action="store_true", help="print JSON (units in the keys)")
    g.add_argument("--quiet", action="store_true", help="no progress display on stderr")
    return p


_MOMENT_MAX = LIMITS["spring_preload"][1]  # N*m
_STIFFNESS_MAX = LIMITS["spring_k"][1]  # N*m/rad


def _moment_types(what: str = "a preload") -> tuple[Number, Number]:
    """A spring moment in N*mm and in N*m, within rbtools.rover.LIMITS."""
    return (
        Number(-_MOMENT_MAX * 1e3, _MOMENT_MAX * 1e3, "N*mm", -3, what=what),
        Number(-_MOMENT_MAX, _MOMENT_MAX, "N*m", what=what),
    )


def _spring_options(p: argparse.ArgumentParser) -> None:
    g = p.add_argument_group("spring (overrides the rover file)")
    tmm, tm = _moment_types()
    _unit_options(
        g,
        "preload",
        [("--preload-nmm", tmm), ("--preload-nm", tm)],
        "MK0",
        "spring preload M_k0 at psi0 in N*mm (Eq. 14)",
    )
    _k_option(g)


def _pose_options(p: argparse.ArgumentParser, full: bool = False) -> None:
    """The ground options; with ``full`` --h-mm also takes the whole rover's six heights
    (``loads --full``)."""
    g = p.add_argument_group("ground under the wheels")
    hmax = HEIGHT_MAX_M
    _unit_options(
        g,
        "h",
        [
            ("--h-mm", Number(-hmax * 1e3, hmax * 1e3, "mm", -3, what="a height")),
            ("--h-m", Number(-hmax, hmax, "m", what="a height")),
        ],
        "H" if full else ("HA", "HB", "HC"),
        "heights of the contact points of wheels A, B, C in mm (default 0 0 0)"
        + ("; with --full six, A_L B_L C_L A_R B_R C_R" if full else ""),
        nargs="+" if full else 3,
    )
    g.add_argument(
        "--alpha-deg",
        dest="alpha",
        type=Number(-90, 90, "deg", deg=True, what="a ground angle"),
        nargs=3,
        metavar=("AA", "AB", "AC"),
        default=None,
        help="ground tangent angles at A, B, C in deg, positive rising toward the rear, "
        "|alpha| <= 90 (default 0 0 0)",
    )
    g.add_argument(
        "--slope-deg",
        dest="slope",
        type=Number(-90, 90, "deg", lo_open=True, hi_open=True, deg=True, what="a slope"),
        metavar="ANGLE",
        default=None,
        help="a uniform slope in deg, in (-90, 90), instead of --h-mm/--alpha-deg "
        "(positive: ground rising toward the rear, the rover heading downhill)",
    )
    g.add_argument(
        "--profile",
        type=Path,
        metavar="FILE",
        default=None,
        help="a ground profile instead of --h-mm/--alpha-deg/--slope-deg: a CSV file of "
        "vertices 'x, z' in mm, one a line, x non-decreasing (equal x: a vertical step), "
        "flat beyond the ends; the rover travels toward -x (wheel A leading)",
    )
    hmax = HEIGHT_MAX_M * 1e3
    g.add_argument(
        "--x-mm",
        dest="x",
        type=Number(-hmax, hmax, "mm", -3, what="an abscissa"),
        metavar="X",
        default=None,
        action=_Store,
        help="with --profile: the abscissa of wheel A's centre in mm (default 0)",
    )


# options several commands share (each command words its own help where it differs)
_FRICTION = Number(0, FRICTION_MAX, lo_open=True, what="a friction coefficient")


def _friction_option(
    g, help: str = "wheel-ground friction coefficient (default: the rover file's static)"
) -> None:
    g.add_argument("--friction", type=_FRICTION, metavar="F", default=None, help=help)


def _face_friction_option(g, help: str) -> None:
    g.add_argument("--face-friction", type=_FRICTION, metavar="F", default=None, help=help)


def _k_option(g) -> None:
    _unit_options(
        g,
        "k",
        [
            ("--k-nmm-per-rad", Number(0, _STIFFNESS_MAX * 1e3, "N*mm/rad", -3, what="k")),
            ("--k-nm-per-rad", Number(0, _STIFFNESS_MAX, "N*m/rad", what="k")),
        ],
        "K",
        "spring stiffness k in N*mm/rad",
    )


def _mass_model_option(g, help: str) -> None:
    g.add_argument("--mass-model", choices=asm.MASS_MODELS, default=asm.MASS_MODEL, help=help)


def _step_height_option(g, help: str = "step height in mm (default: the wheel radius r)") -> None:
    hi = LIMITS["r"][1] * 10  # the geometric limit h_max of the rover is checked later
    _unit_options(
        g,
        "step_height",
        [
            ("--step-height-mm", Number(0, hi * 1e3, "mm", -3, lo_open=True, what="a step")),
            ("--step-height-m", Number(0, hi, "m", lo_open=True, what="a step")),
        ],
        "H",
        help + "; at most h_max of Eq. 20",
    )


def _direction(text: str) -> str:
    """``--direction``: also accepts the short spellings ``bogie`` and ``rocker``."""
    return {"bogie": "bogie_forward", "rocker": "rocker_forward"}.get(text, text)


def _direction_option(g, help: str) -> None:
    g.add_argument(
        "--direction", type=_direction, choices=DIRECTIONS, default=asm.DIRECTION, help=help
    )


def _sweep_option(g, name: str, help: str) -> None:
    g.add_argument(
        name,
        type=_finite,
        nargs=3,
        metavar=("FROM", "TO", "N"),
        default=None,
        help=f"{help}; N a whole number in [2, {SWEEP_MAX}]",
    )


def build_parser() -> argparse.ArgumentParser:
    """The ``rbtools`` argument parser (all subcommands)."""
    common = _common()
    ap = _Parser(
        prog="rbtools",
        description="Statics, traction and design of rocker-bogie rover suspensions "
        "(Cosenza et al., Robotica 2023). Units: mm, deg, N, N*mm as the option names say.",
        epilog="Run `rbtools COMMAND --help` for the options of each command.",
    )
    ap.add_argument("--version", action="version", version=f"rbtools {rb.__version__}")
    sub = ap.add_subparsers(dest="command", metavar="COMMAND", parser_class=_Parser)
    sub.required = True

    p = sub.add_parser(
        "rover",
        parents=[common],
        help="show the rover of a rover file (SI and file units)",
        description="Read a rover file and print its parameters, e.g. to check a new file.",
    )
    p.set_defaults(func=cmd_rover)

    p = sub.add_parser(
        "pose",
        parents=[common],
        help="pose of the suspension on given ground (Eqs. 2-7)",
        description="Solve the loop closure for the contact heights and ground angles and "
        "print theta1..theta4 and psi (deg) and the points A..E (mm).",
    )
    _pose_options(p)
    p.set_defaults(func=cmd_pose)

    p = sub.add_parser(
        "loads",
        parents=[common],
        help="static wheel loads on given ground (Tables II-III, Fig. 10)",
        description="Vertical, normal and tangential ground reactions of wheels A, B, C "
        "(N) standing still, for one pose or over a sweep of uniform slopes; with --full "
        "the six normal loads of the whole rover (rbtools.full_static_reactions).",
    )
    _pose_options(p, full=True)
    _spring_options(p)
    _full_options(
        p, ground=False, spring=False,
        flag="the whole rover (a whole-rover file, default rovers/paper_full.toml): the six "
        "normal loads on the heights --h-mm A_L B_L C_L A_R B_R C_R (default flat)",
    )  # fmt: skip
    g = p.add_argument_group("model")
    _mass_model_option(
        g,
        "wheels: body-payload at D and wheel-motor units at the wheel centres "
        "(default); body: the whole mass at D",
    )
    g.add_argument(
        "--line",
        choices=asm.LINES,
        default=asm.LINE,
        help="vertical reactions through the contact points (default: the ground force "
        "acts there) or the wheel centres (the paper's Tables II-III); docs/errata.md#e4",
    )
    g.add_argument(
        "--allow-liftoff",
        action="store_true",
        help="print the raw solution when a wheel would need a pulling reaction",
    )
    _sweep_option(
        g,
        "--sweep-slope-deg",
        "sweep uniform slopes from FROM to TO deg in N points (normal reactions, "
        "lift-off reported), and print the slope range with both bogie wheels loaded",
    )
    _sweep_option(
        g,
        "--traverse",
        "with --profile: wheel A's centre from FROM to TO mm in N positions, the loads "
        "and lift-off at each (one row a position)",
    )
    p.set_defaults(func=cmd_loads)

    p = sub.add_parser(
        "climb",
        parents=[common],
        help="phase-by-phase grip margins for a step (Eqs. 10-21)",
        description="For each phase of climbing a step (the first wheel pressed against "
        "the face, then the second with the first on top, then the third), the forces "
        "and grip margins with the given drive forces; feasible when every margin >= 0.",
    )
    _spring_options(p)
    g = p.add_argument_group("step and drive")
    _step_height_option(g, "step height in mm (default: the wheel radius r, the paper's case)")
    g.add_argument(
        "--drive-n",
        type=Number(-DRIVE_MAX, DRIVE_MAX, "N", what="a drive force"),
        nargs=3,
        metavar=("FA", "FB", "FC"),
        default=None,
        help="drive forces of wheels A, B, C in N, positive toward the step, in every "
        "phase without its own --drive-X-n; the pressed wheel's own entry is not used "
        f"(default {' '.join(f'{v:g}' for v in CLIMB_DRIVE_N)})",
    )
    for w in "ABC":
        g.add_argument(
            f"--drive-{w.lower()}-n",
            dest=f"drive_{w.lower()}_n",
            type=Number(-DRIVE_MAX, DRIVE_MAX, "N", what="a drive force"),
            nargs=3,
            metavar=("FA", "FB", "FC"),
            default=None,
            help=f"drive forces of wheels A, B, C in N in the phase with {w} pressed "
            "against the face (default: --drive-n), e.g. those `optimise` prints",
        )
    _friction_option(
        g, "friction coefficient of ground and face (default: the rover file's static)"
    )
    _direction_option(
        g, "bogie forward (A climbs first, the paper's case; default) or rocker forward"
    )
    _mass_model_option(g, "wheels (default) or body (whole weight at D, Section 4)")
    g.add_argument(
        "--phase",
        choices=("A", "B", "C"),
        action="append",
        default=None,
        help="only the phase with this wheel pressed against the face (repeatable)",
    )
    p.set_defaults(func=cmd_climb)

    p = sub.add_parser(
        "reproduce",
        parents=[common],
        help="write the reproduction report (reports/index.md and index.html)",
        description="Regenerate the reproduction report: every table and figure of the "
        "paper the project covers, the paper's value beside ours. Uses the built-in "
        "paper rover (rovers/paper.toml, shipped with rbtools; --rover is refused).",
    )
    p.add_argument("--out", type=Path, default=Path("reports"), help="output folder")
    p.add_argument("--dynamics", action="store_true", help="include the MuJoCo scenarios")
    p.set_defaults(func=cmd_reproduce)

    p = sub.add_parser(
        "derive-check",
        parents=[common],
        help="is generated/ what `make derive` would write now? (exit 1 if stale)",
        description="Compare generated/manifest.json with the hash of derive/*.py and of "
        "every artifact, without SymPy. Exit status 0 fresh, 1 stale.",
    )
    p.set_defaults(func=cmd_derive_check)
    _add_design_commands(sub, common)
    _add_answer_commands(sub, common)
    _add_full_commands(sub, common)
    _add_sweep_commands(sub, common)
    _add_design_report_command(sub, common)
    return ap


def _add_design_commands(sub, common) -> None:
    """The subcommands min-preload, optimise and simulate."""
    p = sub.add_parser(
        "min-preload",
        parents=[common],
        help="minimum spring preload to start climbing a step (Section 6, Eq. 10)",
        description="The smallest spring preload M_k0 (N*mm) in hinge E that lets the first "
        "wheel start to climb a step: Eq. (10) as an equality at the instant it is pressed "
        "against the face, the other wheels driving by the chosen rule. The rover's own "
        "spring is ignored (the preload is the answer).",
    )
    g = p.add_argument_group("assumptions")
    _friction_option(g)
    _face_friction_option(
        g, "friction coefficient between the pressed wheel and the face (default: --friction)"
    )
    g.add_argument(
        "--drive-rule",
        choices=DRIVE_RULES,
        default=asm.DRIVE_RULE,
        help=f"how the drives of the wheels on the ground rise at engagement (default "
        f"{asm.DRIVE_RULE}: both at their adhesion limit); see rbtools.min_preload",
    )
    g.add_argument(
        "--all-rules", action="store_true", help="one row per drive rule instead of one answer"
    )
    _mass_model_option(
        g,
        "wheels: wheel-motor units at the wheel centres (default); body: the whole weight "
        "at D, as the paper's Eqs. 10-16 assume",
    )
    g.add_argument(
        "--weight-n",
        type=Number(0, WEIGHT_MAX_N, "N", lo_open=True, what="a weight"),
        metavar="W",
        default=None,
        help="half-rover weight in N instead of the rover's (mass distribution kept)",
    )
    _step_height_option(g)
    _direction_option(g, "bogie forward (wheel A first, default) or rocker forward (C first)")
    g.add_argument(
        "--signed",
        action="store_true",
        help="report the root of Eq. 10 even when negative (no preload needed)",
    )
    _sweep_option(
        g,
        "--sweep-friction",
        "sweep the friction coefficient from FROM to TO in N points (dimensionless)",
    )
    g = _full_options(
        p, ground=False, spring=False,
        flag="the whole rover (a whole-rover file, default rovers/paper_full.toml): the first "
        "wheel of one side (--side) against the step, the other side on --other-h-mm "
        "(rbtools.full_min_preload), beside the half rover's answer",
    )  # fmt: skip
    g.add_argument(
        "--side", choices=("left", "right"), default="left",
        help="with --full: the side whose wheel meets the step (default left)",
    )  # fmt: skip
    hmax = HEIGHT_MAX_M
    _unit_options(
        g,
        "other_h",
        [
            ("--other-h-mm", Number(-hmax * 1e3, hmax * 1e3, "mm", -3, what="a height")),
            ("--other-h-m", Number(-hmax, hmax, "m", what="a height")),
        ],
        ("HA", "HB", "HC"),
        "with --full: heights of the other side's contacts A, B, C in mm (default 0 0 0)",
        nargs=3,
    )
    _k_option(g)
    p.set_defaults(func=cmd_min_preload)

    _add_optimise(sub, common)

    p = sub.add_parser(
        "simulate",
        parents=[common],
        help="drive the six-wheel rover into a step in MuJoCo (Section 6, Figs. 27-34)",
        description="Run the MuJoCo model of the full rover with the given wheels against "
        "a step (of height r unless --step-height-mm) and classify the run (climbed; or "
        "stuck with the motors stalled, at their peak torque with the wheels standing, or "
        "with the wheels slipping). Friction and spring from the rover file unless given "
        "here; the wheel motors from its [motor] table (default: the Pololu 298:1 LP 6V).",
    )
    _spring_options(p)
    g = p.add_argument_group("scenario")
    g.add_argument(
        "--start",
        choices=("front", "middle", "rear"),
        default="front",
        help="which wheels are against the step at t = 0 (default front)",
    )
    g.add_argument(
        "--friction",
        type=_FRICTION,
        nargs=2,
        metavar=("STATIC", "DYNAMIC"),
        default=None,
        help="static and dynamic friction coefficients (dimensionless; default: the "
        "rover file's [friction])",
    )
    g.add_argument(
        "--duration-s",
        type=Number(DURATION_MIN_S, DURATION_MAX_S, "s", what="a duration"),
        metavar="T",
        default=None,
        help=f"simulated time in s (at most {DURATION_MAX_S:g}; default: the speed ramp "
        "plus 5 r of travel)",
    )
    _direction_option(g, "bogie forward (default, the paper's case) or rocker forward")
    _step_height_option(g, "step height in mm (default: the wheel radius r, the paper's case)")
    g.add_argument(
        "--csv",
        type=Path,
        metavar="FILE",
        default=None,
        help="write the time series (t in s, x in mm, normal forces in N) to FILE",
    )
    p.set_defaults(func=cmd_simulate)


def _add_optimise(sub, common) -> None:
    p = sub.add_parser(
        "optimise",
        parents=[common],
        help="spring preload (and drives) maximising the smallest grip margin of a climb",
        description="Choose the spring preload M_k0 (and the drives of the wheels on the "
        "ground in each phase) that maximise the smallest grip margin over the three "
        "phases of climbing a step, with a bound on the load disparity on flat ground (a "
        "linear programme solved with CasADi). The spring stiffness comes from the rover "
        "file (or --k-nmm-per-rad); its preload is the unknown.",
    )
    g = p.add_argument_group("problem")
    _friction_option(g)
    _face_friction_option(
        g, "friction coefficient of the pressed wheel on the face (default: --friction)"
    )
    _k_option(g)
    _mass_model_option(g, "wheels (default) or body")
    _step_height_option(g)
    _direction_option(g, "bogie forward (default) or rocker forward")
    g.add_argument(
        "--max-disparity",
        type=Number(0, DISPARITY_MAX, what="a disparity"),
        metavar="D",
        default=1.0,
        help="bound on max |R_i - W/3| / (W/3) on flat ground, dimensionless (default 1: "
        "only keep every wheel loaded)",
    )
    g.add_argument(
        "--drive-split",
        choices=("free", "equal"),
        default="free",
        help="the wheels on the ground share the drive freely (default) or equally",
    )
    tmm, tm = _moment_types("a preload bound")
    _unit_options(
        g,
        "preload_min",
        [("--preload-min-nmm", tmm), ("--preload-min-nm", tm)],
        "LO",
        "lower bound on the preload in N*mm (default 0)",
    )
    _unit_options(
        g,
        "preload_max",
        [("--preload-max-nmm", tmm), ("--preload-max-nm", tm)],
        "HI",
        "upper bound on the preload in N*mm (default none)",
    )
    g.add_argument(
        "--max-drive-n",
        type=Number(0, DRIVE_MAX, "N", lo_open=True, what="a drive bound"),
        metavar="F",
        default=math.inf,
        help="upper bound on each drive force in N (default none)",
    )
    g.add_argument(
        "--allow-infeasible",
        action="store_true",
        help="print the best preload even when some grip margin stays negative",
    )
    p.set_defaults(func=cmd_optimise)


def _add_answer_commands(sub, common) -> None:
    """The subcommands climbable-height and min-friction (rbtools.step.limits)."""
    p = sub.add_parser(
        "climbable-height",
        parents=[common],
        help="highest step the rover can start to climb with a given friction (mm)",
        description="The highest step such that every step up to it can be started: each "
        "phase (a wheel pressed against the face) has drives that keep every wheel loaded "
        "and within its grip on ground and face (rbtools.climbable_height), with the rover "
        "file's spring; also what limits it and Eq. 20's geometric h_max.",
    )
    g = p.add_argument_group("assumptions")
    _friction_option(g)
    _face_friction_option(
        g, "friction coefficient between the pressed wheel and the face (default: --friction)"
    )
    _direction_option(g, "bogie forward (wheel A first, default) or rocker forward (C first)")
    _mass_model_option(g, "wheels (default) or body (whole weight at D)")
    p.set_defaults(func=cmd_climbable_height)

    p = sub.add_parser(
        "min-friction",
        parents=[common],
        help="smallest friction coefficient to start each phase of climbing a step",
        description="For each phase of climbing a step (a wheel pressed against the face, "
        "the wheels ahead on top), the least friction coefficient (ground and face alike) "
        "with which some drives keep every wheel loaded and within its grip "
        "(rbtools.min_friction), with the rover file's spring; the phase needing the most "
        "binds.",
    )
    g = p.add_argument_group("assumptions")
    _step_height_option(g)
    _direction_option(g, "bogie forward (wheel A first, default) or rocker forward (C first)")
    _mass_model_option(g, "wheels (default) or body (whole weight at D)")
    p.set_defaults(func=cmd_min_friction)


def _full_options(
    p: argparse.ArgumentParser, ground: bool = True, spring: bool = True, flag: str | None = None
):
    """The whole rover's options: --track-mm (a plain rover file made whole), with
    ``spring`` the spring overrides, with ``ground`` the six contact heights, and with
    ``flag`` (its help) a --full switch (``loads``, ``min-preload``); returns the group."""
    g = p.add_argument_group("whole rover (rbtools.full.model)")
    if flag is not None:
        g.add_argument("--full", action="store_true", help=flag)
    tmax = LIMITS["L1"][1]
    _unit_options(
        g,
        "track",
        [
            ("--track-mm", Number(0, tmax * 1e3, "mm", -3, lo_open=True, what="a track")),
            ("--track-m", Number(0, tmax, "m", lo_open=True, what="a track")),
        ],
        "T",
        "track (left to right wheel centres) in mm: required when --rover names a file "
        "without a [full] table (a plain rover file, one side: the body is then twice "
        "the side's m_body at (e, 0, 0), as FullRover.paper); with a whole-rover file it "
        "replaces the file's track",
    )
    if ground:
        hmax = HEIGHT_MAX_M
        _unit_options(
            g,
            "h6",
            [
                ("--h-mm", Number(-hmax * 1e3, hmax * 1e3, "mm", -3, what="a height")),
                ("--h-m", Number(-hmax, hmax, "m", what="a height")),
            ],
            tuple(FULL_WHEELS),
            "heights of the six contact points in mm, in the order A_L B_L C_L A_R B_R C_R "
            "(default 0 0 0 0 0 0: flat ground)",
            nargs=6,
        )
    if spring:
        _spring_options(p)
    return g


def _add_full_commands(sub, common) -> None:
    """The whole-rover subcommands stability and turn."""
    default = "default: rovers/paper_full.toml, two halves of the paper's rover"
    p = sub.add_parser(
        "stability",
        parents=[common],
        help="tip-over stability of the whole rover: force-angle margins and tip-over slopes",
        description="The whole six-wheel rover (rbtools.full.model; --rover a whole-rover file, "
        f"{default}; a plain rover file needs --track-mm) on contacts of the given heights: "
        "its support polygon, the force-angle stability margin about each tip-over axis "
        "(Papadopoulos and Rey), the wheel loads, and the uniform slopes at which the "
        "first wheel loses its load (rbtools.full.model.tip_over, the suspension in its flat "
        "pose) for the ground falling toward each --direction.",
    )
    _full_options(p)
    g = p.add_argument_group("tip-over")
    g.add_argument(
        "--direction",
        dest="tip_direction",  # not the direction of travel of the other commands
        choices=TIP_DIRECTIONS,
        default=None,
        help="the direction in which the slope falls for the tip-over slope (default: all four)",
    )
    p.set_defaults(func=cmd_stability)

    p = sub.add_parser(
        "turn",
        parents=[common],
        help="skid-steer turn of the whole rover (in place or on a radius), and the preload "
        "that eases it",
        description="The yaw moment the ground's lateral friction opposes to a skid-steer "
        "turn, in place or on a radius (--radius-mm), against what the drives can give with "
        "their longitudinal forces in balance, the drives, wheel speeds and power per unit "
        "yaw rate (rbtools.full.model.turning), and the "
        "spring preload that eases the turn against the one a climb needs "
        f"(rbtools.full.model.preload_schedule). --rover a whole-rover file ({default}); a plain "
        "rover file needs --track-mm.",
    )
    _full_options(p)
    g = p.add_argument_group("friction")
    g.add_argument(
        "--mu-lat",
        type=_FRICTION,
        metavar="MU",
        default=None,
        help="lateral (sliding) friction coefficient of the wheels (default: --friction)",
    )
    _friction_option(
        g, "longitudinal friction coefficient of the drives (default: the rover file's static)"
    )
    tmm, tm = _moment_types("a preload bound")
    _unit_options(
        g,
        "preload_max",
        [("--preload-max-nmm", tmm), ("--preload-max-nm", tm)],
        "HI",
        f"upper end in N*mm of the preloads scanned for the turn (from 0; default "
        f"{TURN_PRELOAD_MAX_NM * 1000:g})",
    )
    rmax = HEIGHT_MAX_M
    _unit_options(
        g,
        "radius",
        [
            ("--radius-mm", Number(-rmax * 1e3, rmax * 1e3, "mm", -3, what="a radius")),
            ("--radius-m", Number(-rmax, rmax, "m", what="a radius")),
        ],
        "R",
        "turn radius in mm: the turning centre's lateral distance from the pivot midpoint, "
        "> 0 turning left, < 0 right (default 0: in place)",
    )
    p.set_defaults(func=cmd_turn)


# -- helpers ------------------------------------------------------------------------------
def _rover_path(args) -> Path:
    return args.rover if args.rover is not None else PAPER_ROVER_FILE


def load_rover(args) -> tuple[rb.Rover, Friction | None]:
    """The rover (with spring overrides) and friction of the command line."""
    rover, friction = load_rover_file(_rover_path(args))
    changes = {}
    if getattr(args, "preload", None) is not None:
        changes["spring_preload"] = args.preload
    if getattr(args, "k", None) is not None:
        changes["spring_k"] = args.k
    return (rover.with_(**changes) if changes else rover), friction


def _motor(args):
    """``(GearMotor, where it comes from)``: the rover file's ``[motor]`` table, else the
    simulation's default (the Pololu 298:1 LP 6V of ``rbtools.dynamics.params``)."""
    from rbtools.dynamics.params import POLOLU_LP6V_298_NAME, GearMotor
    from rbtools.files.rover import load_motor_file

    path = _rover_path(args)
    motor = load_motor_file(path)
    if motor is None:
        return GearMotor(), f"default ({POLOLU_LP6V_298_NAME})"
    return motor, f"[motor] of {path}"


def _torque_check(args, torques: dict[str, Sequence[float]]) -> tuple[str, dict, dict]:
    """The wheel torques each phase needs against the motor's peak torque (the rover
    file's ``[motor]`` or the default): the text line, the JSON keys, and per phase
    the wheels that need more than the motor gives."""
    motor, where = _motor(args)
    peak = motor.peak_torque
    over = {
        ph: [w for w, t in zip(WHEELS, T, strict=True) if abs(t) > peak]
        for ph, T in torques.items()
    }
    need = max((abs(t) for T in torques.values() for t in T), default=0.0)
    text = f"motor: {where}: peak torque {peak:.4g} N*m; the phases need up to {need:.4g} N*m"
    bad = [f"{ph} at {', '.join(ws)}" for ph, ws in over.items() if ws]
    text += "; more than the motor gives: " + "; ".join(bad) if bad else ", within it"
    data = {
        "motor": where,
        "motor_peak_torque_Nm": peak,
        "wheel_torque_max_Nm": need,
        "motor_sufficient": not bad,
    }
    return text, data, over


def _torque_text(T: Sequence[float]) -> str:
    return ", ".join(f"{v:.4f}" for v in T)


def _static_friction(args, friction: Friction | None) -> float:
    if getattr(args, "friction", None) is not None:
        return args.friction
    if friction is None:
        raise UserError("--friction: the rover file has no [friction] table; give --friction F")
    return friction.static


def _step_height(args, rover: rb.Rover) -> float:
    """The step height (m): the option's, at most h_max of Eq. 20, or r by default."""
    H = rover.r if args.step_height is None else args.step_height
    hm = h_max(rover)
    if H > hm:
        opt = spelled(args, "step_height", "--step-height-mm")
        if args.step_height is None:
            given = f"the default step (the wheel radius r = {H * 1000:g} mm)"
        else:
            given = f"a step of {H:g} m" if opt.endswith("-m") else f"a step of {H * 1000:g} mm"
        raise UserError(
            f"{opt}: {given} is above the geometric limit h_max = {hm * 1000:.6g} mm of "
            "this rover (Eq. 20: the highest step its bogie can climb)"
        )
    return H


def _step_height_kwarg(args, rover: rb.Rover) -> float | None:
    """``step_height=`` for the library: checked, ``None`` (its default r) if not given."""
    H = _step_height(args, rover)
    return None if args.step_height is None else H


def _pose(args, rover: rb.Rover) -> Pose:
    if args.profile is not None:
        _no_ground_besides_profile(args)
        x = 0.0 if args.x is None else args.x
        return rb.pose_on_profile(rover, _read_profile(args.profile), x)
    if args.x is not None:
        raise UserError("--x-mm needs --profile FILE (the abscissa of wheel A on it)")
    if args.slope is not None:
        if args.h is not None or args.alpha is not None:
            h_opt = spelled(args, "h", "--h-mm")
            raise UserError(f"--slope-deg cannot be combined with {h_opt} or --alpha-deg")
        return rb.pose_on_profile(rover, rb.Profile.slope(args.slope), 0.0)
    h = tuple(args.h) if args.h is not None else (0.0, 0.0, 0.0)
    alpha = tuple(args.alpha) if args.alpha is not None else (0.0, 0.0, 0.0)
    return rb.solve_pose(rover, h, alpha)


#: the most vertices of a ``--profile`` file
PROFILE_MAX_POINTS = 100_000


def _is_float(text: str) -> bool:
    try:
        float(text)
    except ValueError:
        return False
    return True


def _read_profile(path: Path) -> rb.Profile:
    """The ground profile of a ``--profile`` CSV file: one vertex ``x, z`` (mm) a line,
    x non-decreasing (two equal x make a vertical step); blank lines and ``#`` comments
    skipped, and a first line of column names (``x_mm, z_mm``) allowed.  A bad file is
    a :class:`UserError` naming the file and the line."""
    opt = "--profile"
    try:
        text = path.read_bytes().decode("utf-8")
    except IsADirectoryError:
        raise UserError(f"{opt} {path} is a directory; give a CSV file") from None
    except UnicodeDecodeError as exc:
        raise UserError(f"{opt} {path}: not a UTF-8 text file ({exc.reason})") from None
    except OSError as exc:
        raise UserError(f"{opt} {path}: {exc.strerror or exc}") from None
    lim = HEIGHT_MAX_M * 1e3
    xs: list[float] = []
    zs: list[float] = []
    seen_data = False
    for n, raw in enumerate(text.splitlines(), start=1):
        line = raw.split("#", 1)[0].strip()
        if not line:
            continue
        fields = [c.strip() for c in line.split(",")]
        where = f"{opt} {path} line {n}"
        if len(fields) != 2:
            raise UserError(
                f"{where}: expected two numbers 'x, z' in mm, got {len(fields)} field(s): "
                f"{raw.strip()[:60]!r}"
            )
        try:
            x, z = (float(c) for c in fields)
        except ValueError:
            if not seen_data and all(c and not _is_float(c) for c in fields):
                seen_data = True  # a first line of column names
                continue
            raise UserError(
                f"{where}: {raw.strip()[:60]!r} is not two numbers 'x, z' in mm"
            ) from None
        seen_data = True
        for name, v in (("x", x), ("z", z)):
            if not math.isfinite(v) or abs(v) > lim:
                raise UserError(
                    f"{where}: {name} = {v:g} mm is out of range: must be finite, |{name}| "
                    f"<= {lim:g} mm"
                )
        if xs and x < xs[-1]:
            raise UserError(
                f"{where}: x = {x:g} mm is below the previous vertex's {xs[-1]:g} mm (x must "
                "not decrease)"
            )
        if len(xs) >= PROFILE_MAX_POINTS:
            raise UserError(f"{where}: more than {PROFILE_MAX_POINTS} vertices")
        xs.append(x)
        zs.append(z)
    if len(xs) < 2:
        raise UserError(f"{opt} {path}: needs at least two vertices 'x, z' (mm), got {len(xs)}")
    return rb.Profile(
        tuple(float(Decimal(repr(v)).scaleb(-3)) for v in xs),
        tuple(float(Decimal(repr(v)).scaleb(-3)) for v in zs),
    )


def _no_ground_besides_profile(args) -> None:
    if args.slope is not None or args.h is not None or args.alpha is not None:
        h_opt = spelled(args, "h", "--h-mm")
        raise UserError(f"--profile cannot be combined with {h_opt}, --alpha-deg or --slope-deg")


def _sweep(option: str, values, lo: float, hi: float, unit: str, open_ends: bool = False):
    """FROM, TO and N of a ``--sweep-* FROM TO N`` option: FROM and TO within the range
    of the quantity, N a whole number in [2, SWEEP_MAX]."""
    a, b, n = values
    for name, v in (("FROM", a), ("TO", b)):
        ok = lo < v < hi if open_ends else lo < v <= hi
        if not ok:
            rng = f"({lo:g}, {hi:g})" if open_ends else f"({lo:g}, {hi:g}]"
            raise UserError(f"{option} {name} = {v:g} is out of range: must lie in {rng}{unit}")
    if n != int(n) or not 2 <= n <= SWEEP_MAX:
        raise UserError(f"{option} N must be a whole number in [2, {SWEEP_MAX}], got {n:g}")
    return a, b, int(n)


def _fmt(v, nd: int = 4) -> str:
    if v is None:
        return "-"
    if isinstance(v, bool):
        return "yes" if v else "no"
    if isinstance(v, float):
        if not math.isfinite(v):
            return "-"
        return f"{0.0 if abs(v) < 0.5 * 10.0**-nd else v:.{nd}f}"
    return str(v)


def table(headers: Sequence[str], rows: Sequence[Sequence], nd: int = 4) -> str:
    """A plain-text table with right-aligned numbers (``None``: "-")."""
    cells = [[_fmt(c, nd) for c in r] for r in rows]
    n = len(headers)
    widths = [max([len(headers[i])] + [len(r[i]) for r in cells]) for i in range(n)]
    numeric = [
        all(
            r[i] is None or (isinstance(r[i], (int, float)) and not isinstance(r[i], bool))
            for r in rows
        )
        for i in range(n)
    ]
    out = [
        "  ".join(h.rjust(w) if num else h.ljust(w) for h, w, num in zip(headers, widths, numeric)),
        "  ".join("-" * w for w in widths),
    ]
    for r in cells:
        out.append(
            "  ".join(c.rjust(w) if num else c.ljust(w) for c, w, num in zip(r, widths, numeric))
        )
    return "\n".join(line.rstrip() for line in out)


def jsonable(value, path: str = "$", bad: list[str] | None = None):
    """``value`` as plain JSON types: numpy scalars and arrays, tuples and enums
    converted; a float within :data:`JSON_ZERO` of zero becomes 0.0 (round-off such as
    -4.4e-16 at a minimum preload reads 0, -0.0 too); a NaN or infinity becomes ``None``
    and its path is appended to ``bad``."""
    if bad is None:
        bad = []
    if isinstance(value, dict):
        return {str(k): jsonable(v, f"{path}.{k}", bad) for k, v in value.items()}
    if isinstance(value, (list, tuple)):
        return [jsonable(v, f"{path}[{i}]", bad) for i, v in enumerate(value)]
    if isinstance(value, np.ndarray):
        return jsonable(value.tolist(), path, bad)
    if isinstance(value, (bool, np.bool_)):
        return bool(value)
    if isinstance(value, (int, np.integer)):
        return int(value)
    if isinstance(value, (float, np.floating)):
        f = float(value)
        if not math.isfinite(f):
            bad.append(path)
            return None
        return 0.0 if abs(f) < JSON_ZERO else f
    if isinstance(value, Enum):
        return jsonable(value.value, path, bad)
    if value is None or isinstance(value, str):
        return value
    return str(value)


def dumps(data: dict) -> str:
    """Strict JSON of ``data`` (:func:`jsonable`): never NaN or Infinity; a value that
    is not finite is ``null`` and listed under ``"null_reasons"``."""
    bad: list[str] = []
    out = jsonable(data, "$", bad)
    if bad:
        out["null_reasons"] = {p: "not a finite number" for p in bad}
    return json.dumps(out, indent=2, allow_nan=False)


def _emit(args, data: dict, text: str, assumptions: Assumptions) -> None:
    """Print ``data`` as JSON, with ``"assumptions"`` (``Assumptions.to_dict``), or
    ``text``, which states them in one line (``Assumptions.describe``)."""
    if args.json:
        print(dumps({**data, "assumptions": assumptions.to_dict()}))
    else:
        print(text)


def _progress(args, total: int, label: str):
    from rbtools.report.core import Progress

    return Progress(total, label, enabled=not getattr(args, "quiet", False))


def _pose_dict(pose: Pose) -> dict:
    d = {f"{k}_deg": v for k, v in pose.degrees().items()}
    for name in "ABCDE":
        x, z = getattr(pose, name)
        d[f"{name}_mm"] = [x * 1000, z * 1000]
    d["h_mm"] = [v * 1000 for v in pose.h]
    d["alpha_deg"] = [math.degrees(v) for v in pose.alpha]
    return d


def _rover_header(args, rover: rb.Rover) -> str:
    path = _rover_path(args)
    spring = (
        f", spring M_k0 = {rover.spring_preload * 1000:g} N*mm, k = {rover.spring_k * 1000:g} "
        "N*mm/rad"
        if rover.spring_preload or rover.spring_k
        else ", no spring"
    )
    return f"rover: {path} (W = {rover.weight:.4f} N{spring})"


# -- commands -----------------------------------------------------------------------------
def _spring(rover: rb.Rover) -> dict:
    """The spring of ``rover`` as :class:`Assumptions` fields."""
    return {
        "spring_preload": rover.spring_preload,
        "spring_k": rover.spring_k,
        "spring_one_sided": rover.spring_one_sided,
    }


#: the keys of ``rover --json`` (the rover file's SI spellings): every one says its unit
_ROVER_KEYS = {
    "L1": "L1_m",
    "L2": "L2_m",
    "L3": "L3_m",
    "L4": "L4_m",
    "r": "r_m",
    "gamma": "gamma_rad",
    "beta": "beta_rad",
    "m_body": "m_body_kg",
    "m_wheel": "m_wheel_kg",
    "g": "g_m_per_s2",
    "e": "e_m",
    "spring_k": "spring_k_Nm_per_rad",
    "spring_preload": "spring_preload_Nm",
    "spring_one_sided": "spring_one_sided",
}


def _flat_ground(args, rover: rb.Rover):
    """The flat-ground pose and reactions (the defaults of ``loads``), or an error naming
    the file: a rover must stand on flat ground, its loop closed (``loads`` without
    ``--h-mm`` and the spring's reference psi0 need it) and every wheel pressed."""
    try:
        pose = rb.flat_pose(rover)
    except ValueError as exc:
        raise UserError(
            f"{_rover_path(args)}: the rover cannot stand on flat ground (the loop of "
            f"Eqs. 4-7 does not close: {exc}); check [geometry] L1..L4, gamma and beta "
            "(`loads --h-mm HA HB HC` still solves the grounds where it closes)"
        ) from None
    try:
        R = rb.static_reactions(rover, pose)
    except ValueError as exc:
        raise UserError(
            f"{_rover_path(args)}: the rover cannot stand on flat ground ({exc}, mass model "
            f"{asm.MASS_MODEL}, line {asm.LINE}); check the geometry, [mass] e and the "
            "[spring] (`loads --allow-liftoff` shows the raw solution)"
        ) from None
    return pose, R


def cmd_rover(args) -> int:
    rover, friction = load_rover(args)
    flat, R = _flat_ground(args, rover)
    rows = [
        ("L1 (bogie A-E)", rover.L1 * 1000, "mm"),
        ("L2 (bogie E-B)", rover.L2 * 1000, "mm"),
        ("L3 (rocker C-D)", rover.L3 * 1000, "mm"),
        ("L4 (rocker E-D)", rover.L4 * 1000, "mm"),
        ("r (wheel radius)", rover.r * 1000, "mm"),
        ("gamma (bogie angle)", math.degrees(rover.gamma), "deg"),
        ("beta (rocker angle)", math.degrees(rover.beta), "deg"),
        ("m_body", rover.m_body, "kg"),
        ("m_wheel", rover.m_wheel, "kg"),
        ("g", rover.g, "m/s^2"),
        ("e (eccentricity)", rover.e * 1000, "mm"),
        ("spring preload M_k0", rover.spring_preload * 1000, "N*mm"),
        ("spring stiffness k", rover.spring_k * 1000, "N*mm/rad"),
        ("spring one-sided", rover.spring_one_sided, ""),
        ("weight W (half rover)", rover.weight, "N"),
        ("bogie span p", rover.bogie_span * 1000, "mm"),
        ("h_max (Eq. 20)", h_max(rover) * 1000, "mm"),
        ("psi0 (flat ground)", math.degrees(flat.psi), "deg"),
        *((f"R_{w}Z on flat ground", R.vertical[i], "N") for i, w in enumerate("ABC")),
    ]
    if friction is not None:
        rows += [
            ("friction static", friction.static, "-"),
            ("friction dynamic", friction.dynamic, "-"),
        ]
    # what the other commands assume with this file unless told otherwise
    a = Assumptions(
        mass_model=asm.MASS_MODEL,
        line=asm.LINE,
        direction=asm.DIRECTION,
        step_height=rover.r,
        friction=None if friction is None else friction.static,
        dynamic_friction=None if friction is None else friction.dynamic,
        weight=rover.weight,
        drive_rule=asm.DRIVE_RULE,
        **_spring(rover),
    )
    data = {
        "rover": {_ROVER_KEYS[k]: v for k, v in rover.to_dict().items()},
        "weight_N": rover.weight,
        "bogie_span_mm": rover.bogie_span * 1000,
        "h_max_mm": h_max(rover) * 1000,
        "psi0_deg": math.degrees(flat.psi),
        "flat_vertical_N": list(R.vertical),
    }
    data["friction"] = friction._asdict() if friction is not None else None
    text = "\n".join(
        [
            _rover_header(args, rover),
            a.describe() + " (the defaults of the other commands with this file)",
            table(("parameter", "value", "unit"), rows),
        ]
    )
    _emit(args, data, text, a)
    return 0


def cmd_pose(args) -> int:
    rover, _ = load_rover(args)
    pose = _pose(args, rover)
    deg = pose.degrees()
    rows = [(k, deg[k], "deg") for k in ("theta1", "theta2", "theta3", "theta4", "psi")]
    rows += [
        (f"{n} (x, z)", f"{getattr(pose, n)[0] * 1000:.3f}, {getattr(pose, n)[1] * 1000:.3f}", "mm")
        for n in "ABCDE"
    ]
    a = Assumptions()  # the pose depends on the geometry and the ground only
    text = "\n".join(
        [
            _rover_header(args, rover),
            a.describe() + " (the pose depends on the geometry and the ground only)",
            table(("quantity", "value", "unit"), rows, 3),
        ]
    )
    _emit(args, _pose_dict(pose), text, a)
    return 0


def cmd_loads(args) -> int:
    if args.full:
        return _loads_full(args)
    if args.h is not None and len(args.h) != 3:
        opt = spelled(args, "h", "--h-mm")
        raise UserError(
            f"{opt}: three heights (A, B, C) for one side, or six with --full, got {len(args.h)}"
        )
    if args.track is not None:
        raise UserError(f"{spelled(args, 'track', '--track-mm')} needs --full (the whole rover)")
    rover, _ = load_rover(args)
    if args.traverse is not None:
        return _loads_traverse(args, rover)
    if args.sweep_slope_deg is not None:
        return _loads_sweep(args, rover)
    pose = _pose(args, rover)
    R = rb.static_reactions(
        rover,
        pose,
        mass_model=args.mass_model,
        line=args.line,
        on_liftoff="report" if args.allow_liftoff else "raise",
    )
    rows = [
        (w, R.vertical[i], R.normal[i], R.tangential[i], R.vertical[i] / R.weight)
        for i, w in enumerate("ABC")
    ]
    text = "\n".join(
        [
            _rover_header(args, rover),
            R.assumptions.describe(),
            f"spring moment {R.spring_moment * 1000:.4g} N*mm, "
            f"psi = {pose.degrees()['psi']:.3f} deg",
            table(("wheel", "vertical (N)", "normal (N)", "tangential (N)", "share"), rows),
        ]
    )
    if R.lifted_off:
        text += f"\nLIFT-OFF: wheel(s) {', '.join(R.lifted_off)} would need a pulling reaction"
    data = {
        "vertical_N": list(R.vertical),
        "normal_N": list(R.normal),
        "tangential_N": list(R.tangential),
        "spring_moment_Nmm": R.spring_moment * 1000,
        "weight_N": R.weight,
        "mass_model": R.mass_model,
        "line": R.line,
        "lifted_off": list(R.lifted_off),
        "pose": _pose_dict(pose),
    }
    _emit(args, data, text, R.assumptions)
    return 0


def _loads_traverse(args, rover: rb.Rover) -> int:
    """``loads --profile FILE --traverse FROM TO N``: the loads at N positions of wheel A."""
    if args.profile is None:
        raise UserError("--traverse needs --profile FILE (the ground it traverses)")
    _no_ground_besides_profile(args)
    if args.x is not None or args.sweep_slope_deg is not None:
        raise UserError("--traverse cannot be combined with --x-mm or --sweep-slope-deg")
    lim = HEIGHT_MAX_M * 1e3
    lo, hi, n = _sweep("--traverse", args.traverse, -lim - 1e-9, lim, " mm")
    profile = _read_profile(args.profile)
    a = Assumptions(
        mass_model=args.mass_model, line=args.line, weight=rover.weight, **_spring(rover)
    )
    rows, pts = [], []
    with _progress(args, n, "traverse") as prog:
        for i in range(n):
            x = lo + (hi - lo) * i / (n - 1)  # mm
            try:
                pose = rb.pose_on_profile(rover, profile, float(Decimal(repr(x)).scaleb(-3)))
                R = rb.static_reactions(
                    rover, pose, mass_model=args.mass_model, line=args.line, on_liftoff="report"
                )
                lifted = ", ".join(R.lifted_off) or "-"
                rows.append((x, *R.normal, pose.degrees()["psi"], lifted))
                pts.append(
                    {
                        "x_mm": x,
                        "normal_N": list(R.normal),
                        "vertical_N": list(R.vertical),
                        "tangential_N": list(R.tangential),
                        "psi_deg": pose.degrees()["psi"],
                        "h_mm": [v * 1000 for v in pose.h],
                        "lifted_off": list(R.lifted_off),
                    }
                )
            except ValueError as exc:  # no pose at this position
                rows.append((x, None, None, None, None, "unreachable"))
                pts.append({"x_mm": x, "normal_N": None, "error": " ".join(str(exc).split())})
            prog.update()
    lifted_any = sorted({w for p in pts for w in p.get("lifted_off", [])})
    unreachable = sum(1 for p in pts if p["normal_N"] is None)
    summary = (
        f"lift-off of wheel(s) {', '.join(lifted_any)} along the traverse"
        if lifted_any
        else "no lift-off along the traverse"
    ) + (f"; {unreachable} position(s) unreachable" if unreachable else "")
    text = "\n".join(
        [
            _rover_header(args, rover),
            a.describe(),
            f"profile {args.profile}: wheel A's centre from x = {lo:g} to {hi:g} mm "
            f"({n} positions; the rover travels toward -x)",
            table(("x_A (mm)", "R_AN (N)", "R_BN (N)", "R_CN (N)", "psi (deg)", "lift-off"), rows),
            summary,
        ]
    )
    data = {
        "profile": str(args.profile),
        "mass_model": args.mass_model,
        "line": args.line,
        "traverse": pts,
        "lifted_off": lifted_any,
        "unreachable": unreachable,
    }
    _emit(args, data, text, a)
    return 0


def _loads_sweep(args, rover: rb.Rover) -> int:
    if args.slope is not None or args.h is not None or args.alpha is not None or args.profile:
        h_opt = spelled(args, "h", "--h-mm")
        raise UserError(
            f"--sweep-slope-deg cannot be combined with --slope-deg, {h_opt}, --alpha-deg "
            "or --profile"
        )
    lo, hi, n = _sweep("--sweep-slope-deg", args.sweep_slope_deg, -90, 90, " deg", True)
    # the assumptions of every point of the sweep (those of static_reactions)
    a = Assumptions(
        mass_model=args.mass_model, line=args.line, weight=rover.weight, **_spring(rover)
    )
    rows, pts = [], []
    with _progress(args, n, "slope sweep") as prog:
        for i in range(n):
            s = lo + (hi - lo) * i / (n - 1)
            try:
                R = reactions_on_slope(rover, math.radians(s), args.mass_model, args.line)
                rows.append((s, *R.normal, ", ".join(R.lifted_off) or "-"))
                pts.append(
                    {"slope_deg": s, "normal_N": list(R.normal), "lifted_off": list(R.lifted_off)}
                )
            except ValueError as exc:  # pose unreachable on this slope
                rows.append((s, None, None, None, "unreachable"))
                pts.append({"slope_deg": s, "normal_N": None, "error": str(exc)})
            prog.update()
    try:
        lim = [math.degrees(v) for v in slope_limits(rover, args.mass_model, args.line)]
        lim_text = f"both bogie wheels loaded for slopes {lim[0]:.3f} .. {lim[1]:.3f} deg"
    except ValueError as exc:
        lim, lim_text = None, f"slope range: {exc}"
    text = "\n".join(
        [
            _rover_header(args, rover),
            a.describe(),
            table(("slope (deg)", "R_AN (N)", "R_BN (N)", "R_CN (N)", "lift-off"), rows),
            lim_text,
        ]
    )
    data = {
        "mass_model": args.mass_model,
        "line": args.line,
        "sweep": pts,
        "slope_limits_deg": lim,
    }
    _emit(args, data, text, a)
    return 0


def cmd_climb(args) -> int:
    rover, friction = load_rover(args)
    f = _static_friction(args, friction)
    H = _step_height(args, rover)
    phases = [
        w for w in Direction.of(args.direction).order if args.phase is None or w in args.phase
    ]
    default_drive = tuple(args.drive_n) if args.drive_n is not None else CLIMB_DRIVE_N
    drives = {w: tuple(getattr(args, f"drive_{w.lower()}_n") or default_drive) for w in "ABC"}
    out, rows, assumed = [], [], []
    for w in phases:
        try:
            c = rb.against_step(
                rover, w, drives[w], f, args.mass_model, step_height=H, direction=args.direction
            )
        except ValueError as exc:  # inputs are checked above: the phase's pose fails
            out.append(
                {"pressed": w, "reachable": False, "drive_N": list(drives[w]), "reason": str(exc)}
            )
            rows.append((w, "-", "-", "-", "-", "-", "-", "unreachable"))
            continue
        assumed.append(c.assumptions)
        out.append(
            {
                "pressed": w,
                "reachable": True,
                "drive_N": list(drives[w]),
                "vertical_N": list(c.vertical),
                "normal_N": list(c.normal),
                "tangential_N": list(c.tangential),
                "wheel_torque_Nm": list(c.wheel_torque),
                "push_N": c.push,
                "spring_moment_Nmm": c.spring_moment * 1000,
                "margins_N": dict(c.margins),
                "binding": c.binding,
                "min_margin_N": c.min_margin,
                "feasible": c.feasible,
            }
        )
        rows.append(
            (
                w,
                c.vertical[0],
                c.vertical[1],
                c.vertical[2],
                c.push,
                _torque_text(c.wheel_torque),
                f"{c.min_margin:+.4f} ({c.binding})",
                "feasible" if c.feasible else "NOT feasible",
            )
        )
    torque_line, torque_data, over = _torque_check(
        args, {f"{o['pressed']} pressed": o["wheel_torque_Nm"] for o in out if o["reachable"]}
    )
    for o in out:
        if o["reachable"]:
            o["wheel_torque_over_motor"] = over[f"{o['pressed']} pressed"]
    # the phases share their assumptions; with none reachable, those they were asked with
    a = (
        assumed[0]
        if assumed
        else Assumptions(
            mass_model=args.mass_model,
            line="contact",  # the step phases act at the contact points
            direction=args.direction,
            step_height=H,
            friction=f,
            cohesion_force=0.0,
            face_friction=f,
            weight=rover.weight,
            **_spring(rover),
        )
    )
    lines = [
        _rover_header(args, rover),
        a.describe(),
        _drive_text(drives, phases),
        table(
            (
                "pressed",
                "V_A (N)",
                "V_B (N)",
                "V_C (N)",
                "push (N)",
                "torque T_A, T_B, T_C (N*m)",
                "min margin (N)",
                "result",
            ),
            rows,
        ),
        torque_line,
    ]
    for o in out:
        if o["reachable"]:
            m = ", ".join(f"{k} {v:+.4f}" for k, v in o["margins_N"].items())
            lines.append(f"  {o['pressed']} pressed: margins (N) {m}")
        else:
            lines.append(f"  {o['pressed']} pressed: {o['reason']}")
    data = {
        "step_height_mm": H * 1000,
        "friction": f,
        "drive_N": list(default_drive),
        "drives_N": {f"{w} pressed": list(drives[w]) for w in phases},
        "direction": args.direction,
        "mass_model": args.mass_model,
        "phases": out,
        "feasible": all(o.get("feasible", False) for o in out),
        **torque_data,
    }
    _emit(args, data, "\n".join(lines), a)
    return 0


def cmd_climbable_height(args) -> int:
    rover, friction = load_rover(args)
    f = _static_friction(args, friction)
    c = rb.climbable_height(
        rover,
        f,
        face_friction=args.face_friction,
        direction=args.direction,
        mass_model=args.mass_model,
    )
    lines = [
        _rover_header(args, rover),
        c.assumptions.describe(),
        f"climbable step height {c.height * 1000:.3f} mm (every step up to it can be started)",
        f"limited by: {c.limited_by}",
        f"geometric limit h_max (Eq. 20) {c.geometric_limit * 1000:.3f} mm",
    ]
    data = {
        "height_mm": c.height * 1000,
        "limited_by": c.limited_by,
        "h_max_mm": c.geometric_limit * 1000,
        "friction": f,
        "face_friction": c.assumptions.face_friction,
        "direction": args.direction,
        "mass_model": args.mass_model,
    }
    _emit(args, data, "\n".join(lines), c.assumptions)
    return 0


def cmd_min_friction(args) -> int:
    rover, _ = load_rover(args)
    H = _step_height(args, rover)
    m = rb.min_friction(rover, H, direction=args.direction, mass_model=args.mass_model)
    rows, phases = [], {}
    for ph, need in m.phases.items():
        d = m.distributions[ph]
        rows.append(
            (
                ph,
                float(need),
                ", ".join(f"{v:.4f}" for v in d.normal),
                ", ".join(f"{v:.4f}" for v in d.tangential),
                "binding" if ph == m.binding else "",
            )
        )
        phases[ph] = {
            "friction": float(need),
            "normal_N": list(d.normal),
            "tangential_N": list(d.tangential),
            "ratios": [float(v) for v in d.ratios],
            "binding_wheels": list(d.binding),
        }
    lines = [
        _rover_header(args, rover),
        m.assumptions.describe(),
        f"minimum friction {m.friction:.4f} (binding phase: {m.binding})",
        table(("phase", "friction", "normal N_A, N_B, N_C (N)", "tangential (N)", "binds"), rows),
    ]
    data = {
        "friction": float(m.friction),
        "binding": m.binding,
        "phases": phases,
        "step_height_mm": H * 1000,
        "direction": args.direction,
        "mass_model": args.mass_model,
    }
    _emit(args, data, "\n".join(lines), m.assumptions)
    return 0


def _drive_text(drives: dict, phases: Sequence[str]) -> str:
    """``drive F = (...) N``, or one triple per phase when the phases differ."""

    def triple(w):
        return f"({', '.join(f'{v:g}' for v in drives[w])})"

    if len({drives[w] for w in phases}) <= 1 and phases:
        return f"drive F = {triple(phases[0])} N"
    return "drive F (N): " + "; ".join(f"{w} pressed {triple(w)}" for w in phases)


def _full_rover_path(args) -> Path:
    return args.rover if args.rover is not None else PAPER_FULL_ROVER_FILE


def load_full_rover(args) -> tuple[FullRover, Friction | None]:
    """The whole rover of the command line: a whole-rover file (its track replaced by
    --track-mm if given), or a plain rover file made whole with --track-mm; the spring
    overrides applied to both sides."""
    path = _full_rover_path(args)
    if has_full_table(path):
        full, friction = read_full_rover_file(path)
        if args.track is not None:
            full = full.with_(track=args.track)
    else:
        if args.track is None:
            raise UserError(
                f"--track-mm: {path} has no [full] table (it is one side of a rover); give "
                "the track --track-mm T to make it a whole rover (body twice the side's "
                "m_body at (e, 0, 0)), or a whole-rover file such as rovers/paper_full.toml"
            )
        side, friction = load_rover_file(path)
        full = FullRover(side=side, track=args.track, m_body=2 * side.m_body, cg=(side.e, 0, 0))
    changes = {}
    if getattr(args, "preload", None) is not None:
        changes["spring_preload"] = args.preload
    if getattr(args, "k", None) is not None:
        changes["spring_k"] = args.k
    if changes:
        full = full.with_(side=full.side.with_(**changes))
    return full, friction


def _full_header(args, full: FullRover) -> str:
    t = full.track if isinstance(full.track, tuple) else (full.track,)
    side = full.side
    spring = (
        f", spring M_k0 = {side.spring_preload * 1000:g} N*mm, k = {side.spring_k * 1000:g} "
        "N*mm/rad"
        if side.spring_preload or side.spring_k
        else ", no spring"
    )
    return (
        f"rover: {_full_rover_path(args)} (whole rover: W = {full.weight:.4f} N, track "
        f"{' / '.join(f'{v * 1000:g}' for v in t)} mm, body {full.m_body:g} kg at "
        f"({', '.join(f'{v * 1000:g}' for v in full.cg)}) mm{spring})"
    )


def _full_pose(args, full: FullRover):
    h = tuple(args.h6) if getattr(args, "h6", None) is not None else (0.0,) * 6
    return full_pose(full, h)


def cmd_stability(args) -> int:
    full, _ = load_full_rover(args)
    pose = _full_pose(args, full)
    s = full_stability(full, pose)
    R = full_static_reactions(full, pose)
    dirs = TIP_DIRECTIONS if args.tip_direction is None else (args.tip_direction,)
    tips = {d: tip_over(full, d) for d in dirs}
    lifted = [w for w, b in zip(FULL_WHEELS, R.lifted_off) if b]
    lines = [
        _full_header(args, full),
        R.assumptions.describe(),
        f"support polygon {' '.join(s.support)}; smallest force-angle margin "
        f"{math.degrees(s.margin):.3f} deg about {s.axis} ("
        + ("stable" if s.margin > 0 else "TIPS OVER")
        + f"); measure {s.measure:.4g} N*m",
        table(
            ("tip-over axis", "margin (deg)"),
            [(k, math.degrees(v)) for k, v in s.angles.items()],
            3,
        ),
        "wheel loads (N): "
        + ", ".join(f"{w} {v:.4f}" for w, v in zip(FULL_WHEELS, R.normal))
        + (f"; LIFT-OFF: {', '.join(lifted)}" if lifted else ""),
        table(
            ("slope falling", "tip-over slope (deg)", "first wheel unloaded"),
            [(d, t.degrees, t.wheel) for d, t in tips.items()],
            3,
        ),
        "(the tip-over slopes are for the suspension in its flat pose; '-': no wheel "
        "unloaded up to 85 deg)",
    ]
    data = {
        "support": list(s.support),
        "margins_deg": {k: math.degrees(v) for k, v in s.angles.items()},
        "margin_deg": math.degrees(s.margin),
        "axis": s.axis,
        "stable": bool(s.margin > 0),
        "measure_Nm": float(s.measure),
        "centre_of_mass_mm": [float(v) * 1000 for v in s.centre_of_mass],
        "h_mm": [float(v) * 1000 for v in pose.h],
        "wheels": list(FULL_WHEELS),
        "normal_N": [float(v) for v in R.normal],
        "lifted_off": lifted,
        "body_pitch_deg": math.degrees(pose.body_pitch),
        "body_roll_deg": math.degrees(pose.body_roll),
        "tip_over": {
            d: {"slope_deg": t.degrees, "wheel": t.wheel, "azimuth_deg": math.degrees(t.azimuth)}
            for d, t in tips.items()
        },
        "weight_N": full.weight,
    }
    _emit(args, data, "\n".join(lines), R.assumptions)
    return 0


def cmd_turn(args) -> int:
    full, friction = load_full_rover(args)
    f = _static_friction(args, friction)
    mu = f if args.mu_lat is None else args.mu_lat
    pose = _full_pose(args, full)
    R = full_static_reactions(full, pose)
    radius = 0.0 if args.radius is None else args.radius
    t = full_turning(full, mu, f, pose=pose, radius=radius)
    hi = TURN_PRELOAD_MAX_NM if args.preload_max is None else args.preload_max
    if hi < 0:
        raise UserError(
            f"{spelled(args, 'preload_max', '--preload-max-nmm')}: the upper end must be >= 0 "
            f"(the scan starts at 0), got {hi * 1000:g} N*mm"
        )
    try:
        sch = preload_schedule(full, mu, f, preload_bounds=(0.0, hi))
        sched = {
            "turn_preload_Nmm": sch.turn * 1000,
            "climb_preload_Nmm": None if sch.climb is None else sch.climb * 1000,
            "resisting_turn_Nm": sch.resisting_turn,
            "resisting_climb_Nm": sch.resisting_climb,
            "min_load_N": sch.min_load,
            "preload_max_Nmm": hi * 1000,
        }
        climb = (
            "no preload lets a climb start"
            if sch.climb is None
            else f"a climb needs {sch.climb * 1000:.4f} N*mm (resisting "
            f"{sch.resisting_climb:.4f} N*m)"
        )
        sched_text = (
            f"preload schedule (0 .. {hi * 1000:g} N*mm, every wheel >= {sch.min_load:.4g} N): "
            f"the turn is easiest at {sch.turn * 1000:.4f} N*mm (resisting "
            f"{sch.resisting_turn:.4f} N*m); {climb}"
        )
    except ValueError as exc:
        sched = None
        sched_text = f"preload schedule: {' '.join(str(exc).split())}"
    a = dataclasses.replace(R.assumptions, friction=f)
    lines = [
        _full_header(args, full),
        a.describe() + f"; lateral friction mu_lat {mu:g}",
        ("turn in place" if radius == 0 else f"turn on a radius of {radius * 1000:g} mm")
        + f": resisting yaw moment {t.resisting:.4f} N*m, available "
        f"{t.available:.4f} N*m, margin {t.margin:+.4f} N*m: "
        + ("can turn" if t.can_turn else "CANNOT turn")
        + f" (turning centre at x = {t.centre_x * 1000:.3f} mm)",
        "wheel loads (N): " + ", ".join(f"{w} {v:.4f}" for w, v in zip(FULL_WHEELS, t.normal)),
        "drives (N, forward +): "
        + ", ".join(
            f"{w} {_tidy(v):.4f}" + (" (brakes)" if b else "")
            for w, v, b in zip(FULL_WHEELS, t.drives, t.braking)
        )
        + f"; power {t.power:.4f} W per rad/s of yaw",
        sched_text,
    ]
    data = {
        "mu_lat": mu,
        "friction": f,
        "resisting_Nm": t.resisting,
        "available_Nm": t.available,
        "margin_Nm": t.margin,
        "can_turn": bool(t.can_turn),
        "centre_x_mm": t.centre_x * 1000,
        "radius_mm": radius * 1000,
        "drives_N": [float(v) for v in t.drives],
        "braking": [bool(b) for b in t.braking],
        "speed_m_per_s_per_rad_per_s": [float(v) for v in t.speed],
        "power_W_per_rad_per_s": t.power,
        "wheels": list(FULL_WHEELS),
        "normal_N": [float(v) for v in t.normal],
        "h_mm": [float(v) * 1000 for v in pose.h],
        "preload_schedule": sched,
    }
    if sched is None:
        data["preload_schedule_error"] = sched_text.split(": ", 1)[1]
    _emit(args, data, "\n".join(lines), a)
    return 0


def _tidy(v: float) -> float:
    """``v``, or 0.0 within :data:`JSON_ZERO` of zero (no "-0" from round-off)."""
    return 0.0 if abs(v) < JSON_ZERO else float(v)


def _not_with_full(args, options: dict) -> None:
    """Refuse the one-side options ``{dest: (option, default)}`` that --full does not
    take."""
    for dest, (opt, default) in options.items():
        if getattr(args, dest, default) != default:
            raise UserError(f"{spelled(args, dest, opt)} does not apply with --full")


def _loads_full(args) -> int:
    """``loads --full``: the six normal loads of the whole rover on the heights --h-mm."""
    _not_with_full(
        args,
        {
            "alpha": ("--alpha-deg", None), "slope": ("--slope-deg", None),
            "profile": ("--profile", None), "x": ("--x-mm", None),
            "traverse": ("--traverse", None), "sweep_slope_deg": ("--sweep-slope-deg", None),
            "mass_model": ("--mass-model", "wheels"), "line": ("--line", "contact"),
        },
    )  # fmt: skip
    if args.h is not None and len(args.h) != 6:
        opt = spelled(args, "h", "--h-mm")
        raise UserError(
            f"{opt}: with --full six heights (A_L B_L C_L A_R B_R C_R), got {len(args.h)}"
        )
    full, _ = load_full_rover(args)
    h = tuple(args.h) if args.h is not None else (0.0,) * 6
    pose = full_pose(full, h)
    R = full_static_reactions(full, pose)
    lifted = [w for w, b in zip(FULL_WHEELS, R.lifted_off) if b]
    if lifted and not args.allow_liftoff:
        raise UserError(
            f"wheel(s) {', '.join(lifted)} would need a pulling reaction on this ground "
            "(--allow-liftoff prints the raw solution)"
        )
    statics = (
        "contact forces parallel to gravity at the contact points; body pitch = mean of "
        "the rockers' (ratio-1 differential), roll from the pivots; side planes "
        "perpendicular to the ground plane"
    )
    rows = [
        (w, R.normal[i], R.normal[i] / R.weight, "LIFTS OFF" if R.lifted_off[i] else "-")
        for i, w in enumerate(FULL_WHEELS)
    ]
    text = "\n".join(
        [
            _full_header(args, full),
            R.assumptions.describe(),
            f"statics: {statics}",
            f"body pitch {math.degrees(pose.body_pitch):.4f} deg, roll "
            f"{math.degrees(pose.body_roll):.4f} deg; differential torque "
            f"{_tidy(R.differential_torque) * 1000:.4g} N*mm; spring moments "
            f"{R.spring_moment[0] * 1000:.4g}, {R.spring_moment[1] * 1000:.4g} N*mm",
            table(("wheel", "normal (N)", "share", "lifted off"), rows, 4),
        ]
    )
    if lifted:
        text += f"\nLIFT-OFF: wheel(s) {', '.join(lifted)} would need a pulling reaction"
    data = {
        "wheels": list(FULL_WHEELS),
        "normal_N": [float(v) for v in R.normal],
        "lifted_off": [bool(b) for b in R.lifted_off],
        "lifted_off_wheels": lifted,
        "weight_N": R.weight,
        "differential_torque_Nm": R.differential_torque,
        "spring_moment_Nmm": [float(v) * 1000 for v in R.spring_moment],
        "body_pitch_deg": math.degrees(pose.body_pitch),
        "body_roll_deg": math.degrees(pose.body_roll),
        "rocker_deg": [math.degrees(v) for v in pose.rocker],
        "bogie_deg": [math.degrees(v) for v in pose.bogie],
        "h_mm": [float(v) * 1000 for v in pose.h],
        "statics": statics,
    }
    _emit(args, data, text, R.assumptions)
    return 0


def _min_preload_full(args) -> int:
    """``min-preload --full``: one side's first wheel against the step, the whole rover
    (rbtools.full_min_preload), beside the half rover's answer."""
    _not_with_full(
        args,
        {
            "mass_model": ("--mass-model", "wheels"), "weight_n": ("--weight-n", None),
            "signed": ("--signed", False), "all_rules": ("--all-rules", False),
        },
    )  # fmt: skip
    full, friction = load_full_rover(args)
    step = _step_height_kwarg(args, full.side)
    kw = {
        "side": args.side, "step_height": step, "other_heights": args.other_h,
        "face_friction": args.face_friction, "drive_rule": args.drive_rule,
        "direction": args.direction,
    }  # fmt: skip
    header = _full_header(args, full) + " (its own preload is ignored)"
    statics = "; ".join(FULL_STEP_STATICS)

    def row(sol) -> dict:
        return {
            "preload_Nmm": sol.preload * 1000,
            "half_rover_preload_Nmm": None if sol.half_rover is None else sol.half_rover * 1000,
            "half_rover_error": sol.half_rover_error,
            "drive_rule": sol.assumptions.drive_rule,
            "pressed": f"{sol.wheel}_{sol.side[0].upper()}",
            "drives_N": list(sol.drives),
            "wheels": list(FULL_WHEELS),
            "normal_N": [float(v) for v in sol.normal],
            "face_friction_needed_N": sol.face_friction_needed,
            "pivot_loads_N": list(sol.pivot_loads),
            "differential_torque_Nm": sol.differential_torque,
            "body_pitch_deg": math.degrees(sol.body_pitch),
            "body_roll_deg": math.degrees(sol.body_roll),
            "decoupled": sol.decoupled,
            "residuals": {k: float(v) for k, v in sol.residuals.items()},
        }

    if args.sweep_friction is not None:
        lo, hi, n = _sweep("--sweep-friction", args.sweep_friction, 0, FRICTION_MAX, "")
        rows, pts, a = [], [], None
        with _progress(args, n, "friction sweep") as prog:
            for i in range(n):
                fi = lo + (hi - lo) * i / (n - 1)
                try:
                    sol = rb.full_min_preload(full, friction=fi, **kw)
                    a = a or dataclasses.replace(
                        sol.assumptions,
                        friction=None,
                        face_friction=args.face_friction,
                        drive_rule=args.drive_rule,
                    )
                    half = None if sol.half_rover is None else sol.half_rover * 1000
                    rows.append((fi, sol.preload * 1000, half, "-"))
                    pts.append({"friction": fi, **row(sol)})
                except ValueError as exc:
                    rows.append((fi, None, None, " ".join(str(exc).split())[:70]))
                    pts.append({"friction": fi, "preload_Nmm": None, "error": str(exc)})
                prog.update()
        if a is None:
            a = Assumptions(mass_model="wheels", line="contact", direction=args.direction,
                            drive_rule=args.drive_rule, weight=full.weight)  # fmt: skip
        text = "\n".join(
            [
                header,
                a.describe() + "; friction per row",
                f"statics: {statics}",
                table(("friction", "M_k0 (N*mm)", "half rover (N*mm)", "no solution"), rows, 3),
            ]
        )
        _emit(args, {"side": args.side, "statics": statics, "sweep": pts}, text, a)
        return 0
    f = _static_friction(args, friction)
    sol = rb.full_min_preload(full, friction=f, **kw)
    d = row(sol)
    half = (
        f"{sol.half_rover * 1000:.4f} N*mm"
        if sol.half_rover is not None
        else f"none ({' '.join(sol.half_rover_error.split())})"
    )
    P = sol.pivot_loads
    text = "\n".join(
        [
            header,
            sol.assumptions.describe(),
            f"statics: {statics}",
            f"minimum preload (both springs) {sol.preload * 1000:.4f} N*mm with wheel "
            f"{d['pressed']} against the step; the half rover (one side, half the body): {half}"
            + (" (the sides decouple: the same per-side problem)" if sol.decoupled else ""),
            f"pivot loads P_L {P[0]:.4f} N, P_R {P[1]:.4f} N; differential torque "
            f"{_tidy(sol.differential_torque) * 1000:.4g} N*mm; body pitch "
            f"{math.degrees(sol.body_pitch):.4f} deg, roll {math.degrees(sol.body_roll):.4f} deg",
            f"drives F_A, F_B, F_C {', '.join(f'{v:.4f}' for v in sol.drives)} N; face friction "
            f"needed {sol.face_friction_needed:.4f} N",
            table(
                ("wheel", "load (N)"),
                [
                    (w + (" (face push)" if w == d["pressed"] else ""), v)
                    for w, v in zip(FULL_WHEELS, sol.normal)
                ],
                4,
            ),  # fmt: skip
        ]
    )
    _emit(args, {"friction": f, "side": args.side, "statics": statics, **d}, text,
          sol.assumptions)  # fmt: skip
    return 0


def _preload_kwargs(args, rover: rb.Rover) -> dict:
    return {
        "face_friction": args.face_friction,
        "mass_model": args.mass_model,
        "weight": args.weight_n,
        "step_height": _step_height_kwarg(args, rover),
        "direction": args.direction,
        "signed": args.signed,
    }


def _preload_assumptions(args, rover: rb.Rover, friction: float | None, rule: str | None):
    """The assumptions of ``min-preload`` rows (those of
    :func:`rbtools.min_preload_solution`); ``None`` for what varies from row to row."""
    face = args.face_friction if args.face_friction is not None else friction
    return Assumptions(
        mass_model=args.mass_model,
        line="contact",  # the step phases act at the contact points
        direction=args.direction,
        step_height=_step_height(args, rover),
        friction=friction,
        cohesion_force=0.0,
        face_friction=face,
        weight=rover.weight if args.weight_n is None else args.weight_n,
        drive_rule=rule,
    )


def _preload_torque(sol, rover: rb.Rover) -> list[float]:
    """Drive torque per wheel (N*m) at the minimum preload: the drives of the wheels on
    the ground and the pressed wheel's face friction, times r."""
    F = list(sol.drives)
    F[WHEELS.index(sol.wheel)] = sol.face_friction_needed
    return [float(v) for v in wheel_torque(F, rover.r)]


def _preload_row(sol, rover: rb.Rover) -> dict:
    return {
        "preload_Nmm": sol.preload * 1000,
        "drive_rule": sol.drive_rule,
        "pressed": sol.wheel,
        "drives_N": list(sol.drives),
        "normal_N": list(sol.normal),
        "face_friction_needed_N": sol.face_friction_needed,
        "wheel_torque_Nm": _preload_torque(sol, rover),
        "margins_N": {k: float(v) for k, v in sol.margins.items()},
        "flat_loads_N": list(sol.flat_loads),
        "weight_N": sol.weight,
        "step_height_mm": sol.step_height * 1000,
    }


def cmd_min_preload(args) -> int:
    if args.full:
        return _min_preload_full(args)
    for dest, opt in (
        ("track", "--track-mm"),
        ("other_h", "--other-h-mm"),
        ("k", "--k-nmm-per-rad"),
    ):
        if getattr(args, dest) is not None:
            raise UserError(f"{spelled(args, dest, opt)} needs --full (the whole rover)")
    if args.side != "left":
        raise UserError("--side needs --full (the whole rover)")
    rover, friction = load_rover(args)
    f = _static_friction(args, friction)
    kw = _preload_kwargs(args, rover)
    header = _rover_header(args, rover).split(" (W")[0] + " (its own spring is ignored)"
    if args.sweep_friction is not None:
        lo, hi, n = _sweep("--sweep-friction", args.sweep_friction, 0, FRICTION_MAX, "")
        a = _preload_assumptions(args, rover, None, args.drive_rule)
        rows, pts = [], []
        with _progress(args, n, "friction sweep") as prog:
            for i in range(n):
                fi = lo + (hi - lo) * i / (n - 1)
                try:
                    sol = rb.min_preload_solution(rover, fi, drive_rule=args.drive_rule, **kw)
                    rows.append((fi, sol.preload * 1000, "-"))
                    pts.append({"friction": fi, "preload_Nmm": sol.preload * 1000})
                except ValueError as exc:
                    rows.append((fi, None, " ".join(str(exc).split())[:70]))
                    pts.append({"friction": fi, "preload_Nmm": None, "error": str(exc)})
                prog.update()
        face = "" if args.face_friction is not None else " (also on the face)"
        text = "\n".join(
            [
                header,
                a.describe() + f"; friction per row{face}",
                table(("friction", "M_k0 (N*mm)", "no solution"), rows, 3),
            ]
        )
        data = {"drive_rule": args.drive_rule, "mass_model": a.mass_model, "line": a.line}
        _emit(args, {**data, "sweep": pts}, text, a)
        return 0
    rules = DRIVE_RULES if args.all_rules else (args.drive_rule,)
    sols, rows, assumed = [], [], []
    for rule in rules:
        try:
            sol = rb.min_preload_solution(rover, f, drive_rule=rule, **kw)
        except ValueError as exc:
            if not args.all_rules:
                raise
            sols.append({"drive_rule": rule, "preload_Nmm": None, "error": str(exc)})
            rows.append((rule, None, "-", "-", "-", "-", " ".join(str(exc).split())[:60]))
            continue
        assumed.append(sol.assumptions)
        d = _preload_row(sol, rover)
        sols.append(d)
        rows.append(
            (
                rule,
                d["preload_Nmm"],
                ", ".join(f"{v:.3f}" for v in sol.drives),
                _torque_text(d["wheel_torque_Nm"]),
                ", ".join(f"{v:.3f}" for v in sol.normal),
                ", ".join(f"{v:.3f}" for v in sol.flat_loads),
                "",
            )
        )
    headers = [
        "drive rule",
        "M_k0 (N*mm)",
        "drives F_A, F_B, F_C (N)",
        "torque T_A, T_B, T_C (N*m)",
        "normal N_A, N_B, N_C (N)",
        "flat loads (N)",
        "no solution",
    ]
    if not any(r[-1] for r in rows):
        headers, rows = headers[:-1], [r[:-1] for r in rows]
    if args.all_rules:
        a = _preload_assumptions(args, rover, f, None)
        line = a.describe() + "; drive rule per row"
        data = {"friction": f, "mass_model": a.mass_model, "line": a.line, "rules": sols}
    else:
        a = assumed[0]
        line = a.describe()
        data = {"friction": f, "mass_model": a.mass_model, "line": a.line, **sols[0]}
    torque_line, torque_data, over = _torque_check(
        args, {d["drive_rule"]: d["wheel_torque_Nm"] for d in sols if "wheel_torque_Nm" in d}
    )
    for d in sols:
        if "wheel_torque_Nm" in d:
            d["wheel_torque_over_motor"] = over[d["drive_rule"]]
    if not args.all_rules:
        data["wheel_torque_over_motor"] = sols[0]["wheel_torque_over_motor"]
    text = "\n".join([header, line, table(headers, rows, 3), torque_line])
    _emit(args, {**data, **torque_data}, text, a)
    return 0


def cmd_optimise(args) -> int:
    rover, friction = load_rover(args)
    f = _static_friction(args, friction)
    lo = 0.0 if args.preload_min is None else args.preload_min
    hi = math.inf if args.preload_max is None else args.preload_max
    if lo > hi:
        raise UserError(
            f"{spelled(args, 'preload_max', '--preload-max-nmm')}: the upper bound "
            f"{hi * 1000:g} N*mm is below the lower bound {lo * 1000:g} N*mm"
        )
    opt = optimise_preload(
        rover,
        f,
        face_friction=args.face_friction,
        mass_model=args.mass_model,
        step_height=_step_height_kwarg(args, rover),
        direction=args.direction,
        max_disparity=args.max_disparity,
        drive_split=args.drive_split,
        preload_bounds=(lo, hi),
        max_drive=args.max_drive_n,
        allow_infeasible=args.allow_infeasible,
    )
    # each phase replayed with the optimal preload and drives: its pressed wheel's face
    # friction (the optimum carries the drives of the wheels on the ground only)
    optimal = rover.with_(spring_preload=opt.preload)
    torques = {
        phase: [
            float(v)
            for v in rb.step_response(
                optimal, phase[0], args.mass_model, _step_height_kwarg(args, rover),
                args.direction,
            ).wheel_torque(opt.drives[phase])
        ]
        for phase in opt.drives
    }  # fmt: skip
    torque_line, torque_data, over = _torque_check(args, torques)
    rows = []
    for phase, margins in opt.margins.items():
        low = min(margins, key=margins.get)
        rows.append(
            (
                phase,
                ", ".join(f"{v:.3f}" for v in opt.drives[phase]),
                _torque_text(torques[phase]),
                float(margins[low]),
                low,
                opt.spring_moments[phase] * 1000,
            )
        )
    lines = [
        _rover_header(args, rover).split(" (W")[0]
        + f" (k = {rover.spring_k * 1000:g} N*mm/rad; its preload is the unknown)",
        opt.assumptions.describe(),
        f"max disparity {args.max_disparity:g}, drive split {args.drive_split}",
        f"optimal preload M_k0 = {opt.preload * 1000:.4f} N*mm: smallest grip margin "
        f"{opt.min_margin:+.4f} N ({opt.binding}), "
        + ("feasible" if opt.feasible else "NOT feasible")
        + f"; flat-ground disparity {opt.disparity:.3f}; solver {opt.solver} {opt.status}",
        table(
            (
                "phase",
                "drives F_A, F_B, F_C (N)",
                "torque T_A, T_B, T_C (N*m)",
                "min margin (N)",
                "at",
                "M_k (N*mm)",
            ),
            rows,
        ),
        "flat-ground loads (N): " + ", ".join(f"{v:.4f}" for v in opt.flat_loads),
        "active constraints: " + ", ".join(opt.active),
        torque_line,
    ]
    data = {
        "preload_Nmm": opt.preload * 1000,
        "min_margin_N": float(opt.min_margin),
        "binding": opt.binding,
        "feasible": bool(opt.feasible),
        "active": list(opt.active),
        "margins_N": {ph: {k: float(v) for k, v in m.items()} for ph, m in opt.margins.items()},
        "drives_N": {ph: list(v) for ph, v in opt.drives.items()},
        "wheel_torque_Nm": torques,
        "wheel_torque_over_motor": over,
        **torque_data,
        "spring_moments_Nmm": {ph: v * 1000 for ph, v in opt.spring_moments.items()},
        "flat_loads_N": list(opt.flat_loads),
        "disparity": float(opt.disparity),
        "friction": f,
        "status": opt.status,
        "solver": opt.solver,
    }
    _emit(args, data, "\n".join(lines), opt.assumptions)
    return 0


def cmd_simulate(args) -> int:
    rover, friction = load_rover(args)
    if args.friction is not None:
        fr = tuple(args.friction)
        if fr[1] > fr[0]:
            raise UserError(f"--friction: DYNAMIC = {fr[1]} must not exceed STATIC = {fr[0]}")
    elif friction is not None:
        fr = (friction.static, friction.dynamic)
    else:
        raise UserError(
            "--friction: the rover file has no [friction] table; give --friction STATIC DYNAMIC"
        )
    _check_duration(args, rover)
    H = _step_height_kwarg(args, rover)  # checked before the work
    motor, motor_from = _motor(args)
    if args.csv is not None:
        _check_output_file("--csv", args.csv)  # before the work, not after it
    prog = _progress(args, 1000, f"simulate {args.start}")
    try:
        with prog, _mujoco_warnings() as warned:
            res = rb.simulate(
                rover,
                start=args.start,
                friction=fr,
                duration=args.duration_s,
                direction=args.direction,
                params=None if H is None else _dynamics_params(step_height=H),
                motor=motor,
                progress=lambda t, T, **_: prog.set(
                    round(1000 * t / T) if T else 0, f"t = {t:.2f} s"
                ),
            )
    except ImportError as exc:
        raise UserError(str(exc)) from None
    if warned:  # MuJoCo resets an unstable state and carries on: not an answer
        preload = spelled(args, "preload", "--preload-nmm")
        k = spelled(args, "k", "--k-nmm-per-rad")
        raise UserError(
            f"the simulation became unstable (MuJoCo: {warned[0]}): it cannot integrate "
            f"this rover, spring and friction; check the rover file, {preload}, {k} and "
            "--friction"
        )
    _check_finite_run(res)
    a = Assumptions(
        direction=args.direction,
        step_height=float(res.meta.get("step_height_m", rover.r)),
        friction=fr[0],
        dynamic_friction=fr[1],
        spring_preload=res.spring_preload,
        spring_k=res.spring_k,
        spring_one_sided=rover.spring_one_sided,
    )
    nf = np.asarray(res.normal_forces)
    rows = [
        (w, float(nf[:, i].mean()), float(nf[:, i].min()), float(nf[:, i].max()))
        for i, w in enumerate(res.wheels)
    ]
    t_up = getattr(res, "t_climbed", math.nan)
    lines = [
        _rover_header(args, rover),
        a.describe(),
        f"start: the {args.start} wheels against the step",
        f"outcome: {res.outcome} (climbed: {'yes' if res.climbed else 'no'}"
        + (f", at t = {t_up:.2f} s" if res.climbed and math.isfinite(t_up) else "")
        + ")",
        f"forward travel {float(res.x[-1]) * 1000:.1f} mm in {float(res.t[-1]):.2f} s "
        f"simulated; real-time factor {res.real_time_factor:.2f}",
        table(("wheel", "mean normal (N)", "min (N)", "max (N)"), rows),
        f"motor: {motor_from}: peak torque {res.motor_peak_torque:.4g} N*m; at the end "
        f"(mean over the last {res.summary()['end_window_s']:g} s):",
        table(
            ("wheel", "speed (rad/s)", "torque (N*m)", "current (A)", "state"),
            [
                (
                    w,
                    float(res.end_wheel_speed[i]),
                    float(res.end_torque[i]),
                    float(res.end_current[i]),
                    res.wheel_states[i],
                )
                for i, w in enumerate(res.wheels)
            ],  # fmt: skip
            4,
        ),
    ]
    if args.csv is not None:
        import csv

        with open(args.csv, "w", newline="") as fh:
            wr = csv.writer(fh)
            wr.writerow(["t_s", "x_mm", *(f"N_{w}_N" for w in res.wheels)])
            for k in range(len(res.t)):
                wr.writerow(
                    [f"{res.t[k]:.4f}", f"{res.x[k] * 1000:.4f}"] + [f"{v:.5f}" for v in nf[k]]
                )
        lines.append(f"time series written to {args.csv}")
    data = {
        "climbed": bool(res.climbed),
        "outcome": res.outcome,
        "t_climbed_s": t_up if math.isfinite(t_up) else None,
        "start": args.start,
        "direction": args.direction,
        "step_height_mm": a.step_height * 1000,
        "friction": list(fr),
        "spring_preload_Nmm": rover.spring_preload * 1000,
        "duration_s": float(res.t[-1]),
        "final_x_mm": float(res.x[-1]) * 1000,
        "real_time_factor": float(res.real_time_factor),
        "wheels": list(res.wheels),
        "normal_force_mean_N": [r[1] for r in rows],
        "motor": motor_from,
        "motor_peak_torque_Nm": float(res.motor_peak_torque),
        "end_window_s": res.summary()["end_window_s"],
        "wheel_states": list(res.wheel_states),
        "end_wheel_speed_rad_per_s": [float(v) for v in res.end_wheel_speed],
        "end_motor_torque_Nm": [float(v) for v in res.end_torque],
        "end_motor_current_A": [float(v) for v in res.end_current],
    }
    _emit(args, data, "\n".join(lines), a)
    return 0


def _dynamics_params(**changes):
    """``DynamicsParams`` with ``changes`` (MuJoCo's model; imported only here)."""
    from rbtools.dynamics.params import DynamicsParams

    return DynamicsParams(**changes)


def _check_duration(args, rover: rb.Rover) -> None:
    """The simulated time, given or by default, at most :data:`DURATION_MAX_S`."""
    if args.duration_s is not None:
        return
    from rbtools.dynamics.params import DynamicsParams

    p = DynamicsParams()
    T = p.drive_delay + p.speed / p.acceleration + 5.0 * rover.r / p.speed  # its default
    if T > DURATION_MAX_S:
        raise UserError(
            f"--duration-s: the default simulated time for this rover (the speed ramp plus "
            f"5 r of travel) is {T:.6g} s, above the limit {DURATION_MAX_S:g} s; give "
            "--duration-s"
        )


class _mujoco_warnings:
    """Collect MuJoCo's warnings (printed on stderr by its C code otherwise) into a
    list for the duration of a run; without MuJoCo, an empty list."""

    def __enter__(self) -> list[str]:
        self.warned: list[str] = []
        try:
            import mujoco
        except ImportError:
            self.mj = None
            return self.warned
        self.mj = mujoco
        self.previous = mujoco.get_mju_user_warning()
        mujoco.set_mju_user_warning(lambda msg: self.warned.append(" ".join(str(msg).split())))
        return self.warned

    def __exit__(self, *exc) -> None:
        if self.mj is not None:
            self.mj.set_mju_user_warning(self.previous)


def _check_finite_run(res) -> None:
    """A run whose state became NaN or infinite (MuJoCo unstable) is an error, not an
    answer."""
    for name, v in (("x", res.x), ("t", res.t), ("normal forces", res.normal_forces)):
        if not np.isfinite(np.asarray(v, dtype=float)).all():
            raise UserError(
                f"the simulation became unstable ({name} not finite): MuJoCo cannot "
                "integrate this rover and friction; check the rover file and --friction"
            )


def _check_output_file(option: str, path: Path) -> None:
    """``path`` can be written as a file: not a directory, its folder exists and is
    writable (checked before the work, so that an hour of simulation is not lost)."""
    try:
        st = os.stat(path)
    except FileNotFoundError:
        st = None
    except OSError as exc:
        raise UserError(f"{option} {path}: {exc.strerror}") from None
    if st is not None:
        if stat.S_ISDIR(st.st_mode):
            raise UserError(f"{option} {path} is a directory; give a file name")
        if not (stat.S_ISREG(st.st_mode) or stat.S_ISCHR(st.st_mode)):
            raise UserError(f"{option} {path} exists and is not a regular file")
        if not os.access(path, os.W_OK):
            raise UserError(f"{option} {path} is not writable")
        return
    parent = path.parent if str(path.parent) else Path(".")
    if not parent.is_dir():
        raise UserError(f"{option} {path}: the folder {parent} does not exist")
    if not os.access(parent, os.W_OK | os.X_OK):
        raise UserError(f"{option} {path}: the folder {parent} is not writable")


def _check_output_dir(option: str, path: Path) -> None:
    """``path`` is, or can be made, a writable folder (checked before the work)."""
    if path.exists() and not path.is_dir():
        raise UserError(f"{option} {path} exists and is not a folder; give a folder")
    try:
        path.mkdir(parents=True, exist_ok=True)
    except OSError as exc:
        raise UserError(f"{option} {path}: cannot create the folder: {exc.strerror}") from None
    if not os.access(path, os.W_OK | os.X_OK):
        raise UserError(f"{option} {path}: the folder is not writable")


def _refuse_rover(args, why: str) -> None:
    """Commands that do not use a rover file refuse ``--rover`` instead of ignoring it."""
    if args.rover is not None:
        raise UserError(f"--rover is not accepted by `{args.command}`: {why}")


#: ``reproduce``: each table of the report states its own assumptions
_REPORT_ASSUMPTIONS = "the paper's readings, stated with each table of the report"


def cmd_reproduce(args) -> int:
    from rbtools.report.__main__ import outcome, outcome_text, write_report

    _refuse_rover(args, "the report compares the paper's rover (Table I) with the paper")
    _check_output_dir("--out", args.out)
    rep = write_report(args.out, args.dynamics, verbose=not args.quiet)
    data = {**outcome(rep), "assumptions": {"per_table": _REPORT_ASSUMPTIONS}}
    if args.json:
        print(dumps(data))
    else:
        print(outcome_text(rep))
        print(f"assumptions: {_REPORT_ASSUMPTIONS} (rover rovers/paper.toml, Table I)")
    for problem in rep.problems():
        print(f"error: {problem}", file=sys.stderr)
    return rep.status


def cmd_derive_check(args) -> int:
    from rbtools.kernels import freshness

    _refuse_rover(args, "it checks generated/, which does not depend on a rover")
    try:
        f = freshness.check_generated(freshness.DERIVE_DIR, freshness.GENERATED_DIR)
    except FileNotFoundError as exc:
        raise UserError(str(exc)) from None
    data = {
        "fresh": f.fresh,
        "source_hash": f.source_hash,
        "recorded_hash": f.recorded_hash,
        "changed_sources": list(f.changed_sources),
        "bad_artifacts": list(f.bad_artifacts),
    }
    a = Assumptions()
    text = f.message() + "\n" + a.describe() + " (generated/ does not depend on a rover)"
    _emit(args, data, text, a)
    return 0 if f.fresh else EXIT_STALE


# -- design sweeps and the design report (rbtools.design.sweep, rbtools.design.optimise) ------
#: the most points of one ``sweep`` (the table is held in memory: ~15 columns of 8 bytes)
SWEEP_POINTS_MAX = 10_000_000
#: the unit spellings of a ``--param`` name: suffix -> the decimal exponent to SI (an exact
#: shift, as the options' units) or "deg", per kind of quantity
_PARAM_UNITS: dict[str, dict[str, int | str]] = {
    "length": {"": 0, "m": 0, "mm": -3},
    "angle": {"": 0, "rad": 0, "deg": "deg"},
    "moment": {"": 0, "nm": 0, "nmm": -3},
    "stiffness": {"": 0, "nm_per_rad": 0, "nmm_per_rad": -3},
    "mass": {"": 0, "kg": 0},
    "accel": {"": 0, "m_per_s2": 0},
    "ratio": {"": 0},
}
_PARAM_KIND = {
    **dict.fromkeys(("L1", "L2", "L3", "L4", "r", "e", "step_height"), "length"),
    "gamma": "angle",
    "beta": "angle",
    "spring_preload": "moment",
    "preload": "moment",
    "spring_k": "stiffness",
    "m_body": "mass",
    "m_wheel": "mass",
    "g": "accel",
    "friction": "ratio",
    "face_friction": "ratio",
}
#: the SI unit of each kind, as the table's columns and --json keys carry it
_KIND_UNIT = {"length": "m", "angle": "rad", "moment": "Nm", "stiffness": "Nm_per_rad",
              "mass": "kg", "accel": "m_per_s2", "ratio": ""}  # fmt: skip
#: the metrics' columns and their SI units ("" dimensionless)
_METRIC_UNITS = {"min_preload": "Nm", "min_friction": "", "climbable_height": "m",
                 "flat_load_A": "N", "flat_load_B": "N", "flat_load_C": "N",
                 "load_disparity": ""}  # fmt: skip


class _Count:
    """An argparse type: a whole number in ``[1, hi]``."""

    def __init__(self, hi: int, what: str):
        self.hi, self.what = hi, what
        self.__name__ = "count"

    def __call__(self, text: str) -> int:
        try:
            v = int(text)
        except ValueError:
            raise argparse.ArgumentTypeError(f"{text!r} is not a whole number") from None
        if not 1 <= v <= self.hi:
            raise argparse.ArgumentTypeError(
                f"{text} is out of range: {self.what} must lie in [1, {self.hi}]"
            )
        return v


def _param_range(base: str) -> tuple[float, float, bool, bool]:
    """(lo, hi, lo_open, hi_open) of a swept parameter, SI."""
    if base in ("friction", "face_friction"):
        return 0.0, FRICTION_MAX, True, False
    if base in ("gamma", "beta"):
        return 0.0, math.pi, True, True
    if base == "step_height":
        return 0.0, LIMITS["r"][1] * 10, True, False
    if base == "preload":
        base = "spring_preload"
    lo, hi, _ = LIMITS[base]
    return lo, hi, False, False


def _split_param_name(name: str) -> tuple[str, int | str, str]:
    """``L1_mm`` -> (``L1``, -3, ``mm``): the swept parameter, the conversion to SI
    (:data:`_PARAM_UNITS`) and the unit written (``""`` for SI without a suffix)."""
    from rbtools.design.sweep import PARAMETERS

    if name in PARAMETERS:
        return name, 0, ""
    low = name.lower()
    for base in sorted(PARAMETERS, key=len, reverse=True):
        if low.startswith(base.lower() + "_"):
            unit = low[len(base) + 1 :]
            units = _PARAM_UNITS[_PARAM_KIND[base]]
            if unit in units:
                return base, units[unit], unit
            spell = ", ".join(f"{base}_{u}" for u in units if u) or "no unit suffix"
            raise UserError(
                f"--param {name}: unknown unit {unit!r} for {base} (write {base} in SI, or {spell})"
            )
    raise UserError(
        f"--param {name}: unknown sweep parameter {name!r}; choose among "
        f"{', '.join(PARAMETERS)} (SI, or with a unit suffix such as L1_mm, gamma_deg, "
        "preload_nmm, step_height_mm)"
    )


def _parse_param(text: str, design: str, n: int | None) -> tuple[str, list, dict]:
    """One ``--param NAME=LOW:HIGH[:N]`` or ``NAME=v1,v2,...``: (parameter, values in
    SI, its description for --json)."""
    name, eq, spec = text.partition("=")
    name, spec = name.strip(), spec.strip()
    if not eq or not name or not spec:
        raise UserError(
            f"--param {text!r}: write NAME=LOW:HIGH, NAME=LOW:HIGH:N or NAME=v1,v2,... "
            "(e.g. L1_mm=60:85:6)"
        )
    base, conv, unit = _split_param_name(name)
    where = f"--param {text}"

    def num(s: str) -> float:
        try:
            v = float(s)
        except ValueError:
            raise UserError(f"{where}: {s.strip()!r} is not a number") from None
        if not math.isfinite(v):
            raise UserError(f"{where}: {s.strip()!r} is not a finite number")
        return v

    if ":" in spec:
        parts = spec.split(":")
        if len(parts) not in (2, 3):
            raise UserError(f"{where}: a range is LOW:HIGH or LOW:HIGH:N")
        lo_u, hi_u = num(parts[0]), num(parts[1])
        if lo_u > hi_u:
            raise UserError(f"{where}: {name} LOW = {lo_u:g} is above HIGH = {hi_u:g}")
        count = None
        if len(parts) == 3:
            c = num(parts[2])
            if c != int(c) or not 1 <= c <= SWEEP_POINTS_MAX:
                raise UserError(f"{where}: N must be a whole number >= 1, got {parts[2]!r}")
            count = int(c)
        vals_u = [lo_u, hi_u]
        if design == "grid":
            count = count if count is not None else n
            if count is None:
                raise UserError(
                    f"{where}: with --design grid a range needs its number of values: "
                    f"{name}=LOW:HIGH:N, or --n N for every range"
                )
            vals_u = np.linspace(lo_u, hi_u, count).tolist() if count > 1 else [lo_u]
        elif count is not None:
            raise UserError(
                f"{where}: with --design {design} a range is LOW:HIGH (--n gives the points)"
            )
    else:
        if design != "grid":
            raise UserError(
                f"{where}: with --design {design} give a range LOW:HIGH, not a list of values"
            )
        vals_u = [num(s) for s in spec.split(",")]
    if conv == "deg":
        vals = [math.radians(v) for v in vals_u]
    else:
        vals = [float(Decimal(repr(float(v))).scaleb(int(conv))) if conv else float(v)
                for v in vals_u]  # fmt: skip
    lo, hi, lo_open, hi_open = _param_range(base)
    si = _KIND_UNIT[_PARAM_KIND[base]]
    for v_u, v in zip(vals_u, vals):
        below = v <= lo if lo_open else v < lo
        above = v >= hi if hi_open else v > hi
        if below or above:
            rng = f"{'(' if lo_open else '['}{lo:g}, {hi:g}{')' if hi_open else ']'}"
            raise UserError(
                f"{where}: {name} = {v_u:g}{' ' + unit if unit else ''} is out of range: "
                f"{base} must lie in {rng}{' ' + si if si else ''}"
            )
    key = f"_{si}" if si else ""
    desc = {f"low{key}": min(vals), f"high{key}": max(vals), "given": text}
    if design == "grid":
        desc["values"] = len(vals)
    return base, vals, desc


def _add_sweep_commands(sub, common) -> None:
    """The subcommands sweep and design (rbtools.design.sweep, rbtools.design.optimise)."""
    from rbtools.design.sweep import DESIGNS, METRICS

    p = sub.add_parser(
        "sweep",
        parents=[common],
        help="every metric over a design of experiments (grid, Latin hypercube, Sobol)",
        description="Evaluate the metrics (min_preload, min_friction, climbable_height, "
        "flat loads, load disparity) of the rover file's rover with the swept parameters "
        "replaced, one row per point (rbtools.sweep), locally in chunks or on a Dask "
        "cluster, and write the table (--out). The table's columns are the library's, in "
        "SI (m, rad, N, N*m, dimensionless).",
        epilog="Parameters: any Rover field (L1 L2 L3 L4 r gamma beta e m_body m_wheel g "
        "spring_k spring_preload), friction, face_friction, step_height, preload (the "
        "spring preload), in SI or with a unit suffix: _mm/_m (lengths), _deg/_rad "
        "(angles), _nmm/_nm (preload), _nmm_per_rad/_nm_per_rad (spring_k). Example: "
        "rbtools sweep --param L1_mm=60:85:6 --param friction=0.4,0.55,0.7 --out t.csv",
    )
    g = p.add_argument_group("design of experiments")
    g.add_argument(
        "--param",
        action="append",
        metavar="NAME=SPEC",
        required=True,
        help="a swept parameter (repeatable): NAME=LOW:HIGH (a range: --n values with "
        "--design grid, a box side otherwise), NAME=LOW:HIGH:N (grid: N values) or "
        "NAME=v1,v2,... (grid: these values)",
    )
    g.add_argument(
        "--design",
        choices=DESIGNS,
        default="grid",
        help="full grid (default), Latin hypercube (lhs) or scrambled Sobol",
    )
    g.add_argument(
        "--n",
        type=_Count(SWEEP_POINTS_MAX, "a number of points"),
        metavar="N",
        default=None,
        help="lhs/sobol: the number of points; grid: the values of each LOW:HIGH range",
    )
    g.add_argument("--seed", type=int, default=0, help="seed of lhs/sobol (default 0)")
    g.add_argument(
        "--metrics",
        nargs="+",
        choices=tuple(METRICS),
        default=None,
        metavar="METRIC",
        help=f"metric families among {', '.join(METRICS)} (default all; climbable_height "
        "and min_friction are the slow ones, ~10^3 points/s per core)",
    )
    g = p.add_argument_group("assumptions (where not swept)")
    _friction_option(g, "friction coefficient (default: the rover file's static)")
    _face_friction_option(g, "friction coefficient on the face (default: the friction)")
    hi = LIMITS["r"][1] * 10
    _unit_options(
        g,
        "step_height",
        [
            ("--step-height-mm", Number(0, hi * 1e3, "mm", -3, lo_open=True, what="a step")),
            ("--step-height-m", Number(0, hi, "m", lo_open=True, what="a step")),
        ],
        "H",
        "step height of min_preload and min_friction in mm (default: each point's wheel radius r)",
    )
    _mass_model_option(g, "wheels (default) or body (whole weight at D)")
    _direction_option(g, "bogie forward (default) or rocker forward")
    g = p.add_argument_group("running and output")
    g.add_argument(
        "--chunk-size",
        type=_Count(SWEEP_POINTS_MAX, "a chunk size"),
        metavar="K",
        default=20_000,
        help="points per chunk (one task; default 20000)",
    )
    g.add_argument(
        "--scheduler",
        metavar="ADDRESS",
        default=None,
        help="run the chunks on an existing Dask cluster (tcp://HOST:8786; rbtools[sweep] "
        "installed on its workers); default: here",
    )
    g.add_argument(
        "--dir",
        type=Path,
        metavar="DIR",
        default=None,
        help="keep every finished chunk in DIR (Parquet); rerunning the same sweep skips "
        "them (an interrupted sweep resumes)",
    )
    g.add_argument(
        "--out",
        type=Path,
        metavar="FILE",
        default=None,
        help="write the table to FILE.csv or FILE.parquet",
    )
    p.set_defaults(func=cmd_sweep)


def _sweep_request(args, rover: rb.Rover, friction: Friction | None) -> dict:
    """The keyword arguments of rbtools.sweep from the command line (checked)."""
    n = args.n
    if args.design != "grid" and n is None:
        raise UserError(f"--n: --design {args.design} needs the number of points --n N")
    params: dict = {}
    desc: dict = {}
    for text in args.param:
        base, vals, d = _parse_param(text, args.design, n)
        same = {"preload": "spring_preload", "spring_preload": "preload"}.get(base)
        for other in (base, same):
            if other in params:
                raise UserError(f"--param {text}: {base} is already swept ({desc[other]['given']})")
        params[base], desc[base] = vals, d
    for base, opt in (
        ("friction", "--friction"),
        ("face_friction", "--face-friction"),
        ("step_height", spelled(args, "step_height", "--step-height-mm")),
    ):
        if base in params and getattr(args, base) is not None:
            raise UserError(f"--param {desc[base]['given']}: {base} is swept; drop {opt}")
    total = 1
    if args.design == "grid":
        for v in params.values():
            total *= len(v)
    else:
        total = n
    if total > SWEEP_POINTS_MAX:
        raise UserError(f"--param: the grid has {total} points, more than {SWEEP_POINTS_MAX}")
    if "friction" in params:  # each point has its own; the library's value is unused
        f = friction.static if friction is not None else float(np.min(params["friction"]))
    else:
        f = _static_friction(args, friction)
    return {
        "parameters": params,
        "design": args.design,
        "n": n,
        "seed": args.seed,
        "friction": f,
        "face_friction": args.face_friction,
        "step_height": args.step_height,
        "mass_model": args.mass_model,
        "direction": args.direction,
        "chunk_size": int(args.chunk_size),
        "_desc": desc,
        "_points": total,
    }


def _metric_summary(df, metrics) -> dict:
    """Per metric column: min, max (units in the keys) and the fraction of points where
    it exists (min_preload, min_friction, flat loads, disparity finite; a climbable
    height > 0)."""
    out: dict = {}
    for col in df.columns:
        if col == "climbable_limited_by":
            out[col] = {str(k): int(v) for k, v in df[col].value_counts().sort_index().items()}
            continue
        if col not in _METRIC_UNITS:
            continue
        unit = _METRIC_UNITS[col]
        key = f"_{unit}" if unit else ""
        y = df[col].to_numpy(dtype=float)
        ok = np.isfinite(y) & (y > 0) if col == "climbable_height" else np.isfinite(y)
        fin = y[np.isfinite(y)]
        out[col] = {
            f"min{key}": float(fin.min()) if fin.size else None,
            f"max{key}": float(fin.max()) if fin.size else None,
            "feasible_fraction": float(ok.mean()) if y.size else 0.0,
        }
    return out


def _write_table(df, path: Path) -> None:
    if path.suffix.lower() == ".csv":
        df.to_csv(path, index=False)
    else:
        df.to_parquet(path, index=False)


def _check_table_path(path: Path | None) -> None:
    if path is None:
        return
    if path.suffix.lower() not in (".csv", ".parquet"):
        raise UserError(f"--out {path}: the table is written as FILE.csv or FILE.parquet")
    _check_output_file("--out", path)
    if path.suffix.lower() == ".parquet":
        _need_pyarrow("--out")


def _need_pyarrow(option: str) -> None:
    try:
        import pyarrow  # noqa: F401
    except ImportError:
        raise UserError(f'{option}: Parquet needs pyarrow (pip install "rbtools[sweep]")') from None


def _run_sweep(args, rover: rb.Rover, req: dict, metrics):
    """rbtools.sweep with the request; a cluster or directory problem is a UserError."""
    import time

    from rbtools.design.sweep import sweep

    kw = {k: v for k, v in req.items() if not k.startswith("_")}
    scheduler = getattr(args, "scheduler", None)
    directory = getattr(args, "dir", None)
    if directory is not None:
        _need_pyarrow("--dir")
        _check_output_dir("--dir", directory)
    t0 = time.perf_counter()
    try:
        df = sweep(rover, metrics=metrics, scheduler=scheduler, directory=directory,
                   progress=not args.quiet, **kw)  # fmt: skip
    except ImportError as exc:
        raise UserError(f"--scheduler: needs dask.distributed (pip install \"rbtools[sweep]\"): "
                        f"{exc}") from None  # fmt: skip
    except (OSError, TimeoutError) as exc:
        opt = "--scheduler" if scheduler is not None else "--dir"
        raise UserError(f"{opt}: {exc}") from None
    except ValueError as exc:
        if directory is not None and "holds another sweep" in str(exc):
            raise UserError(f"--dir {exc}") from None
        raise
    return df, time.perf_counter() - t0


def _sweep_assumptions(req: dict, rover: rb.Rover, metrics) -> Assumptions:
    p = req["parameters"]
    spring = {} if ("preload" in p or "spring_preload" in p) else {
        "spring_preload": rover.spring_preload}  # fmt: skip
    return Assumptions(
        mass_model=req["mass_model"],
        line="contact",
        direction=req["direction"],
        step_height=None if "step_height" in p else req["step_height"],
        friction=None if "friction" in p else req["friction"],
        face_friction=None if "face_friction" in p else (
            req["face_friction"] if req["face_friction"] is not None else (
                None if "friction" in p else req["friction"])),
        weight=None if {"m_body", "m_wheel", "g"} & set(p) else rover.weight,
        drive_rule=asm.DRIVE_RULE if "min_preload" in metrics else None,
        spring_k=None if "spring_k" in p else rover.spring_k,
        spring_one_sided=rover.spring_one_sided,
        **spring,
    )  # fmt: skip


def cmd_sweep(args) -> int:
    from rbtools.design.sweep import METRICS

    rover, friction = load_rover(args)
    req = _sweep_request(args, rover, friction)
    metrics = tuple(dict.fromkeys(args.metrics)) if args.metrics else tuple(METRICS)
    _check_table_path(args.out)
    df, wall = _run_sweep(args, rover, req, metrics)
    info = df.attrs.get("sweep", {})
    if args.out is not None:
        _write_table(df, args.out)
    resumed = int(info.get("chunks_resumed", 0))
    chunk = int(info.get("chunk_size", req["chunk_size"]))
    computed = max(0, len(df) - min(len(df), resumed * chunk))
    a = _sweep_assumptions(req, rover, metrics)
    units = {c: _KIND_UNIT[_PARAM_KIND[c]] for c in req["parameters"]}
    units.update({c: _METRIC_UNITS.get(c, "") for c in df.columns if c not in units})
    data = {
        "points": len(df),
        "chunks": int(info.get("chunks", 0)),
        "chunks_resumed": resumed,
        "points_computed": computed,
        "chunk_size": chunk,
        "design": req["design"],
        "n": req["n"],
        "seed": req["seed"] if req["design"] != "grid" else None,
        "parameters": req["_desc"],
        "metrics_requested": list(metrics),
        "columns": [str(c) for c in df.columns],
        "column_units": units,
        "metrics": _metric_summary(df, metrics),
        "wall_time_s": wall,
        "points_per_s": computed / wall if wall > 0 and computed else None,
        "scheduler": args.scheduler,
        "dir": None if args.dir is None else str(args.dir),
        "out": None if args.out is None else str(args.out),
    }
    counted = f"{len(df)} points ({req['design']}) in {data['chunks']} chunk(s)"
    if args.dir is not None:
        counted += f", {resumed} resumed from {args.dir}"
    rate = f", {data['points_per_s']:.4g} points/s" if data["points_per_s"] else ""
    lines = [
        _rover_header(args, rover),
        f"{a.describe()}; swept: {', '.join(req['parameters'])}",
        counted,
        f"wall time {wall:.2f} s{rate}",
    ]
    rows = []
    for col, s in data["metrics"].items():
        if col == "climbable_limited_by":
            continue
        u = _METRIC_UNITS[col]
        k = f"_{u}" if u else ""
        rows.append([f"{col}{' (' + u + ')' if u else ''}", s[f"min{k}"], s[f"max{k}"],
                     s["feasible_fraction"]])  # fmt: skip
    if rows:
        lines.append(table(["metric", "min", "max", "feasible fraction"], rows, 6))
    if args.out is not None:
        lines.append(f"table written to {args.out} ({len(df)} rows, {len(df.columns)} columns)")
    _emit(args, data, "\n".join(lines), a)
    return 0


class _Whole:
    """An argparse type: a whole number in ``[lo, hi]`` (``power_of_two``: 0 or a power
    of two)."""

    def __init__(self, lo: int, hi: int, what: str, power_of_two: bool = False):
        self.lo, self.hi, self.what, self.power_of_two = lo, hi, what, power_of_two
        self.__name__ = "count"

    def __call__(self, text: str) -> int:
        try:
            v = int(text)
        except ValueError:
            raise argparse.ArgumentTypeError(f"{text!r} is not a whole number") from None
        if not self.lo <= v <= self.hi:
            raise argparse.ArgumentTypeError(
                f"{text} is out of range: {self.what} must lie in [{self.lo}, {self.hi}]"
            )
        if self.power_of_two and v and v & (v - 1):
            raise argparse.ArgumentTypeError(f"{text}: {self.what} must be 0 or a power of two")
        return v


#: ``design``'s envelope limits (options -> optimise_design's constraint names)
_DESIGN_LENGTH_LIMITS = (
    ("min_height", "--min-height", "every phase can start at this step height"),
    ("max_wheelbase", "--max-wheelbase", "upper limit of the wheelbase x_C - x_A"),
    ("min_pivot_height", "--min-pivot-height", "lower limit of the height of pivot D"),
    ("max_pivot_height", "--max-pivot-height", "upper limit of the height of pivot D"),
    ("min_clearance", "--min-clearance", "ground clearance: hinges E and D at least this high"),
)


def _add_design_report_command(sub, common) -> None:
    """The subcommand design (rbtools.report.design_study)."""
    from rbtools.design.optimise import DESIGN_VARIABLES, OBJECTIVES
    from rbtools.report.design_study import MAP_FIELDS

    p = sub.add_parser(
        "design",
        parents=[common],
        help="optimise the rover's geometry and write a short design report",
        description="Optimise the design of the rover file's rover (rbtools.optimise_design: "
        "an IPOPT NLP over the generated functions with exact derivatives) and write a "
        "design report into --out (index.md, index.html, figures as PNG and SVG, CSV "
        "tables, the optimal rover as optimal_rover.toml): the optimum against the start "
        "(variables, objective, active constraints and multipliers, gradient), the "
        "trade-off front of climbable height against load disparity (epsilon "
        "constraints), the Sobol sensitivities over the bounds and a feasibility map over "
        "two lengths.",
    )
    g = p.add_argument_group("problem")
    g.add_argument(
        "--objective",
        choices=OBJECTIVES,
        default="climbable_height",
        help="maximise the climbable step height (default), minimise the least "
        "friction to climb the step or the flat-ground load disparity",
    )
    g.add_argument(
        "--variables",
        nargs="+",
        choices=DESIGN_VARIABLES,
        metavar="NAME",
        default=["L1", "L2", "L3", "L4"],
        help=f"design variables among {', '.join(DESIGN_VARIABLES)} (default L1 L2 L3 L4)",
    )
    g.add_argument(
        "--bounds-fraction",
        type=Number(0, 1, lo_open=True, hi_open=True, what="a fraction"),
        metavar="F",
        default=0.3,
        help="bounds of every variable: the start +- F times it, dimensionless (default 0.3)",
    )
    _friction_option(
        g, "friction coefficient of ground and face (default: the rover file's static)"
    )
    _face_friction_option(g, "friction coefficient on the face (default: --friction)")
    _step_height_option(
        g,
        "step height of the min_friction objective and metrics in mm (default: the wheel radius r)",
    )
    _mass_model_option(g, "wheels (default) or body (whole weight at D)")
    _direction_option(g, "bogie forward (default) or rocker forward")
    g = p.add_argument_group("constraints (none by default)")
    g.add_argument(
        "--max-disparity",
        type=Number(0, DISPARITY_MAX, what="a disparity"),
        metavar="D",
        default=None,
        help="flat-ground load disparity max |R_i - W/3| / (W/3) at most D, dimensionless",
    )
    g.add_argument(
        "--min-flat-load",
        type=Number(0, 1 / 3, what="a fraction of W"),
        metavar="X",
        default=None,
        help="every flat-ground reaction at least X times the weight W, "
        "dimensionless (at most 1/3)",
    )
    lo, hi = LIMITS["L1"][0], LIMITS["L1"][1]
    for dest, opt, what in _DESIGN_LENGTH_LIMITS:
        _unit_options(
            g,
            dest,
            [
                (f"{opt}-mm", Number(lo * 1e3, hi * 1e3, "mm", -3, what="a length")),
                (f"{opt}-m", Number(lo, hi, "m", what="a length")),
            ],
            "L",
            f"{what}, in mm (flat ground)",
        )
    g = p.add_argument_group("report")
    g.add_argument(
        "--out", type=Path, metavar="DIR", required=True, help="folder of the report (created)"
    )
    g.add_argument(
        "--starts",
        type=_Whole(1, 100, "a number of starts"),
        default=4,
        metavar="N",
        help="IPOPT starts: the rover, then Latin-hypercube points (default 4)",
    )
    g.add_argument(
        "--seed",
        type=int,
        default=0,
        help="seed of the starts and the sensitivity design (default 0)",
    )
    g.add_argument(
        "--front-points",
        type=_Whole(0, 50, "a number of levels"),
        default=4,
        metavar="N",
        help="epsilon levels per series of the trade-off front (default 4; 0: no front)",
    )
    g.add_argument(
        "--sensitivity-n",
        type=_Whole(0, 4096, "a number of base points", power_of_two=True),
        default=256,
        metavar="N",
        help="Saltelli base points of the Sobol indices, a power of two (default 256; 0: none)",
    )
    g.add_argument(
        "--map",
        nargs=2,
        choices=MAP_FIELDS,
        metavar=("X", "Y"),
        default=None,
        help="the two lengths of the feasibility map (default: the first two length variables)",
    )
    g.add_argument(
        "--map-n",
        type=_Whole(0, 200, "a number of points"),
        default=25,
        metavar="N",
        help="points per side of the map (default 25; 0: none)",
    )
    p.set_defaults(func=cmd_design)


def _not_finite(data, path: str = "$", found: list | None = None):
    """``data`` with every NaN or infinity replaced by None; the paths appended to
    ``found``."""
    if isinstance(data, dict):
        return {k: _not_finite(v, f"{path}.{k}", found) for k, v in data.items()}
    if isinstance(data, (list, tuple)):
        return [_not_finite(v, f"{path}[{i}]", found) for i, v in enumerate(data)]
    if isinstance(data, (float, np.floating)) and not math.isfinite(float(data)):
        if found is not None:
            found.append(path)
        return None
    return data


def _design_metrics(m: dict) -> dict:
    return {
        "climbable_height_m": m["climbable_height"],
        "climbable_limited_by": m["climbable_limited_by"],
        "min_friction": m["min_friction"],
        "load_disparity": m["load_disparity"],
        "flat_loads_N": list(m["flat_loads"]),
        "wheelbase_m": m["wheelbase"],
        "pivot_height_m": m["pivot_height"],
        "clearance_m": m["clearance"],
    }


def cmd_design(args) -> int:
    from rbtools.report.design_study import OBJECTIVE_UNITS, VARIABLE_UNITS, write_design_report

    rover, friction = load_rover(args)
    f = _static_friction(args, friction)
    H = _step_height_kwarg(args, rover)
    cons = {}
    if args.max_disparity is not None:
        cons["max_disparity"] = args.max_disparity
    if args.min_flat_load is not None:
        cons["min_flat_load"] = args.min_flat_load
    for dest, _, _ in _DESIGN_LENGTH_LIMITS:
        if getattr(args, dest) is not None:
            cons[dest] = getattr(args, dest)
    variables = tuple(dict.fromkeys(args.variables))
    map_fields = tuple(args.map) if args.map else None
    if map_fields and map_fields[0] == map_fields[1]:
        raise UserError(f"--map: give two different lengths, got {' '.join(map_fields)}")
    _check_output_dir("--out", args.out)
    quiet = getattr(args, "quiet", False)

    def say(text: str) -> None:
        if not quiet:
            print(f"design: {text} ...", file=sys.stderr, flush=True)

    rep = write_design_report(
        rover,
        args.out,
        objective=args.objective,
        variables=variables,
        bounds_fraction=args.bounds_fraction,
        friction=f,
        face_friction=args.face_friction,
        step_height=H,
        constraints=cons,
        direction=args.direction,
        mass_model=args.mass_model,
        starts=args.starts,
        seed=args.seed,
        front_points=args.front_points,
        sensitivity_n=args.sensitivity_n,
        map_fields=map_fields,
        map_n=args.map_n,
        source=str(_rover_path(args)),
        progress=say,
    )
    opt = rep.optimum
    vu = OBJECTIVE_UNITS[args.objective]
    vkey = f"_{vu}" if vu else ""
    start_value = {
        "climbable_height": rep.start["climbable_height"],
        "min_friction": rep.start["min_friction"],
        "load_disparity": rep.start["load_disparity"],
    }[args.objective]
    lengths = {dest for dest, _, _ in _DESIGN_LENGTH_LIMITS}
    var_rows = {}
    for v, grad, chk in zip(opt.variables, opt.gradient, rep.gradient_check):
        u = VARIABLE_UNITS[v]
        lo, hi = opt.bounds[v]
        var_rows[v] = {
            f"start_{u}": getattr(rover, v),
            f"optimum_{u}": getattr(opt.rover, v),
            f"lower_{u}": lo,
            f"upper_{u}": hi,
            f"gradient{vkey or '_1'}_per_{u}": grad,
            f"forward_difference{vkey or '_1'}_per_{u}": chk["forward"],
            f"backward_difference{vkey or '_1'}_per_{u}": chk["backward"],
            "smooth": chk["smooth"],
        }
    data = {
        "objective": args.objective,
        f"start_value{vkey}": start_value,
        f"optimum_value{vkey}": opt.value,
        "variables": var_rows,
        "active_constraints": [
            {"constraint": a, "multiplier": opt.multipliers[a]} for a in opt.active_constraints
        ],
        "constraints": {(f"{k}_m" if k in lengths else k): v for k, v in cons.items()},
        "evaluations": opt.evaluations,
        "solves": len(opt.history),
        "verified": bool(opt.verification.get("agrees")),
        "start": _design_metrics(rep.start),
        "optimum": _design_metrics(rep.best),
        "front": [
            {
                "series": p["series"],
                # the single-objective optimum that ends each series has no level
                ("level_m" if "height >=" in p["series"] else "level"): (
                    p["level"] if math.isfinite(p["level"]) else None
                ),
                "climbable_height_m": p["climbable_height"],
                "load_disparity": p["load_disparity"],
                "pareto": p["pareto"],
            }
            for p in rep.front
        ],
        "sensitivity": []
        if rep.sensitivity is None
        else [
            {
                "metric": m,
                "variable": v,
                **{k: float(r[k]) for k in ("S1", "S1_conf", "ST", "ST_conf")},
            }
            for (m, v), r in rep.sensitivity.iterrows()
        ],
        "map": None
        if rep.feasibility is None
        else {
            "fields": list(rep.map_fields),
            "points": len(rep.feasibility),
            "feasible_fraction": float(rep.feasibility["feasible"].mean()),
        },
        "robustness": [
            {"variable": r["variable"], "change": r["change"], f"value{vkey}": r["value"]}
            for r in rep.robustness
        ],
        "rover_file_round_trip": rep.rover_file_round_trip,
        "notes": list(rep.notes),
        "out": str(args.out),
        "files": rep.files,
        "bounds_fraction": args.bounds_fraction,
    }
    undefined: list[str] = []
    data = _not_finite(data, "$", undefined)
    if undefined:
        data["undefined"] = {
            p: "does not exist for this design (e.g. no climbable step, no feasible stance)"
            for p in undefined
        }
    a = opt.assumptions
    fmt = (lambda v: f"{v * 1000:.3f} mm") if vu == "m" else (lambda v: f"{v:.6g}")
    lines = [
        _rover_header(args, rover),
        a.describe(),
        f"{args.objective}: start {fmt(start_value)}, optimum {fmt(opt.value)} "
        f"({opt.evaluations} model evaluations, {len(opt.history)} solves; "
        f"{'verified' if data['verified'] else 'NOT verified'} by rbtools' own functions)",
        table(
            ["variable", "start", "optimum", "d objective / d variable"],
            [
                [v, getattr(rover, v), getattr(opt.rover, v), g]
                for v, g in zip(opt.variables, opt.gradient)
            ],
            6,
        ),
        f"active constraints: {len(opt.active_constraints)}"
        + (f" (e.g. {opt.active_constraints[0]})" if opt.active_constraints else ""),
        f"report written to {args.out / 'index.md'} and index.html; optimal rover "
        f"{args.out / 'optimal_rover.toml'}",
    ]
    _emit(args, data, "\n".join(lines), a)
    return 0


# -- entry point --------------------------------------------------------------------------
def _given(parser: argparse.ArgumentParser, argv: list[str]) -> str:
    """`` (given --h-mm 0 0 300, ...)``: the options with values the user wrote, for a
    refusal of the library, which names its own parameters (``h_C``, ``max_disparity``)
    but not the options."""
    sub = next(a for a in parser._actions if a.dest == "command")
    sp = sub.choices.get(argv[0]) if argv else None
    if sp is None:
        return ""
    shown, i = [], 1
    while i < len(argv):
        opt, _, inline = argv[i].partition("=")
        action = sp._option_string_actions.get(opt)
        i += 1
        if action is None or action.nargs == 0 or opt in ("--help",):
            continue
        if isinstance(action.nargs, int):
            n = action.nargs
        elif action.nargs in ("+", "*"):  # the values up to the next option
            n = 0
            while i + n < len(argv) and not argv[i + n].startswith("--"):
                n += 1
        else:
            n = 1
        vals = [inline] if inline else argv[i : i + n]
        i += 0 if inline else n
        shown.append(" ".join([opt, *vals]))
    return f" (given {', '.join(shown)})" if shown else ""


def main(argv: Sequence[str] | None = None) -> int:
    """Run the command line; returns the exit status (0 ok, 1 stale/failed check,
    2 bad input)."""
    parser = build_parser()
    argv = list(sys.argv[1:] if argv is None else argv)
    args = parser.parse_args(argv)
    prog = f"rbtools {args.command}"
    try:
        return int(args.func(args) or 0)
    # user errors, and a broken or edited generated/: one line, no traceback
    except (ValueError, FileNotFoundError, GeneratedArtifactError) as exc:
        msg = " ".join(str(exc).split())
        if isinstance(exc, ValueError) and not isinstance(exc, (UserError, RoverFileError)):
            msg += _given(parser, argv)  # the library's answer to the options given
        print(f"{prog}: error: {msg}", file=sys.stderr)
        return EXIT_USER_ERROR
    except KeyboardInterrupt:
        print(f"{prog}: interrupted", file=sys.stderr)
        return 130
    except BrokenPipeError:  # output piped into `head` and closed
        sys.stderr.close()
        return 0


"""The options several commands share, and the argparse types of their values.

:class:`Number` (a finite number within a range, in the option's unit, returned in SI),
:func:`finite`, :class:`Whole`; the limits of the command line (docs/reliability.md);
the factories of the common options (``--rover``/``--json``/``--quiet``, the spring, the
ground, ``--friction``, ``--step-height-mm``, ``--direction``, the whole rover's ...),
each worded by the command where its help differs; :class:`UserError`, bad input found
after parsing.
"""

from __future__ import annotations

import argparse
import math
from collections.abc import Sequence
from decimal import Decimal
from pathlib import Path

from rbtools import assumptions as asm
from rbtools.rover import LIMITS
from rbtools.step.phase import Direction
from rbtools.traction import FRICTION_MAX

DIRECTIONS = tuple(d.value for d in Direction)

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
#: the most points of one ``sweep`` (the table is held in memory: ~15 columns of 8 bytes)
SWEEP_POINTS_MAX = 10_000_000


class UserError(ValueError):
    """Bad input from the command line (reported in one line, exit status 2)."""


# -- argument types -----------------------------------------------------------------------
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


def finite(text: str) -> float:
    """Any finite number (sweep entries, checked by the command)."""
    return _parse_float(text)


class Whole:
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


class Store(argparse.Action):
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


def sweep_range(option: str, values, lo: float, hi: float, unit: str, open_ends: bool = False):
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


# -- option factories ---------------------------------------------------------------------
def unit_options(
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
            action=Store,
            help=help if i == 0 else f"the same in {typ.unit} (instead of {first})",
        )


def common_options() -> argparse.ArgumentParser:
    """The parent parser of every command: --rover, --json and --quiet."""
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


def moment_types(what: str = "a preload") -> tuple[Number, Number]:
    """A spring moment in N*mm and in N*m, within rbtools.rover.LIMITS."""
    return (
        Number(-_MOMENT_MAX * 1e3, _MOMENT_MAX * 1e3, "N*mm", -3, what=what),
        Number(-_MOMENT_MAX, _MOMENT_MAX, "N*m", what=what),
    )


def spring_options(p: argparse.ArgumentParser) -> None:
    g = p.add_argument_group("spring (overrides the rover file)")
    tmm, tm = moment_types()
    unit_options(
        g,
        "preload",
        [("--preload-nmm", tmm), ("--preload-nm", tm)],
        "MK0",
        "spring preload M_k0 at psi0 in N*mm (Eq. 14)",
    )
    k_option(g)


def mm_or_m(name: str, lo: float, hi: float, what: str, lo_open: bool = False):
    """The spellings ``NAME-mm`` and ``NAME-m`` of a length within ``[lo, hi]`` m (``lo``
    excluded with ``lo_open``), for :func:`unit_options`."""
    return [
        (f"{name}-mm", Number(lo * 1e3, hi * 1e3, "mm", -3, lo_open=lo_open, what=what)),
        (f"{name}-m", Number(lo, hi, "m", lo_open=lo_open, what=what)),
    ]


def pose_options(p: argparse.ArgumentParser, full: bool = False) -> None:
    """The ground options; with ``full`` --h-mm also takes the whole rover's six heights
    (``loads --full``)."""
    g = p.add_argument_group("ground under the wheels")
    unit_options(
        g,
        "h",
        mm_or_m("--h", -HEIGHT_MAX_M, HEIGHT_MAX_M, "a height"),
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
        action=Store,
        help="with --profile: the abscissa of wheel A's centre in mm (default 0)",
    )


# options several commands share (each command words its own help where it differs)
FRICTION = Number(0, FRICTION_MAX, lo_open=True, what="a friction coefficient")


def friction_option(
    g, help: str = "wheel-ground friction coefficient (default: the rover file's static)"
) -> None:
    g.add_argument("--friction", type=FRICTION, metavar="F", default=None, help=help)


def face_friction_option(g, help: str) -> None:
    g.add_argument("--face-friction", type=FRICTION, metavar="F", default=None, help=help)


def k_option(g) -> None:
    unit_options(
        g,
        "k",
        [
            ("--k-nmm-per-rad", Number(0, _STIFFNESS_MAX * 1e3, "N*mm/rad", -3, what="k")),
            ("--k-nm-per-rad", Number(0, _STIFFNESS_MAX, "N*m/rad", what="k")),
        ],
        "K",
        "spring stiffness k in N*mm/rad",
    )


def mass_model_option(g, help: str) -> None:
    g.add_argument("--mass-model", choices=asm.MASS_MODELS, default=asm.MASS_MODEL, help=help)


DRIVES_HELP = (
    "which signs the free drives may take: propel (default: every wheel pushes in the "
    "direction of travel, none brakes) or brake (a wheel may also brake)"
)


def drives_option(g, help: str = DRIVES_HELP) -> None:
    g.add_argument("--drives", choices=asm.DRIVE_MODES, default=asm.DRIVES, help=help)


def step_height_types():
    """``--step-height-mm``/``--step-height-m``: > 0 and at most ten wheel radii of
    rbtools.rover.LIMITS (the geometric limit h_max of the rover is checked later)."""
    return mm_or_m("--step-height", 0, LIMITS["r"][1] * 10, "a step", lo_open=True)


def step_height_option(g, help: str = "step height in mm (default: the wheel radius r)") -> None:
    unit_options(g, "step_height", step_height_types(), "H", help + "; at most h_max of Eq. 20")


def _direction(text: str) -> str:
    """``--direction``: also accepts the short spellings ``bogie`` and ``rocker``."""
    return {"bogie": "bogie_forward", "rocker": "rocker_forward"}.get(text, text)


def direction_option(g, help: str) -> None:
    g.add_argument(
        "--direction", type=_direction, choices=DIRECTIONS, default=asm.DIRECTION, help=help
    )


def sweep_option(g, name: str, help: str) -> None:
    g.add_argument(
        name,
        type=finite,
        nargs=3,
        metavar=("FROM", "TO", "N"),
        default=None,
        help=f"{help}; N a whole number in [2, {SWEEP_MAX}]",
    )


def full_options(
    p: argparse.ArgumentParser, ground: bool = True, spring: bool = True, flag: str | None = None
):
    """The whole rover's options: --track-mm (a plain rover file made whole), with
    ``spring`` the spring overrides, with ``ground`` the six contact heights, and with
    ``flag`` (its help) a --full switch (``loads``, ``min-preload``); returns the group."""
    g = p.add_argument_group("whole rover (rbtools.full.model)")
    if flag is not None:
        g.add_argument("--full", action="store_true", help=flag)
    unit_options(
        g,
        "track",
        mm_or_m("--track", 0, LIMITS["L1"][1], "a track", lo_open=True),
        "T",
        "track (left to right wheel centres) in mm: required when --rover names a file "
        "without a [full] table (a plain rover file, one side: the body is then twice "
        "the side's m_body at (e, 0, 0), as FullRover.paper); with a whole-rover file it "
        "replaces the file's track",
    )
    if ground:
        from rbtools.full.model import FULL_WHEELS

        unit_options(
            g,
            "h6",
            mm_or_m("--h", -HEIGHT_MAX_M, HEIGHT_MAX_M, "a height"),
            tuple(FULL_WHEELS),
            "heights of the six contact points in mm, in the order A_L B_L C_L A_R B_R C_R "
            "(default 0 0 0 0 0 0: flat ground)",
            nargs=6,
        )
    if spring:
        spring_options(p)
    return g

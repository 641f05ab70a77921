"""The whole six-wheel rover (rbtools.full.model): ``stability`` and ``turn``, and the
``--full`` forms of ``loads`` and ``min-preload``."""

from __future__ import annotations

import dataclasses
import math
from pathlib import Path

import rbtools as rb
from rbtools.assumptions import Assumptions
from rbtools.cli.inputs import static_friction, step_height_kwarg
from rbtools.cli.options import (
    FRICTION,
    HEIGHT_MAX_M,
    UserError,
    friction_option,
    full_options,
    mm_or_m,
    moment_types,
    spelled,
    sweep_range,
    unit_options,
)
from rbtools.cli.output import emit, progress, table, tidy
from rbtools.files.full_rover import has_full_table, read_full_rover_file
from rbtools.files.rover import PAPER_ROVER_FILE, Friction, load_rover_file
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
from rbtools.traction import FRICTION_MAX

#: the directions of ``stability``'s tip-over slopes (where the ground falls)
TIP_DIRECTIONS = ("left", "right", "forward", "backward")
#: the whole-rover commands' default rover file
PAPER_FULL_ROVER_FILE = PAPER_ROVER_FILE.with_name("paper_full.toml")
#: ``turn``: the upper end of the preloads scanned by default (N*m), preload_schedule's
TURN_PRELOAD_MAX_NM = 0.1

_DEFAULT = "default: rovers/paper_full.toml, two halves of the paper's rover"


# -- the parsers --------------------------------------------------------------------------
def _add_stability(sub, name: str, **kw):
    p = sub.add_parser(
        name,
        description="The whole six-wheel rover (rbtools.full.model; --rover a whole-rover file, "
        f"{_DEFAULT}; a plain rover file needs --track-mm) on contacts of the given heights: "
        "its support polygon, the force-angle stability margin about each tip-over axis "
        "(Papadopoulos and Rey), the wheel loads, and the uniform slopes at which the "
        "first wheel loses its load (rbtools.full.model.tip_over, the suspension in its flat "
        "pose) for the ground falling toward each --direction.",
        **kw,
    )
    full_options(p)
    g = p.add_argument_group("tip-over")
    g.add_argument(
        "--direction",
        dest="tip_direction",  # not the direction of travel of the other commands
        choices=TIP_DIRECTIONS,
        default=None,
        help="the direction in which the slope falls for the tip-over slope (default: all four)",
    )
    p.set_defaults(func=cmd_stability)
    return p


def _add_turn(sub, name: str, **kw):
    p = sub.add_parser(
        name,
        description="The yaw moment the ground's lateral friction opposes to a skid-steer "
        "turn, in place or on a radius (--radius-mm), against what the drives can give with "
        "their longitudinal forces in balance, the drives, wheel speeds and power per unit "
        "yaw rate (rbtools.full.model.turning), and the "
        "spring preload that eases the turn against the one a climb needs "
        f"(rbtools.full.model.preload_schedule). --rover a whole-rover file ({_DEFAULT}); a "
        "plain rover file needs --track-mm.",
        **kw,
    )
    full_options(p)
    g = p.add_argument_group("friction")
    g.add_argument(
        "--mu-lat",
        type=FRICTION,
        metavar="MU",
        default=None,
        help="lateral (sliding) friction coefficient of the wheels (default: --friction)",
    )
    friction_option(
        g, "longitudinal friction coefficient of the drives (default: the rover file's static)"
    )
    tmm, tm = moment_types("a preload bound")
    unit_options(
        g,
        "preload_max",
        [("--preload-max-nmm", tmm), ("--preload-max-nm", tm)],
        "HI",
        f"upper end in N*mm of the preloads scanned for the turn (from 0; default "
        f"{TURN_PRELOAD_MAX_NM * 1000:g})",
    )
    unit_options(
        g,
        "radius",
        mm_or_m("--radius", -HEIGHT_MAX_M, HEIGHT_MAX_M, "a radius"),
        "R",
        "turn radius in mm: the turning centre's lateral distance from the pivot midpoint, "
        "> 0 turning left, < 0 right (default 0: in place)",
    )
    p.set_defaults(func=cmd_turn)
    return p


_ADD = {"stability": _add_stability, "turn": _add_turn}


def add_parser(subparsers, name: str, **kw):
    """Add the subcommand ``name`` of this module (``kw``: its parents and help)."""
    return _ADD[name](subparsers, name, **kw)


# -- the whole rover of the command line --------------------------------------------------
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


def _not_with_full(args, options: dict) -> None:
    """Refuse the one-side options ``{dest: (option, default)}`` that --full does not
    take."""
    for dest, (opt, default) in options.items():
        if getattr(args, dest, default) != default:
            raise UserError(f"{spelled(args, dest, opt)} does not apply with --full")


# -- stability and turn -------------------------------------------------------------------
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
    emit(args, data, "\n".join(lines), R.assumptions)
    return 0


def _turn_schedule(full: FullRover, mu: float, f: float, hi: float) -> tuple[dict | None, str]:
    """``turn``'s preload schedule over [0, hi] N*m: its --json entry (None when there
    is none) and its line."""
    try:
        sch = preload_schedule(full, mu, f, preload_bounds=(0.0, hi))
    except ValueError as exc:
        return None, f"preload schedule: {' '.join(str(exc).split())}"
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
        else f"a climb needs {sch.climb * 1000:.4f} N*mm (resisting {sch.resisting_climb:.4f} N*m)"
    )
    return sched, (
        f"preload schedule (0 .. {hi * 1000:g} N*mm, every wheel >= {sch.min_load:.4g} N): "
        f"the turn is easiest at {sch.turn * 1000:.4f} N*mm (resisting "
        f"{sch.resisting_turn:.4f} N*m); {climb}"
    )


def cmd_turn(args) -> int:
    full, friction = load_full_rover(args)
    f = static_friction(args, friction)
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
    sched, sched_text = _turn_schedule(full, mu, f, hi)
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
            f"{w} {tidy(v):.4f}" + (" (brakes)" if b else "")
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
    emit(args, data, "\n".join(lines), a)
    return 0


# -- loads --full -------------------------------------------------------------------------
#: the statics of ``loads --full``, stated with its answer
_LOADS_STATICS = (
    "contact forces parallel to gravity at the contact points; body pitch = mean of "
    "the rockers' (ratio-1 differential), roll from the pivots; side planes "
    "perpendicular to the ground plane"
)


def loads_full(args) -> int:
    """``loads --full``: the six normal loads of the whole rover on the heights --h-mm."""
    _not_with_full(
        args,
        {
            "alpha": ("--alpha-deg", None),
            "slope": ("--slope-deg", None),
            "profile": ("--profile", None),
            "x": ("--x-mm", None),
            "traverse": ("--traverse", None),
            "sweep_slope_deg": ("--sweep-slope-deg", None),
            "mass_model": ("--mass-model", "wheels"),
            "line": ("--line", "contact"),
        },
    )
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
    rows = [
        (w, R.normal[i], R.normal[i] / R.weight, "LIFTS OFF" if R.lifted_off[i] else "-")
        for i, w in enumerate(FULL_WHEELS)
    ]
    text = "\n".join(
        [
            _full_header(args, full),
            R.assumptions.describe(),
            f"statics: {_LOADS_STATICS}",
            f"body pitch {math.degrees(pose.body_pitch):.4f} deg, roll "
            f"{math.degrees(pose.body_roll):.4f} deg; differential torque "
            f"{tidy(R.differential_torque) * 1000:.4g} N*mm; spring moments "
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
        "statics": _LOADS_STATICS,
    }
    emit(args, data, text, R.assumptions)
    return 0


# -- min-preload --full -------------------------------------------------------------------
def _preload_row(sol) -> dict:
    """The --json entry of one whole-rover minimum preload."""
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


def _min_preload_full_sweep(args, full: FullRover, kw: dict, header: str, statics: str) -> int:
    """``min-preload --full --sweep-friction FROM TO N``: one row per friction."""
    lo, hi, n = sweep_range("--sweep-friction", args.sweep_friction, 0, FRICTION_MAX, "")
    rows, pts, a = [], [], None
    with progress(args, n, "friction sweep") as prog:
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
                pts.append({"friction": fi, **_preload_row(sol)})
            except ValueError as exc:
                rows.append((fi, None, None, " ".join(str(exc).split())[:70]))
                pts.append({"friction": fi, "preload_Nmm": None, "error": str(exc)})
            prog.update()
    if a is None:
        a = Assumptions(
            mass_model="wheels",
            line="contact",
            direction=args.direction,
            drive_rule=args.drive_rule,
            weight=full.weight,
        )
    text = "\n".join(
        [
            header,
            a.describe() + "; friction per row",
            f"statics: {statics}",
            table(("friction", "M_k0 (N*mm)", "half rover (N*mm)", "no solution"), rows, 3),
        ]
    )
    emit(args, {"side": args.side, "statics": statics, "sweep": pts}, text, a)
    return 0


def min_preload_full(args) -> int:
    """``min-preload --full``: one side's first wheel against the step, the whole rover
    (rbtools.full_min_preload), beside the half rover's answer."""
    _not_with_full(
        args,
        {
            "mass_model": ("--mass-model", "wheels"),
            "weight_n": ("--weight-n", None),
            "signed": ("--signed", False),
            "all_rules": ("--all-rules", False),
        },
    )
    full, friction = load_full_rover(args)
    step = step_height_kwarg(args, full.side)
    kw = {
        "side": args.side,
        "step_height": step,
        "other_heights": args.other_h,
        "face_friction": args.face_friction,
        "drive_rule": args.drive_rule,
        "direction": args.direction,
    }
    header = _full_header(args, full) + " (its own preload is ignored)"
    statics = "; ".join(FULL_STEP_STATICS)
    if args.sweep_friction is not None:
        return _min_preload_full_sweep(args, full, kw, header, statics)
    f = static_friction(args, friction)
    sol = rb.full_min_preload(full, friction=f, **kw)
    d = _preload_row(sol)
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
            f"{tidy(sol.differential_torque) * 1000:.4g} N*mm; body pitch "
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
            ),
        ]
    )
    data = {"friction": f, "side": args.side, "statics": statics, **d}
    emit(args, data, text, sol.assumptions)
    return 0

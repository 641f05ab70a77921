"""Climbing a step with the half rover: ``climb`` (the grip margins of each phase with
given drives, Eqs. 10-21), ``climbable-height`` and ``min-friction``
(rbtools.step.limits)."""

from __future__ import annotations

from collections.abc import Sequence

import rbtools as rb
from rbtools.assumptions import Assumptions
from rbtools.cli.inputs import (
    load_rover,
    rover_header,
    spring_fields,
    static_friction,
    step_height,
    torque_check,
    torque_text,
)
from rbtools.cli.options import (
    Number,
    direction_option,
    drives_option,
    face_friction_option,
    friction_option,
    mass_model_option,
    spring_options,
    step_height_option,
)
from rbtools.cli.output import emit, table
from rbtools.step.phase import Direction
from rbtools.traction import DRIVE_MAX

#: ``climb``'s drive forces (N) of every phase without --drive-n or --drive-X-n
CLIMB_DRIVE_N = (0.5, 0.5, 0.5)


# -- the parsers --------------------------------------------------------------------------
def _add_climb(sub, name: str, **kw):
    p = sub.add_parser(
        name,
        description="For each phase of climbing a step (the first wheel pressed against "
        "the face, then the second with the first on top, then the third), the forces "
        "and grip margins with the given drive forces; feasible when every margin >= 0.",
        **kw,
    )
    spring_options(p)
    g = p.add_argument_group("step and drive")
    step_height_option(g, "step height in mm (default: the wheel radius r, the paper's case)")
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
    friction_option(g, "friction coefficient of ground and face (default: the rover file's static)")
    direction_option(
        g, "bogie forward (A climbs first, the paper's case; default) or rocker forward"
    )
    mass_model_option(g, "wheels (default) or body (whole weight at D, Section 4)")
    g.add_argument(
        "--phase",
        choices=("A", "B", "C"),
        action="append",
        default=None,
        help="only the phase with this wheel pressed against the face (repeatable)",
    )
    p.set_defaults(func=cmd_climb)
    return p


def _add_climbable_height(sub, name: str, **kw):
    p = sub.add_parser(
        name,
        description="The highest step such that every step up to it can be started: each "
        "phase (a wheel pressed against the face) has drives that keep every wheel loaded "
        "and within its grip on ground and face (rbtools.climbable_height), with the rover "
        "file's spring; also what limits it and Eq. 20's geometric h_max.",
        **kw,
    )
    g = p.add_argument_group("assumptions")
    friction_option(g)
    face_friction_option(
        g, "friction coefficient between the pressed wheel and the face (default: --friction)"
    )
    direction_option(g, "bogie forward (wheel A first, default) or rocker forward (C first)")
    mass_model_option(g, "wheels (default) or body (whole weight at D)")
    drives_option(g)
    p.set_defaults(func=cmd_climbable_height)
    return p


def _add_min_friction(sub, name: str, **kw):
    p = sub.add_parser(
        name,
        description="For each phase of climbing a step (a wheel pressed against the face, "
        "the wheels ahead on top), the least friction coefficient (ground and face alike) "
        "with which some drives keep every wheel loaded and within its grip "
        "(rbtools.min_friction), with the rover file's spring; the phase needing the most "
        "binds.",
        **kw,
    )
    g = p.add_argument_group("assumptions")
    step_height_option(g)
    direction_option(g, "bogie forward (wheel A first, default) or rocker forward (C first)")
    mass_model_option(g, "wheels (default) or body (whole weight at D)")
    drives_option(g)
    p.set_defaults(func=cmd_min_friction)
    return p


_ADD = {
    "climb": _add_climb,
    "climbable-height": _add_climbable_height,
    "min-friction": _add_min_friction,
}


def add_parser(subparsers, name: str, **kw):
    """Add the subcommand ``name`` of this module (``kw``: its parents and help)."""
    return _ADD[name](subparsers, name, **kw)


# -- climb --------------------------------------------------------------------------------
def _drive_text(drives: dict, phases: Sequence[str]) -> str:
    """``drive F = (...) N``, or one triple per phase when the phases differ."""

    def triple(w):
        return f"({', '.join(f'{v:g}' for v in drives[w])})"

    if len({drives[w] for w in phases}) <= 1 and phases:
        return f"drive F = {triple(phases[0])} N"
    return "drive F (N): " + "; ".join(f"{w} pressed {triple(w)}" for w in phases)


def _climb_phase(args, rover: rb.Rover, w: str, drive, f: float, H: float):
    """(the --json entry, the table row, the assumptions or None) of the phase with
    ``w`` pressed against the face."""
    try:
        c = rb.against_step(
            rover, w, drive, f, args.mass_model, step_height=H, direction=args.direction
        )
    except ValueError as exc:  # inputs are checked above: the phase's pose fails
        out = {"pressed": w, "reachable": False, "drive_N": list(drive), "reason": str(exc)}
        return out, (w, "-", "-", "-", "-", "-", "-", "unreachable"), None
    out = {
        "pressed": w,
        "reachable": True,
        "drive_N": list(drive),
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
    row = (
        w,
        c.vertical[0],
        c.vertical[1],
        c.vertical[2],
        c.push,
        torque_text(c.wheel_torque),
        f"{c.min_margin:+.4f} ({c.binding})",
        "feasible" if c.feasible else "NOT feasible",
    )
    return out, row, c.assumptions


_CLIMB_HEADERS = (
    "pressed",
    "V_A (N)",
    "V_B (N)",
    "V_C (N)",
    "push (N)",
    "torque T_A, T_B, T_C (N*m)",
    "min margin (N)",
    "result",
)


def cmd_climb(args) -> int:
    rover, friction = load_rover(args)
    f = static_friction(args, friction)
    H = step_height(args, rover)
    phases = [
        w for w in Direction.of(args.direction).order if args.phase is None or w in args.phase
    ]
    default_drive = tuple(args.drive_n) if args.drive_n is not None else CLIMB_DRIVE_N
    drives = {w: tuple(getattr(args, f"drive_{w.lower()}_n") or default_drive) for w in "ABC"}
    out, rows, assumed = [], [], []
    for w in phases:
        o, row, a = _climb_phase(args, rover, w, drives[w], f, H)
        out.append(o)
        rows.append(row)
        if a is not None:
            assumed.append(a)
    torque_line, torque_data, over = torque_check(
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
            **spring_fields(rover),
        )
    )
    lines = [
        rover_header(args, rover),
        a.describe(),
        _drive_text(drives, phases),
        table(_CLIMB_HEADERS, rows),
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
    emit(args, data, "\n".join(lines), a)
    return 0


# -- the limits ---------------------------------------------------------------------------
def cmd_climbable_height(args) -> int:
    rover, friction = load_rover(args)
    f = static_friction(args, friction)
    c = rb.climbable_height(
        rover,
        f,
        face_friction=args.face_friction,
        direction=args.direction,
        mass_model=args.mass_model,
        drives=args.drives,
    )
    intervals = ", ".join(f"{lo * 1000:.3f}-{hi * 1000:.3f}" for lo, hi in c.intervals)
    lines = [
        rover_header(args, rover),
        c.assumptions.describe(),
        f"climbable step height {c.height * 1000:.3f} mm (every step up to it can be started)",
        f"limited by: {c.limited_by}",
        f"heights that can be started (mm): {intervals or 'none'}",
        f"geometric limit h_max (Eq. 20) {c.geometric_limit * 1000:.3f} mm",
    ]
    data = {
        "height_mm": c.height * 1000,
        "limited_by": c.limited_by,
        "intervals_mm": [[lo * 1000, hi * 1000] for lo, hi in c.intervals],
        "h_max_mm": c.geometric_limit * 1000,
        "friction": f,
        "face_friction": c.assumptions.face_friction,
        "direction": args.direction,
        "mass_model": args.mass_model,
        "drives": args.drives,
    }
    emit(args, data, "\n".join(lines), c.assumptions)
    return 0


def cmd_min_friction(args) -> int:
    rover, _ = load_rover(args)
    H = step_height(args, rover)
    m = rb.min_friction(
        rover, H, direction=args.direction, mass_model=args.mass_model, drives=args.drives
    )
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
        rover_header(args, rover),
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
        "drives": args.drives,
    }
    emit(args, data, "\n".join(lines), m.assumptions)
    return 0

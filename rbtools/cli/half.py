"""The half rover standing on given ground: ``pose`` (Eqs. 2-7) and ``loads`` (Tables
II-III, Fig. 10; over a slope sweep or a profile traverse; ``loads --full`` is the whole
rover's, :mod:`rbtools.cli.full`)."""

from __future__ import annotations

import math
from decimal import Decimal

import rbtools as rb
from rbtools import assumptions as asm
from rbtools.assumptions import Assumptions
from rbtools.cli.inputs import (
    ground_pose,
    load_rover,
    no_ground_besides_profile,
    read_profile,
    rover_header,
    spring_fields,
)
from rbtools.cli.options import (
    HEIGHT_MAX_M,
    UserError,
    full_options,
    mass_model_option,
    pose_options,
    spelled,
    spring_options,
    sweep_option,
    sweep_range,
)
from rbtools.cli.output import emit, progress, table
from rbtools.pose import Pose
from rbtools.statics import reactions_on_slope, slope_limits


# -- the parsers --------------------------------------------------------------------------
def _add_pose(sub, name: str, **kw):
    p = sub.add_parser(
        name,
        description="Solve the loop closure for the contact heights and ground angles and "
        "print theta1..theta4 and psi (deg) and the points A..E (mm).",
        **kw,
    )
    pose_options(p)
    p.set_defaults(func=cmd_pose)
    return p


def _add_loads(sub, name: str, **kw):
    p = sub.add_parser(
        name,
        description="Vertical, normal and tangential ground reactions of wheels A, B, C "
        "(N) standing still, for one pose or over a sweep of uniform slopes; with --full "
        "the six normal loads of the whole rover (rbtools.full_static_reactions).",
        **kw,
    )
    pose_options(p, full=True)
    spring_options(p)
    full_options(
        p,
        ground=False,
        spring=False,
        flag="the whole rover (a whole-rover file, default rovers/paper_full.toml): the six "
        "normal loads on the heights --h-mm A_L B_L C_L A_R B_R C_R (default flat)",
    )
    g = p.add_argument_group("model")
    mass_model_option(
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
    sweep_option(
        g,
        "--sweep-slope-deg",
        "sweep uniform slopes from FROM to TO deg in N points (normal reactions, "
        "lift-off reported), and print the slope range with both bogie wheels loaded",
    )
    sweep_option(
        g,
        "--traverse",
        "with --profile: wheel A's centre from FROM to TO mm in N positions, the loads "
        "and lift-off at each (one row a position)",
    )
    p.set_defaults(func=cmd_loads)
    return p


_ADD = {"pose": _add_pose, "loads": _add_loads}


def add_parser(subparsers, name: str, **kw):
    """Add the subcommand ``name`` of this module (``kw``: its parents and help)."""
    return _ADD[name](subparsers, name, **kw)


# -- the commands -------------------------------------------------------------------------
def _pose_dict(pose: Pose) -> dict:
    d = {f"{k}_deg": v for k, v in pose.degrees().items()}
    for name in "ABCDE":
        x, z = getattr(pose, name)
        d[f"{name}_mm"] = [x * 1000, z * 1000]
    d["h_mm"] = [v * 1000 for v in pose.h]
    d["alpha_deg"] = [math.degrees(v) for v in pose.alpha]
    return d


def cmd_pose(args) -> int:
    rover, _ = load_rover(args)
    pose = ground_pose(args, rover)
    deg = pose.degrees()
    rows = [(k, deg[k], "deg") for k in ("theta1", "theta2", "theta3", "theta4", "psi")]
    rows += [
        (f"{n} (x, z)", f"{getattr(pose, n)[0] * 1000:.3f}, {getattr(pose, n)[1] * 1000:.3f}", "mm")
        for n in "ABCDE"
    ]
    a = Assumptions()  # the pose depends on the geometry and the ground only
    text = "\n".join(
        [
            rover_header(args, rover),
            a.describe() + " (the pose depends on the geometry and the ground only)",
            table(("quantity", "value", "unit"), rows, 3),
        ]
    )
    emit(args, _pose_dict(pose), text, a)
    return 0


def cmd_loads(args) -> int:
    if args.full:
        from rbtools.cli.full import loads_full

        return loads_full(args)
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
    pose = ground_pose(args, rover)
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
            rover_header(args, rover),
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
    emit(args, data, text, R.assumptions)
    return 0


def _traverse_point(args, rover: rb.Rover, profile: rb.Profile, x: float) -> tuple[tuple, dict]:
    """The table row and the --json entry of wheel A's centre at ``x`` mm."""
    try:
        pose = rb.pose_on_profile(rover, profile, float(Decimal(repr(x)).scaleb(-3)))
        R = rb.static_reactions(
            rover, pose, mass_model=args.mass_model, line=args.line, on_liftoff="report"
        )
    except ValueError as exc:  # no pose at this position
        return (x, None, None, None, None, "unreachable"), {
            "x_mm": x,
            "normal_N": None,
            "error": " ".join(str(exc).split()),
        }
    lifted = ", ".join(R.lifted_off) or "-"
    point = {
        "x_mm": x,
        "normal_N": list(R.normal),
        "vertical_N": list(R.vertical),
        "tangential_N": list(R.tangential),
        "psi_deg": pose.degrees()["psi"],
        "h_mm": [v * 1000 for v in pose.h],
        "lifted_off": list(R.lifted_off),
    }
    return (x, *R.normal, pose.degrees()["psi"], lifted), point


def _loads_traverse(args, rover: rb.Rover) -> int:
    """``loads --profile FILE --traverse FROM TO N``: the loads at N positions of wheel A."""
    if args.profile is None:
        raise UserError("--traverse needs --profile FILE (the ground it traverses)")
    no_ground_besides_profile(args)
    if args.x is not None or args.sweep_slope_deg is not None:
        raise UserError("--traverse cannot be combined with --x-mm or --sweep-slope-deg")
    lim = HEIGHT_MAX_M * 1e3
    lo, hi, n = sweep_range("--traverse", args.traverse, -lim - 1e-9, lim, " mm")
    profile = read_profile(args.profile)
    a = Assumptions(
        mass_model=args.mass_model, line=args.line, weight=rover.weight, **spring_fields(rover)
    )
    rows, pts = [], []
    with progress(args, n, "traverse") as prog:
        for i in range(n):
            x = lo + (hi - lo) * i / (n - 1)  # mm
            row, point = _traverse_point(args, rover, profile, x)
            rows.append(row)
            pts.append(point)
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
            rover_header(args, rover),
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
    emit(args, data, text, a)
    return 0


def _loads_sweep(args, rover: rb.Rover) -> int:
    if args.slope is not None or args.h is not None or args.alpha is not None or args.profile:
        h_opt = spelled(args, "h", "--h-mm")
        raise UserError(
            f"--sweep-slope-deg cannot be combined with --slope-deg, {h_opt}, --alpha-deg "
            "or --profile"
        )
    lo, hi, n = sweep_range("--sweep-slope-deg", args.sweep_slope_deg, -90, 90, " deg", True)
    # the assumptions of every point of the sweep (those of static_reactions)
    a = Assumptions(
        mass_model=args.mass_model, line=args.line, weight=rover.weight, **spring_fields(rover)
    )
    rows, pts = [], []
    with progress(args, n, "slope sweep") as prog:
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
            rover_header(args, rover),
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
    emit(args, data, text, a)
    return 0

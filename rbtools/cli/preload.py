"""The spring preload of a climb: ``min-preload`` (Section 6, Eq. 10; ``--full``, the
whole rover's, in :mod:`rbtools.cli.full`) and ``optimise`` (the preload and drives that
maximise the smallest grip margin, a linear programme)."""

from __future__ import annotations

import math

import rbtools as rb
from rbtools import assumptions as asm
from rbtools.assumptions import Assumptions
from rbtools.cli.inputs import (
    load_rover,
    rover_header,
    static_friction,
    step_height,
    step_height_kwarg,
    torque_check,
    torque_text,
)
from rbtools.cli.options import (
    DISPARITY_MAX,
    HEIGHT_MAX_M,
    WEIGHT_MAX_N,
    Number,
    UserError,
    direction_option,
    face_friction_option,
    friction_option,
    full_options,
    k_option,
    mass_model_option,
    mm_or_m,
    moment_types,
    spelled,
    step_height_option,
    sweep_option,
    sweep_range,
    unit_options,
)
from rbtools.cli.output import emit, progress, table
from rbtools.pose import WHEELS
from rbtools.step.contact import wheel_torque
from rbtools.step.preload import DRIVE_RULES
from rbtools.traction import DRIVE_MAX, FRICTION_MAX


# -- the parsers --------------------------------------------------------------------------
def _add_min_preload(sub, name: str, **kw):
    p = sub.add_parser(
        name,
        description="The smallest spring preload M_k0 (N*mm) in hinge E that lets the first "
        "wheel start to climb a step: Eq. (10) as an equality at the instant it is pressed "
        "against the face, the other wheels driving by the chosen rule. The rover's own "
        "spring is ignored (the preload is the answer).",
        **kw,
    )
    g = p.add_argument_group("assumptions")
    friction_option(g)
    face_friction_option(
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
    mass_model_option(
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
    step_height_option(g)
    direction_option(g, "bogie forward (wheel A first, default) or rocker forward (C first)")
    g.add_argument(
        "--signed",
        action="store_true",
        help="report the root of Eq. 10 even when negative (no preload needed)",
    )
    sweep_option(
        g,
        "--sweep-friction",
        "sweep the friction coefficient from FROM to TO in N points (dimensionless)",
    )
    _whole_rover_options(p)
    p.set_defaults(func=cmd_min_preload)
    return p


def _whole_rover_options(p) -> None:
    """``min-preload``'s --full and the options that go with it."""
    g = full_options(
        p,
        ground=False,
        spring=False,
        flag="the whole rover (a whole-rover file, default rovers/paper_full.toml): the first "
        "wheel of one side (--side) against the step, the other side on --other-h-mm "
        "(rbtools.full_min_preload), beside the half rover's answer",
    )
    g.add_argument(
        "--side",
        choices=("left", "right"),
        default="left",
        help="with --full: the side whose wheel meets the step (default left)",
    )
    unit_options(
        g,
        "other_h",
        mm_or_m("--other-h", -HEIGHT_MAX_M, HEIGHT_MAX_M, "a height"),
        ("HA", "HB", "HC"),
        "with --full: heights of the other side's contacts A, B, C in mm (default 0 0 0)",
        nargs=3,
    )
    k_option(g)


def _add_optimise(sub, name: str, **kw):
    p = sub.add_parser(
        name,
        description="Choose the spring preload M_k0 (and the drives of the wheels on the "
        "ground in each phase) that maximise the smallest grip margin over the three "
        "phases of climbing a step, with a bound on the load disparity on flat ground (a "
        "linear programme solved with CasADi). The spring stiffness comes from the rover "
        "file (or --k-nmm-per-rad); its preload is the unknown.",
        **kw,
    )
    g = p.add_argument_group("problem")
    friction_option(g)
    face_friction_option(
        g, "friction coefficient of the pressed wheel on the face (default: --friction)"
    )
    k_option(g)
    mass_model_option(g, "wheels (default) or body")
    step_height_option(g)
    direction_option(g, "bogie forward (default) or rocker forward")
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
    tmm, tm = moment_types("a preload bound")
    unit_options(
        g,
        "preload_min",
        [("--preload-min-nmm", tmm), ("--preload-min-nm", tm)],
        "LO",
        "lower bound on the preload in N*mm (default 0)",
    )
    unit_options(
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
    return p


_ADD = {"min-preload": _add_min_preload, "optimise": _add_optimise}


def add_parser(subparsers, name: str, **kw):
    """Add the subcommand ``name`` of this module (``kw``: its parents and help)."""
    return _ADD[name](subparsers, name, **kw)


# -- min-preload --------------------------------------------------------------------------
def _preload_kwargs(args, rover: rb.Rover) -> dict:
    return {
        "face_friction": args.face_friction,
        "mass_model": args.mass_model,
        "weight": args.weight_n,
        "step_height": step_height_kwarg(args, rover),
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
        step_height=step_height(args, rover),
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


def _min_preload_sweep(args, rover: rb.Rover, kw: dict, header: str) -> int:
    """``min-preload --sweep-friction FROM TO N``: one row per friction."""
    lo, hi, n = sweep_range("--sweep-friction", args.sweep_friction, 0, FRICTION_MAX, "")
    a = _preload_assumptions(args, rover, None, args.drive_rule)
    rows, pts = [], []
    with progress(args, n, "friction sweep") as prog:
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
    emit(args, {**data, "sweep": pts}, text, a)
    return 0


_MIN_PRELOAD_HEADERS = (
    "drive rule",
    "M_k0 (N*mm)",
    "drives F_A, F_B, F_C (N)",
    "torque T_A, T_B, T_C (N*m)",
    "normal N_A, N_B, N_C (N)",
    "flat loads (N)",
    "no solution",
)


def _min_preload_rules(args, rover: rb.Rover, f: float, kw: dict):
    """The answers of the drive rules asked (one, or all with --all-rules): their --json
    entries, table rows and assumptions."""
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
                torque_text(d["wheel_torque_Nm"]),
                ", ".join(f"{v:.3f}" for v in sol.normal),
                ", ".join(f"{v:.3f}" for v in sol.flat_loads),
                "",
            )
        )
    return sols, rows, assumed


def cmd_min_preload(args) -> int:
    if args.full:
        from rbtools.cli.full import min_preload_full

        return min_preload_full(args)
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
    f = static_friction(args, friction)
    kw = _preload_kwargs(args, rover)
    header = rover_header(args, rover).split(" (W")[0] + " (its own spring is ignored)"
    if args.sweep_friction is not None:
        return _min_preload_sweep(args, rover, kw, header)
    sols, rows, assumed = _min_preload_rules(args, rover, f, kw)
    headers = list(_MIN_PRELOAD_HEADERS)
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
    torque_line, torque_data, over = torque_check(
        args, {d["drive_rule"]: d["wheel_torque_Nm"] for d in sols if "wheel_torque_Nm" in d}
    )
    for d in sols:
        if "wheel_torque_Nm" in d:
            d["wheel_torque_over_motor"] = over[d["drive_rule"]]
    if not args.all_rules:
        data["wheel_torque_over_motor"] = sols[0]["wheel_torque_over_motor"]
    text = "\n".join([header, line, table(headers, rows, 3), torque_line])
    emit(args, {**data, **torque_data}, text, a)
    return 0


# -- optimise -----------------------------------------------------------------------------
def _optimum(args, rover: rb.Rover, f: float):
    """The preload LP of the options (rbtools.optimise_preload)."""
    from rbtools.step.preload_lp import optimise_preload

    lo = 0.0 if args.preload_min is None else args.preload_min
    hi = math.inf if args.preload_max is None else args.preload_max
    if lo > hi:
        raise UserError(
            f"{spelled(args, 'preload_max', '--preload-max-nmm')}: the upper bound "
            f"{hi * 1000:g} N*mm is below the lower bound {lo * 1000:g} N*mm"
        )
    return optimise_preload(
        rover,
        f,
        face_friction=args.face_friction,
        mass_model=args.mass_model,
        step_height=step_height_kwarg(args, rover),
        direction=args.direction,
        max_disparity=args.max_disparity,
        drive_split=args.drive_split,
        preload_bounds=(lo, hi),
        max_drive=args.max_drive_n,
        allow_infeasible=args.allow_infeasible,
    )


def _phase_torques(args, rover: rb.Rover, opt) -> dict[str, list[float]]:
    """The wheel torques (N*m) of each phase replayed with the optimal preload and
    drives: its pressed wheel's face friction too (the optimum carries the drives of the
    wheels on the ground only)."""
    optimal = rover.with_(spring_preload=opt.preload)
    H = step_height_kwarg(args, rover)
    torques = {}
    for phase in opt.drives:
        response = rb.step_response(optimal, phase[0], args.mass_model, H, args.direction)
        torques[phase] = [float(v) for v in response.wheel_torque(opt.drives[phase])]
    return torques


_OPTIMISE_HEADERS = (
    "phase",
    "drives F_A, F_B, F_C (N)",
    "torque T_A, T_B, T_C (N*m)",
    "min margin (N)",
    "at",
    "M_k (N*mm)",
)


def cmd_optimise(args) -> int:
    rover, friction = load_rover(args)
    f = static_friction(args, friction)
    opt = _optimum(args, rover, f)
    torques = _phase_torques(args, rover, opt)
    torque_line, torque_data, over = torque_check(args, torques)
    rows = []
    for phase, margins in opt.margins.items():
        low = min(margins, key=margins.get)
        rows.append(
            (
                phase,
                ", ".join(f"{v:.3f}" for v in opt.drives[phase]),
                torque_text(torques[phase]),
                float(margins[low]),
                low,
                opt.spring_moments[phase] * 1000,
            )
        )
    lines = [
        rover_header(args, rover).split(" (W")[0]
        + f" (k = {rover.spring_k * 1000:g} N*mm/rad; its preload is the unknown)",
        opt.assumptions.describe(),
        f"max disparity {args.max_disparity:g}, drive split {args.drive_split}",
        f"optimal preload M_k0 = {opt.preload * 1000:.4f} N*mm: smallest grip margin "
        f"{opt.min_margin:+.4f} N ({opt.binding}), "
        + ("feasible" if opt.feasible else "NOT feasible")
        + f"; flat-ground disparity {opt.disparity:.3f}; solver {opt.solver} {opt.status}",
        table(_OPTIMISE_HEADERS, rows),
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
    emit(args, data, "\n".join(lines), opt.assumptions)
    return 0

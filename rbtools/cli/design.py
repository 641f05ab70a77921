"""``design``: optimise the rover's geometry (rbtools.optimise_design) and write a short
design report (rbtools.report.design_study)."""

from __future__ import annotations

import argparse
import math
import sys
from pathlib import Path

import numpy as np

import rbtools as rb
from rbtools.cli.inputs import (
    load_rover,
    rover_header,
    rover_path,
    static_friction,
    step_height_kwarg,
)
from rbtools.cli.options import (
    DISPARITY_MAX,
    Number,
    UserError,
    Whole,
    direction_option,
    drives_option,
    face_friction_option,
    friction_option,
    mass_model_option,
    mm_or_m,
    step_height_option,
    unit_options,
)
from rbtools.cli.output import check_output_dir, emit, table
from rbtools.rover import LIMITS

#: ``design``'s robustness by default (climbable height): the friction's uncertainty and
#: the links' manufacturing tolerance (m)
FRICTION_MARGIN = 0.02
TOLERANCE_M = 0.5e-3
#: a warning when the nominal and guaranteed values differ by more than this fraction
ROBUST_WARNING = 0.1

#: ``design``'s envelope limits (options -> optimise_design's constraint names)
_DESIGN_LENGTH_LIMITS = (
    ("min_height", "--min-height", "every phase can start at this step height"),
    ("max_wheelbase", "--max-wheelbase", "upper limit of the wheelbase x_C - x_A"),
    ("min_pivot_height", "--min-pivot-height", "lower limit of the height of pivot D"),
    ("max_pivot_height", "--max-pivot-height", "upper limit of the height of pivot D"),
    ("min_clearance", "--min-clearance", "ground clearance: hinges E and D at least this high"),
)


# -- the parser ---------------------------------------------------------------------------
def add_parser(subparsers, name: str, **kw):
    """Add the subcommand ``design`` (``kw``: its parents and help)."""
    from rbtools.design.optimise import DESIGN_VARIABLES, OBJECTIVES

    p = subparsers.add_parser(
        name,
        description="Optimise the design of the rover file's rover (rbtools.optimise_design: "
        "an IPOPT NLP over the generated functions with exact derivatives) and write a "
        "design report into --out (index.md, index.html, figures as PNG and SVG, CSV "
        "tables, the optimal rover as optimal_rover.toml): the optimum against the start "
        "(variables, objective, active constraints and multipliers, gradient), the "
        "trade-off front of climbable height against load disparity (epsilon "
        "constraints), the Sobol sensitivities over the bounds and a feasibility map over "
        "two lengths.",
        **kw,
    )
    g = p.add_argument_group("problem")
    g.add_argument(
        "--objective",
        choices=OBJECTIVES,
        default="climbable_height",
        help="maximise the climbable step height (default), minimise the least "
        "friction to climb the step, the flat-ground load disparity or the least spring "
        "preload with which every step up to --step-height-mm can be climbed (min_preload), "
        "or maximise the slope up and down to which every wheel keeps its load "
        "(slope_range)",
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
    friction_option(g, "friction coefficient of ground and face (default: the rover file's static)")
    face_friction_option(g, "friction coefficient on the face (default: --friction)")
    step_height_option(
        g,
        "step height of the min_friction objective and metrics in mm (default: the wheel radius r)",
    )
    mass_model_option(g, "wheels (default) or body (whole weight at D)")
    direction_option(g, "bogie forward (default) or rocker forward")
    drives_option(g)
    _robust_options(p)
    _constraint_options(p)
    _report_options(p)
    p.set_defaults(func=cmd_design)
    return p


def _robust_options(p) -> None:
    g = p.add_argument_group(
        "robustness (climbable height)",
        "The optimum is robust by default: its climbable height (the guaranteed value) "
        f"holds with the friction lowered by --friction-margin (default {FRICTION_MARGIN:g}: "
        "a measured coefficient is uncertain by a few hundredths, and the paper's own "
        "static and dynamic values differ by 0.05) and for every rover whose lengths lie "
        f"within +- --tolerance-mm (default {1000 * TOLERANCE_M:g} mm: the manufacturing "
        "tolerance of cut links and drilled pivots) of the design, checked at the corners "
        "of that box and on at least 1000 samples in it. A nominal optimum sits where "
        "every phase needs exactly the given friction, and a tenth of a millimetre can "
        "drop its height to a third. --friction-margin 0 --tolerance-mm 0: the nominal "
        "optimum.",
    )
    g.add_argument(
        "--friction-margin",
        type=Number(0, 1, what="a friction margin"),
        metavar="DF",
        default=None,
        help=f"friction margin, dimensionless, below --friction (default {FRICTION_MARGIN:g} "
        "for the climbable height, else 0)",
    )
    g.add_argument(
        "--tolerance-mm",
        dest="tolerance",
        type=Number(0, 10, "mm", -3, what="a tolerance"),
        metavar="T",
        default=None,
        help="half-width of the tolerance box of every length variable (L1-L4, r, e), in mm "
        f"(default {1000 * TOLERANCE_M:g} for the climbable height, else 0)",
    )
    g.add_argument(
        "--verify-dynamics",
        action=argparse.BooleanOptionalAction,
        default=None,
        help="simulate the climb (MuJoCo) at 0.95x and 1.05x of the optimum's climbable "
        "height, at the friction of that height, and say whether simulation and statics "
        "agree (default: on where MuJoCo is installed, climbable height only)",
    )
    g.add_argument(
        "--tolerance-deg",
        dest="tolerance_angle",
        type=Number(0, 10, "deg", deg=True, what="a tolerance"),
        metavar="T",
        default=0.0,
        help="half-width of the tolerance box of the angle variables (gamma, beta), in "
        "degrees (default 0)",
    )


def _verify_dynamics(args) -> bool:
    """--verify-dynamics as given, else on where MuJoCo is installed."""
    if args.verify_dynamics is not None:
        return bool(args.verify_dynamics)
    import importlib.util

    return args.objective == "climbable_height" and importlib.util.find_spec("mujoco") is not None


def _robustness(args, friction: float, variables) -> tuple[float, dict]:
    """``(friction_margin, tolerance)`` of the options: the defaults for the climbable
    height, none for the other objectives (an option given for one of them is an
    error)."""
    from rbtools.design.robust import ANGLE_VARIABLES, LENGTH_VARIABLES

    climb = args.objective == "climbable_height"
    given = [
        o
        for o, v in (
            ("--friction-margin", args.friction_margin),
            ("--tolerance-mm", args.tolerance),
            ("--tolerance-deg", args.tolerance_angle or None),
        )
        if v
    ]
    if not climb and given:
        raise UserError(f"{given[0]} applies to --objective climbable_height only")
    df = args.friction_margin if args.friction_margin is not None else FRICTION_MARGIN
    t = args.tolerance if args.tolerance is not None else TOLERANCE_M
    if not climb:
        return 0.0, {}
    faces = [("--friction", friction)]
    if args.face_friction is not None:
        faces.append(("--face-friction", args.face_friction))
    for opt, f in faces:
        if df and not df < f:
            raise UserError(f"--friction-margin {df:g} must be below {opt} {f:g}")
    tol = {v: t for v in variables if v in LENGTH_VARIABLES}
    tol.update({v: args.tolerance_angle for v in variables if v in ANGLE_VARIABLES})
    return df, {v: x for v, x in tol.items() if x}


def _constraint_options(p) -> None:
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
        unit_options(g, dest, mm_or_m(opt, lo, hi, "a length"), "L", f"{what}, in mm (flat ground)")


def _report_options(p) -> None:
    from rbtools.report.design_study import MAP_FIELDS

    g = p.add_argument_group("report")
    g.add_argument(
        "--out", type=Path, metavar="DIR", required=True, help="folder of the report (created)"
    )
    g.add_argument(
        "--starts",
        type=Whole(1, 100, "a number of starts"),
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
        type=Whole(0, 50, "a number of levels"),
        default=4,
        metavar="N",
        help="epsilon levels per series of the trade-off front (default 4; 0: no front)",
    )
    g.add_argument(
        "--sensitivity-n",
        type=Whole(0, 4096, "a number of base points", power_of_two=True),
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
        type=Whole(0, 200, "a number of points"),
        default=25,
        metavar="N",
        help="points per side of the map (default 25; 0: none)",
    )


# -- the command --------------------------------------------------------------------------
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


def _constraints(args) -> dict:
    """optimise_design's constraints of the options."""
    cons = {}
    if args.max_disparity is not None:
        cons["max_disparity"] = args.max_disparity
    if args.min_flat_load is not None:
        cons["min_flat_load"] = args.min_flat_load
    for dest, _, _ in _DESIGN_LENGTH_LIMITS:
        if getattr(args, dest) is not None:
            cons[dest] = getattr(args, dest)
    return cons


def _write_report(args, rover: rb.Rover, friction, cons: dict):
    """rbtools.report.design_study.write_design_report with the options (checked)."""
    from rbtools.report.design_study import write_design_report

    f = static_friction(args, friction)
    H = step_height_kwarg(args, rover)
    variables = tuple(dict.fromkeys(args.variables))
    df, tol = _robustness(args, f, variables)
    map_fields = tuple(args.map) if args.map else None
    if map_fields and map_fields[0] == map_fields[1]:
        raise UserError(f"--map: give two different lengths, got {' '.join(map_fields)}")
    check_output_dir("--out", args.out)
    quiet = getattr(args, "quiet", False)

    def say(text: str) -> None:
        if not quiet:
            print(f"design: {text} ...", file=sys.stderr, flush=True)

    return write_design_report(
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
        source=str(rover_path(args)),
        progress=say,
        friction_margin=df,
        tolerance=tol,
        verify_dynamics=_verify_dynamics(args),
        drives=args.drives,
    )


def _variable_rows(rover: rb.Rover, rep, vkey: str) -> dict:
    """Per design variable: start, optimum, bounds, gradient and its check (units in the
    keys)."""
    from rbtools.report.design_study import VARIABLE_UNITS

    opt = rep.optimum
    out = {}
    for v, grad, chk in zip(opt.variables, opt.gradient, rep.gradient_check):
        u = VARIABLE_UNITS[v]
        lo, hi = opt.bounds[v]
        out[v] = {
            f"start_{u}": getattr(rover, v),
            f"optimum_{u}": getattr(opt.rover, v),
            f"lower_{u}": lo,
            f"upper_{u}": hi,
            f"gradient{vkey or '_1'}_per_{u}": grad,
            f"forward_difference{vkey or '_1'}_per_{u}": chk["forward"],
            f"backward_difference{vkey or '_1'}_per_{u}": chk["backward"],
            "smooth": chk["smooth"],
        }
    return out


def _front(rep) -> list:
    return [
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
    ]


def _sensitivity(rep) -> list:
    if rep.sensitivity is None:
        return []
    return [
        {"metric": m, "variable": v, **{k: float(r[k]) for k in ("S1", "S1_conf", "ST", "ST_conf")}}
        for (m, v), r in rep.sensitivity.iterrows()
    ]


def _design_data(args, rover: rb.Rover, rep, cons: dict, start_value: float, vkey: str) -> dict:
    """The --json answer of ``design`` (a value that does not exist for the design is
    null, its path under ``"undefined"``)."""
    opt = rep.optimum
    lengths = {dest for dest, _, _ in _DESIGN_LENGTH_LIMITS}
    data = {
        "objective": args.objective,
        f"start_value{vkey}": start_value,
        f"optimum_value{vkey}": opt.value,
        f"nominal_value{vkey}": opt.nominal_value,
        "robust": _robust_data(opt),
        "dynamics": rep.dynamics,
        "variables": _variable_rows(rover, rep, vkey),
        "active_constraints": [
            {"constraint": a, "multiplier": opt.multipliers[a]} for a in opt.active_constraints
        ],
        "constraints": {(f"{k}_m" if k in lengths else k): v for k, v in cons.items()},
        "evaluations": opt.evaluations,
        "solves": len(opt.history),
        "verified": bool(opt.verification.get("agrees")),
        "start": _design_metrics(rep.start),
        "optimum": _design_metrics(rep.best),
        "front": _front(rep),
        "sensitivity": _sensitivity(rep),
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
    return data


def _robust_data(opt) -> dict | None:
    """The robust optimum's guarantee and checks (units in the keys), None for a
    nominal one."""
    from rbtools.design.robust import ANGLE_VARIABLES as ANGLES

    ver = opt.verification
    if "friction_margin" not in ver:
        return None
    return {
        "guaranteed_m": opt.value,
        "nominal_m": opt.nominal_value,
        "friction": ver["friction"],
        "friction_margin": ver["friction_margin"],
        "tolerance_m": {v: t for v, t in ver["tolerance"].items() if v not in ANGLES},
        "tolerance_rad": {v: t for v, t in ver["tolerance"].items() if v in ANGLES},
        "worst_m": ver["worst"],
        "worst_limited_by": ver["worst_limited_by"],
        "samples": ver["samples"],
        "corners": ver["corners"],
        "phase_margins": ver["phase_margins"],
        "phase_margin_heights_m": ver["phase_margin_heights"],
        "seconds": ver["seconds"],
    }


def _knife_edge_lines(ver: dict) -> list[str]:
    """A warning where a phase needs the whole friction at the nominal optimum."""
    if not ver.get("knife_edge"):
        return []
    tight = [w for w, m in ver["phase_margins"].items() if m <= 1e-6]
    at = ", ".join(f"{w} at {1000 * ver['phase_margin_heights'][w]:.3f} mm" for w in tight)
    return [
        f"warning: the optimum is a knife edge: phase{'s' if len(tight) > 1 else ''} {at} "
        f"need{'' if len(tight) > 1 else 's'} the whole friction (a lower friction or a "
        "slightly different rover can lose most of the height); --friction-margin and "
        "--tolerance-mm ask for a robust optimum"
    ]


def _dynamics_lines(d: dict | None) -> list[str]:
    """The MuJoCo climb's verdict in one line (none without it)."""
    if d is None:
        return []
    if "skipped" in d:
        return [f"dynamics (MuJoCo): not checked, {d['skipped']}"]
    lo, hi = d["factors"]
    said = {True: "climbs", False: "fails"}
    return [
        f"dynamics (MuJoCo, friction {d['friction'][0]:g}): {said[d['below']['climbed']]} at "
        f"{lo:g} x {d['height_mm']:.3f} mm, {said[d['above']['climbed']]} at {hi:g} x: "
        f"{d['verdict']}"
    ]


def _value_lines(args, opt, start_value, fmt, verified: bool) -> list[str]:
    """The objective at the start and the optimum; for a robust optimum the guaranteed
    and the nominal values, and a warning where they differ by more than 10 %."""
    run = f"({opt.evaluations} model evaluations, {len(opt.history)} solves; "
    run += f"{'verified' if verified else 'NOT verified'} by rbtools' own functions)"
    ver = opt.verification
    if "friction_margin" not in ver:
        lines = [f"{args.objective}: start {fmt(start_value)}, optimum {fmt(opt.value)} {run}"]
        return lines + _knife_edge_lines(ver)
    f, df = ver["friction"], ver["friction_margin"]
    tol = ", ".join(
        f"{v} +-{t * 1000:g} mm" if v not in ("gamma", "beta") else f"{v} +-{math.degrees(t):g} deg"
        for v, t in ver["tolerance"].items()
        if t
    )
    lines = [
        f"{args.objective}: start {fmt(start_value)}, guaranteed {fmt(opt.value)} (friction "
        f"{f - df:g} = {f:g} - {df:g}, every rover within {tol or 'no tolerance'}; worst of "
        f"{ver['samples']} rovers of the box {fmt(ver['worst'])}), nominal "
        f"{fmt(opt.nominal_value)} (the optimum at friction {f:g}) {run}",
        "phase margins (friction minus the least needed, worst corner and height): "
        + ", ".join(f"{w} {m:.4f}" for w, m in ver["phase_margins"].items()),
    ]
    if abs(opt.nominal_value - opt.value) > ROBUST_WARNING * opt.value:
        lines.append(
            f"warning: the nominal ({fmt(opt.nominal_value)}) and guaranteed "
            f"({fmt(opt.value)}) values differ by more than {100 * ROBUST_WARNING:g} %"
        )
    return lines


def _preload_advice(args, opt, friction) -> dict | None:
    """The preload advice for a climbable-height optimum, at the nominal friction of the
    command line minus the optimum's friction margin."""
    from rbtools.step.preload_height import preload_advice

    if opt.objective != "climbable_height" or not opt.value > 0:
        return None
    a = opt.assumptions
    df = float(opt.verification.get("friction_margin", 0.0) or 0.0)
    return preload_advice(
        opt.rover, static_friction(args, friction), friction_margin=df,
        face_friction=args.face_friction, direction=a.direction, mass_model=a.mass_model,
        drives=a.drives,
    )  # fmt: skip


def _preload_lines(adv: dict | None) -> list[str]:
    if adv is None:
        return []
    if "error" in adv:
        return [f"spring preload: {adv['error']}"]
    ranges = ", ".join(f"{1000 * lo:.3f}-{1000 * hi:.3f}" for lo, hi in adv["keeping_Nm"])
    lines = [
        f"spring preload (the optimal rover at f = {adv['friction']:.4g}): its climbable height "
        f"{1000 * adv['climbable_height_m']:.3f} mm holds for M_k0 in {ranges} N*mm; the "
        f"highest climb {1000 * adv['best_height_m']:.3f} mm at "
        f"{1000 * adv['best_preload_Nm']:.3f} N*mm"
    ]
    if "eq10_preload_Nm" in adv:
        keeps = "keeps it" if adv["eq10_keeps"] else "does NOT keep it (a later phase fails)"
        lines.append(f"Eq. 10's minimum preload {1000 * adv['eq10_preload_Nm']:.3f} N*mm {keeps}")
    return lines


def cmd_design(args) -> int:
    from rbtools.report.design_study import OBJECTIVE_UNITS

    rover, friction = load_rover(args)
    cons = _constraints(args)
    rep = _write_report(args, rover, friction, cons)
    opt = rep.optimum
    vu = OBJECTIVE_UNITS[args.objective]
    vkey = f"_{vu}" if vu else ""
    start_value = rep.start[args.objective]
    data = _design_data(args, rover, rep, cons, start_value, vkey)
    advice = _preload_advice(args, opt, friction)
    if advice is not None:
        data["preload"] = advice
    a = opt.assumptions
    fmt = {
        "m": lambda v: f"{v * 1000:.3f} mm",
        "Nm": lambda v: f"{v * 1000:.4f} N*mm",
        "rad": lambda v: f"{math.degrees(v):.4f} deg",
    }.get(vu, lambda v: f"{v:.6g}")
    lines = [
        rover_header(args, rover),
        a.describe(),
        *_value_lines(args, opt, start_value, fmt, data["verified"]),
        *_dynamics_lines(rep.dynamics),
        *_preload_lines(advice),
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
    emit(args, data, "\n".join(lines), a)
    return 0

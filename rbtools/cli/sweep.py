"""``sweep``: every metric over a design of experiments (rbtools.design.sweep), the
swept parameters written ``--param NAME=SPEC`` in SI or with a unit suffix."""

from __future__ import annotations

import math
from decimal import Decimal
from pathlib import Path

import numpy as np

import rbtools as rb
from rbtools import assumptions as asm
from rbtools.assumptions import Assumptions
from rbtools.cli.inputs import load_rover, rover_header, static_friction
from rbtools.cli.options import (
    SWEEP_POINTS_MAX,
    UserError,
    Whole,
    direction_option,
    drives_option,
    face_friction_option,
    friction_option,
    mass_model_option,
    spelled,
    step_height_types,
    unit_options,
)
from rbtools.cli.output import check_output_dir, check_output_file, emit, table
from rbtools.files.rover import Friction
from rbtools.rover import LIMITS
from rbtools.traction import FRICTION_MAX
from rbtools.units import FIELD_KIND, SI_UNIT, UNITS

#: the unit spellings of a ``--param`` name: the unit table (rbtools.units), in lower case
#: (the option is read case-insensitively), SI also without a suffix
_PARAM_UNITS: dict[str, dict[str, int | str]] = {
    kind: {"": 0, **{u.lower(): e for u, e in UNITS[kind].items()}} for kind in UNITS
}
_PARAM_KIND = {
    **FIELD_KIND,
    "step_height": "length",
    "preload": "moment",
    "friction": "ratio",
    "face_friction": "ratio",
}
#: the SI unit of each kind, as the table's columns and --json keys carry it
_KIND_UNIT = SI_UNIT
#: the metrics' columns and their SI units ("" dimensionless)
_METRIC_UNITS = {
    "min_preload": "Nm",
    "min_friction": "",
    "climbable_height": "m",
    "flat_load_A": "N",
    "flat_load_B": "N",
    "flat_load_C": "N",
    "load_disparity": "",
}


# -- the parser ---------------------------------------------------------------------------
def add_parser(subparsers, name: str, **kw):
    """Add the subcommand ``sweep`` (``kw``: its parents and help)."""
    from rbtools.design.sweep import DESIGNS, METRICS

    p = subparsers.add_parser(
        name,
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
        **kw,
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
        type=Whole(1, SWEEP_POINTS_MAX, "a number of points"),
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
    _assumption_options(p)
    _running_options(p)
    p.set_defaults(func=cmd_sweep)
    return p


def _assumption_options(p) -> None:
    g = p.add_argument_group("assumptions (where not swept)")
    friction_option(g, "friction coefficient (default: the rover file's static)")
    face_friction_option(g, "friction coefficient on the face (default: the friction)")
    unit_options(
        g,
        "step_height",
        step_height_types(),
        "H",
        "step height of min_preload and min_friction in mm (default: each point's wheel radius r)",
    )
    mass_model_option(g, "wheels (default) or body (whole weight at D)")
    direction_option(g, "bogie forward (default) or rocker forward")
    drives_option(g)


def _running_options(p) -> None:
    g = p.add_argument_group("running and output")
    g.add_argument(
        "--chunk-size",
        type=Whole(1, SWEEP_POINTS_MAX, "a chunk size"),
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


# -- --param NAME=SPEC --------------------------------------------------------------------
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


def _num(where: str, s: str) -> float:
    try:
        v = float(s)
    except ValueError:
        raise UserError(f"{where}: {s.strip()!r} is not a number") from None
    if not math.isfinite(v):
        raise UserError(f"{where}: {s.strip()!r} is not a finite number")
    return v


def _range_values(where: str, name: str, spec: str, design: str, n: int | None) -> list:
    """The values (in the unit written) of a range ``LOW:HIGH`` or ``LOW:HIGH:N``: a
    grid's, or the ends of a box side."""
    parts = spec.split(":")
    if len(parts) not in (2, 3):
        raise UserError(f"{where}: a range is LOW:HIGH or LOW:HIGH:N")
    lo_u, hi_u = _num(where, parts[0]), _num(where, parts[1])
    if lo_u > hi_u:
        raise UserError(f"{where}: {name} LOW = {lo_u:g} is above HIGH = {hi_u:g}")
    count = None
    if len(parts) == 3:
        c = _num(where, parts[2])
        if c != int(c) or not 1 <= c <= SWEEP_POINTS_MAX:
            raise UserError(f"{where}: N must be a whole number >= 1, got {parts[2]!r}")
        count = int(c)
    if design == "grid":
        count = count if count is not None else n
        if count is None:
            raise UserError(
                f"{where}: with --design grid a range needs its number of values: "
                f"{name}=LOW:HIGH:N, or --n N for every range"
            )
        return np.linspace(lo_u, hi_u, count).tolist() if count > 1 else [lo_u]
    if count is not None:
        raise UserError(
            f"{where}: with --design {design} a range is LOW:HIGH (--n gives the points)"
        )
    return [lo_u, hi_u]


def _written_values(where: str, name: str, spec: str, design: str, n: int | None) -> list:
    """The values of ``spec`` in the unit written: a range's (:func:`_range_values`) or
    a list ``v1,v2,...`` (a grid's only)."""
    if ":" in spec:
        return _range_values(where, name, spec, design, n)
    if design != "grid":
        raise UserError(
            f"{where}: with --design {design} give a range LOW:HIGH, not a list of values"
        )
    return [_num(where, s) for s in spec.split(",")]


def _to_si(vals_u: list, conv: int | str) -> list:
    """The values ``vals_u`` in SI: degrees to radians (``conv`` ``"deg"``), else times
    ``10**conv``, scaled in decimal so that e.g. 60 mm is exactly 0.06 m (``conv`` 0:
    as written)."""
    if conv == "deg":
        return [math.radians(v) for v in vals_u]
    return [float(Decimal(repr(float(v))).scaleb(int(conv))) if conv else float(v) for v in vals_u]


def _check_param_range(where: str, name: str, base: str, unit: str, vals_u, vals) -> None:
    """UserError where a value (``vals`` in SI, ``vals_u`` as written in ``unit``) lies
    outside the range of the swept parameter ``base`` (:func:`_param_range`)."""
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
    vals_u = _written_values(where, name, spec, design, n)
    vals = _to_si(vals_u, conv)
    _check_param_range(where, name, base, unit, vals_u, vals)
    si = _KIND_UNIT[_PARAM_KIND[base]]
    key = f"_{si}" if si else ""
    desc = {f"low{key}": min(vals), f"high{key}": max(vals), "given": text}
    if design == "grid":
        desc["values"] = len(vals)
    return base, vals, desc


# -- the sweep ----------------------------------------------------------------------------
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
        f = static_friction(args, friction)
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
        "drives": args.drives,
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
    check_output_file("--out", path)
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
        check_output_dir("--dir", directory)
    t0 = time.perf_counter()
    try:
        df = sweep(
            rover,
            metrics=metrics,
            scheduler=scheduler,
            directory=directory,
            progress=not args.quiet,
            **kw,
        )
    except ImportError as exc:
        raise UserError(
            f'--scheduler: needs dask.distributed (pip install "rbtools[sweep]"): {exc}'
        ) from None
    except (OSError, TimeoutError) as exc:
        opt = "--scheduler" if scheduler is not None else "--dir"
        raise UserError(f"{opt}: {exc}") from None
    except ValueError as exc:
        if directory is not None and "holds another sweep" in str(exc):
            raise UserError(f"--dir {exc}") from None
        raise
    return df, time.perf_counter() - t0


def _sweep_assumptions(req: dict, rover: rb.Rover, metrics) -> Assumptions:
    """The assumptions of every point of the sweep; ``None`` for what is swept."""
    p = req["parameters"]
    spring = {}
    if "preload" not in p and "spring_preload" not in p:
        spring["spring_preload"] = rover.spring_preload
    if "face_friction" in p:
        face = None
    elif req["face_friction"] is not None:
        face = req["face_friction"]
    else:  # the friction's, unless swept
        face = None if "friction" in p else req["friction"]
    return Assumptions(
        mass_model=req["mass_model"],
        line="contact",
        direction=req["direction"],
        step_height=None if "step_height" in p else req["step_height"],
        friction=None if "friction" in p else req["friction"],
        face_friction=face,
        weight=None if {"m_body", "m_wheel", "g"} & set(p) else rover.weight,
        drive_rule=asm.DRIVE_RULE if "min_preload" in metrics else None,
        drives=req["drives"] if {"min_friction", "climbable_height"} & set(metrics) else None,
        spring_k=None if "spring_k" in p else rover.spring_k,
        spring_one_sided=rover.spring_one_sided,
        **spring,
    )


def _sweep_lines(args, rover: rb.Rover, req: dict, data: dict, a: Assumptions, df) -> list:
    """The text of ``sweep``: what ran, and min, max and feasible fraction per metric."""
    resumed, wall = data["chunks_resumed"], data["wall_time_s"]
    counted = f"{len(df)} points ({req['design']}) in {data['chunks']} chunk(s)"
    if args.dir is not None:
        counted += f", {resumed} resumed from {args.dir}"
    rate = f", {data['points_per_s']:.4g} points/s" if data["points_per_s"] else ""
    lines = [
        rover_header(args, rover),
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
        rows.append(
            [
                f"{col}{' (' + u + ')' if u else ''}",
                s[f"min{k}"],
                s[f"max{k}"],
                s["feasible_fraction"],
            ]
        )
    if rows:
        lines.append(table(["metric", "min", "max", "feasible fraction"], rows, 6))
    if args.out is not None:
        lines.append(f"table written to {args.out} ({len(df)} rows, {len(df.columns)} columns)")
    return lines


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
    lines = _sweep_lines(args, rover, req, data, a, df)
    emit(args, data, "\n".join(lines), a)
    return 0

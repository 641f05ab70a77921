"""A short design report for one rover (``rbtools design``): the optimum of
:func:`rbtools.optimise_design` against the start, the trade-off front of the climbable
height against the flat-ground load disparity, the Sobol sensitivities of both over
the design box and a feasibility map over two lengths.

:func:`write_design_report` writes into one folder ``index.md`` and ``index.html`` (the
Markdown rendered as the reproduction report is, :mod:`rbtools.report.core`), the
figures as PNG and SVG in ``figures/``, the tables as CSV in ``data/`` and the optimal
rover as a rover file ``optimal_rover.toml`` (:func:`rbtools.files.rover.dump_rover`,
read back and compared before it is reported).

The trade-off front is found by epsilon constraints: the climbable height maximised
with the disparity at most each of a set of levels (``max_disparity``), and the
disparity minimised with every phase able to start at each of a set of step heights
(``min_height``); the points no other point beats on both are the front.

Units: SI inside; the report prints mm where it says so.
"""

from __future__ import annotations

import math
from dataclasses import dataclass, field
from pathlib import Path

import numpy as np

from rbtools import assumptions as asm
from rbtools.assumptions import Assumptions, MassModel
from rbtools.design.optimise import DesignOptimum, optimise_design
from rbtools.design.problem import ENVELOPE, MAXIMISED
from rbtools.design.verify import envelope, least_preload, slope_limits_all
from rbtools.report.design_figures import front_figure, geometry_figure, map_figure, pyplot
from rbtools.report.design_front import trade_off_front
from rbtools.report.design_robust import (
    curve_lines,
    dynamics_check,
    dynamics_lines,
    gradient_checks,
    robust_lines,
    robustness_curve,
    smoothness_notes,
)
from rbtools.rover import Rover
from rbtools.step.designs import design_rows, flat_loads_designs
from rbtools.step.limits import climbable_height, min_friction
from rbtools.step.phase import Direction
from rbtools.units import FIELD_KIND, SI_UNIT

__all__ = ["DesignReport", "rover_metrics", "trade_off_front", "write_design_report"]

#: the lengths a feasibility map may span (the design fields in m)
MAP_FIELDS = ("L1", "L2", "L3", "L4", "r", "e")
#: the SI unit of each design variable, as the report and ``--json`` name it
VARIABLE_UNITS = {
    v: SI_UNIT[FIELD_KIND[v]]
    for v in ("L1", "L2", "L3", "L4", "r", "e", "gamma", "beta", "spring_preload", "spring_k")
}
#: the relative change of each variable in the robustness check of the optimum
ROBUSTNESS_STEP = 1e-3
#: the unit of each objective's value
OBJECTIVE_UNITS = {
    "climbable_height": "m",
    "min_friction": "",
    "load_disparity": "",
    "min_preload": "Nm",
    "slope_range": "rad",
}


@dataclass(frozen=True)
class DesignReport:
    """What :func:`write_design_report` computed and wrote.

    Attributes
    ----------
    optimum : DesignOptimum
    start, best : dict
        :func:`rover_metrics` of the start and of the optimal rover (SI).
    front : tuple of dict
        The epsilon-constraint points: ``series`` ("max height, disparity <= eps" or
        "least disparity, height >= eps"), ``level`` (NaN for the single-objective
        optimum that ends the series), ``climbable_height`` (m),
        ``load_disparity``, ``pareto`` (no other point is better on both), ``design``.
    sensitivity : pandas.DataFrame or None
        :func:`rbtools.design.sweep.sensitivity` over the design box.
    feasibility : pandas.DataFrame or None
        The map's points: the two lengths, ``climbable_height``, ``load_disparity``,
        ``feasible``.
    map_fields : tuple of str
    files : dict
        What was written: ``markdown``, ``html``, ``rover_file``, ``figures`` (PNG
        names), ``data`` (CSV names), all paths relative to the folder.
    robustness : tuple of dict
        The objective with each variable changed by -+ :data:`ROBUSTNESS_STEP` of itself
        (the others at the optimum): ``variable``, ``change`` (relative), ``value`` (SI).
    gradient_check : tuple of dict
        Per variable the exact ``gradient`` beside the ``forward`` and ``backward``
        differences of the numeric objective (:func:`rbtools.design.verify.
        finite_differences`, steps 1e-4 of the value) and whether they agree
        (``smooth``).
    curve : dict or None
        The climbable height against one length around the optimum (the others at the
        optimum): ``field``, ``x`` (m), ``nominal`` (m, at the friction) and, for a robust
        optimum, ``guaranteed`` (m, at the friction lowered by the margin, the least over
        the corners of each point's tolerance box); None for the other objectives.
    dynamics : dict or None
        The MuJoCo climb below and above the optimum's climbable height
        (:func:`rbtools.dynamics.dynamic_agreement`'s summary), with ``verify_dynamics``.
    rover_file_round_trip : bool
        ``optimal_rover.toml`` read back gives the optimal rover (every field to 1e-12
        relative).
    notes : tuple of str
    assumptions : Assumptions
    """

    optimum: DesignOptimum
    start: dict
    best: dict
    front: tuple
    sensitivity: object = field(repr=False)
    feasibility: object = field(repr=False)
    map_fields: tuple
    files: dict
    rover_file_round_trip: bool
    robustness: tuple = ()
    gradient_check: tuple = ()
    notes: tuple = ()
    assumptions: Assumptions | None = None
    curve: dict | None = None
    dynamics: dict | None = None


def rover_metrics(
    rover: Rover,
    friction: float,
    *,
    face_friction: float | None = None,
    step_height: float | None = None,
    direction: Direction | str = asm.DIRECTION,
    mass_model: MassModel = asm.MASS_MODEL,
    drives: str = asm.DRIVES,
) -> dict:
    """The design's numbers (SI): ``climbable_height`` (m) and what limits it,
    ``min_friction`` at ``step_height`` (default ``r``), the flat-ground loads (N) and
    disparity, and :func:`rbtools.design.verify.envelope`; NaN where one does not exist.
    The climbable height to 1e-9 m."""
    out: dict = {}
    try:
        c = climbable_height(
            rover,
            friction,
            face_friction=face_friction,
            direction=direction,
            mass_model=mass_model,
            tol=1e-9,
            drives=drives,
        )
        out["climbable_height"], out["climbable_limited_by"] = c.height, c.limited_by
    except ValueError as exc:
        out["climbable_height"], out["climbable_limited_by"] = math.nan, str(exc)
    try:
        out["min_friction"] = min_friction(
            rover, step_height, direction=direction, mass_model=mass_model, drives=drives
        ).friction
    except ValueError:
        out["min_friction"] = math.nan
    Z, disp, valid = flat_loads_designs(design_rows(rover, mass_model))
    out["flat_loads"] = tuple(float(z) if valid[0] else math.nan for z in Z[0])
    out["load_disparity"] = float(disp[0]) if valid[0] else math.nan
    out.update(envelope(rover))
    return out


#: the HTML page's style (the reproduction report's look)
_CSS = (
    "body{font-family:sans-serif;max-width:1100px;margin:auto;padding:1em;line-height:1.4}"
    "table{border-collapse:collapse;margin:1em 0}td,th{border:1px solid #ccc;"
    "padding:3px 8px}img{max-width:100%}figure{margin:1.5em 0}"
    "figcaption{font-style:italic;font-size:.95em}"
)


# -- the report --------------------------------------------------------------------------
def _mm(v, nd: int = 2) -> str:
    return "-" if v is None or not math.isfinite(v) else f"{1000 * v:.{nd}f}"


def _num(v, nd: int = 4) -> str:
    if v is None or (isinstance(v, float) and not math.isfinite(v)):
        return "-"
    return f"{v:.{nd}g}" if isinstance(v, float) else str(v)


def _in_unit(name: str, v: float) -> str:
    u = VARIABLE_UNITS[name]
    if u == "m":
        return f"{1000 * v:.4f} mm"
    if u == "rad":
        return f"{math.degrees(v):.4f} deg"
    if u == "Nm":
        return f"{1000 * v:.4f} N*mm"
    return f"{1000 * v:.4f} N*mm/rad"


def _feasible(table, constraints: dict, mass_model, rover_at) -> np.ndarray:
    """The map's points satisfying every constraint of the run (and standing on flat
    ground with every wheel loaded)."""
    ok = np.isfinite(table["load_disparity"].to_numpy())
    c = constraints
    if "max_disparity" in c:
        ok &= table["load_disparity"].to_numpy() <= c["max_disparity"] + 1e-12
    if "min_height" in c:
        ok &= table["climbable_height"].to_numpy() >= c["min_height"] - 1e-12
    if "min_flat_load" in c:
        W = rover_at(0).weight
        for w in "ABC":
            ok &= table[f"flat_load_{w}"].to_numpy() >= c["min_flat_load"] * W - 1e-12
    if set(ENVELOPE) & set(c):
        for i in np.flatnonzero(ok):
            e = envelope(rover_at(i))
            ok[i] = (
                e["wheelbase"] <= c.get("max_wheelbase", math.inf) + 1e-12
                and c.get("min_pivot_height", -math.inf) - 1e-12 <= e["pivot_height"]
                and e["pivot_height"] <= c.get("max_pivot_height", math.inf) + 1e-12
                and e["clearance"] >= c.get("min_clearance", -math.inf) - 1e-12
            )
    return ok


@dataclass(frozen=True)
class _Study:
    """The checked settings of one design study (:func:`write_design_report`).

    Attributes
    ----------
    rover : Rover
        The start design.
    objective : str
    variables : tuple of str
    bounds : dict
        Variable -> (lower, upper) in SI units, the start +- ``bounds_fraction``.
    bounds_fraction : float
    friction : float
    step_height : float or None
        m (None: the wheel radius).
    constraints : dict
    face_friction : float or None
    direction : str
        The :class:`~rbtools.step.phase.Direction` value.
    mass_model : MassModel
    starts, seed : int
    front_points, sensitivity_n, map_n : int
        The size of the front, the Sobol indices and the map (0: none).
    map_fields : (str, str)
        The map's two lengths.
    out : Path
        The report's folder.
    source : str
        Where the rover came from, for the header.
    """

    rover: Rover
    objective: str
    variables: tuple
    bounds: dict
    bounds_fraction: float
    friction: float
    step_height: float | None
    constraints: dict
    face_friction: float | None
    direction: str
    mass_model: MassModel
    starts: int
    seed: int
    front_points: int
    sensitivity_n: int
    map_fields: tuple
    map_n: int
    out: Path
    source: str
    friction_margin: float = 0.0
    tolerance: float | dict = 0.0
    verify_dynamics: bool = False
    drives: str = asm.DRIVES

    @property
    def robust(self) -> bool:
        """A robust optimum: a friction margin or a tolerance."""
        t = self.tolerance
        return bool(self.friction_margin) or bool(any(t.values()) if isinstance(t, dict) else t)

    @property
    def kw(self) -> dict:
        """The model's options that every evaluation takes."""
        return dict(
            face_friction=self.face_friction,
            direction=self.direction,
            mass_model=self.mass_model,
            drives=self.drives,
        )

    def metrics(self, rover: Rover) -> dict:
        """:func:`rover_metrics` of ``rover`` in this study (SI; the least preload with
        the objective ``"min_preload"``)."""
        out = rover_metrics(rover, self.friction, step_height=self.step_height, **self.kw)
        if self.objective == "slope_range":
            lo, hi = slope_limits_all(rover, self.mass_model)
            out["slope_range"] = min(-lo, hi)
        if self.objective == "min_preload":
            H = rover.r if self.step_height is None else self.step_height
            ff = self.friction if self.face_friction is None else self.face_friction
            out["min_preload"] = least_preload(
                rover,
                self.friction,
                ff,
                H,
                Direction.of(self.direction),
                self.mass_model,
                drives=self.drives,
            )
        return out


def _check_sizes(bounds_fraction, front_points, sensitivity_n, map_n) -> None:
    """The bounds fraction in (0, 1), the counts whole numbers >= 0, the Sobol base a
    power of two and the map 0 or at least 2 points a side."""
    if not (isinstance(bounds_fraction, (int, float)) and 0 < bounds_fraction < 1):
        raise ValueError(f"bounds_fraction must lie in (0, 1), got {bounds_fraction!r}")
    for name, v in (
        ("front_points", front_points),
        ("sensitivity_n", sensitivity_n),
        ("map_n", map_n),
    ):
        if isinstance(v, bool) or not isinstance(v, int) or v < 0:
            raise ValueError(f"{name} must be a whole number >= 0, got {v!r}")
    if sensitivity_n and (sensitivity_n < 2 or sensitivity_n & (sensitivity_n - 1)):
        raise ValueError(f"sensitivity_n must be 0 or a power of two >= 2, got {sensitivity_n}")
    if map_n == 1:
        raise ValueError("map_n must be 0 (no map) or at least 2")


def _map_fields(map_fields, variables: tuple) -> tuple[str, str]:
    """The two lengths of the feasibility map: as given, else the first two length
    variables, else L1 and L3."""
    if map_fields is None:
        lengths = [v for v in variables if v in MAP_FIELDS and v != "e"]
        map_fields = tuple(lengths[:2]) if len(lengths) >= 2 else ("L1", "L3")
    map_fields = tuple(map_fields)
    if len(map_fields) != 2 or len(set(map_fields)) != 2 or not set(map_fields) <= set(MAP_FIELDS):
        raise ValueError(f"map_fields must be two of {', '.join(MAP_FIELDS)}, got {map_fields}")
    return map_fields


def _box(rover: Rover, name: str, fraction: float) -> tuple[float, float]:
    """The bounds of field ``name`` (SI): the start +- ``fraction`` of it (of r for a
    zero eccentricity, of W r for a zero spring value), an angle within (0, pi), the
    stiffness >= 0."""
    x0 = getattr(rover, name)
    s = (
        fraction * abs(x0)
        if x0
        else fraction * (rover.r if name == "e" else rover.weight * rover.r)
    )
    lo, hi = x0 - s, x0 + s
    if name in ("gamma", "beta"):
        lo, hi = max(lo, 1e-3), min(hi, math.pi - 1e-3)
    if name == "spring_k":
        lo = max(lo, 0.0)
    return lo, hi


def _robustness(st: _Study, opt: DesignOptimum) -> list[dict]:
    """The objective near the optimum, each variable changed by -+
    :data:`ROBUSTNESS_STEP` of itself (NaN where it cannot be evaluated): where the
    set of feasible heights is not an interval the climbable height can jump (an
    optimum on the edge of a ridge)."""
    robust = []
    for v in st.variables:
        x = getattr(opt.rover, v)
        for sgn in (-1.0, 1.0):
            dx = sgn * ROBUSTNESS_STEP * (abs(x) or opt.rover.r)
            try:
                val = st.metrics(opt.rover.with_(**{v: x + dx}))[st.objective]
            except ValueError:
                val = math.nan
            robust.append({"variable": v, "change": sgn * ROBUSTNESS_STEP, "value": val})
    return robust


def _fragility_notes(objective: str, opt: DesignOptimum, robust: list[dict]) -> list[str]:
    """A note where a small change makes the objective much worse (by 10 %; for a
    minimised objective also 1e-3) or not evaluable."""
    maximise = objective in MAXIMISED
    worse = [
        r
        for r in robust
        if not math.isfinite(r["value"])
        or (r["value"] < 0.9 * opt.value if maximise else r["value"] > 1.1 * opt.value + 1e-3)
    ]
    if not worse:
        return []
    w = worse[0]
    return [
        f"the optimum is fragile: {objective} = {w['value']:.6g} (SI) with {w['variable']} "
        f"changed by {100 * w['change']:+g} %, against {opt.value:.6g} at the optimum (it "
        "sits on the edge of a narrow feasible region)"
    ]


def _write_rover_file(out: Path, opt: DesignOptimum, source: str) -> bool:
    """Write the optimal rover as ``optimal_rover.toml`` and read it back: whether it
    gives the optimal rover (every field to 1e-12 relative)."""
    import tomllib

    from rbtools.files.rover import dump_rover, parse_rover

    toml = dump_rover(opt.rover, name=f"optimum of {Path(source).name or 'the start rover'}")
    (out / "optimal_rover.toml").write_text(toml)
    back, _ = parse_rover(tomllib.loads(toml), str(out / "optimal_rover.toml"))
    return all(
        math.isclose(getattr(back, f), getattr(opt.rover, f), rel_tol=1e-12, abs_tol=1e-15)
        if isinstance(getattr(back, f), float)
        else getattr(back, f) == getattr(opt.rover, f)
        for f in opt.rover.to_dict()
    )


def _front(st: _Study, opt: DesignOptimum, say) -> tuple[list[dict], list[str]]:
    """The trade-off front (:func:`trade_off_front`, at most two starts; the height
    optimum reused where it is the front's) and its notes; none for 0 points."""
    if not st.front_points:
        return [], []
    say("trade-off front")
    cons = st.constraints
    same = st.objective == "climbable_height" and not {"max_disparity", "min_height"} & set(cons)
    same = same and not st.robust  # the front is nominal: a robust optimum is not its point
    return trade_off_front(
        st.rover,
        st.variables,
        st.bounds,
        st.friction,
        points=st.front_points,
        constraints=cons,
        starts=min(st.starts, 2),
        height_optimum=opt if same else None,
        **st.kw,
    )


def _write_front_csv(path: Path, front: list[dict], variables) -> None:
    """The front's points, one row each (SI, the design in each variable's unit)."""
    import csv

    with open(path, "w", newline="") as fh:
        wr = csv.writer(fh)
        wr.writerow(
            [
                "series",
                "level",
                "climbable_height_m",
                "load_disparity",
                "pareto",
                *(f"{v}_{VARIABLE_UNITS[v]}" for v in variables),
            ]
        )
        for p in front:
            wr.writerow(
                [
                    p["series"],
                    repr(p["level"]),
                    repr(p["climbable_height"]),
                    repr(p["load_disparity"]),
                    p["pareto"],
                    *(repr(p["design"][v]) for v in variables),
                ]
            )


def _sensitivity(st: _Study, files: dict, say):
    """The Sobol indices of the climbable height and the load disparity over the
    design box (``st.sensitivity_n`` Saltelli base points), figure and CSV written and
    added to ``files``; None without them."""
    if not st.sensitivity_n:
        return None
    from rbtools.design.sweep import plot_sensitivity, sensitivity, sensitivity_sweep
    from rbtools.report.core import save_figure

    say("sensitivity")
    metrics = ("climbable_height", "load_disparity")
    frame = sensitivity_sweep(
        st.rover,
        st.bounds,
        metrics,
        n=st.sensitivity_n,
        seed=st.seed,
        friction=st.friction,
        step_height=st.step_height,
        **st.kw,
    )
    sens = sensitivity(frame, list(st.variables), list(metrics), seed=st.seed)
    plt = pyplot()
    fig = plot_sensitivity(sens, title=f"Sobol indices over +-{100 * st.bounds_fraction:g} %")
    save_figure(fig, st.out / "figures" / "design_sensitivity.png")
    plt.close(fig)
    files["figures"].append("design_sensitivity.png")
    sens.reset_index().to_csv(st.out / "data" / "design_sensitivity.csv", index=False)
    files["data"].append("design_sensitivity.csv")
    return sens


def _feasibility_map(st: _Study, opt: DesignOptimum, files: dict, say):
    """The map over the two lengths ``st.map_fields`` (each over the start's box,
    ``st.map_n`` points), the other fields at the optimum, figure and CSV written and
    added to ``files``; None without a map."""
    fields, n = st.map_fields, st.map_n
    if not n:
        return None
    from rbtools.design.sweep import sweep

    say("feasibility map")
    grid = {f: np.linspace(*_box(st.rover, f, st.bounds_fraction), n).tolist() for f in fields}
    fmap = sweep(
        opt.rover,
        grid,
        ("climbable_height", "flat_loads", "load_disparity"),
        friction=st.friction,
        step_height=st.step_height,
        progress=False,
        **st.kw,
    )
    a, b = fields

    def rover_at(i):
        return opt.rover.with_(**{a: float(fmap[a].iat[i]), b: float(fmap[b].iat[i])})

    fmap["feasible"] = _feasible(fmap, st.constraints, st.mass_model, rover_at)
    step = st.step_height if st.step_height is not None else st.rover.r
    map_figure(st.out / "figures" / "design_map.png", fmap, fields, n, st.rover, opt.rover, step)
    files["figures"].append("design_map.png")
    fmap.to_csv(st.out / "data" / "design_map.csv", index=False)
    files["data"].append("design_map.csv")
    return fmap


def _write_pages(out: Path, text: str) -> None:
    """``index.md`` and ``index.html`` (the Markdown rendered as the reproduction
    report is)."""
    from rbtools.report.core import markdown_to_html

    (out / "index.md").write_text(text)
    body = markdown_to_html(text, base=out)
    (out / "index.html").write_text(
        "<!DOCTYPE html>\n<html lang='en'><head><meta charset='utf-8'>"
        f"<title>rbtools design report</title><style>{_CSS}</style></head><body>\n"
        f"{body}\n</body></html>\n"
    )


def write_design_report(
    rover: Rover,
    out_dir,
    *,
    objective: str = "climbable_height",
    variables=("L1", "L2", "L3", "L4"),
    bounds_fraction: float = 0.3,
    friction: float = 0.55,
    face_friction: float | None = None,
    step_height: float | None = None,
    constraints: dict | None = None,
    direction: Direction | str = asm.DIRECTION,
    mass_model: MassModel = asm.MASS_MODEL,
    starts: int = 4,
    seed: int = 0,
    front_points: int = 4,
    sensitivity_n: int = 256,
    map_fields: tuple[str, str] | None = None,
    map_n: int = 25,
    source: str = "",
    progress=None,
    friction_margin: float = 0.0,
    tolerance: float | dict = 0.0,
    verify_dynamics: bool = False,
    drives: str = asm.DRIVES,
) -> DesignReport:
    """Optimise ``rover`` and write the design report into ``out_dir`` (module
    docstring).

    Parameters
    ----------
    rover : Rover
        The start design.
    out_dir : path
        The folder (created): ``index.md``, ``index.html``, ``figures/``, ``data/``,
        ``optimal_rover.toml``.
    objective, variables, friction, face_friction, step_height, constraints, direction,
    mass_model, starts, seed, drives : as :func:`rbtools.optimise_design`
    bounds_fraction : float
        Bounds of every variable: the start +- this fraction of it (0 < f < 1; an
        angle also within (0, pi)).
    front_points : int
        Epsilon levels per series of the trade-off front, between the two
        single-objective optima (0: no front).
    sensitivity_n : int
        Saltelli base points of the Sobol indices (a power of two; 0: none).
    map_fields : two of :data:`MAP_FIELDS`, optional
        The lengths of the feasibility map (default the first two length variables,
        else L1 and L3), each over the start +- ``bounds_fraction``, the other fields
        at the optimum.
    map_n : int
        Points per side of the map (0: none).
    source : str
        Where the rover came from (a file name), for the header.
    progress : callable, optional
        Called with a short text before each stage.
    friction_margin, tolerance : as :func:`rbtools.optimise_design`
        A robust optimum (the climbable height that holds for the friction lowered by
        the margin and every rover within the tolerance); 0 and 0: the nominal one.
    verify_dynamics : bool
        Simulate the climb (MuJoCo, :func:`rbtools.dynamics.dynamic_agreement`) at 0.95x
        and 1.05x of the optimum's climbable height (``DesignReport.dynamics``).

    Returns
    -------
    DesignReport
    """
    say = progress or (lambda text: None)
    _check_sizes(bounds_fraction, front_points, sensitivity_n, map_n)
    variables = tuple(variables)
    map_fields = _map_fields(map_fields, variables)  # checked before the folders are made
    d = Direction.of(direction).value
    out = Path(out_dir)
    (out / "figures").mkdir(parents=True, exist_ok=True)
    (out / "data").mkdir(parents=True, exist_ok=True)
    st = _Study(
        rover=rover,
        objective=objective,
        variables=variables,
        bounds={v: _box(rover, v, bounds_fraction) for v in variables},
        bounds_fraction=bounds_fraction,
        friction=friction,
        step_height=step_height,
        constraints=dict(constraints or {}),
        face_friction=face_friction,
        direction=d,
        mass_model=mass_model,
        starts=starts,
        seed=seed,
        front_points=front_points,
        sensitivity_n=sensitivity_n,
        map_fields=map_fields,
        map_n=map_n,
        out=out,
        source=source,
        friction_margin=friction_margin,
        tolerance=tolerance,
        verify_dynamics=bool(verify_dynamics),
        drives=drives,
    )
    return _run_study(st, say)


def _run_study(st: _Study, say) -> DesignReport:
    """Optimise the study's rover and write every part of the report (``say`` is told
    each stage)."""
    out = st.out
    say("optimum")
    opt = optimise_design(
        st.rover,
        st.objective,
        st.variables,
        st.bounds,
        st.friction,
        step_height=st.step_height,
        constraints=st.constraints,
        starts=st.starts,
        seed=st.seed,
        friction_margin=st.friction_margin,
        tolerance=st.tolerance,
        **st.kw,
    )
    start_m, best_m = st.metrics(st.rover), st.metrics(opt.rover)
    files: dict = {"figures": [], "data": []}
    checks = gradient_checks(st, opt)
    robust = _robustness(st, opt)
    notes = list(opt.notes) + smoothness_notes(checks) + _fragility_notes(st.objective, opt, robust)
    round_trip = _write_rover_file(out, opt, st.source)
    files["rover_file"] = "optimal_rover.toml"
    geometry_figure(out / "figures" / "design_geometry.png", st.rover, opt.rover)
    files["figures"].append("design_geometry.png")
    front, front_notes = _front(st, opt, say)
    notes += front_notes
    if front:
        front_figure(out / "figures" / "design_front.png", front, start_m, best_m)
        files["figures"].append("design_front.png")
        _write_front_csv(out / "data" / "design_front.csv", front, st.variables)
        files["data"].append("design_front.csv")
    curve = robustness_curve(st, opt, files, say)
    dynamics = dynamics_check(st, opt, say)
    sens = _sensitivity(st, files, say)
    fmap = _feasibility_map(st, opt, files, say)
    rep = DesignReport(
        optimum=opt,
        start=start_m,
        best=best_m,
        front=tuple(front),
        sensitivity=sens,
        feasibility=fmap,
        map_fields=st.map_fields,
        files=files,
        rover_file_round_trip=bool(round_trip),
        robustness=tuple(robust),
        gradient_check=tuple(checks),
        notes=tuple(notes),
        assumptions=opt.assumptions,
        curve=curve,
        dynamics=dynamics,
    )
    say("writing")
    _write_pages(out, _markdown(rep, st))
    files["markdown"], files["html"] = "index.md", "index.html"
    return rep


def _objective_text(objective: str):
    """How the report prints a value of ``objective``: mm for a height, else 6
    significant digits."""
    if OBJECTIVE_UNITS[objective] == "m":
        return lambda v: f"{_mm(v, 3)} mm"
    if OBJECTIVE_UNITS[objective] == "Nm":
        return lambda v: f"{_mm(v, 4)} N*mm"
    if OBJECTIVE_UNITS[objective] == "rad":
        return lambda v: "-" if not math.isfinite(v) else f"{math.degrees(v):.4f} deg"
    return lambda v: _num(v, 6)


def _header_lines(rep: DesignReport, st: _Study) -> list[str]:
    """Title, the run's settings and assumptions, the objective at the start and the
    optimum, the table of contents."""
    opt = rep.optimum
    objective, cons = st.objective, st.constraints
    val = _objective_text(objective)
    start_val = rep.start[objective]
    return [
        "# rbtools design report",
        "",
        f"Rover: {st.source or 'given'}; objective **{objective}** "
        f"({'maximised' if objective in MAXIMISED else 'minimised'}) over "
        f"{', '.join(opt.variables)}, each within +-{100 * st.bounds_fraction:g} % of the "
        f"start; friction {st.friction:g}"
        + (f"; constraints {', '.join(f'{k} = {v:g}' for k, v in cons.items())}" if cons else "")
        + ".",
        "",
        f"{opt.assumptions.describe() if opt.assumptions else ''}",
        "",
        f"**{objective}: {val(start_val)} at the start, {val(opt.value)} at the optimum"
        + (" (guaranteed)" if st.robust else "")
        + "** "
        f"({opt.evaluations} model evaluations by IPOPT over {len(opt.history)} solves; "
        f"rbtools' own functions on the optimum "
        f"{'agree' if opt.verification.get('agrees') else 'disagree'}).",
        "",
        *robust_lines(rep, st),
        "- [The optimum against the start](#the-optimum-against-the-start)",
        "- [Trade-off front](#trade-off-front)" if rep.front else "",
        "- [Sensitivity](#sensitivity)" if rep.sensitivity is not None else "",
        "- [Feasibility map](#feasibility-map)" if rep.feasibility is not None else "",
        "",
    ]


def _variable_lines(rep: DesignReport, rover: Rover) -> list[str]:
    """The table of the variables: start, optimum, change, bounds, gradient and its
    one-sided differences."""
    opt = rep.optimum
    lines = [
        "| variable | start | optimum | change | lower bound | upper bound | "
        "d objective / d variable (SI) | forward, backward difference | smooth |",
        "|---|---|---|---|---|---|---|---|---|",
    ]
    for v, g, c in zip(opt.variables, opt.gradient, rep.gradient_check):
        x0, x1 = getattr(rover, v), getattr(opt.rover, v)
        lo, hi = opt.bounds[v]
        ch = f"{100 * (x1 - x0) / abs(x0):+.1f} %" if x0 else "-"
        lines.append(
            f"| {v} | {_in_unit(v, x0)} | {_in_unit(v, x1)} | {ch} | {_in_unit(v, lo)} | "
            f"{_in_unit(v, hi)} | {g:.6g} | {c['forward']:.6g}, {c['backward']:.6g} | "
            f"{'yes' if c['smooth'] else 'no'} |"
        )
    return lines


def _quantity_lines(rep: DesignReport, step_height: float | None) -> list[str]:
    """The table of :func:`rover_metrics` at the start and at the optimum (mm where
    the row says so)."""
    step = f"of {_mm(step_height, 1)} mm" if step_height else "of height r"
    rows = (
        ("climbable step height (mm)", lambda m: _mm(m["climbable_height"], 3)),
        ("limited by", lambda m: m["climbable_limited_by"]),
        (f"least friction to climb the step {step}", lambda m: _num(m["min_friction"])),
        ("flat-ground load disparity", lambda m: _num(m["load_disparity"])),
        ("flat-ground loads A, B, C (N)", lambda m: ", ".join(_num(z) for z in m["flat_loads"])),
        ("wheelbase x_C - x_A (mm)", lambda m: _mm(m["wheelbase"])),
        ("pivot D above the ground (mm)", lambda m: _mm(m["pivot_height"])),
        ("clearance, lower of E and D (mm)", lambda m: _mm(m["clearance"])),
    )
    lines = ["", "| quantity | start | optimum |", "|---|---|---|"]
    lines += [f"| {label} | {cell(rep.start)} | {cell(rep.best)} |" for label, cell in rows]
    return lines


def _constraint_lines(opt: DesignOptimum) -> list[str]:
    """The active constraints at the optimum and their multipliers."""
    lines = [
        "",
        "Active constraints at the optimum and their multipliers (how much the "
        "objective improves per unit of relaxing each: a bound per unit of its variable "
        "in SI, an envelope row per metre, the NLP's other rows in their own units; the "
        "phase rows are the grip and equilibrium of each checked height):",
        "",
    ]
    if not opt.active_constraints:
        return lines + ["none (an interior optimum)"]
    lines += ["| active constraint | multiplier |", "|---|---|"]
    lines += [f"| {a} | {opt.multipliers[a]:.6g} |" for a in opt.active_constraints]
    return lines


def _geometry_lines(rep: DesignReport) -> list[str]:
    """The linkage figure and the optimal rover's file."""
    return [
        "",
        '<a id="fig-design-geometry"></a>![The start and the optimal linkage on flat '
        "ground](figures/design_geometry.png)",
        "",
        "*The start (dashed) and the optimal "
        "linkage (solid) on flat ground, from the flat pose's points A-E (mm).*",
        "",
        f"The optimal rover is written as a rover file: [optimal_rover.toml]"
        f"(optimal_rover.toml) (read back: "
        f"{'identical' if rep.rover_file_round_trip else 'DIFFERS'}).",
        "",
    ]


def _robustness_lines(rep: DesignReport, objective: str) -> list[str]:
    """The objective near the optimum (none without a robustness check)."""
    if not rep.robustness:
        return []
    val = _objective_text(objective)
    lines = [
        f"The objective near the optimum, each variable changed by -+"
        f"{100 * ROBUSTNESS_STEP:g} % (the others at the optimum):",
        "",
        "| variable | change | objective |",
        "|---|---|---|",
    ]
    lines += [
        f"| {r['variable']} | {100 * r['change']:+g} % | {val(r['value'])} |"
        for r in rep.robustness
    ]
    lines.append("")
    return lines


def _notes_lines(rep: DesignReport) -> list[str]:
    """The run's notes (none without)."""
    if not rep.notes:
        return []
    return ["Notes:", ""] + [f"- {n}" for n in rep.notes] + [""]


def _eps_text(p: dict) -> str:
    """A front point's level: a height in mm, a disparity, "none" for the optima."""
    if not math.isfinite(p["level"]):
        return "none"
    if "height >=" in p["series"]:
        return _mm(p["level"], 3) + " mm"
    return _num(p["level"])


def _front_lines(rep: DesignReport) -> list[str]:
    """The trade-off front's section (none without a front)."""
    if not rep.front:
        return []
    lines = [
        "## Trade-off front",
        "",
        "Epsilon constraints: the climbable height "
        "maximised with the flat-ground disparity at most eps, and the disparity "
        "minimised with every phase able to start at a step of eps (the other "
        "constraints kept). Points no other point beats on both objectives form "
        "the front.",
        "",
        "| series | eps | climbable height (mm) | load disparity | on the front |",
        "|---|---|---|---|---|",
    ]
    lines += [
        f"| {p['series']} | {_eps_text(p)} | {_mm(p['climbable_height'], 3)} | "
        f"{_num(p['load_disparity'])} | {'yes' if p['pareto'] else 'no'} |"
        for p in rep.front
    ]
    lines += [
        "",
        '<a id="fig-design-front"></a>![Trade-off front](figures/design_front.png)',
        "",
        "*Climbable step height against flat-ground load disparity: the "
        "epsilon-constraint optima, the start and the optimum.*",
        "",
    ]
    return lines


def _sensitivity_lines(rep: DesignReport) -> list[str]:
    """The Sobol indices' section (none without them)."""
    if rep.sensitivity is None:
        return []
    lines = [
        "## Sensitivity",
        "",
        "Sobol indices (SALib, Saltelli's design) of the "
        "climbable height and the load disparity over the design box: first order "
        "S1 (the share of the variance one variable explains alone) and total ST "
        "(with its interactions).",
        "",
        "| metric | variable | S1 | ST |",
        "|---|---|---|---|",
    ]
    lines += [
        f"| {m} | {v} | {_num(r['S1'], 3)} +- {_num(r['S1_conf'], 2)} | "
        f"{_num(r['ST'], 3)} +- {_num(r['ST_conf'], 2)} |"
        for (m, v), r in rep.sensitivity.iterrows()
    ]
    lines += [
        "",
        '<a id="fig-design-sensitivity"></a>![Sobol indices](figures/design_sensitivity.png)',
        "",
        "*First-order and total Sobol indices "
        "of each metric with respect to each design variable.*",
        "",
    ]
    return lines


def _map_lines(rep: DesignReport, map_n: int) -> list[str]:
    """The feasibility map's section (none without a map)."""
    if rep.feasibility is None:
        return []
    a, b = rep.map_fields
    ok = rep.feasibility["feasible"].to_numpy()
    return [
        "## Feasibility map",
        "",
        f"A {map_n} x {map_n} grid over {a} and {b} (the "
        "start +- the bounds fraction), the other fields at the optimum: the "
        "climbable step height where the design stands on flat ground with every "
        "wheel loaded and meets the constraints of the run, grey where it does not "
        f"({100 * ok.mean():.1f} % feasible). The table is "
        "[data/design_map.csv](data/design_map.csv).",
        "",
        '<a id="fig-design-map"></a>![Feasibility map](figures/design_map.png)',
        "",
        f"*Climbable step height over {a} and {b} (mm), the other fields at the "
        "optimum; the white line the step of the run. The map samples the grid's points: "
        "a feasible ridge narrower than a cell (see the robustness table) does not show.*",
        "",
    ]


def _markdown(rep: DesignReport, st: _Study) -> str:
    """The report's Markdown (``index.md``)."""
    L = _header_lines(rep, st)
    L += ["## The optimum against the start", ""]
    L += _variable_lines(rep, st.rover)
    L += _quantity_lines(rep, st.step_height)
    L += _constraint_lines(rep.optimum)
    L += _geometry_lines(rep)
    L += _robustness_lines(rep, st.objective)
    L += curve_lines(rep, st)
    L += dynamics_lines(rep)
    L += _notes_lines(rep)
    L += _front_lines(rep)
    L += _sensitivity_lines(rep)
    L += _map_lines(rep, st.map_n)
    return "\n".join(L) + "\n"

"""The trade-off front of a design study: the largest climbable height for each bound on
the load disparity, and the least disparity for each bound on the height (two
epsilon-constraint series of :func:`rbtools.optimise_design`), the points that no other
dominates marked."""

from __future__ import annotations

import math

import numpy as np

from rbtools import assumptions as asm
from rbtools.assumptions import MassModel
from rbtools.design.optimise import DesignOptimum, optimise_design
from rbtools.rover import Rover
from rbtools.step.limits import climbable_height
from rbtools.step.phase import Direction

#: the two series of the trade-off front (:func:`trade_off_front`)
_MAX_HEIGHT = "max height, disparity <= eps"
_LEAST_DISPARITY = "least disparity, height >= eps"


def _front_point(series: str, level: float, opt: DesignOptimum, variables) -> dict:
    """A point of the front: its series and level, the optimum's verified climbable
    height (m) and disparity, its design (SI)."""
    h = opt.verification["climbable_height"]
    return {
        "series": series,
        "level": float(level),
        "climbable_height": float(h),
        "load_disparity": float(opt.verification["disparity"]),
        "design": {v: float(getattr(opt.rover, v)) for v in variables},
    }


def _levels(lo: float, hi: float, points: int):
    """``points`` levels evenly inside ``(lo, hi)`` (none unless ``hi > lo``)."""
    if points >= 1 and hi > lo:
        return np.linspace(lo, hi, points + 2)[1:-1]
    return []


#: each epsilon series: its name, the objective optimised, the constraint put on the
#: other at each level, and how a failed level is noted
_SERIES = {
    _MAX_HEIGHT: (
        "climbable_height",
        "max_disparity",
        lambda eps: f"max height at disparity <= {eps:.4g}",
    ),
    _LEAST_DISPARITY: (
        "load_disparity",
        "min_height",
        lambda h: f"least disparity at height >= {1000 * h:.4g} mm",
    ),
}


def _epsilon_series(rover: Rover, series: str, levels, cons: dict, kw: dict):
    """The optima of one series at each level (``kw`` :func:`optimise_design`'s
    other arguments): ``(points, notes)``, a level at which no start converges
    left out and noted."""
    objective, constraint, what = _SERIES[series]
    points, notes = [], []
    for level in levels:
        try:
            opt = optimise_design(
                rover, objective, constraints={**cons, constraint: float(level)}, **kw
            )
        except ValueError as exc:
            notes.append(f"{what(level)}: {exc}")
            continue
        points.append(_front_point(series, level, opt, kw["variables"]))
    return points, notes


def _beats(q: dict, p: dict) -> bool:
    """Whether point ``q`` is no worse than ``p`` on both objectives and better on one
    (by more than 1e-9)."""
    return (
        q["climbable_height"] >= p["climbable_height"]
        and q["load_disparity"] <= p["load_disparity"]
        and (
            q["climbable_height"] > p["climbable_height"] + 1e-9
            or q["load_disparity"] < p["load_disparity"] - 1e-9
        )
    )


def _mark_pareto(points: list[dict]) -> None:
    """Set each point's ``pareto``: finite, and no other point beats it."""
    for p in points:
        p["pareto"] = bool(
            math.isfinite(p["climbable_height"])
            and math.isfinite(p["load_disparity"])
            and not any(q is not p and _beats(q, p) for q in points)
        )


def trade_off_front(
    rover: Rover,
    variables,
    bounds: dict,
    friction: float,
    *,
    points: int = 5,
    constraints: dict | None = None,
    starts: int = 2,
    face_friction: float | None = None,
    direction: Direction | str = asm.DIRECTION,
    mass_model: MassModel = asm.MASS_MODEL,
    height_optimum: DesignOptimum | None = None,
    drives: str = asm.DRIVES,
) -> tuple[list[dict], list[str]]:
    """Epsilon-constraint points of climbable height against load disparity (module
    docstring): ``points`` levels of each series between the two single-objective
    optima.  Returns ``(points, notes)``; a level at which no start converges is left
    out and noted."""
    cons = {
        k: v for k, v in (constraints or {}).items() if k not in ("max_disparity", "min_height")
    }
    kw = dict(
        variables=tuple(variables),
        bounds=bounds,
        friction=friction,
        face_friction=face_friction,
        direction=direction,
        mass_model=mass_model,
        starts=starts,
        drives=drives,
    )
    hi = height_optimum or optimise_design(rover, "climbable_height", constraints=cons, **kw)
    lo = optimise_design(rover, "load_disparity", constraints=cons, **kw)
    d_hi = hi.verification["disparity"]
    h_lo = climbable_height(
        lo.rover,
        friction,
        face_friction=face_friction,
        direction=direction,
        mass_model=mass_model,
        drives=drives,
    ).height
    # the two single-objective optima, then each series between them
    out = [
        _front_point(_MAX_HEIGHT, math.nan, hi, kw["variables"]),
        _front_point(_LEAST_DISPARITY, math.nan, lo, kw["variables"]),
    ]
    notes: list[str] = []
    for series, levels in (
        (_MAX_HEIGHT, _levels(lo.value, d_hi, points) if math.isfinite(d_hi) else []),
        (_LEAST_DISPARITY, _levels(h_lo, hi.value, points) if math.isfinite(h_lo) else []),
    ):
        pts, fails = _epsilon_series(rover, series, levels, cons, kw)
        out += pts
        notes += fails
    _mark_pareto(out)
    return out, notes

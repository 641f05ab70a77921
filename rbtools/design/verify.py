"""A design checked by the existing numeric functions (:mod:`rbtools.step.limits`, the
flat-ground loads of :mod:`rbtools.step.designs`), beside the design NLP's answers: the
heights below an optimum at which a phase cannot start (the exchange of the climbable
height), the verification of an optimum, its envelope, and the finite differences of
the numeric objective.

Units: SI (m, rad, N, N*m).
"""

from __future__ import annotations

import math

import numpy as np

from rbtools import assumptions as asm
from rbtools.assumptions import MassModel
from rbtools.design.problem import default_scale
from rbtools.pose import flat_pose
from rbtools.rover import Rover
from rbtools.statics import reactions_on_slope
from rbtools.step.designs import (
    climbable_height_designs,
    design_rows,
    flat_loads_designs,
    phase_grip_scales,
)
from rbtools.step.limits import climbable_height, min_friction
from rbtools.step.phase import Direction


def failing_fractions(
    r_opt, h, f, ff, d, mass_model, n_dense: int = 240, drives: str = asm.DRIVES
) -> list:
    """Heights below ``h`` at which some phase cannot start, as checked heights
    ``(a, b)`` (``H = a h + b r``), [] when there is none: on a dense scan, in each band
    of failing heights the one that fails worst (the largest factor by which the
    friction would have to grow, or the first unreachable pose), also ``H = r`` when
    that is within the band (the kink of the face contact), and the first failure
    :func:`rbtools.climbable_height` finds if the scan missed it."""
    rows = design_rows(r_opt, mass_model)
    hs = np.linspace(h / n_dense, h * (1 - 1e-7), n_dense)
    r = r_opt.r
    if r < hs[-1]:
        hs = np.sort(np.r_[hs, r, r * (1 - 1e-9), r * (1 + 1e-9)])
    need = phase_grip_scales(
        rows.take(np.zeros(hs.size, dtype=int)), hs, d.value, f, ff, drives=drives
    )
    need = need.max(axis=1)
    bad = need > 1.0 + 1e-7
    out = []
    k = 0
    while k < hs.size:
        if not bad[k]:
            k += 1
            continue
        m = k
        while m + 1 < hs.size and bad[m + 1]:
            m += 1
        band = need[k : m + 1]
        fin = np.isfinite(band)
        worst = k + int(np.argmax(np.where(fin, band, -1.0))) if fin.any() else k
        out.append((float(hs[worst] / h), 0.0))
        if hs[k] <= r <= hs[m]:
            out.append((0.0, 1.0))
        k = m + 1
    ch = climbable_height(
        r_opt, f, face_friction=ff, direction=d, mass_model=mass_model, tol=1e-9, drives=drives
    ).height
    if ch < h * (1 - 1e-6) - 1e-8 and not out:
        out.append((float(min(1.0, (ch + 1e-8) / h)), 0.0))
    return out


def least_preload(
    rover, f, ff, H, d, mass_model, tol: float = 1e-9, drives: str = asm.DRIVES
) -> float:
    """The least spring preload ``M_k0 >= 0`` (N*m) with which every step up to ``H``
    can be climbed (:func:`rbtools.climbable_height` of the rover with that preload at
    least ``H``), NaN where none up to ``W max(L_i)`` is: the first feasible preload of
    65 evenly spaced from 0 (one batch call), then bisected in eighths to ``tol``
    relative to ``W r``."""
    top = rover.weight * max(rover.L1, rover.L2, rover.L3, rover.L4)

    def ok(preloads) -> np.ndarray:
        rows = design_rows(rover, mass_model, spring_preload=np.asarray(preloads, float))
        h, _, _ = climbable_height_designs(
            rows, f, face_friction=ff, direction=d, tol=1e-9, drives=drives
        )
        return np.nan_to_num(h, nan=0.0) >= H * (1 - 1e-9)

    grid = np.linspace(0.0, top, 65)
    good = ok(grid)
    if not good.any():
        return math.nan
    k = int(np.argmax(good))
    if k == 0:
        return 0.0
    lo, hi = grid[k - 1], grid[k]
    while hi - lo > tol * rover.weight * rover.r:
        x = lo + (hi - lo) * np.arange(1, 8) / 8
        g = ok(x)
        j = int(np.argmax(g)) if g.any() else 7
        lo, hi = (x[j - 1] if j > 0 else lo), (x[j] if j < 7 else hi)
    return float(hi)


#: the steepest slope examined (rad, 69 deg: far beyond any lift-off)
SLOPE_MAX = 1.2
#: a wheel counts as loaded while its reaction is above -this x the weight (the NLP's
#: constraints hold to 1e-11)
SLOPE_TOL = 1e-9


def slope_margin(rover, slope: float, mass_model) -> float:
    """The least vertical reaction on a uniform slope of ``slope`` rad, over the weight
    (:func:`rbtools.statics.reactions_on_slope`, the posed rover on the profile); -inf
    where the pose does not close there."""
    try:
        return min(reactions_on_slope(rover, slope, mass_model).vertical) / rover.weight
    except ValueError:  # the pose does not close on so steep a slope
        return -math.inf


def slope_limits_all(rover, mass_model, tol: float = 1e-12) -> tuple[float, float]:
    """The steepest uniform slopes down (< 0) and up (> 0, rad; positive: the ground
    rising toward the rear) up to which every wheel keeps a positive vertical reaction
    (:func:`slope_margin` above ``-SLOPE_TOL``): each side scanned on 240 slopes to
    :data:`SLOPE_MAX` (0.29 deg apart; a reaction that dips below zero and back between
    two of them is not seen), its first failure bisected to ``tol``; ``(nan, nan)`` where a wheel is
    unloaded on flat ground."""

    def ok(a: float) -> bool:
        return slope_margin(rover, a, mass_model) > -SLOPE_TOL

    if not ok(0.0):
        return (math.nan, math.nan)
    out = []
    for sign in (-1.0, 1.0):
        grid = sign * np.linspace(0.0, SLOPE_MAX, 241)
        bad = next((k for k in range(1, grid.size) if not ok(grid[k])), None)
        if bad is None:
            out.append(float(grid[-1]))
            continue
        lo, hi = grid[bad - 1], grid[bad]
        while abs(hi - lo) > tol:
            mid = 0.5 * (lo + hi)
            lo, hi = (mid, hi) if ok(mid) else (lo, mid)
        out.append(float(lo))
    return (out[0], out[1])


def numeric_objective(
    rover, objective, f, ff, H, d, mass_model, tol: float = 1e-9, drives: str = asm.DRIVES
) -> float:
    """The objective by the existing numeric functions (NaN where it does not exist)."""
    if objective == "min_preload":
        return least_preload(rover, f, ff, H, d, mass_model, drives=drives)
    if objective == "slope_range":
        lo, hi = slope_limits_all(rover, mass_model)
        return min(-lo, hi)
    try:
        if objective == "climbable_height":
            return climbable_height(
                rover,
                f,
                face_friction=ff,
                direction=d,
                mass_model=mass_model,
                tol=tol,
                drives=drives,
            ).height
        if objective == "min_friction":
            return min_friction(
                rover, H, direction=d, mass_model=mass_model, drives=drives
            ).friction
    except ValueError:
        return math.nan
    Z, disp, valid = flat_loads_designs(design_rows(rover, mass_model))
    return float(disp[0]) if valid[0] else math.nan


def check_optimum(
    r_opt, objective, value, f, ff, H, d, mass_model, drives: str = asm.DRIVES
) -> dict:
    """The existing numeric functions on the optimal rover."""
    out: dict = {"nlp_value": float(value)}
    try:
        ch = climbable_height(
            r_opt,
            f,
            face_friction=ff,
            direction=d,
            mass_model=mass_model,
            tol=1e-9,
            drives=drives,
        )
        out["climbable_height"] = ch.height
        out["climbable_limited_by"] = ch.limited_by
        out["h_max"] = ch.geometric_limit
    except ValueError as exc:
        out["climbable_height"] = math.nan
        out["climbable_error"] = str(exc)
    try:
        mf = min_friction(r_opt, H, direction=d, mass_model=mass_model, drives=drives)
        out["min_friction"] = mf.friction
        out["min_friction_binding"] = mf.binding
    except ValueError as exc:
        out["min_friction"] = math.nan
        out["min_friction_error"] = str(exc)
    out["min_friction_step_height"] = H
    Z, disp, valid = flat_loads_designs(design_rows(r_opt, mass_model))
    out["flat_loads"] = tuple(float(z) for z in Z[0])
    out["disparity"] = float(disp[0]) if valid[0] else math.nan
    out.update(envelope(r_opt))
    if objective == "min_preload":
        out["least_preload"] = least_preload(r_opt, f, ff, H, d, mass_model, drives=drives)
    if objective == "slope_range":
        out["slope_limits"] = slope_limits_all(r_opt, mass_model)
        out["slope_range"] = min(-out["slope_limits"][0], out["slope_limits"][1])
    ref = {
        "climbable_height": out["climbable_height"],
        "min_friction": out["min_friction"],
        "load_disparity": out["disparity"],
        "min_preload": out.get("least_preload"),
        "slope_range": out.get("slope_range"),
    }[objective]
    out["numeric_value"] = ref
    tol = 1e-6 * max(1.0, abs(ref)) if objective != "climbable_height" else 1e-8 + 1e-6 * value
    out["agrees"] = bool(abs(ref - value) <= tol) if math.isfinite(ref) else False
    if not out["agrees"]:
        out["note"] = (
            f"the numeric {objective} of the optimal rover is {ref:.9g}, the NLP's "
            f"{value:.9g}"
            + (
                ": some height below the NLP's is not feasible (not an interval)"
                if objective == "climbable_height" and ref < value
                else ""
            )
        )
    return out


def envelope(rover: Rover) -> dict:
    """The envelope and clearance of ``rover`` standing on flat ground (m), from the
    points of :func:`rbtools.flat_pose` (the generated ``pose``): ``wheelbase`` (x_C -
    x_A), ``pivot_height`` (z of D), ``clearance`` (the lower of the hinges E and D
    above the ground), NaN where the flat pose does not close."""
    try:
        p = flat_pose(rover)
    except ValueError:
        return dict.fromkeys(("wheelbase", "pivot_height", "clearance"), math.nan)
    return {"wheelbase": p.C[0] - p.A[0], "pivot_height": p.D[1], "clearance": min(p.E[1], p.D[1])}


def finite_differences(
    rover: Rover,
    objective: str = "climbable_height",
    variables: tuple[str, ...] = ("L1", "L2", "L3", "L4"),
    friction: float = 0.55,
    *,
    face_friction: float | None = None,
    step_height: float | None = None,
    direction: Direction | str = asm.DIRECTION,
    mass_model: MassModel = asm.MASS_MODEL,
    rel_step: float = 1e-4,
    drives: str = asm.DRIVES,
) -> dict:
    """Finite differences of the numeric objective (:func:`rbtools.climbable_height` to
    1e-14 m, :func:`rbtools.min_friction`, the flat-ground disparity) at ``rover``:
    ``{variable: (central, forward, backward)}``, steps ``rel_step`` times the value (or
    its default scale where it is 0).  Where forward and backward differ the objective
    is not smooth along that variable."""
    d = Direction.of(direction)
    f = float(friction)
    ff = f if face_friction is None else float(face_friction)
    H = float(rover.r if step_height is None else step_height)
    tol = 1e-14

    def F(rv):
        return numeric_objective(rv, objective, f, ff, H, d, mass_model, tol, drives)

    f0 = F(rover)
    out = {}
    for n in variables:
        x = getattr(rover, n)
        dx = rel_step * (abs(x) or default_scale(rover, n))
        fp, fm = F(rover.with_(**{n: x + dx})), F(rover.with_(**{n: x - dx}))
        out[n] = ((fp - fm) / (2 * dx), (fp - f0) / dx, (f0 - fm) / dx)
    return out

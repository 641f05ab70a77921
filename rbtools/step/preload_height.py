"""The spring preload and the climbable height: which preloads keep every phase, and which
one lets the rover climb highest.

Eq. 10 gives the least preload that lets the first wheel start up the face
(:func:`rbtools.min_preload`); more preload unloads the rear wheels, and a phase that
starts without preload (wheel B or C against the face) may no longer start with it.
Here the preload ``M_k0`` is the variable and the answer is the climbable height
(:func:`rbtools.climbable_height`: every phase can start at every height up to it, each
phase's free drives within their grip): ``h(M_k0)`` on a grid of preloads from 0 (or
the least signed preload) to the one that lifts a wheel off flat ground, evaluated as
rows of :func:`rbtools.step.designs.climbable_height_designs` (one call), the ends of
each range refined by bisection.

Units: SI (N*m, m); the result's ``*_nmm`` properties in N*mm.
"""

from __future__ import annotations

import math
from dataclasses import dataclass

import numpy as np

from rbtools import assumptions as asm
from rbtools.assumptions import Assumptions, MassModel
from rbtools.rover import Rover
from rbtools.statics import loads
from rbtools.step.designs import check_drives, climbable_height_designs, design_rows
from rbtools.step.phase import Direction
from rbtools.step.preload_rows import flat_loads_map, weight_scale

__all__ = ["PreloadHeights", "preload_advice", "preload_heights"]


@dataclass(frozen=True)
class PreloadHeights:
    """The climbable height against the spring preload.

    Attributes
    ----------
    preloads, heights : (n,) arrays
        The grid of preloads (N*m) and the climbable height at each (m).
    limited_by : tuple of str
        What stops each (``climbable_height``'s ``limited_by``).
    reference_preload, reference_height : float
        The rover's own preload (N*m) and its climbable height (m).
    keeping : tuple of (low, high)
        The preload ranges (N*m) whose climbable height is at least
        ``reference_height`` (every phase can still start at every height the rover
        climbs with its own preload), each end to ``tol_nm`` on its feasible side.
    best_preload, best_height : float
        The preload of the grid (refined by golden-section search about the best grid
        point) with the largest climbable height, and that height (m).
    lift_off_preload : float
        The preload at which a wheel lifts off flat ground (N*m), the top of the grid.
    assumptions : Assumptions
    """

    preloads: np.ndarray
    heights: np.ndarray
    limited_by: tuple[str, ...]
    reference_preload: float
    reference_height: float
    keeping: tuple[tuple[float, float], ...]
    best_preload: float
    best_height: float
    lift_off_preload: float
    assumptions: Assumptions

    def keeps(self, preload: float) -> bool:
        """Is ``preload`` (N*m) inside one of the ranges that keep the climbable height?"""
        return any(lo <= preload <= hi for lo, hi in self.keeping)

    @property
    def keeping_nmm(self) -> tuple[tuple[float, float], ...]:
        return tuple((1000 * lo, 1000 * hi) for lo, hi in self.keeping)

    @property
    def best_preload_nmm(self) -> float:
        return 1000 * self.best_preload


def _heights(rover, M, f, ff, d, mass_model, drives, tol):
    rows = design_rows(rover, mass_model, spring_preload=np.asarray(M, float))
    h, lim, _ = climbable_height_designs(
        rows, f, face_friction=ff, direction=d, tol=tol, drives=drives
    )
    return np.asarray(h, float), tuple(str(v) for v in lim)


def _lift_off(rover: Rover, mass_model: MassModel) -> tuple[float, float]:
    """The preloads (N*m) between which every wheel stays loaded on flat ground:
    ``fc + fs M >= 0`` (Eq. 15, exactly linear in the preload)."""
    fc, fs = flat_loads_map(rover, loads(rover, mass_model))
    lo, hi = -math.inf, math.inf
    for c, s in zip(fc, fs):
        if s > 0:
            lo = max(lo, -c / s)
        elif s < 0:
            hi = min(hi, -c / s)
    return lo, hi


def preload_heights(
    rover: Rover,
    friction: float,
    *,
    face_friction: float | None = None,
    direction: Direction | str = asm.DIRECTION,
    mass_model: MassModel = asm.MASS_MODEL,
    drives: str = asm.DRIVES,
    n: int = 121,
    signed: bool = False,
    tol: float = 1e-5,
    tol_nm: float | None = None,
) -> PreloadHeights:
    """The climbable height as a function of the spring preload, the preload ranges that
    keep the rover's own climbable height, and the preload that climbs highest.

    Parameters
    ----------
    rover : Rover
        Its ``spring_preload`` is the reference; its ``spring_k`` stays.
    friction : float
        Ground friction coefficient (-), finite and >= 0.
    face_friction : float, optional
        The face's, default ``friction``.
    direction, mass_model, drives : as :func:`rbtools.climbable_height`
    n : int
        Grid points from the lowest preload (0, or with ``signed`` the one at which a
        wheel lifts off) to the one at which a wheel lifts off flat ground (>= 3).
    signed : bool
        Also negative preloads (a spring wound the other way).
    tol : float
        The climbable heights' precision (m).
    tol_nm : float, optional
        The precision of the ranges' ends (N*m); default ``1e-6 W r``.

    Raises
    ------
    ValueError
        for a friction that is not finite and >= 0, ``n < 3``, or a rover that lifts a
        wheel off flat ground at every preload.

    Notes
    -----
    A range narrower than the grid's step can be missed; the reference and the best
    preload are always evaluated.
    """
    f = float(friction)
    ff = f if face_friction is None else float(face_friction)
    if not (math.isfinite(f) and f >= 0 and math.isfinite(ff) and ff >= 0):
        raise ValueError(f"friction must be finite and >= 0, got {friction!r}, {face_friction!r}")
    if not (isinstance(n, int) and n >= 3):
        raise ValueError(f"n must be an integer >= 3, got {n!r}")
    check_drives(drives)
    d = Direction.of(direction).value
    lo, hi = _lift_off(rover, mass_model)
    if not signed:
        lo = max(lo, 0.0)
    if not (math.isfinite(hi) and hi > lo):
        raise ValueError(
            "no preload keeps every wheel loaded on flat ground between "
            f"{1000 * lo:.4g} and {1000 * hi:.4g} N*mm"
        )
    Wr = weight_scale(loads(rover, mass_model)) * rover.r
    eps = 1e-6 * Wr if tol_nm is None else float(tol_nm)
    hi_in = hi - 1e-9 * (hi - lo)  # just inside the lift-off
    M = np.linspace(lo, hi_in, n)
    M0 = float(rover.spring_preload)
    grid = np.union1d(M, [M0] if lo <= M0 <= hi_in else [])
    h, lim = _heights(rover, grid, f, ff, d, mass_model, drives, tol)
    ref = float(h[grid == M0][0]) if M0 in grid else float(_heights(
        rover, [M0], f, ff, d, mass_model, drives, tol)[0][0])  # fmt: skip
    keep = h >= ref - tol
    keeping = _ranges(rover, grid, keep, ref, f, ff, d, mass_model, drives, tol, eps)
    k = int(np.argmax(h))
    best_M, best_h = _refine_best(rover, grid, h, k, f, ff, d, mass_model, drives, tol, eps)
    a = Assumptions(
        mass_model=mass_model, line="contact", direction=d, friction=f, face_friction=ff,
        weight=rover.weight, spring_k=rover.spring_k, spring_one_sided=rover.spring_one_sided,
        drive_rule="free (any admissible)", drives=drives,
    )  # fmt: skip
    return PreloadHeights(grid, h, lim, M0, ref, keeping, best_M, best_h, float(hi), a)


def _ranges(rover, grid, keep, ref, f, ff, d, mass_model, drives, tol, eps):
    """The runs of ``keep`` on ``grid``, each end bisected (all ends in one batch call a
    step) to ``eps`` on the side that keeps the height."""
    ends = []  # (inside, outside) pairs
    runs = []
    i = 0
    while i < len(grid):
        if not keep[i]:
            i += 1
            continue
        j = i
        while j + 1 < len(grid) and keep[j + 1]:
            j += 1
        runs.append([grid[i], grid[j]])
        if i > 0:
            ends.append((len(runs) - 1, 0, grid[i], grid[i - 1]))
        if j + 1 < len(grid):
            ends.append((len(runs) - 1, 1, grid[j], grid[j + 1]))
        i = j + 1
    if ends:
        inside = np.array([e[2] for e in ends])
        outside = np.array([e[3] for e in ends])
        while (np.abs(inside - outside) > eps).any():
            mid = 0.5 * (inside + outside)
            h, _ = _heights(rover, mid, f, ff, d, mass_model, drives, tol)
            ok = h >= ref - tol
            inside = np.where(ok, mid, inside)
            outside = np.where(ok, outside, mid)
        for (r_, side, _, _), v in zip(ends, inside):
            runs[r_][side] = float(v)
    return tuple((float(a), float(b)) for a, b in runs)


def _refine_best(rover, grid, h, k, f, ff, d, mass_model, drives, tol, eps):
    """Golden-section search for the largest height between the best grid point's
    neighbours (the height need not be unimodal there: the best point evaluated wins)."""
    a, b = grid[max(k - 1, 0)], grid[min(k + 1, len(grid) - 1)]
    best_M, best_h = float(grid[k]), float(h[k])
    g = (math.sqrt(5) - 1) / 2
    x1, x2 = b - g * (b - a), a + g * (b - a)
    h1, h2 = _heights(rover, [x1, x2], f, ff, d, mass_model, drives, tol)[0]
    while b - a > eps:
        if h1 >= h2:
            b, x2, h2 = x2, x1, h1
            x1 = b - g * (b - a)
            h1 = float(_heights(rover, [x1], f, ff, d, mass_model, drives, tol)[0][0])
        else:
            a, x1, h1 = x1, x2, h2
            x2 = a + g * (b - a)
            h2 = float(_heights(rover, [x2], f, ff, d, mass_model, drives, tol)[0][0])
        for x, hx in ((x1, h1), (x2, h2)):
            if hx > best_h:
                best_M, best_h = float(x), float(hx)
    return best_M, best_h


def preload_advice(
    rover: Rover,
    friction: float,
    *,
    friction_margin: float = 0.0,
    face_friction: float | None = None,
    direction: Direction | str = asm.DIRECTION,
    mass_model: MassModel = asm.MASS_MODEL,
    drives: str = asm.DRIVES,
    n: int = 61,
) -> dict:
    """What a designer needs of the spring, JSON-ready (N*m, m): the preloads that keep
    the rover's own climbable height at ``friction - friction_margin``
    (:func:`preload_heights`), the preload that climbs highest there, and whether Eq.
    10's minimum preload (:func:`rbtools.min_preload` at ``friction``, drive rule
    grip_limit) keeps it.  A preload question without an answer is ``{"error": ...}``."""
    from rbtools.step.preload import min_preload

    f = float(friction) - float(friction_margin)
    ff = None if face_friction is None else float(face_friction) - float(friction_margin)
    try:
        p = preload_heights(
            rover, f, face_friction=ff, direction=direction, mass_model=mass_model,
            drives=drives, n=n,
        )  # fmt: skip
    except ValueError as exc:
        return {"error": str(exc)}
    out = {
        "friction": f,
        "climbable_height_m": p.reference_height,
        "keeping_Nm": [list(r) for r in p.keeping],
        "best_preload_Nm": p.best_preload,
        "best_height_m": p.best_height,
    }
    try:
        m = min_preload(rover, friction, mass_model=mass_model, direction=direction)
        out.update(eq10_preload_Nm=m, eq10_keeps=p.keeps(m))
    except ValueError as exc:
        out["eq10_error"] = str(exc)
    return out

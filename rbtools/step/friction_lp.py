"""The friction-cone linear programme of a pose, in the plane of its equilibria.

The general equilibrium ``M x = b`` (4 equations, ``x = (N_A, N_B, N_C, T_A, T_B, T_C)``,
``derive/statics.py``) leaves a plane of contact forces ``x = x_p + Z y``.  On it the
conditions ``N_i >= 0`` and ``|T_i| <= w_i N_i`` (drives "brake"; with drives "propel"
``0 <= T_i <= w_i N_i``) are nine half-planes in the two unknowns ``y``: a phase can start
where they meet.  :func:`feasible` decides it, :func:`grip_scale` finds the least factor
on the friction coefficients that makes it so, for N rows at once (one design, pose or
step height a row).  :mod:`rbtools.step.designs` and :mod:`rbtools.step.limits` build
their answers on these.

Units: SI (N, m); the weights ``w`` are friction coefficients (-).
"""

from __future__ import annotations

import numpy as np

from rbtools import assumptions as asm

__all__ = [
    "check_drives",
    "chords",
    "equilibrium_plane",
    "feasible",
    "grip_scale",
    "least_scale",
    "longest_chord",
]


def check_drives(drives) -> str:
    """``drives`` if it is one of :data:`rbtools.assumptions.DRIVE_MODES`, else
    ``ValueError`` naming ``drives``."""
    if not isinstance(drives, str) or drives not in asm.DRIVE_MODES:
        raise ValueError(f"drives must be 'brake' or 'propel', got {drives!r}")
    return drives


def equilibrium_plane(M: np.ndarray, b: np.ndarray):
    """The equilibria ``x = xp + Z y`` of N rows ``M x = b`` (SVD): ``xp`` (N, 6), ``Z``
    (N, 6, 2), ``regular`` (N,) and the feasibility tolerance (N,)."""
    fin = np.isfinite(M).all(axis=(1, 2)) & np.isfinite(b).all(axis=1)
    Ms = np.where(fin[:, None, None], M, np.eye(4, 6))
    bs = np.where(fin[:, None], b, 0.0)
    u, s, vt = np.linalg.svd(Ms)
    regular = fin & (s[:, 3] > 1e-12 * s[:, 0])
    s = np.where(regular[:, None], s, 1.0)
    ub = np.matmul(u.transpose(0, 2, 1), bs[:, :, None])[:, :, 0] / s
    xp = np.matmul(vt[:, :4].transpose(0, 2, 1), ub[:, :, None])[:, :, 0]
    Z = vt[:, 4:].transpose(0, 2, 1)  # (N, 6, 2)
    tol = 1e-11 * np.maximum(1.0, np.abs(bs).max(axis=1))
    return xp, Z, regular, tol


def _lines(xp: np.ndarray, Z: np.ndarray, w: np.ndarray, drives: str):
    """The 9 constraints of N rows of the plane as normalised half-planes
    ``a0 y0 + a1 y1 + c >= 0`` (each (N, 9)) and where they are lines (``a != 0``):
    ``N_i >= 0``, ``w_i N_i - T_i >= 0`` and either ``w_i N_i + T_i >= 0`` (drives
    "brake": ``|T_i| <= w_i N_i``) or ``T_i >= 0`` (drives "propel": ``0 <= T_i <= w_i
    N_i``, the other side then implied)."""
    aN0, aN1, aT0, aT1 = Z[:, :3, 0], Z[:, :3, 1], Z[:, 3:, 0], Z[:, 3:, 1]
    cN, cT = xp[:, :3], xp[:, 3:]
    if drives == "propel":
        a0 = np.concatenate([aN0, w * aN0 - aT0, aT0], axis=1)  # (N, 9)
        a1 = np.concatenate([aN1, w * aN1 - aT1, aT1], axis=1)
        c = np.concatenate([cN, w * cN - cT, cT], axis=1)
    else:
        a0 = np.concatenate([aN0, w * aN0 - aT0, w * aN0 + aT0], axis=1)
        a1 = np.concatenate([aN1, w * aN1 - aT1, w * aN1 + aT1], axis=1)
        c = np.concatenate([cN, w * cN - cT, w * cN + cT], axis=1)
    nrm = np.hypot(a0, a1)
    line = nrm > 0
    nrm[~line] = 1.0
    return a0 / nrm, a1 / nrm, c / nrm, line


_OFF = ~np.eye(9, dtype=bool)


def chords(xp, Z, w, drives: str, tol: np.ndarray, points: bool = False):
    """The region of N rows (the constraints of :func:`_lines`, each relaxed by
    ``tol``) along each constraint's line: on line ``k`` (``y = -c_k a_k + t d_k``,
    ``d_k = (-a1_k, a0_k)``) the others leave ``t_lo <= t <= t_hi``.  Returns the
    longest chord ``max_k (t_hi - t_lo)`` (N,): ``>= 0`` exactly where the region is
    not empty (a region that is not empty and not the plane has a boundary, on some
    line), negative (or -inf) otherwise, a continuous measure that is about linear in
    the data near the threshold; with ``points`` also a point ``y`` (N, 2) in the
    region (on the longest chord, nearest the foot of the perpendicular from the
    origin), the least infeasible one where it is empty."""
    a0, a1, c, line = _lines(xp, Z, w, drives)
    c = c + tol[:, None]
    f0, f1 = -c * a0, -c * a1  # the feet (N, 9)
    ad = a0[:, None, :] * (-a1)[:, :, None] + a1[:, None, :] * a0[:, :, None]  # (N, k, j)
    af = a0[:, None, :] * f0[:, :, None] + a1[:, None, :] * f1[:, :, None] + c[:, None, :]
    pos, neg = ad > 1e-14, ad < -1e-14
    with np.errstate(divide="ignore", invalid="ignore"):
        bound = -af / ad
    t_lo = np.where(pos, bound, -np.inf).max(axis=2)
    t_hi = np.where(neg, bound, np.inf).min(axis=2)
    blocked = (~pos & ~neg & (af < 0) & _OFF).any(axis=2)  # a parallel one excludes it
    gap = np.where(blocked | ~line, -np.inf, t_hi - t_lo)
    best = gap.max(axis=1)
    flat = ~line.any(axis=1)  # no line at all: constant constraints
    if flat.any():
        best[flat] = np.where(c[flat].min(axis=1) >= 0, np.inf, -np.inf)
    if not points:
        return best, None
    n = xp.shape[0]
    k = np.argmax(gap, axis=1)
    r = np.arange(n)
    lo, hi = t_lo[r, k], t_hi[r, k]
    t = np.where(best >= 0, np.clip(0.0, lo, hi), 0.5 * (lo + hi))
    t = np.where(np.isfinite(t), t, 0.0)
    y = np.stack([f0[r, k] - t * a1[r, k], f1[r, k] + t * a0[r, k]], axis=1)
    y[flat] = 0.0
    return best, y


def longest_chord(xp, Z, w, drives: str, tol: np.ndarray) -> np.ndarray:
    """(N,) :func:`chords`' longest chord: ``>= 0`` where feasible."""
    return chords(xp, Z, w, drives, tol)[0]


def feasible(
    M: np.ndarray,
    b: np.ndarray,
    w: np.ndarray,
    with_forces: bool = False,
    *,
    drives: str = asm.DRIVES,
):
    """For N rows: is there ``x`` with ``M x = b``, ``N_i >= 0``, ``|T_i| <= w_i N_i``
    (drives "brake"; with drives "propel" also ``T_i >= 0``)?

    ``M`` (N, 4, 6), ``b`` (N, 4), ``w`` (N, 3).  Returns ``(ok, regular)``: ``ok``
    where such forces exist, ``regular`` where the equilibrium has full rank (a rank
    deficient row is not ``ok``); with ``with_forces`` also ``x`` (N, 6), forces in the
    region (the least infeasible where it is empty).  The equilibria form the plane
    ``x = x_p + Z y``; the constraints are half-planes in ``y`` (each relaxed by 1e-11
    times the largest load), decided by the chords the others leave on each one's line
    (:func:`chords`), one 2-D feasibility problem per row.
    """
    check_drives(drives)
    xp, Z, regular, tol = equilibrium_plane(M, b)
    best, y = chords(xp, Z, w, drives, tol, points=with_forces)
    ok = regular & (best >= 0)
    if not with_forces:
        return ok, regular
    x = xp + np.matmul(Z, y[:, :, None])[:, :, 0]
    return ok, regular, x


#: the largest scale :func:`grip_scale` looks for
_SCALE_MAX = 1e6


def least_scale(xp, Z, regular, tol, w, rtol: float, drives: str, start=None) -> np.ndarray:
    """:func:`grip_scale` on the plane of N rows: the least ``s`` at which the rows are
    feasible with weights ``s w``, to ``rtol`` (the feasible end of the final bracket);
    NaN where singular or infeasible up to :data:`_SCALE_MAX`.  ``start``: ``(lo, hi)``
    (N,) each, scales known infeasible (0: not known) and feasible (inf: not known).

    The bracket ``[lo, hi]`` (``lo`` infeasible, ``hi`` feasible) is narrowed by the
    secant through the two latest infeasible scales of the longest chord (:func:`chords`:
    continuous in ``s``, negative below the answer, about linear near it):
    each step tests two scales, a little short of the secant's root and as far beyond
    it (at least ``rtol/4`` either side, so that a step that straddles the answer ends
    the search); where both are feasible the secant overshoots and the next step aims
    30 times shorter (30 times longer after one that did not), a trisection when that
    does not help."""
    n = xp.shape[0]
    out = np.full(n, np.nan)
    lo0, hi0 = (np.zeros(n), np.full(n, np.inf)) if start is None else start
    lo0 = np.where(regular, lo0, 0.0)
    # the first values: at 0 where nothing is known, else at lo and a little below
    known = lo0 > 0
    s1 = np.where(known, 0.97 * lo0, 0.0)
    both = np.r_[np.arange(n), np.flatnonzero(known)]
    sc = np.r_[s1, lo0[known]][:, None]
    ph = longest_chord(xp[both], Z[both], sc * w[both], drives, tol[both])
    phi0 = ph[:n]
    ok0 = regular & ~known & (phi0 >= 0)
    out[ok0] = 0.0
    todo = np.flatnonzero(regular & ~ok0)
    if not todo.size:
        return out
    m = todo.size
    l1, f1 = np.full(n, np.nan), np.full(n, np.nan)  # the older infeasible point
    l1[known], f1[known] = s1[known], phi0[known]
    l2, f2 = np.where(known, lo0, 0.0), phi0.copy()  # the latest infeasible point (lo)
    f2[known] = ph[n:]
    l1, f1, l2, f2 = l1[todo], f1[todo], l2[todo], f2[todo]
    xp, Z, tol, w = xp[todo], Z[todo], tol[todo], w[todo]
    lo, hi = l2.copy(), hi0[todo].copy()

    def left(sel, s, phi):  # a new infeasible point
        l1[sel], f1[sel] = l2[sel], f2[sel]
        l2[sel], f2[sel] = s, phi

    # where no feasible scale is known: 1 (or twice lo), then doubling
    grow = ~np.isfinite(hi)
    hi[grow] = np.where(lo[grow] > 0, 2 * lo[grow], 1.0)
    while grow.any():
        sel = np.flatnonzero(grow)
        ph = longest_chord(xp[sel], Z[sel], hi[sel, None] * w[sel], drives, tol[sel])
        bad = ph < 0
        left(sel[bad], hi[sel[bad]], ph[bad])
        grow[sel[~bad]] = False
        lo[grow], hi[grow] = hi[grow], 2 * hi[grow]
        grow &= hi <= _SCALE_MAX
    fine = hi <= _SCALE_MAX
    rho = np.full(m, 0.03)  # how far short of the secant's root the lower probe aims
    # (relative to the step): smaller after a step that does not overshoot
    k = rtol / 4
    for it in range(400):
        sel = np.flatnonzero(fine & (hi - lo > rtol * hi))
        if not sel.size:
            break
        a, c, r2 = lo[sel], hi[sel], rho[sel]
        with np.errstate(divide="ignore", invalid="ignore"):
            step = -f2[sel] * (l2[sel] - l1[sel]) / (f2[sel] - f1[sel])
        step = np.minimum(step, c - l2[sel])  # hi is feasible: the root is below it
        sec = l2[sel] + step
        use = np.isfinite(sec) & (sec > a) & (r2 < 0.3) & (it < 100)
        p1 = np.minimum(l2[sel] + (1 - r2) * step, sec * (1 - k))
        p2 = np.maximum(l2[sel] + (1 + r2) * step, sec * (1 + k))
        p1 = np.where(use, np.maximum(p1, a), a + (c - a) / 3)
        p2 = np.where(use, np.minimum(p2, c), a + 2 * (c - a) / 3)
        both = np.concatenate([sel, sel])
        ph = longest_chord(xp[both], Z[both], np.r_[p1, p2][:, None] * w[both], drives, tol[both])
        ph1, ph2 = ph[: sel.size], ph[sel.size :]
        b1, b2 = ph1 < 0, ph2 < 0
        up = b1 & b2  # both below the answer
        mid = b1 & ~b2  # the answer between them
        down = ~b1  # both above: the secant overshoots, aim shorter
        lo[sel[up]] = p2[up]
        left(sel[up], p1[up], ph1[up])
        left(sel[up], p2[up], ph2[up])
        lo[sel[mid]], hi[sel[mid]] = p1[mid], p2[mid]
        left(sel[mid], p1[mid], ph1[mid])
        hi[sel[down]] = p1[down]
        rho[sel] = np.where(~use, 0.03, np.where(down, 30 * r2, np.maximum(r2 / 30, 1e-6)))
    out[todo] = np.where(fine, hi, np.nan)
    return out


def grip_scale(
    M: np.ndarray,
    b: np.ndarray,
    w: np.ndarray,
    rtol: float = 1e-11,
    with_forces: bool = False,
    *,
    drives: str = asm.DRIVES,
):
    """For N rows: the least ``s >= 0`` such that forces with ``M x = b``, ``N >= 0`` and
    ``|T_i| <= s w_i N_i`` exist (with drives "propel" also ``T_i >= 0``), to ``rtol``
    (the feasible end of a bracket ``hi - lo <= rtol hi``); NaN for a singular row or
    where none exists up to ``s = 1e6``.  With ``w`` the friction coefficients, the phase
    can start where ``s <= 1`` (exactly where :func:`feasible` says so); with unit
    ``w``, ``s`` is the least largest ratio |T|/N (Iagnemma and Dubowsky's criterion,
    :func:`rbtools.step.limits.traction_distribution`).  With ``with_forces`` also the
    forces (N, 6) at ``s`` and ``regular`` (N,)."""
    check_drives(drives)
    xp, Z, regular, tol = equilibrium_plane(M, b)
    out = least_scale(xp, Z, regular, tol, w, rtol, drives)
    if not with_forces:
        return out
    scale = np.where(np.isnan(out), 0.0, out)[:, None]
    _, y = chords(xp, Z, scale * w, drives, tol, points=True)
    x = xp + np.matmul(Z, y[:, :, None])[:, :, 0]
    x[np.isnan(out)] = np.nan
    return out, x, regular

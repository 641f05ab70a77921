"""The step phases and the flat-ground loads as functions of the whole design, for the
design optimiser (:mod:`rbtools.design.optimise`) and the design sweeps
(:mod:`rbtools.design.sweep`).

The rover's parameters that the generated functions take as inputs are collected in one
vector ``theta`` (:data:`DESIGN_FIELDS`: the geometry, the payload eccentricity and the
spring), the weights in ``wl = (W_b, W_w)`` (N; :func:`rbtools.statics.loads`).  The
same generated functions serve two purposes:

* :func:`phase_model` and :func:`flat_model` call the generated design functions
  ``design_phase_<wheel>_<direction>`` and ``design_flat`` (``derive/functions/design.py``:
  the step phases, ``pose`` and ``reactions_rows_contact`` on the design's own inputs) on
  symbols, so that :mod:`rbtools.design.optimise` gets exact derivatives of every
  quantity with respect to the design;
* :func:`climbable_height_designs`, :func:`min_friction_designs` and
  :func:`flat_loads_designs` evaluate the generated design kernels
  ``design_phases_<direction>`` (the three phases) and ``design_flat``, one design per
  row, every input a row input, through
  :func:`rbtools.kernels.runtime.evaluate_rows` over many *designs* at once (the batch
  API of :mod:`rbtools.step.phase` takes one rover per call), with the same answers as
  :func:`rbtools.climbable_height`, :func:`rbtools.min_friction` and the flat-ground
  reactions of each design.

The feasibility of a phase (contact forces ``x = (N_A, N_B, N_C, T_A, T_B, T_C)`` with
``M_eq x = b_eq``, ``N >= 0`` and ``|T_i| <= w_i N_i``, with ``drives="propel"`` also
``T_i >= 0``) is decided exactly as :mod:`rbtools.step.limits` does, in the plane of
the equilibria (two unknowns), by the chords the constraints leave on each other's
lines, for all rows at once.

Units: SI (m, N, N*m, rad).
"""

from __future__ import annotations

import math
import warnings
from dataclasses import dataclass

import casadi as ca
import numpy as np

from rbtools import assumptions as asm
from rbtools.kernels.artifacts import function
from rbtools.kernels.runtime import evaluate_rows, step_geometry
from rbtools.rover import Rover
from rbtools.statics import loads
from rbtools.step import joints
from rbtools.step.friction_lp import (
    check_drives,
    equilibrium_plane,
    feasible,
    grip_scale,
    least_scale,
    longest_chord,
)
from rbtools.step.phase import Direction

__all__ = [
    "DESIGN_FIELDS",
    "RANGE_COLUMNS",
    "DesignRows",
    "check_drives",
    "climbable_height_designs",
    "design_rows",
    "feasible",
    "flat_loads_designs",
    "flat_model",
    "min_friction_designs",
    "grip_scale",
    "phase_failures",
    "phase_grip_scales",
    "phase_margins",
    "phase_model",
]

#: the Rover fields that are inputs of the generated functions, in the order of ``theta``
DESIGN_FIELDS = ("L1", "L2", "L3", "L4", "r", "gamma", "beta", "e", "spring_preload", "spring_k")
#: the joint-limit columns of :class:`DesignRows`: the rover's ``bogie_range`` (rad,
#: relative to the flat pose; ``-inf``/``inf`` for a rover without stops)
RANGE_COLUMNS = ("bogie_min", "bogie_max")


# -- the model on symbols -------------------------------------------------------------------
def _design(theta, wl, one_sided) -> dict:
    """The inputs ``theta``, ``wl``, ``one_sided`` of the generated design functions."""
    return {"theta": theta, "wl": wl, "one_sided": one_sided}


def phase_model(wheel: str, direction: str, theta, wl, one_sided, H) -> dict:
    """Wheel ``wheel`` pressed against a step of height ``H`` (travel ``direction``),
    as expressions of the design (CasADi MX or SX, or numbers).

    Returns a dict: ``M`` (4x6) and ``b`` (4) the general equilibrium ``M x = b``
    (tangential forces in the travel frame) from the generated
    ``design_phase_<wheel>_<direction>`` (the step phase on the design's inputs), as are
    ``status`` its status bits, ``s`` (2) the loop-closure ratios ``(s4, s5)``
    (reachable where ``|s| <= 1``, Eqs. 6-7), ``gaps`` (one per wheel on top, m) how far
    each wheel said to be on top stands past the edge of the face (``>= 0`` where it
    does, ``derive/step.py::past_edge``), ``face_angle``, ``psi`` (the pose's bogie
    angle, rad: its turn from the flat pose's, :func:`flat_model`'s ``psi``, is what the
    rover's ``bogie_range`` bounds) and ``points`` (10, the pose's A, B, C, D, E as (x,
    z), m: its links must stay clear of the step,
    :func:`rbtools.step.joints.link_depths`); ``on_top`` the wheels on top.
    """
    ins = {**_design(theta, wl, one_sided), "H": H}
    out = function(f"design_phase_{wheel}_{direction}").call(ins)
    top = tuple(step_geometry()["on_top"][direction][wheel])
    return {
        "M": ca.reshape(out["M_eq"], 4, 6),
        "b": out["b_eq"],
        "status": out["status"],
        "s": out["s"],
        "gaps": [out["edge_gap"][i] for i in range(len(top))],
        "face_angle": out["face_angle"],
        "psi": out["psi"],
        "points": out["points"],
        "on_top": top,
    }


def flat_model(theta, wl, one_sided) -> dict:
    """Standing on flat ground, from the generated ``design_flat``: ``Z`` (3) the
    vertical reactions (N, line "contact", the spring moment the preload) and
    ``status``; ``s`` (2) the loop-closure ratios of the flat pose and ``points`` (10)
    its points A, B, C, D, E as (x, z) (m, wheel A's centre at x = 0, the ground at z =
    0) and ``psi`` (rad, the flat pose's bogie angle psi0)."""
    out = function("design_flat").call(_design(theta, wl, one_sided))
    return {k: out[k] for k in ("Z", "status", "s", "points", "psi")}


def h_max_expr(theta):
    """Eq. 20 (:func:`rbtools.rover.h_max`, the generated ``h_max``) of the design."""
    return function("h_max").call({"geom": theta[0:7]})["h_max"]


# -- many designs at once -------------------------------------------------------------------
@dataclass(frozen=True)
class DesignRows:
    """N designs as the generated functions take them.

    Attributes
    ----------
    theta : (N, 10) the :data:`DESIGN_FIELDS` (m, rad, N*m, N*m/rad)
    wl : (N, 2) ``(W_b, W_w)`` (N) of the mass model
    one_sided : (N,) 1.0 for a one-sided spring
    bogie_range : (N, 2) the :data:`RANGE_COLUMNS`, each design's ``bogie_range`` (rad,
        relative to the flat pose; ``(-inf, inf)`` without stops, the default for all
        rows when not given)
    """

    theta: np.ndarray
    wl: np.ndarray
    one_sided: np.ndarray
    bogie_range: np.ndarray | None = None

    def __post_init__(self):
        n = self.theta.shape[0]
        br = self.bogie_range
        br = np.tile([-math.inf, math.inf], (n, 1)) if br is None else np.asarray(br, float)
        br = np.broadcast_to(br, (n, 2))
        if np.isnan(br).any() or not (br[:, 0] < 0).all() or not (br[:, 1] > 0).all():
            raise ValueError(
                "DesignRows.bogie_range must be (low < 0 < high) rad per row (-inf/inf for no stop)"
            )
        object.__setattr__(self, "bogie_range", np.ascontiguousarray(br))

    def __len__(self) -> int:
        return self.theta.shape[0]

    def take(self, idx) -> DesignRows:
        return DesignRows(self.theta[idx], self.wl[idx], self.one_sided[idx], self.bogie_range[idx])

    @property
    def weight(self) -> np.ndarray:
        """Half-rover weight ``W_b + 3 W_w`` (N)."""
        return self.wl[:, 0] + 3 * self.wl[:, 1]

    def h_max(self) -> np.ndarray:
        """Eq. 20 per design (m), the generated ``h_max`` (``design_flat``'s), NaN where
        ``r`` is not smaller than the bogie span."""
        h = np.ravel(evaluate_rows("design_flat", {}, _design_inputs(self), len(self))["h_max"])
        with np.errstate(invalid="ignore"):
            return np.where(h > 0, h, np.nan)


def design_rows(rovers, mass_model: asm.MassModel = asm.MASS_MODEL, **columns) -> DesignRows:
    """:class:`DesignRows` of a rover or a sequence of rovers, with optional columns
    overriding fields (``L1=array``, ``spring_preload=array``, ..., and the
    :data:`RANGE_COLUMNS` ``bogie_min=``, ``bogie_max=`` in rad; one value or N)."""
    asm.check_mass_model(mass_model)
    rs = [rovers] if isinstance(rovers, Rover) else list(rovers)
    theta = np.array([[getattr(r, f) for f in DESIGN_FIELDS] for r in rs], dtype=float)
    wl = np.array([loads(r, mass_model)[:2] for r in rs], dtype=float)
    os_ = np.array([1.0 if r.spring_one_sided else 0.0 for r in rs])
    br = np.array([joints.bogie_bounds(r.bogie_range) for r in rs], dtype=float)
    n = max([len(rs), *(np.size(v) for v in columns.values())])
    if len(rs) == 1 and n > 1:
        theta, wl, os_ = np.repeat(theta, n, 0), np.repeat(wl, n, 0), np.repeat(os_, n)
        br = np.repeat(br, n, 0)
    for name, v in columns.items():
        col = np.broadcast_to(np.asarray(v, dtype=float), n)
        if name in RANGE_COLUMNS:
            br[:, RANGE_COLUMNS.index(name)] = col
            continue
        if name not in DESIGN_FIELDS:
            raise ValueError(
                f"unknown design field {name!r}: one of {', '.join(DESIGN_FIELDS + RANGE_COLUMNS)}"
            )
        theta[:, DESIGN_FIELDS.index(name)] = col
    return DesignRows(np.ascontiguousarray(theta), np.ascontiguousarray(wl), os_, br)


def _design_inputs(rows: DesignRows) -> dict[str, np.ndarray]:
    """The row inputs ``theta``, ``wl``, ``one_sided`` of the generated design kernels."""
    return {
        "theta": np.ascontiguousarray(rows.theta, dtype=float),
        "wl": np.ascontiguousarray(rows.wl, dtype=float),
        "one_sided": np.ascontiguousarray(rows.one_sided, dtype=float).reshape(-1, 1),
    }


def _phase_data(rows: DesignRows, H: np.ndarray, direction: str):
    """Per phase (in the order of ``direction``): M (N, 4, 6), b (N, 4), valid (N,),
    inside (N,), the pose inside the design's ``bogie_range`` (its turn from the flat
    pose, :func:`rbtools.step.joints.turn` of the generated ``psi`` of both), and clear
    (N,), no link inside the step (:func:`rbtools.step.joints.link_depths`); both True
    where the pose is not valid (its own code)."""
    Hc = np.ascontiguousarray(np.broadcast_to(np.asarray(H, float), len(rows))).reshape(-1, 1)
    ins = {**_design_inputs(rows), "H": Hc}
    outs = evaluate_rows(f"design_phases_{direction}", {}, ins, len(rows))
    psi0 = np.ravel(outs["psi0"])
    lo, hi = rows.bogie_range[:, 0], rows.bogie_range[:, 1]
    d = Direction(direction)
    data = []
    for w in d.order:
        Mv, b, pts = (outs[f"{o}_{w}"] for o in ("M_eq", "b_eq", "points"))  # (N, size)
        st, psi, face = (np.ravel(outs[f"{o}_{w}"]) for o in ("status", "psi", "face_angle"))
        M = Mv.reshape(-1, 6, 4).transpose(0, 2, 1)  # stored column-major
        valid = st == 0
        inside = joints.within(joints.turn(psi, psi0), lo, hi) | ~valid
        depth = joints.link_depths(pts, "ABC".index(w), face, Hc[:, 0], rows.theta[:, 4], d.sign)
        clear = joints.clear_of_step(depth, rows.theta[:, 4]) | ~valid
        data.append((M, b, valid, inside, clear))
    return data


def phase_failures(
    rows: DesignRows, H, direction: str, f, ff, *, drives: str = asm.DRIVES
) -> np.ndarray:
    """The first phase (in the order of ``direction``) that cannot start at step height
    ``H`` (one per row), as a code: 0 none, else ``1 + 5 p + k`` for phase ``p`` and
    ``k`` the index in :data:`_KINDS` (0 pose not valid, 1 singular equilibrium, 2 grip,
    3 the bogie beyond the design's ``bogie_range``, 4 a link inside the step).
    ``f``, ``ff``: the ground's and the face's friction (one value or one per row)."""
    return _evaluate(rows, np.arange(len(rows)), H, direction, f, ff, drives, ())["code"]


#: why a phase cannot start, by the ``k`` of a :func:`phase_failures` code
_KINDS = (
    "geometry: pose unreachable",
    "singular equilibrium",
    "grip",
    joints.BOGIE_LIMIT,
    joints.INTERFERENCE,
)


def _reason(code: int, direction: str) -> str:
    if code == 0:
        return "geometry (Eq. 20)"
    p, k = divmod(code - 1, len(_KINDS))
    wheel = Direction(direction).order[p]
    return f"{wheel} pressed ({_KINDS[k]})"


def _weights(f, ff, n: int, j: int) -> np.ndarray:
    w = np.repeat(np.broadcast_to(np.asarray(f, float), n)[:, None], 3, axis=1).copy()
    w[:, j] = np.broadcast_to(np.asarray(ff, float), n)
    return w


def _evaluate(
    rows, idx, H, direction, f, ff, drives, scales=(), rtol=None, only=None, start=None
) -> dict:
    """The phases of designs ``rows[idx]`` at heights ``H`` (one per entry; ``f``,
    ``ff`` one value or one per design of ``rows``): ``code`` (n,) as
    :func:`phase_failures`, and with ``scales`` ``band`` (n, 3, len(scales)) whether
    each phase is feasible with its grips scaled by each, with ``rtol`` ``s`` (n, 3)
    each phase's :func:`grip_scale` to ``rtol`` (``inf`` where its pose is not valid or
    its equilibrium singular; with ``only`` (n, 3) bool only those phases', NaN for the
    others; ``start`` (n, 3, 2) scales known infeasible and
    feasible, as :func:`least_scale`'s).  Every row on its own: a row's answers do not
    depend on the others.  The three phases are one stack of 3 n rows."""
    idx = np.asarray(idx, dtype=np.int64)
    n = idx.size
    code = np.zeros(n, dtype=np.int64)
    band = np.zeros((n, 3, len(scales)), dtype=bool)
    s = np.full((n, 3), np.nan)
    if not n:
        return {"code": code, "band": band, "s": s}
    fr = np.broadcast_to(np.asarray(f, dtype=float), len(rows))[idx]
    ffr = np.broadcast_to(np.asarray(ff, dtype=float), len(rows))[idx]
    order = Direction(direction).order
    H = np.broadcast_to(np.asarray(H, dtype=float), n)
    data = _phase_data(rows.take(idx), H, direction)
    M = np.concatenate([dp[0] for dp in data])  # (3 n, 4, 6), phase-major
    b = np.concatenate([dp[1] for dp in data])
    valid = np.concatenate([dp[2] for dp in data])
    inside = np.concatenate([dp[3] for dp in data])
    clear = np.concatenate([dp[4] for dp in data])
    w = np.concatenate([_weights(fr, ffr, n, "ABC".index(order[p])) for p in range(3)])
    xp, Z, regular, tol = equilibrium_plane(M, b)
    live = valid & regular & inside & clear
    ok = None
    if scales:
        k = len(scales)
        rep = np.repeat(np.arange(3 * n), k)
        sw = np.tile(np.asarray(scales, dtype=float), 3 * n)[:, None] * w[rep]
        bd = (longest_chord(xp[rep], Z[rep], sw, drives, tol[rep]) >= 0).reshape(3 * n, k)
        bd &= live[:, None]
        band = bd.reshape(3, n, k).transpose(1, 0, 2)
        if 1.0 in scales:
            ok = bd[:, list(scales).index(1.0)]
    if rtol is not None:
        rs = np.arange(3 * n) if only is None else np.flatnonzero(only.T.ravel())
        st = None
        if start is not None:
            st0 = start.transpose(1, 0, 2).reshape(3 * n, 2)[rs]
            st = (st0[:, 0], st0[:, 1])
        sp = least_scale(xp[rs], Z[rs], regular[rs], tol[rs], w[rs], rtol, drives, st)
        sv = np.full(3 * n, np.nan)
        sv[rs] = np.where(live[rs] & np.isfinite(sp), sp, np.inf)
        s = sv.reshape(3, n).T.copy()
        if ok is None and rs.size == 3 * n:
            ok = sv <= 1.0  # exactly where the feasibility test says so
    if ok is None:
        ok = live & (longest_chord(xp, Z, w, drives, tol) >= 0)
    c = np.where(~regular, 2, np.where(~ok, 3, 0))
    c = np.where(~valid, 1, np.where(~inside, 4, np.where(~clear, 5, c)))
    c = c.reshape(3, n)
    for p in range(3):
        code = np.where((code == 0) & (c[p] > 0), len(_KINDS) * p + c[p], code)
    return {"code": code, "band": band, "s": s}


#: the bracketing grid of :func:`climbable_height_designs`: heights per design, evenly
#: up to Eq. 20's limit, besides the lowest height, ``h = r`` and ``r (1 -+ 1e-9)``
_GRID = 64
#: the lowest height examined (relative to h_max): the steps below it count as climbable
_H_LOW = 1e-4
#: where the face contact turns from the tyre's corner to its side: ``r (1 -+ this)``
_BREAK = 1e-9
#: the band of grip scales below and above 1 (the threshold) in which the grip scales
#: themselves are computed: a window between grid points needs a phase within it
_NEAR = 0.1
#: the grip scales' relative precision
_RTOL = 1e-9
#: how much larger than a neighbour a local maximum must be to be searched (a plateau
#: at the threshold, an optimum's, is not: the slopes bound what it hides to 2e-7)
_FLAT = 1e-7
#: heights per step of a window search, and of the bisection of a boundary
_SPLIT = 5
_SECTIONS = 7
_BLOCK = 17


def _grid(hg: np.ndarray, r: np.ndarray) -> np.ndarray:
    """(N, _GRID + 4) sorted heights: the lowest, the even grid and the breakpoints."""
    top = 1 - 1e-9
    u = np.r_[_H_LOW, np.linspace(1 / _GRID, 1, _GRID) * top]
    g = hg[:, None] * u
    br = r[:, None] * np.array([1 - _BREAK, 1.0, 1 + _BREAK])
    br = np.where((br > g[:, :1]) & (br < g[:, -1:]), br, g[:, -1:])  # else a repeat
    return np.sort(np.concatenate([g, br], axis=1), axis=1)


def _dilate(mask: np.ndarray) -> np.ndarray:
    """``mask`` or a neighbour along axis 1 (the heights)."""
    out = mask.copy()
    out[:, 1:] |= mask[:, :-1]
    out[:, :-1] |= mask[:, 1:]
    return out


def _peaks(G, val, cand, kind, hg, lowest):
    """Window searches: ``(design, phase, a, b, c, slope, value)`` for each local maximum
    of ``kind * val`` (g, m, q) at a candidate grid point (``cand`` (g, m, q)) that its
    neighbours' slopes (twice the steeper) allow to pass ``kind`` between them; the
    bracket is the neighbours, not below ``lowest`` (g,)."""
    g, m, _ = val.shape
    v = kind * val
    left = np.full_like(v, -np.inf)
    right = np.full_like(v, -np.inf)
    left[:, 1:], right[:, :-1] = v[:, :-1], v[:, 1:]
    # a neighbour not computed or not valid (+inf: the change is visible) does not bound
    left = np.where(np.isfinite(left), left, -np.inf)
    right = np.where(np.isfinite(right), right, -np.inf)
    dl = np.full((g, m), np.inf)
    dr = np.full((g, m), np.inf)
    dl[:, 1:] = G[:, 1:] - G[:, :-1]
    dr[:, :-1] = G[:, 1:] - G[:, :-1]
    with np.errstate(divide="ignore", invalid="ignore", over="ignore"):
        sl = np.where(np.isfinite(left) & (dl > 0)[:, :, None], (v - left) / dl[:, :, None], 0)
        sr = np.where(np.isfinite(right) & (dr > 0)[:, :, None], (v - right) / dr[:, :, None], 0)
    slope = 2 * np.maximum(np.abs(sl), np.abs(sr)) + (1e-3 / hg)[:, None, None]
    width = np.where(np.isfinite(dl), dl, 0) + np.where(np.isfinite(dr), dr, 0)
    fl, fr = np.isfinite(left), np.isfinite(right)
    peak = cand & np.isfinite(v) & (v >= left) & (v >= right) & (fl | fr)
    peak &= (fl & (v > left + _FLAT)) | (fr & (v > right + _FLAT))  # not a plateau
    with np.errstate(invalid="ignore"):
        peak &= v + slope * width[:, :, None] >= kind
    out = []
    for i, k, p in zip(*np.nonzero(peak)):
        a = max(G[i, k - 1] if k > 0 else G[i, k], lowest[i])
        c = G[i, k + 1] if k + 1 < m else G[i, k]
        if c - a > 0 and a <= G[i, k]:
            out.append((i, p, a, G[i, k], c, slope[i, k, p], v[i, k, p]))
    return out


def _search(rows, good, tasks, kind, d, f, ff, drives, tol):
    """Searches of the brackets ``tasks`` (see :func:`_peaks`; phase -1: the largest
    over the phases) for a height whose feasibility differs from the grid's (``kind``
    1: the phase fails; -1: every phase can start): each step evaluates
    :data:`_SPLIT` heights evenly inside the bracket and keeps the best one's
    neighbours (a third of the bracket); stops when one is found, when the slope rules
    one out (also where it cannot change the scale by more than :data:`_FLAT`), or at
    ``tol / 16``.  Returns ``[(design, h, code)]`` of every height
    evaluated."""
    if not tasks:
        return []
    T = np.array(tasks, dtype=float)
    des, ph = T[:, 0].astype(np.int64), T[:, 1].astype(np.int64)
    a, b, c, L, vb = (T[:, i].copy() for i in range(2, 7))
    act = np.ones(len(tasks), dtype=bool)
    out = []
    q = _SPLIT
    for _ in range(60):
        act &= (vb + L * (c - a) >= kind) & (L * (c - a) > _FLAT) & (c - a > tol / 16)
        sel = np.flatnonzero(act)
        if not sel.size:
            break
        u = np.arange(1, q + 1) / (q + 1)
        x = a[sel, None] + u * (c[sel] - a[sel])[:, None]  # (t, q)
        rep = np.repeat(sel, q)
        mask = (ph[rep, None] == np.arange(3)) | (ph[rep, None] < 0)
        ev = _evaluate(rows, good[des[rep]], x.ravel(), d, f, ff, drives, (), _RTOL, mask)
        out += list(zip(des[rep].tolist(), x.ravel().tolist(), ev["code"].tolist()))
        s3 = np.nan_to_num(ev["s"], nan=-np.inf)
        if kind > 0:
            vx = s3[np.arange(rep.size), ph[rep]].reshape(-1, q)
            hit = (vx > 1.0).any(axis=1)
        else:
            vx = -s3.max(axis=1).reshape(-1, q)
            hit = (ev["code"] == 0).reshape(-1, q).any(axis=1)
        act[sel[hit]] = False
        # the best of the old point and the new ones, and its neighbours
        allx = np.concatenate([a[sel, None], x, c[sel, None]], axis=1)
        j = np.argmax(vx, axis=1)
        better = vx[np.arange(sel.size), j] > vb[sel]
        jb = np.where(better, j + 1, 0)
        bx = np.where(better, allx[np.arange(sel.size), jb], b[sel])
        # the old best sits between two of the new points (or at an end)
        k_old = np.clip(np.searchsorted(u, (b[sel] - a[sel]) / np.where(c[sel] > a[sel],
                        c[sel] - a[sel], 1.0)), 0, q)  # fmt: skip
        lo_i = np.where(better, jb - 1, k_old)
        hi_i = np.where(better, jb + 1, k_old + 1)
        a[sel] = np.minimum(allx[np.arange(sel.size), lo_i], bx)
        c[sel] = np.maximum(allx[np.arange(sel.size), hi_i], bx)
        b[sel] = bx
        vb[sel] = np.where(better, vx[np.arange(sel.size), j], vb[sel])
    return out


@dataclass(frozen=True)
class _Climb:
    """What the steps of :func:`_climb` share: the designs with a finite Eq. 20
    (``good``, indices into ``rows``; ``hg`` their h_max), their bracketing grid ``G``
    (g, m), the frictions ``f``, ``ff`` (one per row of ``rows``), the direction ``d``,
    the drive mode, the boundaries' precision ``tol`` (m) and whether every interval is
    wanted (``want``)."""

    rows: DesignRows
    good: np.ndarray
    hg: np.ndarray
    G: np.ndarray
    f: np.ndarray
    ff: np.ndarray
    d: str
    drives: str
    tol: float
    want: bool

    def evaluate(self, designs, H, *args) -> dict:
        """:func:`_evaluate` of the designs ``good[designs]`` at the heights ``H``."""
        rows, good = self.rows, self.good
        return _evaluate(rows, good[designs], H, self.d, self.f, self.ff, self.drives, *args)

    def search(self, tasks, kind: int) -> list:
        """:func:`_search` of the brackets ``tasks``."""
        d, f, ff, drives = self.d, self.f, self.ff, self.drives
        return _search(self.rows, self.good, tasks, kind, d, f, ff, drives, self.tol)


def _bands(bd: np.ndarray, want: bool) -> np.ndarray:
    """The grid's bands from the feasibility at the scales ``1 -+ _NEAR`` (and 1): -2
    feasible far below the threshold, -1 feasible near it, 1 infeasible near it, 2
    infeasible far above it (only told apart from 1 with ``want``)."""
    far_not = ~bd[..., 2] if want else np.ones(bd.shape[:3], dtype=bool)
    return np.where(bd[..., 0], -2, np.where(bd[..., 1], -1, np.where(far_not, 2, 1)))


def _grid_codes(c: _Climb) -> tuple[np.ndarray, np.ndarray]:
    """Step 1: the failure code (-1 not evaluated) and the band (:func:`_bands`) of
    each phase at every grid height, in blocks of heights; for the height alone a
    design leaves after its first failure (what is above cannot lower the answer)."""
    g, m = c.G.shape
    scales = (1 - _NEAR, 1.0, 1 + _NEAR) if c.want else (1 - _NEAR, 1.0)
    code = np.full((g, m), -1, dtype=np.int64)
    band = np.zeros((g, m, 3), dtype=np.int8)
    todo = np.arange(g)
    step = m if c.want else max(_BLOCK, -(-4096 // g))  # (not the answers)
    for k0 in range(0, m, step):
        if not todo.size:
            break
        ks = np.arange(k0, min(m, k0 + step))
        ev = c.evaluate(np.repeat(todo, ks.size), c.G[todo][:, ks].ravel(), scales)
        code[todo[:, None], ks] = ev["code"].reshape(todo.size, ks.size)
        bd = ev["band"].reshape(todo.size, ks.size, 3, len(scales))
        band[todo[:, None], ks] = _bands(bd, c.want)
        if not c.want:
            todo = todo[(code[todo][:, ks] == 0).all(axis=1)]
    return code, band


def _near_scales(c: _Climb, code: np.ndarray, band: np.ndarray):
    """Step 2: the grip scales near the threshold and at the neighbours, phase by
    phase: for the height where a phase is near below it (up to the first failure), for
    the intervals anywhere.  Returns ``first_bad`` (g,) the first failing grid index
    (m where none), ``need_h`` and ``need`` (g, m, 3) where the scales are wanted for the
    height and at all, and ``S`` (g, m, 3) the scales (NaN where not computed)."""
    g, m = code.shape
    seen3 = (code >= 0)[:, :, None]
    first_bad = np.where((code > 0).any(axis=1), np.argmax(code > 0, axis=1), m)
    below3 = (np.arange(m)[None, :] <= first_bad[:, None])[:, :, None]
    need_h = _dilate((band == -1) & below3) & below3 & seen3
    need = need_h
    if c.want:
        need = need_h | (_dilate((np.abs(band) == 1) & seen3) & seen3)
    S = np.full((g, m, 3), np.nan)
    ii, kk = np.nonzero(need.any(axis=2))
    if ii.size:
        bk = band[ii, kk]  # what the grid knows (the same in both modes)
        known_bad = np.where(bk == -2, 0.0, np.where(bk == -1, 1 - _NEAR, 1.0))
        known_ok = np.where(bk == -2, 1 - _NEAR, np.where(bk == -1, 1.0, np.inf))
        start = np.stack([known_bad, known_ok], axis=2)
        S[ii, kk] = c.evaluate(ii, c.G[ii, kk], (), _RTOL, need[ii, kk], start)["s"]
    return first_bad, need_h, need, S


def _windows(c: _Climb, band, first_bad, need_h, need, S) -> list[list[tuple[float, int]]]:
    """Step 3: the window searches between the grid points.  For the height: a local
    maximum of a phase's grip scale below 1 (the phase may fail between the neighbours)
    below the first failure; for the intervals also those above it and local minima of
    the largest scale above 1 (every phase may start between them), bracketed above it.
    Returns per design the ``(height, code)`` of every height the searches evaluated."""
    g, m, _ = band.shape
    G, hg = c.G, c.hg
    lo_h = (np.arange(m)[None, :] < first_bad[:, None])[:, :, None]
    Sh = np.where(need_h, S, np.nan)
    found = c.search(_peaks(G, Sh, (band == -1) & lo_h, 1, hg, np.zeros(g)), 1)
    if c.want:
        G_fb = G[np.arange(g), np.minimum(first_bad, m - 1)]
        up = (band == -1) & ~lo_h & need
        found += c.search(_peaks(G, S, up, 1, hg, G_fb), 1)
        # the largest scale of the phases that fail (far: +inf; none computed: NaN)
        fail = np.where(band == 2, np.inf, np.where(band > 0, S, -np.inf))
        big = fail.max(axis=2, keepdims=True)
        big = np.where(np.isneginf(big), np.nan, big)
        low = ((band > 0).any(axis=2) & (band < 2).all(axis=2))[:, :, None]
        found += c.search(_peaks(G, big, low, -1, hg, G_fb), -1)
    extra = [[] for _ in range(g)]
    for i, h, cd in found:
        extra[i].append((h, cd))
    return extra


def _changes(c: _Climb, code: np.ndarray, extra):
    """Step 4's brackets: per design the heights evaluated and their codes, sorted
    (``pts``), and the brackets between neighbours whose feasibility differs (for the
    height alone only the first): ``(design, left index, lo, hi, ok at lo, code at the
    failing end)``."""
    pts, brackets = [], []
    for i in range(code.shape[0]):
        ks = np.flatnonzero(code[i] >= 0)
        h = np.r_[c.G[i, ks], [e[0] for e in extra[i]]]
        cd = np.r_[code[i, ks], [e[1] for e in extra[i]]].astype(np.int64)
        o = np.argsort(h, kind="stable")
        h, cd = h[o], cd[o]
        pts.append((h, cd))
        ok = cd == 0
        ch = np.flatnonzero(ok[1:] != ok[:-1])
        if not c.want:
            ch = ch[:1] if ok[0] else ch[:0]
        for k in ch:
            brackets.append((i, k, h[k], h[k + 1], ok[k], cd[k + 1] if ok[k] else cd[k]))
    return pts, brackets


def _bisect(c: _Climb, brackets) -> dict:
    """Step 4: each bracket of :func:`_changes` narrowed to ``tol`` by bisection in
    eighths (:data:`_SECTIONS` heights per step).  Returns ``{(design, left index):
    (lo, hi, code of the failure)}``."""
    if not brackets:
        return {}
    bi = np.array([t[0] for t in brackets])
    lo = np.array([t[2] for t in brackets], dtype=float)
    hi = np.array([t[3] for t in brackets], dtype=float)
    okl = np.array([t[4] for t in brackets], dtype=bool)
    bc = np.array([t[5] for t in brackets], dtype=np.int64)
    q = _SECTIONS
    u = np.arange(1, q + 1) / (q + 1)
    while True:
        go = np.flatnonzero(hi - lo > c.tol)
        if not go.size:
            break
        x = lo[go, None] + u * (hi[go] - lo[go])[:, None]  # (t, q)
        cm = c.evaluate(np.repeat(bi[go], q), x.ravel())["code"].reshape(-1, q)
        like = (cm == 0) == okl[go, None]  # like the low end
        # the first point unlike the low end (q where none is)
        j = np.where(like.all(axis=1), q, np.argmax(~like, axis=1))
        t = np.arange(go.size)
        j_lo, j_hi = np.maximum(j - 1, 0), np.minimum(j, q - 1)
        new_lo = np.where(j > 0, x[t, j_lo], lo[go])
        new_hi = np.where(j < q, x[t, j_hi], hi[go])
        fail_ok = np.where(j < q, cm[t, j_hi], 0)  # the low end feasible
        fail_not = np.where(j > 0, cm[t, j_lo], 0)
        fail = np.where(okl[go], fail_ok, fail_not)
        bc[go] = np.where(fail != 0, fail, bc[go])
        lo[go], hi[go] = new_lo, new_hi
    return {(t[0], t[1]): (lo[k], hi[k], bc[k]) for k, t in enumerate(brackets)}


def _intervals(i: int, h: np.ndarray, ok: np.ndarray, bounds: dict) -> list[tuple[float, float]]:
    """Step 5: the feasible intervals of design ``i`` from its sorted heights ``h``,
    their feasibility ``ok`` and the boundaries of :func:`_bisect`."""
    out: list[tuple[float, float]] = []
    start = 0.0 if ok[0] else None
    for k in np.flatnonzero(ok[1:] != ok[:-1]):
        if (i, k) not in bounds:  # the height alone: nothing above the first
            break
        blo, bhi, _ = bounds[(i, k)]
        if ok[k]:
            out.append((start, float(blo)))
            start = None
        else:
            start = float(bhi)
    if start is not None:  # feasible up to the last height (Eq. 20)
        out.append((start, float(h[-1])))
    return out


def _climb(rows, f, ff, d: str, drives: str, tol: float, want_intervals: bool):
    """The climbable heights of N designs: see :func:`climbable_height_designs`.

    The height (the first interval's end) is computed from the same values in both
    modes (``want_intervals`` or not): the grid up to its first failure, the window
    searches below it and the bisection of the first change; the rest (every other
    interval) only adds heights above the first failing grid point."""
    n = len(rows)
    hg_all = rows.h_max()
    good = np.flatnonzero(np.isfinite(hg_all))
    height = np.full(n, np.nan)
    code_out = np.zeros(n, dtype=np.int64)
    intervals: list[list[tuple[float, float]]] = [[] for _ in range(n)]
    if not good.size:
        return height, code_out, intervals
    hg = hg_all[good]
    G = _grid(hg, rows.theta[good, 4])  # (g, m)
    c = _Climb(rows, good, hg, G, f, ff, d, drives, tol, want_intervals)
    code, band = _grid_codes(c)
    first_bad, need_h, need, S = _near_scales(c, code, band)
    extra = _windows(c, band, first_bad, need_h, need, S)
    pts, brackets = _changes(c, code, extra)
    bounds = _bisect(c, brackets)
    for i, (h, cd) in enumerate(pts):
        ok = cd == 0
        D = good[i]
        intervals[D] = _intervals(i, h, ok, bounds)
        if ok[0]:
            first = np.flatnonzero(ok[1:] != ok[:-1])
            height[D] = intervals[D][0][1]
            code_out[D] = bounds[(i, first[0])][2] if first.size else 0
        else:
            height[D] = 0.0
            code_out[D] = cd[0]
    return height, code_out, intervals


def _check_tol(tol) -> float:
    try:
        t = float(tol)
    except (TypeError, ValueError):
        raise ValueError(f"tol must be a number > 0 (m), got {tol!r}") from None
    if not (math.isfinite(t) and t > 0):
        raise ValueError(f"tol must be finite and > 0 (m), got {tol!r}")
    return t


def climbable_height_designs(
    rows: DesignRows,
    friction,
    *,
    face_friction=None,
    direction: Direction | str = asm.DIRECTION,
    n_scan: int | None = None,
    tol: float = 1e-5,
    drives: str = asm.DRIVES,
    with_intervals: bool = False,
):
    """:func:`rbtools.climbable_height` of N designs at once (rows = designs; a scalar
    call is one row of this).

    Each phase can start at step height ``h`` where its :func:`phase_margins` (the
    friction minus the least friction it needs, :func:`min_friction_designs`'s) is
    >= 0.  The margin is a function of ``h`` with known breakpoints, so the feasible
    heights are found from its structure instead of a scan:

    1. a bracketing grid per design: the lowest height ``1e-4 h_max``, 64 heights evenly
       up to Eq. 20's ``h_max (1 - 1e-9)``, and the breakpoint ``h = r`` (where the face
       contact turns from the tyre's corner on the edge to its side on the face) with
       ``r (1 -+ 1e-9)``, where the narrow windows sit; each phase's feasibility there,
       and whether its grip scale is within 10 % of the threshold;
    2. near the threshold, the grip scales themselves (:func:`grip_scale`, 1e-8): a
       local maximum of a phase's scale below 1 whose neighbours' slopes allow it to
       pass 1 between them (an active-set change of the linear programme, a kink) is
       searched by golden section until a failing height is found or the slopes rule
       it out (and, for the intervals, a local minimum above 1 for a feasible window);
    3. between neighbouring heights whose feasibility differs (a phase's grip, its pose
       becoming unreachable or a wheel on top no longer past the edge, Eq. 20), the
       boundary by bisection on the margin's sign to ``tol`` (m).

    ``friction``, ``face_friction``: one value or one per row.  ``n_scan`` is ignored
    (a ``DeprecationWarning``): there is no scan.  ``drives``: "propel" (default) or
    "brake" (:data:`rbtools.assumptions.DRIVE_MODES`).

    Returns
    -------
    height : (N,) m, the highest step such that every step up to it can be started
        (NaN where Eq. 20 has no limit: ``r`` >= the bogie span)
    limited_by : (N,) str, as :class:`rbtools.step.limits.ClimbableHeight`
    h_max : (N,) m
    intervals : list of N lists of ``(low, high)`` (m), with ``with_intervals``: every
        feasible interval of heights (the first from 0 when the lowest height is
        feasible), each end within ``tol`` of the boundary on its feasible side
    """
    if n_scan is not None:
        warnings.warn(
            "climbable_height: n_scan is ignored (the heights are no longer scanned)",
            DeprecationWarning,
            stacklevel=2,
        )
    t = _check_tol(tol)
    check_drives(drives)
    d = Direction.of(direction).value
    n = len(rows)
    f = np.broadcast_to(np.asarray(friction, dtype=float), n).copy()
    ff = f if face_friction is None else np.broadcast_to(np.asarray(face_friction, float), n)
    height, code, iv = _climb(rows, f, ff, d, drives, t, bool(with_intervals))
    limited = np.array([_reason(int(c), d) for c in code], dtype=object)
    if with_intervals:
        return height, limited, rows.h_max(), iv
    return height, limited, rows.h_max()


def phase_grip_scales(
    rows: DesignRows,
    H,
    direction: str,
    f,
    ff,
    *,
    drives: str = asm.DRIVES,
    rtol: float = 1e-11,
) -> np.ndarray:
    """(N, 3) :func:`grip_scale` of each phase (in the order of ``direction``) at step
    height ``H`` with the ground's ``f`` and the face's ``ff`` (one value or one per
    row): ``<= 1`` where the phase can start, ``inf`` where its pose is not valid."""
    check_drives(drives)
    n = len(rows)
    H = np.broadcast_to(np.asarray(H, dtype=float), n)
    return _evaluate(rows, np.arange(n), H, direction, f, ff, drives, (), rtol)["s"]


def phase_margins(
    rows: DesignRows,
    H,
    direction: str,
    f,
    ff=None,
    *,
    drives: str = asm.DRIVES,
    rtol: float = 1e-11,
) -> np.ndarray:
    """(N, 3) the margin function of each phase (in the order of ``direction``) at step
    height ``H``: ``f (1 - s)`` with ``s`` its :func:`phase_grip_scales`, ``-inf`` where
    its pose is not valid; with the face's friction the ground's (``ff`` None) this is
    ``f`` minus the least friction the phase needs (:func:`min_friction_designs`).  The
    phase can start where it is >= 0, and :func:`climbable_height_designs` finds the
    heights where it changes sign."""
    fr = np.broadcast_to(np.asarray(f, dtype=float), len(rows))
    s = phase_grip_scales(rows, H, direction, fr, fr if ff is None else ff, drives=drives,
                          rtol=rtol)  # fmt: skip
    with np.errstate(invalid="ignore"):
        return np.where(np.isinf(s), -np.inf, fr[:, None] * (1.0 - s))


def min_friction_designs(
    rows: DesignRows,
    step_height,
    *,
    direction: Direction | str = asm.DIRECTION,
    rtol: float = 1e-11,
    drives: str = asm.DRIVES,
) -> tuple[np.ndarray, np.ndarray]:
    """:func:`rbtools.min_friction` of N designs at once (the friction, ground and face
    alike, that every phase needs at ``step_height``, m, one value or one per row).

    Returns ``(friction, phases)``: (N,) the largest over the phases, NaN where a
    phase's pose is not valid, lies beyond the design's limits (``bogie_range``, a link
    inside the step: docs/model.md, "Joint limits") or no equilibrium keeps every wheel
    loaded; (N, 3) each phase's, in the order of ``direction``.
    """
    check_drives(drives)
    d = Direction.of(direction).value
    n = len(rows)
    H = np.broadcast_to(np.asarray(step_height, dtype=float), n).copy()
    out = np.full((n, 3), np.nan)
    for p, (M, b, valid, inside, clear) in enumerate(_phase_data(rows, H, d)):
        rho = grip_scale(M, b, np.ones((n, 3)), rtol, drives=drives)
        rho[~valid | ~inside | ~clear] = np.nan
        out[:, p] = rho
    worst = np.where(np.isnan(out).any(axis=1), np.nan, out.max(axis=1, initial=-math.inf))
    return worst, out


def flat_loads_designs(rows: DesignRows) -> tuple[np.ndarray, np.ndarray, np.ndarray]:
    """Vertical reactions on flat ground (N, 3), the load disparity
    ``max_i |R_i - W/3| / (W/3)`` (N,) and a validity mask (N,) (the flat pose exists
    and no wheel lifts off) of N designs, line "contact", with each design's preload."""
    out = evaluate_rows("design_flat", {}, _design_inputs(rows), len(rows))
    Z, st = out["Z"], np.ravel(out["status"])
    W3 = rows.weight / 3
    disparity = np.abs(Z - W3[:, None]).max(axis=1) / W3
    valid = st == 0
    return Z, disparity, valid

"""The step phases and the flat-ground loads as functions of the whole design, for the
design optimiser (:mod:`rbtools.design.optimise`) and the design sweeps
(:mod:`rbtools.design.sweep`).

The rover's parameters that the generated functions take as inputs are collected in one
vector ``theta`` (:data:`DESIGN_FIELDS`: the geometry, the payload eccentricity and the
spring), the weights in ``wl = (W_b, W_w)`` (N; :func:`rbtools.statics.loads`).  The
same compositions of the generated functions serve two purposes:

* :func:`phase_model` and :func:`flat_model` call the loaded generated CasADi functions
  (``step_phase_<wheel>_<direction>`` with its hoisted ``_consts``, ``pose``,
  ``reactions_rows_contact``) on symbols, so that :mod:`rbtools.design.optimise` gets exact
  derivatives of every quantity with respect to the design;
* :func:`climbable_height_designs`, :func:`min_friction_designs` and
  :func:`flat_loads_designs` evaluate them numerically over many *designs* at once (one
  row per design, every input a row input: the batch API of :mod:`rbtools.step.phase` takes
  one rover per call), with the same answers as :func:`rbtools.climbable_height`,
  :func:`rbtools.min_friction` and the flat-ground reactions of each design.

The feasibility of a phase (contact forces ``x = (N_A, N_B, N_C, T_A, T_B, T_C)`` with
``M_eq x = b_eq``, ``N >= 0`` and ``|T_i| <= w_i N_i``) is decided exactly as
:mod:`rbtools.step.limits` does, by the vertices of the two-dimensional polygon of the
equilibria, for all rows at once.

Units: SI (m, N, N*m, rad).
"""

from __future__ import annotations

import functools
import itertools
import math
import threading
from dataclasses import dataclass

import casadi as ca
import numpy as np

from rbtools import assumptions as asm
from rbtools.kernels.runtime import function, manifest, step_geometry
from rbtools.rover import Rover
from rbtools.statics import loads
from rbtools.step.phase import Direction

__all__ = [
    "DESIGN_FIELDS",
    "DesignRows",
    "climbable_height_designs",
    "design_rows",
    "feasible",
    "flat_loads_designs",
    "flat_model",
    "min_friction_designs",
    "grip_scale",
    "phase_failures",
    "phase_grip_scales",
    "phase_model",
]

#: the Rover fields that are inputs of the generated functions, in the order of ``theta``
DESIGN_FIELDS = ("L1", "L2", "L3", "L4", "r", "gamma", "beta", "e", "spring_preload", "spring_k")

_PAIRS = np.array(list(itertools.combinations(range(9), 2)))
#: heights per block of the scan of :func:`climbable_height_designs`
_SCAN_BLOCK = 8


# -- the model on symbols -------------------------------------------------------------------
def _inputs(theta, wl, one_sided):
    geom = theta[0:7]
    lds = ca.vertcat(wl[0], wl[1], theta[7])
    return geom, lds, theta[8], theta[9], one_sided


def phase_model(wheel: str, direction: str, theta, wl, one_sided, H) -> dict:
    """Wheel ``wheel`` pressed against a step of height ``H`` (travel ``direction``),
    as expressions of the design (CasADi MX or SX, or numbers).

    Returns a dict: ``M`` (4x6) and ``b`` (4) the general equilibrium ``M x = b``
    (tangential forces in the travel frame) from the generated
    ``step_phase_<wheel>_<direction>`` kernel, as are ``status`` its status bits, ``s``
    (2) the loop-closure ratios ``(s4, s5)`` (reachable where ``|s| <= 1``, Eqs. 6-7),
    ``gaps`` (one per wheel on top, m) how far each wheel said to be on top stands past
    the edge of the face (``>= 0`` where it does, ``derive/step.py::past_edge``) and
    ``face_angle``; ``on_top`` the wheels on top.
    """
    geom, lds, M0, k, os_ = _inputs(theta, wl, one_sided)
    name = f"step_phase_{wheel}_{direction}"
    spring = ca.vertcat(k, os_)
    consts = manifest()["functions"][name]["consts"]
    c = function(consts).call({"geom": geom, "loads": lds, "spring": spring})["c"]
    out = function(name).call(
        {"c": c, "geom": geom, "loads": lds, "spring": spring, "H": H, "M_k0": M0}
    )
    top = tuple(step_geometry()["on_top"][direction][wheel])
    return {
        "M": ca.reshape(out["M_eq"], 4, 6),
        "b": out["b_eq"],
        "status": out["status"],
        "s": out["s"],
        "gaps": [out["edge_gap"][i] for i in range(len(top))],
        "face_angle": out["face_angle"],
        "on_top": top,
    }


def flat_model(theta, wl, one_sided) -> dict:
    """Standing on flat ground: ``Z`` (3) the vertical reactions (N, line "contact",
    the spring moment the preload) and ``status`` from the generated
    ``reactions_rows_contact``; ``s`` (2) the loop-closure ratios of the flat pose and
    ``points`` (10) its points A, B, C, D, E as (x, z) (m, wheel A's centre at x = 0, the
    ground at z = 0), both from the generated ``pose``."""
    geom, lds, M0, k, os_ = _inputs(theta, wl, one_sided)
    name = "reactions_rows_contact"
    spring = ca.vertcat(M0, k, os_)
    consts = manifest()["functions"][name]["consts"]
    c = function(consts).call({"geom": geom, "loads": lds, "spring": spring})["c"]
    z3 = ca.DM.zeros(3)
    out = function(name).call(
        {"c": c, "geom": geom, "h": z3, "alpha": z3, "loads": lds, "spring": spring}
    )
    pose = function("pose").call({"geom": geom, "h": z3, "alpha": z3})
    return {"Z": out["Z"], "status": out["status"], "s": pose["s"], "points": pose["points"]}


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
    """

    theta: np.ndarray
    wl: np.ndarray
    one_sided: np.ndarray

    def __len__(self) -> int:
        return self.theta.shape[0]

    def take(self, idx) -> DesignRows:
        return DesignRows(self.theta[idx], self.wl[idx], self.one_sided[idx])

    @property
    def weight(self) -> np.ndarray:
        """Half-rover weight ``W_b + 3 W_w`` (N)."""
        return self.wl[:, 0] + 3 * self.wl[:, 1]

    def h_max(self) -> np.ndarray:
        """Eq. 20 per design (m), NaN where ``r`` is not smaller than the bogie span."""
        L1, L2, r, g = (self.theta[:, i] for i in (0, 1, 4, 5))
        p = np.sqrt(L1**2 + L2**2 - 2 * L1 * L2 * np.cos(g))
        with np.errstate(invalid="ignore"):
            return np.where(r < p, p * np.cos(np.arcsin(np.minimum(r / p, 1.0))), np.nan)


def design_rows(rovers, mass_model: asm.MassModel = asm.MASS_MODEL, **columns) -> DesignRows:
    """:class:`DesignRows` of a rover or a sequence of rovers, with optional columns
    overriding fields (``L1=array``, ``spring_preload=array``, ...; one value or N)."""
    asm.check_mass_model(mass_model)
    rs = [rovers] if isinstance(rovers, Rover) else list(rovers)
    theta = np.array([[getattr(r, f) for f in DESIGN_FIELDS] for r in rs], dtype=float)
    wl = np.array([loads(r, mass_model)[:2] for r in rs], dtype=float)
    os_ = np.array([1.0 if r.spring_one_sided else 0.0 for r in rs])
    n = max([len(rs), *(np.size(v) for v in columns.values())])
    if len(rs) == 1 and n > 1:
        theta, wl, os_ = np.repeat(theta, n, 0), np.repeat(wl, n, 0), np.repeat(os_, n)
    for name, v in columns.items():
        if name not in DESIGN_FIELDS:
            raise ValueError(f"unknown design field {name!r}: one of {', '.join(DESIGN_FIELDS)}")
        theta[:, DESIGN_FIELDS.index(name)] = np.broadcast_to(np.asarray(v, dtype=float), n)
    return DesignRows(np.ascontiguousarray(theta), np.ascontiguousarray(wl), os_)


_build_lock = threading.RLock()


@functools.cache
def _rows_function(kind: str, direction: str) -> ca.Function:
    """The numeric row function (expanded to SX: no MX overhead per row)."""
    theta, wl, os_, H = ca.MX.sym("theta", 10), ca.MX.sym("wl", 2), ca.MX.sym("os"), ca.MX.sym("H")
    if kind == "phases":
        outs = []
        for wheel in Direction(direction).order:
            ph = phase_model(wheel, direction, theta, wl, os_, H)
            outs += [ca.vec(ph["M"]), ph["b"], ph["status"]]
        f = ca.Function(f"design_phases_{direction}", [theta, wl, os_, H], outs)
    else:
        fl = flat_model(theta, wl, os_)
        f = ca.Function("design_flat", [theta, wl, os_], [fl["Z"], fl["status"]])
    return f.expand()


@functools.cache
def _mapped(kind: str, direction: str, n: int) -> ca.Function:
    return _rows_function(kind, direction).map(n, "serial")


def _call_rows(kind: str, direction: str, args: list[np.ndarray]) -> list[np.ndarray]:
    """Evaluate the row function on N rows (``args``: one (N, k) array per input) in
    chunks of at most 4096 rows; returns one (N, m) array per output."""
    n = args[0].shape[0]
    with _build_lock:
        f = _rows_function(kind, direction)
    outs = [np.empty((n, f.size1_out(i))) for i in range(f.n_out())]
    k = 0
    while k < n:
        size = min(4096, 1 << max(0, (n - k - 1).bit_length()))
        m = min(size, n - k)
        with _build_lock:
            fm = _mapped(kind, direction, size)
        chunk = []
        for a in args:
            c = np.zeros((size, a.shape[1]))
            c[:m] = a[k : k + m]
            c[m:] = a[k]  # padding rows: a copy of a real one
            chunk.append(c.T)
        res = fm.call(chunk)
        for o, r in zip(outs, res):
            o[k : k + m] = np.asarray(r).T[:m]
        k += m
    return outs


def _phase_data(rows: DesignRows, H: np.ndarray, direction: str):
    """Per phase (in the order of ``direction``): M (N, 4, 6), b (N, 4), valid (N,)."""
    args = [rows.theta, rows.wl, rows.one_sided[:, None], np.asarray(H, float).reshape(-1, 1)]
    outs = _call_rows("phases", direction, args)
    data = []
    for p in range(3):
        Mv, b, st = outs[3 * p : 3 * p + 3]
        M = Mv.reshape(-1, 6, 4).transpose(0, 2, 1)  # stored column-major
        data.append((M, b, st[:, 0] == 0))
    return data


def feasible(M: np.ndarray, b: np.ndarray, w: np.ndarray, with_forces: bool = False):
    """For N rows: is there ``x`` with ``M x = b``, ``N_i >= 0``, ``|T_i| <= w_i N_i``?

    ``M`` (N, 4, 6), ``b`` (N, 4), ``w`` (N, 3).  Returns ``(ok, regular)``: ``ok``
    where such forces exist, ``regular`` where the equilibrium has full rank (a rank
    deficient row is not ``ok``); with ``with_forces`` also ``x`` (N, 6), the forces at
    the candidate that satisfies the constraints best.  The equilibria form the plane
    ``x = x_p + Z y``; the constraints are half-planes in ``y``, decided at the vertices
    of their intersection (and the feet of the perpendiculars from the origin, and the
    origin: a region without vertices), one 2-D feasibility problem per row.
    """
    n = M.shape[0]
    fin = np.isfinite(M).all(axis=(1, 2)) & np.isfinite(b).all(axis=1)
    Ms = np.where(fin[:, None, None], M, np.eye(4, 6))
    bs = np.where(fin[:, None], b, 0.0)
    u, s, vt = np.linalg.svd(Ms)
    regular = fin & (s[:, 3] > 1e-12 * s[:, 0])
    s = np.where(regular[:, None], s, 1.0)
    ub = np.matmul(u.transpose(0, 2, 1), bs[:, :, None])[:, :, 0] / s
    xp = np.matmul(vt[:, :4].transpose(0, 2, 1), ub[:, :, None])[:, :, 0]
    Z = vt[:, 4:].transpose(0, 2, 1)  # (N, 6, 2)
    aN, cN, aT, cT = Z[:, :3], xp[:, :3], Z[:, 3:], xp[:, 3:]
    rw = w[:, :, None]
    a = np.concatenate([aN, rw * aN - aT, rw * aN + aT], axis=1)  # (N, 9, 2)
    c = np.concatenate([cN, w * cN - cT, w * cN + cT], axis=1)
    nrm = np.linalg.norm(a, axis=2)
    nrm[nrm == 0] = 1.0
    a, c = a / nrm[:, :, None], c / nrm
    p, q = _PAIRS[:, 0], _PAIRS[:, 1]
    det = a[:, p, 0] * a[:, q, 1] - a[:, p, 1] * a[:, q, 0]
    okd = np.abs(det) > 1e-14
    det = np.where(okd, det, 1.0)
    yv = np.stack(
        [
            (-c[:, p] * a[:, q, 1] + c[:, q] * a[:, p, 1]) / det,
            (-a[:, p, 0] * c[:, q] + a[:, q, 0] * c[:, p]) / det,
        ],
        axis=2,
    )  # (N, 36, 2)
    feet = -c[:, :, None] * a  # (N, 9, 2)
    y = np.concatenate([yv, feet, np.zeros((n, 1, 2))], axis=1)
    use = np.concatenate([okd, np.ones((n, 10), dtype=bool)], axis=1)
    slack = np.matmul(y, a.transpose(0, 2, 1)) + c[:, None, :]
    worst = np.where(use, slack.min(axis=2), -np.inf)
    tol = 1e-11 * np.maximum(1.0, np.abs(bs).max(axis=1))
    ok = regular & (worst.max(axis=1) >= -tol)
    if not with_forces:
        return ok, regular
    yb = y[np.arange(n), np.argmax(worst, axis=1)]  # (N, 2)
    x = xp + np.matmul(Z, yb[:, :, None])[:, :, 0]
    return ok, regular, x


def phase_failures(rows: DesignRows, H, direction: str, f, ff) -> np.ndarray:
    """The first phase (in the order of ``direction``) that cannot start at step height
    ``H`` (one per row), as a code: 0 none, else ``1 + 3 p + k`` for phase ``p`` and
    ``k`` = 0 pose not valid, 1 singular equilibrium, 2 grip.  ``f``, ``ff``: the
    ground's and the face's friction (one value or one per row)."""
    why = np.zeros(len(rows), dtype=np.int64)
    for p, (M, b, valid) in enumerate(_phase_data(rows, H, direction)):
        w = np.repeat(np.asarray(f, float).reshape(-1, 1), 3, axis=1) * np.ones((len(rows), 3))
        j = "ABC".index(Direction(direction).order[p])
        w[:, j] = ff
        todo = np.flatnonzero(why == 0)  # a row keeps its first failure: only the others
        if not todo.size:
            break
        ok, regular = feasible(M[todo], b[todo], w[todo])
        v = valid[todo]
        code = np.where(~v, 1, np.where(~regular, 2, np.where(~ok, 3, 0)))
        why[todo] = np.where(code > 0, 3 * p + code, 0)
    return why


def _reason(code: int, direction: str) -> str:
    if code == 0:
        return "geometry (Eq. 20)"
    p, k = divmod(code - 1, 3)
    wheel = Direction(direction).order[p]
    what = ("geometry: pose unreachable", "singular equilibrium", "grip")[k]
    return f"{wheel} pressed ({what})"


def climbable_height_designs(
    rows: DesignRows,
    friction,
    *,
    face_friction=None,
    direction: Direction | str = asm.DIRECTION,
    n_scan: int = 48,
    tol: float = 1e-5,
) -> tuple[np.ndarray, np.ndarray, np.ndarray]:
    """:func:`rbtools.climbable_height` of N designs at once.

    The same scan (``n_scan`` heights up to each design's Eq. 20 limit) and bisection
    to ``tol`` (m), all designs together.  ``friction``, ``face_friction``: one value
    or one per row.

    Returns
    -------
    height : (N,) m (NaN where Eq. 20 has no limit: ``r`` >= the bogie span)
    limited_by : (N,) str, as :class:`rbtools.step.limits.ClimbableHeight`
    h_max : (N,) m
    """
    d = Direction.of(direction).value
    n = len(rows)
    f = np.broadcast_to(np.asarray(friction, dtype=float), n).copy()
    ff = f if face_friction is None else np.broadcast_to(np.asarray(face_friction, float), n)
    hg = rows.h_max()
    good = np.isfinite(hg)
    hgs = np.where(good, hg, 1.0)
    hs = np.linspace(hgs / n_scan, hgs * (1 - 1e-9), n_scan, axis=1)  # as the scalar scan
    # the scan in blocks of heights: a design leaves at its first failure
    first = np.full(n, -1)
    first_code = np.zeros(n, dtype=np.int64)
    todo = np.flatnonzero(good)
    for k0 in range(0, n_scan, _SCAN_BLOCK):
        if not todo.size:
            break
        ks = np.arange(k0, min(n_scan, k0 + _SCAN_BLOCK))
        idx = np.repeat(todo, ks.size)
        Hk = hs[todo][:, ks].ravel()
        why = phase_failures(rows.take(idx), Hk, d, f[idx], ff[idx]).reshape(todo.size, ks.size)
        failed = why != 0
        hit = failed.any(axis=1)
        kk = failed.argmax(axis=1)
        first[todo[hit]] = ks[kk[hit]]
        first_code[todo[hit]] = why[hit, kk[hit]]
        todo = todo[~hit]
    height = np.where(first < 0, hs[:, -1], 0.0)
    code = np.zeros(n, dtype=np.int64)
    act = np.flatnonzero(first >= 0)
    lo = np.where(first[act] > 0, hs[act, np.maximum(first[act] - 1, 0)], 0.0)
    hi = hs[act, first[act]]
    code[act] = first_code[act]
    while True:
        go = hi - lo > tol
        if not go.any():
            break
        sel = act[go]
        mid = 0.5 * (lo[go] + hi[go])
        w2 = phase_failures(rows.take(sel), mid, d, f[sel], ff[sel])
        lo_g, hi_g, c_g = lo[go], hi[go], code[sel]
        ok = w2 == 0
        lo_g[ok] = mid[ok]
        hi_g[~ok] = mid[~ok]
        c_g[~ok] = w2[~ok]
        lo[go], hi[go], code[sel] = lo_g, hi_g, c_g
    height[act] = lo
    height[~good] = np.nan
    limited = np.array([_reason(int(c), d) for c in code], dtype=object)
    return height, limited, hg


def grip_scale(
    M: np.ndarray, b: np.ndarray, w: np.ndarray, rtol: float = 1e-11, with_forces: bool = False
):
    """For N rows: the least ``s >= 0`` such that forces with ``M x = b``, ``N >= 0`` and
    ``|T_i| <= s w_i N_i`` exist (bisection to ``rtol``); NaN for a singular row or where
    none exists up to ``s = 1e6``.  With ``w`` the friction coefficients, the phase can
    start where ``s <= 1``; with unit ``w``, ``s`` is the least largest ratio |T|/N
    (Iagnemma and Dubowsky's criterion, :func:`rbtools.step.limits.traction_distribution`).
    With ``with_forces`` also the forces (N, 6) at ``s`` and ``regular`` (N,)."""
    M_all, b_all, w_all = M, b, w
    ok0, regular = feasible(M, b, 0.0 * w)
    out = np.where(ok0, 0.0, np.nan)
    todo = np.flatnonzero(regular & ~ok0)
    M, b, w = M[todo], b[todo], w[todo]
    lo, hi = np.zeros(todo.size), np.ones(todo.size)
    grow = ~feasible(M, b, w)[0]
    while grow.any():
        lo[grow], hi[grow] = hi[grow], 2 * hi[grow]
        grow &= hi <= 1e6
        sel = np.flatnonzero(grow)
        if sel.size:
            grow[sel[feasible(M[sel], b[sel], hi[sel, None] * w[sel])[0]]] = False
    fine = hi <= 1e6
    while True:
        sel = np.flatnonzero(fine & (hi - lo > rtol * hi))
        if not sel.size:
            break
        mid = 0.5 * (lo[sel] + hi[sel])
        okm = feasible(M[sel], b[sel], mid[:, None] * w[sel])[0]
        hi[sel[okm]] = mid[okm]
        lo[sel[~okm]] = mid[~okm]
    out[todo] = np.where(fine, hi, np.nan)
    if not with_forces:
        return out
    scale = np.where(np.isnan(out), 0.0, out)[:, None]
    *_, x = feasible(M_all, b_all, scale * w_all, with_forces=True)
    x[np.isnan(out)] = np.nan
    return out, x, regular


def phase_grip_scales(rows: DesignRows, H, direction: str, f, ff) -> np.ndarray:
    """(N, 3) :func:`grip_scale` of each phase (in the order of ``direction``) at step
    height ``H`` with the ground's ``f`` and the face's ``ff`` (one value or one per
    row): ``<= 1`` where the phase can start, ``inf`` where its pose is not valid."""
    n = len(rows)
    out = np.empty((n, 3))
    fr = np.broadcast_to(np.asarray(f, dtype=float), n)
    for p, (M, b, valid) in enumerate(_phase_data(rows, H, direction)):
        w = np.repeat(fr[:, None], 3, axis=1).copy()
        w[:, "ABC".index(Direction(direction).order[p])] = ff
        s = grip_scale(M, b, w, 1e-11)
        out[:, p] = np.where(valid, np.where(np.isnan(s), np.inf, s), np.inf)
    return out


def min_friction_designs(
    rows: DesignRows,
    step_height,
    *,
    direction: Direction | str = asm.DIRECTION,
    rtol: float = 1e-11,
) -> tuple[np.ndarray, np.ndarray]:
    """:func:`rbtools.min_friction` of N designs at once (the friction, ground and face
    alike, that every phase needs at ``step_height``, m, one value or one per row).

    Returns ``(friction, phases)``: (N,) the largest over the phases, NaN where a
    phase's pose is not valid or no equilibrium keeps every wheel loaded; (N, 3) each
    phase's, in the order of ``direction``.
    """
    d = Direction.of(direction).value
    n = len(rows)
    H = np.broadcast_to(np.asarray(step_height, dtype=float), n).copy()
    out = np.full((n, 3), np.nan)
    for p, (M, b, valid) in enumerate(_phase_data(rows, H, d)):
        rho = grip_scale(M, b, np.ones((n, 3)), rtol)
        rho[~valid] = np.nan
        out[:, p] = rho
    worst = np.where(np.isnan(out).any(axis=1), np.nan, out.max(axis=1, initial=-math.inf))
    return worst, out


def flat_loads_designs(rows: DesignRows) -> tuple[np.ndarray, np.ndarray, np.ndarray]:
    """Vertical reactions on flat ground (N, 3), the load disparity
    ``max_i |R_i - W/3| / (W/3)`` (N,) and a validity mask (N,) (the flat pose exists
    and no wheel lifts off) of N designs, line "contact", with each design's preload."""
    Z, st = _call_rows("flat", "", [rows.theta, rows.wl, rows.one_sided[:, None]])
    W3 = rows.weight / 3
    disparity = np.abs(Z - W3[:, None]).max(axis=1) / W3
    valid = st[:, 0] == 0
    return Z, disparity, valid

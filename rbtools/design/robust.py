"""Robust design: the climbable height that holds for a friction ``f - friction_margin``
and for every rover within ``+-tolerance`` of the design (:func:`rbtools.optimise_design`
with ``friction_margin=`` and ``tolerance=``).

The guaranteed value of a design is the least climbable height over the corners of its
tolerance box at the reduced friction (:func:`guaranteed`: one batch call of
:func:`rbtools.step.designs.climbable_height_designs`, 2^k rows for k toleranced
variables), checked by sampling the box (:func:`sample_worst`).  The optimum is found by
a scenario (epigraph) NLP: one height ``h`` shared by the nominal design and a set of
corners of its box, each of them (its own rover: the design plus the corner's offset)
with every phase feasible at the checked heights up to ``h`` (the same rows as the
nominal NLP, :func:`rbtools.design.nlp._climb_block` on each scenario's design) and
``h`` at most its Eq. 20 limit.  The optimiser (:mod:`rbtools.design.optimise`) adds
the corners (and the sampled rovers) whose climbable height falls below the NLP's ``h``,
and the heights at which they fail, until none does: an exchange over the scenarios.

The tolerance box: ``tolerance`` in m on each length variable (``L1 .. L4``, ``r``,
``e``) and in rad on each angle (``gamma``, ``beta``); the spring's preload and
stiffness are not manufactured to a length, so a single number leaves them exact (a
dict gives any variable its own tolerance in its SI unit).  The envelope and clearance
constraints hold at the nominal design.

Units: SI (m, rad, N, N*m).
"""

from __future__ import annotations

import functools
import itertools
import math
import threading
from dataclasses import dataclass

import casadi as ca
import numpy as np

from rbtools.design.nlp import (
    NLP,
    P_NAMES,
    Structure,
    _checked,
    _climb_block,
    _flat_block,
)
from rbtools.design.problem import ENVELOPE
from rbtools.step.designs import (
    DESIGN_FIELDS,
    climbable_height_designs,
    design_rows,
    h_max_expr,
    phase_margins,
    phase_model,
)
from rbtools.step.phase import Direction

#: the variables a single-number tolerance applies to, in m and in rad
LENGTH_VARIABLES = ("L1", "L2", "L3", "L4", "r", "e")
ANGLE_VARIABLES = ("gamma", "beta")
#: the corners and samples of the verification
MIN_SAMPLES = 1000


# -- the inputs ------------------------------------------------------------------------------
def check_margin(friction_margin, friction, face_friction) -> float:
    """``friction_margin`` checked: a number ``>= 0`` and below both frictions."""
    if isinstance(friction_margin, bool) or not isinstance(friction_margin, (int, float)):
        raise ValueError(f"friction_margin must be a number >= 0, got {friction_margin!r}")
    df = float(friction_margin)
    if not (math.isfinite(df) and df >= 0):
        raise ValueError(f"friction_margin must be finite and >= 0, got {friction_margin!r}")
    for name, f in (("friction", friction), ("face_friction", face_friction)):
        if f is not None and df > 0 and not df < f:
            raise ValueError(
                f"friction_margin must be smaller than {name} = {f!r}, got {friction_margin!r}"
            )
    return df


def check_tolerance(tolerance, variables) -> np.ndarray:
    """The half-widths of the tolerance box, one per variable (SI): a number (m on the
    lengths :data:`LENGTH_VARIABLES`, rad on the angles :data:`ANGLE_VARIABLES`, 0 on
    the spring) or ``{variable: half-width}`` (its SI unit)."""

    def one(t, where: str) -> float:
        if (
            isinstance(t, bool)
            or not isinstance(t, (int, float))
            or not (math.isfinite(t) and t >= 0)
        ):
            raise ValueError(
                f"tolerance{where} must be a finite number >= 0 (m on lengths, rad on "
                f"angles), got {t!r}"
            )
        return float(t)

    if isinstance(tolerance, dict):
        unknown = set(tolerance) - set(variables)
        if unknown:
            raise ValueError(f"tolerance given for {sorted(unknown)}, not among the variables")
        return np.array([one(tolerance.get(v, 0.0), f"[{v!r}]") for v in variables])
    t = one(tolerance, "")
    return np.array([t if v in LENGTH_VARIABLES + ANGLE_VARIABLES else 0.0 for v in variables])


def corners(half: np.ndarray) -> np.ndarray:
    """(2^k, n) the offsets of the tolerance box's corners (k the variables with a
    nonzero half-width; the others 0), in the variables' order."""
    idx = np.flatnonzero(half > 0)
    out = np.zeros((2**idx.size, half.size))
    for row, signs in enumerate(itertools.product((-1.0, 1.0), repeat=idx.size)):
        out[row, idx] = np.asarray(signs) * half[idx]
    return out


def box_samples(half: np.ndarray, n: int, seed: int) -> np.ndarray:
    """(n, len(half)) offsets: uniform in the box (Latin hypercube), seeded."""
    rng = np.random.default_rng(seed)
    d = half.size
    cut = (np.argsort(rng.random((d, n)), axis=1).T + rng.random((n, d))) / n
    return (2.0 * cut - 1.0) * half


def offset_rows(rover, variables, offsets: np.ndarray, mass_model):
    """The design rows of ``rover`` moved by each row of ``offsets`` (SI)."""
    cols = {v: getattr(rover, v) + offsets[:, i] for i, v in enumerate(variables)}
    return design_rows(rover, mass_model, **cols)


# -- the value of a design -----------------------------------------------------------------
def climb_rows(rover, variables, offsets, f, ff, direction, mass_model, drives, tol):
    """``(heights, limited_by)`` of ``rover`` moved by each offset (one batch call)."""
    rows = offset_rows(rover, variables, offsets, mass_model)
    kw = {} if drives is None else {"drives": drives}
    h, lim, _ = climbable_height_designs(
        rows, f, face_friction=ff, direction=direction, tol=tol, **kw
    )
    return np.where(np.isfinite(h), h, 0.0), lim


def guaranteed(rover, variables, half, f, ff, direction, mass_model, drives, tol=1e-8):
    """``(value, heights, limited_by, corners)``: the least climbable height over the
    corners of the tolerance box (at ``f``, ``ff``), each corner's."""
    C = corners(half)
    h, lim = climb_rows(rover, variables, C, f, ff, direction, mass_model, drives, tol)
    return float(h.min()), h, lim, C


def sample_worst(rover, variables, half, f, ff, direction, mass_model, drives, n, seed, tol):
    """The worst climbable height over the centre, the corners and ``n`` samples of the
    box (the centre alone where the box has no width): ``{"worst", "samples",
    "worst_offset", "worst_limited_by", "heights", "offsets"}``."""
    X = np.zeros((1, half.size))  # no box: the design alone
    if half.any():
        X = np.vstack([X, corners(half), box_samples(half, n, seed)])
    h, lim = climb_rows(rover, variables, X, f, ff, direction, mass_model, drives, tol)
    k = int(np.argmin(h))
    return {
        "worst": float(h[k]),
        "samples": int(X.shape[0]),
        "worst_offset": dict(zip(variables, X[k].tolist())),
        "worst_limited_by": str(lim[k]),
        "heights": h,
        "offsets": X,
    }


def margins_up_to(rover, variables, offsets, value, f, direction, mass_model, drives, n=200):
    """Each phase's margin (``f`` minus the least friction it needs; the face's the
    ground's) at its worst height in ``(0, value]`` over the rovers moved by
    ``offsets``: ``(margins (3,), heights (3,))``, on ``n`` heights per rover and
    ``h = r (1 -+ 1e-9)``, ``r``."""
    m = offsets.shape[0]
    r = rover.r
    hs = np.linspace(value / n, value, n)
    if r < value:
        hs = np.sort(np.r_[hs, r * (1 - 1e-9), r, r * (1 + 1e-9)])
    rows = offset_rows(rover, variables, np.repeat(offsets, hs.size, axis=0), mass_model)
    kw = {} if drives is None else {"drives": drives}
    H = np.tile(hs, m)
    mg = phase_margins(rows, H, Direction.of(direction).value, f, **kw)  # (m * hs, 3)
    k = np.argmin(mg, axis=0)
    return mg[k, np.arange(3)], H[k]


# -- the scenario NLP ------------------------------------------------------------------------
@dataclass(frozen=True)
class RobustStructure:
    """The scenario NLP's shape: the nominal NLP's structure and the number of
    scenarios (the nominal design is scenario 0 when its offset is zero)."""

    structure: Structure
    n_scenarios: int


def _offsets(p, st: Structure, c: int):
    k = len(P_NAMES) + 2 * st.n_heights + len(DESIGN_FIELDS) * c
    return p[k : k + len(DESIGN_FIELDS)]


def _build(rs: RobustStructure) -> NLP:
    st = rs.structure
    n_p = len(P_NAMES) + 2 * st.n_heights + len(DESIGN_FIELDS) * rs.n_scenarios
    p = ca.MX.sym("p", n_p)
    P = {n: p[i] for i, n in enumerate(P_NAMES)}
    u = ca.MX.sym("u", len(st.variables))
    v = ca.MX.sym("v")
    theta = ca.vertcat(
        *(
            P[f"scale:{n}"] * u[st.variables.index(n)] if n in st.variables else P[f"theta:{n}"]
            for n in DESIGN_FIELDS
        )
    )
    wl = ca.vertcat(P["W_b"], P["W_w"])
    os_ = P["one_sided"]
    Fs, Ls, Vs = P["scale:force"], P["scale:length"], P["scale:value"]
    f, ff = P["friction"], P["face_friction"]
    X, g, names, lb, ub, blocks = [], [], [], [], [], []
    eqs = []  # (theta, H) of every force block, in their order
    h = Vs * v
    for c in range(rs.n_scenarios):
        th = theta + _offsets(p, st, c)
        heights = [(f"s{c} h#{m}", _checked(p, m, h, th)) for m in range(st.n_heights)]
        if "min_height" in st.constraints:
            heights.append((f"s{c} min_height", P["min_height"]))
        for label, H in heights:
            _climb_block(st, th, wl, os_, H, f, ff, Fs, Ls, label, X, g, names, lb, ub, blocks)
            eqs.append((th, H))
        g.append((h_max_expr(th) - h) / Ls)
        names.append(f"s{c}: h <= h_max (Eq. 20)")
        lb.append(0.0)
        ub.append(math.inf)
    envelope = [c for c in ENVELOPE if c in st.constraints] if st.variables else []
    envelope_rows = {}
    if {"max_disparity", "min_flat_load"} & set(st.constraints) or envelope:
        envelope_rows = _flat_block(st, theta, wl, os_, v, P, envelope, g, names, lb, ub)
    x = ca.vertcat(u, v, *X)
    names_x = [*st.variables, "objective", *(f"{t}: x{i}" for t, _ in blocks for i in range(6))]
    nlp = {"x": x, "p": p, "f": -v, "g": ca.vertcat(*g)}
    Ms, bs = [], []
    order = Direction(st.direction).order
    for th, H in eqs:
        for wheel in order:
            ph = phase_model(wheel, st.direction, th, wl, os_, H)
            Ms.append(ca.vec(ph["M"]))
            bs.append(ph["b"])
    init = ca.Function("init", [x, p], [ca.vertcat(*Ms), ca.vertcat(*bs)])
    return NLP(
        st,
        nlp,
        names,
        np.array(lb),
        np.array(ub),
        names_x,
        len(st.variables),
        st.n_heights,
        [t for t, _ in blocks],
        init,
        envelope_rows,
    )


_lock = threading.RLock()
_tls = threading.local()


@functools.lru_cache(maxsize=32)
def _nlp(rs: RobustStructure) -> NLP:
    return _build(rs)


def solver(rs: RobustStructure, options: tuple) -> tuple[NLP, ca.Function]:
    """The scenario NLP of ``rs`` (built once, under the module lock) and this thread's
    IPOPT (the nominal NLP's options, :func:`rbtools.design.nlp.solver`)."""
    cache = getattr(_tls, "solvers", None)
    if cache is None:
        cache = _tls.solvers = {}
    key = (rs, options)
    S = cache.get(key)
    with _lock:
        prob = _nlp(rs)
        if S is None:
            opts = {
                "expand": True,
                "print_time": False,
                "error_on_fail": False,
                "ipopt": {
                    "print_level": 0,
                    "sb": "yes",
                    "tol": 1e-10,
                    "constr_viol_tol": 1e-11,
                    "bound_relax_factor": 0.0,
                    "acceptable_tol": 1e-7,
                    "max_iter": 500,
                    **dict(options),
                },
            }
            S = ca.nlpsol("design_robust", "ipopt", prob.nlp, opts)
            if len(cache) > 32:
                cache.clear()
            cache[key] = S
    return prob, S


def scenario_params(P_nominal: np.ndarray, variables, offsets: np.ndarray) -> np.ndarray:
    """The scenario NLP's parameters: the nominal NLP's (:func:`rbtools.design.nlp.params`,
    with its checked heights) and each scenario's offset over :data:`DESIGN_FIELDS`."""
    full = np.zeros((offsets.shape[0], len(DESIGN_FIELDS)))
    for i, v in enumerate(variables):
        full[:, DESIGN_FIELDS.index(v)] = offsets[:, i]
    return np.r_[P_nominal, full.ravel()]


def tolerance_box(tolerance, variables) -> dict:
    """``{variable: half-width}`` (SI) of ``tolerance`` as :func:`check_tolerance`
    reads it."""
    return dict(zip(variables, check_tolerance(tolerance, variables).tolist()))


def guaranteed_differences(
    rover, variables, half, f, ff, direction, mass_model, drives=None, rel_step=1e-4
) -> dict:
    """Finite differences of the guaranteed value (:func:`guaranteed`) at ``rover``:
    ``{variable: (central, forward, backward)}``, steps ``rel_step`` times the value
    (all the moved rovers' corners in one batch call)."""
    C = corners(half)
    n = len(variables)
    steps = np.array([rel_step * (abs(getattr(rover, v)) or rover.r) for v in variables])
    moves = np.zeros((2 * n + 1, n))
    for i in range(n):
        moves[1 + 2 * i, i], moves[2 + 2 * i, i] = steps[i], -steps[i]
    X = (moves[:, None, :] + C[None, :, :]).reshape(-1, n)
    h, _ = climb_rows(rover, variables, X, f, ff, direction, mass_model, drives, 1e-12)
    g = h.reshape(2 * n + 1, C.shape[0]).min(axis=1)
    return {
        v: (
            (g[1 + 2 * i] - g[2 + 2 * i]) / (2 * steps[i]),
            (g[1 + 2 * i] - g[0]) / steps[i],
            (g[0] - g[2 + 2 * i]) / steps[i],
        )
        for i, v in enumerate(variables)
    }

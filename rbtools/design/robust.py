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
nominal NLP, :func:`rbtools.design.nlp.climb_block` on each scenario's design) and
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

import dataclasses
import functools
import itertools
import math
import threading
import time
from dataclasses import dataclass

import casadi as ca
import numpy as np

from rbtools.design.nlp import (
    NLP,
    P_NAMES,
    Structure,
    checked_height,
    climb_block,
    count_solve,
    flat_block,
    initial_forces,
    joint_limit_rows,
    nlpsol,
    p_index,
    params,
    variable_bounds,
)
from rbtools.design.problem import ENVELOPE, rover_at
from rbtools.design.verify import check_optimum, failing_fractions
from rbtools.step.designs import (
    DESIGN_FIELDS,
    climbable_height_designs,
    design_rows,
    h_max_expr,
    phase_margins,
    phase_model,
)
from rbtools.step.limits import climbable_height
from rbtools.step.phase import Direction

#: the variables a single-number tolerance applies to, in m and in rad
LENGTH_VARIABLES = ("L1", "L2", "L3", "L4", "r", "e")
ANGLE_VARIABLES = ("gamma", "beta")
#: the corners and samples of the verification
MIN_SAMPLES = 1000
#: scenario rounds of the robust optimum, corners added per round
ROUNDS, NEW_SCENARIOS = 12, 4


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


def margins_up_to(
    rover, variables, offsets, value, f, direction, mass_model, drives, n=200, ff=None
):
    """Each phase's margin at its worst height in ``(0, value]`` over the rovers moved by
    ``offsets`` (:func:`rbtools.step.designs.phase_margins`: ``f (1 - s)``, ``s`` the
    factor on the ground's ``f`` and the face's ``ff`` the phase needs; with ``ff`` None
    or ``f``, ``f`` minus the least friction it needs): ``(margins (3,), heights (3,))``,
    on ``n`` heights per rover and ``h = r (1 -+ 1e-9)``, ``r``."""
    m = offsets.shape[0]
    r = rover.r
    hs = np.linspace(value / n, value, n)
    if r < value:
        hs = np.sort(np.r_[hs, r * (1 - 1e-9), r, r * (1 + 1e-9)])
    rows = offset_rows(rover, variables, np.repeat(offsets, hs.size, axis=0), mass_model)
    kw = {} if drives is None else {"drives": drives}
    H = np.tile(hs, m)
    mg = phase_margins(rows, H, Direction.of(direction).value, f, ff, **kw)  # (m * hs, 3)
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
        heights = [(f"s{c} h#{m}", checked_height(p, m, h, th)) for m in range(st.n_heights)]
        if "min_height" in st.constraints:
            heights.append((f"s{c} min_height", P["min_height"]))
        for label, H in heights:
            climb_block(st, th, wl, os_, H, f, ff, Fs, Ls, label, X, g, names, lb, ub, blocks)
            eqs.append((th, H))
        if st.bogie_range:  # each phase's bogie turn within the rover's stops
            joint_limit_rows(st, th, wl, os_, [H for _, H in heights], P, g, names, lb, ub)
        g.append((h_max_expr(th) - h) / Ls)
        names.append(f"s{c}: h <= h_max (Eq. 20)")
        lb.append(0.0)
        ub.append(math.inf)
    envelope = [c for c in ENVELOPE if c in st.constraints] if st.variables else []
    envelope_rows = {}
    if {"max_disparity", "min_flat_load"} & set(st.constraints) or envelope:
        envelope_rows = flat_block(st, theta, wl, os_, v, P, envelope, g, names, lb, ub)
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
            S = nlpsol("design_robust", prob.nlp, options)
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


# -- the scenario exchange (rbtools.design.optimise's robust optimum) -----------------------
class Scenarios:
    """The scenario exchange of a robust optimum from one nominal optimum: the state
    (the design, the NLP's height, the checked heights, the scenarios' offsets, the
    last solve) and the best design by its guaranteed value."""

    def __init__(self, run, run_r, half, nominal, notes: list, structure):
        self.run, self.run_r, self.half, self.notes = run, run_r, half, notes
        self.structure = structure  # (run, variables, checked heights) -> Structure
        self.nv = len(run.variables)
        self.xs, self.h_nlp, self.fractions = nominal[2], nominal[1], list(nominal[8])
        self.scen = np.zeros((1, self.nv))
        self.solve = None
        self.best = (-math.inf, self.xs, None, self.scen)  # (guaranteed, xs, solve, scen)
        self.sampled: dict = {}  # design (bytes) -> its sampling

    def rover(self, xs=None):
        x = self.xs if xs is None else xs
        return rover_at(self.run.rover, self.run.variables, x[: self.nv] * self.run.sc)

    def rounds(self, samples: int = 0, seed: int = 0, at_most: int = ROUNDS) -> None:
        """Exchange rounds until no corner (with ``samples``, no sampled rover) of the
        box falls below the NLP's height, or ``at_most``."""
        run, run_r, variables = self.run, self.run_r, self.run.variables
        for round_no in range(at_most):
            r_d = self.rover()
            G, hc, _, C = guaranteed(
                r_d,
                variables,
                self.half,
                run_r.f,
                run_r.ff,
                run.direction,
                run.mass_model,
                run.drives,
            )
            run.counts["verification"] = run.counts.get("verification", 0) + 1
            if G >= self.best[0] - 1e-10:  # a tie: the later (its NLP at G)
                self.best = (G, self.xs, self.solve, self.scen)
            cand, hcand = C, hc
            corners_hold = not falls_below(hc, self.h_nlp).any()
            if samples and corners_hold and self.best[0] == G and len(self.sampled) < 2:
                sw = sample_worst(
                    r_d,
                    variables,
                    self.half,
                    run_r.f,
                    run_r.ff,
                    run.direction,
                    run.mass_model,
                    run.drives,
                    samples,
                    seed,
                    1e-8,
                )
                run.counts["verification"] += 1
                self.sampled[self.xs[: self.nv].tobytes()] = sw
                cand, hcand = sw["offsets"], sw["heights"]
            elif corners_hold:
                return
            if not self._add(r_d, cand, hcand, round_no):
                return
            res = solve_scenarios(
                run_r, self.structure, self.fractions, self.scen, self.xs, round_no
            )
            if not res[0]:
                self.notes.append(f"robust round {round_no}: the scenario NLP did not converge")
                return
            self.solve, self.xs, self.h_nlp = res, res[2], res[1]

    def _add(self, r_d, cand, hcand, round_no) -> bool:
        """Add the rovers of ``cand`` that fall below the NLP's height as scenarios (the
        worst first, at most :data:`NEW_SCENARIOS`) and the heights where they fail;
        False where there is nothing to add."""
        run_r, variables = self.run_r, self.run.variables
        fail = falls_below(hcand, self.h_nlp)
        if not fail.any():
            return False
        order = [k for k in np.argsort(hcand, kind="stable") if fail[k]]
        new = [
            cand[k] for k in order if not (np.abs(self.scen - cand[k]).max(axis=1) < 1e-15).any()
        ]
        added = 0
        for k in order[: 2 * NEW_SCENARIOS]:
            rk = rover_at(
                r_d, variables, [getattr(r_d, v) + cand[k][i] for i, v in enumerate(variables)]
            )
            for fr in failing_fractions(
                rk,
                self.h_nlp,
                run_r.f,
                run_r.ff,
                run_r.direction,
                run_r.mass_model,
                drives=run_r.drives,
            ):
                if fr not in self.fractions:
                    self.fractions.append(fr)
                    added += 1
        if new:
            self.scen = np.vstack([self.scen, *new[:NEW_SCENARIOS]])
        elif not added:
            self.notes.append(
                f"robust round {round_no}: rovers of the box fall below the NLP's "
                f"{1000 * self.h_nlp:.4g} mm, but no new scenario or height is left to add"
            )
            return False
        self.fractions.sort()
        return True


def scenario_sensitivities(run, structure, r_opt, x0, fractions, scen) -> tuple[dict, bool]:
    """d guaranteed height / d every design field, the loads and the frictions: the
    scenario NLP with the design held fixed (its numbers and the scenarios' offsets as
    parameters), started at ``x0`` (the height, then the forces); ``lam_p`` of its
    solution is ``-d f* / d p``."""
    st = structure(run, (), len(fractions))
    st = dataclasses.replace(st, constraints=())
    prob, S = solver(RobustStructure(st, scen.shape[0]), run.opt_key)
    P0 = params(
        st,
        r_opt,
        run.wl,
        run.f,
        run.ff,
        run.H,
        run.levels,
        run.scales,
        run.W,
        run.Ls,
        run.Vs,
        fractions,
    )
    P = scenario_params(P0, run.variables, scen)
    if x0.size != len(prob.names_x):
        x1 = np.zeros(len(prob.names_x))
        x1[0] = x0[0]
        x0 = initial_forces(prob, x1, P, run.W)
    lbx = np.full(x0.size, -np.inf)
    lbx[0] = 0.0
    for k in range(len(prob.force_blocks)):
        lbx[1 + 6 * k : 4 + 6 * k] = 0.0
    sol = S(x0=x0, p=P, lbx=lbx, ubx=np.inf, lbg=prob.lbg, ubg=prob.ubg)
    stats = S.stats()
    count_solve(run.counts, stats)
    dvalue = run.Vs * np.asarray(sol["lam_p"], dtype=float).ravel()
    out = {n: float(dvalue[p_index(f"theta:{n}")]) for n in DESIGN_FIELDS}
    for n in ("W_b", "W_w", "friction", "face_friction"):
        out[n] = float(dvalue[p_index(n)])
    return out, bool(stats.get("success"))


def falls_below(h: np.ndarray, h_nlp: float) -> np.ndarray:
    """Where a climbable height falls below the NLP's (beyond the bisection's 1e-8 m)."""
    return h < h_nlp * (1 - 1e-7) - 1e-8


def solve_scenarios(run, structure, fractions, scen: np.ndarray, xs, round_no: int):
    """IPOPT on the scenario NLP (the checked heights ``fractions``, the scenarios'
    offsets ``scen``) from the design of ``xs``: ``(feasible, value, x, solution, NLP,
    parameters, lbx, ubx, fractions)``, recorded in ``run``."""
    counts, sc, variables = run.counts, run.sc, run.variables
    st = structure(run, variables, len(fractions))
    prob, S = solver(RobustStructure(st, scen.shape[0]), run.opt_key)
    P0 = params(
        st,
        run.rover,
        run.wl,
        run.f,
        run.ff,
        run.H,
        run.levels,
        run.scales,
        run.W,
        run.Ls,
        run.Vs,
        fractions,
    )
    P = scenario_params(P0, variables, scen)
    nv = prob.n_var
    lbx, ubx = variable_bounds(prob, run.lo, run.hi)
    x0 = np.zeros(len(prob.names_x))
    x0[: nv + 1] = xs[: nv + 1]
    x0 = initial_forces(prob, x0, P, run.W)
    sol = S(x0=x0, p=P, lbx=lbx, ubx=ubx, lbg=prob.lbg, ubg=prob.ubg)
    stats = S.stats()
    count_solve(counts, stats)
    x = np.asarray(sol["x"], dtype=float).ravel()
    gv = np.asarray(sol["g"], dtype=float).ravel()
    viol = max(
        np.maximum(prob.lbg - gv, 0).max(initial=0), np.maximum(gv - prob.ubg, 0).max(initial=0)
    )
    ok = bool(stats.get("success")) or viol < 1e-7
    value = float(x[nv] * run.Vs)
    run.history.append(
        {
            "round": f"robust {round_no}",
            "start": 0,
            "status": str(stats.get("return_status")),
            "feasible": ok,
            "value": value,
            "iterations": int(stats.get("iter_count", 0)),
            "evaluations": int(stats.get("n_call_nlp_g", 0)),
            "design": dict(zip(variables, (x[:nv] * sc).tolist())),
            "scenarios": int(scen.shape[0]),
            "heights": len(fractions),
        }
    )
    return ok, value, x, sol, prob, P, lbx, ubx, list(fractions)


def verification(run, df: float, half: np.ndarray, r_opt, value, G, sw, t0) -> tuple:
    """``(verification, nominal)`` of a robust optimum ``r_opt`` of the design problem
    ``run`` (:func:`rbtools.design.optimise.optimise_design`'s), the frictions lowered by
    ``df`` and the lengths within ``+-half`` (SI, the variables' order): the checks at
    the nominal friction and its climbable height ``nominal`` (m), with the guaranteed
    ``value`` and the corners' ``G`` (m), the sampled worst ``sw``, each phase's margins
    (N) over the corners and at the design itself, and the seconds since ``t0``."""
    variables, d, mm, dr = run.variables, run.direction, run.mass_model, run.drives
    ch = climbable_height(
        r_opt, run.f, face_friction=run.ff, direction=d, mass_model=mm, tol=1e-9, drives=dr
    )
    nominal = ch.height
    C = corners(half)
    mg, mh = margins_up_to(r_opt, variables, C, value, run.f, d, mm, dr, ff=run.ff)
    mg0, mh0 = margins_up_to(
        r_opt, variables, np.zeros((1, len(variables))), value, run.f, d, mm, dr, ff=run.ff
    )
    order = d.order
    verification = check_optimum(
        r_opt, "climbable_height", nominal, run.f, run.ff, run.H, d, mm, dr
    )
    verification.update(
        {
            "guaranteed": float(value),
            "corners_value": float(G),
            "nominal": float(nominal),
            "friction": run.f,
            "friction_margin": df,
            "tolerance": dict(zip(variables, half.tolist())),
            "corners": int(C.shape[0]),
            "worst": sw["worst"],
            "samples": sw["samples"],
            "worst_offset": sw["worst_offset"],
            "worst_limited_by": sw["worst_limited_by"],
            "phase_margins": dict(zip(order, mg.tolist())),
            "phase_margin_heights": dict(zip(order, mh.tolist())),
            "phase_margins_nominal": dict(zip(order, mg0.tolist())),
            "phase_margin_heights_nominal": dict(zip(order, mh0.tolist())),
            "seconds": time.perf_counter() - t0,
        }
    )
    verification["agrees"] = bool(sw["worst"] >= value * (1 - 1e-7) - 1e-8)
    return verification, nominal

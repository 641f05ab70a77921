"""The design NLP of :func:`rbtools.design.optimise.optimise_design`: a CasADi NLP whose
constraints are the generated functions called on CasADi symbols
(:mod:`rbtools.step.designs`), so that every gradient and Hessian IPOPT uses is exact.

It is built once per structure (:class:`Structure`: objective, variables, constraints,
direction, number of checked heights) under a module lock; the numbers (the rover,
friction, step height, bounds, scales) are its parameters (:func:`params`), so a second
call with another rover or friction reuses it.  Each thread gets its own IPOPT instance
(:func:`solver`).

Units: SI (m, rad, N, N*m).
"""

from __future__ import annotations

import functools
import math
import threading
from dataclasses import dataclass, field

import casadi as ca
import numpy as np

from rbtools import assumptions as asm
from rbtools.design.problem import ENVELOPE
from rbtools.kernels.artifacts import function
from rbtools.step.designs import DESIGN_FIELDS, flat_model, h_max_expr, phase_model
from rbtools.step.phase import Direction


@dataclass(frozen=True)
class Structure:
    """What fixes the NLP's shape (one NLP per structure); the numbers are parameters."""

    objective: str
    variables: tuple[str, ...]
    constraints: tuple[str, ...]
    direction: str
    n_heights: int  # checked heights of the climbable height (0 for the others)
    drives: str = asm.DRIVES  # the signs the free drives may take ("brake" or "propel")
    #: the rover has a bogie_range: each phase's bogie turn within it (joint_limit_rows)
    bogie_range: bool = False


#: parameter vector layout (the numbers of one problem)
P_NAMES = (
    *(f"theta:{f}" for f in DESIGN_FIELDS),
    "W_b",
    "W_w",
    "one_sided",
    "friction",
    "face_friction",
    "step_height",
    "max_disparity",
    "min_flat_load",
    "min_height",
    *ENVELOPE,
    *(f"scale:{f}" for f in DESIGN_FIELDS),
    "scale:force",
    "scale:length",
    "scale:value",
    "bogie_min",
    "bogie_max",
)


@dataclass
class NLP:
    """The NLP of a :class:`Structure`: its CasADi problem, bounds and names."""

    structure: Structure
    nlp: dict  # x, p, f, g (MX)
    names_g: list
    lbg: np.ndarray
    ubg: np.ndarray
    names_x: list
    n_var: int
    n_frac: int  # fraction parameters appended to p (climbable height)
    force_blocks: list  # labels; block k is x[n_var + 1 + 6 k : ... + 6]
    init: ca.Function  # (x, p) -> M, b of every force block (an initial guess)
    envelope_rows: dict  # row index -> (constraint, +1 for an upper limit, -1 for a lower)


def checked_height(p, m: int, h, theta):
    """The ``m``-th checked step height ``a h + b r`` (its ``(a, b)`` parameters): a
    fraction of the objective's height, or the wheel radius (where the face contact
    turns from the edge to the vertical face, a kink of the model)."""
    k = len(P_NAMES) + 2 * m
    return p[k] * h + p[k + 1] * theta[4]


def p_index(name: str) -> int:
    """The position of parameter ``name`` in :data:`P_NAMES`."""
    return P_NAMES.index(name)


def climb_block(st, theta, wl, os_, H, f, ff, Fs, Ls, label, X, g, names, lb, ub, blocks):
    """The phases at step height ``H``: contact forces (new variables), equilibrium, grip,
    reach, past the edge."""
    for wheel in Direction(st.direction).order:
        ph = phase_model(wheel, st.direction, theta, wl, os_, H)
        j = "ABC".index(wheel)
        x = ca.MX.sym(f"x_{label}_{wheel}", 6)
        tag = f"{label}: {wheel} pressed"
        blocks.append((tag, len(X)))
        X.append(x)
        xs = Fs * x
        res = ca.mtimes(ph["M"], xs) - ph["b"]
        rows = ("horizontal", "vertical", "bogie moment", "rocker moment")
        for r in range(4):
            scale = Fs if r < 2 else Fs * Ls
            g.append(res[r] / scale)
            names.append(f"{tag}: equilibrium ({rows[r]})")
            lb.append(0.0)
            ub.append(0.0)
        for i, w in enumerate("ABC"):
            mu = ff if i == j else f
            g.append((mu * xs[i] - xs[3 + i]) / Fs)  # T_i <= mu N_i
            names.append(f"{tag}: {w} grip (+)")
            if st.drives == "propel":  # T_i >= 0: in the direction of travel
                g.append(xs[3 + i] / Fs)
                names.append(f"{tag}: {w} propels")
            else:  # T_i >= -mu N_i
                g.append((mu * xs[i] + xs[3 + i]) / Fs)
                names.append(f"{tag}: {w} grip (-)")
            lb += [0.0, 0.0]
            ub += [math.inf, math.inf]
        for i, what in enumerate(("A-B reach (Eq. 6)", "C reach (Eq. 7)")):
            g.append(ph["s"][i] ** 2)
            names.append(f"{tag}: {what}")
            lb.append(-math.inf)
            ub.append(1.0)
        for w, gap in zip(ph["on_top"], ph["gaps"]):
            g.append(gap / Ls)
            names.append(f"{tag}: {w} past the edge")
            lb.append(0.0)
            ub.append(math.inf)


@dataclass(frozen=True)
class _Symbols:
    """The CasADi symbols of one design NLP (:func:`_build`).

    Attributes
    ----------
    st : Structure
    p : MX
        The parameter vector (:data:`P_NAMES`, then the checked heights' ``(a, b)``).
    P : dict
        ``{name: p[i]}`` of :data:`P_NAMES`.
    u : MX
        The design variables, scaled (``scale:<name>`` times ``u`` is SI).
    v : MX
        The objective variable, scaled (``scale:value`` times ``v``: m, rad, N*m or -).
    theta : MX
        Every design field of :data:`DESIGN_FIELDS`, SI: a variable, the objective's
        preload or a parameter.
    wl : MX
        The loads ``(W_b, W_w)`` (N).
    os_ : MX
        1 for a one-sided spring, else 0.
    """

    st: Structure
    p: ca.MX
    P: dict
    u: ca.MX
    v: ca.MX
    theta: ca.MX
    wl: ca.MX
    os_: ca.MX


@dataclass(frozen=True)
class _Rows:
    """What the blocks of the NLP collect: the contact forces' variables ``X``, the
    constraint rows ``g`` with their ``names`` and bounds ``lb <= g <= ub``, and the
    force blocks' ``(label, index in X)``."""

    X: list = field(default_factory=list)
    g: list = field(default_factory=list)
    names: list = field(default_factory=list)
    lb: list = field(default_factory=list)
    ub: list = field(default_factory=list)
    blocks: list = field(default_factory=list)

    def add(self, row, name: str, lower: float, upper: float) -> None:
        """One constraint row ``lower <= row <= upper``."""
        self.g.append(row)
        self.names.append(name)
        self.lb.append(lower)
        self.ub.append(upper)


def _symbols(st: Structure) -> _Symbols:
    """The parameters, the variables and the design fields of the NLP of ``st``."""
    p = ca.MX.sym("p", len(P_NAMES) + 2 * st.n_heights)
    P = {n: p[i] for i, n in enumerate(P_NAMES)}
    u = ca.MX.sym("u", len(st.variables))
    v = ca.MX.sym("v")  # the objective variable (scaled)
    theta_l = []
    for name in DESIGN_FIELDS:
        if name in st.variables:
            theta_l.append(P[f"scale:{name}"] * u[st.variables.index(name)])
        elif name == "spring_preload" and st.objective == "min_preload":
            theta_l.append(P["scale:value"] * v)  # the objective: the preload itself
        else:
            theta_l.append(P[f"theta:{name}"])
    theta = ca.vertcat(*theta_l)
    wl = ca.vertcat(P["W_b"], P["W_w"])
    return _Symbols(st, p, P, u, v, theta, wl, P["one_sided"])


def _climb(sym: _Symbols, rows: _Rows, H, f, ff, label: str) -> None:
    """:func:`climb_block` at step height ``H`` (m) with the frictions ``f`` (ground)
    and ``ff`` (face)."""
    climb_block(
        sym.st,
        sym.theta,
        sym.wl,
        sym.os_,
        H,
        f,
        ff,
        sym.P["scale:force"],
        sym.P["scale:length"],
        label,
        rows.X,
        rows.g,
        rows.names,
        rows.lb,
        rows.ub,
        rows.blocks,
    )


def _objective_rows(sym: _Symbols, rows: _Rows):
    """The rows that define the objective (the phases at its checked heights or its
    step, the slopes, Eq. 20) and the objective IPOPT minimises (``-v`` where the
    objective is maximised)."""
    st, P, p, v = sym.st, sym.P, sym.p, sym.v
    f, ff = P["friction"], P["face_friction"]
    if st.objective == "climbable_height":
        h = P["scale:value"] * v
        for m in range(st.n_heights):
            _climb(sym, rows, checked_height(p, m, h, sym.theta), f, ff, f"h#{m}")
        rows.add(
            (h_max_expr(sym.theta) - h) / P["scale:length"], "h <= h_max (Eq. 20)", 0.0, math.inf
        )
        return -v
    if st.objective == "slope_range":  # every wheel loaded on the checked slopes, both ways
        s = P["scale:value"] * v
        slope_rows(st, sym.theta, sym.wl, sym.os_, s, P, p, rows.g, rows.names, rows.lb, rows.ub)
        return -v
    if st.objective == "min_friction":
        _climb(sym, rows, P["step_height"], v, v, "step")
    elif st.objective == "min_preload":  # every phase at the checked heights up to the step
        for m in range(st.n_heights):
            H = checked_height(p, m, P["step_height"], sym.theta)
            _climb(sym, rows, H, f, ff, f"h#{m}")
    return v


def _design_rows(sym: _Symbols, rows: _Rows) -> dict:
    """The rows on the design itself: ``min_height``'s phases, the joint limits, the
    flat-ground rows and the envelope; returns :func:`flat_block`'s envelope rows."""
    st, P = sym.st, sym.P
    if "min_height" in st.constraints:
        _climb(sym, rows, P["min_height"], P["friction"], P["face_friction"], "min_height")
    # the envelope rows constrain the design alone: only where it varies (the problem with
    # the design fixed, for the sensitivities, has none)
    envelope = [c for c in ENVELOPE if c in st.constraints] if st.variables else []
    flat_needed = (
        st.objective in ("load_disparity", "slope_range")
        or {"max_disparity", "min_flat_load"} & set(st.constraints)
        or envelope
    )
    if st.bogie_range:
        heights = _limit_heights(st, sym.theta, sym.v, P, sym.p)
        joint_limit_rows(
            st, sym.theta, sym.wl, sym.os_, heights, P, rows.g, rows.names, rows.lb, rows.ub
        )
    if not flat_needed:
        return {}
    return flat_block(
        st, sym.theta, sym.wl, sym.os_, sym.v, P, envelope, rows.g, rows.names, rows.lb, rows.ub
    )


def _initial_guess(sym: _Symbols, x) -> ca.Function:
    """``(x, p) -> (M, b)`` of every force block (the equilibria at the initial point,
    for :func:`initial_forces`)."""
    Ms, bs = [], []
    for M, b in _equilibria(sym.st, sym.theta, sym.wl, sym.os_, sym.v, sym.P, sym.p):
        Ms.append(ca.vec(M))
        bs.append(b)
    return ca.Function(
        "init",
        [x, sym.p],
        [ca.vertcat(*Ms) if Ms else ca.DM.zeros(0), ca.vertcat(*bs) if bs else ca.DM.zeros(0)],
    )


def _build(st: Structure) -> NLP:
    """The NLP of ``st``: the objective's rows, then the design's, over the variables
    ``x = (u, v, the forces of each block)``."""
    sym = _symbols(st)
    rows = _Rows()
    obj = _objective_rows(sym, rows)
    envelope_rows = _design_rows(sym, rows)
    x = ca.vertcat(sym.u, sym.v, *rows.X)
    names_x = [
        *st.variables,
        "objective",
        *(f"{t}: x{i}" for t, _ in rows.blocks for i in range(6)),
    ]
    return NLP(
        st,
        {"x": x, "p": sym.p, "f": obj, "g": ca.vertcat(*rows.g)},
        rows.names,
        np.array(rows.lb),
        np.array(rows.ub),
        names_x,
        len(st.variables),
        st.n_heights,
        [t for t, _ in rows.blocks],
        _initial_guess(sym, x),
        envelope_rows,
    )


def flat_block(st, theta, wl, os_, v, P, envelope, g, names, lb, ub) -> dict:
    """The flat-ground rows: the reach of the flat pose, the load disparity (the
    objective's epigraph or the ``max_disparity`` bound), ``min_flat_load`` and the
    ``envelope`` rows; returns the envelope rows' ``{row index: (constraint, +1 for an
    upper limit, -1 for a lower)}``."""
    envelope_rows = {}
    Ls = P["scale:length"]
    fl = flat_model(theta, wl, os_)
    W3 = (P["W_b"] + 3 * P["W_w"]) / 3
    for i in range(2):
        g.append(fl["s"][i] ** 2)
        names.append(f"flat: {('A-B reach (Eq. 6)', 'C reach (Eq. 7)')[i]}")
        lb.append(-math.inf)
        ub.append(1.0)
    for i, w in enumerate("ABC"):
        dev = (fl["Z"][i] - W3) / W3
        if st.objective == "load_disparity":
            g += [v - dev, v + dev]
            names += [f"flat: R_{w} disparity (+)", f"flat: R_{w} disparity (-)"]
            lb += [0.0, 0.0]
            ub += [math.inf, math.inf]
        if "max_disparity" in st.constraints:
            g += [P["max_disparity"] - dev, P["max_disparity"] + dev]
            names += [f"flat: R_{w} <= max_disparity", f"flat: R_{w} >= -max_disparity"]
            lb += [0.0, 0.0]
            ub += [math.inf, math.inf]
        if "min_flat_load" in st.constraints:
            g.append(fl["Z"][i] / (3 * W3) - P["min_flat_load"])
            names.append(f"flat: R_{w} >= min_flat_load")
            lb.append(0.0)
            ub.append(math.inf)
    # the flat pose's points (A, B, C, D, E as x, z; the ground at z = 0), from the
    # generated ``pose``: the wheelbase x_C - x_A, the height of the pivot D and of
    # the hinges E (the apex of the bogie, the lower end of the rocker) and D
    pts = fl["points"]
    quantities = {
        "max_wheelbase": [("wheelbase", pts[4] - pts[0])],
        "min_pivot_height": [("pivot D height", pts[7])],
        "max_pivot_height": [("pivot D height", pts[7])],
        "min_clearance": [("E clearance", pts[9]), ("D clearance", pts[7])],
    }
    for c in envelope:
        upper = c.startswith("max_")
        for label, q in quantities[c]:
            envelope_rows[len(g)] = (c, 1.0 if upper else -1.0)
            g.append((P[c] - q) / Ls if upper else (q - P[c]) / Ls)
            names.append(f"flat: {label} {'<=' if upper else '>='} {c}")
            lb.append(0.0)
            ub.append(math.inf)
    return envelope_rows


def slope_reactions(theta, wl, os_, slope):
    """The vertical reactions (3, N) on a uniform slope of ``slope`` rad (positive: the
    ground rising toward the rear), from the generated ``design_slope``: the flat pose
    turned about wheel A's contact (the suspension does not articulate), every tangent
    angle the slope (as :func:`rbtools.statics.reactions_on_slope`)."""
    ins = {"theta": theta, "wl": wl, "one_sided": os_, "slope": slope}
    return function("design_slope").call(ins)["Z"]


def slope_rows(st, theta, wl, os_, s, P, p, g, names, lb, ub) -> None:
    """Every wheel loaded (``R_i / W >= 0``) on the uniform slopes ``+-a_m s`` of the
    checked fractions ``a_m`` (:func:`checked_height`'s parameters with ``b = 0``)."""
    W = P["W_b"] + 3 * P["W_w"]
    for m in range(st.n_heights):
        a = p[len(P_NAMES) + 2 * m]
        for sign, side in ((1.0, "+"), (-1.0, "-")):
            Z = slope_reactions(theta, wl, os_, sign * a * s)
            for i, w in enumerate("ABC"):
                g.append(Z[i] / W)
                names.append(f"slope#{m} ({side}): R_{w} >= 0")
                lb.append(0.0)
                ub.append(math.inf)


def _limit_heights(st, theta, v, P, p) -> list:
    """The step heights of the force blocks (the checked heights of the climbable
    height, the step of ``min_friction``, ``min_height``), in their order."""
    heights = []
    if st.objective == "climbable_height":
        heights += [checked_height(p, m, P["scale:value"] * v, theta) for m in range(st.n_heights)]
    elif st.objective == "min_preload":
        heights += [checked_height(p, m, P["step_height"], theta) for m in range(st.n_heights)]
    elif st.objective == "min_friction":
        heights.append(P["step_height"])
    if "min_height" in st.constraints:
        heights.append(P["min_height"])
    return heights


def joint_limit_rows(st, theta, wl, os_, heights, P, g, names, lb, ub) -> None:
    """The joint limits (docs/model.md, "Joint limits"): at each height, each phase's
    bogie turn from the flat pose, ``psi - psi0`` (both the generated functions'
    ``psi``, :func:`rbtools.step.designs.phase_model` and ``flat_model``), within the
    rover's ``bogie_range`` (the parameters ``bogie_min``, ``bogie_max``, rad): two rows
    ``turn - bogie_min >= 0`` and ``bogie_max - turn >= 0`` per phase."""
    psi0 = flat_model(theta, wl, os_)["psi"]
    for m, H in enumerate(heights):
        for wheel in Direction(st.direction).order:
            turn = phase_model(wheel, st.direction, theta, wl, os_, H)["psi"] - psi0
            tag = f"limit h#{m}: {wheel} pressed"
            g += [turn - P["bogie_min"], P["bogie_max"] - turn]
            names += [f"{tag}: bogie >= bogie_min", f"{tag}: bogie <= bogie_max"]
            lb += [0.0, 0.0]
            ub += [math.inf, math.inf]


def limit_params(rover) -> dict:
    """``bogie_min``, ``bogie_max`` (rad) of the parameter vector: the rover's
    ``bogie_range`` (a whole turn either way, never binding, without one)."""
    lo, hi = rover.bogie_range or (-2 * math.pi, 2 * math.pi)
    return {"bogie_min": float(lo), "bogie_max": float(hi)}


def _equilibria(st, theta, wl, os_, v, P, p):
    """(M, b) of every force block, in the order of the blocks (for the initial guess)."""
    for H in _limit_heights(st, theta, v, P, p):
        for wheel in Direction(st.direction).order:
            ph = phase_model(wheel, st.direction, theta, wl, os_, H)
            yield ph["M"], ph["b"]


_lock = threading.RLock()
_tls = threading.local()


@functools.cache
def _nlp(st: Structure) -> NLP:
    return _build(st)


def variable_bounds(prob: NLP, lo, hi) -> tuple[np.ndarray, np.ndarray]:
    """``(lbx, ubx)`` of ``prob``: the design within ``[lo, hi]`` (scaled), the
    objective variable >= 0, every contact's normal forces >= 0, the rest free."""
    lbx = np.full(len(prob.names_x), -np.inf)
    ubx = np.full(len(prob.names_x), np.inf)
    lbx[: prob.n_var], ubx[: prob.n_var] = lo, hi
    lbx[prob.n_var] = 0.0
    base = prob.n_var + 1
    for k in range(len(prob.force_blocks)):
        lbx[base + 6 * k : base + 6 * k + 3] = 0.0  # N >= 0
    return lbx, ubx


def count_solve(counts: dict, stats: dict) -> None:
    """Add one IPOPT solve's ``stats`` to ``counts`` (``iterations`` and the
    ``n_call_<key>`` of each other key but ``verification``, which is not IPOPT's)."""
    for key in counts:
        if key == "iterations":
            counts[key] += int(stats.get("iter_count", 0))
        elif key != "verification":
            counts[key] += int(stats.get(f"n_call_{key}", 0))


def ipopt_options(options: tuple) -> dict:
    """The solver options of every design NLP, the caller's IPOPT ``options`` (pairs)
    over the defaults."""
    return {
        "expand": True,
        "print_time": False,
        "error_on_fail": False,
        # a NaN at a trial point (a pose that does not close) is IPOPT's to handle by
        # backtracking; CasADi would print it as a warning on stderr
        "show_eval_warnings": False,
        # exact bounds (no relaxation) and a tight violation: the optimum must pass the
        # numeric checks of rbtools.step.limits, whose tolerance is ~1e-11 N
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


def check_ipopt_options(options) -> tuple:
    """The caller's IPOPT options (a dict of option names, or None) as sorted pairs;
    ValueError naming ``ipopt_options`` for anything else."""
    if options is None:
        return ()
    if not isinstance(options, dict) or not all(isinstance(k, str) for k in options):
        raise ValueError(f"ipopt_options must be a dict of IPOPT option names, got {options!r}")
    for k, v in options.items():
        if isinstance(v, bool) or not isinstance(v, (int, float, str)):
            raise ValueError(f"ipopt_options[{k!r}] must be a number or a string, got {v!r}")
    return tuple(sorted(options.items()))


def nlpsol(name: str, nlp: dict, options: tuple) -> ca.Function:
    """IPOPT on ``nlp`` with :func:`ipopt_options`; an option IPOPT refuses is a
    ValueError naming ``ipopt_options`` (CasADi's RuntimeError otherwise)."""
    try:
        return ca.nlpsol(name, "ipopt", nlp, ipopt_options(options))
    except RuntimeError as exc:
        why = str(exc).strip().splitlines()[-1][:300]
        given = dict(options)
        raise ValueError(f"ipopt_options were refused by IPOPT ({given!r}): {why}") from None


def solver(st: Structure, options: tuple) -> tuple[NLP, ca.Function]:
    """The NLP of ``st`` (built once, under the module lock) and this thread's IPOPT."""
    cache = getattr(_tls, "solvers", None)
    if cache is None:
        cache = _tls.solvers = {}
    key = (st, options)
    S = cache.get(key)
    with _lock:
        prob = _nlp(st)
        if S is None:
            S = nlpsol(f"design_{st.objective}", prob.nlp, options)
            cache[key] = S
    return prob, S


# -- the problem's numbers as parameters, an initial point -------------------------------
def params(st, rover, wl, f, ff, H, levels, scales, Fs, Ls, Vs, fractions) -> np.ndarray:
    """The parameter vector of one problem (:data:`P_NAMES`, then the checked heights'
    ``(a, b)`` of ``fractions``)."""
    vals = {f"theta:{n}": float(getattr(rover, n)) for n in DESIGN_FIELDS}
    vals.update(
        W_b=wl[0],
        W_w=wl[1],
        one_sided=1.0 if rover.spring_one_sided else 0.0,
        friction=f,
        face_friction=ff,
        step_height=H,
        **levels,
        **limit_params(rover),
    )
    vals.update({f"scale:{n}": scales[n] for n in DESIGN_FIELDS})
    vals.update({"scale:force": Fs, "scale:length": Ls, "scale:value": Vs})
    checked = [float(x) for ab in fractions for x in ab]
    return np.array([vals[n] for n in P_NAMES] + checked, dtype=float)


def initial_forces(prob: NLP, x: np.ndarray, P: np.ndarray, Fs: float) -> np.ndarray:
    """Forces near the middle of each phase's admissible set: the least-squares
    equilibrium closest to equal normal loads (scaled by ``Fs``)."""
    n_blocks = len(prob.force_blocks)
    if not n_blocks:
        return x
    Mv, bv = (np.asarray(a, dtype=float).ravel() for a in prob.init(x, P))
    x = x.copy()
    base = prob.n_var + 1
    for k in range(n_blocks):
        M = Mv[24 * k : 24 * k + 24].reshape(6, 4).T
        b = bv[4 * k : 4 * k + 4]
        ref = np.array([1, 1, 1, 0, 0, 0]) * (abs(b[1]) / 3 if np.isfinite(b[1]) else Fs / 3)
        if np.isfinite(M).all() and np.isfinite(b).all():
            sol = ref + np.linalg.lstsq(M, b - M @ ref, rcond=None)[0]
            sol[:3] = np.maximum(sol[:3], 1e-3 * Fs)
        else:
            sol = ref
        x[base + 6 * k : base + 6 * k + 6] = sol / Fs
    return x

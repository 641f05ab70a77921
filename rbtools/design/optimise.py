"""Design the rover, not only the spring: gradient-based optimisation of the geometry,
the payload position and the spring over the generated model (issue 14).

:func:`optimise_design` builds a CasADi NLP whose constraints are the generated
functions themselves (``step_phase_<wheel>_<direction>`` with its hoisted ``_consts``,
``pose``, ``reactions_rows_contact``; :mod:`rbtools.step.designs`) called on CasADi
symbols: every gradient and Hessian IPOPT uses is CasADi's exact automatic derivative
of the symbolic model, not a finite difference.  It is solved with IPOPT
(``casadi.nlpsol("ipopt")``) from several starts.

Objectives
----------
``"climbable_height"``
    maximise the step height ``h`` such that every phase (A, B, C pressed with the
    bogie forward) can start: for each phase ``k`` and each checked height the contact
    forces ``x_k = (N_A, N_B, N_C, T_A, T_B, T_C)`` are NLP variables with
    ``M_eq x_k = b_eq`` (the general equilibrium of the pressed pose), ``N >= 0``,
    ``|T_i| <= f N_i`` (``f_face`` on the pressed wheel); the pose reachable
    (``s4^2, s5^2 <= 1``), the wheels on top past the edge, and ``h <= h_max`` (Eq. 20).
    :func:`rbtools.climbable_height` asks that every step *up to* ``h`` can be started,
    and the set of feasible heights need not be an interval (a band of infeasible
    heights below a feasible one occurs: the pressed wheel's face contact changes with
    the height).  The NLP therefore checks the phases at a set of fractions of ``h``
    (``n_heights``, default 8); after each solve the optimum is checked on a dense scan
    and with :func:`rbtools.climbable_height`, and a height that fails is added to the
    set (an exchange method for the semi-infinite constraint), until none does.
``"min_friction"``
    minimise the friction coefficient ``f`` (ground and face alike) with which every
    phase can start at the given ``step_height`` (:func:`rbtools.min_friction`).
``"load_disparity"``
    minimise the flat-ground load disparity ``max_i |R_i - W/3| / (W/3)`` (epigraph
    variable), the reactions from the generated ``reactions_rows_contact``.

Constraints (``constraints=``): ``"max_disparity"`` (flat-ground disparity <= value),
``"min_flat_load"`` (every flat-ground reaction >= value * W), ``"min_height"`` (every
phase can start at this step height, m, with ``friction``): with
``objective="load_disparity"`` and ``"min_height"`` this is an epsilon-constraint point
of the front of the two objectives.  The envelope and clearance (m), on the points of
the flat-ground pose from the generated ``pose`` (wheel A's centre at x = 0, the ground
at z = 0): ``"max_wheelbase"`` (``x_C - x_A``), ``"min_pivot_height"`` and
``"max_pivot_height"`` (the height of the rocker pivot D, where the body hangs),
``"min_clearance"`` (the ground clearance under the bogie and the rocker: both hinges,
E, the bogie's apex and the rocker's lower end, and D, at least this high; the links
run straight between the hinges and the wheel centres, so E and D are the lowest
points of the linkage off the wheels).  :func:`envelope` gives the three quantities of a
rover.

The NLP is built once per structure (objective, variables, constraints, direction,
number of checked heights) under a module lock; the numbers (the rover, friction, step
height, bounds, scales) are its parameters, so a second call with another rover or
friction reuses it.  Each thread gets its own IPOPT instance.

On the command line: ``rbtools design`` (the optimum, the trade-off front, the
sensitivities and a sweep in a short report) and ``rbtools sweep`` (rbtools/cli.py).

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
from rbtools.assumptions import Assumptions, MassModel
from rbtools.pose import flat_pose
from rbtools.rover import LIMITS, Rover
from rbtools.statics import loads
from rbtools.step.designs import (
    DESIGN_FIELDS,
    design_rows,
    flat_loads_designs,
    flat_model,
    h_max_expr,
    phase_grip_scales,
    phase_model,
)
from rbtools.step.limits import climbable_height, min_friction
from rbtools.step.phase import Direction
from rbtools.traction import FRICTION_MAX

__all__ = [
    "DESIGN_VARIABLES",
    "OBJECTIVES",
    "DesignOptimum",
    "design_gradient",
    "envelope",
    "finite_differences",
    "optimise_design",
]

#: the design variables (Rover fields that are inputs of the generated functions)
DESIGN_VARIABLES = DESIGN_FIELDS
OBJECTIVES = ("climbable_height", "min_friction", "load_disparity")
#: the envelope and clearance constraints (m), on the flat-ground pose's points
ENVELOPE = ("max_wheelbase", "min_pivot_height", "max_pivot_height", "min_clearance")
CONSTRAINTS = ("max_disparity", "min_flat_load", "min_height", *ENVELOPE)

#: the relative half-width of the default bounds (+-30 % of the start)
DEFAULT_SPAN = 0.3


@dataclass(frozen=True)
class DesignOptimum:
    """Result of :func:`optimise_design`.

    Attributes
    ----------
    rover : Rover
        The optimal design (the start rover with the variables changed).
    value : float
        The objective at the optimum, SI: m (climbable height), - (friction or
        disparity).  For the climbable height the value the NLP reached, confirmed by
        :func:`rbtools.climbable_height` (``verification``).
    gradient : tuple of float
        d value / d variable at the optimum, in the order of ``variables`` (m per m, per
        rad, per N*m, ...): the derivative of the objective itself (the problem that
        defines it with the design held fixed, without the constraints of the design;
        the multipliers, ``lam_p`` of IPOPT's solution).  Where two limits of the
        objective bind together (e.g. the geometric limit and a phase's grip) it has a
        kink and this is one of its one-sided derivatives; where the climbable height
        jumps it is not a derivative of anything (compare :func:`finite_differences`).
    variables : tuple of str
    bounds : dict
        Variable -> (lower, upper) used.
    active_constraints : tuple of str
        Constraints and variable bounds that hold as equalities at the optimum.
    multipliers : dict
        Active constraint or bound -> how much the objective improves (the height rises,
        the friction or disparity falls) per unit of relaxing it: for a bound per unit
        of the variable (SI), for an envelope or clearance row per metre, for another
        constraint per unit of it as the NLP writes it (equilibrium and grip rows in
        units of the weight, gaps in units of the mean link length, reach ratios
        squared, disparities as they are).
    sensitivities : dict
        d value / d field for every design field (also those not optimised), the loads
        (``W_b``, ``W_w``, N) and the friction (``friction``, ``face_friction``) or
        step height where they enter the objective, as ``gradient``; for each
        constraint given, the derivative of the optimal value with respect to its
        level (the multipliers of the whole problem: > 0 for the height under a
        ``max_`` limit, < 0 under a ``min_`` one).
    evaluations : int
        Model evaluations: points at which IPOPT evaluated the NLP's constraints (each
        one evaluates every phase at every checked height), over all starts and
        exchange rounds; the derivative evaluations at those points are counted in
        ``evaluations_detail``.  Verification calls are not included (see there).
    evaluations_detail : dict
        IPOPT's call counts (``nlp_f``, ``nlp_g``, ``nlp_grad_f``, ``nlp_jac_g``,
        ``nlp_hess_l``), the iterations and the verification evaluations.
    history : list of dict
        One entry per solve: start, round, IPOPT status, value, iterations, evaluations.
    verification : dict
        The existing numeric functions on the optimal rover (``climbable_height``,
        ``min_friction``, flat loads and disparity) and whether the NLP's value agrees.
    notes : tuple of str
        E.g. where the feasible set in h was found not to be an interval.
    assumptions : Assumptions
    """

    rover: Rover
    value: float
    gradient: tuple[float, ...]
    variables: tuple[str, ...]
    bounds: dict
    active_constraints: tuple[str, ...]
    multipliers: dict
    sensitivities: dict
    evaluations: int
    evaluations_detail: dict
    history: list = field(repr=False)
    verification: dict = field(repr=False)
    notes: tuple[str, ...] = ()
    objective: str = "climbable_height"
    assumptions: Assumptions | None = None


# -- the NLP, one per structure -----------------------------------------------------------
@dataclass(frozen=True)
class _Structure:
    objective: str
    variables: tuple[str, ...]
    constraints: tuple[str, ...]
    direction: str
    n_heights: int  # checked heights of the climbable height (0 for the others)


#: parameter vector layout (the numbers of one problem)
_P_NAMES = (
    *(f"theta:{f}" for f in DESIGN_FIELDS),
    "W_b", "W_w", "one_sided", "friction", "face_friction", "step_height",
    "max_disparity", "min_flat_load", "min_height", *ENVELOPE,
    *(f"scale:{f}" for f in DESIGN_FIELDS),
    "scale:force", "scale:length", "scale:value",
)  # fmt: skip


@dataclass
class _NLP:
    structure: _Structure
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


def _checked(p, m: int, h, theta):
    """The ``m``-th checked step height ``a h + b r`` (its ``(a, b)`` parameters): a
    fraction of the objective's height, or the wheel radius (where the face contact
    turns from the edge to the vertical face, a kink of the model)."""
    k = len(_P_NAMES) + 2 * m
    return p[k] * h + p[k + 1] * theta[4]


def _p_index(name: str) -> int:
    return _P_NAMES.index(name)


def _climb_block(st, theta, wl, os_, H, f, ff, Fs, Ls, label, X, g, names, lb, ub, blocks):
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
            for sgn, side in ((-1.0, "+"), (1.0, "-")):
                g.append((mu * xs[i] + sgn * xs[3 + i]) / Fs)
                names.append(f"{tag}: {w} grip ({side})")
                lb.append(0.0)
                ub.append(math.inf)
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


def _build(st: _Structure) -> _NLP:
    p = ca.MX.sym("p", len(_P_NAMES) + 2 * st.n_heights)
    P = {n: p[i] for i, n in enumerate(_P_NAMES)}
    u = ca.MX.sym("u", len(st.variables))
    v = ca.MX.sym("v")  # the objective variable (scaled)
    theta_l = []
    for name in DESIGN_FIELDS:
        if name in st.variables:
            theta_l.append(P[f"scale:{name}"] * u[st.variables.index(name)])
        else:
            theta_l.append(P[f"theta:{name}"])
    theta = ca.vertcat(*theta_l)
    wl = ca.vertcat(P["W_b"], P["W_w"])
    os_ = P["one_sided"]
    Fs, Ls, Vs = P["scale:force"], P["scale:length"], P["scale:value"]
    X, g, names, lb, ub, blocks = [], [], [], [], [], []
    f, ff = P["friction"], P["face_friction"]
    if st.objective == "climbable_height":
        h = Vs * v
        for m in range(st.n_heights):
            _climb_block(st, theta, wl, os_, _checked(p, m, h, theta), f, ff, Fs, Ls, f"h#{m}",
                         X, g, names, lb, ub, blocks)  # fmt: skip
        g.append((h_max_expr(theta) - h) / Ls)
        names.append("h <= h_max (Eq. 20)")
        lb.append(0.0)
        ub.append(math.inf)
        obj = -v
    elif st.objective == "min_friction":
        _climb_block(st, theta, wl, os_, P["step_height"], v, v, Fs, Ls, "step", X, g, names,
                     lb, ub, blocks)  # fmt: skip
        obj = v
    else:
        obj = v
    if "min_height" in st.constraints:
        _climb_block(st, theta, wl, os_, P["min_height"], f, ff, Fs, Ls, "min_height", X, g,
                     names, lb, ub, blocks)  # fmt: skip
    # the envelope rows constrain the design alone: only where it varies (the problem with
    # the design fixed, for the sensitivities, has none)
    envelope = [c for c in ENVELOPE if c in st.constraints] if st.variables else []
    flat_needed = (
        st.objective == "load_disparity"
        or {"max_disparity", "min_flat_load"} & set(st.constraints)
        or envelope
    )
    envelope_rows = {}
    if flat_needed:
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
    x = ca.vertcat(u, v, *X)
    names_x = [*st.variables, "objective", *(f"{t}: x{i}" for t, _ in blocks for i in range(6))]
    nlp = {"x": x, "p": p, "f": obj, "g": ca.vertcat(*g)}
    # an initial guess of the forces: the equilibria at the initial point
    Ms, bs = [], []
    for wheel_block in _equilibria(st, theta, wl, os_, v, P, p):
        Ms.append(ca.vec(wheel_block[0]))
        bs.append(wheel_block[1])
    init = ca.Function("init", [x, p], [ca.vertcat(*Ms) if Ms else ca.DM.zeros(0),
                                        ca.vertcat(*bs) if bs else ca.DM.zeros(0)])  # fmt: skip
    return _NLP(st, nlp, names, np.array(lb), np.array(ub), names_x, len(st.variables),
                st.n_heights, [t for t, _ in blocks], init, envelope_rows)  # fmt: skip


def _equilibria(st, theta, wl, os_, v, P, p):
    """(M, b) of every force block, in the order of the blocks (for the initial guess)."""
    Vs = P["scale:value"]
    heights = []
    if st.objective == "climbable_height":
        heights += [_checked(p, m, Vs * v, theta) for m in range(st.n_heights)]
    elif st.objective == "min_friction":
        heights.append(P["step_height"])
    if "min_height" in st.constraints:
        heights.append(P["min_height"])
    for H in heights:
        for wheel in Direction(st.direction).order:
            ph = phase_model(wheel, st.direction, theta, wl, os_, H)
            yield ph["M"], ph["b"]


_lock = threading.RLock()
_tls = threading.local()


@functools.cache
def _nlp(st: _Structure) -> _NLP:
    return _build(st)


def _solver(st: _Structure, options: tuple) -> tuple[_NLP, ca.Function]:
    """The NLP of ``st`` (built once, under the module lock) and this thread's IPOPT."""
    cache = getattr(_tls, "solvers", None)
    if cache is None:
        cache = _tls.solvers = {}
    key = (st, options)
    S = cache.get(key)
    with _lock:
        prob = _nlp(st)
        if S is None:
            opts = {
                "expand": True,
                "print_time": False,
                "error_on_fail": False,
                # exact bounds (no relaxation) and a tight violation: the optimum must
                # pass the numeric checks of rbtools.step.limits, whose tolerance is ~1e-11 N
                "ipopt": {"print_level": 0, "sb": "yes", "tol": 1e-10,
                          "constr_viol_tol": 1e-11, "bound_relax_factor": 0.0,
                          "acceptable_tol": 1e-7, "max_iter": 500, **dict(options)},
            }  # fmt: skip
            S = ca.nlpsol(f"design_{st.objective}", "ipopt", prob.nlp, opts)
            cache[key] = S
    return prob, S


# -- the problem's numbers ----------------------------------------------------------------
def _default_scale(rover: Rover, name: str) -> float:
    v = abs(getattr(rover, name))
    if name in ("spring_preload", "spring_k"):
        return v or rover.weight * rover.r
    if name == "e":
        return v or rover.r
    return v


def _check_bounds(rover: Rover, variables, bounds) -> dict:
    out = {}
    bounds = dict(bounds or {})
    unknown = set(bounds) - set(variables)
    if unknown:
        raise ValueError(f"bounds given for {sorted(unknown)}, not among the variables")
    for name in variables:
        x0 = getattr(rover, name)
        if name in bounds:
            try:
                lo, hi = (float(b) for b in bounds[name])
            except (TypeError, ValueError):
                raise ValueError(f"bounds[{name!r}] must be (lower, upper), got "
                                 f"{bounds[name]!r}") from None  # fmt: skip
        else:
            s = DEFAULT_SPAN * (abs(x0) or _default_scale(rover, name))
            lo, hi = x0 - s, x0 + s
            if name in ("gamma", "beta"):
                lo, hi = max(lo, 1e-3), min(hi, math.pi - 1e-3)
            if name in LIMITS:
                lo, hi = max(lo, LIMITS[name][0]), min(hi, LIMITS[name][1])
            if name in ("L1", "L2", "L3", "L4", "r", "spring_k"):
                lo = max(lo, 0.0 if name == "spring_k" else 1e-6)
        if not (math.isfinite(lo) and math.isfinite(hi) and lo <= hi):
            raise ValueError(f"bounds[{name!r}] must be finite with lower <= upper, got "
                             f"({lo!r}, {hi!r})")  # fmt: skip
        out[name] = (lo, hi)
    return out


def _rover_at(rover: Rover, variables, values) -> Rover:
    return rover.with_(**{n: float(x) for n, x in zip(variables, values)})


def _params(st, rover, wl, f, ff, H, levels, scales, Fs, Ls, Vs, fractions) -> np.ndarray:
    vals = {f"theta:{n}": float(getattr(rover, n)) for n in DESIGN_FIELDS}
    vals.update(W_b=wl[0], W_w=wl[1], one_sided=1.0 if rover.spring_one_sided else 0.0,
                friction=f, face_friction=ff, step_height=H, **levels)  # fmt: skip
    vals.update({f"scale:{n}": scales[n] for n in DESIGN_FIELDS})
    vals.update({"scale:force": Fs, "scale:length": Ls, "scale:value": Vs})
    checked = [float(x) for ab in fractions for x in ab]
    return np.array([vals[n] for n in _P_NAMES] + checked, dtype=float)


def _initial_forces(prob: _NLP, x: np.ndarray, P: np.ndarray, Fs: float) -> np.ndarray:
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


def _starts(n: int, lo: np.ndarray, hi: np.ndarray, x0: np.ndarray, seed: int) -> np.ndarray:
    """The start and ``n - 1`` Latin-hypercube points in the box."""
    rng = np.random.default_rng(seed)
    d = lo.size
    pts = [np.clip(x0, lo, hi)]
    if n > 1:
        m = n - 1
        cut = (np.argsort(rng.random((d, m)), axis=1).T + rng.random((m, d))) / m
        pts += list(lo + cut * (hi - lo))
    return np.array(pts)


def _check_objective(objective, variables, constraints, friction, face_friction, step_height):
    if objective not in OBJECTIVES:
        raise ValueError(f"objective must be one of {', '.join(map(repr, OBJECTIVES))}, "
                         f"got {objective!r}")  # fmt: skip
    variables = tuple(variables)
    bad = [v for v in variables if v not in DESIGN_VARIABLES]
    if bad or len(set(variables)) != len(variables):
        raise ValueError(f"variables must be distinct names among {', '.join(DESIGN_VARIABLES)}, "
                         f"got {variables!r}")  # fmt: skip
    if not variables:
        raise ValueError("variables must name at least one design variable")
    cons = dict(constraints or {})
    bad = [c for c in cons if c not in CONSTRAINTS]
    if bad:
        raise ValueError(f"constraints must be among {', '.join(CONSTRAINTS)}, got {bad}")
    for c, v in cons.items():
        positive = c in ENVELOPE or c == "min_height"
        if (isinstance(v, bool) or not isinstance(v, (int, float)) or not math.isfinite(v)
                or v < 0 or (positive and v <= 0)):  # fmt: skip
            limit = "a positive length in m" if positive else "a number >= 0"
            raise ValueError(f"constraints[{c!r}] must be {limit}, got {v!r}")
    lo, hi = cons.get("min_pivot_height"), cons.get("max_pivot_height")
    if lo is not None and hi is not None and lo > hi:
        raise ValueError(f"constraints['min_pivot_height'] = {lo!r} m is above "
                         f"constraints['max_pivot_height'] = {hi!r} m")  # fmt: skip
    for name, v in (("friction", friction), ("face_friction", face_friction)):
        if v is None and name == "face_friction":
            continue
        if isinstance(v, bool) or not isinstance(v, (int, float)) or not 0 <= v <= FRICTION_MAX:
            raise ValueError(f"{name} must be a coefficient in [0, {FRICTION_MAX:g}], got {v!r}")
    if step_height is not None and not (
        isinstance(step_height, (int, float)) and step_height > 0 and math.isfinite(step_height)
    ):
        raise ValueError(f"step_height must be a positive height in m, got {step_height!r}")
    return variables, cons


def optimise_design(
    rover: Rover,
    objective: str = "climbable_height",
    variables: tuple[str, ...] = ("L1", "L2", "L3", "L4"),
    bounds: dict | None = None,
    friction: float = 0.55,
    *,
    face_friction: float | None = None,
    step_height: float | None = None,
    constraints: dict | None = None,
    direction: Direction | str = asm.DIRECTION,
    mass_model: MassModel = asm.MASS_MODEL,
    starts: int = 4,
    seed: int = 0,
    n_heights: int = 8,
    max_rounds: int = 6,
    verify: bool = True,
    ipopt_options: dict | None = None,
) -> DesignOptimum:
    """Optimise the rover's design over the generated model with exact derivatives.

    Parameters
    ----------
    rover : Rover
        The start design; the fields not among ``variables`` stay as they are.
    objective : "climbable_height" (maximised, m), "min_friction" (minimised: the
        least friction to climb ``step_height``) or "load_disparity" (minimised: flat
        ground, ``max_i |R_i - W/3| / (W/3)``)
    variables : names among :data:`DESIGN_VARIABLES` (L1, L2, L3, L4, r, gamma, beta,
        e, spring_preload, spring_k)
    bounds : {variable: (lower, upper)}, optional
        In SI; default +-30 % of the start (for a start of 0: +-30 % of ``r`` for
        ``e``, of ``W r`` for the spring), within :data:`rbtools.rover.LIMITS`.
    friction : float
        Ground friction coefficient (climbable height, ``min_height``).
    face_friction : float, optional
        On the face of the step; default ``friction``.
    step_height : float, optional
        The step of ``"min_friction"`` (m), default the start rover's ``r``.
    constraints : dict, optional
        ``{"max_disparity": d, "min_flat_load": fraction of W, "min_height": m,
        "max_wheelbase": m, "min_pivot_height": m, "max_pivot_height": m,
        "min_clearance": m}`` (module docstring).
    direction : "bogie_forward" (default) or "rocker_forward"
    mass_model : "wheels" (default) or "body"
    starts : int
        IPOPT starts: the given rover, then Latin-hypercube points in the bounds.
    seed : int
        Seed of the starts.
    n_heights : int
        Heights checked by the climbable-height NLP, as fractions ``1/n .. 1`` of ``h``
        (more are added where the verification finds a failing height).
    max_rounds : int
        Exchange rounds of the climbable height (each adds failing heights and
        re-solves from the best designs).
    verify : bool
        Evaluate the existing numeric functions on the optimum (``verification``).
    ipopt_options : dict, optional
        Extra IPOPT options (``{"max_iter": 100}``, ...).

    Returns
    -------
    DesignOptimum

    Raises
    ------
    ValueError
        for bad input, or when no start converges to a feasible design.
    """
    variables, cons = _check_objective(objective, variables, constraints, friction,
                                       face_friction, step_height)  # fmt: skip
    d = Direction.of(direction)
    asm.check_mass_model(mass_model)
    if not (isinstance(starts, int) and starts >= 1):
        raise ValueError(f"starts must be an integer >= 1, got {starts!r}")
    if not (isinstance(n_heights, int) and n_heights >= 1):
        raise ValueError(f"n_heights must be an integer >= 1, got {n_heights!r}")
    bnds = _check_bounds(rover, variables, bounds)
    cfg = _settings(rover, objective, cons, friction, face_friction, step_height, mass_model)
    f, ff, H, wl, W = cfg["f"], cfg["ff"], cfg["H"], cfg["wl"], cfg["W"]
    scales, Ls, Vs, levels, ckeys = (cfg[k] for k in ("scales", "Ls", "Vs", "levels", "ckeys"))
    opt_key = tuple(sorted((ipopt_options or {}).items()))
    sc = np.array([scales[n] for n in variables])
    lo = np.array([bnds[n][0] for n in variables]) / sc
    hi = np.array([bnds[n][1] for n in variables]) / sc
    u0 = np.array([getattr(rover, n) for n in variables]) / sc
    history: list[dict] = []
    counts = {k: 0 for k in ("nlp_f", "nlp_g", "nlp_grad_f", "nlp_jac_g", "nlp_hess_l")}
    counts["iterations"] = 0
    notes: list[str] = []

    # the checked heights (a, b): H = a h + b r
    fractions = [(float(m) / n_heights, 0.0) for m in range(1, n_heights + 1)] if objective == (
        "climbable_height") else []  # fmt: skip

    def solve(fracs, x_init_list, round_no):
        n_frac = len(fracs) if objective == "climbable_height" else 0
        st = _Structure(objective, variables, ckeys, d.value, n_frac)
        prob, S = _solver(st, opt_key)
        P = _params(st, rover, wl, f, ff, H, levels, scales, W, Ls, Vs, fracs)
        lbx = np.full(len(prob.names_x), -np.inf)
        ubx = np.full(len(prob.names_x), np.inf)
        lbx[: prob.n_var], ubx[: prob.n_var] = lo, hi
        lbx[prob.n_var] = 0.0
        base = prob.n_var + 1
        for k in range(len(prob.force_blocks)):
            lbx[base + 6 * k : base + 6 * k + 3] = 0.0  # N >= 0
        out = []
        for k, (xu, v0, forces) in enumerate(x_init_list):
            x0 = np.zeros(len(prob.names_x))
            x0[: prob.n_var], x0[prob.n_var] = xu, v0
            if forces is not None and forces.size == x0.size - base:
                x0[base:] = forces
            else:
                x0 = _initial_forces(prob, x0, P, W)
            sol = S(x0=x0, p=P, lbx=lbx, ubx=ubx, lbg=prob.lbg, ubg=prob.ubg)
            stats = S.stats()
            for key in counts:
                if key == "iterations":
                    counts[key] += int(stats.get("iter_count", 0))
                else:
                    counts[key] += int(stats.get(f"n_call_{key}", 0))
            xs = np.asarray(sol["x"], dtype=float).ravel()
            gv = np.asarray(sol["g"], dtype=float).ravel()
            viol = np.maximum(prob.lbg - gv, 0).max(initial=0) + np.maximum(gv - prob.ubg, 0).max(
                initial=0
            )
            ok = bool(stats.get("success")) or viol < 1e-7
            value = float(xs[prob.n_var] * Vs)
            history.append({
                "round": round_no, "start": k, "status": str(stats.get("return_status")),
                "feasible": ok, "value": value, "iterations": int(stats.get("iter_count", 0)),
                "evaluations": int(stats.get("n_call_nlp_g", 0)),
                "design": dict(zip(variables, (xs[: prob.n_var] * sc).tolist())),
            })  # fmt: skip
            out.append((ok, value, xs, sol, prob, P, lbx, ubx, list(fracs)))
        return out

    # initial points: the design, the objective variable and no forces
    pts = _starts(starts, lo, hi, u0, seed)
    v_init = []
    for xu in pts:
        r_k = _rover_at(rover, variables, xu * sc)
        if objective == "climbable_height":
            try:
                hk = climbable_height(r_k, f, face_friction=ff, direction=d,
                                      mass_model=mass_model).height  # fmt: skip
            except ValueError:
                hk = 0.0
            v_init.append(max(0.5 * hk, 1e-3 * rover.r) / Vs)
        else:
            v_init.append(f if objective == "min_friction" else 0.5)
    inits = [(xu, v0, None) for xu, v0 in zip(pts, v_init)]
    verify_evals = len(pts) if objective == "climbable_height" else 0

    sense = -1.0 if objective == "climbable_height" else 1.0
    best = None
    for round_no in range(max_rounds if objective == "climbable_height" else 1):
        results = solve(fractions, inits, round_no)
        feas = [r for r in results if r[0]]
        if not feas:
            if best is not None:
                break
            statuses = sorted({h["status"] for h in history})
            raise ValueError(f"optimise_design: no start converged to a feasible design "
                             f"(IPOPT: {', '.join(statuses)})")  # fmt: skip
        feas.sort(key=lambda r: sense * r[1])
        best = feas[0]
        if objective != "climbable_height":
            break
        # the exchange: is every height up to h feasible for this design?
        xs = best[2]
        r_opt = _rover_at(rover, variables, xs[: len(variables)] * sc)
        h_nlp = best[1]
        fails = _failing_fractions(r_opt, h_nlp, f, ff, d, mass_model)
        verify_evals += 1
        if not fails:
            break
        notes.append(
            f"round {round_no}: the design reaching h = {1000 * h_nlp:.4g} mm fails below it "
            f"(at {', '.join(f'{1000 * (a * h_nlp + b * r_opt.r):.4g}' for a, b in fails)} mm): "
            "the feasible "
            "set in h is not an interval there; those heights are added"
        )
        fractions = sorted(set(fractions) | set(fails))
        # re-solve from the best designs of this round (the forces re-initialised)
        inits = []
        for r in feas:  # the two best distinct designs
            if len(inits) < 2 and all(
                np.abs(r[2][: len(variables)] - q[0]).max() > 1e-6 for q in inits
            ):
                inits.append((r[2][: len(variables)], r[2][len(variables)], None))
    ok, value, xs, sol, prob, P, lbx, ubx, fractions = best
    r_opt = _rover_at(rover, variables, xs[: len(variables)] * sc)

    # sensitivities: the problem with the design fixed (its numbers as parameters)
    sens, sens_ok, _ = _sensitivities(
        xs[prob.n_var :],
        r_opt,
        objective,
        Vs,
        W,
        Ls,
        f,
        ff,
        H,
        levels,
        scales,
        wl,
        fractions,
        (),  # the objective's own derivatives: the constraints' multipliers left out
        d,
        opt_key,
        counts,
    )
    gradient = tuple(float(sens[f"{n}"]) for n in variables)
    # d optimal value / d level of each constraint: the outer problem's multipliers of
    # its parameters (lam_p = -d f*/d p)
    lam_p = np.asarray(sol["lam_p"], dtype=float).ravel()
    d_opt = Vs * lam_p if objective == "climbable_height" else -lam_p
    for c in ckeys:
        sens[c] = float(d_opt[_p_index(c)])
    # active constraints and their multipliers: the improvement of the objective (h up,
    # friction or disparity down) per unit of relaxing each (IPOPT's lam: > 0 at an
    # active upper bound, < 0 at a lower one; d f*/d bound = -lam for the minimised f)
    lam_g = np.asarray(sol["lam_g"], dtype=float).ravel()
    lam_x = np.asarray(sol["lam_x"], dtype=float).ravel()
    gv = np.asarray(sol["g"], dtype=float).ravel()
    gain = Vs if objective == "climbable_height" else 1.0
    active, mult = [], {}
    for k, (name, val, lb_, ub_, lam) in enumerate(
        zip(prob.names_g, gv, prob.lbg, prob.ubg, lam_g)
    ):
        if lb_ == ub_:
            continue
        at_lb = math.isfinite(lb_) and abs(val - lb_) <= 1e-7
        at_ub = math.isfinite(ub_) and abs(val - ub_) <= 1e-7
        if (at_lb or at_ub) and abs(lam) > 1e-9:
            active.append(name)
            m = float(gain * lam * (1.0 if at_ub else -1.0))
            if k in prob.envelope_rows:  # per metre (the row is in units of Ls)
                m /= Ls
            mult[name] = m
    for i, name in enumerate(variables):
        for side, bound in ((-1.0, lbx[i]), (1.0, ubx[i])):
            if abs(xs[i] - bound) <= 1e-7 * max(1.0, abs(bound)):
                label = f"{name} {'>=' if side < 0 else '<='} {bound * sc[i]:.6g}"
                active.append(label)
                mult[label] = float(gain * lam_x[i] * side / sc[i])  # per unit of the variable
    verification = {}
    if verify:
        verification = _verify(r_opt, objective, value, f, ff, H, d, mass_model)
        verify_evals += 1
        if not verification["agrees"]:
            notes.append(verification["note"])
            if objective == "climbable_height" and verification["climbable_height"] < value:
                value = verification["climbable_height"]  # the heights up to it can start
    if not sens_ok:
        notes.append("the sensitivity solve did not converge: gradient from the last iterate")
    counts["verification"] = verify_evals
    used = Assumptions(
        mass_model=mass_model, line="contact", direction=d.value,
        step_height=H if objective == "min_friction" else None,
        friction=f if objective != "min_friction" else None,
        face_friction=ff if objective != "min_friction" else None, weight=r_opt.weight,
        drive_rule="free (any admissible)", spring_preload=r_opt.spring_preload,
        spring_k=r_opt.spring_k, spring_one_sided=r_opt.spring_one_sided,
    )  # fmt: skip
    return DesignOptimum(
        rover=r_opt,
        value=float(value),
        gradient=gradient,
        variables=variables,
        bounds=bnds,
        active_constraints=tuple(active),
        multipliers=mult,
        sensitivities=sens,
        evaluations=int(counts["nlp_g"]),
        evaluations_detail=dict(counts),
        history=history,
        verification=verification,
        notes=tuple(notes),
        objective=objective,
        assumptions=used,
    )


def _failing_fractions(r_opt, h, f, ff, d, mass_model, n_dense: int = 240) -> list:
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
    need = phase_grip_scales(rows.take(np.zeros(hs.size, dtype=int)), hs, d.value, f, ff)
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
    ch = climbable_height(r_opt, f, face_friction=ff, direction=d, mass_model=mass_model,
                          tol=1e-9).height  # fmt: skip
    if ch < h * (1 - 1e-6) - 1e-8 and not out:
        out.append((float(min(1.0, (ch + 1e-8) / h)), 0.0))
    return out


def _sensitivities(x0, r_opt, objective, Vs, W, Ls, f, ff, H, levels, scales, wl,
                   fractions, ckeys, d, opt_key, counts):  # fmt: skip
    """d value / d (every parameter) at a design: the problem with the design held fixed
    (no design variables; the design's numbers as parameters), started at ``x0`` (the
    objective variable then the forces, or only the objective variable: the forces are
    then initialised); ``lam_p`` of its solution is ``-d f* / d p``.  Returns
    ``(sensitivities, converged, value)``."""
    n_frac = len(fractions) if objective == "climbable_height" else 0
    st = _Structure(objective, (), ckeys, d.value, n_frac)
    inner, S = _solver(st, opt_key)
    P = _params(st, r_opt, wl, f, ff, H, levels, scales, W, Ls, Vs, fractions)
    if x0.size > len(inner.names_x):  # the objective's force blocks come first
        x0 = x0[: len(inner.names_x)]
    if x0.size != len(inner.names_x):
        x1 = np.zeros(len(inner.names_x))
        x1[0] = x0[0]
        x0 = _initial_forces(inner, x1, P, W)
    lbx = np.full(x0.size, -np.inf)
    lbx[0] = 0.0
    for k in range(len(inner.force_blocks)):
        lbx[1 + 6 * k : 4 + 6 * k] = 0.0
    sol = S(x0=x0, p=P, lbx=lbx, ubx=np.inf, lbg=inner.lbg, ubg=inner.ubg)
    stats = S.stats()
    for key in counts:
        if key == "iterations":
            counts[key] += int(stats.get("iter_count", 0))
        elif key != "verification":
            counts[key] += int(stats.get(f"n_call_{key}", 0))
    lam_p = np.asarray(sol["lam_p"], dtype=float).ravel()
    # value = -Vs f* (climbable height, f = -v) or f* (the others); d f*/dp = -lam_p
    dvalue = Vs * lam_p if objective == "climbable_height" else -lam_p
    out = {n: float(dvalue[_p_index(f"theta:{n}")]) for n in DESIGN_FIELDS}
    out["W_b"] = float(dvalue[_p_index("W_b")])
    out["W_w"] = float(dvalue[_p_index("W_w")])
    if objective == "climbable_height" or "min_height" in ckeys:
        out["friction"] = float(dvalue[_p_index("friction")])
        out["face_friction"] = float(dvalue[_p_index("face_friction")])
    if objective == "min_friction":
        out["step_height"] = float(dvalue[_p_index("step_height")])
    for c in ckeys:
        out[c] = float(dvalue[_p_index(c)])
    v = float(np.asarray(sol["x"]).ravel()[0]) * Vs
    return out, bool(stats.get("success")), v


def design_gradient(
    rover: Rover,
    objective: str = "climbable_height",
    variables: tuple[str, ...] = DESIGN_VARIABLES,
    friction: float = 0.55,
    *,
    face_friction: float | None = None,
    step_height: float | None = None,
    constraints: dict | None = None,
    direction: Direction | str = asm.DIRECTION,
    mass_model: MassModel = asm.MASS_MODEL,
    n_heights: int = 8,
) -> tuple[float, dict]:
    """The objective of :func:`optimise_design` at ``rover`` and its exact derivatives
    with respect to ``variables`` (no optimisation): the NLP with the design held fixed,
    solved from the numeric value (:func:`rbtools.climbable_height`,
    :func:`rbtools.min_friction` or the flat-ground disparity), its multipliers giving
    ``d value / d parameter``.  Returns ``(value, {variable: derivative})`` in SI.
    Where the objective is not differentiable (two limits meet, or the climbable height
    jumps where a band of infeasible heights opens) the derivative is one-sided.
    ``constraints`` are checked but do not enter: they limit the design, not the
    objective."""
    variables, cons = _check_objective(objective, variables, constraints, friction,
                                       face_friction, step_height)  # fmt: skip
    d = Direction.of(direction)
    cfg = _settings(rover, objective, cons, friction, face_friction, step_height, mass_model)
    f, ff, H = cfg["f"], cfg["ff"], cfg["H"]
    ref = _numeric(rover, objective, f, ff, H, d, mass_model)
    if not math.isfinite(ref):
        raise ValueError(f"the {objective} of this rover is not defined (no feasible climb)")
    fractions = []
    if objective == "climbable_height":
        fractions = [(float(m) / n_heights, 0.0) for m in range(1, n_heights + 1)]
        if rover.r < ref:
            fractions.append((0.0, 1.0))
    counts = {k: 0 for k in ("nlp_f", "nlp_g", "nlp_grad_f", "nlp_jac_g", "nlp_hess_l")}
    counts["iterations"] = 0
    sens, ok, v = _sensitivities(
        np.array([ref / cfg["Vs"]]),
        rover,
        objective,
        cfg["Vs"],
        cfg["W"],
        cfg["Ls"],
        f,
        ff,
        H,
        cfg["levels"],
        cfg["scales"],
        cfg["wl"],
        fractions,
        (),  # the objective's derivatives do not depend on the design's constraints
        d,
        (),
        counts,
    )
    if not ok:
        raise ValueError(f"design_gradient: the fixed-design NLP did not converge at {ref!r}")
    return v, {n: sens[n] for n in variables}


def _settings(rover, objective, cons, friction, face_friction, step_height, mass_model) -> dict:
    f = float(friction)
    wl = loads(rover, mass_model)[:2]
    return {
        "f": f,
        "ff": f if face_friction is None else float(face_friction),
        "H": float(rover.r if step_height is None else step_height),
        "wl": wl,
        "W": wl[0] + 3 * wl[1],
        "scales": {n: _default_scale(rover, n) or 1.0 for n in DESIGN_FIELDS},
        "Ls": float(np.mean([rover.L1, rover.L2, rover.L3, rover.L4])),
        "Vs": rover.r if objective == "climbable_height" else 1.0,
        "levels": {c: float(cons.get(c, 0.0)) for c in CONSTRAINTS},
        "ckeys": tuple(sorted(cons)),
    }


def _numeric(rover, objective, f, ff, H, d, mass_model, tol: float = 1e-9) -> float:
    """The objective by the existing numeric functions (NaN where it does not exist)."""
    try:
        if objective == "climbable_height":
            return climbable_height(rover, f, face_friction=ff, direction=d,
                                    mass_model=mass_model, tol=tol).height  # fmt: skip
        if objective == "min_friction":
            return min_friction(rover, H, direction=d, mass_model=mass_model).friction
    except ValueError:
        return math.nan
    Z, disp, valid = flat_loads_designs(design_rows(rover, mass_model))
    return float(disp[0]) if valid[0] else math.nan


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
        return _numeric(rv, objective, f, ff, H, d, mass_model, tol)

    f0 = F(rover)
    out = {}
    for n in variables:
        x = getattr(rover, n)
        dx = rel_step * (abs(x) or _default_scale(rover, n))
        fp, fm = F(rover.with_(**{n: x + dx})), F(rover.with_(**{n: x - dx}))
        out[n] = ((fp - fm) / (2 * dx), (fp - f0) / dx, (f0 - fm) / dx)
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
    return {"wheelbase": p.C[0] - p.A[0], "pivot_height": p.D[1],
            "clearance": min(p.E[1], p.D[1])}  # fmt: skip


def _verify(r_opt, objective, value, f, ff, H, d, mass_model) -> dict:
    """The existing numeric functions on the optimal rover."""
    out: dict = {"nlp_value": float(value)}
    try:
        ch = climbable_height(r_opt, f, face_friction=ff, direction=d, mass_model=mass_model,
                              tol=1e-9)  # fmt: skip
        out["climbable_height"] = ch.height
        out["climbable_limited_by"] = ch.limited_by
        out["h_max"] = ch.geometric_limit
    except ValueError as exc:
        out["climbable_height"] = math.nan
        out["climbable_error"] = str(exc)
    try:
        mf = min_friction(r_opt, H, direction=d, mass_model=mass_model)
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
    ref = {"climbable_height": out["climbable_height"], "min_friction": out["min_friction"],
           "load_disparity": out["disparity"]}[objective]  # fmt: skip
    out["numeric_value"] = ref
    tol = 1e-6 * max(1.0, abs(ref)) if objective != "climbable_height" else 1e-8 + 1e-6 * value
    out["agrees"] = bool(abs(ref - value) <= tol) if math.isfinite(ref) else False
    if not out["agrees"]:
        out["note"] = (
            f"the numeric {objective} of the optimal rover is {ref:.9g}, the NLP's "
            f"{value:.9g}"
            + (": some height below the NLP's is not feasible (not an interval)"
               if objective == "climbable_height" and ref < value else "")
        )  # fmt: skip
    return out

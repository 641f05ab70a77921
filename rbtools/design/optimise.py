"""Design the rover, not only the spring: gradient-based optimisation of the geometry,
the payload position and the spring over the generated model.

:func:`optimise_design` builds a CasADi NLP whose constraints are the generated
functions themselves (the design functions ``design_phase_<wheel>_<direction>``,
``design_flat`` and ``design_slope``, the step phases, ``pose`` and
``reactions_rows_contact`` on a design's own inputs; :mod:`rbtools.step.designs`) called
on CasADi symbols: every gradient and Hessian IPOPT uses is CasADi's exact automatic derivative
of the symbolic model, not a finite difference.  It is solved with IPOPT
(``casadi.nlpsol("ipopt")``) from several starts.

The objectives (``"climbable_height"``, ``"min_friction"``, ``"load_disparity"``,
``"min_preload"``, ``"slope_range"``) and the constraints (``"max_disparity"``,
``"min_flat_load"``, ``"min_height"``, the envelope and clearance) are described in
docs/model.md, "Design optimisation"; robust design (``friction_margin``,
``tolerance``) is :mod:`rbtools.design.robust`'s.

The NLP is built once per structure (objective, variables, constraints, direction,
number of checked heights) under a module lock; the numbers (the rover, friction, step
height, bounds, scales) are its parameters, so a second call with another rover or
friction reuses it.  Each thread gets its own IPOPT instance.

The parts: :mod:`rbtools.design.problem` (the inputs, bounds, scales and starts),
:mod:`rbtools.design.nlp` (the NLP and its solvers), :mod:`rbtools.design.gradient`
(the exact derivatives at a fixed design: ``design_gradient``, the
sensitivities), :mod:`rbtools.design.verify` (the numeric checks, ``envelope``,
``finite_differences``); this module finds the optimum.

On the command line: ``rbtools design`` (the optimum, the trade-off front, the
sensitivities and a sweep in a short report) and ``rbtools sweep`` (:mod:`rbtools.cli`).

Units: SI (m, rad, N, N*m).
"""

from __future__ import annotations

import dataclasses
import math
import time
from dataclasses import dataclass, field

import numpy as np

from rbtools import assumptions as asm
from rbtools.assumptions import Assumptions, MassModel
from rbtools.design import robust
from rbtools.design.gradient import sensitivities
from rbtools.design.nlp import (
    Structure,
    check_ipopt_options,
    count_solve,
    initial_forces,
    p_index,
    params,
    solver,
    variable_bounds,
)
from rbtools.design.problem import (
    DESIGN_VARIABLES,
    MAXIMISED,
    OBJECTIVES,
    check_bounds,
    check_objective,
    rover_at,
    settings,
    start_points,
)
from rbtools.design.robust import MIN_SAMPLES
from rbtools.design.verify import (
    SLOPE_TOL,
    check_optimum,
    failing_fractions,
    numeric_objective,
    slope_limits_all,
    slope_margin,
)
from rbtools.rover import Rover
from rbtools.step.designs import check_drives
from rbtools.step.limits import climbable_height
from rbtools.step.phase import Direction

# DESIGN_VARIABLES and OBJECTIVES, the choices of optimise_design, live in problem.py
__all__ = ["DESIGN_VARIABLES", "OBJECTIVES", "DesignOptimum", "optimise_design"]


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
        Of ``value`` (with a ``friction_margin``, the reduced friction).
    nominal_value : float
        The objective of the optimal rover itself at the nominal friction (without a
        margin or tolerance: ``value``).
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
    nominal_value: float | None = None


@dataclass
class _Run:
    """The numbers of one :func:`optimise_design` call (checked; the variables' bounds
    and start scaled by ``sc``) and what its solves record: one entry per solve
    (``history``) and IPOPT's call counts (``counts``)."""

    rover: Rover
    objective: str
    variables: tuple[str, ...]
    bounds: dict
    ckeys: tuple[str, ...]
    direction: Direction
    mass_model: str
    f: float
    ff: float
    H: float
    wl: tuple
    W: float
    scales: dict
    Ls: float
    Vs: float
    levels: dict
    opt_key: tuple
    sc: np.ndarray
    lo: np.ndarray
    hi: np.ndarray
    u0: np.ndarray
    drives: str = asm.DRIVES
    history: list = field(default_factory=list)
    counts: dict = field(default_factory=dict)

    @property
    def climb(self) -> bool:
        """The objective is the climbable height."""
        return self.objective == "climbable_height"

    @property
    def checked(self) -> bool:
        """The objective checks heights or slopes (the climbable height, the least
        preload with every height up to the step, the slope range): checked fractions,
        exchange rounds."""
        return self.objective in ("climbable_height", "min_preload", "slope_range")

    @property
    def maximise(self) -> bool:
        """The objective is maximised (the climbable height, the slope range)."""
        return self.objective in MAXIMISED

    def rover_of(self, xs) -> Rover:
        """The rover of a solution ``xs`` (scaled; with ``"min_preload"`` its preload the
        objective variable)."""
        r = rover_at(self.rover, self.variables, xs[: len(self.variables)] * self.sc)
        if self.objective == "min_preload":
            r = r.with_(spring_preload=float(xs[len(self.variables)] * self.Vs))
        return r

    def exchange_height(self, value: float) -> float:
        """The height up to which every step must be climbable: the objective's or the
        step's."""
        return value if self.climb else self.H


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
    friction_margin: float = 0.0,
    tolerance: float | dict = 0.0,
    samples: int = MIN_SAMPLES,
    drives: str = asm.DRIVES,
) -> DesignOptimum:
    """Optimise the rover's design over the generated model with exact derivatives.

    Parameters
    ----------
    rover : Rover
        The start design; the fields not among ``variables`` stay as they are.
    objective : "climbable_height" (maximised, m), "min_friction" (minimised: the
        least friction to climb ``step_height``), "load_disparity" (minimised: flat
        ground, ``max_i |R_i - W/3| / (W/3)``), "min_preload" (minimised, N*m: the
        least spring preload with which every step up to ``step_height`` can be climbed)
        or "slope_range" (maximised, rad: every wheel loaded on every slope within +-it)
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
        The step of ``"min_friction"`` and ``"min_preload"`` (m), default the start
        rover's ``r``.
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
    friction_margin : float
        Robust design (``"climbable_height"`` only): the value must hold with the
        frictions lowered by this much (``0 <= friction_margin < friction``).
    tolerance : float or dict
        Robust design: the value must hold for every rover within ``+-tolerance`` of
        the design, in m on each length variable (L1-L4, r, e) and in rad on each angle
        (gamma, beta); the spring is left exact; ``{variable: half-width}`` (SI) gives
        each its own.  With a margin or a tolerance, ``value`` is the guaranteed
        climbable height (the least over the corners of the tolerance box at the reduced
        friction, :mod:`rbtools.design.robust`; lowered to the worst sample if a sample
        falls below it), ``nominal_value`` the optimal rover's at ``friction``, and
        ``verification`` carries ``worst`` (over the box's centre, corners and
        ``samples`` Latin-hypercube points, at the reduced friction), ``samples`` and
        ``phase_margins`` (each phase's friction minus the least it needs, at its worst
        height up to ``value`` and its worst corner).  Both 0 (the default): the
        nominal optimum, as before.
    samples : int
        Random rovers of the robust verification (>= 1000; the corners and the centre
        come on top).
    drives : "propel" (default) or "brake"
        The signs the free drives may take (docs/model.md, "Drive modes"): in the NLP's
        grip rows and every check of the answer.

    Returns
    -------
    DesignOptimum

    Raises
    ------
    ValueError
        for bad input, or when no start converges to a feasible design.
    """
    run = _setup(
        rover,
        objective,
        variables,
        bounds,
        friction,
        face_friction,
        step_height,
        constraints,
        direction,
        mass_model,
        starts,
        n_heights,
        ipopt_options,
        drives,
    )
    asm.check_flag("verify", verify)
    if not (isinstance(max_rounds, int) and not isinstance(max_rounds, bool) and max_rounds >= 1):
        raise ValueError(f"max_rounds must be an integer >= 1, got {max_rounds!r}")
    df = robust.check_margin(friction_margin, friction, face_friction)
    half = robust.check_tolerance(tolerance, run.variables)
    notes: list[str] = []
    if df > 0 or half.any():
        if not run.climb:
            raise ValueError(
                "friction_margin and tolerance apply to the objective 'climbable_height', "
                f"got objective={objective!r}"
            )
        if not (isinstance(samples, int) and samples >= MIN_SAMPLES):
            raise ValueError(f"samples must be an integer >= {MIN_SAMPLES}, got {samples!r}")
        rbs = _Robustness(df, half, samples, seed)
        return _robust_optimum(run, rbs, starts, n_heights, max_rounds)
    inits = _initial_points(run, starts, seed)
    best, verify_evals = _exchange(run, inits, n_heights, max_rounds, notes)
    return _optimum(run, best, verify, verify_evals, notes)


def _setup(
    rover,
    objective,
    variables,
    bounds,
    friction,
    face_friction,
    step_height,
    constraints,
    direction,
    mass_model,
    starts,
    n_heights,
    ipopt_options,
    drives=asm.DRIVES,
) -> _Run:
    """:func:`optimise_design`'s inputs checked, and the numbers of its problem."""
    check_drives(drives)
    variables, cons = check_objective(
        objective, variables, constraints, friction, face_friction, step_height
    )
    d = Direction.of(direction)
    asm.check_mass_model(mass_model)
    if not (isinstance(starts, int) and starts >= 1):
        raise ValueError(f"starts must be an integer >= 1, got {starts!r}")
    if not (isinstance(n_heights, int) and n_heights >= 1):
        raise ValueError(f"n_heights must be an integer >= 1, got {n_heights!r}")
    bnds = check_bounds(rover, variables, bounds)
    cfg = settings(rover, objective, cons, friction, face_friction, step_height, mass_model)
    scales = cfg["scales"]
    opt_key = check_ipopt_options(ipopt_options)
    sc = np.array([scales[n] for n in variables])
    lo = np.array([bnds[n][0] for n in variables]) / sc
    hi = np.array([bnds[n][1] for n in variables]) / sc
    u0 = np.array([getattr(rover, n) for n in variables]) / sc
    counts = {k: 0 for k in ("nlp_f", "nlp_g", "nlp_grad_f", "nlp_jac_g", "nlp_hess_l")}
    counts["iterations"] = 0
    return _Run(
        rover=rover,
        objective=objective,
        variables=variables,
        bounds=bnds,
        ckeys=cfg["ckeys"],
        direction=d,
        mass_model=mass_model,
        f=cfg["f"],
        ff=cfg["ff"],
        H=cfg["H"],
        wl=cfg["wl"],
        W=cfg["W"],
        scales=scales,
        Ls=cfg["Ls"],
        Vs=cfg["Vs"],
        levels=cfg["levels"],
        opt_key=opt_key,
        sc=sc,
        lo=lo,
        hi=hi,
        u0=u0,
        drives=drives,
        counts=counts,
    )


def _solve(run: _Run, fracs, x_init_list, round_no) -> list:
    """IPOPT from each start of ``x_init_list`` (``(design, objective, forces or None)``,
    scaled) on the NLP with the checked heights ``fracs``: per start ``(feasible, value,
    x, solution, NLP, parameters, lbx, ubx, fracs)``; each solve recorded in ``run``."""
    counts, sc, variables = run.counts, run.sc, run.variables
    n_frac = len(fracs) if run.checked else 0
    st = _structure(run, variables, n_frac)
    prob, S = solver(st, run.opt_key)
    P = params(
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
        fracs,
    )
    lbx, ubx = variable_bounds(prob, run.lo, run.hi)
    base = prob.n_var + 1
    out = []
    for k, (xu, v0, forces) in enumerate(x_init_list):
        x0 = np.zeros(len(prob.names_x))
        x0[: prob.n_var], x0[prob.n_var] = xu, v0
        if forces is not None and forces.size == x0.size - base:
            x0[base:] = forces
        else:
            x0 = initial_forces(prob, x0, P, run.W)
        sol = S(x0=x0, p=P, lbx=lbx, ubx=ubx, lbg=prob.lbg, ubg=prob.ubg)
        stats = S.stats()
        count_solve(counts, stats)
        xs = np.asarray(sol["x"], dtype=float).ravel()
        gv = np.asarray(sol["g"], dtype=float).ravel()
        viol = np.maximum(prob.lbg - gv, 0).max(initial=0) + np.maximum(gv - prob.ubg, 0).max(
            initial=0
        )
        ok = bool(stats.get("success")) or viol < 1e-7
        value = float(xs[prob.n_var] * run.Vs)
        run.history.append(
            {
                "round": round_no,
                "start": k,
                "status": str(stats.get("return_status")),
                "feasible": ok,
                "value": value,
                "iterations": int(stats.get("iter_count", 0)),
                "evaluations": int(stats.get("n_call_nlp_g", 0)),
                "design": dict(zip(variables, (xs[: prob.n_var] * sc).tolist())),
            }
        )
        out.append((ok, value, xs, sol, prob, P, lbx, ubx, list(fracs)))
    return out


def _structure(run: _Run, variables, n_frac: int) -> Structure:
    """The NLP's structure of ``run`` with ``variables`` and ``n_frac`` checked heights."""
    return Structure(
        run.objective,
        tuple(variables),
        run.ckeys,
        run.direction.value,
        n_frac,
        drives=run.drives,
        **_limit_structure(run),
    )


def _limit_structure(run: _Run) -> dict:
    """The joint-limit rows (:func:`rbtools.design.nlp.joint_limit_rows`) where the
    rover has a ``bogie_range``."""
    return {"bogie_range": run.rover.bogie_range is not None}


def _initial_points(run: _Run, starts: int, seed: int) -> list:
    """The starts ``(design, objective variable, no forces)``, scaled: the given design,
    then Latin-hypercube points in the bounds; the objective variable at half the
    climbable height of the start (or the friction, or 0.5)."""
    f, ff, Vs, rover = run.f, run.ff, run.Vs, run.rover
    # initial points: the design, the objective variable and no forces
    pts = start_points(starts, run.lo, run.hi, run.u0, seed)
    v_init = []
    for xu in pts:
        r_k = rover_at(rover, run.variables, xu * run.sc)
        if run.climb:
            try:
                hk = climbable_height(
                    r_k,
                    f,
                    face_friction=ff,
                    direction=run.direction,
                    mass_model=run.mass_model,
                    drives=run.drives,
                ).height
            except ValueError:
                hk = 0.0
            v_init.append(max(0.5 * hk, 1e-3 * rover.r) / Vs)
        elif run.objective == "min_preload":
            v_init.append(max(rover.spring_preload, 0.0) / Vs)
        elif run.objective == "slope_range":
            s0 = numeric_objective(r_k, "slope_range", f, ff, run.H, run.direction, run.mass_model)
            v_init.append(0.5 * s0 / Vs if math.isfinite(s0) and s0 > 0 else 0.05)
        else:
            v_init.append(f if run.objective == "min_friction" else 0.5)
    return [(xu, v0, None) for xu, v0 in zip(pts, v_init)]


def _exchange(run: _Run, inits: list, n_heights: int, max_rounds: int, notes: list):
    """The best feasible solve from ``inits`` and the verification evaluations it took.

    For the climbable height, the exchange: after each round the best design is checked
    at every height up to its own (:func:`rbtools.design.verify.failing_fractions`); the
    failing heights are added to the checked ones (a note each round) and the NLP is
    re-solved from the two best distinct designs, until none fails or ``max_rounds``."""
    # the checked heights (a, b): H = a h + b r
    fractions = (
        [(float(m) / n_heights, 0.0) for m in range(1, n_heights + 1)] if run.checked else []
    )
    verify_evals = len(inits) if run.climb else 0
    best = None
    for round_no in range(max_rounds if run.checked else 1):
        feas = _ranked_feasible(run, _solve(run, fractions, inits, round_no))
        if not feas:
            if best is not None:
                break
            raise _no_feasible_design(run)
        best = feas[0]
        if not run.checked:
            break
        verify_evals += 1
        fails = _round_failures(run, best, round_no, notes)
        if not fails:
            break
        fractions = sorted(set(fractions) | set(fails))
        inits = _restarts(run, feas)
    return best, verify_evals


def _ranked_feasible(run: _Run, results: list) -> list:
    """The feasible solves of ``results`` (:func:`_solve`), the best objective first."""
    sense = -1.0 if run.maximise else 1.0
    feas = [r for r in results if r[0]]
    feas.sort(key=lambda r: sense * r[1])
    return feas


def _no_feasible_design(run: _Run) -> ValueError:
    """The error where no start of the first round converged, with IPOPT's statuses."""
    statuses = sorted({h["status"] for h in run.history})
    return ValueError(
        f"optimise_design: no start converged to a feasible design (IPOPT: {', '.join(statuses)})"
    )


def _round_failures(run: _Run, best, round_no: int, notes: list) -> list:
    """The exchange's check of the round's ``best`` solve: the checked fractions that
    fail up to its height (m) or slope (rad), a note on them in ``notes``; [] where
    every height or slope up to it holds."""
    r_opt = run.rover_of(best[2])
    value = best[1]
    if run.objective == "slope_range":
        fails = _failing_slopes(run, r_opt, value)
        if fails:
            notes.append(
                f"round {round_no}: the design keeping every wheel loaded up to "
                f"{math.degrees(value):.4g} deg loses a wheel at "
                f"{math.degrees(fails[0][0] * value):.4g} deg; that slope is added"
            )
        return fails
    h_nlp = run.exchange_height(value)
    fails = failing_fractions(
        r_opt, h_nlp, run.f, run.ff, run.direction, run.mass_model, drives=run.drives
    )
    if fails:
        notes.append(_height_note(run, round_no, value, h_nlp, r_opt.r, fails))
    return fails


def _height_note(run: _Run, round_no: int, value: float, h_nlp: float, r: float, fails) -> str:
    """The note of an exchange round whose best design (objective ``value``) fails at
    the heights ``a h_nlp + b r`` (m) of the checked fractions ``fails``."""
    what = (
        f"the design reaching h = {1000 * h_nlp:.4g} mm"
        if run.climb
        else f"the design with the preload {1000 * value:.4g} N*mm"
    )
    return (
        f"round {round_no}: {what} fails below "
        f"{'it' if run.climb else f'the step of {1000 * h_nlp:.4g} mm'} "
        f"(at {', '.join(f'{1000 * (a * h_nlp + b * r):.4g}' for a, b in fails)} mm): "
        "the feasible set in h is not an interval there; those heights are added"
    )


def _restarts(run: _Run, feas: list) -> list:
    """The starts of the next exchange round, their forces re-initialised: the best
    design of this round (the slope range) or its two best distinct designs."""
    nv = len(run.variables)
    most = 1 if run.objective == "slope_range" else 2
    inits = []
    for r in feas:
        if len(inits) < most and all(np.abs(r[2][:nv] - q[0]).max() > 1e-6 for q in inits):
            inits.append((r[2][:nv], r[2][nv], None))
    return inits


def _optimum(run: _Run, best, verify: bool, verify_evals: int, notes: list) -> DesignOptimum:
    """The :class:`DesignOptimum` of the best solve: its sensitivities, active
    constraints and multipliers, and (``verify``) the numeric functions on it."""
    ok, value, xs, sol, prob, P, lbx, ubx, fractions = best
    if run.objective == "min_preload" and value <= 1e-9 * run.Vs:
        xs = xs.copy()  # no preload: IPOPT's interior point stops a hair above the bound
        xs[len(run.variables)] = value = 0.0
    r_opt = run.rover_of(xs)
    sens, gradient, sens_ok = _optimum_sensitivities(run, xs[prob.n_var :], sol, r_opt, fractions)
    active, mult = _active(run, prob, sol, xs, lbx, ubx)
    verification = {}
    if verify:
        verification = check_optimum(
            r_opt,
            run.objective,
            value,
            run.f,
            run.ff,
            run.H,
            run.direction,
            run.mass_model,
            run.drives,
        )
        verify_evals += 1
        if not verification["agrees"]:
            notes.append(verification["note"])
            if run.maximise and verification["numeric_value"] < value:
                value = verification["numeric_value"]  # the heights (slopes) up to it hold
        if run.climb and value > 0:
            verification.update(_knife_edge(run, r_opt, value))
    if not sens_ok:
        notes.append("the sensitivity solve did not converge: gradient from the last iterate")
    run.counts["verification"] = verify_evals
    return DesignOptimum(
        rover=r_opt,
        value=float(value),
        gradient=gradient,
        variables=run.variables,
        bounds=run.bounds,
        active_constraints=tuple(active),
        multipliers=mult,
        sensitivities=sens,
        evaluations=int(run.counts["nlp_g"]),
        evaluations_detail=dict(run.counts),
        history=run.history,
        verification=verification,
        notes=tuple(notes),
        objective=run.objective,
        assumptions=_assumptions(run, r_opt),
        nominal_value=float(value),
    )


def _optimum_sensitivities(run: _Run, x0, sol, r_opt: Rover, fractions):
    """``(sensitivities, gradient, converged)`` at the optimum: d value / d every
    parameter from the problem with the design fixed (started at ``x0``, the objective
    variable and the forces), and d optimal value / d level of each constraint from the
    whole problem's solution ``sol``."""
    objective, Vs = run.objective, run.Vs
    # sensitivities: the problem with the design fixed (its numbers as parameters)
    sens, sens_ok, _ = sensitivities(
        x0,
        r_opt,
        objective,
        Vs,
        run.W,
        run.Ls,
        run.f,
        run.ff,
        run.H,
        run.levels,
        run.scales,
        run.wl,
        fractions,
        (),  # the objective's own derivatives: the constraints' multipliers left out
        run.direction,
        run.opt_key,
        run.counts,
        run.drives,
    )
    gradient = tuple(float(sens[f"{n}"]) for n in run.variables)
    # d optimal value / d level of each constraint: the outer problem's multipliers of
    # its parameters (lam_p = -d f*/d p)
    lam_p = np.asarray(sol["lam_p"], dtype=float).ravel()
    d_opt = Vs * lam_p if run.maximise else -Vs * lam_p  # Vs = 1: friction, disparity
    for c in run.ckeys:
        sens[c] = float(d_opt[p_index(c)])
    return sens, gradient, sens_ok


def _active(run: _Run, prob, sol, xs, lbx, ubx) -> tuple[list, dict]:
    """The constraints and variable bounds active at the optimum, and their multipliers:
    the improvement of the objective (h up, friction or disparity down) per unit of
    relaxing each (IPOPT's lam: > 0 at an active upper bound, < 0 at a lower one;
    d f*/d bound = -lam for the minimised f)."""
    lam_g = np.asarray(sol["lam_g"], dtype=float).ravel()
    lam_x = np.asarray(sol["lam_x"], dtype=float).ravel()
    gv = np.asarray(sol["g"], dtype=float).ravel()
    gain = run.Vs  # 1 for the friction and the disparity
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
                m /= run.Ls
            mult[name] = m
    sc = run.sc
    for i, name in enumerate(run.variables):
        for side, bound in ((-1.0, lbx[i]), (1.0, ubx[i])):
            if abs(xs[i] - bound) <= 1e-7 * max(1.0, abs(bound)):
                label = f"{name} {'>=' if side < 0 else '<='} {bound * sc[i]:.6g}"
                active.append(label)
                mult[label] = float(gain * lam_x[i] * side / sc[i])  # per unit of the variable
    return active, mult


def _assumptions(run: _Run, r_opt: Rover) -> Assumptions:
    """The assumptions of an optimum (the friction or the step height of its objective)."""
    objective, f, ff, H, d = run.objective, run.f, run.ff, run.H, run.direction
    return Assumptions(
        mass_model=run.mass_model,
        line="contact",
        direction=d.value,
        step_height=H if objective in ("min_friction", "min_preload") else None,
        friction=f if objective not in ("min_friction", "slope_range") else None,
        face_friction=ff if objective not in ("min_friction", "slope_range") else None,
        weight=r_opt.weight,
        drive_rule="free (any admissible)",
        spring_preload=r_opt.spring_preload,
        spring_k=r_opt.spring_k,
        spring_one_sided=r_opt.spring_one_sided,
        drives=run.drives,  # the NLP's and the checks' (rbtools.design.nlp.Structure)
    )


def _failing_slopes(run: _Run, r_opt: Rover, s_nlp: float) -> list:
    """The slopes within ``+-s_nlp`` (the NLP's slope range) on which the design loses
    a wheel, as checked fractions ``(a, 0)`` of the objective (both signs are checked
    at each): on 480 slopes, in each band of failing ones the worst (the least
    reaction, where a reaction that dips below zero and rises again has its minimum),
    else the first failure :func:`rbtools.design.verify.slope_limits_all` finds; []
    where every slope up to ``s_nlp`` holds."""
    grid = s_nlp * np.linspace(-1.0, 1.0, 481)
    least = np.array([slope_margin(r_opt, a, run.mass_model) for a in grid])
    bad = least < -SLOPE_TOL
    out = []
    k = 0
    while k < grid.size:
        if not bad[k]:
            k += 1
            continue
        m = k
        while m + 1 < grid.size and bad[m + 1]:
            m += 1
        j = k + int(np.argmin(least[k : m + 1]))
        # the least reaction between the neighbours (golden section): where it dips
        # below zero between two checked slopes, the minimum is the one to check
        a, b = grid[max(j - 1, 0)], grid[min(j + 1, grid.size - 1)]
        worst = _golden(lambda x: slope_margin(r_opt, x, run.mass_model), a, b)
        out.append((float(min(1.0, abs(worst) / s_nlp)), 0.0))
        k = m + 1
    if not out:
        lo, hi = slope_limits_all(r_opt, run.mass_model)
        s = min(-lo, hi)
        if math.isfinite(s) and s < s_nlp * (1 - 1e-7) - 1e-9:
            out.append((float(min(1.0, (s + 1e-6) / s_nlp)), 0.0))
    return sorted(set(out))


def _golden(fun, a: float, b: float, iters: int = 40) -> float:
    """The minimiser of ``fun`` on ``[a, b]`` by golden section (a local one)."""
    q = (math.sqrt(5) - 1) / 2
    c, d = b - q * (b - a), a + q * (b - a)
    fc, fd = fun(c), fun(d)
    for _ in range(iters):
        if fc <= fd:
            b, d, fd = d, c, fc
            c = b - q * (b - a)
            fc = fun(c)
        else:
            a, c, fc = c, d, fd
            d = a + q * (b - a)
            fd = fun(d)
    return c if fc <= fd else d


def _knife_edge(run: _Run, r_opt: Rover, value: float) -> dict:
    """Each phase's margin at the nominal optimum (the friction minus the least it
    needs, at its worst height up to ``value``; :func:`rbtools.design.robust.margins_up_to`)
    and ``knife_edge``: some phase needs the whole friction there (a margin within
    1e-6 of it), so a smaller friction or a slightly different rover can lose most of
    the height (``friction_margin=``, ``tolerance=`` ask for a robust optimum)."""
    order = run.direction.order
    mg, mh = robust.margins_up_to(
        r_opt,
        run.variables,
        np.zeros((1, len(run.variables))),
        value,
        run.f,
        run.direction,
        run.mass_model,
        run.drives,
        ff=run.ff,
    )
    return {
        "phase_margins": dict(zip(order, mg.tolist())),
        "phase_margin_heights": dict(zip(order, mh.tolist())),
        "knife_edge": bool(mg.min() <= 1e-6 * max(run.f, 1e-12)),
    }


# -- robust design (friction_margin, tolerance) --------------------------------------------
@dataclass(frozen=True)
class _Robustness:
    """What a robust optimum must withstand (:mod:`rbtools.design.robust`).

    Attributes
    ----------
    df : float
        The friction margin (-): the frictions lowered by it.
    half : ndarray
        The tolerance's half-width on each variable (SI, in the order of the variables).
    samples : int
        The random rovers of the verification.
    seed : int
        The seed of the starts (the samples' is ``seed + 1``).
    """

    df: float
    half: np.ndarray
    samples: int
    seed: int


def _robust_optimum(run: _Run, rbs: _Robustness, starts: int, n_heights: int, max_rounds: int):
    """The robust optimum (:mod:`rbtools.design.robust`): the nominal optima at the
    reduced and at the nominal friction start the scenario exchange
    (:class:`rbtools.design.robust.Scenarios`: the corners of the tolerance box whose
    climbable height falls below the scenario NLP's height, and the heights where they
    fail, added round by round); the start with the better guaranteed value then goes
    on with the sampled rovers; the design with the best guaranteed value wins."""
    t0 = time.perf_counter()
    notes: list[str] = []
    df, half, seed = rbs.df, rbs.half, rbs.seed
    run_r = dataclasses.replace(run, f=run.f - df, ff=run.ff - df)
    found = []
    for rn in (run_r, run) if df > 0 else (run_r,):
        sub: list[str] = []
        best, evals = _exchange(rn, _initial_points(rn, starts, seed), n_heights, max_rounds, sub)
        if rn is run_r:
            notes += sub
        if any(
            np.abs(best[2][: len(run.variables)] - q[2][: len(run.variables)]).max() < 1e-9
            for q in found
        ):
            continue
        found.append(best)
        run.counts["verification"] = run.counts.get("verification", 0) + evals
    # the start at the reduced friction; the nominal one's too where the first falls
    # short of 90 % of the nominal height (it may be stuck below a band of failing heights)
    loops = [robust.Scenarios(run, run_r, half, found[0], notes, _structure)]
    loops[0].rounds()
    if len(found) > 1 and loops[0].best[0] < 0.9 * found[1][1]:
        loops.append(robust.Scenarios(run, run_r, half, found[1], notes, _structure))
        loops[1].rounds()
    loop = max(loops, key=lambda q: q.best[0])
    loop.rounds(samples=rbs.samples, seed=seed + 1)
    return _robust_result(run, run_r, rbs, loop, notes, t0)


def _robust_result(run: _Run, run_r: _Run, rbs: _Robustness, loop, notes: list, t0: float):
    """The :class:`DesignOptimum` of a robust optimum: the guaranteed value checked by
    sampling, the nominal value, the phases' margins, the scenario NLP's active
    constraints, multipliers and gradient."""
    G, xs, solve, scen = loop.best
    r_opt = loop.rover(xs)
    sw = loop.sampled.get(xs[: loop.nv].tobytes())
    evals = run.counts.get("verification", 0)
    if sw is None:
        sw = robust.sample_worst(
            r_opt,
            run.variables,
            rbs.half,
            run_r.f,
            run_r.ff,
            run.direction,
            run.mass_model,
            run.drives,
            rbs.samples,
            rbs.seed + 1,
            1e-8,
        )
        evals += 1
    value = G
    if sw["worst"] < G * (1 - 1e-7) - 1e-8:
        notes.append(
            f"a sampled rover of the tolerance box climbs only {1000 * sw['worst']:.6g} mm, "
            f"below the corners' {1000 * G:.6g} mm: the guaranteed value is the sampled one"
        )
        value = sw["worst"]
    verification, nominal = robust.verification(run, rbs.df, rbs.half, r_opt, value, G, sw, t0)
    if nominal < value * (1 - 0.1) or nominal > value * 1.1:
        notes.append(
            f"the nominal climbable height ({1000 * nominal:.4g} mm at f = {run.f:g}) and "
            f"the guaranteed one ({1000 * value:.4g} mm) differ by more than 10 %"
        )
    active, mult, sens, gradient = _robust_gradient(run, run_r, r_opt, value, solve, scen, notes)
    run.counts["verification"] = evals
    return DesignOptimum(
        rover=r_opt,
        value=float(value),
        gradient=gradient,
        variables=run.variables,
        bounds=run.bounds,
        active_constraints=tuple(active),
        multipliers=mult,
        sensitivities=sens,
        evaluations=int(run.counts["nlp_g"]),
        evaluations_detail=dict(run.counts),
        history=run.history,
        verification=verification,
        notes=tuple(notes),
        objective=run.objective,
        assumptions=_assumptions(run_r, r_opt),
        nominal_value=float(nominal),
    )


def _robust_gradient(run: _Run, run_r: _Run, r_opt, value, solve, scen, notes: list) -> tuple:
    """``(active, multipliers, sensitivities, gradient)`` of a robust optimum: the
    scenario NLP's (its solution ``solve`` for the scenarios ``scen``), notes where its
    height is not the guaranteed ``value`` (m) or its sensitivity solve did not
    converge; none, with a NaN gradient, where no scenario NLP was needed."""
    variables = run.variables
    if solve is None:
        notes.append("no scenario NLP was needed (the nominal optimum holds): no gradient")
        return (), {}, {}, tuple(math.nan for _ in variables)
    ok, h_nlp, xs, sol, prob, P, lbx, ubx, fractions = solve
    active, mult = _active(run_r, prob, sol, xs, lbx, ubx)
    lam_p = np.asarray(sol["lam_p"], dtype=float).ravel()
    sens, sens_ok = robust.scenario_sensitivities(
        run_r, _structure, r_opt, xs[len(variables) :], fractions, scen
    )
    if not sens_ok:
        notes.append("the sensitivity solve did not converge: gradient from the last iterate")
    if abs(h_nlp - value) > 1e-6 * value + 1e-8:
        notes.append(
            f"the gradient is the scenario NLP's at its height {1000 * h_nlp:.6g} mm, "
            f"not at the guaranteed {1000 * value:.6g} mm"
        )
    gradient = tuple(sens[n] for n in variables)
    for c in run.ckeys:
        sens[c] = float(run.Vs * lam_p[p_index(c)])
    return active, mult, sens, gradient

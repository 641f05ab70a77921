"""The exact derivatives of a design's objective: the design NLP
(:mod:`rbtools.design.nlp`) with the design held fixed (its numbers as parameters),
whose multipliers ``lam_p`` are ``-d f* / d p``: :func:`design_gradient`, and the
sensitivities of an optimum (:func:`rbtools.design.optimise.optimise_design`).

Units: SI (m, rad, N, N*m).
"""

from __future__ import annotations

import math

import numpy as np

from rbtools import assumptions as asm
from rbtools.assumptions import MassModel
from rbtools.design.nlp import Structure, count_solve, initial_forces, p_index, params, solver
from rbtools.design.problem import DESIGN_VARIABLES, MAXIMISED, check_objective, settings
from rbtools.design.verify import numeric_objective
from rbtools.rover import Rover
from rbtools.step.designs import DESIGN_FIELDS, check_drives
from rbtools.step.phase import Direction


def _limits(rover: Rover) -> dict:
    """The joint-limit rows of the design NLP (:func:`rbtools.design.nlp.joint_limit_rows`)
    where the rover has a ``bogie_range``: an active stop is part of the derivatives."""
    return {"bogie_range": rover.bogie_range is not None}


def sensitivities(
    x0,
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
    ckeys,
    d,
    opt_key,
    counts,
    drives: str = asm.DRIVES,
):
    """d value / d (every parameter) at a design: the problem with the design held fixed
    (no design variables; the design's numbers as parameters), started at ``x0`` (the
    objective variable then the forces, or only the objective variable: the forces are
    then initialised); ``lam_p`` of its solution is ``-d f* / d p``.  Returns
    ``(sensitivities, converged, value)``."""
    n_frac = (
        len(fractions) if objective in ("climbable_height", "min_preload", "slope_range") else 0
    )
    st = Structure(objective, (), ckeys, d.value, n_frac, drives=drives, **_limits(r_opt))
    inner, S = solver(st, opt_key)
    P = params(st, r_opt, wl, f, ff, H, levels, scales, W, Ls, Vs, fractions)
    if x0.size > len(inner.names_x):  # the objective's force blocks come first
        x0 = x0[: len(inner.names_x)]
    if x0.size != len(inner.names_x):
        x1 = np.zeros(len(inner.names_x))
        x1[0] = x0[0]
        x0 = initial_forces(inner, x1, P, W)
    lbx = np.full(x0.size, -np.inf)
    lbx[0] = 0.0
    for k in range(len(inner.force_blocks)):
        lbx[1 + 6 * k : 4 + 6 * k] = 0.0
    sol = S(x0=x0, p=P, lbx=lbx, ubx=np.inf, lbg=inner.lbg, ubg=inner.ubg)
    stats = S.stats()
    count_solve(counts, stats)
    lam_p = np.asarray(sol["lam_p"], dtype=float).ravel()
    # value = -Vs f* (climbable height, f = -v) or f* (the others); d f*/dp = -lam_p
    dvalue = Vs * lam_p if objective in MAXIMISED else -Vs * lam_p  # Vs = 1: f, disparity
    out = {n: float(dvalue[p_index(f"theta:{n}")]) for n in DESIGN_FIELDS}
    out["W_b"] = float(dvalue[p_index("W_b")])
    out["W_w"] = float(dvalue[p_index("W_w")])
    if objective in ("climbable_height", "min_preload") or "min_height" in ckeys:
        out["friction"] = float(dvalue[p_index("friction")])
        out["face_friction"] = float(dvalue[p_index("face_friction")])
    if objective in ("min_friction", "min_preload"):
        out["step_height"] = float(dvalue[p_index("step_height")])
    for c in ckeys:
        out[c] = float(dvalue[p_index(c)])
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
    drives: str = asm.DRIVES,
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
    variables, cons = check_objective(
        objective, variables, constraints, friction, face_friction, step_height
    )
    d = Direction.of(direction)
    cfg = settings(rover, objective, cons, friction, face_friction, step_height, mass_model)
    f, ff, H = cfg["f"], cfg["ff"], cfg["H"]
    check_drives(drives)
    ref = numeric_objective(rover, objective, f, ff, H, d, mass_model, drives=drives)
    if not math.isfinite(ref):
        raise ValueError(f"the {objective} of this rover is not defined (no feasible climb)")
    fractions = []
    if objective in ("climbable_height", "min_preload", "slope_range"):
        fractions = [(float(m) / n_heights, 0.0) for m in range(1, n_heights + 1)]
        if objective != "slope_range" and rover.r < (ref if objective == "climbable_height" else H):
            fractions.append((0.0, 1.0))
    counts = {k: 0 for k in ("nlp_f", "nlp_g", "nlp_grad_f", "nlp_jac_g", "nlp_hess_l")}
    counts["iterations"] = 0
    sens, ok, v = sensitivities(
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
        drives,
    )
    if not ok:
        raise ValueError(f"design_gradient: the fixed-design NLP did not converge at {ref!r}")
    return v, {n: sens[n] for n in variables}

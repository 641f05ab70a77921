"""The Section 6 studies: scenarios, statics cross-check, convergence, friction
sensitivity and preload sweep.  Each returns JSON-ready dicts (the report and the
``studies/plot_dynamics_*.py`` scripts store them in ``reports/data/dynamics*.json``).

No paper value is used here: the paper's outcomes are set beside ours by the report.
"""

from __future__ import annotations

import math
from collections.abc import Callable
from dataclasses import dataclass

import numpy as np

from rbtools.dynamics.params import DynamicsParams
from rbtools.dynamics.rest import settle
from rbtools.dynamics.result import SimResult
from rbtools.dynamics.simulate import simulate
from rbtools.pose import Profile, pose_on_profile, solve_pose
from rbtools.rover import Rover
from rbtools.statics import static_reactions
from rbtools.step.preload import min_preload

#: friction pairs (static, dynamic) of Section 6
F_LOW = (0.55, 0.5)
F_HIGH = (0.75, 0.7)
#: the modified suspension's spring: preload 13.5 N*mm (Section 6) and the stiffness the
#: paper uses with a preload in Figs. 19 and 26, 20 N*mm/rad
MODIFIED_PRELOAD = 13.5e-3
MODIFIED_K = 20e-3


@dataclass(frozen=True)
class Scenario:
    key: str
    title: str
    rover: Rover
    start: str
    friction: tuple[float, float]
    direction: str = "bogie_forward"


def min_preload_or_none(rover: Rover, friction: tuple[float, float]) -> float | None:
    """:func:`rbtools.step.preload.min_preload` (N*m) for the static coefficient (the onset of
    the climb is a sticking contact), in the paper's reading (the whole weight at D,
    both drives at their grip limit), or None where no preload makes the step
    climbable."""
    try:
        return min_preload(rover, float(friction[0]), mass_model="body")
    except ValueError:
        return None


def scenarios(rover: Rover | None = None) -> list[Scenario]:
    """The runs of Figs. 28-34 and the rocker-forward direction."""
    base = rover or Rover.paper()
    classic = base.with_(spring_preload=0.0, spring_k=0.0)
    modified = base.with_(spring_preload=MODIFIED_PRELOAD, spring_k=MODIFIED_K)
    out = [
        Scenario("1", "classic, front wheels against the step", classic, "front", F_LOW),
        Scenario("2", "classic, middle wheels against the step", classic, "middle", F_LOW),
        Scenario("3", "classic, rear wheels against the step", classic, "rear", F_LOW),
        Scenario("4", "classic, front wheels, higher friction", classic, "front", F_HIGH),
        Scenario("5", "modified (13.5 N*mm), front wheels", modified, "front", F_LOW),
    ]
    mp = min_preload_or_none(classic.with_(spring_k=MODIFIED_K), F_LOW)
    if mp is not None:
        out.append(
            Scenario(
                "5b",
                f"modified (min_preload = {mp * 1e3:.2f} N*mm), front wheels",
                classic.with_(spring_preload=mp, spring_k=MODIFIED_K),
                "front",
                F_LOW,
            )
        )
    out += [
        Scenario("R1", "classic, rocker forward, front", classic, "front", F_LOW, "rocker_forward"),
        Scenario(
            "R4",
            "classic, rocker forward, higher friction",
            classic,
            "front",
            F_HIGH,
            "rocker_forward",
        ),
    ]
    return out


def run_scenarios(
    params: DynamicsParams | None = None,
    rover: Rover | None = None,
    progress: Callable[[str], None] | None = None,
    keys: tuple[str, ...] | None = None,
) -> tuple[list[dict], dict[str, SimResult]]:
    """Run every scenario; returns the JSON rows and the results by key."""
    rows, results = [], {}
    for sc in scenarios(rover):
        if keys is not None and sc.key not in keys:
            continue
        if progress:
            progress(f"scenario {sc.key}: {sc.title}")
        res = simulate(sc.rover, sc.start, sc.friction, params=params, direction=sc.direction)
        results[sc.key] = res
        rows.append({"key": sc.key, "title": sc.title, **res.summary()})
    return rows, results


# -- statics cross-check -------------------------------------------------------------
def crosscheck(rover: Rover | None = None, params: DynamicsParams | None = None) -> list[dict]:
    """Settled MuJoCo wheel normal forces beside :func:`rbtools.static_reactions`.

    Level configurations (Tables II, IV, V; free wheels, forces through the centres) with
    and without a spring; +-20 deg slopes (Table III a/b) with locked wheels, where the
    tangential forces are statically indeterminate and MuJoCo's distribution of them
    differs from both of the statics' assumptions (``line="centre"``/``"contact"``).
    Link masses are made negligible (1e-4 kg) as the statics assume.
    """
    rv0 = rover or Rover.paper()
    p = (params or DynamicsParams()).with_(link_mass=1e-4)
    r = rv0.r
    cases = [
        ("flat (II a)", rv0, (0, 0, 0), 0.0),
        ("C raised (II b)", rv0, (0, 0, r), 0.0),
        ("B, C raised (II c)", rv0, (0, r, r), 0.0),
        ("A on step (IV)", rv0, (r, 0, 0), 0.0),
        ("A, B on step (V)", rv0, (r, r, 0), 0.0),
        ("flat, M_k0 = 13.5 N*mm", rv0.with_(spring_preload=MODIFIED_PRELOAD), (0, 0, 0), 0.0),
        (
            "A on step, M_k0 = 13.5 N*mm, k = 20 N*mm/rad",
            rv0.with_(spring_preload=MODIFIED_PRELOAD, spring_k=MODIFIED_K),
            (r, 0, 0),
            0.0,
        ),
        ("slope +20 deg (III a)", rv0, (0, 0, 0), math.radians(20)),
        ("slope -20 deg (III b)", rv0, (0, 0, 0), math.radians(-20)),
    ]
    rows = []
    for name, rv, h, a in cases:
        for variant in ("planar", "full"):
            s = settle(rv, h, slope=a, variant=variant, params=p)
            n = s.normal[:3]
            if a == 0.0:
                pose = solve_pose(rv, h)
                st = {"centre": static_reactions(rv, pose, line="centre").normal}
            else:
                pose = pose_on_profile(rv, Profile.slope(a), 0.0)
                st = {
                    ln: static_reactions(rv, pose, line=ln).normal for ln in ("centre", "contact")
                }
            row = {
                "case": name,
                "variant": variant,
                "mujoco_N": [float(v) for v in n],
                "weight_model_N": s.weight / (2 if variant == "full" else 1),
                "sum_N": float(np.sum(n)),
                "max_sinkage_mm": None if math.isnan(s.max_sinkage) else s.max_sinkage * 1e3,
                "residual_speed": s.residual_speed,
            }
            if variant == "full":
                row["left_right_max_diff_N"] = float(np.max(np.abs(s.normal[:3] - s.normal[3:])))
            for ln, v in st.items():
                row[f"statics_{ln}_N"] = [float(x) for x in v]
                row[f"max_abs_diff_{ln}_N"] = float(np.max(np.abs(np.asarray(v) - n)))
            rows.append(row)
    return rows


# -- convergence and sensitivity -----------------------------------------------------
def convergence(
    timesteps=(2e-3, 1e-3, 5e-4, 2.5e-4),
    rover: Rover | None = None,
    params: DynamicsParams | None = None,
) -> list[dict]:
    """Scenario 4 (climbs) and scenario 5 at several time steps: outcome, climb time and
    travel; plus the settled flat normal forces."""
    base = rover or Rover.paper()
    p0 = params or DynamicsParams()
    rows = []
    for dt in timesteps:
        p = p0.with_(timestep=dt, solref=(max(p0.solref[0], 2 * dt), p0.solref[1]))
        for key, rv, f in (
            ("4", base.with_(spring_preload=0.0, spring_k=0.0), F_HIGH),
            ("5", base.with_(spring_preload=MODIFIED_PRELOAD, spring_k=MODIFIED_K), F_LOW),
        ):
            res = simulate(rv, "front", f, params=p)
            rows.append({"scenario": key, "timestep": dt, **res.summary()})
        s = settle(base, (0, 0, 0), params=p.with_(link_mass=1e-4))
        rows.append(
            {"scenario": "settled flat", "timestep": dt, "normal_N": [float(v) for v in s.normal]}
        )
    return rows


def friction_sensitivity(
    rover: Rover | None = None, params: DynamicsParams | None = None
) -> list[dict]:
    """Scenarios 1, 4 and 5 with each representation of the static/dynamic pair."""
    base = rover or Rover.paper()
    p0 = params or DynamicsParams()
    rows = []
    for model in ("stribeck", "static", "dynamic"):
        p = p0.with_(friction_model=model)
        for key, rv, f in (
            ("1", base.with_(spring_preload=0.0, spring_k=0.0), F_LOW),
            ("4", base.with_(spring_preload=0.0, spring_k=0.0), F_HIGH),
            ("5", base.with_(spring_preload=MODIFIED_PRELOAD, spring_k=MODIFIED_K), F_LOW),
        ):
            res = simulate(rv, "front", f, params=p)
            rows.append({"scenario": key, **res.summary()})
    return rows


def _bisect(run: Callable[[float], bool], lo: float, hi: float, refine: int):
    """Halve ``[lo, hi]`` (``run`` fails at ``lo``, succeeds at ``hi``) ``refine`` times,
    keeping a failure at ``lo`` and a success at ``hi``."""
    for _ in range(refine):
        mid = 0.5 * (lo + hi)
        if run(mid):
            hi = mid
        else:
            lo = mid
    return lo, hi


def preload_sweep(
    rover: Rover | None = None,
    params: DynamicsParams | None = None,
    friction: tuple[float, float] = F_LOW,
    k: float = MODIFIED_K,
    grid_Nmm=(0.0, 5.0, 10.0, 13.5, 17.0, 20.0, 25.0, 30.0, 35.0, 40.0, 50.0, 70.0, 100.0),
    refine: int = 4,
    progress: Callable[[str], None] | None = None,
) -> dict:
    """Smallest preload (N*mm) at which the rover climbs with the front wheels against
    the step: a grid, then bisection between the last failure below the first success."""
    base = (rover or Rover.paper()).with_(spring_k=k)
    runs = []

    def run(m_nmm):
        res = simulate(base.with_(spring_preload=m_nmm * 1e-3), "front", friction, params=params)
        runs.append({"preload_Nmm": m_nmm, **res.summary()})
        if progress:
            progress(f"preload {m_nmm:.3f} N*mm: {res.outcome}")
        return res.climbed

    ok = [run(m) for m in grid_Nmm]
    if not any(ok):
        return {"runs": runs, "min_preload_Nmm": None, "bracket_Nmm": None}
    i = ok.index(True)
    if i == 0:
        return {"runs": runs, "min_preload_Nmm": grid_Nmm[0], "bracket_Nmm": [grid_Nmm[0]] * 2}
    lo, hi = _bisect(run, grid_Nmm[i - 1], grid_Nmm[i], refine)
    monotone = all(not c for c in ok[:i]) and all(ok[i:])
    return {
        "runs": runs,
        "min_preload_Nmm": hi,
        "bracket_Nmm": [lo, hi],
        "grid_monotone": monotone,
        "spring_k_Nmm_per_rad": k * 1e3,
        "friction": list(friction),
    }


def friction_sweep(
    start: str = "front",
    rover: Rover | None = None,
    params: DynamicsParams | None = None,
    grid=(0.40, 0.45, 0.50, 0.55, 0.60, 0.65, 0.70, 0.75, 0.80, 0.90),
    refine: int = 4,
    progress: Callable[[str], None] | None = None,
) -> dict:
    """Smallest single friction coefficient (ground and step, ``friction_model="static"``)
    with which the classic rover climbs from ``start``: a grid, then bisection.  For
    comparison with the statics' ``rbtools.min_friction`` of the same phase."""
    base = (rover or Rover.paper()).with_(spring_preload=0.0, spring_k=0.0)
    p = (params or DynamicsParams()).with_(friction_model="static")
    runs = []

    def run(f):
        res = simulate(base, start, (f, f), params=p)
        runs.append({"friction": f, **res.summary()})
        if progress:
            progress(f"{start}: f = {f:.4f}: {res.outcome}")
        return res.climbed

    ok = [run(f) for f in grid]
    out = {"start": start, "runs": runs, "min_friction": None, "bracket": None}
    if not any(ok):
        return out
    i = ok.index(True)
    if i == 0:
        return {**out, "min_friction": grid[0], "bracket": [grid[0], grid[0]]}
    lo, hi = _bisect(run, grid[i - 1], grid[i], refine)
    return {
        **out,
        "min_friction": hi,
        "bracket": [lo, hi],
        "grid_monotone": all(not c for c in ok[:i]) and all(ok[i:]),
    }

"""The whole rover in MuJoCo against the quasi-static model.

The MJCF is generated from the same :class:`rbtools.FullRover` as
:func:`rbtools.full_static_reactions` (:func:`rbtools.dynamics.mjcf.mjcf`): its side's
geometry, wheel masses and spring, the track of each wheel pair, the pivot track, the
body mass at its centre of mass.  :func:`settle_full` puts it at rest on contacts of
heights ``h`` (a block under each raised wheel) under a gravity of any direction (a
tilted ground), :func:`full_crosscheck` sets the settled normal forces beside the
quasi-static ones on the terrains of the issue, and :func:`mujoco_tip_over` tilts the
MuJoCo ground step by step, then by bisection, until a wheel lifts, for comparison with
:func:`rbtools.full.model.tip_over`.

What the comparison holds equal (docs/dynamics.md, "The whole rover"):

- Masses: the statics have the body and six wheel-motor units; MuJoCo needs a positive
  mass on every moving body, so each rocker and bogie has ``link_mass`` (1 g) which
  :attr:`DynamicsParams.link_mass_on_axles` puts on the wheel axles and takes off those
  wheels: the model's masses load it exactly as the statics' do.  Inertias (chassis box,
  links, wheels, the motors' armature) do not enter a state of rest.
- Contacts: sphere wheels of radius r (:attr:`DynamicsParams.wheel_shape`), one contact
  point at the centre minus r along the ground normal, as in the statics, whatever the
  roll of the sides (a cylinder touches along its width, at its edge once it rolls).
- Forces: the statics take every contact force parallel to gravity.  On level ground and
  on a cross slope that force has no longitudinal component, which is what free wheels
  give (a free wheel transmits no longitudinal force).  On a slope with a longitudinal
  component free wheels roll away and locked wheels leave the longitudinal split
  statically indeterminate (docs/errata.md#e32); so each wheel gets the brake torque
  that makes its longitudinal contact force the statics' share of its normal force
  (``wheels="parallel"``: the statics' assumption, imposed; the normal forces remain the
  result).  Compared: the components normal to the ground, the statics'
  ``Z_i (-u . n)``.  The lateral forces are indeterminate in both (friction holds the
  rover on a cross slope) and do not change the normal forces: they act in the ground
  plane, along the hinge axes.
- Tilt: a tilted ground is the level ground under a gravity turned the other way
  (:attr:`Terrain.gravity`): the same mechanics, the blocks and the starting pose those
  of level ground.

Units: SI (m, kg, N, N*m, rad).
"""

from __future__ import annotations

import math
from collections.abc import Callable

import numpy as np

from rbtools.dynamics.params import DynamicsParams
from rbtools.dynamics.rest import SettledFull, settle_full
from rbtools.full.model import (
    FULL_WHEELS,
    FullRover,
    centre_of_mass,
    full_pose,
    full_static_reactions,
    slope_gravity,
    tip_over,
)

#: the model of the cross-check: sphere wheels, link masses (1 g) on the wheel axles
CROSSCHECK_PARAMS = DynamicsParams.crosscheck()

__all__ = [
    "CROSSCHECK_PARAMS",
    "SettledFull",
    "full_crosscheck",
    "full_terrains",
    "mujoco_tip_over",
    "settle_full",
]


# -- the cross-check -----------------------------------------------------------------------
def full_terrains(rover: FullRover, step: float = 0.5) -> list[tuple[str, np.ndarray, np.ndarray]]:
    """The terrains of the cross-check: (name, h (6,), gravity (3,)): flat; cross slopes
    of 10 and 25 deg (the ground falling to the left); a longitudinal slope of 15 deg
    (falling forward); A_L on a step; the diagonal pair A_L and C_R raised.  ``step``
    is the block height in wheel radii (default half a radius)."""
    st = float(step) * rover.side.r
    down = np.array([0.0, 0.0, -1.0])
    one = np.zeros(6)
    one[0] = st
    diag = np.zeros(6)
    diag[[0, 5]] = st
    return [
        ("flat", np.zeros(6), down),
        ("cross slope 10 deg", np.zeros(6), slope_gravity(math.radians(10), math.pi / 2)),
        ("cross slope 25 deg", np.zeros(6), slope_gravity(math.radians(25), math.pi / 2)),
        ("longitudinal slope 15 deg", np.zeros(6), slope_gravity(math.radians(15), 0.0)),
        (f"A_L on a step of {step:g} r", one, down),
        (f"A_L and C_R raised by {step:g} r", diag, down),
    ]


def compare(rover: FullRover, name: str, h, gravity, **settle_kw) -> dict:
    """One row of the cross-check: MuJoCo's normal forces beside the quasi-static
    model's components normal to the ground, on the same contacts (JSON-ready)."""
    s = settle_full(rover, h, gravity, **settle_kw)
    pose = full_pose(rover, h)
    R = full_static_reactions(rover, pose, gravity)
    qs = R.normal * float(-R.gravity[2])  # along the ground normal (level contacts)
    W = rover.weight
    diff = s.normal - qs
    return {
        "terrain": name,
        "h_mm": [float(v) * 1e3 for v in h],
        "gravity": [float(v) for v in R.gravity],
        "wheels": s.wheels,
        "mujoco_N": [float(v) for v in s.normal],
        "quasi_static_N": [float(v) for v in qs],
        "diff_N": [float(v) for v in diff],
        "max_abs_diff_N": float(np.max(np.abs(diff))),
        "max_abs_diff_over_W": float(np.max(np.abs(diff)) / W),
        "weight_N": W,
        "weight_model_N": s.weight,
        "sum_mujoco_N": float(s.normal.sum()),
        "sum_quasi_static_N": float(qs.sum()),
        "body_pitch_deg": [math.degrees(s.body_pitch), math.degrees(pose.body_pitch)],
        "body_roll_deg": [math.degrees(s.body_roll), math.degrees(pose.body_roll)],
        "rocker_deg": [
            [math.degrees(v) for v in s.rocker],
            [math.degrees(v) for v in pose.rocker],
        ],
        "residual_speed": s.residual_speed,
        "max_sinkage_mm": s.max_sinkage * 1e3,
        "lifted_off_quasi_static": [bool(v) for v in R.lifted_off],
    }


def full_crosscheck(
    rovers: dict[str, FullRover] | None = None,
    params: DynamicsParams | None = None,
    step: float = 0.5,
    progress: Callable[[str], None] | None = None,
    **settle_kw,
) -> list[dict]:
    """:func:`compare` on every terrain of :func:`full_terrains` for each rover (default
    the paper's rover as a whole, ``FullRover.paper()``)."""
    rovers = rovers or {"paper": FullRover.paper()}
    rows = []
    for key, rv in rovers.items():
        for name, h, g in full_terrains(rv, step):
            if progress:
                progress(f"whole rover {key}: {name}")
            rows.append({"rover": key, **compare(rv, name, h, g, params=params, **settle_kw)})
    return rows


def _lift_test(
    rover: FullRover,
    azimuth: float,
    params: DynamicsParams | None,
    lift_fraction: float,
    runs: list[dict],
    progress: Callable[[str], None] | None,
    settle_kw: dict,
) -> Callable[[float], bool]:
    """The test of :func:`mujoco_tip_over` at one tilt: settle the MuJoCo rover on level
    ground under gravity tilted by ``deg`` toward ``azimuth`` and say whether a wheel has
    lifted, recording the run in ``runs``.

    Parameters
    ----------
    rover : FullRover
    azimuth : float
        Direction in which the ground falls (rad, :attr:`TipOver.azimuth`).
    params : DynamicsParams or None
        The MuJoCo model's parameters (None: the defaults).
    lift_fraction : float
        A wheel whose mean normal force is below this fraction of the weight (-) has
        lifted.
    runs : list of dict
        Appended with one JSON-ready record per settled tilt: ``tilt_deg``, ``lifted``,
        the least loaded ``wheel``, ``least_normal_N``, ``normal_N``, ``max_gap_mm``,
        ``turned_deg``.
    progress : callable or None
        Called with a line per tilt.
    settle_kw : dict
        Further options of :func:`settle_full`.

    Returns
    -------
    callable
        ``lifted(deg) -> bool`` with the tilt in deg: a wheel light, more than 0.1 mm
        clear of the ground, or the chassis turned by more than 1 deg.
    """
    W = rover.weight

    def lifted(deg: float) -> bool:
        s = settle_full(
            rover, None, slope_gravity(math.radians(deg), azimuth), params=params, **settle_kw
        )
        i = int(np.argmin(s.normal))
        light = bool(s.normal[i] < lift_fraction * W)
        clear = bool(np.max(s.gap) > 1e-4)
        moved = bool(s.turned > math.radians(1.0))
        out = light or clear or moved
        runs.append(
            {
                "tilt_deg": deg,
                "lifted": out,
                "wheel": FULL_WHEELS[i],
                "least_normal_N": float(s.normal[i]),
                "normal_N": [float(v) for v in s.normal],
                "max_gap_mm": float(np.max(s.gap)) * 1e3,
                "turned_deg": math.degrees(s.turned),
            }
        )
        if progress:
            progress(f"tilt {deg:.4f} deg: {'a wheel lifts' if out else 'all wheels loaded'}")
        return out

    return lifted


def _first_lift_on_grid(
    lifted: Callable[[float], bool], grid_deg: float
) -> tuple[float, float | None]:
    """Tilt the ground by ``grid_deg``, ``2 grid_deg``, ... below 85 deg until a wheel
    lifts.

    Parameters
    ----------
    lifted : callable
        ``lifted(deg) -> bool`` (:func:`_lift_test`).
    grid_deg : float
        The grid step (deg).

    Returns
    -------
    lo, hi : float, float or None
        The last tilt that holds (0 if none) and the first that lifts (None if none below
        85 deg), in deg.
    """
    lo, hi = 0.0, None
    deg = grid_deg
    while deg < 85.0:
        if lifted(deg):
            hi = deg
            break
        lo = deg
        deg += grid_deg
    return lo, hi


def _bisect_lift(
    lifted: Callable[[float], bool], lo: float, hi: float, tol_deg: float
) -> tuple[float, float]:
    """Bisect the bracket ``[lo, hi]`` (deg; ``lo`` holds, ``hi`` lifts) of the tilt at
    which a wheel first lifts down to ``tol_deg`` (deg).

    Returns
    -------
    lo, hi : float
        The narrowed bracket (deg).
    """
    while hi - lo > tol_deg:
        mid = 0.5 * (lo + hi)
        if lifted(mid):
            hi = mid
        else:
            lo = mid
    return lo, hi


def _extrapolated_lift(runs: list[dict], grid_deg: float) -> tuple[float | None, str | None]:
    """The second estimate of :func:`mujoco_tip_over`: the least mean normal force of the
    last tilt that holds and of one about 0.3 grid steps below it, extrapolated linearly
    to zero.

    Parameters
    ----------
    runs : list of dict
        The settled tilts (:func:`_lift_test`'s records).
    grid_deg : float
        The grid step (deg).

    Returns
    -------
    extrapolated_deg : float or None
        The tilt (deg) at which that force reaches zero; None with fewer than two tilts
        that hold, or equal forces.
    wheel : str or None
        The least loaded wheel at the last tilt that holds (None if none holds).
    """
    held = sorted((r for r in runs if not r["lifted"]), key=lambda r: r["tilt_deg"])
    ext, wheel = None, held[-1]["wheel"] if held else None
    if len(held) >= 2:  # a baseline of about a grid step: the last loads are noisy
        b = held[-1]
        a = max(
            (r for r in held[:-1] if r["tilt_deg"] <= b["tilt_deg"] - 0.3 * grid_deg),
            key=lambda r: r["tilt_deg"],
            default=held[-2],
        )
        fa, fb = a["least_normal_N"], b["least_normal_N"]
        if fa != fb:
            ext = b["tilt_deg"] - fb * (b["tilt_deg"] - a["tilt_deg"]) / (fb - fa)
    return ext, wheel


def mujoco_tip_over(
    rover: FullRover,
    direction: str | float = "left",
    params: DynamicsParams | None = None,
    grid_deg: float = 5.0,
    tol_deg: float = 0.01,
    lift_fraction: float = 1e-4,
    progress: Callable[[str], None] | None = None,
    **settle_kw,
) -> dict:
    """The slope at which a wheel of the MuJoCo rover first lifts: the ground (gravity)
    tilted step by step (``grid_deg``) from level until a wheel lifts, then bisection to
    ``tol_deg``; beside the quasi-static :func:`rbtools.full.model.tip_over` (JSON-ready).

    A wheel has lifted when, after settling, its mean normal force is below
    ``lift_fraction`` of the weight or it stands more than 0.1 mm clear of the ground,
    or when the rover has left its pose (the chassis turned by more than 1 deg: it tips
    over or slides away as soon as a wheel lifts).  The least mean normal force of the
    last tilt that holds and of one about 0.3 grid steps below it, extrapolated
    linearly to zero, is a second estimate (``extrapolated_deg``), free of the tipping
    dynamics.
    """
    qs = tip_over(rover, direction)
    runs = []
    lifted = _lift_test(rover, qs.azimuth, params, lift_fraction, runs, progress, settle_kw)
    lo, hi = _first_lift_on_grid(lifted, grid_deg)
    out = {
        "direction": direction if isinstance(direction, str) else float(direction),
        "quasi_static_deg": qs.degrees,
        "quasi_static_wheel": qs.wheel,
        "lift_fraction": lift_fraction,
    }
    if hi is None:
        return {**out, "mujoco_deg": None, "bracket_deg": None, "runs": runs}
    lo, hi = _bisect_lift(lifted, lo, hi, tol_deg)
    ext, wheel = _extrapolated_lift(runs, grid_deg)
    return {
        **out,
        "mujoco_deg": 0.5 * (lo + hi),
        "bracket_deg": [lo, hi],
        "mujoco_wheel": wheel,  # the least loaded wheel at the last tilt that holds
        "difference_deg": 0.5 * (lo + hi) - qs.degrees,
        "extrapolated_deg": ext,
        "runs": runs,
    }


def roll_sensitivity(
    rover: FullRover,
    fractions=(0.25, 0.5, 0.75, 1.0),
    wheel: int = 0,
    **settle_kw,
) -> list[dict]:
    """One wheel on steps of ``fractions`` of the wheel radius: the difference grows
    with the body roll.  The quasi-static model keeps the side planes perpendicular to
    the ground, so its wheels do not move sideways when the body rolls by phi; in MuJoCo
    (the real mechanism) they turn with it about the pivots' axis, each contact by
    ``delta_i = (z_D - z_i) sin(phi)`` toward the raised side, relative to the body's
    centre of mass.  To first order that moves ``-Q / t`` (``Q = sum (Z_i - W_w)
    delta_i``) from the raised side's wheels to the other side's (one track t for every
    wheel; None otherwise): the ``first_order_left_N`` beside MuJoCo's ``left_N``."""
    sd = rover.side
    tracks = set(rover.half_tracks[:3])
    t = 2 * tracks.pop() if len(tracks) == 1 else None
    rows = []
    for f in fractions:
        h = np.zeros(6)
        h[wheel] = f * sd.r
        name = f"{FULL_WHEELS[wheel]} on a step of {f:g} r"
        row = compare(rover, name, h, None, **settle_kw)
        pose = full_pose(rover, h)
        R = full_static_reactions(rover, pose)
        delta = (pose.D[:, 2].mean() - pose.centres[:, 2]) * math.sin(pose.body_roll)
        Q = float(np.sum((R.normal - sd.m_wheel * sd.g) * delta))
        mj, qs = np.array(row["mujoco_N"]), np.array(row["quasi_static_N"])
        rows.append(
            {
                **row,
                "step_over_r": f,
                "left_N": float(mj[:3].sum() - qs[:3].sum()),
                "first_order_left_N": None if t is None else -Q / t,
            }
        )
    return rows


def crosscheck_rovers() -> dict[str, FullRover]:
    """The rovers of the stored cross-check: the paper's rover as a whole (track
    200 mm), the same with the modified suspension's spring (13.5 N*mm, 20 N*mm/rad),
    and the real rovers that ship as whole-rover files (rovers/osr.toml, sawppy.toml,
    curiosity_chrono.toml: a track per wheel pair, the pivots' own track, a centre of
    mass off the pivots)."""
    from rbtools._resources import data_dir
    from rbtools.dynamics.scenarios import MODIFIED_K, MODIFIED_PRELOAD

    paper = FullRover.paper()
    out = {
        "paper": paper,
        "paper, spring": paper.with_(
            side=paper.side.with_(spring_preload=MODIFIED_PRELOAD, spring_k=MODIFIED_K)
        ),
    }
    for name in ("osr", "sawppy", "curiosity_chrono"):
        out[name] = FullRover.from_toml(data_dir("rovers") / f"{name}.toml")
    return out


def crosscheck_study(progress: Callable[[str], None] | None = None) -> dict:
    """Everything the report shows (JSON-ready, ``reports/data/
    dynamics_full_crosscheck.json``): the cross-check of every rover of
    :func:`crosscheck_rovers` on the terrains of :func:`full_terrains`; the longitudinal
    slope with locked wheels (the indeterminate split, for contrast); the tip-over
    angles (left for every rover, forward for the paper's); the roll sensitivity of
    the paper's rover."""
    p = CROSSCHECK_PARAMS
    rovers = crosscheck_rovers()
    rows = full_crosscheck(rovers, params=p, progress=progress)
    paper = rovers["paper"]
    g15 = slope_gravity(math.radians(15), 0.0)
    locked = compare(
        paper,
        "longitudinal slope 15 deg, locked wheels",
        np.zeros(6),
        g15,
        params=p,
        wheels="locked",
    )
    tips = []
    for key, rv in rovers.items():
        for direction in ("left", "forward") if key == "paper" else ("left",):
            qs = tip_over(rv, direction)
            if qs.wheel == "-":  # nothing to find: MuJoCo would only slide (friction)
                zc = float(centre_of_mass(rv, full_pose(rv, np.zeros(6)))[2])
                tips.append(
                    {
                        "rover": key,
                        "direction": direction,
                        "quasi_static_deg": qs.degrees,
                        "quasi_static_wheel": "-",
                        "mujoco_deg": None,
                        "bracket_deg": None,
                        "note": "no wheel lifts below 85 deg in the quasi-static model (the "
                        f"centre of mass {1e3 * zc:.0f} mm above the ground, the wheels "
                        f"{1e3 * rv.side.r:.0f} mm in radius); not searched in MuJoCo, where "
                        "the wheels slide first",
                    }
                )
                continue
            if progress:
                progress(f"tip-over {key}, {direction}")
            tips.append({"rover": key, **mujoco_tip_over(rv, direction, params=p)})
    if progress:
        progress("roll sensitivity")
    roll = roll_sensitivity(paper, params=p)
    return {
        "rows": rows,
        "locked": locked,
        "tip_over": tips,
        "roll_sensitivity": roll,
        "settings": {
            "wheel_shape": p.wheel_shape,
            "link_mass_kg": p.link_mass,
            "link_mass_on_axles": p.link_mass_on_axles,
            "timestep_s": p.timestep,
            "friction": 2.0,
            "duration_s": 1.5,
            "window_s": 0.3,
            "wheels": "parallel",
        },
    }

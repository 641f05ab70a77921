"""Static wheel-ground reactions (paper Eq. 1, Tables II-V, Figs. 10 and 18)."""

from __future__ import annotations

import functools
import math
from dataclasses import dataclass
from typing import Literal

from rbtools import assumptions as asm
from rbtools.assumptions import Assumptions, Line, MassModel
from rbtools.kernels.runtime import scalar
from rbtools.pose import WHEELS, Pose, Profile, check_pose, pose_on_profile
from rbtools.rover import Rover
from rbtools.spring import spring_moment


class LiftOffError(ValueError):
    """A wheel would need a negative (pulling) ground reaction: it lifts off."""


@dataclass(frozen=True)
class Reactions:
    """Ground reactions of the three wheels (A, B, C), in N.

    Attributes
    ----------
    vertical : (R_AZ, R_BZ, R_CZ)
        Vertical wheel reactions (N), the paper's R_a, R_b, R_c.
    normal : (R_AN, R_BN, R_CN)
        Their components along the ground normal, ``R_Z cos(alpha)`` (N).
    tangential : tuple
        Their components along the ground tangent in the direction of travel,
        ``-R_Z sin(alpha)`` (N): the braking (< 0) or driving (> 0) force each wheel must
        exert to stand still.
    mass_model : "wheels" or "body"
        "wheels": body-payload at D, wheel-motor units at the wheel centres;
        "body": the whole mass lumped at D.
    line : "centre" or "contact"
        Whether the vertical reactions act through the wheel centres or the contact
        points.
    spring_moment : float
        Spring moment in hinge E used (N*m).
    lifted_off : tuple of str
        Wheels whose reaction came out negative; then ``valid`` is False and the forces
        are not a physical equilibrium.
    assumptions : Assumptions
    """

    vertical: tuple[float, float, float]
    normal: tuple[float, float, float]
    tangential: tuple[float, float, float]
    mass_model: str
    line: str
    spring_moment: float
    weight: float
    lifted_off: tuple[str, ...] = ()
    assumptions: Assumptions | None = None

    @property
    def valid(self) -> bool:
        return not self.lifted_off


def loads(
    rover: Rover, mass_model: MassModel, weight: float | None = None
) -> tuple[float, float, float]:
    """(W_b, W_w, e) for the generated functions: weights in N, eccentricity in m.

    ``weight`` (N) scales both weights so that ``W_b + 3 W_w == weight``, the mass
    distribution kept (e.g. the 6.656 N of the paper's tables, docs/errata.md#e3)."""
    if mass_model == "wheels":
        wl = (rover.m_body * rover.g, rover.m_wheel * rover.g, rover.e)
    elif mass_model == "body":
        wl = (rover.weight, 0.0, rover.e)
    else:
        asm.check_mass_model(mass_model)
    if weight is None:
        return wl
    if isinstance(weight, bool) or not isinstance(weight, (int, float)):
        raise ValueError(f"weight must be a number in N, got {weight!r}")
    if not math.isfinite(weight) or weight <= 0:
        raise ValueError(f"weight must be a finite positive force in N, got {weight!r}")
    s = weight / (wl[0] + 3 * wl[1])
    return (wl[0] * s, wl[1] * s, wl[2])


def line_factor(line: Line) -> float:
    """lam of derive/statics.py: 0 through the wheel centres, 1 through the contacts."""
    return 0.0 if asm.check_line(line) == "centre" else 1.0


def static_reactions(
    rover: Rover,
    pose: Pose,
    mass_model: MassModel = asm.MASS_MODEL,
    line: Line = asm.LINE,
    on_liftoff: Literal["raise", "report"] = "raise",
) -> Reactions:
    """Vertical ground reactions of the wheels standing still on the ground of ``pose``.

    The wheel forces are taken vertical (the paper's assumption for Tables II-V and
    Fig. 10), so the suspension is statically determinate; the spring moment is that
    of ``rover`` at ``pose.psi`` (Eq. 14).

    Parameters
    ----------
    rover, pose : the rover and a pose from :func:`rbtools.solve_pose`
    mass_model : "wheels" (default, Section 2.2) or "body" (whole mass at D)
    line : "contact" (default) or "centre": where the vertical reactions act
        (rbtools.assumptions says why; the paper's Tables II-III use "centre")
    on_liftoff : "raise" (default) raises :class:`LiftOffError` naming the wheel;
        "report" returns the raw solution with ``lifted_off`` set and ``valid`` False

    Returns
    -------
    Reactions
    """
    if on_liftoff not in ("raise", "report"):
        raise ValueError(f"on_liftoff must be 'raise' or 'report', got {on_liftoff!r}")
    check_pose(pose)
    Mk = spring_moment(rover, pose.psi)
    lam = line_factor(line)
    wl = loads(rover, mass_model)
    Z = tuple(
        scalar("vertical").call(
            geom=rover.geometry,
            theta=(pose.theta1, pose.theta4),
            angles=pose.alpha,
            lam=lam,
            loads=wl,
            M_k=Mk,
        )
    )
    lifted = tuple(w for w, z in zip(WHEELS, Z) if z < 0)
    if lifted and on_liftoff == "raise":
        vals = ", ".join(f"R_{w}Z = {z:.4g} N" for w, z in zip(WHEELS, Z) if z < 0)
        raise LiftOffError(
            f"wheel(s) {', '.join(lifted)} lift off in this pose ({vals} < 0): "
            "no static equilibrium with all wheels on the ground"
        )
    normal = tuple(z * math.cos(a) for z, a in zip(Z, pose.alpha))
    tang = tuple(-z * math.sin(a) for z, a in zip(Z, pose.alpha))
    return Reactions(
        Z,
        normal,
        tang,
        mass_model,
        line,
        Mk,
        rover.weight,
        lifted,
        _assumptions(rover, mass_model, line),
    )


@functools.lru_cache(maxsize=256)
def _assumptions(rover: Rover, mass_model: str, line: str) -> Assumptions:
    return Assumptions(
        mass_model=mass_model,
        line=line,
        weight=rover.weight,
        spring_preload=rover.spring_preload,
        spring_k=rover.spring_k,
        spring_one_sided=rover.spring_one_sided,
    )


def eq1_flat_reactions(rover: Rover) -> tuple[float, float, float]:
    """Eq. (1): vertical reactions on flat ground for an eccentric weight, whole mass at
    D above wheel B (N).  Only exact for the paper's nominal geometry; the general model
    is :func:`static_reactions`."""
    W, e, p = rover.weight, rover.e, rover.bogie_span
    return (W / 3 * (1 + e / p), W / 3 * (1 + e / p), W / 3 * (1 - 2 * e / p))


def reactions_on_slope(
    rover: Rover, angle: float, mass_model: MassModel = asm.MASS_MODEL, line: Line = asm.LINE
) -> Reactions:
    """Reactions on a uniform slope of ``angle`` rad (positive: ground rising toward the
    rear, the rover heading downhill); the raw solution, lift-off reported (Fig. 10)."""
    pose = pose_on_profile(rover, Profile.slope(angle), 0.0)
    return static_reactions(rover, pose, mass_model, line, on_liftoff="report")


def slope_limits(
    rover: Rover,
    mass_model: MassModel = asm.MASS_MODEL,
    line: Line = asm.LINE,
    tol: float = 1e-10,
) -> tuple[float, float]:
    """Lowest and highest uniform ground slope (rad) for which both bogie wheels keep a
    positive normal reaction (paper Fig. 10; Fig. 18 with a spring).

    Found by bisection on ``min(R_AN, R_BN)`` from the flat pose outward.

    Raises
    ------
    ValueError
        if a bogie wheel is already unloaded on flat ground.
    """

    def margin(a: float) -> float:
        n = reactions_on_slope(rover, a, mass_model, line).normal
        return min(n[0], n[1])

    if margin(0.0) <= 0:
        raise ValueError("a bogie wheel is unloaded on flat ground: no slope range")
    out = []
    for sign in (-1.0, 1.0):
        lo, hi = 0.0, sign * 1.2  # 69 deg: far beyond any bogie lift-off
        if margin(hi) > 0:
            out.append(hi)
            continue
        while abs(hi - lo) > tol:
            mid = 0.5 * (lo + hi)
            if margin(mid) > 0:
                lo = mid
            else:
                hi = mid
        out.append(lo)
    return (out[0], out[1])

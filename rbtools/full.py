"""The whole rover in three dimensions: two rocker-bogie sides and a differential
(``derive/full.py``, generated ``full_pose`` and ``full_statics``).

Frame: x forward (toward wheel A), y left, z up, on the ground plane; the origin lies
below the midpoint of the two rocker pivots D.  Wheels in the order (A_L, B_L, C_L,
A_R, B_R, C_R).  The body pitch is the mean of the rockers' pitch (a bar or gear
differential of ratio 1, which puts the same torque on both rockers); its roll follows
the pivots.  Contact forces are parallel to gravity (the paper's vertical reactions, in
three dimensions): the six normal loads are statically determinate.  The side planes
stay perpendicular to the ground plane: exact on a uniform slope of any direction
(``gravity``), an approximation of order roll^2 on uneven ground.

Units: SI (m, kg, N, N*m, rad).
"""

from __future__ import annotations

import math
from dataclasses import dataclass, field, fields

import numpy as np

from rbtools._generated import scalar
from rbtools.assumptions import Assumptions
from rbtools.geometry import Rover
from rbtools.spring import spring_law

__all__ = [
    "FULL_WHEELS",
    "FullPose",
    "FullReactions",
    "FullRover",
    "TipOver",
    "full_pose",
    "full_static_reactions",
    "tip_over",
    "tip_over_angle",
]

FULL_WHEELS = ("A_L", "B_L", "C_L", "A_R", "B_R", "C_R")
_DIRECTIONS = {"forward": 0.0, "left": math.pi / 2, "backward": math.pi, "right": -math.pi / 2}


@dataclass(frozen=True)
class FullRover:
    """The whole six-wheel rover: two sides of the same :class:`Rover` geometry.

    Attributes
    ----------
    side : Rover
        Geometry, wheel-motor mass (``side.m_wheel`` for each of the six wheels) and the
        spring of each side (both sides alike); ``side.m_body`` and ``side.e`` are not
        used (the body is ``m_body`` at ``cg``).
    track : float or (front, middle, rear)
        Lateral distance between the left and right wheel centres (m): one value, or one
        per wheel pair (A, B, C with the bogie forward).
    m_body : float
        The whole body-payload mass (kg).
    cg : (x, y, z)
        The body's centre of mass relative to the midpoint of the two rocker pivots D, in
        the body frame (m): x forward (toward A), y left, z up.
    pivot_track : float, optional
        Lateral distance between the two rocker pivots D (m); default the middle track.
    """

    side: Rover = field(default_factory=Rover.paper)
    track: float | tuple[float, float, float] = 0.2
    m_body: float = 1.0
    cg: tuple[float, float, float] = (0.0, 0.0, 0.0)
    pivot_track: float | None = None

    def __post_init__(self) -> None:
        if not isinstance(self.side, Rover):
            raise ValueError(f"side must be a Rover, got {self.side!r}")
        t = self.track if isinstance(self.track, tuple) else (self.track,) * 3
        if len(t) != 3:
            raise ValueError(f"track must be one value or (front, middle, rear), got {t!r}")
        for name, v in (("track", t[0]), ("track", t[1]), ("track", t[2]),
                        ("pivot_track", self.pivot_track if self.pivot_track else 1.0),
                        ("m_body", self.m_body)):  # fmt: skip
            if isinstance(v, bool) or not isinstance(v, (int, float)) or not math.isfinite(v):
                raise ValueError(f"{name} must be a finite number, got {v!r}")
        if min(t) <= 0 or (self.pivot_track is not None and self.pivot_track <= 0):
            raise ValueError(f"track and pivot_track must be > 0 m, got {t}, {self.pivot_track}")
        if self.m_body < 0:
            raise ValueError(f"m_body must be >= 0 kg, got {self.m_body!r}")
        if len(self.cg) != 3 or not all(math.isfinite(float(c)) for c in self.cg):
            raise ValueError(f"cg must be three finite coordinates (x, y, z) in m, got {self.cg!r}")

    @classmethod
    def paper(cls, track: float = 0.2) -> FullRover:
        """Two halves of the paper's rover (Table I): the body twice the half rover's
        0.50 kg at D with its eccentricity; ``track`` (m) is not given by the paper."""
        side = Rover.paper()
        return cls(side=side, track=track, m_body=2 * side.m_body, cg=(side.e, 0.0, 0.0))

    def with_(self, **changes) -> FullRover:
        """A copy with some fields changed (validated again)."""
        kw = {f.name: getattr(self, f.name) for f in fields(self)}
        kw.update(changes)
        return FullRover(**kw)

    @property
    def half_tracks(self) -> tuple[float, float, float, float]:
        """Half tracks (m) of wheels A, B, C and of the pivots D."""
        t = self.track if isinstance(self.track, tuple) else (self.track,) * 3
        pt = t[1] if self.pivot_track is None else self.pivot_track
        return (t[0] / 2, t[1] / 2, t[2] / 2, pt / 2)

    @property
    def weight(self) -> float:
        """Weight of the whole rover (N)."""
        return (self.m_body + 6 * self.side.m_wheel) * self.side.g


@dataclass(frozen=True)
class FullPose:
    """Configuration of the whole rover (angles in rad, points in m, rover frame).

    Attributes
    ----------
    theta : (2, 2)
        (theta1, theta4) of the left and right side (the planar angles of each side).
    psi : (2,)
        Rocker-bogie angle of each side.
    rocker, bogie : (2,)
        Pitch (nose up) of each rocker and bogie from the flat pose.
    body_pitch, body_roll : float
        The body's pitch (nose up; the mean of the rockers') and roll (left side up).
    centres, contacts : (6, 3)
        Wheel centres and contact points.
    E, D : (2, 3)
        Bogie hinges and rocker pivots.
    h, alpha : (6,)
        The contact heights and tangent angles the pose was solved for.
    """

    theta: np.ndarray
    psi: np.ndarray
    rocker: np.ndarray
    bogie: np.ndarray
    body_pitch: float
    body_roll: float
    centres: np.ndarray
    contacts: np.ndarray
    E: np.ndarray
    D: np.ndarray
    h: np.ndarray
    alpha: np.ndarray


def _six(name: str, v) -> np.ndarray:
    try:
        a = np.asarray(v, dtype=float).ravel()
    except (TypeError, ValueError):
        raise ValueError(
            f"{name} must be 6 numbers ({', '.join(FULL_WHEELS)}), got {v!r}"
        ) from None
    if a.size != 6:
        raise ValueError(f"{name} must have 6 entries ({', '.join(FULL_WHEELS)}), got {a.size}")
    bad = ~np.isfinite(a)
    if bad.any():
        i = int(np.flatnonzero(bad)[0])
        raise ValueError(f"{name} for wheel {FULL_WHEELS[i]} must be finite, got {a[i]!r}")
    return a


def _flat(rover: FullRover) -> list[float]:
    out = scalar("full_pose").call(
        geom=rover.side.geometry, h=[0.0] * 6, alpha=[0.0] * 6, y=rover.half_tracks
    )
    return out


def full_pose(rover: FullRover, h, ground=None) -> FullPose:
    """Pose of the whole rover on contacts of heights ``h`` (m) and, optionally, local
    ground pitch angles ``ground`` (rad, the tangent angle under each wheel, positive
    rising toward the rear as in :func:`rbtools.solve_pose`), both in the order
    (A_L, B_L, C_L, A_R, B_R, C_R).

    Raises
    ------
    ValueError
        for bad input or contacts a side cannot reach (naming the side and wheels).
    """
    H = _six("h", h)
    A = np.zeros(6) if ground is None else _six("ground", ground)
    if (np.abs(A) > math.pi / 2).any():
        i = int(np.flatnonzero(np.abs(A) > math.pi / 2)[0])
        raise ValueError(f"ground angle of wheel {FULL_WHEELS[i]} must satisfy |a| <= pi/2 rad")
    out = np.array(
        scalar("full_pose").call(geom=rover.side.geometry, h=H, alpha=A, y=rover.half_tracks)
    )
    theta, s = out[0:4].reshape(2, 2), out[4:8].reshape(2, 2)
    for k, side in enumerate(("left", "right")):
        if not abs(s[k, 0]) <= 1:
            raise ValueError(f"{side} side: wheels A and B unreachable (Eq. 6, |s4| = "
                             f"{abs(s[k, 0]):.4g} > 1)")  # fmt: skip
        if not abs(s[k, 1]) <= 1:
            raise ValueError(f"{side} side: wheel C unreachable (Eq. 7, |s5| = "
                             f"{abs(s[k, 1]):.4g} > 1)")  # fmt: skip
    flat = np.array(_flat(rover))[0:4].reshape(2, 2)
    return FullPose(
        theta=theta,
        psi=theta[:, 0] - theta[:, 1],
        rocker=-(theta[:, 1] - flat[:, 1]),
        bogie=-(theta[:, 0] - flat[:, 0]),
        body_pitch=float(out[8]),
        body_roll=float(out[9]),
        centres=out[10:28].reshape(6, 3),
        contacts=out[28:46].reshape(6, 3),
        E=out[46:52].reshape(2, 3),
        D=out[52:58].reshape(2, 3),
        h=H,
        alpha=A,
    )


@dataclass(frozen=True)
class FullReactions:
    """Normal loads of the whole rover (N), along gravity.

    Attributes
    ----------
    normal : (6,)
        Contact loads of (A_L, B_L, C_L, A_R, B_R, C_R), N (the raw solution where a
        wheel lifts off).
    lifted_off : (6,) bool
        Wheels that would need a pulling force.
    valid : bool
        No wheel lifts off.
    differential_torque : float
        The torque the differential applies to each rocker (N*m).
    spring_moment : (2,)
        Spring moments of the left and right hinge E (N*m, Eq. 14).
    gravity : (3,)
        Unit vector of gravity in the rover frame.
    weight : float, N
    assumptions : Assumptions
    """

    normal: np.ndarray
    lifted_off: np.ndarray
    valid: bool
    differential_torque: float
    spring_moment: np.ndarray
    gravity: np.ndarray
    weight: float
    assumptions: Assumptions


def _gravity(gravity) -> tuple[np.ndarray, np.ndarray, np.ndarray]:
    u = np.array([0.0, 0.0, -1.0]) if gravity is None else np.asarray(gravity, dtype=float)
    if u.shape != (3,) or not np.all(np.isfinite(u)) or np.linalg.norm(u) == 0:
        raise ValueError(f"gravity must be a finite nonzero 3-vector, got {gravity!r}")
    u = u / np.linalg.norm(u)
    if u[2] >= 0:
        raise ValueError(
            f"gravity {tuple(u)} does not press the rover onto its ground (its z must be < 0)"
        )
    # two unit vectors normal to gravity: the moment has no component along it
    ref = np.array([1.0, 0.0, 0.0]) if abs(u[0]) < 0.9 else np.array([0.0, 1.0, 0.0])
    e1 = ref - ref.dot(u) * u
    e1 /= np.linalg.norm(e1)
    return u, e1, np.cross(u, e1)


def full_static_reactions(rover: FullRover, pose: FullPose, gravity=None) -> FullReactions:
    """Normal loads of the six wheels standing still in ``pose`` (contact forces
    parallel to gravity, acting at the contact points; the springs of both sides at
    their ``psi``, Eq. 14).

    Parameters
    ----------
    rover : FullRover
    pose : FullPose
    gravity : (3,), optional
        Direction of gravity in the rover frame (any length), default straight down
        ``(0, 0, -1)``; e.g. a uniform slope of angle s falling toward the left:
        ``(0, sin s, -cos s)``.

    Returns
    -------
    FullReactions
        A wheel that would need a pulling force is reported in ``lifted_off`` and
        ``valid`` is False.
    """
    u, e1, e2 = _gravity(gravity)
    sd = rover.side
    flat = np.array(_flat(rover))[0:4].reshape(2, 2)
    Mk = [spring_law(sd, float(pose.psi[k] - (flat[k, 0] - flat[k, 1]))) for k in range(2)]
    out = scalar("full_statics").call(
        geom=sd.geometry, theta=pose.theta.ravel(), h=pose.h, alpha=pose.alpha,
        y=rover.half_tracks, cg=rover.cg, u=u, e1=e1, e2=e2,
        loads=(rover.m_body * sd.g, sd.m_wheel * sd.g), M_k=Mk,
    )  # fmt: skip
    A = np.array(out[:49]).reshape(7, 7).T  # stored column-major
    b = np.array(out[49:])
    det = np.linalg.det(A)
    if not np.isfinite(det) or abs(det) < 1e-12 * max(1.0, np.abs(A).max()) ** 7:
        raise ValueError("the equilibrium of the whole rover is singular in this pose")
    x = np.linalg.solve(A, b)
    Z = x[:6]
    lifted = Z < 0
    a = Assumptions(
        mass_model="wheels", line="contact", weight=rover.weight,
        spring_preload=sd.spring_preload, spring_k=sd.spring_k,
        spring_one_sided=sd.spring_one_sided,
    )  # fmt: skip
    return FullReactions(
        normal=Z, lifted_off=lifted, valid=not lifted.any(), differential_torque=float(x[6]),
        spring_moment=np.array(Mk), gravity=u, weight=rover.weight, assumptions=a,
    )  # fmt: skip


@dataclass(frozen=True)
class TipOver:
    """Result of :func:`tip_over`.

    Attributes
    ----------
    angle : float
        Slope angle (rad) at which the first wheel loses its load (85 deg, the end of
        the range searched, if none does).
    wheel : str
        That wheel (one of :data:`FULL_WHEELS`; "-" if none loses its load by 85 deg).
    azimuth : float
        Direction in which the ground falls (rad from +x toward +y).
    """

    angle: float
    wheel: str
    azimuth: float

    @property
    def degrees(self) -> float:
        return math.degrees(self.angle)


def _azimuth(direction) -> float:
    if isinstance(direction, str):
        if direction not in _DIRECTIONS:
            raise ValueError(
                f"direction must be one of {', '.join(_DIRECTIONS)} or an azimuth in rad, "
                f"got {direction!r}"
            )
        return _DIRECTIONS[direction]
    az = float(direction)
    if not math.isfinite(az):
        raise ValueError(f"direction azimuth must be finite, got {direction!r}")
    return az


def slope_gravity(angle: float, azimuth: float) -> np.ndarray:
    """Gravity in the rover frame on a uniform slope of ``angle`` (rad) whose ground falls
    toward ``azimuth`` (rad from +x toward +y)."""
    return np.array(
        [math.sin(angle) * math.cos(azimuth), math.sin(angle) * math.sin(azimuth),
         -math.cos(angle)]
    )  # fmt: skip


def tip_over(rover: FullRover, direction, tol: float = 1e-10) -> TipOver:
    """The slope at which the rover, standing on a uniform slope whose ground falls
    toward ``direction`` ("left", "right", "forward", "backward" or an azimuth in rad
    from +x toward +y), first loses a wheel's load (a wheel lifts or the rover tips):
    found by bisection on the smallest normal load, the suspension in its flat pose
    (a uniform slope does not articulate it).

    Raises
    ------
    ValueError
        if a wheel is already unloaded on level ground.
    """
    az = _azimuth(direction)
    pose = full_pose(rover, np.zeros(6))

    def least(angle):
        Z = full_static_reactions(rover, pose, slope_gravity(angle, az)).normal
        return float(Z.min()), int(np.argmin(Z))

    m0, i0 = least(0.0)
    if m0 <= 0:
        raise ValueError(f"wheel {FULL_WHEELS[i0]} is unloaded on level ground")
    lo, hi = 0.0, math.radians(85.0)  # steeper, the forces along gravity cannot hold it
    if least(hi)[0] > 0:
        return TipOver(hi, "-", az)
    while hi - lo > tol:
        mid = 0.5 * (lo + hi)
        if least(mid)[0] > 0:
            lo = mid
        else:
            hi = mid
    return TipOver(lo, FULL_WHEELS[least(hi)[1]], az)


def tip_over_angle(rover: FullRover, direction) -> float:
    """The slope angle (rad) at which a wheel first lifts or the rover tips, for
    ``direction`` = "left", "right", "forward", "backward" or an azimuth in rad (the
    direction in which the ground falls): :attr:`tip_over`'s angle."""
    return tip_over(rover, direction).angle

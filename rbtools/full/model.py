"""The whole rover in three dimensions: two rocker-bogie sides and a differential
(``derive/full.py``, generated ``full_pose`` and ``full_statics``).

Frame: x forward (toward wheel A), y left, z up, on the ground plane; the origin lies
below the midpoint of the two rocker pivots D.  Wheels in the order (A_L, B_L, C_L,
A_R, B_R, C_R).  The body pitch is the mean of the rockers' pitch (a bar or gear
differential of ratio 1, which puts the same torque on both rockers); its roll follows
the pivots.  Contact forces are parallel to gravity (the paper's vertical reactions, in
three dimensions): the six normal loads are statically determinate.  The side planes
stay perpendicular to the ground plane: exact on a uniform slope of any direction
(``gravity``); on uneven ground an approximation whose error is first order in the
body's roll (about 0.27 % of the weight for one wheel on a step of r/2 against MuJoCo,
docs/dynamics.md), and the roll is taken from the pivots' heights over the pivot track
(overstated when the wheels' track is wider, e.g. Curiosity).

Units: SI (m, kg, N, N*m, rad).
"""

from __future__ import annotations

import importlib
import math
from dataclasses import dataclass, field, fields

import numpy as np

from rbtools.assumptions import Assumptions
from rbtools.kernels.runtime import scalar
from rbtools.rover import Rover
from rbtools.spring import spring_law
from rbtools.step.preload import min_preload

__all__ = [
    "FULL_WHEELS",
    "FullPose",
    "FullReactions",
    "FullRover",
    "PreloadSchedule",
    "Stability",
    "TipOver",
    "Turning",
    "centre_of_mass",
    "full_pose",
    "full_static_reactions",
    "half_rover",
    "preload_schedule",
    "slope_gravity",
    "stability",
    "tip_over",
    "tip_over_angle",
    "turning",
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
        for name, v in (
            ("track", t[0]),
            ("track", t[1]),
            ("track", t[2]),
            ("pivot_track", self.pivot_track if self.pivot_track else 1.0),
            ("m_body", self.m_body),
        ):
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

    @classmethod
    def from_toml(cls, path) -> FullRover:
        """The whole rover of a whole-rover file (TOML, units in the keys): a rover file
        for one side plus a ``[full]`` table (``track_mm``, ``m_body_kg``, ``cg_mm``,
        optional ``pivot_track_mm``); see :mod:`rbtools.files.full_rover`.

        The file format lives above the model (``rbtools.files``, which imports this
        module): its reader is looked up by name when called.

        Raises
        ------
        ValueError
            (:class:`rbtools.files.full_rover.FullRoverFileError`) naming the file and the key.
        """
        return importlib.import_module("rbtools.files.full_rover").load_full_rover_file(path)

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
    body_cg, centre_of_mass : (3,)
        The body's centre of mass (its ``cg`` carried by the body's pitch and roll) and
        the whole rover's (the six wheel-motor units at their centres), for the rover the
        pose was solved for.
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
    body_cg: np.ndarray
    centre_of_mass: np.ndarray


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


def _pose_outputs(rover: FullRover, h, alpha) -> np.ndarray:
    """The generated ``full_pose`` of ``rover`` on contacts ``h``, ``alpha``: all its
    outputs' entries, in order."""
    sd = rover.side
    return np.array(
        scalar("full_pose").call(
            geom=sd.geometry,
            h=h,
            alpha=alpha,
            y=rover.half_tracks,
            cg=rover.cg,
            masses=(rover.m_body, sd.m_wheel),
        )
    )


def _flat(rover: FullRover) -> np.ndarray:
    return _pose_outputs(rover, [0.0] * 6, [0.0] * 6)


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
    out = _pose_outputs(rover, H, A)
    theta, s = out[0:4].reshape(2, 2), out[4:8].reshape(2, 2)
    for k, side in enumerate(("left", "right")):
        if not abs(s[k, 0]) <= 1:
            raise ValueError(
                f"{side} side: wheels A and B unreachable (Eq. 6, |s4| = {abs(s[k, 0]):.4g} > 1)"
            )
        if not abs(s[k, 1]) <= 1:
            raise ValueError(
                f"{side} side: wheel C unreachable (Eq. 7, |s5| = {abs(s[k, 1]):.4g} > 1)"
            )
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
        body_cg=out[58:61],
        centre_of_mass=out[61:64],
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
        geom=sd.geometry,
        theta=pose.theta.ravel(),
        h=pose.h,
        alpha=pose.alpha,
        y=rover.half_tracks,
        cg=rover.cg,
        u=u,
        e1=e1,
        e2=e2,
        loads=(rover.m_body * sd.g, sd.m_wheel * sd.g),
        M_k=Mk,
    )
    A = np.array(out[:49]).reshape(7, 7).T  # stored column-major
    b = np.array(out[49:])
    det = np.linalg.det(A)
    if not np.isfinite(det) or abs(det) < 1e-12 * max(1.0, np.abs(A).max()) ** 7:
        raise ValueError("the equilibrium of the whole rover is singular in this pose")
    x = np.linalg.solve(A, b)
    Z = x[:6]
    lifted = Z < 0
    a = Assumptions(
        mass_model="wheels",
        line="contact",
        weight=rover.weight,
        spring_preload=sd.spring_preload,
        spring_k=sd.spring_k,
        spring_one_sided=sd.spring_one_sided,
    )
    return FullReactions(
        normal=Z,
        lifted_off=lifted,
        valid=not lifted.any(),
        differential_torque=float(x[6]),
        spring_moment=np.array(Mk),
        gravity=u,
        weight=rover.weight,
        assumptions=a,
    )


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
        [math.sin(angle) * math.cos(azimuth), math.sin(angle) * math.sin(azimuth), -math.cos(angle)]
    )


def tip_over(rover: FullRover, direction, tol: float = 1e-10) -> TipOver:
    """The slope at which the rover, standing on a uniform slope whose ground falls
    toward ``direction`` ("left", "right", "forward", "backward" or an azimuth in rad
    from +x toward +y), first loses a wheel's load (a wheel lifts or the rover tips):
    found by a scan in 0.5 deg steps and bisection of the first loss of the smallest
    normal load, the suspension in its flat pose (a uniform slope does not articulate
    it).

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
    # a wheel's load need not fall steadily with the slope (in oblique directions it can
    # vanish and come back): scan in 0.5 deg steps for the first loss, then bisect it
    top = math.radians(85.0)  # steeper, the forces along gravity cannot hold it
    grid = np.linspace(0.0, top, 171)
    lo = None
    for a, b in zip(grid, grid[1:]):
        if least(float(b))[0] <= 0:
            lo, hi = float(a), float(b)
            break
    if lo is None:
        return TipOver(top, "-", az)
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


# -- stability: support polygon and force-angle measure ------------------------------------
def centre_of_mass(rover: FullRover, pose: FullPose) -> np.ndarray:
    """The whole rover's centre of mass in the rover frame (m): the body (its ``cg``
    carried by the body's pitch and roll) and the six wheel-motor units at their
    centres, from the generated ``full_pose`` of ``rover`` on the contacts ``pose`` was
    solved for (its ``centre_of_mass`` when ``rover`` is the one it was solved for)."""
    return _pose_outputs(rover, pose.h, pose.alpha)[61:64]


def _hull(points: np.ndarray) -> list[int]:
    """Indices of the convex hull of 2-D ``points`` in counter-clockwise order
    (Andrew's monotone chain; collinear points dropped)."""
    order = sorted(range(len(points)), key=lambda i: (points[i, 0], points[i, 1]))

    def cross(o, a, b):
        return (points[a, 0] - points[o, 0]) * (points[b, 1] - points[o, 1]) - (
            points[a, 1] - points[o, 1]
        ) * (points[b, 0] - points[o, 0])

    lower, upper = [], []
    for i in order:
        while len(lower) >= 2 and cross(lower[-2], lower[-1], i) <= 1e-15:
            lower.pop()
        lower.append(i)
    for i in reversed(order):
        while len(upper) >= 2 and cross(upper[-2], upper[-1], i) <= 1e-15:
            upper.pop()
        upper.append(i)
    return lower[:-1] + upper[:-1]


@dataclass(frozen=True)
class Stability:
    """Tip-over stability of the whole rover in a pose (Papadopoulos and Rey, 1996).

    Attributes
    ----------
    support : tuple of str
        The wheels whose contact points span the support polygon (projected along
        gravity), counter-clockwise seen from above.
    angles : dict
        Tip-over axis ``"<wheel>-<wheel>"`` (an edge of the support polygon) -> the
        force-angle stability angle (rad): the angle by which the weight, seen along the
        axis, would have to turn about it before the rover tips (negative: it tips).
    margin : float
        The smallest of those angles (rad).
    axis : str
        The axis of the smallest angle.
    measure : float
        Papadopoulos and Rey's measure ``min_i theta_i |d_i| |f_i|`` (N*m): the angle
        weighted by the distance of the centre of mass from the axis and the weight's
        component normal to it.
    centre_of_mass : (3,) m
    """

    support: tuple[str, ...]
    angles: dict
    margin: float
    axis: str
    measure: float
    centre_of_mass: np.ndarray


def stability(rover: FullRover, pose: FullPose, gravity=None) -> Stability:
    """The support polygon and the force-angle stability measure of ``pose`` with the
    weight along ``gravity`` (default straight down), for every tip-over axis."""
    u, e1, e2 = _gravity(gravity)
    c = centre_of_mass(rover, pose)
    P = pose.contacts
    flat = np.column_stack([P @ e1, P @ e2])  # projected along gravity
    if np.cross(e1, e2).dot(-u) < 0:  # counter-clockwise seen against gravity
        flat[:, 1] *= -1
    hull = _hull(flat)
    f = rover.weight * u
    angles, measures = {}, {}
    for k, i in enumerate(hull):
        j = hull[(k + 1) % len(hull)]
        a = P[j] - P[i]
        a /= np.linalg.norm(a)
        d = (c - P[i]) - ((c - P[i]) @ a) * a  # from the axis to the centre of mass
        fn = f - (f @ a) * a  # the weight's component normal to the axis
        nd, nf = np.linalg.norm(d), np.linalg.norm(fn)
        cosang = np.clip(-(d @ fn) / (nd * nf), -1.0, 1.0)
        # stable (positive) where the weight's moment about the axis (interior on its
        # left, seen against gravity) turns the rover back onto its support
        sign = 1.0 if np.cross(d, fn) @ a < 0 else -1.0
        theta = sign * math.acos(float(cosang))
        name = f"{FULL_WHEELS[i]}-{FULL_WHEELS[j]}"
        angles[name] = theta
        measures[name] = theta * nd * nf
    axis = min(angles, key=angles.get)
    return Stability(
        tuple(FULL_WHEELS[i] for i in hull),
        angles,
        angles[axis],
        axis,
        min(measures.values()),
        c,
    )


# -- skid steering ---------------------------------------------------------------------------
@dataclass(frozen=True)
class Turning:
    """A skid-steer turn (the left wheels driving one way or slower, the right the other),
    quasi-statically, in place or on a radius.

    Attributes
    ----------
    resisting : float
        Yaw moment the ground's lateral friction opposes to the turn (N*m): every wheel
        slides sideways with ``mu_lat N_i`` at its distance from the turning centre's x.
        Coulomb friction does not depend on the sliding speed, so this does not depend on
        the radius (only on where the lateral forces balance).
    available : float
        Largest yaw moment the drives can produce within their grip, ``|F_i| <= f N_i``,
        with their longitudinal forces in balance (``sum F_i = 0``: the turn is steady):
        ``f sum_i N_i |y_i - y_m|``, ``y_m`` the load-weighted median of the wheels' y
        (N*m; ``f y sum N_i`` for equal loads on both sides).
    margin : float
        ``available - resisting`` (N*m), >= 0 where the rover can turn.
    centre_x : float
        Abscissa of the turning centre (m): where the lateral friction forces balance
        (the load-weighted median of the wheels' x).
    normal : (6,) N
        The normal loads used.
    radius : float
        Lateral position of the turning centre (m): 0 in place, > 0 a left turn about
        ``(centre_x, radius)``, < 0 a right turn.
    drives : (6,) N
        Longitudinal drive forces (forward positive) producing the resisting moment in
        balance: the available extreme scaled by ``resisting / available`` (within grip
        where the rover can turn).
    speed : (6,)
        Forward ground speed of each wheel per unit yaw rate (m/s per rad/s): ``R - y_i``
        for a left turn, ``y_i - R`` for a right one (``R`` the radius).
    braking : (6,) bool
        Wheels whose drive works against their motion (on a radius larger than the half
        track the inner side brakes).
    power : float
        Drive power per unit yaw rate, ``sum F_i speed_i`` (W per rad/s): the work done
        against lateral friction, equal to ``resisting`` at every radius.
    """

    resisting: float
    available: float
    margin: float
    centre_x: float
    normal: np.ndarray
    radius: float = 0.0
    drives: np.ndarray | None = None
    speed: np.ndarray | None = None
    braking: np.ndarray | None = None
    power: float = 0.0

    @property
    def can_turn(self) -> bool:
        """The drives can overcome the lateral friction (``margin >= 0``)."""
        return self.margin >= 0


def _weighted_median(v: np.ndarray, w: np.ndarray) -> float:
    """The smallest ``v[k]`` at which the weights ``w`` of the values up to it reach half
    their sum."""
    order = np.argsort(v, kind="stable")
    cum = np.cumsum(w[order])
    return float(v[order][np.searchsorted(cum, cum[-1] / 2)])


def turning(
    rover: FullRover,
    mu_lat: float,
    friction: float,
    pose: FullPose | None = None,
    gravity=None,
    radius: float = 0.0,
) -> Turning:
    """Skid-steer turning in place or on a radius (the paper's next step: the preload
    lowers the front and rear loads, and with them the lateral friction that resists
    the turn).

    Quasi-static: no inertia, so the ground's forces balance among themselves; lateral
    Coulomb friction ``mu_lat N_i`` opposes each wheel's sideways sliding (its sense set
    by the wheel's x against the turning centre's), the drives' longitudinal forces
    within ``f N_i`` and summing to zero.

    Parameters
    ----------
    rover : FullRover
        Its spring (``rover.side.spring_preload``, ``spring_k``) sets the load sharing.
    mu_lat : float
        Lateral (sliding) friction coefficient of the wheels (-).
    friction : float
        Longitudinal friction coefficient available to the drives (-).
    pose : FullPose, optional
        Default the flat pose.
    gravity : (3,), optional
        As :func:`full_static_reactions`.
    radius : float
        Lateral position (m) of the turning centre from the pivot midpoint: 0 (default)
        in place, > 0 turning left, < 0 turning right.
    """
    for name, v in (("mu_lat", mu_lat), ("friction", friction)):
        if not (isinstance(v, (int, float)) and math.isfinite(v) and v >= 0):
            raise ValueError(f"{name} must be a finite coefficient >= 0, got {v!r}")
    if (
        isinstance(radius, bool)
        or not isinstance(radius, (int, float))
        or not math.isfinite(radius)
    ):
        raise ValueError(f"radius must be a finite length in m (0: in place), got {radius!r}")
    pose = full_pose(rover, np.zeros(6)) if pose is None else pose
    R = full_static_reactions(rover, pose, gravity)
    if not R.valid:
        lifted = ", ".join(w for w, b in zip(FULL_WHEELS, R.lifted_off) if b)
        raise ValueError(f"wheel(s) {lifted} lift off: no turn on this ground")
    N = R.normal
    x, y = pose.contacts[:, 0], pose.contacts[:, 1]
    # the lateral friction forces mu N sign(x - x0) balance at the weighted median of x
    x0 = _weighted_median(x, N)
    resisting = float(mu_lat * np.sum(N * np.abs(x - x0)))
    # drives: max sum c_i F_i, c_i = -s y_i (yaw in the turn's sense), |F_i| <= f N_i,
    # sum F_i = 0; its optimum pushes every wheel with c_i above the weighted median of c
    # forward and every one below back, at its limit (the median wheels balance the sum)
    s = -1.0 if radius < 0 else 1.0
    c, u = -s * y, friction * N
    lam = _weighted_median(c, u)
    available = float(np.sum(u * np.abs(c - lam)))
    F = np.where(c > lam, u, np.where(c < lam, -u, 0.0))
    mid = c == lam
    F[mid] = -F[~mid].sum() * u[mid] / u[mid].sum() if u[mid].sum() > 0 else 0.0
    drives = F * (resisting / available) if available > 0 else np.zeros(6)
    speed = s * (radius - y)
    return Turning(
        resisting,
        available,
        available - resisting,
        x0,
        N,
        float(radius),
        drives,
        speed,
        drives * speed < -1e-15,
        float(drives @ speed),
    )


@dataclass(frozen=True)
class PreloadSchedule:
    """The preloads an actuated spring would switch between (N*m), with the turning
    moments they leave.

    Attributes
    ----------
    turn : float
        The preload that minimises the yaw moment resisting a turn in place, every wheel
        keeping at least ``min_load`` (N*m).
    climb : float or None
        The least preload that lets the first wheel start to climb a step of height r
        (:func:`rbtools.min_preload` of one side, half the body on it; None where no
        preload does).
    resisting_turn, resisting_climb : float
        The resisting yaw moments at those preloads (N*m; None if ``climb`` is None).
    min_load : float
        The smallest wheel load kept while turning (N).
    """

    turn: float
    climb: float | None
    resisting_turn: float
    resisting_climb: float | None
    min_load: float


def half_rover(rover: FullRover) -> Rover:
    """One side with half the body on it (its eccentricity the centre of mass's x): the
    planar model the paper studies, valid for symmetric ground."""
    return rover.side.with_(m_body=rover.m_body / 2, e=float(rover.cg[0]))


def preload_schedule(
    rover: FullRover,
    mu_lat: float,
    friction: float,
    min_load_fraction: float = 0.1,
    preload_bounds: tuple[float, float] | None = None,
    n: int = 401,
) -> PreloadSchedule:
    """The spring preload that eases a skid-steer turn and the one a climb needs.

    The normal loads on flat ground are affine in the preload (the spring moment is the
    preload there); the resisting moment is scanned over ``preload_bounds`` (N*m) on
    ``n`` points where every wheel keeps ``min_load_fraction`` of an equal share W/6.
    Default bounds: from 0 to the preload at which the first wheel falls to that load.
    """
    if not 0 <= min_load_fraction < 1:
        raise ValueError(f"min_load_fraction must lie in [0, 1), got {min_load_fraction!r}")
    need = min_load_fraction * rover.weight / 6
    if preload_bounds is None:
        flat = full_pose(rover, np.zeros(6))
        Z0 = full_static_reactions(
            rover.with_(side=rover.side.with_(spring_preload=0.0)), flat
        ).normal
        Z1 = full_static_reactions(
            rover.with_(side=rover.side.with_(spring_preload=1.0)), flat
        ).normal
        dZ = Z1 - Z0
        falls = dZ < 0
        top = float(np.min((Z0[falls] - need) / -dZ[falls])) if falls.any() else 1.0
        preload_bounds = (0.0, max(top, 0.0))
    lo, hi = (float(v) for v in preload_bounds)
    if not (math.isfinite(lo) and math.isfinite(hi) and lo <= hi):
        raise ValueError(f"preload_bounds must be finite (lower, upper) N*m, got {preload_bounds}")
    if not 2 <= int(n) <= 100_000:
        raise ValueError(f"n must be an integer in [2, 100000], got {n!r}")
    best = None
    for M in np.linspace(lo, hi, int(n)):
        rv = rover.with_(side=rover.side.with_(spring_preload=float(M)))
        try:
            t = turning(rv, mu_lat, friction)
        except ValueError:
            continue
        if t.normal.min() >= need and (best is None or t.resisting < best[1] - 1e-15):
            best = (float(M), t.resisting)
    if best is None:
        raise ValueError(
            f"no preload in [{lo:g}, {hi:g}] N*m keeps every wheel at {need:.4g} N or more"
        )
    try:
        climb = min_preload(half_rover(rover), friction)
        rv = rover.with_(side=rover.side.with_(spring_preload=climb))
        res_climb = turning(rv, mu_lat, friction).resisting
    except ValueError:
        climb, res_climb = None, None
    return PreloadSchedule(best[0], climb, best[1], res_climb, need)

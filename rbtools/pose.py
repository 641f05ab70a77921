"""Pose of the suspension on uneven ground: loop closure (paper Eqs. 2-7)."""

from __future__ import annotations

import functools
import math
from collections.abc import Sequence
from dataclasses import dataclass

from rbtools.kernels.runtime import scalar
from rbtools.rover import Rover

WHEELS = ("A", "B", "C")


@dataclass(frozen=True)
class Pose:
    """Configuration of the half rover (angles in rad, coordinates in m).

    ``theta1 .. theta4`` and ``psi`` are measured counter-clockwise from +x as in the
    paper's Fig. 6 and Tables II-V; ``A .. E`` are (x, z) with wheel A's centre at
    ``x = 0`` unless the pose came from :func:`pose_on_profile`.  ``h`` and ``alpha``
    are the contact heights (m) and tangent angles (rad) it was solved for.
    """

    theta1: float
    theta2: float
    theta3: float
    theta4: float
    psi: float
    A: tuple[float, float]
    B: tuple[float, float]
    C: tuple[float, float]
    D: tuple[float, float]
    E: tuple[float, float]
    h: tuple[float, float, float]
    alpha: tuple[float, float, float]
    theta1_lower: float = math.nan
    theta4_lower: float = math.nan

    def degrees(self) -> dict[str, float]:
        """theta1..theta4 and psi in degrees, as printed in the paper's tables."""
        return {
            k: math.degrees(getattr(self, k))
            for k in ("theta1", "theta2", "theta3", "theta4", "psi")
        }

    def shifted(self, dx: float) -> Pose:
        """The same pose translated by ``dx`` along x (m)."""
        mv = lambda p: (p[0] + dx, p[1])  # noqa: E731
        return Pose(
            self.theta1,
            self.theta2,
            self.theta3,
            self.theta4,
            self.psi,
            mv(self.A),
            mv(self.B),
            mv(self.C),
            mv(self.D),
            mv(self.E),
            self.h,
            self.alpha,
            self.theta1_lower,
            self.theta4_lower,
        )


def check_pose(pose) -> Pose:
    """``pose`` itself; TypeError naming ``pose`` unless it is a :class:`Pose`."""
    if not isinstance(pose, Pose):
        raise TypeError(
            "pose must be a Pose (rbtools.solve_pose, flat_pose, pose_on_profile or "
            f"step_pose), got {type(pose).__name__}"
        )
    return pose


def _triple_checked(name: str, v) -> tuple[float, float, float]:
    try:
        vals = tuple(float(x) for x in v)
    except TypeError as exc:
        raise ValueError(f"{name} must be a sequence of 3 numbers (A, B, C), got {v!r}") from exc
    if len(vals) != 3:
        raise ValueError(f"{name} must have 3 entries (A, B, C), got {len(vals)}")
    for w, x in zip(WHEELS, vals):
        if not math.isfinite(x):
            raise ValueError(f"{name} for wheel {w} must be finite, got {x!r}")
    return vals


def _triple(name: str, v) -> tuple[float, float, float]:
    """``v`` as three finite floats; the slow path only to word the error."""
    try:
        a, b, c = v
        vals = (float(a), float(b), float(c))
    except (TypeError, ValueError):
        return _triple_checked(name, v)
    if not (_isfinite(vals[0]) and _isfinite(vals[1]) and _isfinite(vals[2])):
        return _triple_checked(name, v)
    return vals


_isfinite = math.isfinite
_HALF_PI = math.pi / 2


def _pose_from(out: list[float], h, alpha) -> Pose:
    """A :class:`Pose` from the 19 outputs of the generated ``pose`` (theta[4], psi,
    s[2], points[10], theta_lower[2]), built without the dataclass ``__init__`` (whose
    frozen ``__setattr__`` costs more than the evaluation)."""
    p = _new(Pose)
    d = p.__dict__
    d["theta1"], d["theta2"], d["theta3"], d["theta4"], d["psi"] = out[:5]
    d["A"] = (out[7], out[8])
    d["B"] = (out[9], out[10])
    d["C"] = (out[11], out[12])
    d["D"] = (out[13], out[14])
    d["E"] = (out[15], out[16])
    d["h"] = h
    d["alpha"] = alpha
    d["theta1_lower"] = out[17]
    d["theta4_lower"] = out[18]
    return p


_new = object.__new__


def solve_pose(rover: Rover, h: Sequence[float], alpha: Sequence[float] = (0.0, 0.0, 0.0)) -> Pose:
    """Solve the loop closure for given contacts (Eqs. 4-7), keeping the upper branch.

    Parameters
    ----------
    rover : Rover
    h : (h_A, h_B, h_C)
        Heights of the wheel-ground contact points (m).
    alpha : (alpha_A, alpha_B, alpha_C)
        Angles of the wheel-ground common tangents with the x axis (rad),
        ``|alpha| <= pi/2``; positive when the ground rises toward +x (rear);
        ``-pi/2`` is a vertical face ahead of the wheel, touched at centre height.

    Raises
    ------
    ValueError
        for NaN/infinite input, a tangent angle out of range, or contacts the
        suspension cannot reach (naming the wheels and the violated condition).
    """
    h = _triple("h", h)
    alpha = _triple("alpha", alpha)
    if not (abs(alpha[0]) <= _HALF_PI and abs(alpha[1]) <= _HALF_PI and abs(alpha[2]) <= _HALF_PI):
        for w, a in zip(WHEELS, alpha):
            if abs(a) > math.pi / 2:
                raise ValueError(f"alpha for wheel {w} must satisfy |alpha| <= pi/2 rad, got {a!r}")
    out = scalar("pose").call(geom=rover.geometry, h=h, alpha=alpha)
    s4, s5 = out[5], out[6]
    if not abs(s4) <= 1.0:
        dz = (h[0] + rover.r * math.cos(alpha[0])) - (h[1] + rover.r * math.cos(alpha[1]))
        raise ValueError(
            f"wheels A and B unreachable: the bogie cannot span a centre-height difference "
            f"z_A - z_B = {dz:.6g} m (Eq. 6 needs |C|/sqrt(A^2+B^2) <= 1, got {abs(s4):.4g})"
        )
    if not abs(s5) <= 1.0:
        raise ValueError(
            "wheel C unreachable: the rocker cannot reach the contact of wheel C at "
            f"h_C = {h[2]:.6g} m with the bogie in place (Eq. 7 needs |C|/sqrt(A^2+B^2) <= 1, "
            f"got {abs(s5):.4g})"
        )
    return _pose_from(out, h, alpha)


@functools.lru_cache(maxsize=256)
def _flat(geometry: tuple[float, ...], r: float) -> Pose:
    return solve_pose(_GeomOnly(geometry, r), (0.0, 0.0, 0.0))


@dataclass(frozen=True)
class _GeomOnly:
    geometry: tuple[float, ...]
    r: float


def flat_pose(rover: Rover) -> Pose:
    """The pose on flat horizontal ground (all h = 0, alpha = 0); gives ``psi0``."""
    return _flat(rover.geometry, rover.r)


# -- terrain profiles ----------------------------------------------------------------
@dataclass(frozen=True)
class Profile:
    """A piecewise-linear ground profile ``z(x)`` through the vertices ``(x_k, z_k)``.

    ``x`` must be non-decreasing; two vertices with the same ``x`` make a vertical
    step.  Beyond the first and last vertex the ground continues flat.
    """

    x: tuple[float, ...]
    z: tuple[float, ...]

    def __post_init__(self):
        if len(self.x) != len(self.z) or len(self.x) < 2:
            raise ValueError("profile needs x and z of the same length >= 2")
        if not all(math.isfinite(v) for v in (*self.x, *self.z)):
            raise ValueError("profile vertices must be finite")
        if any(b < a for a, b in zip(self.x, self.x[1:])):
            raise ValueError("profile x must be non-decreasing")

    @classmethod
    def step(cls, x_step: float, height: float) -> Profile:
        """Flat ground at z=0 for x < x_step and at z=height beyond (a step facing -x
        if height < 0 is a drop).  The rover travels toward -x, so a step it climbs with
        the front wheel lies at smaller x: use ``step_ahead``."""
        return cls((x_step - 1.0, x_step, x_step, x_step + 1.0), (0.0, 0.0, height, height))

    @classmethod
    def step_ahead(cls, x_face: float, height: float) -> Profile:
        """Ground at z=height for x < x_face and z=0 beyond: a step of ``height`` (m)
        ahead of a rover travelling toward -x."""
        return cls((x_face - 1.0, x_face, x_face, x_face + 1.0), (height, height, 0.0, 0.0))

    @classmethod
    def slope(cls, angle: float, span: float = 10.0) -> Profile:
        """Uniform slope ``z = x tan(angle)`` (rad), rising toward +x for angle > 0."""
        return cls((-span, span), (-span * math.tan(angle), span * math.tan(angle)))

    def segments(self):
        pts = list(zip(self.x, self.z))
        big = 1e3
        pts = [(pts[0][0] - big, pts[0][1]), *pts, (pts[-1][0] + big, pts[-1][1])]
        return list(zip(pts, pts[1:]))


def _wheel_on_segment(xc: float, r: float, seg):
    """Lowest centre height at abscissa ``xc`` for which the circle of radius r clears
    the segment, and the contact's tangent angle and height there (or None)."""
    (x0, z0), (x1, z1) = seg
    dx, dz = x1 - x0, z1 - z0
    length = math.hypot(dx, dz)
    if length == 0:
        return None
    ux, uz = dx / length, dz / length
    nx, nz = -uz, ux  # left normal; for dx > 0 it points up
    if dx < 0 or (dx == 0 and nz <= 0):
        nx, nz = -nx, -nz
    best = None
    # interior contact: centre = point + r*n with n pointing up/out of the ground
    if nz > 1e-12:
        t = (xc - r * nx - x0) / ux if abs(ux) > 1e-15 else None
        if t is not None and 0.0 <= t <= length:
            zc = z0 + uz * t + r * nz
            best = (zc, math.atan2(uz, ux) if ux > 0 else math.atan2(-uz, -ux), z0 + uz * t)
    # end-point (edge) contacts
    for px, pz in ((x0, z0), (x1, z1)):
        d = xc - px
        if abs(d) < r * (1.0 - 1e-9):  # tangent to a vertical face is not on its edge
            zc = pz + math.sqrt(r * r - d * d)
            ang = math.atan2(-(xc - px), (zc - pz))  # normal (centre-point) = (-sin a, cos a)
            if best is None or zc > best[0] + 1e-15:
                best = (zc, ang, pz)
    return best


def wheel_centre_height(profile: Profile, xc: float, r: float) -> tuple[float, float, float]:
    """Centre height of a wheel of radius r resting on ``profile`` at abscissa ``xc``,
    with the contact's tangent angle alpha (rad) and contact height h (m)."""
    best = None
    for seg in profile.segments():
        c = _wheel_on_segment(xc, r, seg)
        if c is not None and (best is None or c[0] > best[0]):
            best = c
    if best is None:
        raise ValueError(f"no ground under a wheel at x = {xc:.6g} m")
    return best


def _bisect(fun, a, b, tol=1e-13, it=200):
    fa, fb = fun(a), fun(b)
    if fa == 0:
        return a
    if fb == 0:
        return b
    if fa * fb > 0:
        raise ValueError("no bracketed root")
    for _ in range(it):
        m = 0.5 * (a + b)
        fm = fun(m)
        if fa * fm <= 0:
            b, fb = m, fm
        else:
            a, fa = m, fm
        if b - a < tol:
            break
    return 0.5 * (a + b)


def _place_behind(profile: Profile, r: float, centre, span: float, lo: float, hi: float):
    """Centre (x, z), tangent angle and contact height of a wheel resting on ``profile``
    at distance ``span`` behind ``centre`` (x between lo and hi).  Where the distance
    function jumps (the wheel hangs against a vertical face) the wheel touches the face
    at the height of its centre: alpha = -pi/2 for a face ahead, +pi/2 behind."""
    cx, cz = centre

    def gap(xw):
        return math.hypot(xw - cx, wheel_centre_height(profile, xw, r)[0] - cz) - span

    # the circle of radius ``span`` may meet the ground twice in [lo, hi] (on steep ground
    # falling behind, the second meeting is the link folded forward): the wheel rests
    # at the last crossing from inside to outside the circle, found on a scan
    xs = [lo + (hi - lo) * k / 64 for k in range(65)]
    gs = [gap(v) for v in xs]
    k = max((i for i in range(64) if gs[i] <= 0 <= gs[i + 1]), default=None)
    if k is None:
        raise ValueError(f"no resting place for a wheel between x = {lo:.6g} and {hi:.6g} m")
    xw = _bisect(gap, xs[k], xs[k + 1])
    zw, aw, hw = wheel_centre_height(profile, xw, r)
    if abs(gap(xw)) <= 1e-9:
        return (xw, zw), aw, hw
    z_left = wheel_centre_height(profile, xw - 1e-9, r)[0]
    z_right = wheel_centre_height(profile, xw + 1e-9, r)[0]
    dz = math.sqrt(max(span**2 - (xw - cx) ** 2, 0.0))
    zlo, zhi = sorted((z_left, z_right))
    for zw in (cz - dz, cz + dz):
        if zlo - 1e-9 <= zw <= zhi + 1e-9:
            return (xw, zw), (-math.pi / 2 if z_left > z_right else math.pi / 2), zw
    raise ValueError(f"no resting place for a wheel near x = {xw:.6g} m on this profile")


def pose_on_profile(rover: Rover, profile: Profile, x: float) -> Pose:
    """Pose of the rover standing on a ground profile with wheel A's centre at ``x`` (m).

    Each wheel circle rests tangent to the ground (on flat ground, a slope or a step
    edge; a wheel hanging against a vertical face touches it at its centre height);
    wheel B is found at the bogie span p behind A and wheel C at the rocker span behind
    E, then the contact heights and tangent angles go through :func:`solve_pose`.  The
    returned pose is placed at the true abscissa.
    """
    if not math.isfinite(x):
        raise ValueError(f"x must be finite, got {x!r}")
    r = rover.r
    zA, aA, hA = wheel_centre_height(profile, x, r)
    p = rover.bogie_span
    # B lies within p behind A: its bracket ends just past x + p, where the gap is >= 0
    # even on flat ground (there it is 0 up to rounding)
    (xB, zB), aB, hB = _place_behind(profile, r, (x, zA), p, x, x + p * (1 + 1e-9))
    # E from A and B (upper branch): rotate A->B by the bogie triangle's angle at A
    t1 = math.atan2(zB - zA, xB - x) + math.asin(rover.L2 * math.sin(rover.gamma) / p)
    E = (x + rover.L1 * math.cos(t1), zA + rover.L1 * math.sin(t1))
    q = rover.rocker_span
    # C lies behind B within q of E (on ground falling steeply behind, it can be below
    # E and ahead of it: the bracket starts at B, where the gap is L2 - q < 0)
    (xC, zC), aC, hC = _place_behind(profile, r, E, q, xB, E[0] + q * (1 + 1e-9))
    pose = solve_pose(rover, (hA, hB, hC), (aA, aB, aC))
    pose = pose.shifted(x - pose.A[0])
    # the loop closure keeps the upper branches (E above A-B, D above E-C); where the
    # wheels rest only on a lower branch the closure lands elsewhere: refuse, do not
    # return a pose whose wheels are not where the ground put them
    for w, got, want in (("B", pose.B, (xB, zB)), ("C", pose.C, (xC, zC))):
        if math.hypot(got[0] - want[0], got[1] - want[1]) > 1e-7 * (1 + rover.r):
            raise ValueError(
                f"at x = {x:.6g} m wheel {w} rests where the suspension would have to fold "
                "onto its lower branch (Eqs. 6-7's other root: the ground falls too steeply "
                "toward the rear), which rbtools does not model"
            )
    return pose

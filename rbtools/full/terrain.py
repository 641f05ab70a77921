"""The whole rover on a terrain: a height function ``z(x, y)`` or a regular grid.

The rover stands with the origin of its frame (below the midpoint of its rocker pivots)
over the world point ``(x, y)``, heading ``yaw`` (rad from the world's +x toward +y);
gravity is straight down, the rover frame's ground plane the world's horizontal plane
and its heights the world's.  Each wheel is a thin disc in its side plane (vertical, at
its half track), so it touches the terrain where the circle is tangent to the terrain's
cut along its side line: for a wheel centred at forward position ``X`` the centre height
is ``max_s z(s) + sqrt(r^2 - (s - X)^2)`` over ``|s - X| <= r``, and the contact is that
``s`` (on a smooth terrain the tangency point, on an edge the edge), with the tangent
angle ``alpha = asin((X - s) / r)`` (positive with the ground rising toward the rear, as
:func:`rbtools.solve_pose`).

The contacts depend on the pose (the wheel centres move along x as the suspension
articulates): :func:`full_pose_on_terrain` iterates, from the flat pose's wheel centres,
contacts -> :func:`rbtools.full_pose` -> wheel centres, until the centres move less than
``tol``; at that fixed point every wheel circle rests tangent to the terrain at the
contact the pose was solved for (the residual is reported).  Each maximum is found by
sampling the circle's span and refining the best sample by golden-section search.

A grid (:class:`TerrainGrid`) is interpolated bilinearly (NumPy; scipy is not a
dependency of rbtools); a wheel whose span leaves the grid raises a ``ValueError``
naming the wheel, the point and the grid's extent.

Units: SI (m, rad).
"""

from __future__ import annotations

import math
from collections.abc import Callable
from dataclasses import dataclass

import numpy as np

from rbtools.full.model import FULL_WHEELS, FullPose, FullRover, full_pose

__all__ = ["TerrainGrid", "TerrainPose", "full_pose_on_terrain"]

#: samples over a wheel's span (2 r) before the golden-section refinement
SAMPLES = 64
_GOLDEN = (math.sqrt(5.0) - 1.0) / 2.0


@dataclass(frozen=True)
class TerrainGrid:
    """A terrain given on a regular grid, interpolated bilinearly.

    Attributes
    ----------
    x, y : (nx,), (ny,) m
        Strictly increasing world coordinates of the grid lines (at least 2 each).
    z : (nx, ny) m
        Heights, ``z[i, j]`` at ``(x[i], y[j])``.
    """

    x: np.ndarray
    y: np.ndarray
    z: np.ndarray

    def __post_init__(self) -> None:
        for name in ("x", "y", "z"):
            try:
                a = np.array(getattr(self, name), dtype=float)
            except (TypeError, ValueError):
                raise ValueError(f"TerrainGrid.{name} must be numbers in m") from None
            a.setflags(write=False)
            object.__setattr__(self, name, a)
        for name in ("x", "y"):
            a = getattr(self, name)
            if a.ndim != 1 or a.size < 2:
                raise ValueError(f"TerrainGrid.{name} must be 1-D with at least 2 values")
            if not np.isfinite(a).all() or not (np.diff(a) > 0).all():
                raise ValueError(f"TerrainGrid.{name} must be finite and strictly increasing")
        if self.z.shape != (self.x.size, self.y.size):
            raise ValueError(
                f"TerrainGrid.z must have shape (len(x), len(y)) = ({self.x.size}, "
                f"{self.y.size}), got {self.z.shape}"
            )
        if not np.isfinite(self.z).all():
            raise ValueError("TerrainGrid.z must be finite")

    def contains(self, px, py) -> np.ndarray:
        """Whether the points lie on the grid (bounds included)."""
        px, py = np.asarray(px, dtype=float), np.asarray(py, dtype=float)
        return (px >= self.x[0]) & (px <= self.x[-1]) & (py >= self.y[0]) & (py <= self.y[-1])

    def __call__(self, px, py) -> np.ndarray:
        """Bilinear heights at world points (m); ``ValueError`` outside the grid."""
        px, py = np.asarray(px, dtype=float), np.asarray(py, dtype=float)
        if not self.contains(px, py).all():
            bad = ~self.contains(px, py)
            k = np.flatnonzero(np.broadcast_to(bad, np.broadcast(px, py).shape).ravel())[0]
            qx = float(np.broadcast_to(px, bad.shape).ravel()[k])
            qy = float(np.broadcast_to(py, bad.shape).ravel()[k])
            raise ValueError(f"point ({qx:.6g}, {qy:.6g}) m is outside {self.extent()}")
        i = np.clip(np.searchsorted(self.x, px, side="right") - 1, 0, self.x.size - 2)
        j = np.clip(np.searchsorted(self.y, py, side="right") - 1, 0, self.y.size - 2)
        tx = (px - self.x[i]) / (self.x[i + 1] - self.x[i])
        ty = (py - self.y[j]) / (self.y[j + 1] - self.y[j])
        z = self.z
        return (
            (1 - tx) * (1 - ty) * z[i, j]
            + tx * (1 - ty) * z[i + 1, j]
            + (1 - tx) * ty * z[i, j + 1]
            + tx * ty * z[i + 1, j + 1]
        )

    def extent(self) -> str:
        """The grid's extent in words (m), for error messages."""
        return (
            f"the grid x in [{self.x[0]:.6g}, {self.x[-1]:.6g}] m, y in "
            f"[{self.y[0]:.6g}, {self.y[-1]:.6g}] m"
        )


@dataclass(frozen=True)
class TerrainPose:
    """:func:`full_pose_on_terrain`'s answer.

    Attributes
    ----------
    pose : FullPose
        The pose in the rover frame (origin below the pivot midpoint at the world's
        height 0, x along ``yaw``); ``pose.h``, ``pose.alpha`` the contacts found.
    contacts_world : (6, 3) m
        The contact points in world coordinates.
    iterations : int
        Fixed-point iterations used.
    residual : float
        The largest distance (m) between a wheel centre of the pose and the centre that
        rests tangent to the terrain at that forward position (0 at the exact fixed
        point).
    x, y, yaw : float
        Where the rover stands (m, m, rad).
    """

    pose: FullPose
    contacts_world: np.ndarray
    iterations: int
    residual: float
    x: float
    y: float
    yaw: float


def _terrain_function(terrain) -> tuple[Callable, TerrainGrid | None]:
    if isinstance(terrain, TerrainGrid):
        return terrain, terrain
    if isinstance(terrain, tuple) and len(terrain) == 3:
        g = TerrainGrid(*terrain)
        return g, g
    if callable(terrain):
        return terrain, None
    raise ValueError(
        "terrain must be a callable z(x, y) (m), a TerrainGrid or a tuple (x, y, z) of a "
        f"regular grid, got {type(terrain).__name__}"
    )


def _heights(f, grid, wx, wy, wheel: str) -> np.ndarray:
    if grid is not None:
        ok = grid.contains(wx, wy)
        if not ok.all():
            k = int(np.flatnonzero(~ok)[0])
            raise ValueError(
                f"wheel {wheel} reaches ({float(wx[k]):.6g}, {float(wy[k]):.6g}) m, outside "
                f"{grid.extent()}"
            )
    try:
        z = np.asarray(f(wx, wy), dtype=float)
    except (TypeError, ValueError) as exc:
        raise ValueError(f"terrain at wheel {wheel}: {exc}") from None
    z = np.broadcast_to(z, np.shape(wx)) if z.ndim == 0 else z
    if z.shape != np.shape(wx) or not np.isfinite(z).all():
        raise ValueError(
            f"terrain must return a finite height (m) for each point, got {z!r} at wheel {wheel}"
        )
    return z


def _rest(f, grid, X: float, yi: float, r: float, origin, c, s, wheel: str):
    """(centre height, contact s, contact z) of a wheel centred at forward ``X`` on its
    side line ``yi``: the highest circle touching the terrain's cut."""

    def world(sv):
        sv = np.asarray(sv, dtype=float)
        return origin[0] + c * sv - s * yi, origin[1] + s * sv + c * yi

    def g(sv):
        wx, wy = world(sv)
        z = _heights(f, grid, wx, wy, wheel)
        return z + np.sqrt(np.maximum(r * r - (sv - X) ** 2, 0.0)), z

    S = X + r * np.linspace(-1.0, 1.0, SAMPLES + 1)
    G, _ = g(S)
    k = int(np.argmax(G))
    lo, hi = S[max(k - 1, 0)], S[min(k + 1, SAMPLES)]
    a, b = hi - _GOLDEN * (hi - lo), lo + _GOLDEN * (hi - lo)
    ga, gb = g(a)[0], g(b)[0]
    while hi - lo > 1e-13 * (1.0 + abs(X) + r):
        if ga >= gb:
            hi, b, gb = b, a, ga
            a = hi - _GOLDEN * (hi - lo)
            ga = g(a)[0]
        else:
            lo, a, ga = a, b, gb
            b = lo + _GOLDEN * (hi - lo)
            gb = g(b)[0]
    best = [(float(G[k]), float(S[k]))]
    m = 0.5 * (lo + hi)
    best.append((float(g(m)[0]), m))
    Zc, sc = max(best)
    zc = float(g(sc)[1])
    return Zc, sc, zc


def full_pose_on_terrain(
    rover: FullRover,
    terrain,
    x: float,
    y: float,
    yaw: float = 0.0,
    tol: float = 1e-12,
    max_iter: int = 200,
) -> TerrainPose:
    """The whole rover standing on a terrain with its origin over ``(x, y)`` (m),
    heading ``yaw`` (rad from the world's +x toward +y).

    Parameters
    ----------
    rover : FullRover
    terrain : callable, TerrainGrid or (x, y, z)
        Heights (m): a function ``z(x, y)`` of world coordinates (NumPy arrays in,
        an array of the same shape out), or a regular grid (interpolated bilinearly).
    x, y, yaw : float
    tol : float
        Convergence of the wheel centres' forward positions (m).
    max_iter : int
        Most fixed-point iterations.

    Returns
    -------
    TerrainPose

    Raises
    ------
    ValueError
        for bad input, a wheel whose span leaves the grid (naming it and the grid's
        extent), a pose a side cannot reach, or no convergence within ``max_iter``.
    """
    for name, v in (("x", x), ("y", y), ("yaw", yaw), ("tol", tol)):
        if isinstance(v, bool) or not isinstance(v, (int, float)) or not math.isfinite(v):
            raise ValueError(f"{name} must be a finite number, got {v!r}")
    if not tol > 0:
        raise ValueError(f"tol must be > 0 m, got {tol!r}")
    if isinstance(max_iter, bool) or not isinstance(max_iter, int) or max_iter < 1:
        raise ValueError(f"max_iter must be a whole number >= 1, got {max_iter!r}")
    f, grid = _terrain_function(terrain)
    r = rover.side.r
    ht = rover.half_tracks
    ys = np.array([ht[0], ht[1], ht[2], -ht[0], -ht[1], -ht[2]])
    c, s = math.cos(yaw), math.sin(yaw)
    origin = (float(x), float(y))
    X = full_pose(rover, np.zeros(6)).centres[:, 0]
    h, alpha = np.zeros(6), np.zeros(6)
    iterations = 0
    while iterations < max_iter:
        iterations += 1
        for i, w in enumerate(FULL_WHEELS):
            _, sc, h[i] = _rest(f, grid, float(X[i]), float(ys[i]), r, origin, c, s, w)
            alpha[i] = math.asin(max(-1.0, min(1.0, (X[i] - sc) / r)))
        pose = full_pose(rover, h, alpha)
        Xn = pose.centres[:, 0]
        step = float(np.max(np.abs(Xn - X)))
        X = Xn
        if step <= tol:
            break
    if step > tol:
        raise ValueError(
            f"the wheel contacts did not settle within {max_iter} iterations (last step "
            f"{step:.3g} m): the terrain may hold the wheels where the suspension cannot"
        )
    # residual: the pose's centres against the circles resting at their forward positions
    res = 0.0
    for i, w in enumerate(FULL_WHEELS):
        Zi, _, _ = _rest(f, grid, float(X[i]), float(ys[i]), r, origin, c, s, w)
        res = max(res, abs(Zi - float(pose.centres[i, 2])))
    P = pose.contacts
    world = np.column_stack(
        [origin[0] + c * P[:, 0] - s * P[:, 1], origin[1] + s * P[:, 0] + c * P[:, 1], P[:, 2]]
    )
    return TerrainPose(pose, world, iterations, max(res, step), float(x), float(y), float(yaw))

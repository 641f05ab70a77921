"""The limits of a climbing pose: the bogie's stops about hinge E, and the links clear
of the step.

A :class:`rbtools.Rover` may carry ``bogie_range = (low, high)`` (rad): the range of
the bogie's turn relative to the rocker from the flat pose, ``psi - psi0`` (``psi`` of
the pose and ``psi0`` of the flat pose both come out of the generated functions: the
``step_phase_*`` kernels and ``pose``; nothing here restates the pose law).  A climbing
pose whose turn lies outside the range cannot be reached, so its phase cannot start:
its answers say ``"<W> pressed (joint limit: bogie)"``.  ``None`` is no stop.

A pose with a link (a straight segment between its joints and axles: A-E, E-B, E-D, D-C,
as the MuJoCo model draws them) reaching into the step's solid (beyond the face and below
its top) cannot be reached either: "<W> pressed (interference: link D-C inside the
step)".  The wheels need no check: the pressed wheel touches the face, the wheels on
top rest on it (their lowest point is on top, past the edge), the others stand behind.

The half rover's body turns with its rocker (the two sides climb alike), so the
rocker's stops (``rocker_range``) never bind in the half rover's statics; they do in the
whole rover's one-sided steps (:mod:`rbtools.full.step`: the differential turns the body
by the mean of the rockers, the left rocker by half their difference relative to it) and
in its MuJoCo model (:mod:`rbtools.dynamics.mjcf`).

Units: rad, m.
"""

from __future__ import annotations

import math

import numpy as np

#: the words of a phase stopped by the bogie's stops, in every ``limited_by``
BOGIE_LIMIT = "joint limit: bogie"
#: the words of a whole rover's phase stopped by the rockers' stops (rbtools.full.step)
ROCKER_LIMIT = "joint limit: rocker"
#: the words of a phase with a link inside the step (the batch forms: any link)
INTERFERENCE = "interference: a link inside the step"
#: the links as pairs of the step kernels' points (A, B, C, D, E = 0 .. 4)
LINKS = {"A-E": (0, 4), "E-B": (4, 1), "E-D": (4, 3), "D-C": (3, 2)}
#: a link counts as inside the step when it reaches deeper than this times r
DEPTH_TOL = 1e-9

__all__ = [
    "BOGIE_LIMIT",
    "DEPTH_TOL",
    "INTERFERENCE",
    "LINKS",
    "ROCKER_LIMIT",
    "bogie_bounds",
    "clear_of_step",
    "interference_text",
    "limit_margin",
    "link_depths",
    "turn",
    "within",
]


def turn(psi, psi0):
    """The bogie's turn from the flat pose, ``psi - psi0`` (rad), wrapped into
    ``[-pi, pi)`` (``psi`` is an angle difference, defined up to whole turns)."""
    d = np.asarray(psi, dtype=float) - np.asarray(psi0, dtype=float)
    return (d + math.pi) % (2 * math.pi) - math.pi


def bogie_bounds(bogie_range) -> tuple[float, float]:
    """``(low, high)`` (rad) of a rover's ``bogie_range``; ``(-inf, inf)`` for None."""
    return (-math.inf, math.inf) if bogie_range is None else tuple(bogie_range)


def limit_margin(t, low, high):
    """How far a turn ``t`` (rad) lies inside ``[low, high]``: ``min(t - low, high - t)``,
    >= 0 inside (``inf`` without stops), < 0 outside; NaN where ``t`` is NaN."""
    t = np.asarray(t, dtype=float)
    with np.errstate(invalid="ignore"):
        return np.minimum(t - np.asarray(low, float), np.asarray(high, float) - t)


def within(t, low, high):
    """Where a turn ``t`` (rad) lies in ``[low, high]`` (bounds included; False for a
    NaN turn)."""
    m = limit_margin(t, low, high)
    with np.errstate(invalid="ignore"):
        return m >= 0


def link_depths(points, j: int, face_angle, H, r, sign: float) -> np.ndarray:
    """(n, 4) how deep each link of :data:`LINKS` reaches into the step's solid (m; > 0
    inside, <= 0 clear): the largest over the segment of the smaller of its depth
    beyond the face and below the top.

    ``points`` (n, 10) the pose's A, B, C, D, E as (x, z) (the step kernels' frame, the
    lower level at z = 0), ``j`` the pressed wheel (0 A, 1 B, 2 C), ``face_angle`` (n,)
    its contact's tangent angle (rad: the contact is the centre less ``r`` times the
    normal ``(-sin a, cos a)``, on the face or on the edge), ``H`` the step height and
    ``r`` the wheel radius (m, one value or n), ``sign`` the travel direction's
    (:attr:`rbtools.step.phase.Direction.sign`: 1 with the step toward -x)."""
    P = np.asarray(points, dtype=float)
    a = np.asarray(face_angle, dtype=float).reshape(-1)
    x_face = P[:, 2 * j] + np.asarray(r, float) * np.sin(a)  # the contact's x
    H = np.asarray(H, dtype=float)
    out = np.empty((P.shape[0], len(LINKS)))
    for k, (p, q) in enumerate(LINKS.values()):
        u0, u1 = sign * (x_face - P[:, 2 * p]), sign * (x_face - P[:, 2 * q])
        w0, w1 = H - P[:, 2 * p + 1], H - P[:, 2 * q + 1]
        best = np.maximum(np.minimum(u0, w0), np.minimum(u1, w1))
        den = (u1 - u0) - (w1 - w0)
        with np.errstate(divide="ignore", invalid="ignore"):
            t = np.where(den != 0, (w0 - u0) / den, -1.0)
        mid = (t > 0) & (t < 1)
        at = np.minimum(u0 + t * (u1 - u0), w0 + t * (w1 - w0))
        out[:, k] = np.where(mid, np.maximum(best, at), best)
    return out


def clear_of_step(depths, r) -> np.ndarray:
    """(n,) no link reaches into the step deeper than :data:`DEPTH_TOL` r (False where
    a depth is NaN: an invalid pose)."""
    d = np.asarray(depths, dtype=float)
    with np.errstate(invalid="ignore"):
        return (d <= DEPTH_TOL * np.asarray(r, float).reshape(-1, 1)).all(axis=1)


def interference_text(depths_row) -> str:
    """The words of one pose's interference, naming the deepest link
    (``"interference: link D-C inside the step"``), or "" for a clear pose."""
    d = np.asarray(depths_row, dtype=float)
    k = int(np.argmax(d))
    return f"interference: link {list(LINKS)[k]} inside the step" if d[k] > 0 else ""

"""The joint limits of a climbing pose: the bogie's stops about hinge E.

A :class:`rbtools.Rover` may carry ``bogie_range = (low, high)`` (rad): the range of
the bogie's turn relative to the rocker from the flat pose, ``psi - psi0`` (``psi`` of
the pose and ``psi0`` of the flat pose both come out of the generated functions: the
``step_phase_*`` kernels and ``pose``; nothing here restates the pose law).  A climbing
pose whose turn lies outside the range cannot be reached, so its phase cannot start:
its answers say ``"<W> pressed (joint limit: bogie)"``.  ``None`` is no stop.

The half rover's body turns with its rocker (the two sides climb alike), so the
rocker's stops (``rocker_range``) never bind in the half rover's statics; the whole
rover's MuJoCo model reads them (:mod:`rbtools.dynamics.mjcf`).

Units: rad.
"""

from __future__ import annotations

import math

import numpy as np

#: the words of a phase stopped by the bogie's stops, in every ``limited_by``
BOGIE_LIMIT = "joint limit: bogie"

__all__ = ["BOGIE_LIMIT", "bogie_bounds", "limit_margin", "turn", "within"]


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

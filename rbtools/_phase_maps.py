"""Affine maps of a step phase: the pressed-wheel solution as a linear function of the
spring moment and the drives, for a fixed pose (cached per rover geometry and loads).

For a fixed pose the generated ``pressed_A|B|C`` solution is affine in the spring moment
``M_k`` and the driving forces: ``q = c + J (M_k, F_A, F_B, F_C)`` with
``q = (N_A, N_B, N_C, t)``: the three contact normal forces (the pressed wheel's entry is
the face push) and the tangential force the face must give the pressed wheel (positive
lifting it).  Drives are in the travel frame (positive propelling toward the step), so
both directions of travel share one convention.  The maps are exact (CasADi Jacobians of
the generated functions, evaluated once), so the design problems of
:mod:`rbtools.optimise` and :mod:`rbtools.design` are solved by linear algebra.
"""

from __future__ import annotations

import functools
import math
from dataclasses import dataclass

import casadi as ca
import numpy as np

from rbtools._generated import function
from rbtools.climbing import face_angle, step_pose
from rbtools.geometry import Rover
from rbtools.pose import WHEELS, Pose, flat_pose

#: pressed wheels in the order they meet the step
ORDER = {"bogie_forward": ("A", "B", "C"), "rocker_forward": ("C", "B", "A")}


@dataclass(frozen=True)
class PhaseMap:
    """``q = c + J z`` with ``q = (N_A, N_B, N_C, t)`` in N and
    ``z = (M_k [N*m], F_A, F_B, F_C [N])``; the pressed wheel's drive column is zero."""

    wheel: str
    direction: str
    step_height: float
    c: np.ndarray
    J: np.ndarray
    psi: float
    face_angle: float
    pose: Pose

    @property
    def drivers(self) -> tuple[int, int]:
        """Indices (0=A, 1=B, 2=C) of the two wheels on the ground."""
        j = WHEELS.index(self.wheel)
        return tuple(i for i in range(3) if i != j)


def _rover_from(geometry: tuple[float, ...]) -> Rover:
    L1, L2, L3, L4, r, gamma, beta = geometry
    return Rover(L1=L1, L2=L2, L3=L3, L4=L4, r=r, gamma=gamma, beta=beta)


def scaled_loads(
    loads: tuple[float, float, float], weight: float | None
) -> tuple[float, float, float]:
    """``(W_b, W_w, e)`` scaled so that ``W_b + 3 W_w == weight`` (N), the mass
    distribution kept; ``weight=None`` returns ``loads`` unchanged."""
    if weight is None:
        return loads
    if isinstance(weight, bool) or not isinstance(weight, (int, float)):
        raise ValueError(f"weight must be a number in N, got {weight!r}")
    if not math.isfinite(weight) or weight <= 0:
        raise ValueError(f"weight must be a finite positive force in N, got {weight!r}")
    Wb, Ww, e = loads
    s = weight / (Wb + 3 * Ww)
    return (Wb * s, Ww * s, e)


@functools.lru_cache(maxsize=1024)
def phase_map(
    geometry: tuple[float, ...],
    loads: tuple[float, float, float],
    wheel: str,
    step_height: float,
    direction: str,
) -> PhaseMap:
    """The affine map of the phase with ``wheel`` pressed against a step of
    ``step_height`` (m), travelling ``direction``.  Raises ``ValueError`` (from
    :func:`rbtools.climbing.step_pose`) where the pose does not exist."""
    rover = _rover_from(geometry)
    pose = step_pose(rover, wheel, step_height, direction)
    j = WHEELS.index(wheel)
    a = face_angle(rover, step_height, direction)
    angles = [0.0, 0.0, 0.0]
    angles[j] = a
    sign = 1.0 if direction == "bogie_forward" else -1.0
    z = ca.SX.sym("z", 4)
    T = ca.vertcat(*(sign * z[1 + i] if i != j else 0 for i in range(3)))
    N, Tp = function(f"pressed_{wheel}")(
        geometry, (pose.theta1, pose.theta4), angles, loads, z[0], T
    )
    q = ca.vertcat(N, sign * Tp)
    fq = ca.Function("q", [z], [q, ca.jacobian(q, z)])
    c, J = fq(np.zeros(4))
    c = np.asarray(c, dtype=float).ravel()
    J = np.asarray(J, dtype=float)
    if not (np.all(np.isfinite(c)) and np.all(np.isfinite(J))):
        raise ValueError(
            f"wheel {wheel} against a step of {step_height:.6g} m: the equilibrium is singular "
            "in this pose (no unique contact forces)"
        )
    c.setflags(write=False)
    J.setflags(write=False)
    return PhaseMap(wheel, direction, float(step_height), c, J, pose.psi, a, pose)


@dataclass(frozen=True)
class FlatMap:
    """Vertical reactions on flat ground ``R = c + s M_k0`` (N, N per N*m), the psi0."""

    c: np.ndarray
    s: np.ndarray
    psi0: float


@functools.lru_cache(maxsize=256)
def flat_map(geometry: tuple[float, ...], loads: tuple[float, float, float]) -> FlatMap:
    """Flat-ground vertical reactions as an affine function of the preload (on flat ground
    ``psi = psi0`` and the spring moment is the preload)."""
    pose = flat_pose(_rover_from(geometry))
    f = function("vertical")
    args = (geometry, (pose.theta1, pose.theta4), (0.0, 0.0, 0.0), 1.0, loads)
    c = np.asarray(f(*args, 0.0), dtype=float).ravel()
    s = np.asarray(f(*args, 1.0), dtype=float).ravel() - c
    c.setflags(write=False)
    s.setflags(write=False)
    return FlatMap(c, s, pose.psi)

"""The torsion spring in the rocker-bogie hinge E (paper Eq. 14)."""

from __future__ import annotations

from rbtools.geometry import Rover
from rbtools.pose import Pose, flat_pose


def psi0(rover: Rover) -> float:
    """Rocker-bogie angle on flat horizontal ground (rad), the spring's reference."""
    return flat_pose(rover).psi


def spring_moment(rover: Rover, psi: float) -> float:
    """Spring moment ``M_k = M_k0 + k (psi - psi0)`` in N*m (Eq. 14).

    Positive turns the bogie clockwise (unloads A, loads B) and the rocker
    counter-clockwise (unloads C).  With ``rover.spring_one_sided`` the spring only
    pushes and the moment never falls below zero.
    """
    m = rover.spring_preload + rover.spring_k * (psi - psi0(rover))
    if rover.spring_one_sided:
        m = max(m, 0.0)
    return m


def spring_moment_at(rover: Rover, pose: Pose) -> float:
    """:func:`spring_moment` at ``pose.psi`` (N*m)."""
    return spring_moment(rover, pose.psi)

"""The torsion spring in the rocker-bogie hinge E (paper Eq. 14), evaluated through the
generated ``spring_moment`` (``derive/spring.py``, the only place the law is written)."""

from __future__ import annotations

from rbtools.kernels.runtime import scalar
from rbtools.pose import flat_pose
from rbtools.rover import Rover


def psi0(rover: Rover) -> float:
    """Rocker-bogie angle on flat horizontal ground (rad), the spring's reference."""
    return flat_pose(rover).psi


def spring_law(rover: Rover, dpsi: float) -> float:
    """Spring moment (N*m) at a rotation ``dpsi = psi - psi0`` (rad) from the flat pose:
    ``M_k0 + k dpsi`` (Eq. 14), never below zero for a one-sided spring."""
    spring = (rover.spring_preload, rover.spring_k, 1.0 if rover.spring_one_sided else 0.0)
    return scalar("spring_moment").call(spring=spring, dpsi=dpsi)[0]


def spring_moment(rover: Rover, psi: float) -> float:
    """Spring moment ``M_k = M_k0 + k (psi - psi0)`` in N*m (Eq. 14).

    Positive turns the bogie clockwise (unloads A, loads B) and the rocker
    counter-clockwise (unloads C).  With ``rover.spring_one_sided`` the spring only
    pushes and the moment never falls below zero.  With ``k = 0`` the reference angle is
    not needed (a rover whose flat pose does not exist can still stand elsewhere).

    Raises
    ------
    ValueError
        if ``k != 0`` and the flat pose, which defines ``psi0``, does not exist.
    """
    if rover.spring_k == 0:
        return spring_law(rover, 0.0)
    try:
        ref = psi0(rover)
    except ValueError as exc:
        raise ValueError(
            f"the spring (k = {rover.spring_k:g} N*m/rad) needs its reference angle psi0 "
            f"from the flat pose, which does not exist: {exc}"
        ) from None
    return spring_law(rover, psi - ref)

"""The torsion spring in the rocker-bogie hinge E (paper Eq. 14).

``M_k = M_k0 + k (psi - psi0)``: the preload ``M_k0`` at the flat-ground angle ``psi0``
plus the stiffness ``k`` times the rotation from it.  Positive turns the bogie clockwise
(unloads A, loads B) and the rocker counter-clockwise (unloads C).  A one-sided spring
(``one_sided > 0``) only pushes: its moment never falls below zero.

This is the only place the law is written: the statics kernels, the runtime's
``rbtools.spring`` and the MuJoCo model all evaluate the generated ``spring_moment``.
"""

from __future__ import annotations

import sympy as sp

M_k0, k, one_sided = sp.symbols("M_k0 k one_sided", real=True)
dpsi = sp.Symbol("dpsi", real=True)  # psi - psi0

SPRING = (M_k0, k, one_sided)


def moment(M0, stiffness, rotation, one_sided_flag):
    """Eq. 14, clipped at zero for a one-sided spring."""
    m = M0 + stiffness * rotation  # Eq. 14
    return sp.Piecewise((sp.Max(m, 0), one_sided_flag > 0), (m, True))


M_k = moment(M_k0, k, dpsi, one_sided)

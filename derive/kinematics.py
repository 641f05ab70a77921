"""Loop closure of the planar rocker-bogie (paper Section 2.1, Eqs. 2-7).

Frame: x to the right, z up; the rover travels toward -x with the bogie forward, so
wheel A (front, bogie) is the leftmost wheel, B the middle (bogie) and C the rear
(rocker).  Angles are measured counter-clockwise from +x, as in the paper's Fig. 6:

* ``theta1``: direction of A->E (bogie link L1);
* ``theta2 = theta1 + gamma``: direction of B->E (bogie link L2)            (Eq. 2)
* ``theta4``: direction of E->D (rocker link L4);
* ``theta3 = theta4 + beta``: direction of C->D (rocker link L3)            (Eq. 2)
* ``psi = theta1 - theta4``: rocker-bogie angle                            (Eq. 2)

A wheel touches the ground at height ``h_i`` where the common tangent makes the angle
``alpha_i`` with x, so its centre is at ``z_i = h_i + r cos(alpha_i)``      (Eq. 3).
The outward ground normal at that contact is ``n = (-sin alpha, cos alpha)``, the
contact point is ``centre - r n`` and ``alpha = -pi/2`` is a vertical face ahead of the
wheel (contact at the height of the wheel centre).
"""

from __future__ import annotations

import sympy as sp

# --- symbols ------------------------------------------------------------------------
L1, L2, L3, L4, r = sp.symbols("L1 L2 L3 L4 r", positive=True)
gamma, beta = sp.symbols("gamma beta", positive=True)
h1, h2, h3 = sp.symbols("h1 h2 h3", real=True)
alpha1, alpha2, alpha3 = sp.symbols("alpha1 alpha2 alpha3", real=True)
theta1, theta4 = sp.symbols("theta1 theta4", real=True)

GEOMETRY = (L1, L2, L3, L4, r, gamma, beta)
HEIGHTS = (h1, h2, h3)
ALPHAS = (alpha1, alpha2, alpha3)

theta2 = theta1 + gamma  # Eq. 2
theta3 = theta4 + beta  # Eq. 2
psi = theta1 - theta4  # Eq. 2

# wheel-centre heights, Eq. 3
z_A = h1 + r * sp.cos(alpha1)
z_B = h2 + r * sp.cos(alpha2)
z_C = h3 + r * sp.cos(alpha3)


def harmonic_solutions(A, B, C):
    """Both roots of ``A sin(t) + B cos(t) + C = 0``.

    With ``R = sqrt(A^2 + B^2)`` and ``phi = atan2(B, A)`` the equation reads
    ``R sin(t + phi) = -C``; the roots are ``asin(s) - phi`` and ``pi - asin(s) - phi``
    with ``s = -C/R``, real only for ``|s| <= 1`` (the reachability condition).

    Returns
    -------
    (s, root_minus, root_plus) : the ratio ``s`` and the two roots; ``root_plus`` has the
    larger ``sin(t)`` exactly when ``B > 0`` (``sin(t) = s cos(phi) -/+ sqrt(1-s^2) sin(phi)``).
    """
    R = sp.sqrt(A**2 + B**2)
    phi = sp.atan2(B, A)
    s = -C / R
    return s, sp.asin(s) - phi, sp.pi - sp.asin(s) - phi


# --- Eq. 4: vertical closure of polygon O-A-E-B-N --------------------------------------
loop_eq4 = (z_A + L1 * sp.sin(theta1)) - (z_B + L2 * sp.sin(theta2))
# Written as A sin(theta1) + B cos(theta1) + C = 0 (the printed Eq. 6 coefficients,
# which belong to theta1 although the paper labels them theta_i = theta_2):
eq6_A = L1 - L2 * sp.cos(gamma)
eq6_B = -L2 * sp.sin(gamma)
eq6_C = (h1 - h2) + r * (sp.cos(alpha1) - sp.cos(alpha2))

# --- Eq. 5: vertical closure of polygon N-B-E-D-C-P -------------------------------------
loop_eq5 = (z_B + L2 * sp.sin(theta2) + L4 * sp.sin(theta4)) - (z_C + L3 * sp.sin(theta3))
# As A sin(theta3) + B cos(theta3) + C = 0, the printed Eq. 7 (theta2 known from Eq. 4):
_theta2_sym = sp.Symbol("theta2", real=True)
eq7_A = L3 - L4 * sp.cos(beta)
eq7_B = L4 * sp.sin(beta)
eq7_C = (h3 - h2) + r * (sp.cos(alpha3) - sp.cos(alpha2)) - L2 * sp.sin(_theta2_sym)

# --- solutions ------------------------------------------------------------------------
# Eq. 4 for theta1: B = -L2 sin(gamma) < 0 for 0 < gamma < pi, so the upper branch
# (E above segment A-B, the one the paper keeps) is root_minus.
s4, theta1_upper, theta1_lower = harmonic_solutions(eq6_A, eq6_B, eq6_C)
# Eq. 5 for theta3: B = L4 sin(beta) > 0 for 0 < beta < pi, so the upper branch
# (D above segment E-C) is root_plus.
s5_of_theta2, _t3_minus, _t3_plus = harmonic_solutions(eq7_A, eq7_B, eq7_C)
theta3_upper = _t3_plus.subs(_theta2_sym, theta1_upper + gamma)
theta3_lower = _t3_minus.subs(_theta2_sym, theta1_upper + gamma)
s5 = s5_of_theta2.subs(_theta2_sym, theta1_upper + gamma)
theta4_upper = theta3_upper - beta
theta4_lower = theta3_lower - beta


def points(t1, t4):
    """Coordinates of A, B, C, D, E for link angles ``t1``, ``t4``, with wheel A's centre
    at ``x = 0`` and at height ``z_A`` (Eq. 3)."""
    A = sp.Matrix([0, z_A])
    E = A + L1 * sp.Matrix([sp.cos(t1), sp.sin(t1)])
    B = E - L2 * sp.Matrix([sp.cos(t1 + gamma), sp.sin(t1 + gamma)])
    D = E + L4 * sp.Matrix([sp.cos(t4), sp.sin(t4)])
    C = D - L3 * sp.Matrix([sp.cos(t4 + beta), sp.sin(t4 + beta)])
    return A, B, C, D, E

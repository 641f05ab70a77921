"""A wheel pressed against a step (paper Sections 4-5, Figs. 12, 20, 24).

Phases of a climb with the bogie forward (travel toward -x): wheel A against the face
with every wheel on the lower level; A on top and B against the face; A and B on top and
C against the face.  With the rocker forward the order is C, B, A and the face is behind
(toward +x).  ``sign`` is +1 with the bogie forward, -1 with the rocker forward: drives
in the travel frame are ``sign`` times the tangential forces of ``derive/statics.py``.

The contact with the face, the pose and the equilibrium are the general model's
(``derive/kinematics.py``, ``derive/statics.py``); this module adds only the geometry of
the step: which wheels stand on top, the angle of the face contact, and the check that a
wheel said to be on top stands past the edge.
"""

from __future__ import annotations

import sympy as sp

from derive.kinematics import L1, L2, gamma, r

H = sp.Symbol("H", positive=True)  # step height
sign = sp.Symbol("sign", real=True)  # +1 bogie forward, -1 rocker forward

DIRECTIONS = {"bogie_forward": 1, "rocker_forward": -1}

#: pressed wheels in the order they meet the step
ORDER = {"bogie_forward": ("A", "B", "C"), "rocker_forward": ("C", "B", "A")}

#: wheels on top of the step while the given wheel is pressed against it
ON_TOP = {
    "bogie_forward": {"A": (), "B": ("A",), "C": ("A", "B")},
    "rocker_forward": {"C": (), "B": ("C",), "A": ("C", "B")},
}


def face_angle(height, direction_sign):
    """Contact normal angle of the pressed wheel: a face at least ``r`` tall is touched
    at the height of the wheel centre (``-pi/2``, face ahead); a lower step on its edge,
    the normal from the edge to the centre at ``-acos((r - H)/r)``; mirrored with the
    rocker forward."""
    a = sp.Piecewise((-sp.pi / 2, height >= r), (-sp.acos((r - height) / r), True))
    return direction_sign * a


def past_edge(x_pressed, x_top, a_face, direction_sign):
    """>= 0 when a wheel on top (centre at ``x_top``) stands past the edge of the face
    touched by the pressed wheel (centre at ``x_pressed``, ``r |sin a|`` from the face):
    its contact point is on the upper level (Eq. 20's limit when it is not)."""
    x_face = x_pressed - direction_sign * r * sp.Abs(sp.sin(a_face))
    return direction_sign * (x_face - x_top)


def h_max():
    """The geometric limit of the step height (Eq. 20): wheel A on top while B touches
    the face, the bogie span ``p`` its hypotenuse, ``sqrt(p^2 - r^2)``."""
    p2 = L1**2 + L2**2 - 2 * L1 * L2 * sp.cos(gamma)  # bogie span squared
    return sp.sqrt(p2 - r**2)  # Eq. 20: p cos(asin(r/p))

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


def face_cos_sin(height, direction_sign):
    """``cos`` and ``sin`` of :func:`face_angle` by identity, without the inverse cosine:
    ``(0, -sign)`` on a face at least ``r`` tall, else ``c = (r - H)/r`` and
    ``-sign sqrt(1 - c^2)``."""
    c = (r - height) / r
    return (
        sp.Piecewise((0, height >= r), (c, True)),
        -direction_sign * sp.Piecewise((1, height >= r), (sp.sqrt(1 - c**2), True)),
    )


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


def face_force(n_pressed, t_pressed, cos_face, sin_face, direction_sign):
    """The face's push (horizontal, travel frame, >= 0 when pressed) and vertical force on
    the pressed wheel, from its normal force ``n_pressed`` and tangential force
    ``t_pressed`` (travel frame) at the contact normal angle whose cosine and sine are
    ``cos_face``, ``sin_face``."""
    t = direction_sign * t_pressed
    fx = -n_pressed * sin_face - t * cos_face
    fz = n_pressed * cos_face - t * sin_face
    return direction_sign * fx, fz


def grip_rows(N, T, j, friction, face_friction, cohesion):
    """The grip conditions with wheel ``j`` pressed against the face, as rows ``>= 0``
    linear in the normal and tangential forces ``N``, ``T`` (Eqs. 9-11, 17, 21): for each
    wheel ``limit - T``, ``limit + T`` (the two sides of ``|T| <= limit``; the limit
    ``cohesion + friction N`` on the ground, Eq. 9, ``face_friction N`` on the face,
    Eq. 10) and ``N`` (a unilateral contact)."""
    rows = []
    for i in range(3):
        limit = face_friction * N[i] if i == j else cohesion + friction * N[i]
        rows += [limit - T[i], limit + T[i], N[i]]
    return rows


def grip_limits(N, j, friction, face_friction, cohesion):
    """The traction limits of :func:`grip_rows` at given forces: a ground contact that is
    not pressed (``N <= 0``) carries nothing (Eq. 9); NaN stays NaN."""
    return [
        face_friction * N[i]
        if i == j
        else sp.Piecewise((0, N[i] <= 0), (cohesion + friction * N[i], True))
        for i in range(3)
    ]


def grip_margins(N, T, j, friction, face_friction, cohesion):
    """The margins (N, ``>= 0`` where the condition holds) of :func:`grip_rows` at given
    forces, in the order ``A grip, A loaded, B grip, ...``: ``limit - |T|`` with the
    limits of :func:`grip_limits`, and ``N``."""
    limits = grip_limits(N, j, friction, face_friction, cohesion)
    out = []
    for i in range(3):
        out += [limits[i] - sp.Abs(T[i]), N[i]]
    return out

"""MJCF (MuJoCo XML) of the rover, generated from :class:`rbtools.Rover`.

One source of truth: every length, mass and spring value comes from the ``Rover`` the
statics use; what only dynamics needs comes from :class:`DynamicsParams`.

Frame (the statics' frame, docs/model.md): x to the right, z up, y = z cross x... i.e.
y points to the rover's right when it travels toward -x with the bogie forward; the
**left** side is ``y < 0``.  All hinge axes are ``(0, -1, 0)`` so that a positive joint
angle is counter-clockwise in the paper's drawings (x right, z up): a positive wheel
speed rolls the rover toward -x, a positive bogie angle increases psi.

The model is built in the flat-ground pose (``rbtools.flat_pose``): joint angles are zero
there, so the bogie joint angle is ``psi - psi0`` and the spring of Eq. 14 is the joint
torque ``-(M_k0 + k q)`` (``M_k > 0`` turns the bogie clockwise, see docs/model.md):
joint ``stiffness = k`` with ``springref = -M_k0 / k``; with ``k = 0`` or a one-sided
spring the simulation applies the moment itself (:func:`spring_torque`).

Variants
--------
"full": the whole rover, generated from a :class:`rbtools.FullRover` (the one
description the quasi-static model :mod:`rbtools.full.model` uses): chassis on a free joint
(mass ``m_body`` at ``cg`` from the midpoint of the rocker pivots D), two rocker-bogies
with their pivots D at ``y = -+pivot_track/2`` and each wheel pair at its own half track
(front, middle, rear), rocker differential as a joint equality ``q_left = -q_right``, six
driven wheels of mass ``side.m_wheel``, the side's spring in both hinges E.  A
:class:`rbtools.Rover` is the FullRover of two equal halves (:func:`full_rover_of`: track
``params.track``, body ``2 m_body`` at ``(e, 0, 0)``): the same model as before the
FullRover path existed, to the byte.
"planar": one rocker-bogie in the x-z plane (slide x, slide z, hinge y at D), the
half-rover body ``m_body`` fixed to the rocker as in the paper's Fig. 5 (rod G-H), three
driven wheels; for direct comparison with the statics.

The whole-rover frame of :mod:`rbtools.full.model` (x forward toward A, y left, z up) is this
frame turned half a turn about z: ``(x, y, z)_full = (x_D - x, -y, z)``, ``x_D`` the
flat-pose abscissa of D (:func:`to_model_frame`).
"""

from __future__ import annotations

import math
from dataclasses import dataclass
from typing import Literal

from rbtools.dynamics.params import DynamicsParams
from rbtools.full.model import FullRover
from rbtools.pose import flat_pose
from rbtools.rover import Rover
from rbtools.spring import spring_law

Variant = Literal["full", "planar"]
WHEELS = ("A", "B", "C")


@dataclass(frozen=True)
class Box:
    """A terrain block: top at ``height`` (m) for ``x0 <= x <= x1`` and
    ``y0 <= y <= y1`` (m; by default across both sides of the rover)."""

    x0: float
    x1: float
    height: float
    y0: float = -0.5
    y1: float = 0.5

    def __post_init__(self):
        if not (math.isfinite(self.x0) and math.isfinite(self.x1) and self.x1 > self.x0):
            raise ValueError(f"Box needs finite x0 < x1, got {self.x0!r}, {self.x1!r}")
        if not (math.isfinite(self.height) and self.height > 0):
            raise ValueError(f"Box height must be > 0 (m), got {self.height!r}")
        if not (math.isfinite(self.y0) and math.isfinite(self.y1) and self.y1 > self.y0):
            raise ValueError(f"Box needs finite y0 < y1, got {self.y0!r}, {self.y1!r}")


@dataclass(frozen=True)
class Terrain:
    """Flat ground at z = 0 (tilted by ``slope`` rad about y, rising toward +x for
    ``slope > 0`` as in docs/model.md) plus rectangular blocks.

    ``gravity``: the direction of gravity in this (the ground's) frame, default straight
    down ``(0, 0, -1)``.  A ground tilted in any direction is the level ground under a
    gravity turned the other way: the same mechanics, with the blocks, the contact
    heights and the rover's starting pose those of level ground (the whole-rover
    cross-check, :mod:`rbtools.dynamics.whole`).
    """

    boxes: tuple[Box, ...] = ()
    slope: float = 0.0
    gravity: tuple[float, float, float] | None = None

    def __post_init__(self):
        if not (math.isfinite(self.slope) and abs(self.slope) < math.pi / 2):
            raise ValueError(f"slope must be finite with |slope| < pi/2 rad, got {self.slope!r}")
        if self.gravity is not None:
            g = tuple(float(v) for v in self.gravity)
            n = math.sqrt(sum(v * v for v in g)) if len(g) == 3 else 0.0
            if not (len(g) == 3 and all(math.isfinite(v) for v in g) and n > 0 and g[2] < 0):
                raise ValueError(
                    f"gravity must be a finite 3-vector pressing onto the ground (z < 0), "
                    f"got {self.gravity!r}"
                )
            object.__setattr__(self, "gravity", tuple(v / n for v in g))


def wheel_names(variant: Variant) -> tuple[str, ...]:
    """Wheel names in the order of every per-wheel array: A_L, B_L, C_L, A_R, B_R, C_R
    (full) or A, B, C (planar)."""
    if variant == "full":
        return tuple(f"{w}_{s}" for s in "LR" for w in WHEELS)
    if variant == "planar":
        return WHEELS
    raise ValueError(f"variant must be 'full' or 'planar', got {variant!r}")


def spring_attributes(rover: Rover) -> tuple[float, float, float]:
    """(stiffness N*m/rad, springref rad, constant joint torque N*m) of the bogie joint.

    The joint torque is ``-(M_k0 + k q)`` with ``q = psi - psi0``.  With ``k > 0`` MuJoCo's
    ``stiffness`` and ``springref = -M_k0/k`` give it exactly; with ``k = 0`` it is a
    constant torque ``-M_k0``.  A one-sided spring is applied by the simulation
    (stiffness 0 here, see :func:`spring_torque`).
    """
    if rover.spring_one_sided:
        return 0.0, 0.0, 0.0
    # the linear law of Eq. 14 (rbtools.spring.spring_law) by its value and slope
    m0 = spring_law(rover, 0.0)
    k = spring_law(rover, 1.0) - m0
    if k > 0:
        return k, -m0 / k, 0.0
    return 0.0, 0.0, -m0


def spring_torque(rover: Rover, q: float) -> float:
    """Bogie joint torque of the spring (N*m) at joint angle ``q = psi - psi0`` (rad):
    minus the spring moment of Eq. 14 (:func:`rbtools.spring.spring_law`)."""
    return -spring_law(rover, q)


def _v(*x) -> str:
    return " ".join(f"{float(v):.9g}" for v in x)


def _box_inertia(m, a, b, c):
    return (m * (b * b + c * c) / 12, m * (a * a + c * c) / 12, m * (a * a + b * b) / 12)


def full_rover_of(rover: Rover, params: DynamicsParams | None = None) -> FullRover:
    """The whole rover a :class:`Rover` stands for in the "full" model: two equal halves
    at ``params.track``, the body ``2 m_body`` at ``(e, 0, 0)`` from the pivots' midpoint
    (as :meth:`rbtools.FullRover.paper`)."""
    p = params or DynamicsParams()
    return FullRover(side=rover, track=p.track, m_body=2 * rover.m_body, cg=(rover.e, 0.0, 0.0))


def to_model_frame(rover: Rover | FullRover, points):
    """Points ``(..., 3)`` of the whole-rover frame of :mod:`rbtools.full.model` (x forward,
    y left, z up, x = 0 at the pivots D) in this model's world frame (x toward the rear,
    y to the right, the flat-pose D at its planar abscissa)."""
    import numpy as np

    side = rover.side if isinstance(rover, FullRover) else rover
    P = np.asarray(points, dtype=float)
    return np.stack([flat_pose(side).D[0] - P[..., 0], -P[..., 1], P[..., 2]], axis=-1)


def _side(
    rover: Rover,
    p: DynamicsParams,
    side: str,
    joint_attrs: str,
    payload: str,
    dy: tuple[float, float, float] = (0.0, 0.0, 0.0),
) -> str:
    """A rocker-bogie subtree with its frame at D (flat pose); ``dy`` the lateral offsets
    (m, model frame) of wheels A, B, C from the side's plane through D."""
    fp = flat_pose(rover)
    D = fp.D
    rel = {k: (getattr(fp, k)[0] - D[0], getattr(fp, k)[1] - D[1]) for k in "ABCDE"}
    lr = p.link_radius
    mw = rover.m_wheel
    ks, kref, _ = spring_attributes(rover)
    sfx = f"_{side}" if side else ""
    stops = _stops_attrs(bogie_stops(rover, p), p)

    # the links' masses on the wheel axles (params.link_mass_on_axles): the rocker's at
    # C's centre, the bogie's midway between A's and B's, taken off those wheels, so the
    # masses load the rover as the statics' wheel masses do (inertias change, not statics)
    on_axles = p.link_mass_on_axles
    lm = p.link_mass
    take = {"A": lm / 2, "B": lm / 2, "C": lm} if on_axles else {"A": 0.0, "B": 0.0, "C": 0.0}
    if on_axles and mw <= lm:
        raise ValueError(f"link_mass_on_axles needs m_wheel > link_mass, got {mw!r} <= {lm!r} kg")
    lat = dict(zip(WHEELS, dy))

    def wheel(name, c, parent):
        pos = (c[0] - parent[0], lat[name], c[1] - parent[1])
        return _wheel(rover, p, f"{name}{sfx}", pos, mw - take[name])

    E, A, B, C = rel["E"], rel["A"], rel["B"], rel["C"]
    rc = ((E[0] + C[0]) / 3, (E[1] + C[1]) / 3)
    lr_len = max(rover.L3, rover.L4)
    bc = ((A[0] + B[0] + E[0]) / 3 - E[0], (A[1] + B[1] + E[1]) / 3 - E[1])
    ry, by = 0, 0
    if on_axles:
        rc, ry = C, dy[2]
        bc, by = ((A[0] + B[0]) / 2 - E[0], (A[1] + B[1]) / 2 - E[1]), (dy[0] + dy[1]) / 2
    lb_len = max(rover.L1, rover.L2)
    Ir = p.link_mass * lr_len**2 / 12
    Ib = p.link_mass * lb_len**2 / 12
    return (
        f'<body name="rocker{sfx}" pos="0 0 0">{joint_attrs}'
        f'<inertial pos="{_v(rc[0], ry, rc[1])}" mass="{p.link_mass:.9g}" '
        f'diaginertia="{_v(Ir, Ir, Ir)}"/>'
        f"{payload}"
        f'<geom class="link" type="capsule" fromto="{_v(0, 0, 0, E[0], 0, E[1])}" size="{lr}"/>'
        f'<geom class="link" type="capsule" fromto="{_v(0, 0, 0, C[0], 0, C[1])}" size="{lr}"/>'
        f'<body name="bogie{sfx}" pos="{_v(E[0], 0, E[1])}">'
        f'<joint name="bogie{sfx}" type="hinge" axis="0 -1 0" {stops}stiffness="{ks:.9g}" '
        f'springref="{kref:.9g}"/>'
        f'<inertial pos="{_v(bc[0], by, bc[1])}" mass="{p.link_mass:.9g}" '
        f'diaginertia="{_v(Ib, Ib, Ib)}"/>'
        f'<geom class="link" type="capsule" fromto="{_v(0, 0, 0, A[0] - E[0], 0, A[1] - E[1])}" '
        f'size="{lr}"/>'
        f'<geom class="link" type="capsule" fromto="{_v(0, 0, 0, B[0] - E[0], 0, B[1] - E[1])}" '
        f'size="{lr}"/>'
        f"{wheel('A', A, E)}{wheel('B', B, E)}"
        "</body>"
        f"{wheel('C', C, (0.0, 0.0))}"
        "</body>"
    )


def _wheel(rover: Rover, p: DynamicsParams, name: str, pos: tuple, m: float) -> str:
    """The body of wheel ``name`` (with its side's suffix) at ``pos`` (m, from its
    parent's frame): its hinge, its mass ``m`` (kg) and inertia, its contact geom (a
    cylinder or a sphere of radius ``rover.r``) and a visual spoke."""
    r, w, mot = rover.r, p.wheel_width, p.motor
    Iax, Ioth = 0.5 * m * r * r, m * (3 * r * r + w * w) / 12
    shape = (
        f'type="cylinder" size="{_v(r, w / 2)}" zaxis="0 1 0"'
        if p.wheel_shape == "cylinder"
        else f'type="sphere" size="{_v(r)}"'
    )
    return (
        f'<body name="wheel_{name}" pos="{_v(*pos)}">'
        f'<joint name="w_{name}" type="hinge" axis="0 -1 0" '
        f'armature="{mot.armature:.9g}"/>'
        f'<inertial pos="0 0 0" mass="{m:.9g}" diaginertia="{_v(Ioth, Iax, Ioth)}"/>'
        f'<geom name="g_{name}" class="wheel" {shape}/>'
        f'<geom class="visual" type="box" size="{_v(0.7 * r, w / 2 + 1e-3, 0.08 * r)}" '
        f'rgba="0.9 0.9 0.9 1"/>'
        "</body>"
    )


def bogie_stops(rover: Rover, params: DynamicsParams | None = None):
    """The range (rad) of the bogie joint ``psi - psi0`` in the model: the rover's
    ``bogie_range`` where it has one, else ``params.bogie_stops`` (None: no stops)."""
    own = getattr(rover, "bogie_range", None)
    if own is not None:
        return tuple(float(v) for v in own)
    return (params or DynamicsParams()).bogie_stops


def _rocker_stops(rover: Rover, side: str):
    """The range (rad) of a rocker joint relative to the chassis from the flat pose: the
    rover's ``rocker_range`` (None: no stops).  The joints turn about -y, the left one
    by ``q`` and the right one by ``-q`` (the differential), so the right side's range
    is the left one's mirrored."""
    own = getattr(rover, "rocker_range", None)
    if own is None:
        return None
    lo, hi = (float(v) for v in own)
    return (lo, hi) if side == "L" else (-hi, -lo)


def _stops_attrs(stops, p: DynamicsParams) -> str:
    if stops is None:
        return ""
    return f'range="{_v(*stops)}" limited="true" solreflimit="{_v(*p.solref)}" '


def mjcf(
    rover: Rover | FullRover,
    params: DynamicsParams | None = None,
    terrain: Terrain | None = None,
    variant: Variant = "full",
    friction: float = 0.5,
    lock_wheels: bool = False,
) -> str:
    """The MJCF document of the rover on ``terrain`` (flat-pose reference, chassis frame
    at hinge D = world origin shifted to D's flat-pose position).

    Parameters
    ----------
    rover : Rover or FullRover
        A FullRover gives the whole rover: its tracks (per wheel pair), pivot track, body
        mass and centre of mass, and its side's geometry, wheel masses and spring
        (``params.track`` is then not used; "full" variant only).  A Rover is
        :func:`full_rover_of` it ("full") or the half rover ("planar").
    params : DynamicsParams (default ``DynamicsParams()``)
    terrain : Terrain (default flat ground)
    variant : "full" (six wheels) or "planar" (half rover in the x-z plane)
    lock_wheels : if True, joint equalities hold every wheel at angle 0 (wheel and link
        as one body, for settling on slopes)
    friction : initial sliding friction coefficient of the wheels (the ground's is 0 and
        MuJoCo takes the larger of the two, so the wheels' coefficient rules)
    """
    p = params or DynamicsParams()
    terrain = terrain or Terrain()
    wheel_names(variant)  # validates
    if not (math.isfinite(friction) and friction >= 0):
        raise ValueError(f"friction must be >= 0, got {friction!r}")
    full, rover = _full_and_side(rover, p, variant)
    D = flat_pose(rover).D
    if variant == "full":
        body, equality = _full_body(rover, full, p, D)
    else:
        body, equality = _planar_body(rover, p, D)
    wheels = wheel_names(variant)
    if lock_wheels:
        equality = _with_wheel_locks(equality, wheels)
    return _document(rover, p, terrain, variant, friction, body, equality, wheels)


def _full_and_side(rover: Rover | FullRover, p: DynamicsParams, variant: Variant):
    """``(full, side)``: the whole rover (None for the planar variant of a
    :class:`Rover`) and the side :class:`Rover` of ``rover``; a ValueError for a
    FullRover's planar variant, a FullRover without a body mass, or neither type."""
    if isinstance(rover, FullRover):
        if variant != "full":
            raise ValueError(f"a FullRover has the 'full' variant only, got {variant!r}")
        if not rover.m_body > 0:
            raise ValueError(f"the MuJoCo model needs m_body > 0 kg, got {rover.m_body!r}")
        return rover, rover.side
    if isinstance(rover, Rover):
        return (full_rover_of(rover, p) if variant == "full" else None), rover
    raise ValueError(f"rover must be a Rover or a FullRover, got {rover!r}")


def _full_body(rover: Rover, full: FullRover, p: DynamicsParams, D) -> tuple[str, str]:
    """``(body, equality)`` of the "full" variant: the chassis on its free joint with its
    two sides (rocker joints at D = ``D`` (m), flat pose), and the differential."""
    L, W, H = p.chassis_size
    mc = full.m_body
    cx, cy, cz = (float(c) for c in full.cg)  # rover frame: x forward, y left
    Ic = _box_inertia(mc, L, W, H)
    chassis_inertial = (
        f'<inertial pos="{_v(-cx, 0.0 - cy, cz)}" mass="{mc:.9g}" diaginertia="{_v(*Ic)}"/>'
    )
    yA, yB, yC, yD = full.half_tracks
    # left: y < 0 in this frame; each wheel pair at its half track, outward of D's
    offsets = {"L": (yD - yA, yD - yB, yD - yC), "R": (yA - yD, yB - yD, yC - yD)}
    sides = "".join(
        f'<body name="side_{s}" pos="{_v(0, y, 0)}">'
        + _side(
            rover,
            p,
            s,
            f'<joint name="rocker_{s}" type="hinge" axis="0 -1 0" '
            f"{_stops_attrs(_rocker_stops(rover, s), p)}/>",
            "",
            offsets[s],
        )
        + "</body>"
        for s, y in (("L", -yD), ("R", yD))
    )
    body = (
        f'<body name="chassis" pos="{_v(D[0], 0, D[1])}"><freejoint name="root"/>'
        f"{chassis_inertial}"
        f'<geom class="visual" type="box" size="{_v(L / 2, W / 2, H / 2)}" '
        f'pos="{_v(-cx, 0, H / 2 + 0.01)}" rgba="0.3 0.5 0.8 0.6"/>'
        f"{sides}</body>"
    )
    equality = (
        '<equality><joint name="differential" joint1="rocker_L" joint2="rocker_R" '
        f'polycoef="0 -1 0 0 0" solref="{_v(*p.solref)}" solimp="0.99 0.999 0.001"/></equality>'
    )
    return body, equality


def _planar_body(rover: Rover, p: DynamicsParams, D) -> tuple[str, str]:
    """``(body, equality)`` of the "planar" variant: the half rover on slides in x and z
    and a hinge at D = ``D`` (m, flat pose), its body mass fixed to the rocker; no
    equality."""
    mb = rover.m_body
    Ip = 1e-6
    payload = (
        f'<body name="payload" pos="{_v(-rover.e, 0, 0)}">'
        f'<inertial pos="0 0 0" mass="{mb:.9g}" diaginertia="{_v(Ip, Ip, Ip)}"/>'
        f'<geom class="visual" type="sphere" size="0.012" rgba="0.3 0.5 0.8 1"/></body>'
    )
    joints = (
        '<joint name="root_x" type="slide" axis="1 0 0"/>'
        '<joint name="root_z" type="slide" axis="0 0 1"/>'
        '<joint name="root_pitch" type="hinge" axis="0 -1 0"/>'
    )
    body = (
        f'<body name="chassis" pos="{_v(D[0], 0, D[1])}">'
        + _side(rover, p, "", joints, payload)
        + "</body>"
    )
    return body, ""


def _with_wheel_locks(equality: str, wheels: tuple[str, ...]) -> str:
    """``equality`` with joint equalities holding each of ``wheels`` at angle 0."""
    locks = "".join(f'<joint name="lock_{w}" joint1="w_{w}" polycoef="0 0 0 0 0"/>' for w in wheels)
    return (
        equality.replace("</equality>", locks + "</equality>")
        if equality
        else (f"<equality>{locks}</equality>")
    )


def _ground(terrain: Terrain) -> str:
    """The ground plane (tilted by the terrain's slope) and the terrain's blocks."""
    big = 2.0
    ground = (
        f'<geom name="ground" class="ground" type="plane" size="{big} {big} 0.01" '
        f'euler="0 {-terrain.slope:.9g} 0" material="grid"/>'
    )
    boxes = "".join(
        f'<geom name="step{i}" class="ground" type="box" '
        f'pos="{_v((b.x0 + b.x1) / 2, (b.y0 + b.y1) / 2, b.height / 2)}" '
        f'size="{_v((b.x1 - b.x0) / 2, (b.y1 - b.y0) / 2, b.height / 2)}" rgba="0.55 0.45 0.35 1"/>'
        for i, b in enumerate(terrain.boxes)
    )
    return ground + boxes


def _document(
    rover: Rover,
    p: DynamicsParams,
    terrain: Terrain,
    variant: Variant,
    friction: float,
    body: str,
    equality: str,
    wheels: tuple[str, ...],
) -> str:
    """The MJCF document: options, assets, defaults (``friction`` the wheels'), the
    ground and ``body``, ``equality`` and a motor on each of ``wheels``."""
    mot = p.motor
    sr, si = p.solref, p.solimp
    actuators = "".join(
        f'<motor name="m_{w}" joint="w_{w}" gear="1" ctrllimited="true" '
        f'ctrlrange="{_v(-mot.torque_limit, mot.torque_limit)}"/>'
        for w in wheels
    )
    gravity = (
        f"0 0 {-rover.g:.9g}"
        if terrain.gravity is None
        else _v(*(rover.g * v for v in terrain.gravity))
    )
    return f"""<mujoco model="rbtools_rover_{variant}">
<compiler angle="radian" autolimits="true"/>
<option timestep="{p.timestep:.9g}" gravity="{gravity}" integrator="implicitfast"
        cone="elliptic" impratio="{p.impratio:.9g}"/>
<visual><global offwidth="960" offheight="540"/><quality shadowsize="2048"/></visual>
<asset>
  <texture name="grid" type="2d" builtin="checker" rgb1="0.82 0.82 0.78" rgb2="0.7 0.7 0.66"
           width="256" height="256"/>
  <material name="grid" texture="grid" texrepeat="40 40"/>
</asset>
<default>
  <geom solref="{_v(*sr)}" solimp="{_v(*si)}"/>
  <default class="wheel"><geom contype="1" conaffinity="0" condim="3"
      friction="{friction:.9g} 0 0" rgba="0.15 0.15 0.15 1" group="1"/></default>
  <default class="ground"><geom contype="0" conaffinity="1" condim="3" friction="0 0 0"/></default>
  <default class="link"><geom contype="0" conaffinity="0" rgba="0.8 0.3 0.2 1" mass="0"/></default>
  <default class="visual"><geom contype="0" conaffinity="0" mass="0"/></default>
</default>
<worldbody>
  <light pos="0 0 1.5" dir="0 0 -1" directional="true"/>
  {_ground(terrain)}
  {body}
</worldbody>
{equality}
<actuator>{actuators}</actuator>
</mujoco>
"""

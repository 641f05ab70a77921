"""Whole-rover files: a rover file for one side plus a ``[full]`` table.

A whole-rover file is a rover file (:mod:`rbtools.files.rover`: ``[geometry]``,
``[mass]``, ``[spring]``, ``[friction]``, units in the keys) that describes one side as
the planar half rover, with one more table for the whole rover
(:class:`rbtools.full.model.FullRover`)::

    [full]                       # lengths _mm or _m, masses _kg or _g
    track_mm = 200               # left-right distance of the wheel centres, or
                                 # [A, B, C] (front, middle, rear with the bogie forward)
    m_body_kg = 1.0              # the whole body-payload
    cg_mm = [0, 0, 0]            # its centre of mass from the midpoint of the pivots D:
                                 # x toward wheel A, y left, z up
    pivot_track_mm = 180         # optional: distance of the two pivots D (default: the
                                 # middle track)

    [full.points]                # optional: the side points the geometry came from
    A_mm = [274.0, 0.0]          # wheel centres A, B, C, bogie hinge E, rocker pivot D
    B_mm = [4.853, 0.0]          # as [x, z] in the side plane (x toward A, z up, any
    C_mm = [-310.0, 0.0]         # origin); the reader checks that [geometry] is the
    D_mm = [0.0, 187.243]        # geometry they give (side_from_points)
    E_mm = [99.618, 95.968]

The side tables describe the half rover with half the body on it, so the planar tools
and the whole rover agree: ``[mass] m_body_kg`` must be half of ``[full] m_body_kg`` and
``[mass] e_mm`` the ``x`` of ``cg_mm`` (:func:`rbtools.full.model.half_rover`).

Policy (that of :class:`rbtools.files.rover.RoverFileError`): a key without a unit
(``track = 200``), with a unit not accepted for it (``track_deg``), given twice (in one
unit or two), unknown, or missing; a value that is not a finite number, an array of the
wrong length, a track or pivot track not > 0, a negative mass, side tables that
disagree with ``[full]`` or with ``[full.points]``: each is a
:class:`FullRoverFileError` (a :class:`~rbtools.files.rover.RoverFileError`, so a
``ValueError``) naming the file and the key.  Values are converted to SI by exact
decimal shifts.

:func:`side_from_points` derives the link lengths and angles (L1..L4, gamma, beta) from
the points of a source that gives points (a CAD model, a URDF, a simulator's joint
positions), and :func:`side_points` gives them back from a rover's flat pose.
"""

from __future__ import annotations

import math
from pathlib import Path

from rbtools.files.rover import MAX_FILE_BYTES as rover_file_max_bytes
from rbtools.files.rover import (
    Friction,
    RoverFileError,
    check_once,
    dump_rover,
    parse_rover,
    read_toml,
    unit_exponent,
)
from rbtools.full.model import FullRover, half_rover
from rbtools.pose import flat_pose
from rbtools.rover import Rover
from rbtools.units import UNITS, from_si, to_si, units_text

__all__ = [
    "FULL_SCHEMA",
    "MAX_FILE_BYTES",
    "POINT_NAMES",
    "FullRoverFileError",
    "dump_full_rover",
    "has_full_table",
    "load_full_rover_file",
    "parse_full_rover",
    "read_full_rover_file",
    "side_from_points",
    "side_points",
]

#: the largest whole-rover file read (bytes); a rover file is a few hundred bytes
MAX_FILE_BYTES = rover_file_max_bytes  # the same limit as any rover file

_LENGTH, _MASS = UNITS["length"], UNITS["mass"]

#: ``[full]`` field -> (accepted units, required, shape, description); the shape is
#: ``"scalar"``, ``"three"`` (an array of 3) or ``"one_or_three"``
FULL_SCHEMA: dict[str, tuple[dict, bool, str, str]] = {
    "track": (
        _LENGTH,
        True,
        "one_or_three",
        "left-right distance of the wheel centres, one value or [A, B, C]",
    ),
    "m_body": (_MASS, True, "scalar", "the whole body-payload mass"),
    "cg": (
        _LENGTH,
        True,
        "three",
        "body centre of mass [x, y, z] from the midpoint of the pivots D",
    ),
    "pivot_track": (_LENGTH, False, "scalar", "distance of the two rocker pivots D"),
}

#: the points of ``[full.points]`` and of :func:`side_from_points`
POINT_NAMES = ("A", "B", "C", "D", "E")
_POINT_WHAT = {
    "A": "centre of wheel A",
    "B": "centre of wheel B",
    "C": "centre of wheel C",
    "D": "rocker pivot D",
    "E": "bogie hinge E",
}

#: how far ``[geometry]`` may lie from the geometry of ``[full.points]``
POINTS_LENGTH_TOL = 1e-6  # m (1 um: the files write lengths to 0.1 um)
POINTS_ANGLE_TOL = math.radians(1e-4)  # rad


class FullRoverFileError(RoverFileError):
    """A whole-rover file that cannot be read: the message names the file and the key."""


# -- points <-> side geometry ---------------------------------------------------------------
def _point(name: str, p) -> tuple[float, float]:
    try:
        x, z = (float(v) for v in p)
    except (TypeError, ValueError):
        raise ValueError(f"point {name} must be two numbers (x, z) in m, got {p!r}") from None
    if not (math.isfinite(x) and math.isfinite(z)):
        raise ValueError(f"point {name} must be finite, got {p!r}")
    return x, z


def _angle(at, p, q) -> float:
    """The angle at ``at`` between the rays to ``p`` and ``q`` (rad)."""
    ux, uz = p[0] - at[0], p[1] - at[1]
    vx, vz = q[0] - at[0], q[1] - at[1]
    return abs(math.atan2(ux * vz - uz * vx, ux * vx + uz * vz))


def side_points(rover: Rover) -> dict[str, tuple[float, float]]:
    """The points of ``rover``'s flat pose in its side plane (m), as a whole-rover file
    and :func:`side_from_points` write them: ``x`` toward wheel A with the rocker pivot D
    at ``x = 0``, ``z`` up from the ground (the wheel centres at ``z = r``).

    Returns
    -------
    dict
        ``{"A": (x, z), "B": ..., "C": ..., "D": ..., "E": ...}``.
    """
    pose = flat_pose(rover)
    xD = pose.D[0]
    # the planar frame has x toward the rear (docs/model.md); the whole rover's x is
    # forward with the pivot D at 0 (derive/full.py)
    return {n: (-(getattr(pose, n)[0] - xD) + 0.0, getattr(pose, n)[1]) for n in POINT_NAMES}


def side_from_points(A, B, C, D, E, r: float, *, tol: float = 1e-6, **fields) -> Rover:
    """The half rover whose flat pose has the given points (a source that gives joint
    and wheel positions, not link lengths and angles).

    Parameters
    ----------
    A, B, C : (x, z)
        Centres of wheel A (front, on the bogie), B (middle, on the bogie) and C (rear,
        on the rocker) on flat ground, m.  The three must lie at one height.
    D, E : (x, z)
        Rocker pivot D (on the body) and bogie hinge E, m.
    r : float
        Wheel radius, m.
    tol : float
        How far (m) the wheel centres may lie from one height, and the flat pose from
        the points.
    **fields
        Other :class:`~rbtools.rover.Rover` fields (``m_body``, ``m_wheel``, ``e``,
        the spring, ...).

    The frame is the side plane: ``x`` toward wheel A, ``z`` up, any origin.  The
    lengths are ``L1 = |AE|``, ``L2 = |EB|``, ``L3 = |CD|``, ``L4 = |ED|``, the angles
    ``gamma`` = AEB at E and ``beta`` = EDC at D.

    Returns
    -------
    Rover
        Its flat pose reproduces the points (up to a translation; checked to ``tol``).

    Raises
    ------
    ValueError
        for points that are not finite, wheel centres at different heights, or points
        that are not the flat pose of a rocker-bogie with A forward (E above the line
        A-B, D above the line E-C: the branch the model keeps).
    """
    P = {n: _point(n, p) for n, p in zip(POINT_NAMES, (A, B, C, D, E))}
    for name in ("B", "C"):
        dz = P[name][1] - P["A"][1]
        if abs(dz) > tol:
            raise ValueError(
                f"the wheel centres must lie at one height on flat ground: z_{name} - z_A = "
                f"{dz:.6g} m (level them first, e.g. with the mean height)"
            )
    if not P["A"][0] > P["B"][0]:
        raise ValueError(
            f"wheel A must lie ahead of wheel B (x toward A): x_A = {P['A'][0]:.6g} m, "
            f"x_B = {P['B'][0]:.6g} m"
        )
    L1 = math.dist(P["A"], P["E"])
    L2 = math.dist(P["E"], P["B"])
    L3 = math.dist(P["C"], P["D"])
    L4 = math.dist(P["E"], P["D"])
    gamma = _angle(P["E"], P["A"], P["B"])
    beta = _angle(P["D"], P["E"], P["C"])
    rover = Rover(L1=L1, L2=L2, L3=L3, L4=L4, r=r, gamma=gamma, beta=beta, **fields)
    got = side_points(rover)
    dx, dz = P["D"][0] - got["D"][0], P["D"][1] - got["D"][1]
    for n in POINT_NAMES:
        miss = math.hypot(got[n][0] + dx - P[n][0], got[n][1] + dz - P[n][1])
        if miss > tol:
            raise ValueError(
                f"the points are not the flat pose of a rocker-bogie with wheel A forward: "
                f"the rover with these lengths and angles puts {n} {miss:.6g} m away (the "
                "model keeps E above the line A-B and D above the line E-C)"
            )
    return rover


# -- reading --------------------------------------------------------------------------------
def _number(where: str, v) -> float:
    if isinstance(v, bool) or not isinstance(v, (int, float)):
        raise FullRoverFileError(f"{where} must be a number, got {v!r}")
    if isinstance(v, int) and abs(v) > 1e300:
        raise FullRoverFileError(
            f"{where} must be finite, got an integer of {len(str(abs(v)))} digits"
        )
    if not math.isfinite(v):
        raise FullRoverFileError(f"{where} must be finite, got {v!r}")
    return float(v)


def _numbers(where: str, v, n: int, what: str) -> tuple[float, ...]:
    if not isinstance(v, list) or len(v) != n:
        raise FullRoverFileError(f"{where} must be an array of {n} numbers {what}, got {v!r}")
    return tuple(_number(f"{where}[{i}]", x) for i, x in enumerate(v))


def _split(key: str, fields) -> tuple[str, str | None]:
    """(field, unit) of a key; unit None for a bare field name, field "" if unknown."""
    if key in fields:
        return key, None
    for f in sorted(fields, key=len, reverse=True):
        if key.startswith(f + "_"):
            return f, key[len(f) + 1 :]
    return "", None


def _full_keys_text() -> str:
    return (
        ", ".join(
            units_text(f, u) + ("" if req else " (optional)")
            for f, (u, req, _, _) in FULL_SCHEMA.items()
        )
        + " and the table [full.points]"
    )


def _parse_points(tab, source: str) -> tuple[dict[str, tuple[float, float]], dict[str, str]]:
    if not isinstance(tab, dict):
        raise FullRoverFileError(
            f"{source}: [full] points must be a table [full.points], got {tab!r}"
        )
    pts: dict[str, tuple[float, float]] = {}
    key_of: dict[str, str] = {}
    for key, v in tab.items():
        name, unit = _split(key, POINT_NAMES)
        where = f"{source}: [full.points] {key}"
        if not name:
            raise FullRoverFileError(
                f"{where}: unknown key; [full.points] takes "
                + ", ".join(units_text(n, _LENGTH) for n in POINT_NAMES)
            )
        if name in key_of:
            raise FullRoverFileError(
                f"{where}: {name} is given twice ({key_of[name]} and {key}); keep one"
            )
        if unit is None:
            raise FullRoverFileError(
                f"{where}: the unit is missing; write {units_text(name, _LENGTH)}"
            )
        if unit not in _LENGTH:
            raise FullRoverFileError(
                f"{where}: unit {unit!r} is not accepted for a point; write "
                f"{units_text(name, _LENGTH)}"
            )
        x, z = _numbers(where, v, 2, "[x, z]")
        pts[name] = (to_si(x, _LENGTH[unit]), to_si(z, _LENGTH[unit]))
        key_of[name] = key
    for name in POINT_NAMES:
        if name not in pts:
            raise FullRoverFileError(
                f"{source}: [full.points] {units_text(name, _LENGTH)} ({_POINT_WHAT[name]}) "
                "is missing; give all five points or none"
            )
    return pts, key_of


def _check_points(side: Rover, data: dict, pts, key_of, source: str) -> None:
    """``[geometry]`` must be the geometry the points give (to 1 um and 1e-4 deg)."""
    try:
        ref = side_from_points(*(pts[n] for n in POINT_NAMES), r=side.r, tol=1e-4)
    except ValueError as exc:
        keys = ", ".join(key_of[n] for n in POINT_NAMES)
        raise FullRoverFileError(f"{source}: [full.points] {keys}: {exc}") from None
    geo = data.get("geometry", {})
    what = {
        "L1": "|AE|",
        "L2": "|EB|",
        "L3": "|CD|",
        "L4": "|ED|",
        "gamma": "angle AEB",
        "beta": "angle EDC",
    }
    for f, desc in what.items():
        have, want = getattr(side, f), getattr(ref, f)
        angle = f in ("gamma", "beta")
        if abs(have - want) > (POINTS_ANGLE_TOL if angle else POINTS_LENGTH_TOL):
            key = next((k for k in geo if k == f or k.startswith(f + "_")), f)
            shown = f"{math.degrees(want):.6f} deg" if angle else f"{want * 1000:.6f} mm"
            raise FullRoverFileError(
                f"{source}: [geometry] {key} = {geo.get(key)!r} is not the {desc} of "
                f"[full.points] ({shown}); derive the geometry with "
                "rbtools.files.full_rover.side_from_points"
            )


def _full_table(data: dict, source: str) -> dict:
    """The document's ``[full]`` table; an error for a document that is not a table or
    has no ``[full]`` table."""
    if not isinstance(data, dict):
        raise FullRoverFileError(f"{source}: the document must be a TOML table")
    if "full" not in data:
        raise FullRoverFileError(
            f"{source}: the [full] table is missing: a whole-rover file is a rover file "
            f"plus [full] with {_full_keys_text()}"
        )
    full = data["full"]
    if not isinstance(full, dict):
        raise FullRoverFileError(f"{source}: full must be a table [full], got {full!r}")
    return full


def _full_number_or_numbers(where: str, field: str, v, scale) -> float | tuple[float, ...]:
    """A ``[full]`` value in SI units (``scale`` the key unit's conversion): one number
    or an array of three, as the field's shape in :data:`FULL_SCHEMA` allows."""
    shape = FULL_SCHEMA[field][2]
    if shape == "scalar" or (shape == "one_or_three" and not isinstance(v, list)):
        return to_si(_number(where, v), scale)
    nums = _numbers(where, v, 3, "[A, B, C]" if field == "track" else "[x, y, z]")
    return tuple(to_si(x, scale) for x in nums)


def _check_full_value(where: str, field: str, v, value) -> None:
    """The tracks (m) > 0, the body mass (kg) >= 0."""
    what = FULL_SCHEMA[field][3]
    if field in ("track", "pivot_track"):
        vals = value if isinstance(value, tuple) else (value,)
        if min(vals) <= 0:
            raise FullRoverFileError(f"{where} = {v!r} must be > 0 ({what})")
    if field == "m_body" and value < 0:
        raise FullRoverFileError(f"{where} = {v!r} must be >= 0 ({what})")


def _read_full_table(full: dict, source: str) -> tuple[dict, dict, tuple | None]:
    """``(values, key_of, points)`` of a ``[full]`` table: field -> SI value, field ->
    key, and :func:`_parse_points` of ``[full.points]`` (None without it); every key
    checked and every required field given."""
    values: dict[str, float | tuple[float, ...]] = {}
    key_of: dict[str, str] = {}
    points = None
    for key, v in full.items():
        where = f"{source}: [full] {key}"
        if key == "points":
            points = _parse_points(v, source)
            continue
        field, unit = _split(key, FULL_SCHEMA)
        if not field:
            raise FullRoverFileError(f"{where}: unknown key; [full] takes {_full_keys_text()}")
        check_once(where, field, key, key_of, FullRoverFileError)
        scale = unit_exponent(where, field, unit, FULL_SCHEMA[field][0], FullRoverFileError)
        values[field] = _full_number_or_numbers(where, field, v, scale)
        key_of[field] = key
        _check_full_value(where, field, v, values[field])
    for field, (units, required, _, what) in FULL_SCHEMA.items():
        if required and field not in values:
            raise FullRoverFileError(
                f"{source}: [full] {units_text(field, units)} ({what}) is missing"
            )
    return values, key_of, points


def _build_full_rover(side: Rover, values: dict, source: str) -> FullRover:
    """The whole rover of the side and the ``[full]`` values (SI); FullRover's own
    checks come after the reader's."""
    try:
        return FullRover(
            side=side,
            track=values["track"],
            m_body=values["m_body"],
            cg=values["cg"],
            pivot_track=values.get("pivot_track"),
        )
    except ValueError as exc:
        raise FullRoverFileError(f"{source}: [full]: {exc} (SI units)") from None


def parse_full_rover(data: dict, source: str = "<rover file>") -> tuple[FullRover, Friction | None]:
    """The whole rover and the friction of an already parsed whole-rover file.

    Parameters
    ----------
    data : dict
        The TOML document: the tables of a rover file (:func:`rbtools.files.rover.parse_rover`
        reads them) and ``[full]`` (see the module docstring).
    source : str
        Name used in error messages (the file path).

    Raises
    ------
    FullRoverFileError
        naming the file and the key (see the module docstring); the side tables'
        errors are :func:`~rbtools.files.rover.parse_rover`'s.
    """
    full = _full_table(data, source)
    side, friction = parse_rover({k: v for k, v in data.items() if k != "full"}, source)
    values, key_of, points = _read_full_table(full, source)
    rover = _build_full_rover(side, values, source)
    _check_halves(rover, data, key_of, source)
    if points is not None:
        _check_points(side, data, *points, source)
    return rover, friction


def _check_halves(rover: FullRover, data: dict, key_of: dict, source: str) -> None:
    """The side tables are the half rover: half the body, its eccentricity cg x."""
    mass = data.get("mass", {})
    half = rover.m_body / 2
    if abs(rover.side.m_body - half) > 1e-12 * max(1.0, half):
        key = next(k for k in mass if k.startswith("m_body"))
        raise FullRoverFileError(
            f"{source}: [mass] {key} = {mass[key]!r} must be half of [full] "
            f"{key_of['m_body']} (the side is the half rover, with half the body: "
            f"{half:.12g} kg)"
        )
    x = float(rover.cg[0])
    if abs(rover.side.e - x) > 1e-12 * max(1.0, abs(x)):
        key = next((k for k in mass if k.startswith("e_")), "e_mm")
        raise FullRoverFileError(
            f"{source}: [mass] {key} = {mass.get(key, 0)!r} must be the x of [full] "
            f"{key_of['cg']} (the half rover's eccentricity: {x * 1000:.12g} mm)"
        )


def _read_toml(path: Path) -> dict:
    """The parsed TOML of a whole-rover file: :func:`rbtools.files.rover.read_toml`'s
    checks, every failure a :class:`FullRoverFileError` naming the file."""
    try:
        return read_toml(path)
    except RoverFileError as exc:
        raise FullRoverFileError(str(exc)) from None


def read_full_rover_file(path: str | Path) -> tuple[FullRover, Friction | None]:
    """Read a whole-rover file: the :class:`~rbtools.full.model.FullRover` (SI units) and the
    file's :class:`~rbtools.files.rover.Friction` (``None`` without ``[friction]``).

    Raises
    ------
    FullRoverFileError
        (a ``ValueError``) naming the file and the key: see the module docstring; also
        for a missing file, a path that is not a regular file, a file larger than
        :data:`MAX_FILE_BYTES`, text that is not UTF-8 and invalid TOML (with the line,
        and the key for a key given twice).
    """
    path = Path(path)
    return parse_full_rover(_read_toml(path), str(path))


def load_full_rover_file(path: str | Path) -> FullRover:
    """The whole rover of a whole-rover file (:meth:`FullRover.from_toml`); its friction
    with :func:`read_full_rover_file`."""
    return read_full_rover_file(path)[0]


def has_full_table(path: str | Path) -> bool:
    """Whether the rover file at ``path`` has a ``[full]`` table (a whole-rover file)."""
    return isinstance(_read_toml(Path(path)).get("full"), dict)


# -- writing --------------------------------------------------------------------------------
def _mm(v: float) -> str:
    return repr(from_si(v, UNITS["length"]["mm"]))


def dump_full_rover(
    rover: FullRover, friction: Friction | None = None, name: str = "", points: bool = False
) -> str:
    """A whole-rover file (TOML text) for ``rover``, in mm, deg, kg, N*mm: the inverse of
    :func:`parse_full_rover`.

    The side tables are written for :func:`rbtools.full.model.half_rover` (half the body, the
    eccentricity ``cg`` x), the values the file requires; ``FullRover`` does not use the
    side's own ``m_body`` and ``e``.  With ``points=True`` the flat pose's points
    (:func:`side_points`) are written as ``[full.points]``.
    """
    text = dump_rover(half_rover(rover), friction, name=name)
    t = rover.track
    track = f"[{', '.join(_mm(v) for v in t)}]" if isinstance(t, tuple) else _mm(t)
    lines = [
        "",
        "[full]",
        f"track_mm = {track}",
        f"m_body_kg = {float(rover.m_body)!r}",
        f"cg_mm = [{', '.join(_mm(v) for v in rover.cg)}]",
    ]
    if rover.pivot_track is not None:
        lines.append(f"pivot_track_mm = {_mm(rover.pivot_track)}")
    if points:
        lines += ["", "[full.points]"]
        for n, (x, z) in side_points(rover.side).items():
            lines.append(f"{n}_mm = [{round(x * 1000, 9)!r}, {round(z * 1000, 9)!r}]")
    return text + "\n".join(lines) + "\n"

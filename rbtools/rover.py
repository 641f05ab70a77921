"""The rover's parameters (paper Table I and Section 2.2), in SI units.

:class:`Rover` checks every value against :data:`LIMITS`, physically sane finite ranges
(a rover between a micrometre and a kilometre, up to a thousand tonnes, gravity from a
small comet to 100 g) chosen so that no product the model forms (weights, moments,
``L**2`` in the spans) can overflow or underflow: every result computed from a valid
rover is finite, or an error.  docs/reliability.md lists the limits.
"""

from __future__ import annotations

import importlib
import math
from dataclasses import asdict, dataclass, fields, replace

from rbtools.kernels.runtime import scalar

#: field -> (lowest, highest, SI unit): the accepted range of each :class:`Rover` value,
#: bounds included (docs/reliability.md explains the choice); gamma and beta lie in
#: (0, pi) rad.
LIMITS: dict[str, tuple[float, float, str]] = {
    "L1": (1e-6, 1e3, "m"),
    "L2": (1e-6, 1e3, "m"),
    "L3": (1e-6, 1e3, "m"),
    "L4": (1e-6, 1e3, "m"),
    "r": (1e-6, 1e3, "m"),
    "m_body": (0.0, 1e6, "kg"),
    "m_wheel": (0.0, 1e6, "kg"),
    "g": (1e-4, 1e3, "m/s^2"),
    "e": (-1e3, 1e3, "m"),
    "spring_k": (0.0, 1e9, "N*m/rad"),
    "spring_preload": (-1e9, 1e9, "N*m"),
}

#: the smallest total mass ``m_body + 3 m_wheel`` (kg): a rover must have weight
MIN_TOTAL_MASS = 1e-6


#: the joint-range fields of :class:`Rover`: (low, high) rad relative to the flat pose
RANGE_FIELDS = ("bogie_range", "rocker_range")


def _check_range(name: str, v) -> tuple[float, float] | None:
    """A joint range as a tuple of two floats ``low < 0 < high`` (rad, finite, within
    a half turn either way), or None; a ``ValueError`` naming ``name`` otherwise."""
    if v is None:
        return None
    try:
        lo, hi = v
    except (TypeError, ValueError):
        raise ValueError(
            f"{name} must be (low, high) in rad relative to the flat pose, or None, got {v!r}"
        ) from None
    for x in (lo, hi):
        if isinstance(x, bool) or not isinstance(x, (int, float)) or not math.isfinite(x):
            raise ValueError(f"{name} must be two finite numbers (rad), got {v!r}")
    lo, hi = float(lo), float(hi)
    if not -math.pi <= lo < 0 < hi <= math.pi:
        raise ValueError(
            f"{name} must satisfy -pi <= low < 0 < high <= pi (rad, relative to the flat "
            f"pose, which lies inside it), got ({lo!r}, {hi!r})"
        )
    return (lo, hi)


def _limit_text(name: str) -> str:
    lo, hi, unit = LIMITS[name]
    return f"[{lo:g}, {hi:g}] {unit}"


@dataclass(frozen=True)
class Rover:
    """Planar half rover with rocker-bogie suspension (paper Figs. 6-7, Table I).

    All values in SI units: lengths in m, angles in rad, masses in kg, ``g`` in m/s^2.

    Attributes
    ----------
    L1, L2 : float
        Bogie links A-E and E-B (m).
    L3, L4 : float
        Rocker links C-D and E-D (m).
    r : float
        Wheel radius (m).
    gamma : float
        Bogie angle between E-A and E-B (rad), ``0 < gamma < pi``.
    beta : float
        Rocker angle between D-E and D-C (rad), ``0 < beta < pi``.
    m_body : float
        Body-payload mass of the half rover, lumped at hinge D (kg).
    m_wheel : float
        Mass of each wheel-motor unit, lumped at the wheel centre (kg).
    g : float
        Gravity (m/s^2).
    e : float
        Horizontal eccentricity of the body-payload weight from D (m); ``e > 0`` moves
        it toward wheel A, the front wheel (Eq. 1).
    spring_k : float
        Torsional stiffness of the spring in hinge E (N*m/rad), Eq. 14.
    spring_preload : float
        Spring moment ``M_k0`` at the flat-ground angle ``psi0`` (N*m), Eq. 14; positive
        turns the bogie clockwise, unloading wheels A and C and loading B.
    spring_one_sided : bool
        If True the spring only pushes: ``M_k = max(0, M_k0 + k (psi - psi0))`` (a leg
        resting on a pin); if False (default) Eq. 14 holds for any ``psi``.
    bogie_range : (low, high) or None
        The bogie's mechanical stops about hinge E (rad): the range of ``psi - psi0``,
        the bogie's turn relative to the rocker from its flat-ground pose (``psi0``,
        :func:`rbtools.flat_pose`), ``low < 0 < high``; None (default) for no stop.  A
        climbing pose outside it is not climbable (docs/model.md, "Joint limits"), and
        the MuJoCo model's bogie joint stops there (:mod:`rbtools.dynamics.mjcf`).
    rocker_range : (low, high) or None
        The rocker's stops about hinge D relative to the body (rad, from the flat pose,
        ``low < 0 < high``; the left rocker's joint, the right one's mirrored by the
        differential), where the body has them; None (default) for none.  The half
        rover's body turns with its rocker (the two sides climb alike), so only the
        whole rover meets them: its one-sided steps (:mod:`rbtools.full.step`) and its
        MuJoCo model (the rocker joints).
    """

    L1: float = 0.0725
    L2: float = 0.0725
    L3: float = 0.12646
    L4: float = 0.05623
    r: float = 0.033
    gamma: float = math.radians(90.0)
    beta: float = math.radians(120.0)
    m_body: float = 0.50
    m_wheel: float = 0.052
    g: float = 9.81
    e: float = 0.0
    spring_k: float = 0.0
    spring_preload: float = 0.0
    spring_one_sided: bool = False
    bogie_range: tuple[float, float] | None = None
    rocker_range: tuple[float, float] | None = None

    def __post_init__(self) -> None:
        for name in RANGE_FIELDS:
            object.__setattr__(self, name, _check_range(name, getattr(self, name)))
        for f in fields(self):
            v = getattr(self, f.name)
            if f.name in RANGE_FIELDS:
                continue
            if f.name == "spring_one_sided":
                if not isinstance(v, bool):
                    raise ValueError(f"spring_one_sided must be True or False, got {v!r}")
                continue
            if isinstance(v, bool) or not isinstance(v, (int, float)):
                raise ValueError(f"{f.name} must be a real number, got {v!r}")
            if isinstance(v, int) and abs(v) > 1e300:  # math.isfinite would overflow
                raise ValueError(f"{f.name} must be finite, got an integer of {len(str(v))} digits")
            if not math.isfinite(v):
                raise ValueError(f"{f.name} must be finite, got {v!r}")
        for name in ("L1", "L2", "L3", "L4", "r", "g"):
            if getattr(self, name) <= 0:
                raise ValueError(f"{name} must be > 0, got {getattr(self, name)!r}")
        for name in ("gamma", "beta"):
            v = getattr(self, name)
            if not 0 < v < math.pi:
                raise ValueError(f"{name} must lie in (0, pi) rad, got {v!r}")
        for name in ("m_body", "m_wheel", "spring_k"):
            if getattr(self, name) < 0:
                raise ValueError(f"{name} must be >= 0, got {getattr(self, name)!r}")
        for name, (lo, hi, unit) in LIMITS.items():
            v = getattr(self, name)
            if not lo <= v <= hi:
                raise ValueError(
                    f"{name} must lie in {_limit_text(name)} (the limits of "
                    f"rbtools.rover.LIMITS), got {v!r} {unit}"
                )
        if self.m_body + 3 * self.m_wheel < MIN_TOTAL_MASS:
            raise ValueError(
                f"m_body + 3*m_wheel must be >= {MIN_TOTAL_MASS:g} kg (the rover must have "
                f"weight), got {self.m_body + 3 * self.m_wheel!r} kg"
            )

    # -- constructors -------------------------------------------------------------------
    @classmethod
    def paper(cls, **changes) -> Rover:
        """The paper's rover: Table I geometry, 0.50 kg body-payload at D, 0.052 kg per
        wheel-motor unit, g = 9.81 m/s^2, no eccentricity, no spring, and no joint stops
        (``bogie_range=None``, ``rocker_range=None``): the paper's model has none (its
        statics let the bogie take any angle about E), so the reproduction keeps it; its
        printed poses turn the bogie by -13.5 and +12.9 deg (Tables IV-V), well inside
        the +-35 deg stops of ``rovers/*.toml`` and of the MuJoCo model.  Give
        ``bogie_range=`` for a rover whose bogie meets stops."""
        return replace(cls(), **changes)

    @classmethod
    def from_toml(cls, path) -> Rover:
        """The rover described in a rover file (TOML, units in the keys, e.g.
        ``L1_mm = 72.5``): the rover of :func:`rbtools.files.rover.load_rover_file`,
        which also returns the file's ``[friction]`` table (not a rover field).

        The file format lives above the rover (``rbtools.files``, which imports this
        module): its reader is looked up by name when called.

        Raises
        ------
        ValueError
            (:class:`rbtools.files.rover.RoverFileError`) naming the file and the key.
        """
        return importlib.import_module("rbtools.files.rover").read_rover(path)

    def with_(self, **changes) -> Rover:
        """A copy with some fields changed (validated again)."""
        return replace(self, **changes)

    # -- derived quantities -------------------------------------------------------------
    @property
    def weight(self) -> float:
        """Total weight of the half rover W (N)."""
        return (self.m_body + 3 * self.m_wheel) * self.g

    @property
    def geometry(self) -> tuple[float, ...]:
        """(L1, L2, L3, L4, r, gamma, beta), the order of the generated functions."""
        return (self.L1, self.L2, self.L3, self.L4, self.r, self.gamma, self.beta)

    @property
    def bogie_span(self) -> float:
        """Distance p between the axles of wheels A and B (m)."""
        return math.sqrt(self.L1**2 + self.L2**2 - 2 * self.L1 * self.L2 * math.cos(self.gamma))

    @property
    def rocker_span(self) -> float:
        """Distance between hinge E and the axle of wheel C (m)."""
        return math.sqrt(self.L3**2 + self.L4**2 - 2 * self.L3 * self.L4 * math.cos(self.beta))

    def to_dict(self) -> dict:
        return asdict(self)


def h_max(rover: Rover) -> float:
    """Geometric maximum step height (m), Eq. 20: ``p cos(asin(r/p))`` with p the
    distance between the axles of wheels A and B (Fig. 23); the generated ``h_max``
    (``derive/step.py``)."""
    p = rover.bogie_span
    if rover.r >= p:
        raise ValueError(f"r = {rover.r} m must be smaller than the bogie span p = {p:.6g} m")
    return scalar("h_max").call(geom=rover.geometry)[0]

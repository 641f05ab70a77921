"""What the commands read from the command line: the rover of ``--rover`` (with the
spring overrides), its friction and motor, the step height, and the ground under the
wheels (``--h-mm``, ``--alpha-deg``, ``--slope-deg`` or a ``--profile`` file)."""

from __future__ import annotations

import math
from collections.abc import Sequence
from decimal import Decimal
from pathlib import Path

import rbtools as rb
from rbtools.cli.options import HEIGHT_MAX_M, UserError, spelled
from rbtools.files.rover import PAPER_ROVER_FILE, Friction, load_rover_file
from rbtools.pose import WHEELS, Pose
from rbtools.rover import h_max

#: the most vertices of a ``--profile`` file
PROFILE_MAX_POINTS = 100_000


# -- the rover ----------------------------------------------------------------------------
def rover_path(args) -> Path:
    return args.rover if args.rover is not None else PAPER_ROVER_FILE


def load_rover(args) -> tuple[rb.Rover, Friction | None]:
    """The rover (with spring overrides) and friction of the command line."""
    rover, friction = load_rover_file(rover_path(args))
    changes = {}
    if getattr(args, "preload", None) is not None:
        changes["spring_preload"] = args.preload
    if getattr(args, "k", None) is not None:
        changes["spring_k"] = args.k
    return (rover.with_(**changes) if changes else rover), friction


def rover_header(args, rover: rb.Rover) -> str:
    path = rover_path(args)
    spring = (
        f", spring M_k0 = {rover.spring_preload * 1000:g} N*mm, k = {rover.spring_k * 1000:g} "
        "N*mm/rad"
        if rover.spring_preload or rover.spring_k
        else ", no spring"
    )
    return f"rover: {path} (W = {rover.weight:.4f} N{spring})"


def spring_fields(rover: rb.Rover) -> dict:
    """The spring of ``rover`` as :class:`Assumptions` fields."""
    return {
        "spring_preload": rover.spring_preload,
        "spring_k": rover.spring_k,
        "spring_one_sided": rover.spring_one_sided,
    }


def refuse_rover(args, why: str) -> None:
    """Commands that do not use a rover file refuse ``--rover`` instead of ignoring it."""
    if args.rover is not None:
        raise UserError(f"--rover is not accepted by `{args.command}`: {why}")


def static_friction(args, friction: Friction | None) -> float:
    if getattr(args, "friction", None) is not None:
        return args.friction
    if friction is None:
        raise UserError("--friction: the rover file has no [friction] table; give --friction F")
    return friction.static


def gear_motor(args):
    """``(GearMotor, where it comes from)``: the rover file's ``[motor]`` table, else the
    simulation's default (the Pololu 298:1 LP 6V of ``rbtools.dynamics.params``)."""
    from rbtools.dynamics.params import POLOLU_LP6V_298_NAME, GearMotor
    from rbtools.files.rover import load_motor_file

    path = rover_path(args)
    motor = load_motor_file(path)
    if motor is None:
        return GearMotor(), f"default ({POLOLU_LP6V_298_NAME})"
    return motor, f"[motor] of {path}"


def torque_check(args, torques: dict[str, Sequence[float]]) -> tuple[str, dict, dict]:
    """The wheel torques each phase needs against the motor's peak torque (the rover
    file's ``[motor]`` or the default): the text line, the JSON keys, and per phase
    the wheels that need more than the motor gives."""
    motor, where = gear_motor(args)
    peak = motor.peak_torque
    over = {
        ph: [w for w, t in zip(WHEELS, T, strict=True) if abs(t) > peak]
        for ph, T in torques.items()
    }
    need = max((abs(t) for T in torques.values() for t in T), default=0.0)
    text = f"motor: {where}: peak torque {peak:.4g} N*m; the phases need up to {need:.4g} N*m"
    bad = [f"{ph} at {', '.join(ws)}" for ph, ws in over.items() if ws]
    text += "; more than the motor gives: " + "; ".join(bad) if bad else ", within it"
    data = {
        "motor": where,
        "motor_peak_torque_Nm": peak,
        "wheel_torque_max_Nm": need,
        "motor_sufficient": not bad,
    }
    return text, data, over


def torque_text(T: Sequence[float]) -> str:
    return ", ".join(f"{v:.4f}" for v in T)


def step_height(args, rover: rb.Rover) -> float:
    """The step height (m): the option's, at most h_max of Eq. 20, or r by default."""
    H = rover.r if args.step_height is None else args.step_height
    hm = h_max(rover)
    if H > hm:
        opt = spelled(args, "step_height", "--step-height-mm")
        if args.step_height is None:
            given = f"the default step (the wheel radius r = {H * 1000:g} mm)"
        else:
            given = f"a step of {H:g} m" if opt.endswith("-m") else f"a step of {H * 1000:g} mm"
        raise UserError(
            f"{opt}: {given} is above the geometric limit h_max = {hm * 1000:.6g} mm of "
            "this rover (Eq. 20: the highest step its bogie can climb)"
        )
    return H


def step_height_kwarg(args, rover: rb.Rover) -> float | None:
    """``step_height=`` for the library: checked, ``None`` (its default r) if not given."""
    H = step_height(args, rover)
    return None if args.step_height is None else H


# -- the ground ---------------------------------------------------------------------------
def ground_pose(args, rover: rb.Rover) -> Pose:
    """The pose on the ground of the options (flat ground by default)."""
    if args.profile is not None:
        no_ground_besides_profile(args)
        x = 0.0 if args.x is None else args.x
        return rb.pose_on_profile(rover, read_profile(args.profile), x)
    if args.x is not None:
        raise UserError("--x-mm needs --profile FILE (the abscissa of wheel A on it)")
    if args.slope is not None:
        if args.h is not None or args.alpha is not None:
            h_opt = spelled(args, "h", "--h-mm")
            raise UserError(f"--slope-deg cannot be combined with {h_opt} or --alpha-deg")
        return rb.pose_on_profile(rover, rb.Profile.slope(args.slope), 0.0)
    h = tuple(args.h) if args.h is not None else (0.0, 0.0, 0.0)
    alpha = tuple(args.alpha) if args.alpha is not None else (0.0, 0.0, 0.0)
    return rb.solve_pose(rover, h, alpha)


def no_ground_besides_profile(args) -> None:
    if args.slope is not None or args.h is not None or args.alpha is not None:
        h_opt = spelled(args, "h", "--h-mm")
        raise UserError(f"--profile cannot be combined with {h_opt}, --alpha-deg or --slope-deg")


def _is_float(text: str) -> bool:
    try:
        float(text)
    except ValueError:
        return False
    return True


def _profile_text(path: Path) -> str:
    opt = "--profile"
    try:
        return path.read_bytes().decode("utf-8")
    except IsADirectoryError:
        raise UserError(f"{opt} {path} is a directory; give a CSV file") from None
    except UnicodeDecodeError as exc:
        raise UserError(f"{opt} {path}: not a UTF-8 text file ({exc.reason})") from None
    except OSError as exc:
        raise UserError(f"{opt} {path}: {exc.strerror or exc}") from None


def read_profile(path: Path) -> rb.Profile:
    """The ground profile of a ``--profile`` CSV file: one vertex ``x, z`` (mm) a line,
    x non-decreasing (two equal x make a vertical step); blank lines and ``#`` comments
    skipped, and a first line of column names (``x_mm, z_mm``) allowed.  A bad file is
    a :class:`UserError` naming the file and the line."""
    opt = "--profile"
    text = _profile_text(path)
    lim = HEIGHT_MAX_M * 1e3
    xs: list[float] = []
    zs: list[float] = []
    seen_data = False
    for n, raw in enumerate(text.splitlines(), start=1):
        line = raw.split("#", 1)[0].strip()
        if not line:
            continue
        fields = [c.strip() for c in line.split(",")]
        where = f"{opt} {path} line {n}"
        if len(fields) != 2:
            raise UserError(
                f"{where}: expected two numbers 'x, z' in mm, got {len(fields)} field(s): "
                f"{raw.strip()[:60]!r}"
            )
        try:
            x, z = (float(c) for c in fields)
        except ValueError:
            if not seen_data and all(c and not _is_float(c) for c in fields):
                seen_data = True  # a first line of column names
                continue
            raise UserError(
                f"{where}: {raw.strip()[:60]!r} is not two numbers 'x, z' in mm"
            ) from None
        seen_data = True
        for name, v in (("x", x), ("z", z)):
            if not math.isfinite(v) or abs(v) > lim:
                raise UserError(
                    f"{where}: {name} = {v:g} mm is out of range: must be finite, |{name}| "
                    f"<= {lim:g} mm"
                )
        if xs and x < xs[-1]:
            raise UserError(
                f"{where}: x = {x:g} mm is below the previous vertex's {xs[-1]:g} mm (x must "
                "not decrease)"
            )
        if len(xs) >= PROFILE_MAX_POINTS:
            raise UserError(f"{where}: more than {PROFILE_MAX_POINTS} vertices")
        xs.append(x)
        zs.append(z)
    if len(xs) < 2:
        raise UserError(f"{opt} {path}: needs at least two vertices 'x, z' (mm), got {len(xs)}")
    return rb.Profile(
        tuple(float(Decimal(repr(v)).scaleb(-3)) for v in xs),
        tuple(float(Decimal(repr(v)).scaleb(-3)) for v in zs),
    )

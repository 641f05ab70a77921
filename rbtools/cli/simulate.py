"""``simulate``: the six-wheel rover driven into a step in MuJoCo (Section 6, Figs.
27-34); MuJoCo and the dynamics imported only when it runs."""

from __future__ import annotations

import math
from pathlib import Path

import numpy as np

import rbtools as rb
from rbtools.assumptions import Assumptions
from rbtools.cli.inputs import gear_motor, load_rover, rover_header, step_height_kwarg
from rbtools.cli.options import (
    DURATION_MAX_S,
    DURATION_MIN_S,
    FRICTION,
    Number,
    UserError,
    direction_option,
    spelled,
    spring_options,
    step_height_option,
)
from rbtools.cli.output import check_output_file, emit, progress, table


# -- the parser ---------------------------------------------------------------------------
def add_parser(subparsers, name: str, **kw):
    """Add the subcommand ``simulate`` (``kw``: its parents and help)."""
    p = subparsers.add_parser(
        name,
        description="Run the MuJoCo model of the full rover with the given wheels against "
        "a step (of height r unless --step-height-mm) and classify the run (climbed; or "
        "stuck with the motors stalled, at their peak torque with the wheels standing, or "
        "with the wheels slipping). Friction and spring from the rover file unless given "
        "here; the wheel motors from its [motor] table (default: the Pololu 298:1 LP 6V).",
        **kw,
    )
    spring_options(p)
    g = p.add_argument_group("scenario")
    g.add_argument(
        "--start",
        choices=("front", "middle", "rear"),
        default="front",
        help="which wheels are against the step at t = 0 (default front)",
    )
    g.add_argument(
        "--friction",
        type=FRICTION,
        nargs=2,
        metavar=("STATIC", "DYNAMIC"),
        default=None,
        help="static and dynamic friction coefficients (dimensionless; default: the "
        "rover file's [friction])",
    )
    g.add_argument(
        "--duration-s",
        type=Number(DURATION_MIN_S, DURATION_MAX_S, "s", what="a duration"),
        metavar="T",
        default=None,
        help=f"simulated time in s (at most {DURATION_MAX_S:g}; default: the speed ramp "
        "plus 5 r of travel)",
    )
    direction_option(g, "bogie forward (default, the paper's case) or rocker forward")
    step_height_option(g, "step height in mm (default: the wheel radius r, the paper's case)")
    g.add_argument(
        "--csv",
        type=Path,
        metavar="FILE",
        default=None,
        help="write the time series (t in s, x in mm, normal forces in N) to FILE",
    )
    p.set_defaults(func=cmd_simulate)
    return p


# -- checks and MuJoCo --------------------------------------------------------------------
def _friction(args, friction) -> tuple[float, float]:
    """(static, dynamic): --friction's, else the rover file's."""
    if args.friction is not None:
        fr = tuple(args.friction)
        if fr[1] > fr[0]:
            raise UserError(f"--friction: DYNAMIC = {fr[1]} must not exceed STATIC = {fr[0]}")
        return fr
    if friction is not None:
        return (friction.static, friction.dynamic)
    raise UserError(
        "--friction: the rover file has no [friction] table; give --friction STATIC DYNAMIC"
    )


def _dynamics_params(**changes):
    """``DynamicsParams`` with ``changes`` (MuJoCo's model; imported only here)."""
    from rbtools.dynamics.params import DynamicsParams

    return DynamicsParams(**changes)


def _check_duration(args, rover: rb.Rover) -> None:
    """The simulated time, given or by default, at most :data:`DURATION_MAX_S`."""
    if args.duration_s is not None:
        return
    from rbtools.dynamics.params import DynamicsParams

    p = DynamicsParams()
    T = p.drive_delay + p.speed / p.acceleration + 5.0 * rover.r / p.speed  # its default
    if T > DURATION_MAX_S:
        raise UserError(
            f"--duration-s: the default simulated time for this rover (the speed ramp plus "
            f"5 r of travel) is {T:.6g} s, above the limit {DURATION_MAX_S:g} s; give "
            "--duration-s"
        )


class _mujoco_warnings:
    """Collect MuJoCo's warnings (printed on stderr by its C code otherwise) into a
    list for the duration of a run; without MuJoCo, an empty list."""

    def __enter__(self) -> list[str]:
        self.warned: list[str] = []
        try:
            import mujoco
        except ImportError:
            self.mj = None
            return self.warned
        self.mj = mujoco
        self.previous = mujoco.get_mju_user_warning()
        mujoco.set_mju_user_warning(lambda msg: self.warned.append(" ".join(str(msg).split())))
        return self.warned

    def __exit__(self, *exc) -> None:
        if self.mj is not None:
            self.mj.set_mju_user_warning(self.previous)


def _check_finite_run(res) -> None:
    """A run whose state became NaN or infinite (MuJoCo unstable) is an error, not an
    answer."""
    for name, v in (("x", res.x), ("t", res.t), ("normal forces", res.normal_forces)):
        if not np.isfinite(np.asarray(v, dtype=float)).all():
            raise UserError(
                f"the simulation became unstable ({name} not finite): MuJoCo cannot "
                "integrate this rover and friction; check the rover file and --friction"
            )


def _run(args, rover: rb.Rover, fr: tuple[float, float], H: float | None, motor):
    """rbtools.simulate with the options; MuJoCo's instability is a UserError."""
    prog = progress(args, 1000, f"simulate {args.start}")
    try:
        with prog, _mujoco_warnings() as warned:
            res = rb.simulate(
                rover,
                start=args.start,
                friction=fr,
                duration=args.duration_s,
                direction=args.direction,
                params=None if H is None else _dynamics_params(step_height=H),
                motor=motor,
                progress=lambda t, T, **_: prog.set(
                    round(1000 * t / T) if T else 0, f"t = {t:.2f} s"
                ),
            )
    except ImportError as exc:
        raise UserError(str(exc)) from None
    if warned:  # MuJoCo resets an unstable state and carries on: not an answer
        preload = spelled(args, "preload", "--preload-nmm")
        k = spelled(args, "k", "--k-nmm-per-rad")
        raise UserError(
            f"the simulation became unstable (MuJoCo: {warned[0]}): it cannot integrate "
            f"this rover, spring and friction; check the rover file, {preload}, {k} and "
            "--friction"
        )
    _check_finite_run(res)
    return res


def _write_csv(path: Path, res, nf) -> None:
    import csv

    with open(path, "w", newline="") as fh:
        wr = csv.writer(fh)
        wr.writerow(["t_s", "x_mm", *(f"N_{w}_N" for w in res.wheels)])
        for k in range(len(res.t)):
            wr.writerow([f"{res.t[k]:.4f}", f"{res.x[k] * 1000:.4f}"] + [f"{v:.5f}" for v in nf[k]])


# -- the command --------------------------------------------------------------------------
def cmd_simulate(args) -> int:
    rover, friction = load_rover(args)
    fr = _friction(args, friction)
    _check_duration(args, rover)
    H = step_height_kwarg(args, rover)  # checked before the work
    motor, motor_from = gear_motor(args)
    if args.csv is not None:
        check_output_file("--csv", args.csv)  # before the work, not after it
    res = _run(args, rover, fr, H, motor)
    a = Assumptions(
        direction=args.direction,
        step_height=float(res.meta.get("step_height_m", rover.r)),
        friction=fr[0],
        dynamic_friction=fr[1],
        spring_preload=res.spring_preload,
        spring_k=res.spring_k,
        spring_one_sided=rover.spring_one_sided,
    )
    nf = np.asarray(res.normal_forces)
    rows = [
        (w, float(nf[:, i].mean()), float(nf[:, i].min()), float(nf[:, i].max()))
        for i, w in enumerate(res.wheels)
    ]
    t_up = getattr(res, "t_climbed", math.nan)
    lines = [
        rover_header(args, rover),
        a.describe(),
        f"start: the {args.start} wheels against the step",
        f"outcome: {res.outcome} (climbed: {'yes' if res.climbed else 'no'}"
        + (f", at t = {t_up:.2f} s" if res.climbed and math.isfinite(t_up) else "")
        + ")",
        f"forward travel {float(res.x[-1]) * 1000:.1f} mm in {float(res.t[-1]):.2f} s "
        f"simulated; real-time factor {res.real_time_factor:.2f}",
        table(("wheel", "mean normal (N)", "min (N)", "max (N)"), rows),
        f"motor: {motor_from}: peak torque {res.motor_peak_torque:.4g} N*m; at the end "
        f"(mean over the last {res.summary()['end_window_s']:g} s):",
        table(
            ("wheel", "speed (rad/s)", "torque (N*m)", "current (A)", "state"),
            [
                (
                    w,
                    float(res.end_wheel_speed[i]),
                    float(res.end_torque[i]),
                    float(res.end_current[i]),
                    res.wheel_states[i],
                )
                for i, w in enumerate(res.wheels)
            ],
            4,
        ),
    ]
    if args.csv is not None:
        _write_csv(args.csv, res, nf)
        lines.append(f"time series written to {args.csv}")
    data = {
        "climbed": bool(res.climbed),
        "outcome": res.outcome,
        "t_climbed_s": t_up if math.isfinite(t_up) else None,
        "start": args.start,
        "direction": args.direction,
        "step_height_mm": a.step_height * 1000,
        "friction": list(fr),
        "spring_preload_Nmm": rover.spring_preload * 1000,
        "duration_s": float(res.t[-1]),
        "final_x_mm": float(res.x[-1]) * 1000,
        "real_time_factor": float(res.real_time_factor),
        "wheels": list(res.wheels),
        "normal_force_mean_N": [r[1] for r in rows],
        "motor": motor_from,
        "motor_peak_torque_Nm": float(res.motor_peak_torque),
        "end_window_s": res.summary()["end_window_s"],
        "wheel_states": list(res.wheel_states),
        "end_wheel_speed_rad_per_s": [float(v) for v in res.end_wheel_speed],
        "end_motor_torque_Nm": [float(v) for v in res.end_torque],
        "end_motor_current_A": [float(v) for v in res.end_current],
    }
    emit(args, data, "\n".join(lines), a)
    return 0

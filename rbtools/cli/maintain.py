"""The rover file and the project's own checks: ``rover`` (a rover file's parameters),
``reproduce`` (the reproduction report) and ``derive-check`` (is generated/ fresh?)."""

from __future__ import annotations

import math
import sys
from pathlib import Path

import rbtools as rb
from rbtools import assumptions as asm
from rbtools.assumptions import Assumptions
from rbtools.cli.inputs import load_rover, refuse_rover, rover_header, rover_path, spring_fields
from rbtools.cli.options import UserError
from rbtools.cli.output import EXIT_STALE, check_output_dir, dumps, emit, table
from rbtools.rover import h_max


# -- the parsers --------------------------------------------------------------------------
def _add_rover(sub, name: str, **kw):
    p = sub.add_parser(
        name,
        description="Read a rover file and print its parameters, e.g. to check a new file.",
        **kw,
    )
    p.set_defaults(func=cmd_rover)
    return p


def _add_reproduce(sub, name: str, **kw):
    p = sub.add_parser(
        name,
        description="Regenerate the reproduction report: every table and figure of the "
        "paper the project covers, the paper's value beside ours. Uses the built-in "
        "paper rover (rovers/paper.toml, shipped with rbtools; --rover is refused).",
        **kw,
    )
    p.add_argument("--out", type=Path, default=Path("reports"), help="output folder")
    p.add_argument("--dynamics", action="store_true", help="include the MuJoCo scenarios")
    p.set_defaults(func=cmd_reproduce)
    return p


def _add_derive_check(sub, name: str, **kw):
    p = sub.add_parser(
        name,
        description="Compare generated/manifest.json with the hash of derive/*.py and of "
        "every artifact, without SymPy. Exit status 0 fresh, 1 stale.",
        **kw,
    )
    p.set_defaults(func=cmd_derive_check)
    return p


_ADD = {"rover": _add_rover, "reproduce": _add_reproduce, "derive-check": _add_derive_check}


def add_parser(subparsers, name: str, **kw):
    """Add the subcommand ``name`` of this module (``kw``: its parents and help)."""
    return _ADD[name](subparsers, name, **kw)


# -- rover --------------------------------------------------------------------------------
#: the keys of ``rover --json`` (the rover file's SI spellings): every one says its unit
_ROVER_KEYS = {
    "L1": "L1_m",
    "L2": "L2_m",
    "L3": "L3_m",
    "L4": "L4_m",
    "r": "r_m",
    "gamma": "gamma_rad",
    "beta": "beta_rad",
    "m_body": "m_body_kg",
    "m_wheel": "m_wheel_kg",
    "g": "g_m_per_s2",
    "e": "e_m",
    "spring_k": "spring_k_Nm_per_rad",
    "spring_preload": "spring_preload_Nm",
    "spring_one_sided": "spring_one_sided",
    "bogie_range": "bogie_range_rad",
    "rocker_range": "rocker_range_rad",
}


def _range_rows(rover: rb.Rover) -> list[tuple]:
    """The rover's joint stops (``[limits]``, deg from the flat pose), "none" without."""
    rows = []
    for name, what in (
        ("bogie_range", "bogie stops (psi - psi0)"),
        ("rocker_range", "rocker stops"),
    ):
        rng = getattr(rover, name)
        text = "none" if rng is None else ", ".join(f"{math.degrees(v):+.6g}" for v in rng)
        rows.append((what, text, "" if rng is None else "deg"))
    return rows


def _flat_ground(args, rover: rb.Rover):
    """The flat-ground pose and reactions (the defaults of ``loads``), or an error naming
    the file: a rover must stand on flat ground, its loop closed (``loads`` without
    ``--h-mm`` and the spring's reference psi0 need it) and every wheel pressed."""
    try:
        pose = rb.flat_pose(rover)
    except ValueError as exc:
        raise UserError(
            f"{rover_path(args)}: the rover cannot stand on flat ground (the loop of "
            f"Eqs. 4-7 does not close: {exc}); check [geometry] L1..L4, gamma and beta "
            "(`loads --h-mm HA HB HC` still solves the grounds where it closes)"
        ) from None
    try:
        R = rb.static_reactions(rover, pose)
    except ValueError as exc:
        raise UserError(
            f"{rover_path(args)}: the rover cannot stand on flat ground ({exc}, mass model "
            f"{asm.MASS_MODEL}, line {asm.LINE}); check the geometry, [mass] e and the "
            "[spring] (`loads --allow-liftoff` shows the raw solution)"
        ) from None
    return pose, R


def cmd_rover(args) -> int:
    rover, friction = load_rover(args)
    flat, R = _flat_ground(args, rover)
    rows = [
        ("L1 (bogie A-E)", rover.L1 * 1000, "mm"),
        ("L2 (bogie E-B)", rover.L2 * 1000, "mm"),
        ("L3 (rocker C-D)", rover.L3 * 1000, "mm"),
        ("L4 (rocker E-D)", rover.L4 * 1000, "mm"),
        ("r (wheel radius)", rover.r * 1000, "mm"),
        ("gamma (bogie angle)", math.degrees(rover.gamma), "deg"),
        ("beta (rocker angle)", math.degrees(rover.beta), "deg"),
        ("m_body", rover.m_body, "kg"),
        ("m_wheel", rover.m_wheel, "kg"),
        ("g", rover.g, "m/s^2"),
        ("e (eccentricity)", rover.e * 1000, "mm"),
        ("spring preload M_k0", rover.spring_preload * 1000, "N*mm"),
        ("spring stiffness k", rover.spring_k * 1000, "N*mm/rad"),
        ("spring one-sided", rover.spring_one_sided, ""),
        *_range_rows(rover),
        ("weight W (half rover)", rover.weight, "N"),
        ("bogie span p", rover.bogie_span * 1000, "mm"),
        ("h_max (Eq. 20)", h_max(rover) * 1000, "mm"),
        ("psi0 (flat ground)", math.degrees(flat.psi), "deg"),
        *((f"R_{w}Z on flat ground", R.vertical[i], "N") for i, w in enumerate("ABC")),
    ]
    if friction is not None:
        rows += [
            ("friction static", friction.static, "-"),
            ("friction dynamic", friction.dynamic, "-"),
        ]
    # what the other commands assume with this file unless told otherwise
    a = Assumptions(
        mass_model=asm.MASS_MODEL,
        line=asm.LINE,
        direction=asm.DIRECTION,
        step_height=rover.r,
        friction=None if friction is None else friction.static,
        dynamic_friction=None if friction is None else friction.dynamic,
        weight=rover.weight,
        drive_rule=asm.DRIVE_RULE,
        **spring_fields(rover),
    )
    data = {
        "rover": {_ROVER_KEYS[k]: v for k, v in rover.to_dict().items()},
        "weight_N": rover.weight,
        "bogie_span_mm": rover.bogie_span * 1000,
        "h_max_mm": h_max(rover) * 1000,
        "psi0_deg": math.degrees(flat.psi),
        "flat_vertical_N": list(R.vertical),
    }
    data["friction"] = friction._asdict() if friction is not None else None
    text = "\n".join(
        [
            rover_header(args, rover),
            a.describe() + " (the defaults of the other commands with this file)",
            table(("parameter", "value", "unit"), rows),
        ]
    )
    emit(args, data, text, a)
    return 0


# -- reproduce and derive-check -----------------------------------------------------------
#: ``reproduce``: each table of the report states its own assumptions
_REPORT_ASSUMPTIONS = "the paper's readings, stated with each table of the report"


def cmd_reproduce(args) -> int:
    from rbtools.report.__main__ import outcome, outcome_text, write_report

    refuse_rover(args, "the report compares the paper's rover (Table I) with the paper")
    check_output_dir("--out", args.out)
    rep = write_report(args.out, args.dynamics, verbose=not args.quiet)
    data = {**outcome(rep), "assumptions": {"per_table": _REPORT_ASSUMPTIONS}}
    if args.json:
        print(dumps(data))
    else:
        print(outcome_text(rep))
        print(f"assumptions: {_REPORT_ASSUMPTIONS} (rover rovers/paper.toml, Table I)")
    for problem in rep.problems():
        print(f"error: {problem}", file=sys.stderr)
    return rep.status


def cmd_derive_check(args) -> int:
    from rbtools.kernels import freshness

    refuse_rover(args, "it checks generated/, which does not depend on a rover")
    try:
        f = freshness.check_generated(freshness.DERIVE_DIR, freshness.GENERATED_DIR)
    except FileNotFoundError as exc:
        raise UserError(str(exc)) from None
    data = {
        "fresh": f.fresh,
        "source_hash": f.source_hash,
        "recorded_hash": f.recorded_hash,
        "changed_sources": list(f.changed_sources),
        "bad_artifacts": list(f.bad_artifacts),
    }
    a = Assumptions()
    text = f.message() + "\n" + a.describe() + " (generated/ does not depend on a rover)"
    emit(args, data, text, a)
    return 0 if f.fresh else EXIT_STALE

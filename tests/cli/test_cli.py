"""The ``rbtools`` command line: answers agree with the library, errors are one line."""

import dataclasses
import inspect
import json
import math
import shutil
import subprocess
import sys
from importlib.metadata import entry_points

import pytest

import rbtools as rb
from rbtools import assumptions as asm
from rbtools import cli
from rbtools.files.rover import PAPER_ROVER_FILE, Friction, dump_rover
from rbtools.kernels import freshness
from rbtools.statics import reactions_on_slope, slope_limits


def run(capsys, *argv):
    code = cli.main(list(argv))
    out, err = capsys.readouterr()
    return code, out, err


def run_json(capsys, *argv):
    code, out, err = run(capsys, *argv, "--json", "--quiet")
    assert code == 0, err
    return json.loads(out)


def test_console_script_is_declared():
    eps = entry_points(group="console_scripts")
    assert [e.value for e in eps if e.name == "rbtools"] == ["rbtools.cli:main"]


def subcommands():
    parser = cli.build_parser()
    action = next(a for a in parser._actions if a.dest == "command")
    return sorted(action.choices)


@pytest.mark.parametrize("cmd", subcommands())
def test_every_subcommand_has_help_and_the_rover_option(capsys, cmd):
    with pytest.raises(SystemExit) as ei:
        cli.main([cmd, "--help"])
    assert ei.value.code == 0
    out = capsys.readouterr().out
    assert "--rover FILE" in out and "--json" in out


def _choices(parser) -> dict:
    return next(a for a in parser._actions if a.dest == "command").choices


@pytest.mark.parametrize("cmd", subcommands())
def test_the_parser_of_one_command_is_the_full_parsers(cmd):
    """main builds the options of the command it runs only (build_parser(only=...)): the
    same help, options and defaults as the parser of every command."""
    full, lazy = cli.build_parser(), cli.build_parser(only={cmd})
    assert lazy.format_help() == full.format_help()
    a, b = _choices(lazy)[cmd], _choices(full)[cmd]
    assert a.format_help() == b.format_help()
    assert [(x.dest, x.option_strings, x.default) for x in a._actions] == [
        (x.dest, x.option_strings, x.default) for x in b._actions
    ]
    assert set(cli.COMMANDS) == set(_choices(full))


def test_a_command_imports_only_its_module():
    """``import rbtools.cli`` loads the shared options and output only; a command adds
    what it reads (rbtools.cli.inputs) and its own module (rbtools.cli.COMMANDS)."""
    code = (
        "import json, sys, rbtools.cli as c\n"
        "def mods(): return sorted(m for m in sys.modules if m.startswith('rbtools.cli.'))\n"
        "first = mods(); c.main(['rover', '--quiet']); print(json.dumps([first, mods()]))"
    )
    out = subprocess.run([sys.executable, "-c", code], capture_output=True, text=True, check=True)
    first, after = json.loads(out.stdout.splitlines()[-1])
    assert first == ["rbtools.cli.options", "rbtools.cli.output"]
    assert set(after) - set(first) == {"rbtools.cli.inputs", "rbtools.cli.maintain"}


def test_numeric_options_state_their_unit():
    """Every option taking numbers says its unit in its name or its help."""
    units = ("mm", "deg", " N", "N*m", "in s ", "coefficient", "dimensionless", "-m ")
    parser = cli.build_parser()
    sub = next(a for a in parser._actions if a.dest == "command")
    checked = 0
    for name, p in sub.choices.items():
        for a in p._actions:
            if isinstance(a.type, cli.Number) or a.type is cli.finite:
                text = " ".join(a.option_strings) + " " + (a.help or "")
                assert any(u in text for u in units), f"{name} {a.option_strings}: no unit"
                checked += 1
    assert checked >= 8


def test_pose_matches_solve_pose(capsys):
    d = run_json(capsys, "pose", "--h-mm", "0", "0", "33")
    pose = rb.solve_pose(rb.Rover.paper(), (0, 0, 0.033))
    for k, v in pose.degrees().items():
        assert d[f"{k}_deg"] == pytest.approx(v, abs=1e-12)
    assert d["E_mm"] == pytest.approx([c * 1000 for c in pose.E])


def test_pose_table_output(capsys):
    code, out, _ = run(capsys, "pose")
    assert code == 0
    assert "theta1" in out and "45.000" in out and "deg" in out
    assert "rovers/paper.toml" in out


def test_loads_matches_static_reactions(capsys):
    d = run_json(capsys, "loads", "--h-mm", "0", "33", "33", "--mass-model", "body")
    rover = rb.Rover.paper()
    R = rb.static_reactions(rover, rb.solve_pose(rover, (0, 0.033, 0.033)), mass_model="body")
    assert d["vertical_N"] == pytest.approx(list(R.vertical), abs=1e-12)
    assert sum(d["vertical_N"]) == pytest.approx(rover.weight)


def test_loads_slope_and_line(capsys):
    d = run_json(capsys, "loads", "--slope-deg", "20", "--line", "contact")
    R = reactions_on_slope(rb.Rover.paper(), math.radians(20), "wheels", "contact")
    assert d["normal_N"] == pytest.approx(list(R.normal), abs=1e-12)


def test_spring_options_override_the_rover_file(capsys):
    d = run_json(capsys, "loads", "--preload-nmm", "10", "--k-nmm-per-rad", "20")
    rover = rb.Rover.paper(spring_preload=0.010, spring_k=0.020)
    R = rb.static_reactions(rover, rb.solve_pose(rover, (0, 0, 0)))
    assert d["spring_moment_Nmm"] == pytest.approx(10.0)
    assert d["vertical_N"] == pytest.approx(list(R.vertical), abs=1e-12)
    plain = run_json(capsys, "loads")
    assert plain["vertical_N"][0] > d["vertical_N"][0]  # the preload unloads A


def test_rover_option_reads_a_users_file(capsys, tmp_path):
    mine = rb.Rover.paper(L3=0.14, m_body=0.8, spring_preload=0.005)
    path = tmp_path / "mine.toml"
    path.write_text(dump_rover(mine, Friction(0.8, 0.7)))
    d = run_json(capsys, "loads", "--rover", str(path))
    R = rb.static_reactions(mine, rb.solve_pose(mine, (0, 0, 0)))
    assert d["vertical_N"] == pytest.approx(list(R.vertical), abs=1e-12)
    shown = run_json(capsys, "rover", "--rover", str(path))
    assert shown["rover"]["L3_m"] == 0.14 and shown["friction"]["static"] == 0.8


def test_slope_sweep_progress_goes_to_stderr(capsys):
    code, out, err = run(capsys, "loads", "--sweep-slope-deg", "-20", "20", "5", "--json")
    assert code == 0
    d = json.loads(out)  # stdout is clean JSON
    assert [p["slope_deg"] for p in d["sweep"]] == [-20, -10, 0, 10, 20]
    assert "slope sweep" in err and "5/5" in err
    lo, hi = (math.degrees(v) for v in slope_limits(rb.Rover.paper()))
    assert d["slope_limits_deg"] == pytest.approx([lo, hi])


def test_climb_matches_against_step(capsys):
    d = run_json(capsys, "climb", "--drive-n", "0", "0.4", "0.6", "--friction", "0.9")
    rover = rb.Rover.paper()
    assert [p["pressed"] for p in d["phases"]] == ["A", "B", "C"]
    for p in d["phases"]:
        c = rb.against_step(rover, p["pressed"], (0, 0.4, 0.6), 0.9)
        assert p["vertical_N"] == pytest.approx(list(c.vertical), abs=1e-12)
        assert p["push_N"] == pytest.approx(c.push, abs=1e-12)
        assert p["margins_N"] == pytest.approx(c.margins, abs=1e-12)
        assert p["feasible"] == c.feasible
    assert d["feasible"] == all(p["feasible"] for p in d["phases"])


def test_climb_uses_the_rover_files_static_friction(capsys):
    d = run_json(capsys, "climb", "--phase", "A")
    assert d["friction"] == 0.55 and len(d["phases"]) == 1
    c = rb.against_step(rb.Rover.paper(), "A", (0.5, 0.5, 0.5), 0.55)
    assert d["phases"][0]["min_margin_N"] == pytest.approx(c.min_margin)


def test_climb_rocker_forward_order(capsys):
    d = run_json(capsys, "climb", "--direction", "rocker_forward", "--friction", "1")
    assert [p["pressed"] for p in d["phases"]] == ["C", "B", "A"]


def test_climb_too_high_step_reports_unreachable_phases(capsys):
    """A step the bogie cannot climb (above h_max, Eq. 20) is refused naming h_max;
    below it, a phase whose pose does not exist is reported, not an error."""
    code, out, err = run(capsys, "climb", "--step-height-mm", "120")
    assert code == 2 and out == "" and "h_max = 97.07" in err and "--step-height-mm" in err
    d = run_json(capsys, "climb", "--step-height-mm", "97")
    assert [p["reachable"] for p in d["phases"]] == [True, True, False]
    assert "step_height" in d["phases"][2]["reason"] and d["feasible"] is False


def test_climb_without_friction_names_the_option(capsys, tmp_path):
    path = tmp_path / "nofriction.toml"
    path.write_text(dump_rover(rb.Rover.paper()))
    code, out, err = run(capsys, "climb", "--rover", str(path))
    assert code == 2 and "--friction" in err and out == ""


def test_climb_reports_the_wheel_torque_and_checks_the_motor(capsys, tmp_path):
    """Each phase's drive torque per wheel is its tangential force times r
    (wheel_torque_Nm); it is compared with the motor's peak torque, the default
    Pololu's 0.1962 N*m or the rover file's [motor] (40 N*mm: phases flagged)."""
    r = rb.Rover.paper().r
    d = run_json(capsys, "climb", "--drive-n", "1", "1", "1", "--friction", "0.75")
    for p in d["phases"]:
        assert p["wheel_torque_Nm"] == pytest.approx([t * r for t in p["tangential_N"]], rel=1e-14)
        assert p["wheel_torque_over_motor"] == []
    assert d["motor_peak_torque_Nm"] == pytest.approx(0.1962) and d["motor_sufficient"]
    assert d["motor"].startswith("default (Pololu")
    need = max(abs(t) for p in d["phases"] for t in p["wheel_torque_Nm"])
    assert d["wheel_torque_max_Nm"] == pytest.approx(need) and 0.04 < need < 0.1962
    path = tmp_path / "weak.toml"
    path.write_text(dump_rover(rb.Rover.paper(), Friction(0.75, 0.7)) + WEAK_MOTOR)
    w = run_json(capsys, "climb", "--rover", str(path), "--drive-n", "1", "1", "1")
    assert not w["motor_sufficient"] and w["motor_peak_torque_Nm"] == pytest.approx(0.04)
    for p, q in zip(w["phases"], d["phases"], strict=True):
        assert p["wheel_torque_Nm"] == q["wheel_torque_Nm"]
        assert p["wheel_torque_over_motor"] == [
            x for x, t in zip("ABC", p["wheel_torque_Nm"], strict=True) if abs(t) > 0.04
        ]
    assert w["phases"][0]["wheel_torque_over_motor"] == ["A"]  # the pressed wheel
    code, out, _ = run(capsys, "climb", "--rover", str(path), "--drive-n", "1", "1", "1")
    assert (
        "torque T_A, T_B, T_C (N*m)" in out and "more than the motor gives: A pressed at A" in out
    )


def test_min_preload_and_optimise_report_the_wheel_torque(capsys):
    """min-preload: the drives of the wheels on the ground and the pressed wheel's face
    friction times r; optimise: each phase replayed with the optimal preload and drives
    (against_step gives the same margins and tangential forces)."""
    rover = rb.Rover.paper()
    d = run_json(capsys, "min-preload", "--friction", "0.55")
    sol = rb.min_preload_solution(rover, 0.55)
    want = [sol.face_friction_needed * rover.r, sol.drives[1] * rover.r, sol.drives[2] * rover.r]
    assert d["wheel_torque_Nm"] == pytest.approx(want, rel=1e-14)
    assert d["wheel_torque_over_motor"] == [] and d["motor_sufficient"]
    a = run_json(capsys, "min-preload", "--friction", "0.55", "--all-rules")
    assert all(len(x["wheel_torque_Nm"]) == 3 for x in a["rules"] if x["preload_Nmm"] is not None)
    o = run_json(capsys, "optimise", "--friction", "0.7", "--max-disparity", "0.3")
    opt = rb.optimise_preload(rover, 0.7, max_disparity=0.3)
    for phase, drives in opt.drives.items():
        c = rb.against_step(rover.with_(spring_preload=opt.preload), phase[0], drives, 0.7)
        assert c.margins == pytest.approx(opt.margins[phase], abs=1e-9)
        assert o["wheel_torque_Nm"][phase] == pytest.approx(list(c.wheel_torque), abs=1e-12)
    assert o["wheel_torque_over_motor"] == {ph: [] for ph in opt.drives}
    assert o["motor_peak_torque_Nm"] == pytest.approx(0.1962)


@pytest.mark.parametrize(
    "argv,names",
    [
        (["pose", "--h-mm", "0", "0", "nan"], "--h-mm"),
        (["pose", "--h-mm", "0", "0"], "--h-mm"),
        (["pose", "--alpha-deg", "0", "0", "100"], "--alpha-deg"),
        (["pose", "--slope-deg", "95"], "--slope-deg"),
        (["pose", "--slope-deg", "5", "--h-mm", "0", "0", "0"], "--slope-deg"),
        (["loads", "--h-mm", "0", "0", "300"], "wheel C unreachable"),
        (["loads", "--mass-model", "payload"], "--mass-model"),
        (["loads", "--sweep-slope-deg", "-10", "10", "2.5"], "--sweep-slope-deg"),
        (["loads", "--k-nmm-per-rad", "-1"], "--k-nmm-per-rad"),
        (["climb", "--step-height-mm", "0"], "--step-height-mm"),
        (["climb", "--friction", "abc"], "--friction"),
        (["climb", "--drive-n", "1", "inf", "1"], "--drive-n"),
        (["pose", "--rover", "/nonexistent/rover.toml"], "/nonexistent/rover.toml"),
        (["frobnicate"], "frobnicate"),
    ],
)
def test_bad_input_gives_one_line_naming_the_parameter(capsys, argv, names):
    try:
        code = cli.main(argv)
    except SystemExit as exc:  # argparse errors
        code = exc.code
    out, err = capsys.readouterr()
    assert code == cli.EXIT_USER_ERROR
    assert names in err
    assert len(err.strip().splitlines()) == 1, err
    assert "Traceback" not in err and out == ""


def test_bad_rover_file_names_the_key(capsys, tmp_path):
    path = tmp_path / "bad.toml"
    path.write_text(PAPER_ROVER_FILE.read_text().replace("L1_mm = 72.5", "L1 = 72.5"))
    code, _, err = run(capsys, "pose", "--rover", str(path))
    assert code == 2 and "L1" in err and "unit is missing" in err and str(path) in err


def test_no_traceback_from_the_installed_command():
    """The real console process: exit 2, one line on stderr."""
    exe = shutil.which("rbtools", path=str(sys.executable).rsplit("/", 1)[0])
    cmd = [exe] if exe else [sys.executable, "-m", "rbtools.cli"]
    p = subprocess.run([*cmd, "pose", "--h-mm", "0", "0", "nan"], capture_output=True, text=True)
    assert p.returncode == 2
    assert p.stderr.count("\n") == 1 and "--h-mm" in p.stderr and "Traceback" not in p.stderr


# -- derive-check ---------------------------------------------------------------------------
def test_sympy_free_hash_equals_the_exporters():
    from derive.export import source_hash

    assert freshness.source_hash() == source_hash()


@pytest.fixture
def consistent(tmp_path, monkeypatch):
    """A copy of derive/ and generated/ whose manifest records the copy's sources (so the
    tests do not depend on whether the working tree is fresh right now)."""
    from derive.export import source_hash

    d, g = tmp_path / "derive", tmp_path / "generated"
    shutil.copytree(freshness.DERIVE_DIR, d, ignore=shutil.ignore_patterns("__pycache__"))
    shutil.copytree(freshness.GENERATED_DIR, g)
    m = json.loads((g / "manifest.json").read_text())
    m["source_hash"], m["sources"] = source_hash(d)
    (g / "manifest.json").write_text(json.dumps(m))
    monkeypatch.setattr(freshness, "DERIVE_DIR", d)
    monkeypatch.setattr(freshness, "GENERATED_DIR", g)
    return d, g


def test_derive_check_fresh(capsys, consistent):
    code, out, _ = run(capsys, "derive-check")
    assert code == 0 and "fresh" in out


def test_derive_check_on_the_working_tree(capsys):
    code, out, _ = run(capsys, "derive-check")
    assert code == (0 if freshness.check_generated().fresh else cli.EXIT_STALE)
    assert ("is fresh" in out) == (code == 0)


def test_derive_check_detects_an_edited_source(capsys, consistent):
    d, _ = consistent
    (d / "statics.py").write_text((d / "statics.py").read_text() + "\n# edited\n")
    code, out, _ = run(capsys, "derive-check", "--json")
    assert code == cli.EXIT_STALE
    data = json.loads(out)
    assert data["fresh"] is False and data["changed_sources"] == ["statics.py"]


def test_derive_check_detects_a_new_source(consistent):
    d, g = consistent
    (d / "extra.py").write_text("x = 1\n")
    f = freshness.check_generated(d, g)
    assert not f.fresh and f.changed_sources == ("extra.py",)


def test_derive_check_detects_an_edited_artifact(consistent):
    d, g = consistent
    art = sorted(g.glob("*.casadi"))[0]
    art.write_bytes(art.read_bytes() + b" ")
    f = freshness.check_generated(d, g)
    assert not f.fresh and f.bad_artifacts == (art.name,) and "make derive" in f.message()


def test_derive_check_without_manifest_is_a_user_error(capsys, tmp_path, monkeypatch):
    monkeypatch.setattr(freshness, "GENERATED_DIR", tmp_path)
    code, _, err = run(capsys, "derive-check")
    assert code == 2 and "manifest.json" in err


def test_runtime_cli_does_not_import_sympy():
    code = (
        "import sys, rbtools.cli as c; c.main(['derive-check', '--quiet']); "
        "print('sympy' in sys.modules)"
    )
    out = subprocess.run([sys.executable, "-c", code], capture_output=True, text=True, check=True)
    assert out.stdout.strip().endswith("False")


# -- simulate (MuJoCo) ----------------------------------------------------------------------
def test_simulate_matches_the_library(capsys, tmp_path):
    pytest.importorskip("mujoco", reason="the dynamics extra (mujoco) is not installed")
    csv_path = tmp_path / "run.csv"
    d = run_json(capsys, "simulate", "--duration-s", "0.3", "--csv", str(csv_path))
    res = rb.simulate(rb.Rover.paper(), start="front", friction=(0.55, 0.5), duration=0.3)
    assert d["climbed"] == res.climbed and d["outcome"] == res.outcome
    assert d["final_x_mm"] == pytest.approx(float(res.x[-1]) * 1000, abs=1e-9)
    assert d["friction"] == [0.55, 0.5] and d["wheels"] == list(res.wheels)
    rows = csv_path.read_text().splitlines()
    assert rows[0].startswith("t_s,x_mm,N_A_L_N") and len(rows) == len(res.t) + 1


WEAK_MOTOR = """
[motor]
voltage_V = 6.0
no_load_speed_rpm = 45.0
no_load_current_A = 0.02
stall_torque_Nmm = 40.0
stall_current_A = 0.36
gear_ratio = 297.92
"""


def test_simulate_uses_the_rover_files_motor(capsys, tmp_path):
    """A [motor] table reaches the simulation: with a 40 N*mm motor the classic rover
    (f 0.75/0.7, front wheels) ends with its motors stalled, all six at 0.04 N*m and
    standing, where the default Pololu motor (peak 0.1962 N*m) climbs; --json gives
    the end state of every wheel with units in the keys."""
    pytest.importorskip("mujoco", reason="the dynamics extra (mujoco) is not installed")
    path = tmp_path / "weak.toml"
    path.write_text(dump_rover(rb.Rover.paper(), Friction(0.75, 0.7)) + WEAK_MOTOR)
    d = run_json(capsys, "simulate", "--rover", str(path))
    assert d["outcome"] == "stuck, motors stalled" and not d["climbed"]
    assert d["motor"] == f"[motor] of {path}" and d["motor_peak_torque_Nm"] == pytest.approx(0.04)
    assert d["wheel_states"] == ["stalled"] * 6 and d["end_window_s"] == 1.0
    assert d["end_motor_torque_Nm"] == pytest.approx([0.04] * 6, rel=1e-6)
    assert all(abs(w) < 0.03 for w in d["end_wheel_speed_rad_per_s"])
    assert all(0 < i <= 0.36 for i in d["end_motor_current_A"])
    code, out, _ = run(capsys, "simulate", "--rover", str(path), "--quiet")
    assert code == 0 and "outcome: stuck, motors stalled" in out
    assert f"motor: [motor] of {path}: peak torque 0.04 N*m" in out and "stalled" in out
    d = run_json(capsys, "simulate", "--duration-s", "0.05")
    assert d["motor"].startswith("default (Pololu 298:1")
    assert d["motor_peak_torque_Nm"] == pytest.approx(0.1962)


def test_simulate_bad_motor_names_the_key(capsys, tmp_path):
    path = tmp_path / "bad.toml"
    path.write_text(
        dump_rover(rb.Rover.paper(), Friction(0.55, 0.5))
        + WEAK_MOTOR.replace("stall_torque_Nmm = 40.0", "stall_torque_Nmm = -40.0")
    )
    err = run_err(capsys, "simulate", "--rover", str(path), names="[motor] stall_torque_Nmm")
    assert "out of range" in err


def test_simulate_bad_friction_pair(capsys):
    code, _, err = run(capsys, "simulate", "--friction", "0.5", "0.6")
    assert code == 2 and "--friction" in err and len(err.strip().splitlines()) == 1


# -- the README's examples run ----------------------------------------------------------------
README = freshness.ROOT / "README.md"


def readme_commands():
    text = README.read_text()
    block = text.split("## The command line", 1)[1].split("```", 2)[1]
    return [ln.split("#", 1)[0].split() for ln in block.splitlines() if ln.startswith("rbtools ")]


def test_readme_lists_every_subcommand():
    assert {c[1] for c in readme_commands()} >= set(subcommands())


def _answer_the_readme_problem(request, monkeypatch) -> None:
    """The design report's optimisation of the README's robust problem answered by the
    ``readme_robust`` fixture (the same call, compared argument by argument in
    tests/support/problems.py; computed once per test run); any other call runs."""
    import rbtools.report.design_study as study
    from tests.support.problems import is_readme_robust

    real, fixed = study.optimise_design, request.getfixturevalue("readme_robust")

    def optimise_design(*args, **kw):
        return fixed if is_readme_robust(*args, **kw) else real(*args, **kw)

    monkeypatch.setattr(study, "optimise_design", optimise_design)


@pytest.mark.parametrize("argv", readme_commands(), ids=lambda a: " ".join(a[1:3]))
def test_readme_command_runs(capsys, argv, tmp_path, request, monkeypatch):
    args = argv[1:]
    if args[0] == "simulate":
        args += ["--duration-s", "0.2"]  # the full run is covered by the dynamics tests
        pytest.importorskip("mujoco")
    if args[0] == "design":  # the front, the sensitivity, the map and the simulated
        # climb are each covered by tests/cli/test_cli_design.py
        args += ["--front-points", "0", "--sensitivity-n", "0", "--map-n", "0"]
        args += ["--no-verify-dynamics"]
        _answer_the_readme_problem(request, monkeypatch)
    if args[0] == "reproduce":  # the report itself is built once per run (conftest.py)
        import rbtools.report.__main__ as report_main

        rep = request.getfixturevalue("paper_report")
        monkeypatch.setattr(report_main, "write_report", lambda *a, **k: rep)
        args += ["--out", str(tmp_path)]
    if "--rover" in args and args[args.index("--rover") + 1].startswith("rovers/"):
        i = args.index("--rover") + 1  # a shipped rover file
        args[i] = str(PAPER_ROVER_FILE.parent / args[i].removeprefix("rovers/"))
    elif "--rover" in args:  # a user's file: use a copy of the paper's
        i = args.index("--rover") + 1
        (tmp_path / args[i]).write_text(PAPER_ROVER_FILE.read_text())
        args[i] = str(tmp_path / args[i])
    for opt in ("--out", "--dir"):  # files and folders the command writes: in tmp_path
        if opt in args and args[0] != "reproduce":
            i = args.index(opt) + 1
            args[i] = str(tmp_path / args[i])
    if "--profile" in args:  # a user's terrain profile: a step
        i = args.index("--profile") + 1
        (tmp_path / args[i]).write_text(STEP_CSV)
        args[i] = str(tmp_path / args[i])
    code, out, err = run(capsys, *args, "--quiet")
    # derive-check exits 1 while someone's derive/ edit is not exported yet
    assert code == 0 or (args[0] == "derive-check" and code == cli.EXIT_STALE), err
    assert out.strip()


# -- min-preload --------------------------------------------------------------------------------
def test_min_preload_matches_the_library(capsys):
    d = run_json(capsys, "min-preload", "--friction", "0.6", "--drive-rule", "equal")
    want = rb.min_preload(rb.Rover.paper(), 0.6, drive_rule="equal")
    assert d["preload_Nmm"] == pytest.approx(want * 1000, rel=1e-12)
    sol = rb.min_preload_solution(rb.Rover.paper(), 0.6, drive_rule="equal")
    assert d["drives_N"] == pytest.approx(list(sol.drives)) and d["pressed"] == "A"


def test_min_preload_assumptions_reach_the_library(capsys):
    d = run_json(
        capsys,
        "min-preload",
        "--weight-n",
        "6.656",
        "--face-friction",
        "0.5",
        "--mass-model",
        "wheels",
        "--step-height-mm",
        "30",
    )
    want = rb.min_preload(
        rb.Rover.paper(),
        0.55,  # the rover file's static friction
        weight=6.656,
        face_friction=0.5,
        mass_model="wheels",
        step_height=0.030,
    )
    assert d["preload_Nmm"] == pytest.approx(want * 1000, rel=1e-12)
    assert d["weight_N"] == pytest.approx(6.656) and d["step_height_mm"] == pytest.approx(30)


def test_min_preload_ignores_the_rovers_own_spring(capsys):
    a = run_json(capsys, "min-preload")
    spring_file = PAPER_ROVER_FILE.parent / "paper_spring.toml"
    b = run_json(capsys, "min-preload", "--rover", str(spring_file))
    assert b["preload_Nmm"] == pytest.approx(a["preload_Nmm"], rel=1e-12)


def test_min_preload_all_rules_and_sweep(capsys):
    d = run_json(capsys, "min-preload", "--all-rules")
    rules = [r["drive_rule"] for r in d["rules"]]
    assert rules == ["grip_limit", "equal", "static_limit", "rear_only", "middle_only", "best"]
    code, out, err = run(capsys, "min-preload", "--sweep-friction", "0.4", "0.7", "4", "--json")
    assert code == 0 and "friction sweep" in err
    sweep = json.loads(out)["sweep"]
    assert [p["friction"] for p in sweep] == pytest.approx([0.4, 0.5, 0.6, 0.7])
    for p in sweep:
        if p["preload_Nmm"] is not None:
            want = rb.min_preload(rb.Rover.paper(), p["friction"])
            assert p["preload_Nmm"] == pytest.approx(want * 1000, rel=1e-12)


def test_min_preload_without_solution_is_one_line(capsys):
    code, out, err = run(capsys, "min-preload", "--friction", "1.0")
    try:
        rb.min_preload(rb.Rover.paper(), 1.0)
    except ValueError:
        assert code == 2 and len(err.strip().splitlines()) == 1 and out == ""
    else:
        assert code == 0


def test_readme_python_example_runs(capsys):
    text = README.read_text()
    code = text.split("## Python in five lines", 1)[1].split("```python", 1)[1].split("```")[0]
    assert len([ln for ln in code.splitlines() if ln.strip()]) <= 6
    exec(compile(code, "README.md", "exec"), {})
    out = capsys.readouterr().out.splitlines()
    assert len(out) == 2
    assert float(out[1]) == pytest.approx(rb.min_preload(rb.Rover.paper(), 0.55) * 1000)


# -- optimise ---------------------------------------------------------------------------------
def test_optimise_matches_the_library(capsys):
    d = run_json(capsys, "optimise", "--friction", "0.7", "--max-disparity", "0.3")
    opt = rb.optimise_preload(rb.Rover.paper(), 0.7, max_disparity=0.3)
    assert d["preload_Nmm"] == pytest.approx(opt.preload * 1000, rel=1e-9, abs=1e-9)
    assert d["min_margin_N"] == pytest.approx(opt.min_margin, abs=1e-9)
    assert d["binding"] == opt.binding and d["active"] == list(opt.active)
    assert d["feasible"] == opt.feasible and set(d["margins_N"]) == set(opt.margins)


def test_optimise_bounds_and_stiffness_reach_the_library(capsys):
    d = run_json(
        capsys,
        "optimise",
        "--k-nmm-per-rad",
        "20",
        "--preload-max-nmm",
        "5",
        "--drive-split",
        "equal",
        "--allow-infeasible",
    )
    opt = rb.optimise_preload(
        rb.Rover.paper(spring_k=0.02),
        0.55,
        preload_bounds=(0.0, 0.005),
        drive_split="equal",
        allow_infeasible=True,
    )
    assert d["preload_Nmm"] == pytest.approx(opt.preload * 1000, rel=1e-9, abs=1e-9)
    assert d["preload_Nmm"] <= 5 + 1e-9


def test_optimise_infeasible_is_one_line(capsys):
    code, out, err = run(capsys, "optimise", "--friction", "0.3", "--max-disparity", "0.05")
    assert code == 2 and out == "" and len(err.strip().splitlines()) == 1
    assert "rbtools optimise: error:" in err


# -- the assumptions of every answer ----------------------------------------------------------
# arguments per subcommand (a command not listed runs with none), and further variants
ASSUMPTION_RUNS = {
    "pose": ["--h-mm", "0", "0", "33"],
    "optimise": ["--friction", "0.7"],
    "simulate": ["--duration-s", "0.05"],
    "sweep": ["--param", "L1=0.06,0.07", "--metrics", "load_disparity"],
    "design": [
        "--variables",
        "L1",
        "--starts",
        "1",
        "--front-points",
        "0",
        "--sensitivity-n",
        "0",
        "--map-n",
        "0",
        "--no-verify-dynamics",  # its verdict's output: tests/cli/test_cli_design.py
    ],
}
ASSUMPTION_VARIANTS = [
    ["loads", "--sweep-slope-deg", "-10", "10", "3"],
    ["loads", "--slope-deg", "20", "--mass-model", "body", "--line", "centre"],
    ["climb", "--phase", "B", "--step-height-mm", "90"],
    ["min-preload", "--all-rules"],
    ["min-preload", "--sweep-friction", "0.5", "0.6", "2"],
    ["simulate", "--duration-s", "0.05", "--direction", "rocker_forward"],
]


@pytest.fixture(scope="module")
def written_report(paper_report):
    """The report written once per run (conftest.py) for the ``reproduce`` runs below:
    the command's output is what is tested here, the report itself in test_report.py."""
    return paper_report


@pytest.mark.parametrize(
    "argv",
    [[c, *ASSUMPTION_RUNS.get(c, [])] for c in subcommands()] + ASSUMPTION_VARIANTS,
    ids=lambda a: " ".join(a),
)
def test_every_output_states_its_assumptions(capsys, argv, request, monkeypatch):
    """The text has exactly one line ``assumptions: ...``; the JSON an "assumptions" dict."""
    if argv[0] == "design":  # the report goes to a temporary folder
        argv = [*argv, "--out", str(request.getfixturevalue("tmp_path"))]
    if argv[0] == "simulate":
        pytest.importorskip("mujoco", reason="the dynamics extra (mujoco) is not installed")
    if argv[0] == "reproduce":
        import rbtools.report.__main__ as report_main

        rep = request.getfixturevalue("written_report")
        monkeypatch.setattr(report_main, "write_report", lambda *a, **k: rep)
    ok = (0, cli.EXIT_STALE) if argv[0] == "derive-check" else (0,)
    code, out, err = run(capsys, *argv, "--quiet")
    assert code in ok, err
    lines = [ln for ln in out.splitlines() if ln.startswith("assumptions:")]
    assert len(lines) == 1, out
    assert "assumptions" not in out.replace(lines[0], "")
    code, out, err = run(capsys, *argv, "--quiet", "--json")
    assert code in ok, err
    d = json.loads(out)
    assert isinstance(d["assumptions"], dict)


def json_assumptions(capsys, *argv):
    return run_json(capsys, *argv)["assumptions"]


def test_loads_assumptions_are_the_librarys(capsys):
    rover = rb.Rover.paper()
    R = rb.static_reactions(rover, rb.solve_pose(rover, (0, 0.033, 0)), "body", "centre")
    got = json_assumptions(
        capsys, "loads", "--h-mm", "0", "33", "0", "--mass-model", "body", "--line", "centre"
    )
    assert got == R.assumptions.to_dict()
    assert got["mass_model"] == "body" and got["line"] == "centre"
    sweep = json_assumptions(capsys, "loads", "--sweep-slope-deg", "-10", "10", "3")
    assert sweep == reactions_on_slope(rover, 0.1).assumptions.to_dict()
    assert (sweep["mass_model"], sweep["line"]) == (asm.MASS_MODEL, asm.LINE)
    spring = rover.with_(spring_preload=0.01)
    got = json_assumptions(capsys, "loads", "--preload-nmm", "10")
    R = rb.static_reactions(spring, rb.solve_pose(spring, (0, 0, 0)))
    assert got == R.assumptions.to_dict()
    assert got["spring_preload_Nm"] == pytest.approx(0.01)


def test_climb_assumptions_are_the_librarys(capsys):
    rover = rb.Rover.paper()
    argv = ["--friction", "0.8", "--step-height-mm", "40", "--direction", "rocker_forward"]
    d = run_json(capsys, "climb", *argv, "--mass-model", "body")
    c = rb.against_step(
        rover, "C", (0.5, 0.5, 0.5), 0.8, "body", step_height=0.04, direction="rocker_forward"
    )
    assert d["assumptions"] == c.assumptions.to_dict()
    assert d["assumptions"]["step_height_m"] == pytest.approx(0.04)
    # the phases share the assumptions they were asked with
    high = run_json(capsys, "climb", "--phase", "B", "--step-height-mm", "90")
    low = run_json(capsys, "climb", "--phase", "A", "--step-height-mm", "90")
    assert high["phases"][0]["reachable"] and low["phases"][0]["reachable"]
    assert high["assumptions"] == low["assumptions"]


def test_climb_uses_the_rover_files_friction_in_its_assumptions(capsys):
    code, out, _ = run(capsys, "climb", "--phase", "A")
    line = next(ln for ln in out.splitlines() if ln.startswith("assumptions:"))
    assert "friction 0.55" in line and "step height 33 mm" in line


def test_min_preload_assumptions_are_the_librarys(capsys):
    rover = rb.Rover.paper()
    kw = {"face_friction": 0.5, "mass_model": "body", "step_height": 0.03, "weight": 6.656}
    argv = ["--face-friction", "0.5", "--mass-model", "body", "--step-height-mm", "30"]
    argv += ["--weight-n", "6.656"]
    d = run_json(capsys, "min-preload", "--friction", "0.6", "--drive-rule", "equal", *argv)
    sol = rb.min_preload_solution(rover, 0.6, drive_rule="equal", **kw)
    assert d["assumptions"] == sol.assumptions.to_dict()
    assert d["assumptions"]["drive_rule"] == "equal"
    # several rows: what they share (the drive rule, or the friction, varies by row)
    rows = run_json(capsys, "min-preload", "--friction", "0.6", "--all-rules", *argv)
    want = dataclasses.replace(sol.assumptions, drive_rule=None).to_dict()
    assert rows["assumptions"] == want
    argv += ["--drive-rule", "equal"]
    sweep = run_json(capsys, "min-preload", "--sweep-friction", "0.6", "0.7", "2", *argv)
    want = dataclasses.replace(sol.assumptions, friction=None).to_dict()
    assert sweep["assumptions"] == want and sweep["assumptions"]["face_friction"] == 0.5
    plain = run_json(capsys, "min-preload", "--sweep-friction", "0.6", "0.7", "2")
    assert "friction" not in plain["assumptions"] and "face_friction" not in plain["assumptions"]


def test_optimise_assumptions_are_the_librarys(capsys):
    d = run_json(capsys, "optimise", "--friction", "0.7", "--k-nmm-per-rad", "20")
    opt = rb.optimise_preload(rb.Rover.paper(spring_k=0.02), 0.7)
    assert d["assumptions"] == opt.assumptions.to_dict()
    assert d["assumptions"]["spring_k_Nm_per_rad"] == pytest.approx(0.02)


def test_rover_states_the_defaults_it_is_used_with(capsys, tmp_path):
    path = tmp_path / "mine.toml"
    path.write_text(dump_rover(rb.Rover.paper(r=0.04, spring_preload=0.005), Friction(0.8, 0.7)))
    a = json_assumptions(capsys, "rover", "--rover", str(path))
    assert a["friction"] == 0.8 and a["dynamic_friction"] == 0.7
    assert a["step_height_m"] == pytest.approx(0.04) and a["spring_preload_Nm"] == 0.005
    assert (a["mass_model"], a["line"], a["direction"], a["drive_rule"]) == (
        asm.MASS_MODEL,
        asm.LINE,
        asm.DIRECTION,
        asm.DRIVE_RULE,
    )


def test_simulate_states_friction_and_step(capsys, tmp_path):
    pytest.importorskip("mujoco", reason="the dynamics extra (mujoco) is not installed")
    path = tmp_path / "mine.toml"
    path.write_text(dump_rover(rb.Rover.paper(), Friction(0.7, 0.6)))
    d = run_json(capsys, "simulate", "--rover", str(path), "--duration-s", "0.05")
    a = d["assumptions"]
    assert (a["friction"], a["dynamic_friction"]) == (0.7, 0.6)
    assert a["step_height_m"] == pytest.approx(0.033) and a["direction"] == asm.DIRECTION


def test_defaults_are_the_librarys():
    """Every command's --mass-model, --line, --direction and --drive-rule default to
    rbtools.assumptions, which are the library functions' defaults."""
    lib = {
        "mass_model": [rb.static_reactions, rb.against_step, rb.min_preload, rb.optimise_preload],
        "line": [rb.static_reactions, reactions_on_slope, slope_limits],
        "direction": [rb.against_step, rb.min_preload, rb.optimise_preload, rb.min_friction],
        "drive_rule": [rb.min_preload, rb.min_preload_solution, rb.min_preload_batch],
    }
    want = {
        "mass_model": asm.MASS_MODEL,
        "line": asm.LINE,
        "direction": asm.DIRECTION,
        "drive_rule": asm.DRIVE_RULE,
    }
    for name, fns in lib.items():
        for fn in fns:
            assert inspect.signature(fn).parameters[name].default == want[name], fn
    parser = cli.build_parser()
    sub = next(a for a in parser._actions if a.dest == "command")
    seen = set()
    for cmd, p in sub.choices.items():
        for a in p._actions:
            if a.dest in want:
                assert a.default == want[a.dest], (cmd, a.dest)
                seen.add(a.dest)
    assert seen == set(want)


def test_direction_short_spellings(capsys):
    a = run_json(capsys, "climb", "--direction", "rocker", "--friction", "1")
    b = run_json(capsys, "climb", "--direction", "rocker_forward", "--friction", "1")
    assert a == b and a["assumptions"]["direction"] == "rocker_forward"


# -- climbable-height and min-friction ----------------------------------------------------------
def test_climbable_height_matches_the_library(capsys):
    d = run_json(capsys, "climbable-height", "--friction", "0.7", "--face-friction", "0.5")
    want = rb.climbable_height(rb.Rover.paper(), 0.7, face_friction=0.5)
    assert d["height_mm"] == pytest.approx(want.height * 1000, rel=1e-12)
    assert d["limited_by"] == want.limited_by
    assert d["h_max_mm"] == pytest.approx(want.geometric_limit * 1000, rel=1e-12)
    assert d["assumptions"]["face_friction"] == 0.5
    code, out, _ = run(capsys, "climbable-height", "--friction", "0.7")
    assert code == 0 and "climbable step height" in out and "h_max (Eq. 20)" in out
    assert "limited by:" in out


def run_err(capsys, *argv, names: str):
    """A refused command line: exit 2, one line on stderr naming ``names``, no output."""
    try:
        code = cli.main(list(argv))
    except SystemExit as exc:  # argparse errors
        code = exc.code
    out, err = capsys.readouterr()
    assert code == cli.EXIT_USER_ERROR, err
    assert names in err and len(err.strip().splitlines()) == 1, err
    assert "Traceback" not in err and out == ""
    return err


def test_climbable_height_bad_friction_names_the_option(capsys):
    run_err(capsys, "climbable-height", "--face-friction", "-1", names="--face-friction")


def test_min_friction_matches_the_library(capsys):
    d = run_json(capsys, "min-friction", "--step-height-mm", "30", "--direction", "rocker")
    want = rb.min_friction(rb.Rover.paper(), 0.03, direction="rocker_forward")
    assert d["friction"] == pytest.approx(want.friction, rel=1e-12)
    assert d["binding"] == want.binding
    assert set(d["phases"]) == set(want.phases)
    for ph, v in want.phases.items():
        assert d["phases"][ph]["friction"] == pytest.approx(v, rel=1e-12)
    code, out, _ = run(capsys, "min-friction")
    assert code == 0 and "minimum friction" in out and "binding" in out


def test_min_friction_too_high_step_names_the_option(capsys):
    err = run_err(capsys, "min-friction", "--step-height-m", "0.2", names="--step-height-m")
    assert "h_max" in err


# -- simulate --step-height-mm ------------------------------------------------------------------
def test_simulate_step_height_reaches_the_model(capsys):
    pytest.importorskip("mujoco", reason="the dynamics extra (mujoco) is not installed")
    from rbtools.dynamics.params import DynamicsParams

    d = run_json(capsys, "simulate", "--step-height-mm", "20", "--duration-s", "0.2")
    res = rb.simulate(rb.Rover.paper(), duration=0.2, params=DynamicsParams(step_height=0.02))
    assert d["step_height_mm"] == 20 and d["assumptions"]["step_height_m"] == 0.02
    assert d["final_x_mm"] == pytest.approx(float(res.x[-1]) * 1000, abs=1e-9)
    m = run_json(capsys, "simulate", "--step-height-m", "0.02", "--duration-s", "0.2")
    m.pop("real_time_factor"), d.pop("real_time_factor")  # wall-clock
    assert m == d
    code, out, _ = run(capsys, "simulate", "--step-height-mm", "20", "--duration-s", "0.05")
    assert code == 0 and "step height 20 mm" in out


def test_simulate_too_high_step_names_the_option(capsys):
    err = run_err(capsys, "simulate", "--step-height-mm", "500", names="--step-height-mm")
    assert "h_max" in err


# -- climb: per-phase drives ----------------------------------------------------------------------
def test_climb_replays_optimises_drives(capsys):
    """`optimise`'s preload and per-phase drives, given to `climb`, give its margins."""
    o = run_json(capsys, "optimise", "--friction", "0.7")
    argv = ["climb", "--friction", "0.7", "--preload-nmm", repr(o["preload_Nmm"])]
    for w in "ABC":
        argv += [f"--drive-{w.lower()}-n", *map(repr, o["drives_N"][f"{w} pressed"])]
    d = run_json(capsys, *argv)
    for ph in d["phases"]:
        want = o["margins_N"][f"{ph['pressed']} pressed"]
        assert ph["drive_N"] == o["drives_N"][f"{ph['pressed']} pressed"]
        for k, v in want.items():
            assert ph["margins_N"][k] == pytest.approx(v, abs=1e-9)
    assert min(ph["min_margin_N"] for ph in d["phases"]) == pytest.approx(
        o["min_margin_N"], abs=1e-9
    )


def test_climb_drive_n_is_the_default_of_every_phase(capsys):
    d = run_json(capsys, "climb", "--drive-n", "0", "1", "1", "--drive-b-n", "1", "0", "1")
    assert d["drives_N"] == {
        "A pressed": [0, 1, 1],
        "B pressed": [1, 0, 1],
        "C pressed": [0, 1, 1],
    }
    assert d["drive_N"] == [0, 1, 1]
    b = rb.against_step(rb.Rover.paper(), "B", (1, 0, 1), 0.55)
    assert d["phases"][1]["min_margin_N"] == pytest.approx(b.min_margin, rel=1e-12)
    code, out, _ = run(capsys, "climb", "--drive-c-n", "1", "1", "0")
    assert code == 0 and "C pressed (1, 1, 0)" in out and "A pressed (0.5, 0.5, 0.5)" in out
    run_err(capsys, "climb", "--drive-a-n", "1", "nan", "1", names="--drive-a-n")


# -- terrain profiles ----------------------------------------------------------------------------
STEP_CSV = (
    "x_mm, z_mm\n# a 30 mm step ahead, its face at x = -50 mm\n-1000, 30\n-50, 30\n-50, 0\n"
    "1000, 0\n"
)


def step_profile():
    return rb.Profile((-1.0, -0.05, -0.05, 1.0), (0.03, 0.03, 0.0, 0.0))


def test_pose_on_a_profile_matches_the_library(capsys, tmp_path):
    path = tmp_path / "step.csv"
    path.write_text(STEP_CSV)
    d = run_json(capsys, "pose", "--profile", str(path), "--x-mm", "-30")
    want = rb.pose_on_profile(rb.Rover.paper(), step_profile(), -0.03)
    assert d["psi_deg"] == pytest.approx(want.degrees()["psi"], abs=1e-9)
    assert d["A_mm"] == pytest.approx([v * 1000 for v in want.A], abs=1e-9)
    code, out, _ = run(capsys, "pose", "--profile", str(path))
    assert code == 0 and "A (x, z)  0.000, 33.000" in out


def test_loads_traverse_along_a_profile(capsys, tmp_path):
    path = tmp_path / "step.csv"
    path.write_text(STEP_CSV)
    d = run_json(capsys, "loads", "--profile", str(path), "--traverse", "50", "-150", "5")
    assert [p["x_mm"] for p in d["traverse"]] == [50, 0, -50, -100, -150]
    rover = rb.Rover.paper()
    for p in d["traverse"]:
        pose = rb.pose_on_profile(rover, step_profile(), p["x_mm"] / 1000)
        R = rb.static_reactions(rover, pose, on_liftoff="report")
        assert p["normal_N"] == pytest.approx(list(R.normal), abs=1e-9)
        assert p["lifted_off"] == list(R.lifted_off)
    code, out, _ = run(capsys, "loads", "--profile", str(path), "--traverse", "50", "-150", "5")
    assert code == 0 and "lift-off" in out and len(out.splitlines()) == 3 + 2 + 5 + 1
    s = run_json(capsys, "loads", "--profile", str(path), "--x-mm", "-100")
    assert s["normal_N"] == pytest.approx(d["traverse"][3]["normal_N"], abs=1e-12)


@pytest.mark.parametrize(
    "text,line",
    [
        ("0, 0\n1, 2, 3\n", "line 2"),
        ("0, 0\n\n# c\n1, abc\n", "line 4"),
        ("5, 0\n4, 0\n", "line 2"),
        ("0, nan\n1, 0\n", "line 1"),
        ("0, 0\n", "at least two vertices"),
    ],
)
def test_bad_profile_names_the_file_and_line(capsys, tmp_path, text, line):
    path = tmp_path / "bad.csv"
    path.write_text(text)
    err = run_err(capsys, "pose", "--profile", str(path), names="--profile")
    assert str(path) in err and line in err
    run_err(capsys, "loads", "--profile", str(path), "--traverse", "0", "1", "3", names=line)


def test_profile_options_need_a_profile(capsys, tmp_path):
    run_err(capsys, "pose", "--x-mm", "3", names="--x-mm")
    run_err(capsys, "loads", "--traverse", "0", "10", "3", names="--traverse")
    path = tmp_path / "step.csv"
    path.write_text(STEP_CSV)
    run_err(capsys, "pose", "--profile", str(path), "--slope-deg", "3", names="--profile")
    run_err(
        capsys, "loads", "--profile", str(path), "--traverse", "0", "1", "1", names="--traverse"
    )


@pytest.mark.parametrize("x", ["1e6", "-1e6", "-50", "-83", "0", "1e-320"])
def test_pose_on_a_profile_anywhere_is_an_answer_or_one_line(capsys, tmp_path, x):
    path = tmp_path / "step.csv"
    path.write_text(STEP_CSV)
    code, out, err = run(capsys, "loads", "--profile", str(path), f"--x-mm={x}", "--json")
    if code == 0:
        d = json.loads(out, parse_constant=lambda c: pytest.fail(c))
        assert "null_reasons" not in d and isinstance(d["assumptions"], dict)
    else:
        assert code == 2 and len(err.strip().splitlines()) == 1 and "Traceback" not in err


# -- the whole rover: stability and turn ---------------------------------------------------------
from rbtools import full as rbfull  # noqa: E402
from rbtools.files.full_rover import load_full_rover_file  # noqa: E402

ROVERS = PAPER_ROVER_FILE.parent


def test_stability_matches_the_library(capsys):
    path = ROVERS / "osr.toml"
    h = ["0", "0", "0", "20", "0", "0"]
    d = run_json(capsys, "stability", "--rover", str(path), "--h-mm", *h)
    fr = load_full_rover_file(path)
    pose = rbfull.full_pose(fr, [0, 0, 0, 0.02, 0, 0])
    s = rbfull.stability(fr, pose)
    assert d["support"] == list(s.support) and d["axis"] == s.axis
    assert d["margin_deg"] == pytest.approx(math.degrees(s.margin), rel=1e-12)
    for k, v in s.angles.items():
        assert d["margins_deg"][k] == pytest.approx(math.degrees(v), rel=1e-12)
    R = rbfull.full_static_reactions(fr, pose)
    assert d["normal_N"] == pytest.approx(list(R.normal), rel=1e-12)
    assert set(d["tip_over"]) == {"left", "right", "forward", "backward"}
    for k, t in d["tip_over"].items():
        want = rbfull.tip_over(fr, k)
        assert t["slope_deg"] == pytest.approx(want.degrees, rel=1e-12)
        assert t["wheel"] == want.wheel
    one = run_json(capsys, "stability", "--rover", str(path), "--direction", "forward")
    assert list(one["tip_over"]) == ["forward"]
    code, out, _ = run(capsys, "stability")
    assert code == 0 and "paper_full.toml" in out and "tip-over slope" in out


def test_stability_of_a_plain_rover_file_needs_the_track(capsys):
    err = run_err(capsys, "stability", "--rover", str(PAPER_ROVER_FILE), names="--track-mm")
    assert "[full]" in err
    d = run_json(capsys, "stability", "--rover", str(PAPER_ROVER_FILE), "--track-mm", "200")
    p = run_json(capsys, "stability")  # rovers/paper_full.toml: the same rover
    assert d["margins_deg"] == pytest.approx(p["margins_deg"], rel=1e-12)
    assert d["tip_over"] == p["tip_over"]
    run_err(capsys, "stability", "--h-mm", "0", "0", "0", "0", "0", names="--h-mm")


def test_turn_matches_the_library(capsys):
    path = ROVERS / "sawppy.toml"
    argv = ["turn", "--rover", str(path), "--mu-lat", "0.4", "--friction", "0.6"]
    d = run_json(capsys, *argv, "--preload-max-nmm", "50")
    fr = load_full_rover_file(path)
    t = rbfull.turning(fr, 0.4, 0.6)
    assert d["resisting_Nm"] == pytest.approx(t.resisting, rel=1e-12)
    assert d["available_Nm"] == pytest.approx(t.available, rel=1e-12)
    assert d["can_turn"] == t.can_turn
    sch = rbfull.preload_schedule(fr, 0.4, 0.6, preload_bounds=(0.0, 0.05))
    assert d["preload_schedule"]["turn_preload_Nmm"] == pytest.approx(sch.turn * 1000)
    assert d["assumptions"]["friction"] == 0.6 and d["mu_lat"] == 0.4
    code, out, _ = run(capsys, *argv)
    assert code == 0 and "turn in place" in out and "preload schedule" in out


def test_turn_bad_input_names_the_option(capsys):
    run_err(capsys, "turn", "--mu-lat", "-1", names="--mu-lat")
    run_err(capsys, "turn", "--preload-max-nmm", "-5", names="--preload-max-nmm")
    run_err(capsys, "turn", "--rover", str(PAPER_ROVER_FILE), names="--track-mm")

"""Fuzzing the command line (issue 11): every subcommand and numeric option with NaN,
+-inf, +-1e308, 0, negative, text, wrong counts, the limits and just past them, and the
reproducers of issue 11 and issue 10.

Every case must end in one of two ways, in under 10 s:

* exit status 2 and exactly one line on stderr naming the option (no traceback), or
* exit status 0 and strict JSON on stdout (``json.loads`` refusing NaN and Infinity),
  without a ``null_reasons`` entry (a value that was not finite);

and no numpy ``RuntimeWarning`` may be raised (numpy's warnings are recorded, not only
looked for in the output).  The cases run in-process through :func:`rbtools.cli.main`
(fast); the ones that used to hang run in a subprocess with a timeout.
docs/reliability.md states what this guarantees and the counts.
"""

from __future__ import annotations

import argparse
import io
import json
import math
import os
import re
import subprocess
import sys
import tempfile
import warnings
from contextlib import redirect_stderr, redirect_stdout
from dataclasses import dataclass
from pathlib import Path

import pytest

from rbtools import cli
from rbtools.files.rover import PAPER_ROVER_FILE

HAS_MUJOCO = True
try:  # simulate needs the dynamics extra
    import mujoco  # noqa: F401
except ImportError:  # pragma: no cover - CI installs it
    HAS_MUJOCO = False

#: stands for a fresh temporary folder in a case's arguments (replaced when the case runs,
#: so that the test ids are the same on every collection)
TMP = "<tmp>"

#: arguments that make each subcommand valid and quick on its own
BASE = {
    "optimise": ["--friction", "0.7"],
    "simulate": ["--duration-s", "0.05"],
    "sweep": ["--param", "L1=0.06,0.07", "--metrics", "load_disparity", "min_friction"],
    "design": [
        "--out",
        TMP,
        "--friction-margin",  # the nominal optimum: a robust one samples 1000 rovers
        "0",
        "--tolerance-mm",
        "0",
        "--no-verify-dynamics",
        "--variables",
        "L1",
        "L3",
        "--starts",
        "1",
        "--front-points",
        "0",
        "--sensitivity-n",
        "0",
        "--map-n",
        "0",
    ],
}

#: values every numeric option is given (entries of an nargs=3 option: all three)
BAD = ["nan", "NaN", "inf", "-inf", "1e308", "-1e308", "1e309", "abc", "", "0x10", "1,5"]
EDGE = ["0", "-0", "-1", "1e-320", "1e-9", "1e12"]


def strict_json(text: str):
    def refuse(name):
        raise ValueError(f"non-standard JSON constant {name}")

    return json.loads(text, parse_constant=refuse)


@dataclass
class Outcome:
    code: int | None
    out: str
    err: str
    warned: list[str]
    crash: str = ""


def run_cli(argv: list[str]) -> Outcome:
    """``rbtools *argv`` in-process: exit status, stdout, stderr, numpy warnings."""
    out, err = io.StringIO(), io.StringIO()
    crash = ""
    with warnings.catch_warnings(record=True) as w:
        warnings.simplefilter("always")
        with redirect_stdout(out), redirect_stderr(err):
            try:
                code = cli.main(argv)
            except SystemExit as exc:
                code = exc.code
            except BaseException as exc:  # a traceback: recorded, reported as a failure
                code, crash = None, f"{type(exc).__name__}: {exc}"
    warned = [str(x.message) for x in w if issubclass(x.category, RuntimeWarning)]
    return Outcome(code, out.getvalue(), err.getvalue(), warned, crash)


def check(argv: list[str], names: tuple[str, ...]) -> str:
    """Run one case and check it ended well; returns "error" or "ok" (the kind)."""
    if TMP in argv:
        tmp = tempfile.mkdtemp(prefix="rbtools-fuzz-")
        argv = [tmp if a == TMP else a for a in argv]
    r = run_cli(argv)
    where = "rbtools " + " ".join(argv)
    assert not r.crash, f"{where}: traceback {r.crash}"
    assert not r.warned, f"{where}: RuntimeWarning {r.warned}"
    assert "Traceback" not in r.err, f"{where}: {r.err}"
    if r.code == cli.EXIT_USER_ERROR:
        lines = r.err.strip().splitlines()
        assert len(lines) == 1, f"{where}: {len(lines)} lines on stderr: {r.err}"
        assert r.out == "", f"{where}: output besides the error: {r.out[:200]}"
        assert any(n in lines[0] for n in names), f"{where}: does not name {names}: {lines[0]}"
        return "error"
    assert r.code == 0, f"{where}: exit {r.code}: {r.err}"
    data = strict_json(r.out)
    assert "null_reasons" not in data, f"{where}: values not finite: {data['null_reasons']}"
    assert isinstance(data.get("assumptions"), dict), where
    return "ok"


# -- the table: every subcommand x every numeric option x every value ----------------------
def _subparsers() -> dict:
    ap = cli.build_parser()
    return next(a for a in ap._actions if a.dest == "command").choices


def _numeric_actions(sp):
    for a in sp._actions:
        if a.option_strings and (isinstance(a.type, cli.Number) or a.type is cli.finite):
            yield a


def _limits(t: cli.Number) -> list[str]:
    """The accepted ends of a Number and values just past them."""
    out = []
    for v, open_ in ((t.lo, t.lo_open), (t.hi, t.hi_open)):
        if math.isfinite(v) and not open_:
            out.append(repr(v))
    span = max(abs(t.lo), abs(t.hi), 1.0)
    out += [repr(t.hi + 1e-6 * span), repr(t.lo - 1e-6 * span)]
    return out


#: values given to a sweep option (FROM TO N), on top of the bad ones in every position
SWEEP_EXTRA = {
    "--sweep-slope-deg": [
        ["-20", "20", "1e12"],
        ["-20", "20", "2.5"],
        ["-20", "20", "1"],
        ["-20", "20", str(cli.SWEEP_MAX + 1)],
        ["-89.9", "89.9", "5"],
        ["90", "0", "3"],
        ["0", "0", "2"],
        ["10", "-10", "3"],
    ],
    "--sweep-friction": [
        ["0.1", "1", "1e12"],
        ["0.1", "1", "2.5"],
        ["0.1", "1", "-3"],
        ["0.1", "1", str(cli.SWEEP_MAX + 1)],
        ["1e308", "0.9", "4"],
        ["1e-9", "1000", "3"],
        ["0", "1", "3"],
        ["1", "0.1", "3"],
    ],
}


def _slow_simulation(cmd: str, opt: str, values: list[str]) -> bool:
    """Accepted simulate durations that run long (up to 600 s simulated): left out."""
    if cmd != "simulate" or opt != "--duration-s" or not values:
        return False
    try:
        return 1.0 < float(values[0]) <= cli.DURATION_MAX_S
    except ValueError:
        return False


#: design values that repeat another case's check: "-0" parses to 0, "1e-320" is as
#: small as "1e-9" to every design option (the parser's handling of both is fuzzed on
#: every other command)
_DESIGN_REPEATS = (["-0"], ["1e-320"])


def _repeated_design_run(cmd: str, opt: str, values: list[str], sp) -> bool:
    """A ``design`` case that would run a whole optimisation and report to repeat a
    check another case makes: the values of :data:`_DESIGN_REPEATS`, and an accepted
    value of an option in metres (``--x-m``) whose millimetre twin (``--x-mm``) runs the
    same check; their refusals are kept."""
    if cmd != "design":
        return False
    if values in _DESIGN_REPEATS:
        return True
    if not opt.endswith("-m") or f"{opt}m" not in sp._option_string_actions:
        return False
    try:
        sp._option_string_actions[opt].type(values[0])
    except (ValueError, TypeError, IndexError, argparse.ArgumentTypeError):
        return False
    return True


def table_cases() -> list[tuple[list[str], tuple[str, ...]]]:
    cases = []
    for cmd, sp in _subparsers().items():
        base = [cmd, *BASE.get(cmd, [])]
        if cmd == "simulate" and not HAS_MUJOCO:
            continue
        for a in _numeric_actions(sp):
            opt = a.option_strings[0]
            n = a.nargs if isinstance(a.nargs, int) else 1
            names = (opt,)
            values = BAD + EDGE + (_limits(a.type) if isinstance(a.type, cli.Number) else [])
            rows = []
            for v in values:
                rows.append([v] * n)
                if n > 1:  # the bad value in the last position only (e.g. a sweep's N)
                    rows.append(["1"] * (n - 1) + [v])
            rows.append(["1"] * (n - 1))  # one entry too few
            if n == 1:
                rows.append([])  # the option without its value
            rows += SWEEP_EXTRA.get(opt, [])
            for vals in rows:
                if _slow_simulation(cmd, opt, vals) or _repeated_design_run(cmd, opt, vals, sp):
                    continue
                argv = [x for x in base if x != opt]
                if opt in base:  # replace the base's own value of this option
                    i = base.index(opt)
                    argv = base[:i] + base[i + 2 :]
                cases.append(([*argv, opt, *vals, "--json", "--quiet"], names))
        for a in sp._actions:  # options with a fixed set of words
            if a.option_strings and a.choices and a.dest != "command":
                for v in ("bogus", "", "BODY", "nan"):
                    cases.append(
                        (
                            [*base, a.option_strings[0], v, "--json", "--quiet"],
                            (a.option_strings[0],),
                        )
                    )
    return cases


# -- the reproducers of issue 11 ("Bounds and bad input") and issue 10 (part 3, part 7) -----
def reproducer_cases(tmp: Path) -> list[tuple[list[str], tuple[str, ...]]]:
    existing = tmp / "existing_file"
    existing.write_text("x")
    cases = [
        (["optimise", "--friction", "1e308"], ("--friction",)),
        (["loads", "--h-mm", "1e18", "1e18", "1e18"], ("--h-mm",)),
        (["loads", "--h-mm", "1e16", "1e16", "1e16"], ("--h-mm",)),
        (["loads", "--h-mm", "1e6", "1e6", "1e6"], ("--h-mm",)),  # accepted: the limit
        (["pose", "--slope-deg", "-75"], ("lower branch",)),
        (["pose", "--slope-deg", "-89.9"], ("lower branch", "wheel", "resting")),
        (["pose", "--slope-deg", "89.9"], ("lower branch", "wheel", "resting")),
        (["min-preload", "--sweep-friction", "1e308", "0.9", "4"], ("--sweep-friction",)),
        (["min-preload", "--step-height-mm", "1000"], ("h_max",)),
        (["min-preload", "--step-height-m", "1"], ("h_max", "--step-height-m")),
        (["climb", "--step-height-mm", "98"], ("h_max",)),
        (["optimise", "--friction", "0.7", "--step-height-mm", "1000"], ("h_max",)),
        (["climb", "--preload-nm", "0.0135", "--preload-nmm", "13.5"], ("--preload-nm",)),
        (["climb", "--step-height-m", "0.02", "--step-height-mm", "20"], ("--step-height-m",)),
        (["climb", "--preload-n", "13.5"], ("--preload-n",)),  # no abbreviations
        (["climb", "--step-height", "20"], ("--step-height",)),
        (["climb", "--fric", "0.5"], ("--fric",)),
        (["min-preload", "--friction", "1000"], ("--friction",)),  # accepted: the limit
        (["min-preload", "--all-rules", "--friction", "1000"], ("--friction",)),
        (["min-preload", "--signed", "--friction", "1000"], ("--friction",)),
        (
            ["min-preload", "--weight-n", "1e10", "--sweep-friction", "1e-9", "1000", "5"],
            ("--weight-n",),
        ),
        (["optimise", "--friction", "1000", "--max-drive-n", "1e12"], ("--friction",)),
        (
            ["optimise", "--friction", "0.7", "--preload-min-nmm", "5", "--preload-max-nmm", "1"],
            ("--preload-max-nmm",),
        ),
        (
            ["optimise", "--friction", "0.7", "--preload-max-nmm", "-1e12"],
            ("--preload-max-nmm", "--preload-min-nmm", "preload"),
        ),
        (["optimise", "--friction", "0.7", "--max-disparity", "0"], ("disparity",)),
        (["loads", "--preload-nmm", "1e12", "--allow-liftoff"], ("--preload-nmm",)),
        (["loads", "--preload-nmm", "1e12"], ("lift off",)),
        (["loads", "--k-nmm-per-rad", "1e12", "--h-mm", "0", "10", "30"], ("lift off",)),
        (
            ["loads", "--sweep-slope-deg", "-89.9", "89.9", "7", "--k-nmm-per-rad", "1e12"],
            ("--sweep-slope-deg",),
        ),
        (["climb", "--drive-n", "1e12", "-1e12", "1e12", "--friction", "1000"], ("--drive-n",)),
        (["climb", "--step-height-mm", "1e-9"], ("--step-height-mm",)),
        (["reproduce", "--out", str(existing)], ("--out",)),
        (["reproduce", "--rover", str(PAPER_ROVER_FILE)], ("--rover",)),
        (["derive-check", "--rover", str(PAPER_ROVER_FILE)], ("--rover",)),
    ]
    if HAS_MUJOCO:
        cases += [
            (["simulate", "--duration-s", "1e308"], ("--duration-s",)),
            (["simulate", "--duration-s", "1e12"], ("--duration-s",)),
            (["simulate", "--duration-s", "0.05", "--csv", str(tmp)], ("--csv",)),
            (["simulate", "--duration-s", "0.05", "--csv", str(tmp / "no" / "x.csv")], ("--csv",)),
            (["simulate", "--duration-s", "0.05", "--friction", "1e308", "0.5"], ("--friction",)),
            (["simulate", "--duration-s", "0.05", "--friction", "1000", "0.5"], ("--friction",)),
            (["simulate", "--duration-s", "0.05", "--friction", "0.5", "0.6"], ("--friction",)),
            (
                ["simulate", "--duration-s", "0.05", "--preload-nmm", "1e12"],
                ("--preload-nmm", "unstable"),
            ),
            (
                ["simulate", "--duration-s", "0.05", "--k-nmm-per-rad", "1e12"],
                ("--k-nmm-per-rad", "unstable"),
            ),
        ]
    return [([*argv, "--json", "--quiet"], names) for argv, names in cases]


TABLE = table_cases()


def test_the_table_covers_every_option_with_a_value():
    covered = {(c[0][0], c[1][0]) for c in TABLE}
    for cmd, sp in _subparsers().items():
        if cmd == "simulate" and not HAS_MUJOCO:
            continue
        for a in _numeric_actions(sp):
            assert (cmd, a.option_strings[0]) in covered
    assert len(TABLE) >= 1000


def _case_id(case) -> str:
    return " ".join(case[0][:-2])[:80]


@pytest.mark.parametrize("case", TABLE, ids=_case_id)
def test_every_numeric_option(case):
    argv, names = case
    check(argv, names)


def test_the_reproducers(tmp_path):
    kinds = {}
    for argv, names in reproducer_cases(tmp_path):
        kinds[" ".join(argv)] = check(argv, names)
    # the cases the issues list as answers must be refusals (the last two accepted ones
    # are checked for strict JSON)
    assert kinds["optimise --friction 1e308 --json --quiet"] == "error"
    assert kinds["loads --h-mm 1e18 1e18 1e18 --json --quiet"] == "error"
    assert kinds["min-preload --step-height-mm 1000 --json --quiet"] == "error"
    assert kinds["min-preload --friction 1000 --json --quiet"] == "ok"
    assert not (tmp_path / "no").exists()


def test_preload_nm_means_newton_metres(capsys):
    """issue 10: --preload-nm 0.0135 is 13.5 N*mm (it was read as --preload-nmm)."""
    a = strict_json(_out(["climb", "--preload-nm", "0.0135", "--json", "--quiet"]))
    b = strict_json(_out(["climb", "--preload-nmm", "13.5", "--json", "--quiet"]))
    assert a == b and a["assumptions"]["spring_preload_Nm"] == 0.0135
    c = strict_json(_out(["climb", "--step-height-m", "0.02", "--json", "--quiet"]))
    d = strict_json(_out(["climb", "--step-height-mm", "20", "--json", "--quiet"]))
    assert c == d and c["step_height_mm"] == 20


def _out(argv):
    r = run_cli(argv)
    assert r.code == 0, r.err
    return r.out


def test_no_option_is_abbreviated():
    for cmd, sp in _subparsers().items():
        assert sp.allow_abbrev is False, cmd
    assert cli.build_parser().allow_abbrev is False


def test_text_output_states_the_step_height():
    for argv in (
        ["climb"],
        ["min-preload"],
        ["optimise", "--friction", "0.7"],
        ["climb", "--step-height-m", "0.02"],
        ["min-preload", "--all-rules"],
    ):
        r = run_cli([*argv, "--quiet"])
        assert r.code == 0, r.err
        line = next(ln for ln in r.out.splitlines() if ln.startswith("assumptions:"))
        want = "step height 20 mm" if "0.02" in argv else "step height 33 mm"
        assert want in line, line


# -- every subcommand's --json through a strict parser, normal and extreme inputs ---------
JSON_RUNS = [
    ["rover"],
    ["pose"],
    ["pose", "--slope-deg", "30"],
    ["pose", "--h-m", "1000", "1000", "1000"],
    ["loads"],
    ["loads", "--slope-deg", "-60", "--allow-liftoff"],
    ["loads", "--sweep-slope-deg", "-89", "89", "9"],
    ["loads", "--h-mm", "0", "0", "33", "--line", "centre", "--mass-model", "body"],
    ["climb"],
    ["climb", "--drive-n", "0", "0", "0", "--friction", "1e-9"],
    ["min-preload"],
    ["min-preload", "--all-rules", "--signed"],
    ["min-preload", "--sweep-friction", "1e-9", "1000", "6"],
    ["min-preload", "--friction", "0.1", "--all-rules"],
    ["optimise", "--friction", "0.7"],
    ["optimise", "--friction", "1000", "--allow-infeasible"],
    ["optimise", "--friction", "0.05", "--allow-infeasible"],
    ["derive-check"],
]


@pytest.mark.parametrize("argv", JSON_RUNS, ids=" ".join)
def test_json_is_strict(argv):
    r = run_cli([*argv, "--json", "--quiet"])
    assert r.code in ((0, cli.EXIT_STALE) if argv[0] == "derive-check" else (0,)), r.err
    assert not r.warned, r.warned
    data = strict_json(r.out)
    assert "null_reasons" not in data

    def walk(v, path="$"):
        if isinstance(v, float):
            assert math.isfinite(v) and (v == 0 or abs(v) >= cli.JSON_ZERO), path
        elif isinstance(v, dict):
            for k, x in v.items():
                walk(x, f"{path}.{k}")
        elif isinstance(v, list):
            for i, x in enumerate(v):
                walk(x, f"{path}[{i}]")
        else:
            assert v is None or isinstance(v, (str, int, bool)), (path, type(v))

    walk(data)
    # the text output: no NaN or infinity printed either
    r = run_cli([*argv, "--quiet"])
    assert not re.search(r"\b(nan|inf|infinity)\b", r.out, re.I), r.out


def test_margins_at_the_minimum_preload_read_zero():
    d = strict_json(_out(["min-preload", "--json", "--quiet"]))
    assert 0.0 in d["margins_N"].values()
    assert all(v == 0 or abs(v) >= cli.JSON_ZERO for v in d["margins_N"].values())


def test_jsonable_converts_numpy_and_flags_non_finite():
    import numpy as np

    bad: list[str] = []
    out = cli.jsonable(
        {
            "a": np.float64(-4.4e-16),
            "b": np.array([1.0, np.nan]),
            "c": (np.int64(3), np.bool_(True)),
            "d": -0.0,
        },
        "$",
        bad,
    )
    assert out == {"a": 0.0, "b": [1.0, None], "c": [3, True], "d": 0.0}
    assert bad == ["$.b[1]"] and type(out["c"][0]) is int
    text = cli.dumps({"x": math.inf})
    assert strict_json(text) == {"x": None, "null_reasons": {"$.x": "not a finite number"}}


def test_rover_json_keys_say_their_units():
    d = strict_json(_out(["rover", "--json", "--quiet"]))
    units = ("_m", "_rad", "_kg", "_m_per_s2", "_Nm", "_Nm_per_rad", "_mm", "_deg", "_N")
    for k in [*d["rover"], *(k for k in d if k not in ("rover", "friction", "assumptions"))]:
        assert k.endswith(units) or k == "spring_one_sided", k


def test_rover_refuses_a_rover_that_cannot_stand_on_flat_ground(tmp_path):
    """issue 11: L3 = L4 = 20 mm passed `rbtools rover`; loads refuses its flat pose."""
    text = PAPER_ROVER_FILE.read_text()
    for key in ("L3_mm", "L4_mm"):
        text = "\n".join(
            f"{key} = 20.0" if ln.startswith(key + " ") else ln for ln in text.splitlines()
        )
    path = tmp_path / "short_rocker.toml"
    path.write_text(text + "\n")
    for cmd in ("rover", "loads"):
        r = run_cli([cmd, "--rover", str(path), "--quiet"])
        assert r.code == 2 and len(r.err.strip().splitlines()) == 1, r.err
        assert "wheel C unreachable" in r.err
    assert str(path) in run_cli(["rover", "--rover", str(path)]).err
    # where its loop closes, loads answers
    r = run_cli(["loads", "--rover", str(path), "--h-mm", "0", "0", "30", "--json", "--quiet"])
    assert r.code == 0 and strict_json(r.out)["vertical_N"]


# -- the cases that used to hang: a real process, with a timeout ------------------------------
ROOT = Path(__file__).resolve().parents[2]

#: a hang guard, far above the time any of these cases takes (a few seconds)
HANG_GUARD_S = 120.0


def _rbtools(*argv, timeout=HANG_GUARD_S, cwd=ROOT):
    env = {**os.environ, "PYTHONPATH": str(ROOT)}
    return subprocess.run(
        [sys.executable, "-m", "rbtools.cli", *argv],
        capture_output=True,
        text=True,
        timeout=timeout,
        cwd=cwd,
        env=env,
    )


HANG_CASES = [
    ["loads", "--sweep-slope-deg", "0", "10", "1e12"],
    ["min-preload", "--sweep-friction", "0.1", "1", "1e12"],
    ["simulate", "--duration-s", "1e12"],
    ["rover", "--rover", "FIFO"],
    ["loads", "--rover", "FIFO"],
    # MuJoCo's C code prints its warnings on stderr unless the CLI collects them
    ["simulate", "--duration-s", "0.05", "--preload-nmm", "1e12"],
]


@pytest.mark.parametrize("argv", HANG_CASES, ids=" ".join)
def test_no_hang(argv, tmp_path):
    if argv[0] == "simulate" and not HAS_MUJOCO:
        pytest.skip("the dynamics extra (mujoco) is not installed")
    if "FIFO" in argv:
        if not hasattr(os, "mkfifo"):
            pytest.skip("no FIFOs here")
        fifo = tmp_path / "rover.toml"
        os.mkfifo(fifo)
        argv = [str(fifo) if a == "FIFO" else a for a in argv]
    p = _rbtools(*argv, "--quiet", cwd=tmp_path)
    assert not (tmp_path / "MUJOCO_LOG.TXT").exists()
    assert p.returncode == 2 and p.stdout == ""
    assert len(p.stderr.strip().splitlines()) == 1 and "Traceback" not in p.stderr, p.stderr


def test_no_runtime_warning_in_a_real_process():
    """Python prints a RuntimeWarning once per place: a fresh process shows it."""
    for argv in (
        ["min-preload", "--sweep-friction", "1e-9", "1000", "5"],
        ["loads", "--sweep-slope-deg", "-89", "89", "5"],
        ["optimise", "--friction", "1000"],
    ):
        p = _rbtools(*argv, timeout=60)
        assert p.returncode == 0, p.stderr
        assert "Warning" not in p.stderr, p.stderr

"""A corpus of bad rover files (issue 11): malformed TOML, unknown, duplicate and missing
keys, wrong units, binary and non-UTF-8 text, a directory, a FIFO, a device, huge and
tiny numbers, cross-field errors.

Each file goes through :func:`rbtools.load_rover_file` (a ``RoverFileError`` naming the
file, or a rover) and through ``rbtools rover`` and ``rbtools loads`` (exit status 2 with
one line naming the file, or 0 with strict JSON), each in under 10 s, without a numpy
RuntimeWarning.  docs/reliability.md states the counts.
"""

from __future__ import annotations

import os
import re

import pytest

from rbtools.files.rover import MAX_FILE_BYTES, PAPER_ROVER_FILE, RoverFileError, load_rover_file
from tests.cli.test_fuzz_cli import run_cli, strict_json

PAPER = PAPER_ROVER_FILE.read_text()
#: (table, key, value) of every number and flag of the paper's file
KEYS = [
    (m.group(1), m.group(2))
    for m in re.finditer(r"^(\w+) = ([^#\n]+?)\s*(?:#.*)?$", PAPER, re.M)
    if m.group(1) not in ("name", "description")
]


def with_value(key: str, value: str) -> str:
    """The paper's file with ``key = value`` instead of its own value."""
    return re.sub(rf"^{key} = [^#\n]+", f"{key} = {value}", PAPER, count=1, flags=re.M)


def without(key: str) -> str:
    return re.sub(rf"^{key} = .*\n", "", PAPER, count=1, flags=re.M)


#: the unit suffixes of the paper's file, longest first
UNITS = ("_Nmm_per_rad", "_m_per_s2", "_Nmm", "_deg", "_mm", "_kg")

#: values every key is given
VALUES = [
    "0",
    "-0",
    "-1",
    "1e308",
    "-1e308",
    "1e-320",
    "nan",
    "inf",
    "-inf",
    "1e400",
    "1" + "0" * 400,
    "-" + "1" + "0" * 400,
    '"72.5"',
    "true",
    "[1, 2]",
    "{ a = 1 }",
    "1979-05-27",
    "0x10",
    "1e6",
    "1e-6",
]


#: values that are in range for some keys (the others are refused for every key)
SOME_IN_RANGE = {"0", "-0", "-1", "1e-320", "0x10", "1e6", "1e-6", "true"}


def text_cases() -> list[tuple[str, str, tuple[str, ...]]]:
    """(id, file text, names the error must contain besides the file)."""
    cases = []
    for key, _ in KEYS:
        for v in VALUES:
            tag = "?" if v in SOME_IN_RANGE else "="
            cases.append((f"{key}{tag}{v[:12]}", with_value(key, v), (key, "flat ground")))
        if key not in ("g_m_per_s2", "e_mm") and key.split("_")[0] not in ("spring", "static"):
            cases.append((f"missing {key}", without(key), (key.split("_")[0],)))
        unit = next((u for u in UNITS if key.endswith(u)), "")
        field = key[: len(key) - len(unit)]
        if unit:
            cases.append(
                (f"{key} without unit", PAPER.replace(f"\n{key} =", f"\n{field} =", 1), (field,))
            )
        cases.append((f"{key} in cm", PAPER.replace(f"\n{key} =", f"\n{field}_cm =", 1), (field,)))
        line = next(ln for ln in PAPER.splitlines() if ln.startswith(key + " "))
        cases.append((f"{key} twice", PAPER.replace(line, line + "\n" + line, 1), (key,)))
    cases += [
        ("empty", "", ("L1",)),
        ("only a comment", "# nothing\n", ("L1",)),
        ("unclosed table", PAPER.replace("[geometry]", "[geometry"), ("line",)),
        ("no value", PAPER.replace("L1_mm = 72.5", "L1_mm = "), ("line",)),
        ("no equals", PAPER.replace("L1_mm = 72.5", "L1_mm 72.5"), ("line",)),
        ("bad float", PAPER.replace("L1_mm = 72.5", "L1_mm = 7.2.5"), ("line",)),
        ("unterminated string", PAPER.replace('name = "paper"', 'name = "paper'), ("line",)),
        ("bad escape", PAPER.replace('name = "paper"', 'name = "pa\\qper"'), ("line",)),
        ("table twice", PAPER + "\n[geometry]\nL1_mm = 1\n", ("geometry",)),
        ("unknown table", PAPER + "\n[motor]\nstall_torque_Nm = 1\n", ("motor",)),
        ("unknown key", PAPER.replace("[mass]", "[mass]\nmass_total_kg = 1"), ("mass_total_kg",)),
        ("key in the wrong table", PAPER.replace("[mass]", "r_m = 0.03\n[mass]"), ("r_m",)),
        ("key at the top", "L1_mm = 72.5\n" + PAPER, ("L1_mm",)),
        (
            "geometry not a table",
            PAPER.replace("[geometry]", "geometry = 3\n[geometry2]"),
            ("geometry",),
        ),
        ("name not a string", PAPER.replace('name = "paper"', "name = 3"), ("name",)),
        ("two units", PAPER.replace("L2_mm = 72.5", "L2_mm = 72.5\nL2_m = 0.0725"), ("L2",)),
        ("r above the span", with_value("r_mm", "200"), ("r_mm", "L1_mm", "gamma_deg")),
        ("gamma in rad as deg", with_value("gamma_deg", "1.5708"), ("gamma_deg", "gamma_rad")),
        (
            "no weight",
            with_value("m_body_kg", "0").replace("m_wheel_kg = 0.052", "m_wheel_kg = 0"),
            ("m_body_kg", "m_wheel_kg"),
        ),
        ("dynamic above static", with_value("dynamic", "0.6"), ("dynamic",)),
        ("huge friction", with_value("static", "1e308"), ("static",)),
        (
            "flat ground impossible",
            with_value("L3_mm", "20").replace("L4_mm = 56.23", "L4_mm = 20"),
            ("flat ground", "wheel C unreachable"),
        ),
        ("latin-1", PAPER.replace('"paper"', '"pap\xe9r"'), ("UTF-8",)),
        ("NUL bytes", PAPER.replace("[mass]", "[mass]\x00"), ("line",)),
        ("UTF-16", "\ufeff" + PAPER, ("UTF-8", "line")),
    ]
    return cases


TEXT_CASES = text_cases()

ENCODINGS = {"latin-1": "latin-1", "UTF-16": "utf-16"}


def _write(tmp_path, case_id: str, text: str):
    path = tmp_path / "rover file.toml"  # a space in the name: it must still be named
    path.write_bytes(text.encode(ENCODINGS.get(case_id, "utf-8"), errors="surrogateescape"))
    return path


def check_file(path, names: tuple[str, ...]) -> str:
    """load_rover_file, `rover` and `loads` on ``path``; "error" or "ok"."""
    try:
        load_rover_file(path)
        loaded = True
    except RoverFileError as exc:
        loaded = False
        assert str(path) in str(exc), exc
    kinds = set()
    for cmd in ("rover", "loads"):
        r = run_cli([cmd, "--rover", str(path), "--json", "--quiet"])
        assert not r.crash, f"{cmd} {path}: {r.crash}"
        assert not r.warned, r.warned
        if r.code == 2:
            lines = r.err.strip().splitlines()
            assert len(lines) == 1 and r.out == "", r.err
            assert "Traceback" not in r.err
            assert str(path) in lines[0], f"{cmd}: file not named: {lines[0]}"
            if not loaded or cmd == "rover":
                assert any(n in lines[0] for n in names), f"{cmd}: {names} not in {lines[0]}"
            kinds.add("error")
        else:
            assert r.code == 0, r.err
            assert loaded, f"{cmd} accepted what load_rover_file refused"
            assert "null_reasons" not in strict_json(r.out)
            kinds.add("ok")
    # `rover` refuses whatever `loads` (on flat ground) refuses, and the other way round
    assert len(kinds) == 1, f"rover and loads disagree on {path}"
    return kinds.pop()


@pytest.mark.parametrize("case", TEXT_CASES, ids=lambda c: c[0])
def test_bad_rover_files(tmp_path, case):
    case_id, text, names = case
    kind = check_file(_write(tmp_path, case_id, text), names)
    if "?" not in case_id:  # a value in range for some keys ("?") may be accepted
        assert kind == "error", case_id


def test_binary_files(tmp_path):
    rng = __import__("random").Random(11)
    for i in range(20):
        path = tmp_path / f"binary{i}.toml"
        path.write_bytes(bytes(rng.randrange(256) for _ in range(rng.randrange(1, 400))))
        assert check_file(path, ("UTF-8", "line", "L1")) == "error"


def test_not_regular_files(tmp_path):
    folder = tmp_path / "a folder.toml"
    folder.mkdir()
    assert check_file(folder, ("directory",)) == "error"
    if os.path.exists("/dev/null"):
        assert check_file("/dev/null", ("character device",)) == "error"
    if hasattr(os, "mkfifo"):  # in-process: a FIFO opened for reading would block here
        fifo = tmp_path / "fifo.toml"
        os.mkfifo(fifo)
        assert check_file(fifo, ("FIFO",)) == "error"
    big = tmp_path / "big.toml"
    big.write_text(PAPER + "#" * MAX_FILE_BYTES)
    assert check_file(big, ("bytes",)) == "error"
    assert check_file(tmp_path / "missing.toml", ("does not exist",)) == "error"
    loop = tmp_path / "loop.toml"
    loop.symlink_to(loop)
    assert check_file(loop, ("cannot be read",)) == "error"


def test_the_issue_cases_name_file_and_key(tmp_path):
    """issue 11's rover-file reproducers, word for word."""
    cases = [
        (with_value("L1_mm", "1" + "0" * 400), "[geometry] L1_mm"),
        (with_value("L1_mm", "1e308"), "[geometry] L1_mm"),
        (with_value("r_mm", "200"), "[geometry] r_mm = 200"),
        (with_value("gamma_deg", "1.5708"), "gamma_deg = 1.5708"),
        (PAPER.replace("L2_mm = 72.5", "L2_mm = 72.5\nL2_mm = 72.5"), "L2_mm is given twice"),
    ]
    for i, (text, want) in enumerate(cases):
        path = tmp_path / f"case{i}.toml"
        path.write_text(text)
        with pytest.raises(RoverFileError) as ei:
            load_rover_file(path)
        assert str(path) in str(ei.value) and want in str(ei.value), ei.value
    path = tmp_path / "latin1.toml"
    path.write_bytes(PAPER.replace('"paper"', '"pap\xe9r"').encode("latin-1"))
    with pytest.raises(RoverFileError, match="not UTF-8") as ei:
        load_rover_file(path)
    assert str(path) in str(ei.value)


def test_the_corpus_is_large():
    assert len(TEXT_CASES) >= 300

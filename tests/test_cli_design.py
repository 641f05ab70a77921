"""The ``rbtools sweep`` and ``rbtools design`` commands (issue 14): the table on disk is
the Python sweep's, the summary is strict JSON, an interrupted sweep directory resumes,
bad parameters are one line naming the parameter (exit 2)."""

import json
import math

import numpy as np
import pandas as pd
import pytest

import rbtools as rb
from rbtools import cli
from rbtools import design_sweep as sw

PAPER = rb.Rover.paper()
#: a small grid: 3 x 2 x 2 points, in the command's units and the library's SI
ARGS = ["--param", "L1_mm=60:85:3", "--param", "friction=0.45,0.7", "--param", "preload_nmm=0,13.5"]
GRID = {"L1": [0.06, 0.0725, 0.085], "friction": [0.45, 0.7], "preload": [0.0, 0.0135]}
METRICS = ("climbable_height", "load_disparity", "min_preload")


def run(capsys, *argv):
    try:
        code = cli.main(list(argv))
    except SystemExit as exc:  # argparse's refusals
        code = exc.code
    out, err = capsys.readouterr()
    return code, out, err


def strict(text: str):
    def refuse(name):
        raise ValueError(f"non-standard JSON constant {name}")

    return json.loads(text, parse_constant=refuse)


def sweep_json(capsys, *argv):
    code, out, err = run(capsys, "sweep", *argv, "--json", "--quiet")
    assert code == 0, err
    return strict(out)


def test_sweep_help_names_the_parameter_forms(capsys):
    with pytest.raises(SystemExit) as ei:
        cli.main(["sweep", "--help"])
    out = capsys.readouterr().out
    assert ei.value.code == 0
    for word in ("--param", "LOW:HIGH", "--design", "--scheduler", "--dir", "--out", "_mm"):
        assert word in out


@pytest.mark.parametrize("suffix", [".csv", ".parquet"])
def test_the_table_on_disk_is_the_python_sweep(capsys, tmp_path, suffix):
    if suffix == ".parquet":
        pytest.importorskip("pyarrow")
    path = tmp_path / f"t{suffix}"
    d = sweep_json(capsys, *ARGS, "--metrics", *METRICS, "--chunk-size", "5", "--out", str(path))
    want = rb.sweep(PAPER, GRID, METRICS, friction=0.55, chunk_size=5, progress=False)
    got = pd.read_csv(path) if suffix == ".csv" else pd.read_parquet(path)
    assert list(got.columns) == list(want.columns) == d["columns"]
    pd.testing.assert_frame_equal(got, want, check_exact=True)
    # the summary: counts, units in the keys, per-metric ranges and feasible fractions
    assert (d["points"], d["chunks"], d["chunks_resumed"]) == (12, 3, 0)
    assert d["parameters"]["L1"]["low_m"] == 0.06 and d["parameters"]["L1"]["values"] == 3
    assert d["parameters"]["preload"]["high_Nm"] == 0.0135
    h = d["metrics"]["climbable_height"]
    assert h["min_m"] == want["climbable_height"].min()
    assert h["max_m"] == want["climbable_height"].max()
    assert h["feasible_fraction"] == float((want["climbable_height"] > 0).mean())
    mp = d["metrics"]["min_preload"]
    assert mp["feasible_fraction"] == float(want["min_preload"].notna().mean())
    assert d["column_units"]["climbable_height"] == "m" and d["column_units"]["L1"] == "m"
    # friction and preload are swept: the assumptions do not claim one value of either
    a = d["assumptions"]
    assert "friction" not in a and "spring_preload_Nm" not in a
    assert a["mass_model"] == "wheels" and a["direction"] == "bogie_forward"


def test_lhs_and_sobol_designs_match_the_library(capsys, tmp_path):
    path = tmp_path / "s.csv"
    for design in ("lhs", "sobol"):
        d = sweep_json(capsys, "--param", "L2_mm=60:85", "--param", "gamma_deg=80:100",
                       "--design", design, "--n", "16", "--seed", "3", "--metrics",
                       "load_disparity", "--out", str(path))  # fmt: skip
        want = rb.sweep(PAPER, {"L2": (0.06, 0.085), "gamma": (math.radians(80),
                        math.radians(100))}, ("load_disparity",), design=design, n=16,
                        seed=3, progress=False)  # fmt: skip
        pd.testing.assert_frame_equal(pd.read_csv(path), want, check_exact=True)
        assert d["points"] == 16 and d["seed"] == 3 and d["design"] == design


def test_text_output_states_assumptions_and_the_rate(capsys):
    code, out, err = run(capsys, "sweep", "--param", "L1=0.06,0.07", "--metrics",
                         "load_disparity")  # fmt: skip
    assert code == 0, err
    assert sum(ln.startswith("assumptions:") for ln in out.splitlines()) == 1
    assert "2 points (grid)" in out and "points/s" in out and "load_disparity" in out
    assert "sweep [" in err  # the progress bar on stderr


def test_an_interrupted_sweep_directory_resumes(capsys, tmp_path, monkeypatch):
    folder = tmp_path / "run"
    argv = [*ARGS, "--metrics", *METRICS, "--chunk-size", "3", "--dir", str(folder)]
    full = rb.sweep(PAPER, GRID, METRICS, friction=0.55, chunk_size=3, progress=False)
    real = sw.evaluate_chunk
    calls = []

    def failing(spec, chunk):
        if len(calls) == 2:
            raise KeyboardInterrupt
        calls.append(1)
        return real(spec, chunk)

    monkeypatch.setattr(sw, "evaluate_chunk", failing)
    code, out, err = run(capsys, "sweep", *argv, "--quiet")
    assert code == 130 and "interrupted" in err
    assert len(list(folder.glob("chunk-*.parquet"))) == 2
    monkeypatch.setattr(sw, "evaluate_chunk", real)
    path = tmp_path / "t.parquet"
    d = sweep_json(capsys, *argv, "--out", str(path))
    assert (d["chunks"], d["chunks_resumed"], d["points_computed"]) == (4, 2, 6)
    pd.testing.assert_frame_equal(pd.read_parquet(path), full, check_exact=True)
    # a different sweep in the same folder is refused, naming --dir
    code, out, err = run(capsys, "sweep", "--param", "L1=0.06", "--dir", str(folder), "--quiet")
    assert code == 2 and "--dir" in err and len(err.strip().splitlines()) == 1


@pytest.mark.parametrize(
    "argv, names",
    [
        (["--param", "L9=0.06:0.08:3"], ("L9", "unknown sweep parameter")),
        (["--param", "L1_cm=6:8:3"], ("L1_cm", "unit")),
        (["--param", "L1=0.09:0.06:3"], ("L1", "above HIGH")),
        (["--param", "L1_mm=-60:80:3"], ("L1", "out of range")),
        (["--param", "r=-0.03"], ("r", "out of range")),
        (["--param", "friction=0,0.5"], ("friction", "out of range")),
        (["--param", "gamma_deg=0:90:3"], ("gamma", "out of range")),
        (["--param", "L1=0.06:0.08"], ("L1", "LOW:HIGH:N")),
        (["--param", "L1=0.06,0.07", "--design", "lhs", "--n", "4"], ("L1", "range")),
        (["--param", "L1=0.06:0.08", "--design", "sobol"], ("--n",)),
        (["--param", "L1=abc"], ("L1", "not a number")),
        (["--param", "L1"], ("L1", "NAME=")),
        (["--param", "preload=0", "--param", "spring_preload=0.01"], ("already swept",)),
        (["--param", "friction=0.5", "--friction", "0.6"], ("friction", "--friction")),
        (["--param", "L1=0.06", "--out", "t.txt"], ("--out",)),
        (["--param", "L1=0.06", "--n", "0"], ("--n",)),
        (["--param", "L1=0.06", "--chunk-size", "0"], ("--chunk-size",)),
        (["--param", "L1=0.06", "--metrics", "speed"], ("--metrics",)),
    ],
    ids=lambda v: " ".join(v) if isinstance(v, list) else "",
)
def test_bad_input_is_one_line_naming_the_parameter(capsys, argv, names):
    code, out, err = run(capsys, "sweep", *argv, "--json", "--quiet")
    assert code == 2 and out == ""
    lines = err.strip().splitlines()
    assert len(lines) == 1 and "Traceback" not in err
    assert all(n in lines[0] for n in names), lines[0]


def test_unit_suffixes_are_exact_shifts(capsys, tmp_path):
    """``L1_mm=72.5`` is 0.0725 m exactly (as the rover files read mm), ``preload_nmm``
    N*mm, ``gamma_deg`` degrees."""
    path = tmp_path / "u.csv"
    sweep_json(capsys, "--param", "L1_mm=72.5", "--param", "gamma_deg=90", "--param",
               "preload_nmm=13.5", "--metrics", "load_disparity", "--out", str(path))  # fmt: skip
    row = pd.read_csv(path).iloc[0]
    assert (row.L1, row.gamma, row.preload) == (0.0725, math.pi / 2, 0.0135)
    assert np.isfinite(row.load_disparity)

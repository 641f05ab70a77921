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
from rbtools.design import sweep as sw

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
        d = sweep_json(
            capsys,
            "--param",
            "L2_mm=60:85",
            "--param",
            "gamma_deg=80:100",
            "--design",
            design,
            "--n",
            "16",
            "--seed",
            "3",
            "--metrics",
            "load_disparity",
            "--out",
            str(path),
        )
        want = rb.sweep(
            PAPER,
            {"L2": (0.06, 0.085), "gamma": (math.radians(80), math.radians(100))},
            ("load_disparity",),
            design=design,
            n=16,
            seed=3,
            progress=False,
        )
        pd.testing.assert_frame_equal(pd.read_csv(path), want, check_exact=True)
        assert d["points"] == 16 and d["seed"] == 3 and d["design"] == design


def test_text_output_states_assumptions_and_the_rate(capsys):
    code, out, err = run(capsys, "sweep", "--param", "L1=0.06,0.07", "--metrics", "load_disparity")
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
    sweep_json(
        capsys,
        "--param",
        "L1_mm=72.5",
        "--param",
        "gamma_deg=90",
        "--param",
        "preload_nmm=13.5",
        "--metrics",
        "load_disparity",
        "--out",
        str(path),
    )
    row = pd.read_csv(path).iloc[0]
    assert (row.L1, row.gamma, row.preload) == (0.0725, math.pi / 2, 0.0135)
    assert np.isfinite(row.load_disparity)


# -- rbtools design ------------------------------------------------------------------------------
#: a small design run: two variables, one start, one epsilon level, a 4 x 4 map (nominal)
NOMINAL = ["--friction-margin", "0", "--tolerance-mm", "0"]
QUICK = [
    *NOMINAL,
    "--variables",
    "L1",
    "L3",
    "--starts",
    "1",
    "--front-points",
    "1",
    "--sensitivity-n",
    "8",
    "--map-n",
    "4",
]


def design_json(capsys, out, *argv):
    code, text, err = run(capsys, "design", "--out", str(out), *argv, "--json", "--quiet")
    assert code == 0, err
    return strict(text)


def test_design_help(capsys):
    with pytest.raises(SystemExit) as ei:
        cli.main(["design", "--help"])
    out = capsys.readouterr().out
    assert ei.value.code == 0
    for word in (
        "--objective",
        "--variables",
        "--bounds-fraction",
        "--max-wheelbase-mm",
        "--min-clearance-mm",
        "--front-points",
        "--map",
        "--out",
    ):
        assert word in out


@pytest.fixture(scope="module")
def quick_report(tmp_path_factory):
    out = tmp_path_factory.mktemp("design")
    code = cli.main(["design", "--out", str(out), *QUICK, "--json", "--quiet"])
    assert code == 0
    return out


def test_design_report_is_the_librarys_optimum(capsys, tmp_path):
    from rbtools.design.optimise import optimise_design
    from rbtools.design.verify import envelope

    d = design_json(capsys, tmp_path, *QUICK, "--max-wheelbase-mm", "230")
    bounds = {v: (0.7 * getattr(PAPER, v), 1.3 * getattr(PAPER, v)) for v in ("L1", "L3")}
    opt = optimise_design(
        PAPER,
        "climbable_height",
        ("L1", "L3"),
        bounds,
        0.55,
        starts=1,
        constraints={"max_wheelbase": 0.23},
    )
    assert d["optimum_value_m"] == pytest.approx(opt.value, rel=1e-9)
    assert d["start_value_m"] == pytest.approx(rb.climbable_height(PAPER, 0.55, tol=1e-9).height)
    for v, g in zip(opt.variables, opt.gradient):
        row = d["variables"][v]
        assert row["optimum_m"] == pytest.approx(getattr(opt.rover, v), rel=1e-9)
        assert row["gradient_m_per_m"] == pytest.approx(g, rel=1e-6, abs=1e-9)
        assert row["lower_m"] == pytest.approx(bounds[v][0]) and row["start_m"] == getattr(PAPER, v)
    assert d["constraints"] == {"max_wheelbase_m": 0.23}
    assert d["optimum"]["wheelbase_m"] == pytest.approx(envelope(opt.rover)["wheelbase"])
    assert d["optimum"]["wheelbase_m"] <= 0.23 + 1e-9
    active = {a["constraint"]: a["multiplier"] for a in d["active_constraints"]}
    assert active.keys() == set(opt.active_constraints)
    assert all(m > 0 for m in active.values())
    assert d["verified"] and d["rover_file_round_trip"]
    assert isinstance(d["assumptions"], dict) and d["assumptions"]["friction"] == 0.55
    assert d["assumptions"]["drives"] == "propel"


def test_design_drives_option(capsys, tmp_path):
    from rbtools.design.optimise import optimise_design

    d = design_json(
        capsys,
        tmp_path,
        *QUICK[:9],
        "--front-points",
        "0",
        "--sensitivity-n",
        "0",
        "--map-n",
        "0",
        "--drives",
        "brake",
        "--no-verify-dynamics",
    )
    bounds = {v: (0.7 * getattr(PAPER, v), 1.3 * getattr(PAPER, v)) for v in ("L1", "L3")}
    opt = optimise_design(
        PAPER, "climbable_height", ("L1", "L3"), bounds, 0.55, starts=1, drives="brake"
    )
    assert d["optimum_value_m"] == pytest.approx(opt.value, rel=1e-9)
    assert d["assumptions"]["drives"] == "brake"


def test_design_report_files(quick_report):
    out = quick_report
    for name in (
        "index.md",
        "index.html",
        "optimal_rover.toml",
        "data/design_front.csv",
        "data/design_sensitivity.csv",
        "data/design_map.csv",
    ):
        assert (out / name).is_file(), name
    for fig in ("design_geometry", "design_front", "design_sensitivity", "design_map"):
        assert (out / "figures" / f"{fig}.png").stat().st_size > 1000
        assert (out / "figures" / f"{fig}.svg").is_file()
    md = (out / "index.md").read_text()
    for heading in (
        "## The optimum against the start",
        "## Trade-off front",
        "## Sensitivity",
        "## Feasibility map",
    ):
        assert heading in md
    assert "figures/design_front.png" in md and "active constraint | multiplier" in md
    html = (out / "index.html").read_text()
    assert "<figure" in html and "figures/design_front.svg" in html and "<table>" in html
    m = pd.read_csv(out / "data" / "design_map.csv")
    assert len(m) == 16 and {"L1", "L3", "climbable_height", "feasible"} <= set(m.columns)


def test_the_optimal_rover_file_round_trips(capsys, quick_report):
    """optimal_rover.toml, read by the rover file reader, is the optimum: the same
    lengths (to 1e-12) and the same climbable height."""
    from rbtools.files.rover import load_rover_file

    rover, friction = load_rover_file(quick_report / "optimal_rover.toml")
    assert friction is None
    md = (quick_report / "index.md").read_text()
    assert "read back: identical" in md
    for f in ("r", "gamma", "beta", "m_body", "m_wheel", "g", "e"):
        assert getattr(rover, f) == pytest.approx(getattr(PAPER, f), rel=1e-12)
    assert rover.L1 != PAPER.L1 or rover.L3 != PAPER.L3  # the optimum moved
    h0 = rb.climbable_height(PAPER, 0.55, tol=1e-9).height
    h = rb.climbable_height(rover, 0.55, tol=1e-9).height
    assert f"| climbable step height (mm) | {1000 * h0:.3f} | {1000 * h:.3f} |" in md


def test_design_front_is_not_dominated(capsys, tmp_path):
    d = design_json(
        capsys,
        tmp_path,
        "--variables",
        "L1",
        "L2",
        "--starts",
        "1",
        "--front-points",
        "2",
        "--sensitivity-n",
        "0",
        "--map-n",
        "0",
        *NOMINAL,
    )
    pts = [p for p in d["front"] if p["pareto"]]
    assert len(d["front"]) == 6 and len(pts) >= 2
    for p in pts:  # a front point: no other point is at least as good on both
        assert not any(
            q["climbable_height_m"] > p["climbable_height_m"] + 1e-9
            and q["load_disparity"] < p["load_disparity"] - 1e-9
            for q in d["front"]
        )
    hi = max(d["front"], key=lambda p: p["climbable_height_m"])
    assert hi["climbable_height_m"] == pytest.approx(d["optimum_value_m"], rel=1e-6)
    assert d["sensitivity"] == [] and d["map"] is None


def test_design_load_disparity_objective(capsys, tmp_path):
    d = design_json(
        capsys,
        tmp_path,
        "--objective",
        "load_disparity",
        "--variables",
        "L1",
        "L2",
        "--starts",
        "1",
        "--front-points",
        "0",
        "--sensitivity-n",
        "0",
        "--map-n",
        "0",
        "--min-clearance-mm",
        "86",
    )
    assert d["optimum_value"] == pytest.approx(d["optimum"]["load_disparity"], abs=1e-8)
    assert d["optimum"]["clearance_m"] >= 0.086 - 1e-9
    assert d["constraints"] == {"min_clearance_m": 0.086}


@pytest.mark.parametrize(
    "argv, names",
    [
        (["--bounds-fraction", "1.5"], ("--bounds-fraction",)),
        (["--variables", "L9"], ("--variables",)),
        (["--map", "L1", "L1"], ("--map",)),
        (["--sensitivity-n", "3"], ("--sensitivity-n",)),
        (["--max-wheelbase-mm", "-5"], ("--max-wheelbase-mm",)),
        (["--min-clearance-mm", "500"], ("--min-clearance-mm",)),  # no design reaches it
        (
            ["--min-pivot-height-mm", "120", "--max-pivot-height-mm", "100"],
            ("--min-pivot-height-mm", "min_pivot_height"),
        ),
        (["--step-height-mm", "500"], ("--step-height-mm", "h_max")),
        (["--friction-margin", "0.55"], ("--friction-margin", "--friction 0.55")),
        (["--friction-margin", "-0.01"], ("--friction-margin",)),
        (["--tolerance-mm", "-1"], ("--tolerance-mm",)),
        (["--tolerance-mm", "11"], ("--tolerance-mm",)),
        (
            ["--objective", "load_disparity", "--friction-margin", "0.02"],
            ("--friction-margin", "climbable_height"),
        ),
    ],
    ids=lambda v: " ".join(v) if isinstance(v, list) else "",
)
def test_design_bad_input_is_one_line(capsys, tmp_path, argv, names):
    base = [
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
    ]
    if argv[0] == "--variables":
        base = base[3:]
    code, out, err = run(
        capsys, "design", "--out", str(tmp_path), *base, *argv, "--json", "--quiet"
    )
    assert code == 2 and out == ""
    lines = err.strip().splitlines()
    assert len(lines) == 1 and "Traceback" not in err
    assert any(n in lines[0] for n in names), lines[0]


@pytest.mark.slow
def test_readme_design_example_runs(capsys, monkeypatch, readme_robust):
    """The README's robust optimum: the numbers its comments print.  Its one
    ``rb.optimise_design`` call is the ``readme_robust`` fixture's (tests/support/
    problems.py, compared argument by argument), so that optimum, computed once per test
    run, answers it; any other call would run."""
    from rbtools.kernels import freshness
    from tests.support.problems import is_readme_robust

    real, calls = rb.optimise_design, []

    def optimise_design(*args, **kw):
        calls.append(is_readme_robust(*args, **kw))
        return readme_robust if calls[-1] else real(*args, **kw)

    monkeypatch.setattr(rb, "optimise_design", optimise_design)
    text = (freshness.ROOT / "README.md").read_text()
    block = text.split("## Designing the rover", 1)[1].split("```python", 1)[1].split("```")[0]
    assert len([ln for ln in block.splitlines() if ln.strip()]) <= 12
    exec(compile(block, "README.md", "exec"), {})
    assert calls == [True]
    out = capsys.readouterr().out.splitlines()
    value, nominal = (float(x) for x in out[0].split())
    worst, samples = out[1].split()
    assert round(value, 5) == 0.09852 and round(nominal, 4) == 0.1000
    assert float(worst) >= value - 1e-8 and int(samples) == 1017
    margins = eval(out[2])  # the phases' margins: a dict of floats
    assert all(round(m, 4) == 0.02 for m in margins.values())
    assert "[geometry]" in out and "L1_mm" in "\n".join(out)


def test_design_is_robust_by_default(capsys, tmp_path):
    """Without the options the optimum holds for friction - 0.02 and lengths +-0.5 mm:
    the guaranteed and nominal values printed, and the warning where they differ by more
    than 10 % (L1 and L3 alone cannot keep h = r for every corner)."""
    from rbtools.design import robust
    from rbtools.files.rover import load_rover_file

    argv = ["--variables", "L1", "L3", "--starts", "1", "--front-points", "0"]
    argv += ["--sensitivity-n", "0", "--map-n", "0", "--quiet"]
    code, out, err = run(capsys, "design", "--out", str(tmp_path), *argv)
    assert code == 0, err
    line = next(ln for ln in out.splitlines() if ln.startswith("climbable_height:"))
    assert "friction 0.53 = 0.55 - 0.02" in line and "L1 +-0.5 mm, L3 +-0.5 mm" in line
    guaranteed = float(line.split("guaranteed ", 1)[1].split(" mm")[0])
    nominal = float(line.split("nominal ", 1)[1].split(" mm")[0])
    assert "worst of 1005 rovers of the box" in line
    assert any(ln.startswith("phase margins") for ln in out.splitlines())
    warn = [ln for ln in out.splitlines() if ln.startswith("warning:")]
    assert (abs(nominal - guaranteed) > 0.1 * guaranteed) == bool(warn)
    rover, _ = load_rover_file(tmp_path / "optimal_rover.toml")
    g, *_ = robust.guaranteed(
        rover, ("L1", "L3"), np.full(2, 5e-4), 0.53, 0.53, "bogie_forward", "wheels", None
    )
    assert 1000 * g == pytest.approx(guaranteed, abs=2e-3)
    h = rb.climbable_height(rover, 0.55, tol=1e-9).height
    assert 1000 * h == pytest.approx(nominal, abs=2e-3)
    md = (tmp_path / "index.md").read_text()
    assert "Robust design: the guaranteed climbable height" in md
    assert ("**Warning:" in md) == bool(warn)


def test_sweep_on_a_two_worker_local_cluster_writes_the_local_table(capsys, tmp_path):
    distributed = pytest.importorskip("dask.distributed")
    argv = [
        "--param",
        "L1_mm=60:85",
        "--param",
        "L4_mm=45:65",
        "--design",
        "lhs",
        "--n",
        "40",
        "--metrics",
        "load_disparity",
        "min_friction",
        "--chunk-size",
        "10",
    ]
    sweep_json(capsys, *argv, "--out", str(tmp_path / "local.csv"))
    with distributed.LocalCluster(
        n_workers=2, threads_per_worker=1, processes=True, dashboard_address=None
    ) as cluster:
        d = sweep_json(
            capsys,
            *argv,
            "--scheduler",
            cluster.scheduler_address,
            "--out",
            str(tmp_path / "remote.csv"),
        )
    assert d["scheduler"] == cluster.scheduler_address and d["chunks"] == 4
    local, remote = (pd.read_csv(tmp_path / f"{k}.csv") for k in ("local", "remote"))
    pd.testing.assert_frame_equal(remote, local, check_exact=True)


def test_design_min_preload_objective(capsys, tmp_path):
    from rbtools.design.verify import least_preload

    d = design_json(
        capsys,
        tmp_path,
        "--objective",
        "min_preload",
        "--variables",
        "L1",
        "L4",
        "--bounds-fraction",
        "0.02",
        "--starts",
        "1",
        "--front-points",
        "0",
        "--sensitivity-n",
        "0",
        "--map-n",
        "0",
    )
    ref = least_preload(PAPER, 0.55, 0.55, PAPER.r, rb.Direction.of("bogie_forward"), "wheels")
    assert d["start_value_Nm"] == pytest.approx(ref, rel=1e-9)
    assert 0.01 < d["optimum_value_Nm"] < ref and d["verified"] and d["robust"] is None
    assert d["assumptions"]["step_height_m"] == PAPER.r


def test_design_slope_range_objective(capsys, tmp_path):
    from rbtools.design.verify import slope_limits_all

    argv = ["--objective", "slope_range", "--variables", "L1", "L2", "--starts", "1"]
    argv += ["--front-points", "0", "--sensitivity-n", "0", "--map-n", "0"]
    d = design_json(capsys, tmp_path, *argv)
    lo, hi = slope_limits_all(PAPER, "wheels")
    assert d["start_value_rad"] == pytest.approx(min(-lo, hi), abs=1e-10)
    assert d["optimum_value_rad"] > d["start_value_rad"] and d["verified"]
    assert "(maximised)" in (tmp_path / "index.md").read_text()


def test_design_checks_the_climb_in_simulation(capsys, tmp_path):
    """Where MuJoCo is installed the optimum's climb is simulated at 0.95x and 1.05x of
    its height (rbtools.dynamics.dynamic_agreement), the verdict in the text, the JSON
    and the report; --no-verify-dynamics skips it."""
    pytest.importorskip("mujoco")
    from rbtools.dynamics import dynamic_agreement
    from rbtools.files.rover import load_rover_file

    d = design_json(
        capsys,
        tmp_path / "a",
        *NOMINAL,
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
    )
    dyn = d["dynamics"]
    assert dyn["factors"] == [0.95, 1.05]
    assert dyn["height_mm"] == pytest.approx(1000 * d["optimum_value_m"], rel=1e-12)
    rover, _ = load_rover_file(tmp_path / "a" / "optimal_rover.toml")
    ref = dynamic_agreement(rover, d["optimum_value_m"], 0.55)
    assert dyn["verdict"] == ref.verdict and dyn["below"]["climbed"] == ref.below.climbed
    assert "Dynamics (MuJoCo" in (tmp_path / "a" / "index.md").read_text()
    d = design_json(capsys, tmp_path / "b", *QUICK, "--no-verify-dynamics")
    assert d["dynamics"] is None


def test_design_robust_json(capsys, tmp_path):
    argv = ["--variables", "L1", "--starts", "1", "--front-points", "0", "--sensitivity-n", "0"]
    argv += ["--map-n", "0", "--no-verify-dynamics", "--tolerance-mm", "0.2"]
    d = design_json(capsys, tmp_path, *argv)
    rob = d["robust"]
    assert rob["guaranteed_m"] == d["optimum_value_m"] and rob["nominal_m"] == d["nominal_value_m"]
    assert rob["friction"] == 0.55 and rob["friction_margin"] == 0.02
    assert rob["tolerance_m"] == {"L1": 0.0002} and rob["tolerance_rad"] == {}
    assert rob["samples"] == 1003 and rob["corners"] == 2
    assert rob["worst_m"] >= rob["guaranteed_m"] - 1e-8
    assert set(rob["phase_margins"]) == {"A", "B", "C"}
    assert d["assumptions"]["friction"] == pytest.approx(0.53)

"""The design-optimiser comparison study (studies/plot_design_comparison.py) and the
Sobol sensitivity indices of the sweep metrics (rbtools.design.sweep.sensitivity)."""

from __future__ import annotations

import importlib.util
import math
from pathlib import Path

import numpy as np
import pandas as pd
import pytest

import rbtools as rb
from rbtools.design import sweep as ds

STUDY = Path(__file__).resolve().parents[2] / "studies" / "plot_design_comparison.py"

pytest.importorskip("cma")
pytest.importorskip("pymoo")
pytest.importorskip("SALib")


def _study():
    spec = importlib.util.spec_from_file_location("rbtools_study_design_comparison", STUDY)
    mod = importlib.util.module_from_spec(spec)
    spec.loader.exec_module(mod)
    return mod


@pytest.fixture(scope="module")
def quick(tmp_path_factory):
    out = tmp_path_factory.mktemp("study") / "comparison.png"
    mod = _study()
    js = out.with_suffix(".json")
    assert mod.main([str(out), "--quick", "--json", str(js)]) == 0
    import json

    return mod, out, json.loads(js.read_text())


def test_quick_run_draws_the_figure_and_every_method_reaches_a_finite_best(quick):
    mod, out, d = quick
    assert out.exists() and out.stat().st_size > 0
    assert set(d["methods"]) == set(mod.METHODS)
    for name, m in d["methods"].items():
        for r in m["runs"]:
            assert math.isfinite(r["best_mm"]) and r["best_mm"] > 0, name
            assert r["evaluations"] >= 1 and r["wall_s"] >= 0
            xs, ys = r["curve"]
            assert np.all(np.diff(ys) >= 0) and np.all(np.diff(xs) > 0)
    # the black boxes spend the same budget, never more, and at least the gradient's
    g = d["methods"]["gradient (IPOPT)"]["runs"]
    for name in ("random search", "CMA-ES", "GA (pymoo)"):
        for r in d["methods"][name]["runs"]:
            assert r["evaluations"] == d["budget"] >= max(x["evaluations"] for x in g)
    assert g[0]["ipopt_callbacks"] >= g[0]["evaluations"]
    assert "| gradient (IPOPT) |" in mod.markdown(d)


def test_the_gradient_method_beats_random_search_at_the_same_budget(quick):
    _, _, d = quick
    g = max(r["best_mm"] for r in d["methods"]["gradient (IPOPT)"]["runs"])
    rnd = max(r["best_mm"] for r in d["methods"]["random search"]["runs"])
    assert g >= rnd
    assert g > d["paper_mm"]


def test_sobol_indices_of_a_known_function():
    names = ["L1", "L2", "L3"]
    pts = ds.saltelli_points({n: (0.0, 1.0) for n in names}, n=256, seed=1)
    df = pd.DataFrame(pts)
    assert len(df) == 256 * (len(names) + 2)
    df["y"] = 4 * df.L1 + 0.5 * df.L2  # L3 does nothing
    df["c"] = 1.0
    t = ds.sensitivity(df, names, ["y", "c"])
    assert list(t.columns) == ["S1", "S1_conf", "ST", "ST_conf"]
    assert t.shape == (2 * len(names), 4)
    y = t.loc["y"]
    assert y["S1"].idxmax() == "L1" and y["ST"].idxmax() == "L1"
    assert y.loc["L1", "S1"] == pytest.approx(64 / 65, abs=0.05)
    assert abs(y.loc["L3", "ST"]) < 1e-12
    assert (t.loc["c"].to_numpy() == 0).all()
    with pytest.raises(ValueError, match="Saltelli"):
        ds.sensitivity(df.sample(frac=1.0, random_state=0), names, ["y"])


def test_sensitivity_of_the_sweep_metrics():
    rv = rb.Rover.paper()
    par = {"e": (-0.01, 0.01), "spring_k": (0.0, 0.05), "L4": (0.95 * rv.L4, 1.05 * rv.L4)}
    df = ds.sensitivity_sweep(rv, par, ("load_disparity", "climbable_height"), n=32)
    assert len(df) == 32 * (len(par) + 2)
    t = ds.sensitivity(df)
    assert t.shape == (2 * len(par), 4)
    assert set(t.index.get_level_values(0)) == {"load_disparity", "climbable_height"}
    ld = t.loc["load_disparity"]
    assert ld["ST"].idxmax() == "e"  # the payload's eccentricity decides the flat loads
    fig = ds.plot_sensitivity(t)
    assert len(fig.axes) == 2


def test_the_report_redraws_the_stored_comparison(tmp_path):
    from rbtools.report import design as D
    from rbtools.report.core import Context, Section

    stored = D.data_dir("reports/data") / D.COMPARISON_JSON
    if not stored.is_file():
        pytest.skip("no stored comparison (run studies/plot_design_comparison.py)")
    ctx = Context(out=tmp_path)
    sec = Section("t")
    text = D._comparison(ctx, sec)
    assert "| gradient (IPOPT) |" in text and "| CMA-ES |" in text
    assert (ctx.figures / "design_comparison.png").is_file()
    assert (ctx.data / D.COMPARISON_JSON).is_file()
    assert sec.figures[-1][0] == "design_comparison.png"

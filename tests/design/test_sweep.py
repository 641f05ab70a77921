"""Design sweeps (issue 14): the table against the scalar functions, the designs of
experiments, interrupted sweeps that resume, and a 2-worker Dask cluster."""

import numpy as np
import pandas as pd
import pytest

import rbtools as rb
from rbtools.design import sweep as sw

PAPER = rb.Rover.paper()
GRID = {"L1": [0.06, 0.0725, 0.085], "friction": [0.45, 0.7], "preload": [0.0, 0.0135]}


def test_grid_sweep_equals_the_scalar_functions(capsys):
    df = rb.sweep(PAPER, GRID, chunk_size=5)
    assert len(df) == 12 and list(df.columns[:3]) == ["L1", "friction", "preload"]
    assert {
        "min_preload",
        "min_friction",
        "climbable_height",
        "flat_load_A",
        "load_disparity",
    } <= set(df.columns)
    assert "sweep [" in capsys.readouterr().err  # the progress bar
    for _, row in df.iloc[[0, 5, 11]].iterrows():
        rv = PAPER.with_(L1=row.L1, spring_preload=row.preload)
        assert row.climbable_height == pytest.approx(
            rb.climbable_height(rv, row.friction).height, abs=1e-12
        )
        assert row.min_friction == pytest.approx(rb.min_friction(rv).friction, rel=1e-9)
        assert row.min_preload == pytest.approx(
            rb.min_preload(PAPER.with_(L1=row.L1), row.friction), rel=1e-12
        )
        flat = rb.static_reactions(rv, rb.flat_pose(rv)).vertical
        assert (row.flat_load_A, row.flat_load_B, row.flat_load_C) == pytest.approx(flat)


@pytest.mark.parametrize("design", ["lhs", "sobol"])
def test_space_filling_designs_are_seeded_and_in_bounds(design):
    box = {"L1": (0.05, 0.09), "step_height": (0.01, 0.04)}
    a = sw.points(box, design, n=64, seed=7)
    b = sw.points(box, design, n=64, seed=7)
    assert all(np.array_equal(a[k], b[k]) for k in box)
    for k, (lo, hi) in box.items():
        assert a[k].shape == (64,) and (a[k] >= lo).all() and (a[k] <= hi).all()
    df = rb.sweep(
        PAPER, box, ("min_friction", "load_disparity"), design=design, n=64, seed=7, progress=False
    )
    assert len(df) == 64 and df["load_disparity"].notna().all()


def test_an_interrupted_sweep_resumes(tmp_path, monkeypatch):
    full = rb.sweep(PAPER, GRID, chunk_size=3, progress=False)
    real = sw.evaluate_chunk
    calls = []

    def failing(spec, chunk):
        if len(calls) == 2:
            raise KeyboardInterrupt("stopped")
        calls.append(1)
        return real(spec, chunk)

    monkeypatch.setattr(sw, "evaluate_chunk", failing)
    with pytest.raises(KeyboardInterrupt):
        rb.sweep(PAPER, GRID, chunk_size=3, directory=tmp_path, progress=False)
    assert len(list(tmp_path.glob("chunk-*.parquet"))) == 2
    calls.clear()
    counted = []

    def counting(spec, chunk):
        counted.append(1)
        return real(spec, chunk)

    monkeypatch.setattr(sw, "evaluate_chunk", counting)
    resumed = rb.sweep(PAPER, GRID, chunk_size=3, directory=tmp_path, progress=False)
    assert len(counted) == 2  # 4 chunks, 2 kept on disk
    pd.testing.assert_frame_equal(resumed, full)
    counted.clear()
    again = rb.sweep(PAPER, GRID, chunk_size=3, directory=tmp_path, progress=False)
    assert not counted
    pd.testing.assert_frame_equal(again, full)
    with pytest.raises(ValueError, match="another sweep"):
        rb.sweep(PAPER, {"L1": [0.07]}, directory=tmp_path, progress=False)


def test_bad_sweeps_are_refused():
    with pytest.raises(ValueError, match="unknown sweep parameter"):
        rb.sweep(PAPER, {"mass": [1.0]})
    with pytest.raises(ValueError, match="metrics"):
        rb.sweep(PAPER, {"L1": [0.07]}, metrics=("speed",))
    with pytest.raises(ValueError, match="low, high"):
        rb.sweep(PAPER, {"L1": [0.06, 0.07, 0.08]}, design="lhs", n=4)


def test_a_two_worker_local_cluster_gives_the_same_table():
    distributed = pytest.importorskip("dask.distributed")
    params = {"L1": (0.06, 0.085), "L4": (0.045, 0.065), "friction": (0.45, 0.75)}
    local = rb.sweep(PAPER, params, design="lhs", n=96, seed=1, chunk_size=24, progress=False)
    with distributed.LocalCluster(
        n_workers=2, threads_per_worker=1, processes=True, dashboard_address=None
    ) as cluster:
        remote = rb.sweep(
            PAPER,
            params,
            design="lhs",
            n=96,
            seed=1,
            chunk_size=24,
            scheduler=cluster.scheduler_address,
            progress=False,
        )
    pd.testing.assert_frame_equal(remote, local, check_exact=True)

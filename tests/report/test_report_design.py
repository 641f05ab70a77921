"""The design report section: Fig. 33 (reactions of Eq. 16 vs the torque on the wheels at
the minimum preload), its data, its comparisons and its coverage."""

import csv

import matplotlib
import pytest

import rbtools as rb
from rbtools.report import core, design
from rbtools.report import paper_values as P
from rbtools.report.core import Context

matplotlib.use("Agg")

FS = P.FRICTION_SECTION_6[0]


@pytest.fixture(scope="module")
def section(tmp_path_factory):
    out = tmp_path_factory.mktemp("report_design")
    return design.build(Context(out=out)), out


@pytest.fixture(scope="module")
def rows(section):
    _, out = section
    with open(out / "data" / "fig33_reactions_vs_torque.csv", newline="") as fh:
        return list(csv.DictReader(fh))


def test_fig33_figure_and_data_written(section, rows):
    sec, out = section
    names = [f for f, _ in sec.figures]
    assert "fig33_reactions_vs_torque.png" in names
    assert (out / "figures" / "fig33_reactions_vs_torque.png").stat().st_size > 20_000
    preloads = sorted({float(r["preload_Nmm"]) for r in rows})
    ours = 1000 * rb.min_preload(rb.Rover.paper(), FS, mass_model="body")
    assert preloads == pytest.approx([P.MIN_PRELOAD_NMM, ours], abs=1e-8)
    assert {r["drive_path"] for r in rows} == set(design.FIG33_PATHS)


@pytest.mark.parametrize("k", [7, 150, -1])
def test_fig33_data_are_against_step(rows, k):
    """A row of the CSV recomputed with rbtools.against_step at its drives and preload."""
    r = rows[k]
    rover = rb.Rover.paper().with_(spring_preload=float(r["preload_Nmm"]) / 1000)
    drive = (0.0, float(r["F_B_N"]), float(r["F_C_N"]))
    sc = rb.against_step(rover, "A", drive, FS, mass_model="body")
    for i, w in enumerate("ABC"):
        assert float(r[f"R_{w}Z_N"]) == pytest.approx(sc.vertical[i], abs=1e-8)
    assert float(r["R_AX_N"]) == pytest.approx(sc.push, abs=1e-8)
    # torque = r F in N*mm with r = 33 mm (Table I)
    assert float(r["T_B_Nmm"]) == pytest.approx(33.0 * drive[1], abs=1e-5)
    assert float(r["T_mean_Nmm"]) == pytest.approx(33.0 * (drive[1] + drive[2]) / 2, abs=1e-5)


def test_fig33_marked_points(rows):
    """At the row marked "Eq. 10 equality", R_AZ = f (F_B + F_C); at the row marked
    "grip limit", the wheel named is at its grip limit (against_step's margins)."""
    marked = [r for r in rows if r["event"]]
    assert len(marked) == 7  # 2 per (preload, path), merged into one at min_preload's
    for r in marked:
        rover = rb.Rover.paper().with_(spring_preload=float(r["preload_Nmm"]) / 1000)
        drive = (0.0, float(r["F_B_N"]), float(r["F_C_N"]))
        m = rb.against_step(rover, "A", drive, FS, mass_model="body").margins
        if "Eq. 10 equality" in r["event"]:
            assert float(r["R_AZ_N"]) == pytest.approx(float(r["f_R_AX_N"]), abs=1e-7)
            assert m["A grip"] == pytest.approx(0.0, abs=1e-7)
        if "grip limit" in r["event"]:
            wheels = "BC" if "B and C" in r["event"] else r["event"][-1]
            for w in wheels:
                assert m[f"{w} grip"] == pytest.approx(0.0, abs=1e-7)


def test_fig33_proportional_path_is_min_preloads_rule():
    """At s = 1 the drives are those of min_preload_solution (grip_limit), and at its
    preload Eq. 10 becomes an equality exactly there; with 13.5 N*mm it does not."""
    rover = rb.Rover.paper()
    sol = rb.min_preload_solution(rover, FS, mass_model="body")
    c = design.fig33_curve(rover, FS, sol.preload_nmm, "grip_limit", n=11)
    k = list(c.param).index(1.0)
    assert tuple(c.drives[k]) == pytest.approx(sol.drives, abs=1e-9)
    assert c.vertical[k, 0] == pytest.approx(sol.face_friction_needed, abs=1e-9)
    assert c.holds_at_engagement and c.equality == c.engagement
    p = design.fig33_curve(rover, FS, P.MIN_PRELOAD_NMM, "grip_limit", n=11)
    assert not p.holds_at_engagement and p.equality > p.engagement
    assert p.excess > 0.05  # N: A still slides down the face at the grip limits


def test_fig33_comparisons(section):
    sec, _ = section
    (tb,) = [t for t in sec.tables if t.title.startswith("Fig. 33")]
    by = {c.item: c for c in tb.rows}
    paper = [c for i, c in by.items() if "13.50 N*mm (paper)" in i]
    assert len(paper) == 2
    for c in paper:
        assert c.paper == "yes" and c.ours == "no" and c.erratum == "e20"
    (ours,) = [c for i, c in by.items() if "(min_preload), torques in proportion" in i]
    assert ours.matches
    anchors = core.errata_anchors()
    assert all(c.erratum in anchors for c in tb.rows if c.erratum)


def test_fig33_is_covered(section):
    sec, _ = section
    cov = {c.item: c for c in core.coverage([sec])}
    fig33 = cov["Fig. 33"]
    assert fig33.sections == (sec.title,)
    assert fig33.compared >= 5 and fig33.figures >= 1

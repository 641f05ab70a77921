"""The whole-rover report section: it builds, its figures and data exist, its table has a
row per shipped whole rover, and it adds nothing to the summary counts."""

import csv
import math

import matplotlib
import numpy as np
import pytest

from rbtools.full import model as F
from rbtools.report import SECTIONS, core, whole
from rbtools.report.core import Context

matplotlib.use("Agg")


@pytest.fixture(scope="module")
def section(tmp_path_factory):
    out = tmp_path_factory.mktemp("report_whole")
    return whole.build(Context(out=out)), out


def test_registered_between_design_and_dynamics():
    i = SECTIONS.index("rbtools.report.whole")
    assert SECTIONS[i - 1] == "rbtools.report.design"
    assert SECTIONS[i + 1] == "rbtools.report.dynamics"


def test_section_builds_with_its_figures_and_data(section):
    sec, out = section
    assert sec.title.startswith("The whole rover")
    names = [f for f, _ in sec.figures]
    assert names == [whole.TOP_PNG, whole.TIP_PNG, whole.TURN_PNG]
    for f in names:
        assert (out / "figures" / f).stat().st_size > 20_000
        assert (out / "figures" / f).with_suffix(".svg").is_file()
    for f in (whole.LOADS_CSV, whole.TIP_CSV, whole.TURN_CSV, whole.TABLE_CSV):
        assert (out / "data" / f).stat().st_size > 0


def test_informative_only(section):
    sec, _ = section
    assert sec.comparisons() == []  # the summary counts stay as they are
    assert core.summary([sec]) == (0, 0, 0)


def test_table_has_a_row_per_rover(section):
    sec, out = section
    assert core.markdown_tables(sec.intro) == 3
    for _, label in whole.ROVERS:
        rows = [ln for ln in sec.intro.splitlines() if ln.startswith(f"| {label} ")]
        # the rover table, the preload schedule and the one-sided obstacle
        assert len(rows) == 3, label
    with open(out / "data" / whole.TABLE_CSV, newline="") as fh:
        table = list(csv.DictReader(fh))
    assert [r["rover_file"] for r in table] == [f for f, _ in whole.ROVERS]
    for r in table:
        loads = sum(float(r[f"flat_{n}_N"]) for n in F.FULL_WHEELS)
        assert loads == pytest.approx(float(r["weight_N"]), rel=1e-7)
    cur = next(r for r in table if r["rover_file"] == "curiosity_chrono.toml")
    assert cur["tip_left_first"] == cur["tip_right_first"] == "-"
    assert "none lifts" in sec.intro and "12 mm above the ground" in sec.intro


def test_anchored_in_the_report(section):
    sec, _ = section
    md = core.report_markdown([sec], "header")
    for f in (whole.TOP_PNG, whole.TIP_PNG, whole.TURN_PNG):
        assert f'<a id="{core.figure_anchor(f)}"></a>' in md
    assert md.count('<a id="tab-') == 3


def test_one_sided_obstacle_full_beside_half(section):
    """The one-sided table's data are full_min_preload's (recomputed here) with the half
    rover's beside them: equal for the paper's rover (its sides decouple), the shifted
    centre of mass loads the pressed pivot by the lever rule, every row balanced."""
    from rbtools.full.step import full_min_preload

    sec, out = section
    assert "One-sided obstacle" in sec.intro
    with open(out / "data" / whole.ONE_SIDED_CSV, newline="") as fh:
        rows = list(csv.DictReader(fh))
    assert {r["rover_file"] for r in rows} == {f for f, _ in whole.ROVERS}
    assert len(rows) == (len(whole.ROVERS) + 1) * len(whole.ONE_SIDED_FRICTIONS)
    for r in rows:
        assert r["error"] == ""
        fr = F.FullRover.from_toml(f"rovers/{r['rover_file']}")
        assert float(r["max_residual"]) < 1e-9 * fr.weight  # N and N*m against W
        if "cg" in r["case"]:
            fr = fr.with_(cg=(fr.cg[0], whole.CG_SHIFT, fr.cg[2]))
            half = float(r["half_body_weight_N"])
            yD = fr.half_tracks[3]
            assert float(r["pivot_load_pressed_N"]) == pytest.approx(
                half * (yD + whole.CG_SHIFT) / yD, rel=1e-12
            )
            assert float(r["full_min_preload_Nm"]) > float(r["half_rover_min_preload_Nm"])
        sol = full_min_preload(fr, friction=float(r["friction"]))
        assert float(r["full_min_preload_Nm"]) == pytest.approx(sol.preload, rel=1e-8)
        assert float(r["half_rover_min_preload_Nm"]) == pytest.approx(sol.half_rover, rel=1e-8)
        if r["rover_file"] == "paper_full.toml" and "cg" not in r["case"]:
            assert r["full_min_preload_Nm"] == r["half_rover_min_preload_Nm"]
            assert r["decoupled"] == "yes"


def test_first_loss_is_the_first_crossing():
    """The section's tip-over angles (rbtools.full.model.tip_over) are the first slope at which
    a wheel unloads, also where the load comes back (the paper's rover, ground falling
    at 135 deg)."""
    rv = F.FullRover.paper()
    pose = F.full_pose(rv, np.zeros(6))
    az = math.radians(135)
    t = F.tip_over(rv, az)
    grid = np.radians(np.arange(0.0, t.degrees, 0.05))
    least = [F.full_static_reactions(rv, pose, F.slope_gravity(a, az)).normal.min() for a in grid]
    assert min(least) > 0
    Z = F.full_static_reactions(rv, pose, F.slope_gravity(t.angle + 1e-6, az)).normal
    assert Z.min() < 0 and t.wheel == F.FULL_WHEELS[int(np.argmin(Z))]
    for d in ("left", "forward"):
        a = F.tip_over(rv, whole.DIRECTIONS[d]).angle
        assert a == pytest.approx(F.tip_over(rv, d).angle, abs=1e-8)

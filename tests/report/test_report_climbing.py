"""The Sections 3-5 report section: it builds, writes its figures and data, and every
difference it shows links an erratum that docs/errata.md defines."""

import csv

import matplotlib
import pytest

from rbtools.report import SECTIONS
from rbtools.report.core import Context, errata_anchors

matplotlib.use("Agg")


@pytest.fixture(scope="module")
def section(tmp_path_factory):
    from rbtools.report import climbing

    out = tmp_path_factory.mktemp("report")
    return climbing.build(Context(out=out)), out


def test_registered():
    assert "rbtools.report.climbing" in SECTIONS


def test_figures_and_data_written(section):
    sec, out = section
    assert len(sec.figures) == 8
    for fname, _ in sec.figures:
        assert (out / "figures" / fname).stat().st_size > 10_000
        rows = list(csv.reader(open(out / "data" / fname.replace(".png", ".csv"))))
        assert len(rows) == 402 and rows[0][0].startswith("F_")
    assert (out / "data" / "step_phases_summary.csv").is_file()


def test_every_difference_is_explained_by_an_existing_erratum(section):
    sec, _ = section
    have = errata_anchors()
    for c in sec.comparisons():
        if not c.matches:
            assert c.erratum, c.item
        if c.erratum:
            assert c.erratum in have, c.erratum


def test_key_verdicts(section):
    sec, _ = section
    rows = {c.item: c for c in sec.comparisons()}
    assert rows["Fig. 13 (f = 0.5, F_B = 0): can A begin to climb?"].matches
    assert rows["Fig. 15 (f = 1): can A begin to climb?"].matches
    fig19 = rows["Fig. 19 (M_k0 = 3 N*mm, F_B = 0.1 N, f = 0.5): can A begin?"]
    assert fig19.ours == "cannot start" and not fig19.matches and fig19.erratum == "e12"
    assert not rows[
        "Eq. 16 line 1: R'_AZ (W = 6.435 N, F_B = 0.1 N, F_C = 1 N, M_k0 = 3 N*mm)"
    ].matches

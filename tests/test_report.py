"""The reproduction report: driver, summary, coverage, errata links, writers."""

import io
import re
from pathlib import Path

import pytest

from rbtools.report import SECTIONS, Comparison, Context, Section, Table, core
from rbtools.report import __main__ as driver


@pytest.fixture(scope="module")
def report(tmp_path_factory):
    """The report written once (without the dynamic scenarios) into a temporary folder."""
    return driver.write_report(tmp_path_factory.mktemp("report"))


@pytest.fixture(scope="module")
def built(report):
    return report.out, report.status


@pytest.fixture(scope="module")
def sections(report):
    return report.sections, report.failed


def test_report_builds_every_section(built, sections):
    out, status = built
    secs, failed = sections
    assert failed == [], f"sections failed to build: {failed}"
    assert status == 0
    assert len(secs) == len(SECTIONS) + 1
    for name in ("index.md", "index.html", "errata.html"):
        assert (out / name).is_file()


def test_driver_main_writes_and_reports(tmp_path, capsys, monkeypatch):
    monkeypatch.setattr(driver, "SECTIONS", ["rbtools.report.statics"])
    assert driver.main(["--out", str(tmp_path), "--quiet"]) == 0
    out, err = capsys.readouterr()
    assert "match" in out and err == ""  # --quiet: no progress
    assert (tmp_path / "index.md").is_file() and (tmp_path / "errata.html").is_file()


def test_driver_main_fails_on_a_missing_anchor(tmp_path, capsys, monkeypatch):
    bad = Section("bad", tables=[Table("t", [Comparison("a", 1.0, 2.0, erratum="e999")])])
    monkeypatch.setattr(driver, "SECTIONS", [])
    monkeypatch.setattr(driver, "rover_section", lambda ctx: bad)
    assert driver.main(["--out", str(tmp_path), "--quiet"]) == 1
    assert "e999" in capsys.readouterr().err


def test_every_linked_erratum_exists(sections):
    secs, _ = sections
    anchors = core.errata_anchors()
    assert anchors, "docs/errata.md defines no anchors"
    used = {c.erratum for s in secs for c in s.comparisons() if c.erratum}
    assert used <= anchors, f"missing in docs/errata.md: {sorted(used - anchors)}"


def test_missing_anchor_is_detected():
    sec = Section("x", tables=[Table("t", [Comparison("a", 1.0, 2.0, erratum="e999")])])
    assert core.missing_errata_anchors([sec]) == ["e999"]


def test_summary_at_the_top_counts_the_comparisons(built, sections):
    out, _ = built
    secs, _ = sections
    total, ok, explained = core.summary(secs)
    md = (out / "index.md").read_text()
    first = md.split("\n## ", 1)[0]
    assert f"Summary: {ok} of {total} compared values match the paper" in first
    assert f"{explained} of them explained in the errata, {total - ok - explained} not" in first
    assert f"{ok} of {total}" in (out / "index.html").read_text()
    # every table row is counted once
    assert md.count("| match") + md.count("| differs") == total


def test_unexplained_differences_are_listed_at_the_top(built, sections):
    out, _ = built
    secs, _ = sections
    top = (out / "index.md").read_text().split("\n## ", 1)[0]
    for _, c in core.unexplained(secs):
        assert c.item in top


def test_every_figure_is_a_png_that_exists(built):
    out, _ = built
    md = (out / "index.md").read_text()
    figs = re.findall(r"!\[[^\]]*\]\(([^)]+)\)", md)
    assert figs, "the report has no figure"
    for f in figs:
        p = out / f
        assert p.is_file(), f
        assert p.read_bytes()[:8] == b"\x89PNG\r\n\x1a\n", f


def test_markdown_errata_links_resolve(built):
    out, _ = built
    md = (out / "index.md").read_text()
    anchors = core.errata_anchors()
    links = re.findall(r"\]\(([^)#]*errata[^)#]*)#([^)]+)\)", md)
    for link, anchor in links:  # relative to reports/ in the repository
        assert (core.ROOT / "reports" / link).resolve() == core.ERRATA_MD.resolve()
        assert anchor in anchors


def test_errata_html_keeps_every_anchor(built):
    out, _ = built
    page = (out / "errata.html").read_text()
    for a in core.errata_anchors():
        assert f"id='{a}'" in page, a


def test_coverage_table_lists_every_paper_result(built, sections):
    out, _ = built
    secs, _ = sections
    cov = {c.item: c for c in core.coverage(secs)}
    for item, _ in core.PAPER_RESULTS:
        assert item in cov
    assert cov["Table I"].sections and cov["Table II"].compared > 0
    assert cov["Fig. 10"].figures >= 1
    md = (out / "index.md").read_text()
    assert "## Coverage of the paper" in md
    assert md.count("| not covered |") == sum(
        not c.sections for c in cov.values() if c.item in dict(core.PAPER_RESULTS)
    )


@pytest.mark.parametrize(
    "text,refs",
    [
        ("Tables II-V", {"Table II", "Table III", "Table IV", "Table V"}),
        ("Table III c R_A", {"Table III"}),
        ("Table IV and Table V", {"Table IV", "Table V"}),
        ("Figs. 21, 22 and Eq. (20)", {"Fig. 21", "Fig. 22", "Eq. 20"}),
        ("Eqs. (12), (13)", {"Eq. 12", "Eq. 13"}),
        ("Fig. 10(a) slope range", {"Fig. 10"}),
        ("min_preload beside the paper", {"Min. preload"}),
        ("no reference here", set()),
    ],
)
def test_paper_refs(text, refs):
    assert core.paper_refs(text) == refs


def test_comparison_rules():
    assert Comparison("a", 1.0, 1.004, tol=0.005).matches
    assert not Comparison("a", 1.0, 1.006, tol=0.005).matches
    assert not Comparison("a", 1.0, float("nan"), tol=1.0).matches
    assert Comparison("a", "yes", "yes").matches and not Comparison("a", "yes", "no").matches
    assert Comparison("a", "x", "y", agree=True).matches
    assert Comparison("a", 1.0, 1.5).difference == "+0.5"


def test_section_interface_is_backward_compatible(tmp_path):
    """Section modules of other issues build these positionally and by keyword."""
    t = Table("t", [Comparison("Fig. 13 item", 1.0, 1.0, "N", 0.1)], "caption")
    s = Section("title", "intro", [t], [("f.png", "cap")], "after")
    assert s.comparisons() == t.rows
    ctx = Context(out=tmp_path)
    assert ctx.dynamics is False and ctx.figures.is_dir() and ctx.data.is_dir()
    with ctx.progress(3, "quiet by default") as p:  # silent, but usable
        p.update()


def test_progress_lines_when_not_a_terminal():
    buf = io.StringIO()
    with core.Progress(20, "sweep", stream=buf) as p:
        for _ in range(20):
            p.update()
    lines = buf.getvalue().splitlines()
    assert lines[0].startswith("sweep [") and "20/20" in lines[-1]
    assert 2 <= len(lines) <= 12  # about one line per 10 %, not one per item
    quiet = io.StringIO()
    with core.Progress(5, "x", stream=quiet, enabled=False) as p:
        p.update(5)
    assert quiet.getvalue() == ""


def test_failing_section_is_reported_not_hidden(tmp_path, monkeypatch):
    monkeypatch.setattr(driver, "SECTIONS", ["rbtools.report.does_not_exist"])
    secs, failed = driver.build_sections(Context(out=tmp_path))
    assert failed == ["rbtools.report.does_not_exist"]
    assert secs[-1].title.startswith("FAILED") and not secs[-1].comparisons()[0].matches


def test_markdown_to_html_subset():
    page = core.markdown_to_html(
        '<a id="e7"></a>\n## E7. Title with `code`\n\nSome **bold** text\ncontinued.\n\n'
        "    indented code\n\n- item one\n  wrapped\n- item two\n"
    )
    assert "<a id='e7'></a>" in page and "<h2>E7. Title with <code>code</code></h2>" in page
    assert "<p>Some <b>bold</b> text continued.</p>" in page
    assert "<pre>indented code</pre>" in page
    assert "<li>item one wrapped</li><li>item two</li>" in page


def test_report_folder_is_self_contained(built):
    """The HTML page links only files inside the report folder (or its own anchors)."""
    out, _ = built
    page = (out / "index.html").read_text()
    for ref in re.findall(r"(?:src|href)='([^']+)'", page):
        if ref.startswith("#"):
            continue
        target = ref.split("#", 1)[0]
        assert (out / target).is_file(), ref
        assert Path(out / target).resolve().is_relative_to(out.resolve())

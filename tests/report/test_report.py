"""The reproduction report: driver, summary, coverage, errata links, writers."""

import re
from pathlib import Path

import pytest

from rbtools.report import SECTIONS, Comparison, Context, Section, Table, core
from rbtools.report import __main__ as driver


@pytest.fixture(scope="module")
def report(paper_report):
    """The report written once per run (without the dynamic scenarios): conftest.py."""
    return paper_report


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
    ids = set(re.findall(r"""\bid=["']([^"']+)["']""", (out / "errata.html").read_text()))
    for a in core.errata_anchors():
        assert a in ids, a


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


def test_failing_section_is_reported_not_hidden(tmp_path, monkeypatch):
    monkeypatch.setattr(driver, "SECTIONS", ["rbtools.report.does_not_exist"])
    secs, failed = driver.build_sections(Context(out=tmp_path))
    assert failed == ["rbtools.report.does_not_exist"]
    assert secs[-1].title.startswith("FAILED") and not secs[-1].comparisons()[0].matches


def test_markdown_to_html():
    """The `markdown` library with tables; the errata's anchors stay in their headings,
    ``N*mm`` is no emphasis, tables are tables."""
    page = core.markdown_to_html(
        '<a id="e7"></a>\n## E7. Title with `code`\n\nSome **bold 3 N*mm** text, 4 N*mm\n'
        "continued, 5 N*mm.\n\n    indented code\n\n- item one\n  wrapped\n- item two\n\n"
        "| reading | M_k0 (N*mm) |\n|---|---|\n| **most faithful** | **23.62** |\n| f_d | 47.37 |\n"
    )
    assert '<a id="e7"></a>E7. Title with <code>code</code></h2>' in page
    assert "<strong>bold 3 N*mm</strong> text, 4 N*mm\ncontinued, 5 N*mm.</p>" in page
    assert "<em>" not in page
    assert "<pre><code>indented code\n</code></pre>" in page
    assert re.search(r"<li>item one\s+wrapped</li>\s*<li>item two</li>", page)
    assert page.count("<table>") == 1 and "|---|" not in page
    assert "<td><strong>most faithful</strong></td>" in page and "<td>47.37</td>" in page


def test_html_renders_every_markdown_table(built):
    """index.html is index.md rendered, errata.html docs/errata.md: one <table> per
    Markdown table, no pipe table left as text."""
    out, _ = built
    md = (out / "index.md").read_text()
    n_md = core.markdown_tables(md)
    n_tables = len(re.findall(r"^### ", md, flags=re.M))  # the comparison tables
    assert n_md >= n_tables + 1 >= 20  # ... the coverage table and those in section texts
    for page, source in ((out / "index.html", md), (out / "errata.html", core.ERRATA_MD)):
        text = page.read_text()
        src = source if isinstance(source, str) else source.read_text()
        assert text.count("<table") == core.markdown_tables(src) > 0, page.name
        assert not re.search(r"\|\s*:?-{3,}", text), f"a Markdown table left in {page.name}"
    errata = (out / "errata.html").read_text()
    assert "<td><strong>23.62</strong></td>" in errata  # the E20 table
    assert "<strong>" in errata and "<em>" not in errata  # N*mm (E31) is no emphasis


def test_every_table_and_figure_has_an_anchor_in_the_toc(built, sections):
    out, _ = built
    secs, _ = sections
    md = (out / "index.md").read_text()
    page = (out / "index.html").read_text()
    ids = re.findall(r"""\bid=["']([^"']+)["']""", page)
    assert len(ids) == len(set(ids)), "duplicate ids"
    toc = page.split('<ul id="toc">', 1)[1].split("</ul>\n</li>\n</ul>", 1)[0]
    links = re.findall(r'href="#([^"]+)"', toc)
    n_tables = sum(len(s.tables) for s in secs) + 1  # with the coverage table
    n_figures = sum(len(s.figures) for s in secs)
    tabs = [x for x in links if x.startswith("tab-") or x == core.COVERAGE_ANCHOR]
    figs = [x for x in links if x.startswith("fig-")]
    assert len(tabs) == core.markdown_tables(md) >= n_tables  # those in texts as well
    assert len(figs) == n_figures == len(re.findall(r"!\[[^\]]*\]\(", md))
    for s in secs:
        assert f'href="#{core._anchor(s.title)}"' in toc
    for fname, _ in (f for s in secs for f in s.figures):
        assert f'<figure id="{core.figure_anchor(fname)}">' in page, fname
    for tb in (t for s in secs for t in s.tables):  # the stable id of every comparison table
        assert f'<h3 id="{core.table_anchor(tb.title)}">' in page, tb.title


def test_every_internal_link_resolves(built):
    """Every link to an anchor of the page lands on an id of it (index.html), and every
    anchor link of index.md on an <a id> or a heading of it."""
    out, _ = built
    page = (out / "index.html").read_text()
    ids = set(re.findall(r"""\bid=["']([^"']+)["']""", page))
    hrefs = set(re.findall(r'href="#([^"]+)"', page))
    assert hrefs and hrefs <= ids, sorted(hrefs - ids)
    md = (out / "index.md").read_text()
    md_ids = set(re.findall(r'<a id="([^"]+)"></a>', md))
    md_ids |= {core._anchor(h) for h in re.findall(r"^## (.+)$", md, flags=re.M)}
    targets = set(re.findall(r"\]\(#([^) ]+)", md))
    assert targets <= md_ids, sorted(targets - md_ids)


def test_coverage_rows_link_the_tables_that_cover_them(built, sections):
    out, _ = built
    secs, _ = sections
    md = (out / "index.md").read_text()
    rows = {
        ln.split("|")[1].strip(): ln
        for ln in md.split(f"## {core.COVERAGE_TITLE}", 1)[1].splitlines()
        if ln.startswith("| ") and not ln.startswith("| paper ")
    }
    for c in core.coverage(secs):
        if c.item not in dict(core.PAPER_RESULTS):
            continue
        for t in c.tables:
            assert f"(#{core.table_anchor(t)} " in rows[c.item], (c.item, t)
        if c.compared:
            assert c.tables, c.item
    assert "(#tab-poses-tables-ii-v " in rows["Table II"]
    assert "(#fig-fig13-step " in rows["Fig. 13"]


def test_long_tables_fold(built):
    out, _ = built
    page = (out / "index.html").read_text()
    folds = re.findall(r"<details( open)?>\s*<summary>(\d+) rows", page)
    assert folds, "no long table folds"
    assert all(int(n) > core.LONG_TABLE_ROWS for _, n in folds)
    assert sum(bool(o) for o, _ in folds) == 1  # only the coverage table is open
    tables = re.findall(r"<table>(.*?)</table>", page, flags=re.S)
    long = [t for t in tables if t.count("<tr>") - 1 > core.LONG_TABLE_ROWS]
    assert len(long) == len(folds)


def test_every_figure_has_an_svg_the_html_shows(built):
    out, _ = built
    md = (out / "index.md").read_text()
    page = (out / "index.html").read_text()
    for f in re.findall(r"!\[[^\]]*\]\(([^)]+\.png)\)", md):
        svg = (out / f).with_suffix(".svg")
        assert svg.is_file(), svg
        head = svg.read_text()[:400]
        assert "<svg" in head and "<dc:date>" not in svg.read_text(), svg  # reproducible
        assert f'src="{f[:-4]}.svg"' in page, f


def test_anchors_are_stable():
    assert core.table_anchor("Poses (Tables II-V)") == "tab-poses-tables-ii-v"
    assert core.figure_anchor("fig13_step.png") == "fig-fig13-step"
    sec = Section(
        "S",
        tables=[Table("Same", []), Table("Same", [])],
        figures=[("a_b.png", "Fig. 1: x; more")],
        text_after="**Lead** text:\n\n| a |\n|---|\n| 1 |",
    )
    nav = core._navigation([sec])[0]
    assert nav.tables == ["tab-same", "tab-same-2"] and nav.figures == ["fig-a-b"]
    assert nav.text_after.startswith('<a id="tab-lead"></a>**Lead** text:')
    assert [e.label for e in nav.entries] == ["T1", "T2", "F1", "T3"]
    assert nav.entries[2].title == "Fig. 1: x"


def test_frames_are_shown_only_when_rendered_or_stored(tmp_path):
    from rbtools.report import dynamics

    assert dynamics._frames_caption(tmp_path, False, "") is None  # no file
    (tmp_path / "figures").mkdir()
    (tmp_path / "figures" / dynamics.FRAMES).write_bytes(b"png")
    assert "stored results" in dynamics._frames_caption(tmp_path, False, "")
    assert dynamics._frames_caption(tmp_path, True, "rendering skipped (egl): no GL") is None
    cap = dynamics._frames_caption(tmp_path, True, "rendered 4 frames with MUJOCO_GL=egl")
    assert "rendered in this run" in cap


def test_frames_of_the_stored_results_get_an_svg(tmp_path):
    import matplotlib

    matplotlib.use("Agg")
    import matplotlib.pyplot as plt

    from rbtools.report import dynamics

    png = tmp_path / dynamics.FRAMES
    fig = plt.figure(figsize=(3, 2), dpi=100)
    fig.savefig(png)
    plt.close(fig)
    dynamics._svg_beside(png)
    svg = png.with_suffix(".svg").read_text()
    assert svg.startswith('<svg xmlns="http://www.w3.org/2000/svg" width="300" height="200"')
    assert "data:image/png;base64," in svg


def test_report_folder_is_self_contained(built):
    """The HTML page links only files inside the report folder (or its own anchors)."""
    out, _ = built
    page = (out / "index.html").read_text()
    refs = re.findall(r"""(?:src|href)=["']([^"']+)["']""", page)
    assert any(r.startswith("figures/") for r in refs) and "errata.html" in str(refs)
    for ref in refs:
        if ref.startswith("#"):
            continue
        target = ref.split("#", 1)[0]
        assert (out / target).is_file(), ref
        assert Path(out / target).resolve().is_relative_to(out.resolve())

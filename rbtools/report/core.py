"""Building blocks of the reproduction report: comparisons, sections, writers.

A section module exposes ``build(ctx: Context) -> Section``; the driver
(:mod:`rbtools.report.__main__`) collects the sections, counts what matches and writes
``reports/index.md`` (figures as PNG) and ``reports/index.html``, the Markdown rendered
with the ``markdown`` library (figures as SVG): a table of contents of the sections,
tables and figures, a stable anchor on each (:class:`Entry`), coverage rows that link the
tables and figures of each result of the paper, long tables folded.
"""

from __future__ import annotations

import html
import math
import re
import xml.etree.ElementTree as etree
from collections.abc import Callable
from dataclasses import dataclass, field
from pathlib import Path

import markdown
from markdown.extensions import Extension
from markdown.inlinepatterns import SimpleTagInlineProcessor
from markdown.treeprocessors import Treeprocessor

from rbtools._resources import data_dir
from rbtools.progress import Progress


@dataclass(frozen=True)
class Comparison:
    """One printed number (or claim) of the paper beside ours.

    ``paper`` and ``ours`` are numbers in ``unit`` (or strings for a qualitative claim,
    then ``agree`` says whether they agree).  A numeric comparison matches when
    ``|ours - paper| <= tol``.  ``erratum`` is the anchor in docs/errata.md explaining a
    difference.
    """

    item: str
    paper: float | str
    ours: float | str
    unit: str = ""
    tol: float = 0.0
    erratum: str = ""
    note: str = ""
    agree: bool | None = None

    @property
    def matches(self) -> bool:
        if self.agree is not None:
            return self.agree
        if isinstance(self.paper, str) or isinstance(self.ours, str):
            return str(self.paper) == str(self.ours)
        return math.isfinite(self.ours) and abs(self.ours - self.paper) <= self.tol

    @property
    def difference(self) -> str:
        if isinstance(self.paper, str) or isinstance(self.ours, str):
            return ""
        return f"{self.ours - self.paper:+.4g}"


@dataclass
class Table:
    """A titled table of comparisons."""

    title: str
    rows: list[Comparison]
    caption: str = ""


@dataclass
class Section:
    title: str
    intro: str = ""
    tables: list[Table] = field(default_factory=list)
    figures: list[tuple[str, str]] = field(default_factory=list)  # (file name, caption)
    text_after: str = ""

    def comparisons(self) -> list[Comparison]:
        return [c for t in self.tables for c in t.rows]


def _quiet_progress(total: int, label: str = "") -> Progress:
    return Progress(total, label, enabled=False)


@dataclass
class Context:
    """What a section builder gets: where to write figures and data, and options.

    ``progress(total, label)`` returns a :class:`Progress` (a context manager with
    ``update()``) for long loops; the driver makes it visible, the default is silent.
    """

    out: Path
    dynamics: bool = False
    progress: Callable[..., Progress] = _quiet_progress

    @property
    def figures(self) -> Path:
        p = self.out / "figures"
        p.mkdir(parents=True, exist_ok=True)
        return p

    @property
    def data(self) -> Path:
        p = self.out / "data"
        p.mkdir(parents=True, exist_ok=True)
        return p


ROOT = Path(__file__).resolve().parent.parent.parent
ERRATA_MD = data_dir("docs") / "errata.md"  # the checkout's, or the installed package's
#: where the Markdown report (reports/index.md) links the errata
ERRATA_LINK = "../docs/errata.md"
#: the HTML report links its own rendering of the errata (written beside index.html)
ERRATA_HTML = "errata.html"

#: The paper's results (tables, figures with data, equations and numbers), for the
#: coverage table at the end of the report: (item, what it shows).
PAPER_RESULTS: list[tuple[str, str]] = [
    ("Table I", "rover geometry"),
    ("Table II", "poses and reactions, wheels on level ground"),
    ("Table III", "poses and reactions on slopes and wavy ground"),
    ("Table IV", "pose and reactions, wheel A on the step"),
    ("Table V", "pose and reactions, wheels A and B on the step"),
    ("Eq. 1", "eccentric payload on flat ground"),
    ("Fig. 10", "normal reactions vs ground angle"),
    ("Eq. 12", "wheel A against the step, rocker reactions"),
    ("Eq. 13", "wheel A against the step, bogie reactions"),
    ("Fig. 13", "wheel A against the step, f = 0.5, F_B = 0"),
    ("Fig. 15", "wheel A against the step, f = 1.0"),
    ("Fig. 16", "wheel A against the step, f = 0.5, F_B = 0.05 N"),
    ("Eq. 15", "spring terms of the reactions"),
    ("Eq. 16", "reactions with the spring"),
    ("Fig. 18", "normal reactions vs ground angle with a 10 N*mm preload"),
    ("Fig. 19", "effect of the preloaded spring, M_k0 = 3 N*mm"),
    ("Eq. 18", "reactions with A on top and B against the step"),
    ("Fig. 21", "wheel B against the step, wheel A idler"),
    ("Fig. 22", "wheel B against the step, F_A = 1 N"),
    ("Eq. 20", "geometric maximum step height"),
    ("Eq. 21", "reactions with C against the step"),
    ("Fig. 25", "wheel C against the step, no spring"),
    ("Fig. 26", "wheel C against the step, M_k0 = 3 N*mm, k = 20 N*mm/rad"),
    ("Fig. 28", "simulation: classic, front wheels against the step"),
    ("Fig. 29", "simulation: classic, middle wheels against the step"),
    ("Fig. 30", "simulation: classic, rear wheels against the step"),
    ("Fig. 31", "simulation: classic, f = 0.75/0.7"),
    ("Fig. 32", "simulation: modified, preload 13 N*mm"),
    ("Min. preload", "Section 6: minimum preload 13.5 N*mm"),
    ("Fig. 33", "reactions vs torque on the wheels with the minimum preload"),
    ("Fig. 34", "simulation: normal forces with and without the spring"),
]

_ROMAN = ["I", "II", "III", "IV", "V", "VI", "VII", "VIII", "IX", "X"]
_REF = re.compile(
    r"\b(Tables?|Figs?\.|Figures?|Eqs?\.|Equations?)\s*"
    r"(\(?[0-9IVX]+\)?(?:\s*(?:-|\.\.|,|and|to)\s*\(?[0-9IVX]+\)?)*)"
)


def paper_refs(text: str) -> set[str]:
    """The paper items a text mentions: ``"Tables II-V and Eq. (1), Figs. 21, 22"`` ->
    {"Table II", ..., "Table V", "Eq. 1", "Fig. 21", "Fig. 22"}.  "minimum preload" or
    "min_preload" counts as "Min. preload"."""
    out: set[str] = set()
    for kind, body in _REF.findall(text):
        k = {"T": "Table", "F": "Fig.", "E": "Eq."}[kind[0]]
        tokens = re.findall(r"[0-9IVX]+|-|\.\.|to", body)
        prev = None
        pending_range = False
        for tok in tokens:
            if tok in ("-", "..", "to"):
                pending_range = True
                continue
            if k == "Table" and tok not in _ROMAN:
                continue
            if k != "Table" and not tok.isdigit():
                continue
            if pending_range and prev is not None:
                if k == "Table":
                    a, b = _ROMAN.index(prev), _ROMAN.index(tok)
                    out.update(f"Table {_ROMAN[j]}" for j in range(a, b + 1))
                else:
                    out.update(f"{k} {j}" for j in range(int(prev), int(tok) + 1))
            else:
                out.add(f"{k} {tok}")
            prev, pending_range = tok, False
    low = text.lower()
    if "minimum preload" in low or "min_preload" in low:
        out.add("Min. preload")
    return out


def _fmt(v) -> str:
    if isinstance(v, str):
        return v
    if isinstance(v, bool):
        return "yes" if v else "no"
    return f"{v:.6g}"


def _status(c: Comparison) -> str:
    return "match" if c.matches else "differs"


def summary(sections: list[Section]) -> tuple[int, int, int]:
    """(compared values, matching, differing but explained by an erratum)."""
    comps = [c for s in sections for c in s.comparisons()]
    n_match = sum(c.matches for c in comps)
    n_explained = sum((not c.matches) and bool(c.erratum) for c in comps)
    return len(comps), n_match, n_explained


def unexplained(sections: list[Section]) -> list[tuple[str, Comparison]]:
    """(section title, comparison) of every difference without an erratum."""
    return [
        (s.title, c) for s in sections for c in s.comparisons() if not c.matches and not c.erratum
    ]


def errata_anchors(path: Path = ERRATA_MD) -> set[str]:
    """Anchors ``<a id="...">`` defined in docs/errata.md."""
    if not Path(path).is_file():
        return set()
    return set(re.findall(r"<a\s+id=[\"']([^\"']+)[\"']", Path(path).read_text()))


def missing_errata_anchors(sections: list[Section], path: Path = ERRATA_MD) -> list[str]:
    """Erratum anchors linked by comparisons that docs/errata.md does not define."""
    have = errata_anchors(path)
    used = {c.erratum for s in sections for c in s.comparisons() if c.erratum}
    return sorted(used - have)


@dataclass(frozen=True)
class Coverage:
    """Where a paper result appears in the report."""

    item: str
    what: str
    sections: tuple[str, ...]
    compared: int
    matching: int
    figures: int
    #: titles of the report's tables with a comparison that refers to it
    tables: tuple[str, ...] = ()
    #: file names of the report's figures whose caption refers to it
    figure_files: tuple[str, ...] = ()


def coverage(sections: list[Section]) -> list[Coverage]:
    """For every item of :data:`PAPER_RESULTS` (and any other the sections mention):
    the sections that mention it, and the comparisons, tables and figures that refer to
    it."""
    where: dict[str, list[str]] = {}
    comp: dict[str, list[Comparison]] = {}
    figs: dict[str, int] = {}
    tabs: dict[str, list[str]] = {}
    fig_files: dict[str, list[str]] = {}
    for s in sections:
        texts = [s.title, s.intro, s.text_after]
        for tb in s.tables:
            trefs = paper_refs(f"{tb.title} {tb.caption}")
            texts += [tb.title, tb.caption]
            for c in tb.rows:  # a comparison refers to what its item names, else its table's
                for r in paper_refs(c.item) or trefs:
                    comp.setdefault(r, []).append(c)
                    if tb.title not in tabs.setdefault(r, []):
                        tabs[r].append(tb.title)
                texts.append(c.item)
        for fname, cap in s.figures:
            for r in paper_refs(cap):
                figs[r] = figs.get(r, 0) + 1
                fig_files.setdefault(r, []).append(fname)
            texts.append(cap)
        for r in paper_refs("\n".join(texts)):
            where.setdefault(r, [])
            if s.title not in where[r]:
                where[r].append(s.title)
    known = dict(PAPER_RESULTS)
    items = [k for k, _ in PAPER_RESULTS] + sorted(set(where) - set(known))
    return [
        Coverage(
            k,
            known.get(k, "(mentioned)"),
            tuple(where.get(k, ())),
            len(comp.get(k, [])),
            sum(c.matches for c in comp.get(k, [])),
            figs.get(k, 0),
            tuple(tabs.get(k, ())),
            tuple(fig_files.get(k, ())),
        )
        for k in items
    ]


def _summary_lines(sections: list[Section]) -> list[str]:
    total, ok, explained = summary(sections)
    cov = [c for c in coverage(sections) if c.item in dict(PAPER_RESULTS)]
    n_cov = sum(bool(c.sections) for c in cov)
    lines = [
        f"Summary: {ok} of {total} compared values match the paper; {total - ok} differ, "
        f"{explained} of them explained in the errata, {total - ok - explained} not.",
        f"Coverage: {n_cov} of {len(cov)} results of the paper (tables, figures, "
        "equations) appear in this report; the table at the end says where.",
    ]
    return lines


def _md_link(c: Comparison) -> str:
    return f" ([erratum]({ERRATA_LINK}#{c.erratum}))" if c.erratum else ""


#: tables with more rows than this are collapsed in the HTML report (``<details>``)
LONG_TABLE_ROWS = 25


@dataclass(frozen=True)
class Entry:
    """A table or figure of the report, as its table of contents lists it.

    ``anchor`` is its stable id in index.md and index.html (``tab-`` and the table's
    title, ``fig-`` and the figure's file name), ``label`` its number in the report
    ("T3", "F2"), ``rows`` a table's number of rows.
    """

    kind: str  # "table" or "figure"
    anchor: str
    label: str
    title: str
    rows: int = 0


@dataclass
class _SectionNav:
    """One section's anchors: its intro and closing text with an anchor before each of
    their tables, the anchors of its tables and figures, and all its entries in page
    order."""

    intro: str
    text_after: str
    tables: list[str]
    figures: list[str]
    entries: list[Entry]


def table_anchor(title: str) -> str:
    """The stable id of a table: ``tab-`` and its title as a slug (at most 60 characters)."""
    return "tab-" + _anchor(title)[:60].strip("-")


def figure_anchor(fname: str) -> str:
    """The stable id of a figure: ``fig-`` and its file name (no suffix) as a slug."""
    return "fig-" + _anchor(Path(fname).stem.replace("_", " "))


def _unique(anchor: str, used: set[str]) -> str:
    out, n = anchor, 2
    while out in used:
        out, n = f"{anchor}-{n}", n + 1
    used.add(out)
    return out


_MD_RULE = re.compile(r"^\|(\s*:?-+:?\s*\|)+\s*$")


def markdown_tables(text: str) -> int:
    """How many Markdown (pipe) tables ``text`` holds: the header rules ``|---|...|``."""
    return sum(bool(_MD_RULE.match(ln.strip())) for ln in text.splitlines())


def _is_md_table(block: str) -> bool:
    lines = [ln.strip() for ln in block.strip().splitlines()]
    return (
        len(lines) >= 2
        and all(ln.startswith("|") for ln in lines)
        and bool(_MD_RULE.match(lines[1]))
    )


def _anchor_text_tables(text: str, where: str, used: set[str]) -> tuple[str, list[tuple]]:
    """Give every Markdown table of ``text`` (a section's intro or closing text) an
    anchor ``<a id>``: at the start of the paragraph before it, whose bold lead (if any)
    names the table, else on a line of its own.  Returns the text and (anchor, title,
    rows) of each table."""
    parts = re.split(r"(\n[ \t]*\n)", text)  # blocks at even indices, separators kept
    found = []
    heading = None
    for i in range(0, len(parts), 2):
        if parts[i].lstrip().startswith("#"):
            heading = parts[i].strip().splitlines()[0].lstrip("#").strip()
        if not _is_md_table(parts[i]):
            continue
        prev = parts[i - 2] if i >= 2 and not _is_md_table(parts[i - 2]) else None
        lead = re.match(r"\s*\*\*(.+?)\*\*", prev) if prev else None
        title = lead.group(1).strip().rstrip(":") if lead else (heading or f"{where}: table")
        anchor = _unique(table_anchor(title), used)
        tag = f'<a id="{anchor}"></a>'
        if prev is not None:
            k = len(prev) - len(prev.lstrip())
            parts[i - 2] = prev[:k] + tag + prev[k:]
        else:
            parts[i] = tag + "\n\n" + parts[i]
        found.append((anchor, title, len(parts[i].strip().splitlines()) - 2))
    return "".join(parts), found


def _short(caption: str, n: int = 90) -> str:
    """A figure's caption up to its first ';', at most ``n`` characters."""
    c = caption.split("; ")[0].strip().rstrip(".")
    return c if len(c) <= n else c[:n].rsplit(" ", 1)[0] + " ..."


def _md_text(text: str) -> str:
    """Text for a Markdown link or title: ``*`` and brackets escaped."""
    return re.sub(r"([*\[\]])", r"\\\1", text)


def _navigation(sections: list[Section]) -> list[_SectionNav]:
    """The anchors and numbers of every table and figure, section by section."""
    used = {_anchor(s.title) for s in sections} | {_anchor(COVERAGE_TITLE), "summary", "toc"}
    used.add(COVERAGE_ANCHOR)
    count = {"table": 0, "figure": 0}
    navs = []

    def entry(kind: str, anchor: str, title: str, rows: int = 0) -> Entry:
        count[kind] += 1
        return Entry(kind, anchor, f"{kind[0].upper()}{count[kind]}", title, rows)

    for s in sections:
        entries: list[Entry] = []
        intro, found = _anchor_text_tables(s.intro.strip(), s.title, used)
        entries += [entry("table", a, t, n) for a, t, n in found]
        tabs = [_unique(table_anchor(tb.title), used) for tb in s.tables]
        entries += [entry("table", a, tb.title, len(tb.rows)) for a, tb in zip(tabs, s.tables)]
        figs = [_unique(figure_anchor(fname), used) for fname, _ in s.figures]
        entries += [entry("figure", a, _short(cap)) for a, (_, cap) in zip(figs, s.figures)]
        after, found = _anchor_text_tables(s.text_after.strip(), s.title, used)
        entries += [entry("table", a, t, n) for a, t, n in found]
        navs.append(_SectionNav(intro, after, tabs, figs, entries))
    return navs


def _toc_line(e: Entry) -> str:
    rows = f" ({e.rows} row{'' if e.rows == 1 else 's'})" if e.kind == "table" else ""
    return f"[{e.label}. {_md_text(e.title)}](#{e.anchor}){rows}"


def _ref_link(e: Entry) -> str:
    title = re.sub(r"[\"']", "", _md_text(e.title))
    return f'[{e.label}](#{e.anchor} "{title}")'


def _contents_lines(sections: list[Section], navs: list[_SectionNav], n_coverage: int) -> list[str]:
    """The table of contents: each section with its match count and its tables and
    figures, then the coverage table (``n_coverage`` rows)."""
    n_tables = sum(e.kind == "table" for nv in navs for e in nv.entries)
    cov_entry = Entry(
        "table",
        COVERAGE_ANCHOR,
        f"T{n_tables + 1}",
        "Where each result of the paper is",
        n_coverage,
    )
    lines = []
    for s, nv in zip(sections, navs):
        t, o, _ = summary([s])
        lines.append(f"- [{s.title}](#{_anchor(s.title)}): {o}/{t} match")
        lines += [f"    - {_toc_line(e)}" for e in nv.entries]
    lines.append(f"- [Coverage of the paper](#{_anchor(COVERAGE_TITLE)})")
    lines.append(f"    - {_toc_line(cov_entry)}")
    lines.append("")
    return lines


def _unexplained_lines(sections: list[Section]) -> list[str]:
    """The list of differences without an erratum (none: no lines)."""
    odd = unexplained(sections)
    if not odd:
        return []
    lines = ["Differences without an erratum:", ""]
    lines += [
        f"- {title}: {c.item}: paper {_fmt(c.paper)}, ours {_fmt(c.ours)} {c.unit}"
        for title, c in odd
    ]
    lines.append("")
    return lines


def _table_lines(tb: Table, anchor: str) -> list[str]:
    """A table of comparisons under its anchored heading, with its caption."""
    lines = [f'### <a id="{anchor}"></a>{tb.title}', ""]
    if tb.caption:
        lines += [tb.caption.strip(), ""]
    lines += [
        "| item | paper | ours | unit | difference | status | note |",
        "|---|---|---|---|---|---|---|",
    ]
    for c in tb.rows:
        lines.append(
            f"| {c.item} | {_fmt(c.paper)} | {_fmt(c.ours)} | {c.unit} | "
            f"{c.difference} | {_status(c)}{_md_link(c)} | {c.note} |"
        )
    lines.append("")
    return lines


def _section_lines(s: Section, nv: _SectionNav) -> list[str]:
    """One section: heading, intro, tables, figures (each with its anchor), closing
    text."""
    lines = [f"## {s.title}", ""]
    if nv.intro:
        lines += [nv.intro, ""]
    for tb, anchor in zip(s.tables, nv.tables):
        lines += _table_lines(tb, anchor)
    for (fname, cap), anchor in zip(s.figures, nv.figures):
        lines += [f'<a id="{anchor}"></a>![{cap}](figures/{fname})', "", f"*{cap}*", ""]
    if nv.text_after:
        lines += [nv.text_after, ""]
    return lines


def _entries_by_name(
    sections: list[Section], navs: list[_SectionNav]
) -> tuple[dict[str, Entry], dict[str, Entry]]:
    """The first entry of each table title and of each figure file name."""
    by_table: dict[str, Entry] = {}
    by_figure: dict[str, Entry] = {}
    for s, nv in zip(sections, navs):
        es = {e.anchor: e for e in nv.entries}
        for tb, a in zip(s.tables, nv.tables):
            by_table.setdefault(tb.title, es[a])
        for (fname, _), a in zip(s.figures, nv.figures):
            by_figure.setdefault(fname, es[a])
    return by_table, by_figure


def _coverage_lines(
    sections: list[Section], navs: list[_SectionNav], cov: list[Coverage]
) -> list[str]:
    """The coverage table: each paper result, the sections that mention it and links
    to the tables and figures that show it."""
    by_table, by_figure = _entries_by_name(sections, navs)
    lines = [f"## {COVERAGE_TITLE}", "", f'<a id="{COVERAGE_ANCHOR}"></a>{COVERAGE_CAPTION}', ""]
    lines += [
        "| paper | shows | in this report | tables and figures | compared (match) | figures |",
        "|---|---|---|---|---|---|",
    ]
    for c in cov:
        where = ", ".join(f"[{t}](#{_anchor(t)})" for t in c.sections) or "not covered"
        refs = [by_table[t] for t in c.tables if t in by_table]
        refs += [by_figure[f] for f in c.figure_files if f in by_figure]
        links = ", ".join(_ref_link(e) for e in refs) or "-"
        lines.append(
            f"| {c.item} | {c.what} | {where} | {links} | {c.compared} ({c.matching}) "
            f"| {c.figures} |"
        )
    lines.append("")
    return lines


def report_markdown(sections: list[Section], header: str) -> str:
    """The Markdown report: summary, table of contents (sections, tables, figures),
    sections, coverage table.  Every table and figure has a stable anchor
    (:class:`Entry`); index.html is this text rendered (:func:`write_html`)."""
    s1, s2 = _summary_lines(sections)
    navs = _navigation(sections)
    cov = coverage(sections)
    lines = ["# rbtools reproduction report", "", header, "", f"**{s1}**", "", s2, ""]
    lines += _contents_lines(sections, navs, len(cov))
    lines += _unexplained_lines(sections)
    for s, nv in zip(sections, navs):
        lines += _section_lines(s, nv)
    lines += _coverage_lines(sections, navs, cov)
    return "\n".join(lines) + "\n"


def write_markdown(sections: list[Section], path: Path, header: str) -> None:
    """Write the Markdown report (:func:`report_markdown`) to ``path``."""
    Path(path).write_text(report_markdown(sections, header))


COVERAGE_TITLE = "Coverage of the paper"
#: the id of the coverage table's caption (index.md and index.html)
COVERAGE_ANCHOR = "coverage"
COVERAGE_CAPTION = (
    "Every result of the paper (tables, figures with data, equations checked numerically) "
    "and the report sections that mention it, with the tables and figures that show it, "
    "the number of compared values that refer to it (matching in brackets) and of figures."
)


def _anchor(title: str) -> str:
    keep = "".join(ch.lower() if ch.isalnum() or ch in " -" else "" for ch in title)
    return keep.strip().replace(" ", "-")


_CSS = (
    "body{font-family:sans-serif;max-width:1100px;margin:auto;padding:1em;line-height:1.4}"
    "table{border-collapse:collapse;margin:1em 0}td,th{border:1px solid #ccc;"
    "padding:3px 8px}.match{color:#176b17}.differs{color:#a33}img{max-width:100%}"
    "pre{background:#f4f4f4;padding:.5em;overflow-x:auto}#summary{font-size:1.1em}"
    "figure{margin:1.5em 0}figcaption{font-style:italic;font-size:.95em}"
    "details>summary{cursor:pointer;color:#1a5fb4;margin:.5em 0}"
    "#toc{font-size:.95em}#toc ul{margin:.1em 0 .4em}"
)

#: an ``<a id="...">`` anchor (the opening tag; Markdown stashes it as raw HTML)
_A_ID = re.compile(r"""<a\s+id=["']([^"']+)["']\s*>""")


#: ``**strong**`` and ``*emphasis*`` as CommonMark delimits them: the opening stars not
#: after a word character nor before a space, the closing ones the other way round; so
#: the stars of ``N*mm`` or ``F_C* = 3.72 N`` stay characters (markdown's own rule
#: pairs any two stars)
_STRONG = r"(?<![\w*])(\*\*)(?=[^\s*])(.+?)(?<=[^\s*])\*\*(?![\w*])"
_EM = r"(?<![\w*])(\*)(?=[^\s*])(.+?)(?<=[^\s*])\*(?![\w*])"


class _ReportTree(Treeprocessor):
    """The HTML touches of the report and the errata page, on the rendered tree:

    * an ``<a id>`` anchor that opens a heading or paragraph becomes the block's id (an
      anchor alone on its line, as in docs/errata.md, moves into the heading after it);
    * a paragraph holding only an image, followed by one in italics, becomes a
      ``<figure>`` with its caption; ``figures/x.png`` is shown as ``figures/x.svg``
      when that file exists;
    * links to ``../docs/errata.md#`` go to ``errata.html#`` (class ``erratum``);
      status cells get the class ``match`` or ``differs``;
    * tables of more than :data:`LONG_TABLE_ROWS` rows fold into ``<details>`` (open
      for the coverage table);
    * the summary paragraph gets the id ``summary``, the table of contents ``toc``.
    """

    def __init__(self, md, base: Path | None):
        super().__init__(md)
        self.base = base

    def _lead_anchor(self, el) -> str | None:
        """The id of an ``<a id></a>`` that opens ``el``'s text; removes it from there."""
        ph = markdown.util.HTML_PLACEHOLDER_RE
        text = el.text or ""
        m = ph.match(text.lstrip())
        if not m:
            return None
        a = _A_ID.fullmatch(str(self.md.htmlStash.rawHtmlBlocks[int(m.group(1))]).strip())
        if not a:
            return None
        rest = text.lstrip()[m.end() :]
        close = ph.match(rest)
        if close and str(self.md.htmlStash.rawHtmlBlocks[int(close.group(1))]).strip() == "</a>":
            rest = rest[close.end() :]
        el.text = rest
        return a.group(1)

    def run(self, root):
        _link_errata(root)
        _mark_status_cells(root)
        self._prefer_svg(root)
        i = 0
        while i < len(root):
            el = root[i]
            nxt = root[i + 1] if i + 1 < len(root) else None
            if self._anchor_block(root, el, nxt):
                i += 1  # past the heading (now root[i]), which keeps the anchor
                continue
            if _is_figure(el, nxt):
                _make_figure(root, i, el, nxt)
            elif el.tag == "table":
                _fold_long_table(root, i, el)
            i += 1
        _mark_summary(root)
        _mark_toc(root)

    def _prefer_svg(self, root) -> None:
        """``figures/x.png`` shown as ``figures/x.svg`` where that file exists in
        :attr:`base`."""
        for img in root.iter("img"):
            src = img.get("src", "")
            if self.base is not None and src.startswith("figures/") and src.endswith(".png"):
                if (self.base / src[:-4]).with_suffix(".svg").is_file():
                    img.set("src", src[:-4] + ".svg")

    def _anchor_block(self, root, el, nxt) -> bool:
        """The ``<a id>`` that opens a heading or paragraph ``el`` becomes its id; one
        alone in a paragraph before a heading (docs/errata.md) moves, as it is, into
        the heading ``nxt`` and the empty paragraph goes: then True."""
        if el.tag not in ("p", *_HEADINGS) or el.get("id"):
            return False
        raw = el.text
        anchor = self._lead_anchor(el)
        if not anchor:
            return False
        alone = el.tag == "p" and not len(el) and not (el.text or "").strip()
        if alone and nxt is not None and nxt.tag in _HEADINGS:
            nxt.text = raw.strip() + (nxt.text or "")
            root.remove(el)
            return True
        el.set("id", anchor)
        return False


_HEADINGS = ("h1", "h2", "h3", "h4", "h5", "h6")


def _link_errata(root) -> None:
    """Links to ``../docs/errata.md#`` go to ``errata.html#`` (class ``erratum``)."""
    for a in root.iter("a"):
        href = a.get("href", "")
        if href.startswith(ERRATA_LINK + "#"):
            a.set("href", ERRATA_HTML + href[len(ERRATA_LINK) :])
            a.set("class", "erratum")


def _mark_status_cells(root) -> None:
    """Status cells ("match ...", "differs ...") get the class of their first word."""
    for td in root.iter("td"):
        word = (td.text or "").strip().split(" ")[0]
        if word in ("match", "differs"):
            td.set("class", word)


def _make_figure(root, i: int, el, nxt) -> None:
    """The image paragraph ``root[i]`` and its caption paragraph ``nxt`` become one
    ``<figure>`` with a ``<figcaption>`` (keeping the image paragraph's id)."""
    fig = etree.Element("figure")
    if el.get("id"):
        fig.set("id", el.get("id"))
    fig.append(el[0])
    fig[0].tail = None
    cap = etree.SubElement(fig, "figcaption")
    cap.text = nxt[0].text
    for ch in list(nxt[0]):
        cap.append(ch)
    fig.tail = nxt.tail
    root.remove(nxt)
    root[i] = fig


def _fold_long_table(root, i: int, el) -> None:
    """A table ``root[i]`` of more than :data:`LONG_TABLE_ROWS` rows folds into
    ``<details>`` (open for the coverage table)."""
    rows = len(el.findall("./tbody/tr"))
    if rows <= LONG_TABLE_ROWS:
        return
    det = etree.Element("details")
    if i and root[i - 1].get("id") == COVERAGE_ANCHOR:
        det.set("open", "open")
    summ = etree.SubElement(det, "summary")
    summ.text = f"{rows} rows (show or hide)"
    det.tail, el.tail = el.tail, None
    root[i] = det
    det.append(el)


def _mark_summary(root) -> None:
    """The first paragraph that is a bold "Summary: ..." gets the id ``summary``."""
    for el in root:
        if el.tag == "p" and len(el) and el[0].tag == "strong" and not (el.text or "").strip():
            if (el[0].text or "").startswith("Summary:"):
                el.set("id", "summary")
                break


def _mark_toc(root) -> None:
    """The first list, when it is of links within the page, gets the id ``toc``."""
    toc = next((el for el in root if el.tag == "ul"), None)
    if toc is not None and toc.find("./li/a") is not None:
        if toc.find("./li/a").get("href", "").startswith("#") and not toc.get("id"):
            toc.set("id", "toc")


def _is_figure(el, nxt) -> bool:
    """A paragraph holding only an image, followed by a paragraph holding only italics."""
    return (
        el.tag == "p"
        and len(el) == 1
        and el[0].tag == "img"
        and not (el.text or "").strip()
        and not (el[0].tail or "").strip()
        and nxt is not None
        and nxt.tag == "p"
        and len(nxt) == 1
        and nxt[0].tag == "em"
        and not (nxt.text or "").strip()
        and not (nxt[0].tail or "").strip()
    )


class _ReportExtension(Extension):
    def __init__(self, base: Path | None = None):
        super().__init__()
        self.base = base

    def extendMarkdown(self, md):  # noqa: N802 (markdown's API)
        md.inlinePatterns.deregister("em_strong")
        md.inlinePatterns.register(SimpleTagInlineProcessor(_STRONG, "strong"), "rb_strong", 61)
        md.inlinePatterns.register(SimpleTagInlineProcessor(_EM, "em"), "rb_em", 60)
        md.treeprocessors.register(_ReportTree(md, self.base), "rbtools_report", 15)


def markdown_to_html(text: str, base: Path | None = None) -> str:
    """Markdown to HTML with the ``markdown`` library (extensions ``tables``,
    ``fenced_code``, ``toc`` for the heading ids, which are those of :func:`_anchor`)
    and the report's touches (:class:`_ReportTree`).  ``base`` is the folder the page
    is written to (there ``figures/x.svg`` replaces ``figures/x.png``)."""
    md = markdown.Markdown(
        extensions=["tables", "fenced_code", "toc", _ReportExtension(base)],
        extension_configs={"toc": {"slugify": lambda value, separator: _anchor(value)}},
        output_format="html",
    )
    return md.convert(text)


def _page(title: str, body: str) -> str:
    return (
        "<!DOCTYPE html>\n<html lang='en'><head><meta charset='utf-8'>"
        f"<title>{html.escape(title)}</title><style>{_CSS}</style></head><body>\n"
        f"{body}\n</body></html>\n"
    )


def write_html(sections: list[Section], path: Path, header: str) -> None:
    """Write the HTML report: the Markdown report (:func:`report_markdown`) rendered
    (figures linked from ``figures/``, as SVG where there is one; errata from
    ``errata.html``)."""
    path = Path(path)
    body = markdown_to_html(report_markdown(sections, header), base=path.parent)
    path.write_text(_page("rbtools reproduction report", body))


def write_errata_html(path: Path, errata: Path = ERRATA_MD) -> None:
    """Render docs/errata.md as ``path`` (the HTML report's erratum links point there)."""
    body = markdown_to_html(Path(errata).read_text()) if Path(errata).is_file() else ""
    back = "<p><a href='index.html'>back to the report</a></p>\n"
    Path(path).write_text(_page("rbtools errata", back + body))


def save_figure(fig, path: Path, dpi: int = 100) -> None:
    """Save a matplotlib figure as ``path`` (PNG, for index.md) and as SVG beside it (for
    index.html).  The SVG is reproducible: no date, fixed hash salt for its ids."""
    import matplotlib

    path = Path(path)
    path.parent.mkdir(parents=True, exist_ok=True)
    fig.savefig(path, dpi=dpi)
    with matplotlib.rc_context({"svg.hashsalt": "rbtools", "svg.fonttype": "path"}):
        fig.savefig(path.with_suffix(".svg"), format="svg", metadata={"Date": None})

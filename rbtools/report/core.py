"""Building blocks of the reproduction report: comparisons, sections, writers.

A section module exposes ``build(ctx: Context) -> Section``; the driver
(:mod:`rbtools.report.__main__`) collects the sections, counts what matches and writes
``reports/index.md`` and ``reports/index.html`` with the figures as PNG.
"""

from __future__ import annotations

import html
import math
import re
import sys
import time
from collections.abc import Callable
from dataclasses import dataclass, field
from pathlib import Path

from rbtools._resources import data_dir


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


class Progress:
    """A progress display on stderr for long work (sweeps, simulations, the report).

    ``with Progress(50, "Fig. 13 sweep") as p: ... p.update()`` redraws one line on a
    terminal and prints a line every 10 % otherwise (logs, CI).  ``enabled=False``
    makes it silent.
    """

    def __init__(self, total: int, label: str = "", stream=None, enabled: bool = True):
        self.total = max(int(total), 0)
        self.label = label
        self.stream = sys.stderr if stream is None else stream
        self.enabled = enabled
        self.done = 0
        self._t0 = time.perf_counter()
        self._last_decile = -1
        self._tty = bool(getattr(self.stream, "isatty", lambda: False)())

    def __enter__(self) -> Progress:
        self._draw("")
        return self

    def __exit__(self, *exc) -> None:
        self.close()

    def update(self, n: int = 1, note: str = "") -> None:
        """Count ``n`` more items done; ``note`` is shown after the counter."""
        self.done = min(self.done + n, self.total) if self.total else self.done + n
        self._draw(note)

    def set(self, done: int, note: str = "") -> None:
        """Set the count of items done (e.g. simulated time in ms)."""
        self.done = max(0, min(int(done), self.total)) if self.total else int(done)
        self._draw(note)

    def _draw(self, note: str) -> None:
        if not self.enabled:
            return
        t = time.perf_counter() - self._t0
        frac = self.done / self.total if self.total else 0.0
        width = 24
        bar = "#" * int(frac * width) + "." * (width - int(frac * width))
        line = f"{self.label} [{bar}] {self.done}/{self.total} {t:5.1f} s {note}".rstrip()
        if self._tty:
            self.stream.write("\r" + line[:150].ljust(80))
            self.stream.flush()
            return
        decile = int(frac * 10)
        if decile != self._last_decile:
            self._last_decile = decile
            self.stream.write(line + "\n")
            self.stream.flush()

    def close(self) -> None:
        if self.enabled and self._tty:
            self.stream.write("\n")
            self.stream.flush()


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


def coverage(sections: list[Section]) -> list[Coverage]:
    """For every item of :data:`PAPER_RESULTS` (and any other the sections mention):
    the sections that mention it, and the comparisons and figures that refer to it."""
    where: dict[str, list[str]] = {}
    comp: dict[str, list[Comparison]] = {}
    figs: dict[str, int] = {}
    for s in sections:
        texts = [s.title, s.intro, s.text_after]
        for tb in s.tables:
            trefs = paper_refs(f"{tb.title} {tb.caption}")
            texts += [tb.title, tb.caption]
            for c in tb.rows:  # a comparison refers to what its item names, else its table's
                for r in paper_refs(c.item) or trefs:
                    comp.setdefault(r, []).append(c)
                texts.append(c.item)
        for _, cap in s.figures:
            for r in paper_refs(cap):
                figs[r] = figs.get(r, 0) + 1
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


def write_markdown(sections: list[Section], path: Path, header: str) -> None:
    """Write the Markdown report: summary, sections, coverage table."""
    s1, s2 = _summary_lines(sections)
    lines = ["# rbtools reproduction report", "", header, "", f"**{s1}**", "", s2, ""]
    for s in sections:
        t, o, _ = summary([s])
        lines.append(f"- [{s.title}](#{_anchor(s.title)}): {o}/{t} match")
    lines.append(f"- [Coverage of the paper](#{_anchor(COVERAGE_TITLE)})")
    lines.append("")
    odd = unexplained(sections)
    if odd:
        lines += ["Differences without an erratum:", ""]
        lines += [
            f"- {title}: {c.item}: paper {_fmt(c.paper)}, ours {_fmt(c.ours)} {c.unit}"
            for title, c in odd
        ]
        lines.append("")
    for s in sections:
        lines += [f"## {s.title}", ""]
        if s.intro:
            lines += [s.intro.strip(), ""]
        for tb in s.tables:
            lines += [f"### {tb.title}", ""]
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
        for fname, cap in s.figures:
            lines += [f"![{cap}](figures/{fname})", "", f"*{cap}*", ""]
        if s.text_after:
            lines += [s.text_after.strip(), ""]
    lines += [f"## {COVERAGE_TITLE}", "", COVERAGE_CAPTION, ""]
    lines += [
        "| paper | shows | in this report | compared (match) | figures |",
        "|---|---|---|---|---|",
    ]
    for c in coverage(sections):
        where = ", ".join(f"[{t}](#{_anchor(t)})" for t in c.sections) or "not covered"
        lines.append(
            f"| {c.item} | {c.what} | {where} | {c.compared} ({c.matching}) | {c.figures} |"
        )
    lines.append("")
    path.write_text("\n".join(lines) + "\n")


COVERAGE_TITLE = "Coverage of the paper"
COVERAGE_CAPTION = (
    "Every result of the paper (tables, figures with data, equations checked numerically) "
    "and the report sections that mention it, with the number of compared values that "
    "refer to it (matching in brackets) and of figures."
)


def _anchor(title: str) -> str:
    keep = "".join(ch.lower() if ch.isalnum() or ch in " -" else "" for ch in title)
    return keep.strip().replace(" ", "-")


_CSS = (
    "body{font-family:sans-serif;max-width:1100px;margin:auto;padding:1em;line-height:1.4}"
    "table{border-collapse:collapse;margin:1em 0}td,th{border:1px solid #ccc;"
    "padding:3px 8px}.match{color:#176b17}.differs{color:#a33}img{max-width:100%}"
    "pre{background:#f4f4f4;padding:.5em;overflow-x:auto}#summary{font-size:1.1em}"
)


def _md_inline(text: str) -> str:
    """Escape, then render `code`, **bold** and *italic* of a line of section text."""
    t = html.escape(text)
    t = re.sub(r"`([^`]+)`", r"<code>\1</code>", t)
    t = re.sub(r"\*\*([^*]+)\*\*", r"<b>\1</b>", t)
    return re.sub(r"(?<![\w*])\*([^*\n]+)\*(?![\w*])", r"<i>\1</i>", t)


def _md_block_html(block: str) -> str:
    """One Markdown block of section text as HTML: a pipe table, a list or a paragraph."""
    lines = [ln.strip() for ln in block.strip().splitlines() if ln.strip()]
    if lines and all(ln.startswith("|") for ln in lines):
        rows = [[c.strip() for c in ln.strip("|").split("|")] for ln in lines]
        rows = [r for r in rows if not all(set(c) <= set("-: ") for c in r)]
        head, body = rows[0], rows[1:]
        out = ["<table><tr>" + "".join(f"<th>{_md_inline(c)}</th>" for c in head) + "</tr>"]
        out += ["<tr>" + "".join(f"<td>{_md_inline(c)}</td>" for c in r) + "</tr>" for r in body]
        return "".join(out) + "</table>"
    if lines and all(ln.startswith(("- ", "* ")) for ln in lines):
        return "<ul>" + "".join(f"<li>{_md_inline(ln[2:])}</li>" for ln in lines) + "</ul>"
    if lines and lines[0].startswith("#"):
        level = min(len(lines[0]) - len(lines[0].lstrip("#")) + 2, 6)
        head = f"<h{level}>{_md_inline(lines[0].lstrip('#').strip())}</h{level}>"
        return head + (_md_block_html("\n".join(lines[1:])) if lines[1:] else "")
    return "<p>" + _md_inline(" ".join(lines)) + "</p>"


def write_html(sections: list[Section], path: Path, header: str) -> None:
    """Write the HTML report (figures linked from ``figures/``, errata from
    ``errata.html``)."""
    s1, s2 = _summary_lines(sections)
    e = html.escape
    out = [
        "<!DOCTYPE html><html lang='en'><head><meta charset='utf-8'>",
        "<title>rbtools reproduction report</title>",
        f"<style>{_CSS}</style></head><body>",
        "<h1>rbtools reproduction report</h1>",
        f"<p>{e(header)}</p>",
        f"<p id='summary'><b>{e(s1)}</b><br>{e(s2)}</p>",
        "<ul id='toc'>",
    ]
    for s in sections:
        t, o, _ = summary([s])
        out.append(f"<li><a href='#{_anchor(s.title)}'>{e(s.title)}</a>: {o}/{t} match</li>")
    out.append(f"<li><a href='#{_anchor(COVERAGE_TITLE)}'>{COVERAGE_TITLE}</a></li></ul>")
    odd = unexplained(sections)
    if odd:
        out.append("<p>Differences without an erratum:</p><ul id='unexplained'>")
        out += [
            f"<li>{e(title)}: {e(c.item)}: paper {e(_fmt(c.paper))}, ours "
            f"{e(_fmt(c.ours))} {e(c.unit)}</li>"
            for title, c in odd
        ]
        out.append("</ul>")
    for s in sections:
        out.append(f"<h2 id='{_anchor(s.title)}'>{e(s.title)}</h2>")
        if s.intro:
            out += [_md_block_html(p) for p in s.intro.strip().split("\n\n")]
        for tb in s.tables:
            out.append(f"<h3>{e(tb.title)}</h3>")
            if tb.caption:
                out.append(f"<p>{e(tb.caption)}</p>")
            out.append(
                "<table><tr><th>item</th><th>paper</th><th>ours</th><th>unit</th>"
                "<th>difference</th><th>status</th><th>note</th></tr>"
            )
            for c in tb.rows:
                st = _status(c)
                link = (
                    f" (<a class='erratum' href='{ERRATA_HTML}#{e(c.erratum)}'>erratum</a>)"
                    if c.erratum
                    else ""
                )
                out.append(
                    f"<tr><td>{e(c.item)}</td><td>{e(_fmt(c.paper))}</td>"
                    f"<td>{e(_fmt(c.ours))}</td><td>{e(c.unit)}</td><td>{c.difference}</td>"
                    f"<td class='{st}'>{st}{link}</td><td>{e(c.note)}</td></tr>"
                )
            out.append("</table>")
        for fname, cap in s.figures:
            out.append(
                f"<figure><img src='figures/{e(fname)}' alt='{e(cap)}'>"
                f"<figcaption>{e(cap)}</figcaption></figure>"
            )
        if s.text_after:
            out += [_md_block_html(p) for p in s.text_after.strip().split("\n\n")]
    out += [
        f"<h2 id='{_anchor(COVERAGE_TITLE)}'>{COVERAGE_TITLE}</h2>",
        f"<p>{e(COVERAGE_CAPTION)}</p>",
        "<table id='coverage'><tr><th>paper</th><th>shows</th><th>in this report</th>"
        "<th>compared (match)</th><th>figures</th></tr>",
    ]
    for c in coverage(sections):
        where = ", ".join(f"<a href='#{_anchor(t)}'>{e(t)}</a>" for t in c.sections)
        out.append(
            f"<tr><td>{e(c.item)}</td><td>{e(c.what)}</td><td>{where or 'not covered'}</td>"
            f"<td>{c.compared} ({c.matching})</td><td>{c.figures}</td></tr>"
        )
    out += ["</table>", "</body></html>"]
    path.write_text("\n".join(out) + "\n")


def markdown_to_html(text: str) -> str:
    """A small Markdown subset to HTML (headings, paragraphs, lists, indented and fenced
    code, inline code, bold, links, raw ``<a id>`` anchors): enough for docs/errata.md."""
    e = html.escape

    def inline(t: str) -> str:
        t = e(t, quote=False)
        t = re.sub(r"`([^`]+)`", r"<code>\1</code>", t)
        t = re.sub(r"\*\*([^*]+)\*\*", r"<b>\1</b>", t)
        return re.sub(r"\[([^\]]+)\]\(([^)]+)\)", r"<a href='\2'>\1</a>", t)

    out: list[str] = []
    para: list[str] = []
    items: list[str] = []
    code: list[str] = []
    fenced = False

    def flush():
        if para:
            out.append("<p>" + inline(" ".join(para)) + "</p>")
            para.clear()
        if items:
            out.append("<ul>" + "".join(f"<li>{inline(i)}</li>" for i in items) + "</ul>")
            items.clear()
        if code:
            out.append("<pre>" + e("\n".join(code)) + "</pre>")
            code.clear()

    for line in text.splitlines():
        if line.startswith("```"):
            if fenced:
                out.append("<pre>" + e("\n".join(code)) + "</pre>")
                code.clear()
            else:
                flush()
            fenced = not fenced
            continue
        if fenced:
            code.append(line)
            continue
        raw = re.fullmatch(r"\s*<a\s+id=[\"']([^\"']+)[\"']>\s*</a>\s*", line)
        if raw:
            flush()
            out.append(f"<a id='{e(raw.group(1))}'></a>")
        elif re.match(r"#{1,6} ", line):
            flush()
            n = len(line) - len(line.lstrip("#"))
            out.append(f"<h{n}>{inline(line[n + 1 :])}</h{n}>")
        elif line.startswith("    ") and not para and not items:
            code.append(line[4:])
        elif re.match(r"\s*[-*] ", line):
            if para or code:
                flush()
            items.append(line.strip()[2:])
        elif not line.strip():
            flush()
        elif items and line.startswith("  "):
            items[-1] += " " + line.strip()
        else:
            if code:
                flush()
            para.append(line.strip())
    flush()
    return "\n".join(out)


def write_errata_html(path: Path, errata: Path = ERRATA_MD) -> None:
    """Render docs/errata.md as ``path`` (the HTML report's erratum links point there)."""
    body = markdown_to_html(Path(errata).read_text()) if Path(errata).is_file() else ""
    path.write_text(
        "<!DOCTYPE html><html lang='en'><head><meta charset='utf-8'>"
        f"<title>rbtools errata</title><style>{_CSS}</style></head><body>\n"
        "<p><a href='index.html'>back to the report</a></p>\n"
        f"{body}\n</body></html>\n"
    )

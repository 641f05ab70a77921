"""Building blocks of the reproduction report: comparisons, sections, writers.

A section module exposes ``build(ctx: Context) -> Section``; the driver
(:mod:`rbtools.report.__main__`) collects the sections, counts what matches and writes
``reports/index.md`` and ``reports/index.html`` with the figures as PNG.
"""

from __future__ import annotations

import html
import math
from dataclasses import dataclass, field
from pathlib import Path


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


@dataclass
class Context:
    """What a section builder gets: where to write figures and data, and options."""

    out: Path
    dynamics: bool = False
    progress: object = None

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


ERRATA_LINK = "../docs/errata.md"


def _fmt(v) -> str:
    if isinstance(v, str):
        return v
    if isinstance(v, bool):
        return "yes" if v else "no"
    return f"{v:.6g}"


def _status(c: Comparison) -> str:
    return "match" if c.matches else "differs"


def summary(sections: list[Section]) -> tuple[int, int, int]:
    comps = [c for s in sections for c in s.comparisons()]
    n_match = sum(c.matches for c in comps)
    n_explained = sum((not c.matches) and bool(c.erratum) for c in comps)
    return len(comps), n_match, n_explained


def write_markdown(sections: list[Section], path: Path, header: str) -> None:
    total, ok, explained = summary(sections)
    lines = [
        "# rbtools reproduction report",
        "",
        header,
        "",
        f"**Summary: {ok} of {total} compared values match the paper; "
        f"{total - ok} differ, {explained} of them explained in the errata.**",
        "",
    ]
    for s in sections:
        t, o, _ = summary([s])
        lines.append(f"- [{s.title}](#{_anchor(s.title)}): {o}/{t} match")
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
                st = _status(c)
                if c.erratum:
                    st += f" ([erratum]({ERRATA_LINK}#{c.erratum}))"
                lines.append(
                    f"| {c.item} | {_fmt(c.paper)} | {_fmt(c.ours)} | {c.unit} | "
                    f"{c.difference} | {st} | {c.note} |"
                )
            lines.append("")
        for fname, cap in s.figures:
            lines += [f"![{cap}](figures/{fname})", "", f"*{cap}*", ""]
        if s.text_after:
            lines += [s.text_after.strip(), ""]
    path.write_text("\n".join(lines) + "\n")


def _anchor(title: str) -> str:
    keep = "".join(ch.lower() if ch.isalnum() or ch in " -" else "" for ch in title)
    return keep.strip().replace(" ", "-")


def write_html(sections: list[Section], path: Path, header: str) -> None:
    total, ok, explained = summary(sections)
    e = html.escape
    out = [
        "<!DOCTYPE html><html><head><meta charset='utf-8'>",
        "<title>rbtools reproduction report</title>",
        "<style>body{font-family:sans-serif;max-width:1100px;margin:auto;padding:1em}"
        "table{border-collapse:collapse;margin:1em 0}td,th{border:1px solid #ccc;"
        "padding:3px 8px}.match{color:#176b17}.differs{color:#a33}img{max-width:100%}"
        "</style></head><body>",
        "<h1>rbtools reproduction report</h1>",
        f"<p>{e(header)}</p>",
        f"<p id='summary'><b>Summary: {ok} of {total} compared values match the paper; "
        f"{total - ok} differ, {explained} of them explained in the errata.</b></p>",
    ]
    for s in sections:
        out.append(f"<h2 id='{_anchor(s.title)}'>{e(s.title)}</h2>")
        if s.intro:
            out += [f"<p>{e(p)}</p>" for p in s.intro.strip().split("\n\n")]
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
                link = f" (<a href='{ERRATA_LINK}#{c.erratum}'>erratum</a>)" if c.erratum else ""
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
            out += [f"<p>{e(p)}</p>" for p in s.text_after.strip().split("\n\n")]
    out.append("</body></html>")
    path.write_text("\n".join(out) + "\n")

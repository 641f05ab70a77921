"""``python -m rbtools.report [--out reports] [--dynamics] [--quiet]``: write the report.

Builds every section of :data:`rbtools.report.SECTIONS`, then writes
``<out>/index.md``, ``<out>/index.html`` and ``<out>/errata.html`` (docs/errata.md
rendered for the HTML links).  Exit status 1 if a section fails to build or links an
erratum that docs/errata.md does not define (the report is still written, with the
failure in it).
"""

from __future__ import annotations

import argparse
import importlib
import math
import platform
import sys
import time
import traceback
from dataclasses import dataclass
from datetime import UTC, datetime
from pathlib import Path

from rbtools.report import SECTIONS
from rbtools.report.core import (
    Comparison,
    Context,
    Progress,
    Section,
    Table,
    missing_errata_anchors,
    summary,
    unexplained,
    write_errata_html,
    write_html,
    write_markdown,
)


def rover_section(ctx: Context) -> Section:
    """Table I against the rover file that ships as the default, ``rovers/paper.toml``."""
    from rbtools.files.rover import PAPER_ROVER_FILE, load_rover_file
    from rbtools.report import paper_values as P

    rover, friction = load_rover_file(PAPER_ROVER_FILE)
    rows = []
    for k, v in P.TABLE_I.items():
        angle = k in ("gamma", "beta")
        ours = math.degrees(getattr(rover, k)) if angle else getattr(rover, k) * 1000
        rows.append(Comparison(f"Table I {k}", v, round(ours, 9), "deg" if angle else "mm", 1e-9))
    for k, v in P.MASSES.items():
        rows.append(
            Comparison(f"Section 2.2 {k}", v, getattr(rover, k), "m/s^2" if k == "g" else "kg")
        )
    if friction is not None:
        for name, want, got in zip(("static", "dynamic"), P.FRICTION_SECTION_6, friction):
            rows.append(Comparison(f"Section 6 friction {name}", want, got, "-"))
    return Section(
        "The rover: Table I and rovers/paper.toml",
        intro=(
            "The report and the command line use the rover file rovers/paper.toml (the "
            "default of every `rbtools` command); its values beside the paper's Table I, "
            "the masses of Section 2.2 and the friction of Section 6."
        ),
        tables=[Table("Rover file rovers/paper.toml vs Table I", rows)],
    )


def _failed_section(name: str, exc: BaseException) -> Section:
    last = traceback.format_exception_only(type(exc), exc)[-1].strip()
    return Section(
        f"FAILED: {name}",
        intro=f"This section could not be built: {last}",
        tables=[Table(name, [Comparison(f"{name} builds", "yes", "no", note=last)])],
    )


def build_sections(ctx: Context, verbose: bool = False) -> tuple[list[Section], list[str]]:
    """Build the rover-file section and every section of :data:`SECTIONS`.

    Returns the sections and the names of those that raised (each replaced by a
    section saying so, with one differing comparison, so the summary shows it).
    """
    builders = [("rover file", rover_section)] + [
        (name, lambda c, name=name: importlib.import_module(name).build(c)) for name in SECTIONS
    ]
    sections, failed = [], []
    for i, (name, build) in enumerate(builders, 1):
        t = time.perf_counter()
        if verbose:
            print(f"[{i}/{len(builders)}] {name} ...", file=sys.stderr, flush=True)
        try:
            sections.append(build(ctx))
        except Exception as exc:  # a broken section must not hide the others
            failed.append(name)
            sections.append(_failed_section(name, exc))
            traceback.print_exc()
        if verbose:
            print(
                f"[{i}/{len(builders)}] {name}: {time.perf_counter() - t:.1f} s",
                file=sys.stderr,
                flush=True,
            )
    return sections, failed


@dataclass(frozen=True)
class Report:
    """What :func:`write_report` built and wrote."""

    sections: list
    failed: list
    missing_anchors: list
    elapsed: float
    out: Path

    @property
    def status(self) -> int:
        """0 when every section built and every linked erratum exists, else 1."""
        return 1 if (self.failed or self.missing_anchors) else 0

    def problems(self) -> list[str]:
        """What makes the status 1, one line each."""
        out = []
        if self.missing_anchors:
            out.append("erratum anchors not in docs/errata.md: " + ", ".join(self.missing_anchors))
        if self.failed:
            out.append("sections failed: " + ", ".join(self.failed))
        return out


def outcome(rep: Report) -> dict:
    """The counts of a written report (JSON-ready)."""
    total, ok, explained = summary(rep.sections)
    return {
        "index_md": str(rep.out / "index.md"),
        "index_html": str(rep.out / "index.html"),
        "elapsed_s": rep.elapsed,
        "compared": int(total),
        "match": int(ok),
        "differ": int(total - ok),
        "explained": int(explained),
        "unexplained": len(unexplained(rep.sections)),
        "failed_sections": list(rep.failed),
        "missing_errata_anchors": list(rep.missing_anchors),
    }


def outcome_text(rep: Report) -> str:
    """One line: where the report went and how many of its values match the paper."""
    o = outcome(rep)
    return (
        f"wrote {o['index_md']} and index.html in {rep.elapsed:.1f} s: "
        f"{o['match']}/{o['compared']} match, {o['differ']} differ ({o['explained']} "
        f"explained in errata, {o['unexplained']} not)"
    )


def write_report(out: Path, dynamics: bool = False, verbose: bool = False) -> Report:
    """Build every section and write ``out/index.md``, ``index.html``, ``errata.html``."""
    import matplotlib

    matplotlib.use("Agg")
    out = Path(out)
    out.mkdir(parents=True, exist_ok=True)

    def progress(total: int, label: str = "") -> Progress:
        return Progress(total, "    " + label, enabled=verbose)

    ctx = Context(out=out, dynamics=dynamics, progress=progress)
    t0 = time.perf_counter()
    sections, failed = build_sections(ctx, verbose=verbose)
    elapsed = time.perf_counter() - t0
    header = (
        f"Generated by `make reproduce` on {datetime.now(UTC):%Y-%m-%d %H:%M} UTC "
        f"in {elapsed:.1f} s (Python {platform.python_version()}, {platform.machine()}"
        + (
            ", with the dynamic scenarios"
            if dynamics
            else ", without the dynamic scenarios (--dynamics adds them)"
        )
        + "). Paper: Cosenza, Niola, Pagano, Savino, 'Theoretical study on a modified "
        "rocker-bogie suspension for robotic rovers', Robotica 2023. Rover: "
        "rovers/paper.toml (Table I)."
    )
    write_markdown(sections, out / "index.md", header)
    write_html(sections, out / "index.html", header)
    write_errata_html(out / "errata.html")
    return Report(sections, failed, missing_errata_anchors(sections), elapsed, out)


def main(argv=None) -> int:
    ap = argparse.ArgumentParser(prog="python -m rbtools.report", description=__doc__)
    ap.add_argument("--out", type=Path, default=Path("reports"), help="output folder")
    ap.add_argument("--dynamics", action="store_true", help="include the MuJoCo scenarios")
    ap.add_argument("--quiet", action="store_true", help="no progress display")
    args = ap.parse_args(argv)
    rep = write_report(args.out, args.dynamics, verbose=not args.quiet)
    print(outcome_text(rep))
    for problem in rep.problems():
        print(f"error: {problem}", file=sys.stderr)
    return rep.status


if __name__ == "__main__":
    sys.exit(main())

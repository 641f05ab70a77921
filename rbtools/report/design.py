"""Report section: design answers (paper Section 6's minimum preload; beyond the paper:
optimised preload, least-friction traction, climbable step height, minimum friction).

The figures come from the study scripts ``studies/plot_min_preload_sensitivity.py`` and
``studies/plot_climbable_height.py`` (loaded from the repository by path).
"""

from __future__ import annotations

import csv
import importlib.util
import sys
from pathlib import Path

import rbtools as rb
from rbtools import paper_values as P
from rbtools.report.core import Comparison, Context, Section, Table

STUDIES = Path(__file__).resolve().parents[2] / "studies"


def _study(name: str):
    """Import ``studies/<name>.py`` (not a package) once."""
    key = f"rbtools_study_{name}"
    if key in sys.modules:
        return sys.modules[key]
    spec = importlib.util.spec_from_file_location(key, STUDIES / f"{name}.py")
    if spec is None or spec.loader is None:
        raise FileNotFoundError(STUDIES / f"{name}.py")
    mod = importlib.util.module_from_spec(spec)
    sys.modules[key] = mod
    spec.loader.exec_module(mod)
    return mod


def _claims(rover: rb.Rover) -> list[Comparison]:
    """Section 6's multibody outcomes checked with the static model (min_friction)."""
    fs, _ = P.FRICTION_SECTION_6
    fh = P.SECTION_6_FRICTION_HIGH[0]
    k = P.FIG19_SPRING["k_Nmm_per_rad"] / 1000
    bare = rb.min_friction(rover)
    sprung = rb.min_friction(rover.with_(spring_preload=P.MIN_PRELOAD_NMM / 1000, spring_k=k))

    def row(item, key, need, f, erratum="", note=""):
        ours = "climbs" if need <= f else "stuck"
        return Comparison(
            item,
            P.SECTION_6_OUTCOMES[key],
            ours,
            erratum=erratum,
            note=f"needs f >= {need:.4f}; {note}".strip("; "),
        )

    M6 = P.MIN_PRELOAD_NMM
    return [
        row(f"no spring, f_s = {fs}: front wheels (Fig. 28)", "1", bare.phases["A pressed"], fs),
        row(f"no spring, f_s = {fs}: middle wheels (Fig. 29)", "2", bare.phases["B pressed"], fs),
        row(f"no spring, f_s = {fs}: rear wheels (Fig. 30)", "3", bare.phases["C pressed"], fs),
        row(f"no spring, f_s = {fh}: front wheels (Fig. 31)", "4", bare.phases["A pressed"], fh),
        row(
            f"spring {M6} N*mm, f_s = {fs}: front wheels (Fig. 32)",
            "5",
            sprung.phases["A pressed"],
            fs,
            erratum="e20",
            note="static model, drives free; the multibody model may differ (dynamics)",
        ),
    ]


def _beyond(rover: rb.Rover, ch: dict) -> str:
    """Results beyond the paper, as markdown (not counted as comparisons)."""
    fs, _ = P.FRICTION_SECTION_6
    k = P.FIG19_SPRING["k_Nmm_per_rad"] / 1000
    rk = rover.with_(spring_k=k)
    lines = [
        "### Beyond the paper: optimised preload (optimise_preload)",
        "",
        f"Friction f = {fs} on ground and face, spring stiffness k = {1000 * k:g} N*mm/rad "
        "(Fig. 19), mass model 'wheels', drives split freely; the preload maximises the "
        "smallest grip margin over the three phases (A, B, C pressed) subject to "
        "max |R_i - W/3| / (W/3) <= bound on flat ground.",
        "",
        "| disparity bound | preload (N*mm) | smallest margin (N) | binding | flat disparity "
        "| feasible | active constraints |",
        "|---|---|---|---|---|---|---|",
    ]
    for md in (1.0, 0.2, 0.1, 0.05):
        o = rb.optimise_preload(rk, fs, max_disparity=md, allow_infeasible=True)
        lines.append(
            f"| {md:g} | {o.preload_nmm:.2f} | {o.min_margin:+.4f} | {o.binding} | "
            f"{o.disparity:.3f} | {'yes' if o.feasible else 'no'} | {', '.join(o.active)} |"
        )
    mp = rb.min_preload(rover, fs)
    lines += [
        "",
        "### Beyond the paper: minimum friction to start each phase (min_friction)",
        "",
        "Least largest |T|/N over the contacts (Iagnemma & Dubowsky), drives free; step "
        "height r; mass model 'wheels'.",
        "",
        "| spring | A pressed | B pressed | C pressed | needed |",
        "|---|---|---|---|---|",
    ]
    for label, rv in (
        ("none", rover),
        (f"M_k0 = {P.MIN_PRELOAD_NMM} N*mm, k = {1000 * k:g} N*mm/rad", rover.with_(
            spring_preload=P.MIN_PRELOAD_NMM / 1000, spring_k=k)),
        (f"M_k0 = {1000 * mp:.2f} N*mm (min_preload), k = 0", rover.with_(spring_preload=mp)),
        (f"M_k0 = {1000 * mp:.2f} N*mm (min_preload), k = {1000 * k:g} N*mm/rad",
         rover.with_(spring_preload=mp, spring_k=k)),
    ):  # fmt: skip
        m = rb.min_friction(rv)
        ph = m.phases
        lines.append(
            f"| {label} | {ph['A pressed']:.4f} | {ph['B pressed']:.4f} | "
            f"{ph['C pressed']:.4f} | {m.friction:.4f} ({m.binding}) |"
        )
    i = list(ch["friction"]).index(min(ch["friction"], key=lambda f: abs(f - fs)))
    lines += [
        "",
        "### Beyond the paper: highest step the rover can start to climb (climbable_height)",
        "",
        f"Eq. 20 geometric bound h_max = {ch['h_max_mm']:.2f} mm; the phase with C against "
        "the face is reachable (B on top) only up to the smaller height where the map "
        "saturates. At f = "
        f"{ch['friction'][i]:.2f}: "
        + ", ".join(
            f"{m:g} N*mm -> {h:.1f} mm" for m, h in zip(ch["preload_nmm"], ch["height_mm"][i])
        )
        + ".",
    ]
    return "\n".join(lines)


def build(ctx: Context) -> Section:
    rover = rb.Rover.paper()
    sens_mod = _study("plot_min_preload_sensitivity")
    ch_mod = _study("plot_climbable_height")
    data = sens_mod.plot(ctx.figures / "min_preload_sensitivity.png", rover)
    rows = []
    with open(ctx.data / "min_preload_readings.csv", "w", newline="") as fh:
        wr = csv.writer(fh)
        wr.writerow(["reading", "min_preload_Nmm", "error"])
        for r in data["readings"]:
            wr.writerow([r["label"], "" if r["nmm"] is None else f"{r['nmm']:.4f}", r["error"]])
            rows.append(
                Comparison(
                    r["label"],
                    P.MIN_PRELOAD_NMM,
                    round(r["nmm"], 3) if r["nmm"] is not None else "none",
                    "N*mm",
                    0.05,
                    erratum="e20",
                    note=r["note"] or r["error"],
                )
            )
    f13 = sens_mod.friction_for(P.MIN_PRELOAD_NMM, rover)
    rows.append(
        Comparison(
            "friction at which the most faithful reading gives 13.5 N*mm",
            P.FRICTION_SECTION_6[0],
            round(f13, 4),
            "-",
            0.005,
            erratum="e20",
            note="a diagnostic: nothing uses it as an input",
        )
    )
    ch = ch_mod.compute(rover)
    ch_mod.plot(ctx.figures / "climbable_height.png", ch)
    with open(ctx.data / "climbable_height.csv", "w", newline="") as fh:
        wr = csv.writer(fh)
        wr.writerow(["friction", *(f"M_k0={m:g}Nmm" for m in ch["preload_nmm"])])
        for f, row in zip(ch["friction"], ch["height_mm"]):
            wr.writerow([f"{f:.4f}", *(f"{h:.3f}" for h in row)])
    faithful = data["readings"][0]["nmm"]
    sec = Section(
        "Design: minimum and optimal spring preload, friction, climbable height",
        intro=(
            "Section 6 gives the minimum preload as Eq. (10) used as an equality at the "
            "instant the front wheel is pressed against the step, 'assuming that the driving "
            "torques on the wheels ... increase together in observance of the adhesion "
            f"limits', and reports {P.MIN_PRELOAD_NMM} N*mm (f_s, f_d = "
            f"{P.FRICTION_SECTION_6}). The drives at engagement, which friction applies "
            "where, the weight and the mass model are not stated; rbtools.min_preload makes "
            "each an explicit parameter and solves the (linear) problem exactly. No reading "
            f"the text supports reaches {P.MIN_PRELOAD_NMM} N*mm: the most faithful gives "
            f"{faithful:.2f} N*mm, and {P.MIN_PRELOAD_NMM} N*mm would need f = {f13:.4f} "
            "(docs/errata.md#e20)."
        ),
    )
    sec.tables.append(
        Table(
            "Section 6: minimum preload under each reading (paper 13.5 N*mm)",
            rows,
            "Phase A pose (all wheels on the lower level, step height r, Delta psi = 0). "
            "Tolerance 0.05 N*mm.",
        )
    )
    sec.tables.append(
        Table(
            "Section 6 multibody outcomes vs the static model (min_friction, drives free)",
            _claims(rover),
            "Friction needed to start each phase, mass model 'wheels'; the spring of "
            "Fig. 32 with Fig. 19's k = 20 N*mm/rad (phase A does not depend on k).",
        )
    )
    sec.figures += [
        (
            "min_preload_sensitivity.png",
            "Minimum preload (Eq. 10 as an equality): (a) vs friction for each drive rule; "
            "(b) each reading of the unstated inputs beside the paper's 13.5 N*mm.",
        ),
        (
            "climbable_height.png",
            "Highest step the rover can start to climb over preload and friction "
            "(k = 20 N*mm/rad); the star marks Section 6's 13.5 N*mm at f_s = 0.55.",
        ),
    ]
    sec.text_after = _beyond(rover, ch)
    return sec

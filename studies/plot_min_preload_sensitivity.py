"""The minimum spring preload of Section 6 under each reading of the paper, beside the
printed 13.5 N*mm, and its sensitivity to friction (docs/errata.md#e20).

    .venv/bin/python studies/plot_min_preload_sensitivity.py [out.png]

Importable: :func:`readings`, :func:`compute_readings`, :func:`sensitivity`,
:func:`friction_for` and :func:`plot` are what the report (``rbtools.report.design``)
uses.
"""

from __future__ import annotations

import sys
from dataclasses import dataclass
from pathlib import Path

import numpy as np

import rbtools as rb
from rbtools.report import paper_values as P
from rbtools.report.core import save_figure
from rbtools.step.preload import min_preload

OUT = Path(__file__).resolve().parent.parent / "reports" / "figures" / "min_preload_sensitivity.png"
#: wheel-motor mass that reproduces the printed Tables II-V (docs/errata.md#e3)
M_WHEEL_TABLES = 0.0595


@dataclass(frozen=True)
class Reading:
    """One reading of Section 6's unstated inputs: ``min_preload`` keyword arguments."""

    label: str
    ground: float
    kwargs: dict
    note: str = ""


def readings() -> list[Reading]:
    """The readings the text supports (first: the most faithful one)."""
    fs, fd = P.FRICTION_SECTION_6
    g = P.MASSES["g"]
    w_tables = (P.MASSES["m_body"] + 3 * M_WHEEL_TABLES) * g
    base = {"drive_rule": "grip_limit", "mass_model": "body"}
    return [
        Reading(
            "most faithful: f_s everywhere, drives at grip limit, weight at D, W = 6.435 N",
            fs,
            base,
            "no wheel slips yet at engagement: static friction on ground and face",
        ),
        Reading("f_d everywhere", fd, base, "dynamic friction on ground and face"),
        Reading("face f_s, ground f_d", fd, {**base, "face_friction": fs}),
        Reading("face f_d, ground f_s", fs, {**base, "face_friction": fd}),
        Reading("wheel masses at the centres", fs, {**base, "mass_model": "wheels"}),
        Reading("W = 6.656 N (printed tables)", fs, {**base, "weight": w_tables}, "errata E3"),
        Reading(
            "W = 0.656 N (Section 4 as printed)",
            fs,
            {**base, "weight": P.SECTION_4["W"]},
            "0.656 is the mass in kg",
        ),
        Reading("equal drives, first to its limit", fs, {**base, "drive_rule": "equal"}),
        Reading(
            "drives at the flat-ground limits",
            fs,
            {**base, "drive_rule": "static_limit"},
            "limits from the loads before engagement",
        ),
        Reading("only B drives", fs, {**base, "drive_rule": "middle_only"}),
        Reading(
            "only C drives (Section 4, F_B idle)",
            fs,
            {**base, "drive_rule": "rear_only"},
            "F_C tiny: almost all of A's load removed by the spring",
        ),
        Reading("any admissible drives (LP)", fs, {**base, "drive_rule": "best"}),
        Reading(
            "any admissible drives, face f_d, ground f_s",
            fs,
            {**base, "drive_rule": "best", "face_friction": fd},
        ),
    ]


def compute_readings(rover: rb.Rover | None = None) -> list[dict]:
    """Each reading's minimum preload in N*mm (``None`` with the reason if it has none)."""
    rover = rb.Rover.paper() if rover is None else rover
    out = []
    for rd in readings():
        try:
            value, err = 1000.0 * min_preload(rover, rd.ground, **rd.kwargs), ""
        except ValueError as exc:
            value, err = None, str(exc)
        out.append({"label": rd.label, "nmm": value, "error": err, "note": rd.note})
    return out


#: friction curves: label -> min_preload keyword arguments (ground = face friction = f)
CURVES = {
    "drives at grip limit": {"drive_rule": "grip_limit"},
    "equal drives": {"drive_rule": "equal"},
    "flat-ground limits": {"drive_rule": "static_limit"},
    "only B drives": {"drive_rule": "middle_only"},
    "any admissible drives (LP)": {"drive_rule": "best"},
}


def sensitivity(rover: rb.Rover | None = None, frictions=None, mass_model="body") -> dict:
    """``{"f": array, label: array of N*mm (nan where the rule has no answer)}``."""
    rover = rb.Rover.paper() if rover is None else rover
    fr = np.linspace(0.4, 0.7, 61) if frictions is None else np.asarray(frictions, dtype=float)
    out = {"f": fr}
    for label, kw in CURVES.items():
        vals = []
        for f in fr:
            try:
                vals.append(1000.0 * min_preload(rover, float(f), mass_model=mass_model, **kw))
            except ValueError:
                vals.append(np.nan)
        out[label] = np.array(vals)
    return out


def friction_for(target_nmm: float, rover: rb.Rover | None = None, **kwargs) -> float:
    """The friction coefficient (ground = face) at which ``min_preload`` equals
    ``target_nmm`` (a diagnostic of how far the printed value is from the stated
    friction, not a fit: nothing uses it as an input).  Bisection on [0.3, 0.7]."""
    rover = rb.Rover.paper() if rover is None else rover
    kw = {"mass_model": "body", **kwargs}

    def g(f):
        return 1000.0 * min_preload(rover, f, signed=True, **kw) - target_nmm

    lo, hi = 0.3, 0.7
    if g(lo) * g(hi) > 0:
        raise ValueError(f"{target_nmm} N*mm is not reached for friction in [0.3, 0.7]")
    for _ in range(60):
        mid = 0.5 * (lo + hi)
        if g(lo) * g(mid) <= 0:
            hi = mid
        else:
            lo = mid
    return 0.5 * (lo + hi)


def plot(path: Path = OUT, rover: rb.Rover | None = None) -> dict:
    """Draw the figure into ``path`` (PNG); returns the data."""
    import matplotlib

    matplotlib.use("Agg")
    import matplotlib.pyplot as plt

    rover = rb.Rover.paper() if rover is None else rover
    sens = sensitivity(rover)
    rows = compute_readings(rover)
    fs, fd = P.FRICTION_SECTION_6
    fig, (a1, a2) = plt.subplots(1, 2, figsize=(13, 5), gridspec_kw={"width_ratios": [1, 1.1]})
    for label in CURVES:
        a1.plot(sens["f"], sens[label], label=label)
    a1.axhline(P.MIN_PRELOAD_NMM, color="k", ls="--", lw=1, label="paper: 13.5 N*mm")
    a1.set_ylim(0, 100)
    for f, name in ((fs, "f_s"), (fd, "f_d")):
        a1.axvline(f, color="grey", ls=":", lw=1)
        a1.text(f, 95, f" {name}", color="grey")
    a1.set_xlabel("friction coefficient f (ground = face)")
    a1.set_ylabel("minimum preload M_k0 (N*mm)")
    a1.set_title("(a) Eq. 10 as an equality: sensitivity to friction (weight at D)")
    a1.grid(True, alpha=0.3)
    a1.legend(fontsize=8)
    labels = [r["label"] for r in rows][::-1]
    vals = [r["nmm"] if r["nmm"] is not None else np.nan for r in rows][::-1]
    y = np.arange(len(labels))
    a2.barh(y, vals, color="tab:blue")
    a2.axvline(P.MIN_PRELOAD_NMM, color="k", ls="--", lw=1)
    a2.set_yticks(y, labels, fontsize=7)
    a2.set_xscale("log")
    a2.set_xlabel("minimum preload (N*mm, log scale); dashed: paper 13.5")
    a2.set_title("(b) readings of Section 6's unstated inputs")
    for yi, v in zip(y, vals):
        if np.isfinite(v):
            a2.text(v, yi, f" {v:.1f}", va="center", fontsize=7)
    a2.grid(True, axis="x", alpha=0.3)
    fig.tight_layout()
    path.parent.mkdir(parents=True, exist_ok=True)
    save_figure(fig, path, dpi=100)  # PNG and SVG beside it
    plt.close(fig)
    return {"sensitivity": sens, "readings": rows}


def main(argv: list[str]) -> int:
    path = Path(argv[0]) if argv else OUT
    data = plot(path)
    for r in data["readings"]:
        v = f"{r['nmm']:8.2f} N*mm" if r["nmm"] is not None else f"none ({r['error']})"
        print(f"{v}  {r['label']}")
    f13 = friction_for(P.MIN_PRELOAD_NMM)
    print(f"paper: {P.MIN_PRELOAD_NMM} N*mm; the friction giving it (grip limit): {f13:.4f}")
    print(f"wrote {path}")
    return 0


if __name__ == "__main__":
    sys.exit(main(sys.argv[1:]))

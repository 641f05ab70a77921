"""Report section: dynamic verification in MuJoCo (paper Section 6, Figs. 27-34).

With ``--dynamics`` (``ctx.dynamics``) the studies run (a few minutes) and are stored in
``<out>/data/dynamics_*.json`` (``reports/data/`` for ``make reproduce``); without it the
section shows the latest stored results: those in ``<out>/data/``, else the ones that
ship with rbtools (:data:`STORED`: ``reports/data/`` of the checkout, or its copy in the
installed package), with their figures drawn into ``<out>/figures/`` (PNG and SVG); or a
note when there are none.  The rendered frames of a climb (:data:`FRAMES`) appear only
when this run rendered them, or when the ``--dynamics`` run of the stored results left
them in ``<out>/figures/``; the caption says which.
"""

from __future__ import annotations

import json
import math
import os
import sys
from pathlib import Path

import numpy as np

from rbtools._resources import data_dir
from rbtools.report import paper_values as P
from rbtools.report.core import Comparison, Context, Section, Table, save_figure
from rbtools.rover import Rover
from rbtools.step.limits import min_friction

STUDIES = (
    "scenarios", "crosscheck", "convergence", "friction", "sweep", "sweep_static",
    "friction_sweep", "full_crosscheck",
)  # fmt: skip
LEFT = (0, 1, 2)  # columns A_L, B_L, C_L
COLOURS = ("tab:blue", "tab:orange", "tab:green")


#: the stored MuJoCo results that ship with rbtools (``dynamics_*.json``)
STORED = data_dir("reports/data")


def _load(out: Path, name: str):
    """Study ``name``: ``out/data/dynamics_<name>.json``, else the stored one
    (:data:`STORED`), else None."""
    for f in (out / "data" / f"dynamics_{name}.json", STORED / f"dynamics_{name}.json"):
        if f.is_file():
            return json.loads(f.read_text())
    return None


def _save(out: Path, name: str, obj) -> Path:
    d = out / "data"
    d.mkdir(parents=True, exist_ok=True)
    f = d / f"dynamics_{name}.json"
    f.write_text(json.dumps(obj, indent=None if name == "scenarios" else 1))
    return f


def run_studies(out: Path, which=STUDIES, log=print) -> None:
    """Run the MuJoCo studies and store them (JSON) in ``out/data``."""
    from rbtools.dynamics import scenarios as S

    if "scenarios" in which:
        rows, res = S.run_scenarios(progress=log)
        series = {k: r.to_dict(every=3) for k, r in res.items()}
        _save(out, "scenarios", {"rows": rows, "series": series})
    if "crosscheck" in which:
        log("statics cross-check")
        _save(out, "crosscheck", {"rows": S.crosscheck()})
    if "convergence" in which:
        log("time-step convergence")
        _save(out, "convergence", {"rows": S.convergence()})
    if "friction" in which:
        log("friction representation")
        _save(out, "friction", {"rows": S.friction_sensitivity()})
    if "sweep" in which:
        _save(out, "sweep", S.preload_sweep(progress=log))
    if "sweep_static" in which:
        from rbtools.dynamics.params import DynamicsParams

        p = DynamicsParams(friction_model="static")
        _save(out, "sweep_static", S.preload_sweep(params=p, progress=log))
    if "friction_sweep" in which:
        rows = [S.friction_sweep(st, progress=log) for st in ("front", "middle", "rear")]
        _save(out, "friction_sweep", {"rows": rows})
    if "full_crosscheck" in which:
        from rbtools.dynamics import whole

        log("whole rover against the quasi-static model")
        _save(out, "full_crosscheck", whole.crosscheck_study(progress=log))


# -- figures -------------------------------------------------------------------------
def _series_fig(key: str, title: str, s: dict, path: Path) -> None:
    import matplotlib.pyplot as plt

    t = np.asarray(s["t"])
    fig, ax = plt.subplots(3, 1, figsize=(8.5, 7.5), sharex=True)
    ax[0].plot(t, np.asarray(s["x"]) * 1e3, "k", label="longitudinal x")
    ax[0].plot(t, np.asarray(s["y"]) * 1e3, "k:", label="lateral y")
    ax[0].set_ylabel("position (mm)")
    outside = {"loc": "upper left", "bbox_to_anchor": (1.01, 1.0), "borderaxespad": 0.0}
    ax[0].legend(**outside)  # beside the axes: never over the curves
    ws = np.asarray(s["wheel_speed"])
    fn = np.asarray(s["normal_forces"])
    for c, col in zip(LEFT, COLOURS):
        name = s["wheels"][c]
        ax[1].plot(t, ws[:, c], color=col, label=name)
        ax[2].plot(t, fn[:, c], color=col, label=name)
    ax[1].set_ylabel("wheel speed (rad/s)")
    ax[1].legend(**outside)
    ax[2].set_ylabel("normal force (N)")
    ax[2].set_xlabel("t (s)")
    ax[2].legend(**outside)
    fig.suptitle(f"Scenario {key}: {title}", fontsize=10)
    fig.tight_layout()
    save_figure(fig, path, dpi=110)
    plt.close(fig)


def _fig34(sc: dict, path: Path, a="1", b="5") -> bool:
    import matplotlib.pyplot as plt

    se = sc["series"]
    if a not in se or b not in se:
        return False
    fig, ax = plt.subplots(figsize=(7, 4))
    for key, ls, lab in ((a, "-", "without spring"), (b, "--", "M_k0 = 13.5 N*mm")):
        t = np.asarray(se[key]["t"])
        sel = t <= 1.5
        fz = np.asarray(se[key]["normal_forces"])
        for c, col in zip(LEFT, COLOURS):
            ax.plot(t[sel], fz[sel, c], ls, color=col, label=f"{se[key]['wheels'][c]}, {lab}")
    ax.axvline(P.FIG34_EARLY_S, color="0.6", lw=0.8)
    ax.set_xlabel("t (s)")
    ax.set_ylabel("normal force, left side (N)")
    ax.legend(fontsize=7, ncol=2)
    ax.set_title("Fig. 34 analogue: spring preload and the left wheels' loads", fontsize=10)
    fig.tight_layout()
    save_figure(fig, path, dpi=110)
    plt.close(fig)
    return True


def _sweep_fig(sw: dict, path: Path, static_min: float | None, name: str = "sweep") -> None:
    import matplotlib.pyplot as plt

    runs = sorted(sw["runs"], key=lambda r: r["preload_Nmm"])
    m = [r["preload_Nmm"] for r in runs]
    ok = [r["climbed"] for r in runs]
    fig, ax = plt.subplots(figsize=(7, 3))
    ax.scatter(m, [1 if o else 0 for o in ok], c=["tab:green" if o else "tab:red" for o in ok])
    if sw.get("min_preload_Nmm") is not None:
        ax.axvline(sw["min_preload_Nmm"], color="tab:green", label="MuJoCo smallest preload")
    ax.axvline(P.MIN_PRELOAD_NMM, color="k", ls=":", label="paper 13.5 N*mm")
    if static_min is not None:
        ax.axvline(static_min, color="tab:purple", ls="--", label="rbtools.min_preload")
    ax.set_yticks([0, 1], ["stuck", "climbed"])
    label = "mu(v), 0.55/0.5" if name == "sweep" else "single coefficient 0.55"
    ax.set_xlabel(f"spring preload M_k0 (N*mm), k = 20 N*mm/rad, friction {label}")
    ax.legend(fontsize=8)
    fig.tight_layout()
    save_figure(fig, path, dpi=110)
    plt.close(fig)


def plot_all(out: Path) -> list[Path]:
    """Draw every figure from the stored JSON; returns the files written."""
    import matplotlib

    matplotlib.use("Agg")
    figs = out / "figures"
    figs.mkdir(parents=True, exist_ok=True)
    written = []
    sc = _load(out, "scenarios")
    if sc:
        titles = {r["key"]: r["title"] for r in sc["rows"]}
        for key, s in sc["series"].items():
            f = figs / f"dynamics_scenario_{key}.png"
            _series_fig(key, titles[key], s, f)
            written.append(f)
        f = figs / "dynamics_fig34.png"
        if _fig34(sc, f):
            written.append(f)
    for name in ("sweep", "sweep_static"):
        sw = _load(out, name)
        if sw:
            f = figs / f"dynamics_{name}.png"
            _sweep_fig(sw, f, _static_min_preload(), name)
            written.append(f)
    return written


def _static_min_preload() -> float | None:
    from rbtools.dynamics.scenarios import MODIFIED_K, min_preload_or_none
    from rbtools.rover import Rover

    v = min_preload_or_none(Rover.paper(spring_k=MODIFIED_K), P.FRICTION_SECTION_6)
    return None if v is None else v * 1e3


#: the rendered frames of a climb (figures/), written only by a ``--dynamics`` run
FRAMES = "dynamics_frames.png"


def render_frames(out: Path, key: str = "4", times=(0.0, 1.5, 2.5, 3.4)) -> str:
    """Render frames of a climb (scenario ``key``) into figures/dynamics_frames.png.

    Uses ``MUJOCO_GL`` (default egl); returns a note on success ("rendered ...") or why
    it was skipped ("rendering skipped ...").
    """
    os.environ.setdefault("MUJOCO_GL", "egl")
    try:
        import matplotlib.pyplot as plt
        import mujoco

        from rbtools.dynamics import scenarios as S
        from rbtools.dynamics.simulate import simulate
    except ImportError as exc:
        return f"rendering skipped: {exc}"
    sc = next(s for s in S.scenarios() if s.key == key)
    frames, want = [], list(times)
    state = {}

    def grab(m, d):
        if "r" not in state:
            state["r"] = mujoco.Renderer(m, 360, 640)
            cam = mujoco.MjvCamera()
            cam.type = mujoco.mjtCamera.mjCAMERA_FREE
            cam.azimuth, cam.elevation, cam.distance = 90.0, -12.0, 0.55
            state["cam"] = cam
        if want and d.time >= want[0] - 1e-9:
            want.pop(0)
            cam = state["cam"]
            cam.lookat[:] = (d.xpos[1][0] - 0.02, -0.05, 0.06)
            state["r"].update_scene(d, camera=cam)
            frames.append((d.time, state["r"].render().copy()))

    try:
        simulate(sc.rover, sc.start, sc.friction, direction=sc.direction, callback=grab)
    except Exception as exc:  # no GL backend headless: say so, skip
        return f"rendering skipped ({os.environ.get('MUJOCO_GL')}): {exc}"
    if not frames:
        return "rendering skipped: no frames"
    fig, ax = plt.subplots(1, len(frames), figsize=(4 * len(frames), 2.6))
    for a, (t, img) in zip(np.atleast_1d(ax), frames):
        a.imshow(img)
        a.set_title(f"t = {t:.2f} s", fontsize=9)
        a.axis("off")
    fig.suptitle(f"Scenario {key}: {sc.title} (MuJoCo, left side view)", fontsize=10)
    fig.tight_layout()
    save_figure(fig, out / "figures" / FRAMES, dpi=100)
    plt.close(fig)
    return f"rendered {len(frames)} frames with MUJOCO_GL={os.environ['MUJOCO_GL']}"


# -- the section ---------------------------------------------------------------------
def _ours(row: dict) -> str:
    return (
        "climbs"
        if row["climbed"]
        else ("stuck" if row["outcome"].startswith("stuck") else row["outcome"])
    )


def _md_table(header: list[str], rows: list[list]) -> str:
    def f(v):
        if isinstance(v, float):
            return f"{v:.4g}"
        return str(v)

    lines = ["| " + " | ".join(header) + " |", "|" + "---|" * len(header)]
    lines += ["| " + " | ".join(f(v) for v in r) + " |" for r in rows]
    return "\n".join(lines)


def _run_or_draw(ctx: Context) -> str:
    """With ``--dynamics`` run the studies, draw their figures and render the frames
    (the note of the rendering; older frames removed where it was skipped); without
    it draw the figures of the stored results ("")."""
    out = ctx.out
    if not ctx.dynamics:
        plot_all(out)  # the figures of the stored results, drawn by this code
        _svg_beside(out / "figures" / FRAMES)
        return ""

    def log(msg: str) -> None:
        print(f"  dynamics: {msg}", file=sys.stderr, flush=True)

    run_studies(out, log=log)
    plot_all(out)
    note = render_frames(out)
    if not note.startswith("rendered"):  # frames of an earlier run: not of these results
        for old in (out / "figures" / FRAMES, (out / "figures" / FRAMES).with_suffix(".svg")):
            old.unlink(missing_ok=True)
    return note


_INTRO = (
    "The full six-wheel rover in MuJoCo, generated from the same `Rover` as the "
    "statics (docs/dynamics.md): two rocker-bogies with the rocker differential as "
    "a joint equality, the spring in hinge E, six DC gearmotors (Pololu 298:1 Micro "
    "Metal Gearmotor LP 6V datasheet) driven by the paper's law (speed ramp to "
    "2 cm/s, at most 0.1 m/s^2, within the torque capacity), cylinder wheels on a "
    "flat ground with a step of height r. Friction mu(v) from the static/dynamic "
    "pair by slip speed (the paper's Eq. 22). Each run is classified from its "
    "trajectory. Run `make reproduce REPORT_ARGS=--dynamics` (or "
    "`python studies/plot_dynamics_scenarios.py`) to refresh the stored results."
)


def _scenario_rows(sc: dict) -> tuple[list[Comparison], list[list]]:
    """The scenarios' outcomes: a comparison for each run the paper reports, a row
    ``[run, ours, details]`` for each it does not (shown, not compared)."""
    rows, extra = [], []
    for r in sc["rows"]:
        paper = P.SECTION_6_OUTCOMES.get(r["key"])
        ours = _ours(r)
        tc = "" if r["t_climbed"] is None else f", up at t = {r['t_climbed']:.2f} s"
        detail = (
            f"{r['outcome']}{tc}; travel {r['travel_m'] * 1e3:.1f} mm in {r['duration']:.1f} s; "
            f"final slip {r['final_slip']:.2f}; RTF {r['real_time_factor']:.2f}"
        )
        item = f"{r['key']}: {r['title']}, f {r['friction'][0]}/{r['friction'][1]}"
        if paper is None:  # a run the paper does not report: shown, not compared
            extra.append([item, ours, detail])
            continue
        rows.append(
            Comparison(item, paper, ours, erratum="" if paper == ours else "e30", note=detail)
        )
    return rows, extra


def _extra_runs_text(extra: list[list]) -> str:
    """The table of the runs the paper does not report ("" without any)."""
    if not extra:
        return ""
    return "**Runs the paper does not report** (not counted as comparisons):\n\n" + _md_table(
        ["run", "ours", "details"], extra
    )


def _fig34_table(se: dict) -> Table | None:
    """Fig. 34's claim: the preload moves load from the outer left wheels to the middle
    one early in the climb (scenarios 1 and 5, mean normal forces in N); None without
    both series."""
    if "1" not in se or "5" not in se:
        return None
    early = []
    for key in ("1", "5"):
        t = np.asarray(se[key]["t"])
        sel = (t > 0.05) & (t <= P.FIG34_EARLY_S)
        early.append(np.asarray(se[key]["normal_forces"])[sel][:, LEFT].mean(axis=0))
    d = early[1] - early[0]
    ok = d[0] < 0 and d[2] < 0 and d[1] > 0
    return Table(
        "Fig. 34: the preload moves load from the outer wheels to the middle one",
        [
            Comparison(
                "left side, 0.05 < t <= 0.1 s: change of A, B, C normal forces with spring",
                "A, C lower; B higher",
                f"{d[0]:+.3f}, {d[1]:+.3f}, {d[2]:+.3f} N",
                agree=bool(ok),
            )
        ],
    )


#: the stored preload sweeps and how the report names their friction
_SWEEPS = (
    ("sweep", "mu(v) from 0.55/0.5 (default)"),
    ("sweep_static", "one coefficient, static 0.55"),
)


def _sweep_table(out: Path) -> Table | None:
    """The smallest preload that climbs in each stored MuJoCo sweep (N*mm) against the
    paper's (erratum E31); None without a sweep."""
    static_min = _static_min_preload()
    rows = []
    for name, label in _SWEEPS:
        sw = _load(out, name)
        if sw is None:
            continue
        mm = sw.get("min_preload_Nmm")
        rows.append(
            Comparison(
                f"MuJoCo preload sweep, {label}",
                P.MIN_PRELOAD_NMM,
                math.nan if mm is None else float(mm),
                "N*mm",
                tol=1.0,
                erratum="e31",
                note=f"bracket {sw.get('bracket_Nmm')} N*mm; rbtools.min_preload (f = 0.55): "
                + ("n/a" if static_min is None else f"{static_min:.2f} N*mm"),
            )
        )
    if not rows:
        return None
    return Table(
        "Smallest preload that climbs (front wheels, f 0.55/0.5, k = 20 N*mm/rad)",
        rows,
        caption="Upper end of the bisection bracket (climbs); the lower end is stuck.",
    )


#: the figures of the stored studies besides the scenarios', with their captions
_STUDY_FIGURES = (
    ("dynamics_fig34.png", "Normal forces of the left wheels with and without the spring"),
    ("dynamics_sweep.png", "Preload sweep in MuJoCo, friction mu(v) 0.55/0.5"),
    ("dynamics_sweep_static.png", "Preload sweep in MuJoCo, single coefficient 0.55"),
)


def _figures(out: Path, se: dict, dynamics: bool, note: str) -> list[tuple[str, str]]:
    """(file name, caption) of every figure drawn into ``out/figures``: the scenarios',
    the studies', the rendered frames where they are shown."""
    figs = out / "figures"
    found = [
        (f"dynamics_scenario_{k}.png", f"Scenario {k}: x, wheel speeds, normal forces (left)")
        for k in se
        if (figs / f"dynamics_scenario_{k}.png").exists()
    ]
    found += [(fname, cap) for fname, cap in _STUDY_FIGURES if (figs / fname).exists()]
    frames = _frames_caption(out, dynamics, note)
    if frames:
        found.append((FRAMES, frames))
    return found


def build(ctx: Context) -> Section:
    """The section: the stored (or, with ``--dynamics``, new) MuJoCo results against
    the paper's Section 6."""
    out = ctx.out
    note = _run_or_draw(ctx)
    sec = Section("Section 6: dynamic verification in MuJoCo", intro=_INTRO)
    sc = _load(out, "scenarios")
    if sc is None:
        sec.text_after = (
            "No stored MuJoCo results (reports/data/dynamics_*.json): run the report with "
            "`--dynamics` to produce them."
        )
        return sec
    rows, extra = _scenario_rows(sc)
    sec.tables.append(
        Table(
            "Scenarios (Figs. 28-32): paper outcome beside ours",
            rows,
            caption="Outcome of the leading wheels against the step: climbs or stuck "
            "(wheels slipping). Scenario 5b uses the preload of rbtools.min_preload.",
        )
    )
    se = sc.get("series", {})
    sec.tables += [t for t in (_fig34_table(se), _sweep_table(out)) if t is not None]
    sec.figures += _figures(out, se, ctx.dynamics, note)
    sec.text_after = "\n\n".join(x for x in (_extra_runs_text(extra), _text_after(out, note)) if x)
    return sec


def _svg_beside(png: Path) -> None:
    """An SVG beside the PNG ``png`` (rendered frames, written before the figures had an
    SVG) that holds its pixels, for the HTML report; nothing if there is one."""
    svg = png.with_suffix(".svg")
    if not png.is_file() or svg.is_file():
        return
    import base64
    import struct

    data = png.read_bytes()
    w, h = struct.unpack(">II", data[16:24])  # the PNG's IHDR chunk
    svg.write_text(
        f'<svg xmlns="http://www.w3.org/2000/svg" width="{w}" height="{h}" '
        f'viewBox="0 0 {w} {h}"><image width="{w}" height="{h}" '
        f'href="data:image/png;base64,{base64.b64encode(data).decode()}"/></svg>\n'
    )


def _frames_caption(out: Path, dynamics: bool, note: str) -> str | None:
    """The caption of the rendered frames, saying where they come from, or None when
    they are not shown: a ``--dynamics`` run shows only the frames it rendered (a
    skipped rendering removes older ones), a run without it those that the stored
    results' ``--dynamics`` run left in ``<out>/figures``."""
    if not (out / "figures" / FRAMES).is_file():
        return None
    if dynamics:
        if not note.startswith("rendered"):
            return None
        return f"Rendered frames of a climb (rendered in this run: {note})"
    return (
        "Rendered frames of a climb (from the stored results: rendered by the --dynamics "
        "run that produced them, not in this run)"
    )


def _crosscheck_part(cc: dict | None) -> list[str]:
    """The statics cross-check: MuJoCo's settled normal forces of one side against
    :func:`rbtools.static_reactions` (N)."""
    if not cc:
        return []
    rows = []
    for r in cc["rows"]:
        diff = r["max_abs_diff_centre_N"]
        extra = f"{r['max_abs_diff_contact_N']:.3f}" if "max_abs_diff_contact_N" in r else "-"
        rows.append(
            [
                r["case"],
                r["variant"],
                " / ".join(f"{v:.3f}" for v in r["mujoco_N"]),
                " / ".join(f"{v:.3f}" for v in r["statics_centre_N"]),
                f"{diff:.4f}",
                extra,
            ]
        )
    level = [r["max_abs_diff_centre_N"] for r in cc["rows"] if "contact" not in str(r)]
    header = [
        "case",
        "model",
        "MuJoCo",
        "static_reactions (centre)",
        "max diff",
        "max diff (contact)",
    ]
    return [
        "**Statics cross-check** (rover settled at rest; normal forces A / B / C of one "
        "side, N; link masses 1e-4 kg):\n\n"
        + _md_table(header, rows)
        + f"\n\nOn level supports (free wheels) the largest difference is "
        f"{max(level):.4f} N (< 0.05 % of a wheel load). On the +-20 deg slopes the "
        "wheels are locked and the tangential forces are statically indeterminate; "
        "MuJoCo's contact compliance shares them differently from either assumption of "
        "the statics (vertical forces through the centres or the contact points), see "
        "docs/errata.md#e32."
    ]


def _convergence_part(cv: dict | None) -> list[str]:
    """The time-step convergence of the scenarios."""
    if not cv:
        return []
    rows = [
        [
            r["scenario"],
            r["timestep"],
            r.get("outcome", "-"),
            r.get("t_climbed") if r.get("t_climbed") is not None else "-",
            r.get("travel_m", float("nan")) * 1e3 if "travel_m" in r else "-",
            r.get("real_time_factor", "-"),
        ]
        for r in cv["rows"]
        if "outcome" in r
    ]
    header = ["scenario", "dt (s)", "outcome", "t climbed (s)", "travel (mm)", "real-time factor"]
    return [
        "**Time-step convergence** (solref time constant 4 ms throughout):\n\n"
        + _md_table(header, rows)
    ]


def _friction_sweep_part(fs: dict | None) -> list[str]:
    """The smallest friction coefficient that climbs in MuJoCo (a bracket) beside the
    statics' :func:`rbtools.min_friction` of each phase."""
    if not fs:
        return []
    try:
        mf = min_friction(Rover.paper()).phases
    except ValueError:
        mf = {}
    wheel = {"front": "A", "middle": "B", "rear": "C"}
    rows = []
    for r in fs["rows"]:
        st = mf.get(f"{wheel[r['start']]} pressed")
        b = r.get("bracket")
        rows.append(
            [
                r["start"],
                "-" if b is None else f"{b[0]:.4f}-{b[1]:.4f}",
                "-" if st is None else f"{st:.4f}",
            ]
        )
    return [
        "**Smallest friction coefficient to climb, classic rover** (one coefficient for "
        "ground and step; MuJoCo grid + bisection bracket beside the statics' "
        "`rbtools.min_friction`, whole rover mass model 'wheels', free drive split):\n\n"
        + _md_table(["wheels against the step", "MuJoCo (stuck-climbs)", "statics"], rows)
    ]


def _friction_part(fr: dict | None) -> list[str]:
    """The scenarios' outcomes under each representation of the friction."""
    if not fr:
        return []
    rows = [
        [
            r["scenario"],
            r["friction_model"],
            f"{r['friction'][0]}/{r['friction'][1]}",
            r["outcome"],
            r["t_climbed"] if r["t_climbed"] is not None else "-",
        ]
        for r in fr["rows"]
    ]
    header = ["scenario", "model", "f static/dynamic", "outcome", "t climbed (s)"]
    return [
        "**Friction representation** (MuJoCo has one coefficient per contact):\n\n"
        + _md_table(header, rows)
    ]


def _speed_part(sc: dict | None) -> list[str]:
    """The scenarios' real-time factors."""
    if not sc:
        return []
    rtf = [r["real_time_factor"] for r in sc["rows"]]
    return [
        f"**Simulation speed**: real-time factor {min(rtf):.2f}-{max(rtf):.2f} "
        f"(median {float(np.median(rtf)):.2f}) for the scenarios at dt = "
        f"{sc['rows'][0]['timestep']} s, Python stepping loop with the motor and friction "
        "laws every step."
    ]


def _pct(v: float, digits: int = 3) -> str:
    return f"{100 * v:.{digits}f} %"


def _loads(v) -> str:
    return " / ".join(f"{x:.4f}" for x in v)


def _whole_rover_table(rows: list[dict], rovers: list[str]) -> str:
    """The largest |MuJoCo - quasi-static| normal force of each terrain (rows) and
    rover (columns), in % of the weight."""
    terrains = list(dict.fromkeys(r["terrain"] for r in rows if r["rover"] == rovers[0]))
    by = {(r["rover"], r["terrain"]): r for r in rows}
    table = [
        [
            t,
            *(
                "-" if (rv, t) not in by else _pct(by[(rv, t)]["max_abs_diff_over_W"], 4)
                for rv in rovers
            ),
        ]
        for t in terrains
    ]
    return _md_table(["terrain", *rovers], table)


def _whole_rover_summary(fc: dict, rovers: list[str]) -> str:
    """The whole rover's cross-check table with what is compared and how the MuJoCo
    model is set up (``fc["settings"]``), and the locked-wheel contrast where there
    is one."""
    rows = fc["rows"]
    worst = max(r["max_abs_diff_over_W"] for r in rows)
    st = fc.get("settings", {})
    text = (
        "**Whole rover: MuJoCo against the quasi-static model** (the six-wheel "
        "MJCF generated from the same `FullRover` as `rbtools.full_static_reactions`; "
        "settled at rest; largest |MuJoCo - quasi-static| over the six normal forces, "
        "in % of the rover's weight W; steps and raised wheels on blocks, r the "
        "rover's wheel radius):\n\n"
        + _whole_rover_table(rows, rovers)
        + f"\n\nEvery row is within {_pct(worst)} of W (the done-when bound: 0.5 %). "
        "Compared: the components normal to the ground, MuJoCo's contact normal force "
        "beside the quasi-static model's load along gravity times cos(slope) (its "
        "component along the ground normal; on level supports the load itself). The "
        "model: " + f"{st.get('wheel_shape', 'sphere')} wheels (one contact point, the "
        "centre minus r along the ground normal, as the statics; a cylinder touches "
        "along its width), rockers and bogies of "
        f"{1e3 * st.get('link_mass_kg', 1e-3):g} g each with their masses on the wheel "
        "axles and taken off those wheels (MuJoCo needs a positive mass on a moving "
        "body; so placed they load the rover as the statics' wheel masses do), the "
        "chassis' and links' inertias (absent from the statics, no effect at rest), a "
        "tilted ground as gravity turned in the ground's frame (the same mechanics), "
        f"wheel friction {st.get('friction', 2.0):g} (nothing slides), settled "
        f"{st.get('duration_s', 1.5):g} s at dt = {st.get('timestep_s', 5e-4):g} s and "
        f"averaged over the last {st.get('window_s', 0.3):g} s. Wheels: free on level "
        "supports and cross slopes, where the statics' forces along gravity have no "
        "longitudinal component and a free wheel transmits none; on the longitudinal "
        "slope free wheels roll away, and locked wheels leave the longitudinal split "
        "statically indeterminate (docs/errata.md#e32), so each wheel gets the brake "
        "torque that makes its longitudinal contact force the statics' share of its "
        "normal force (the statics' assumption imposed, the normal forces still the "
        "result). The lateral forces are indeterminate in both models and do not change "
        "the normal forces (they lie in the ground plane, along the hinge axes)."
    )
    lk = fc.get("locked")
    if lk:
        text += (
            f" For contrast, the paper's rover on the same longitudinal slope with locked "
            f"wheels: {_pct(lk['max_abs_diff_over_W'])} of W, MuJoCo's contact "
            "compliance choosing the split."
        )
    return text


def _whole_rover_loads(rows: list[dict], rover: str) -> str:
    """The six normal forces (N) and the body's pitch and roll (deg) of ``rover`` on
    each terrain, MuJoCo beside the quasi-static model."""
    table = [
        [
            r["terrain"],
            _loads(r["mujoco_N"]),
            _loads(r["quasi_static_N"]),
            f"{r['max_abs_diff_N']:.4f}",
            f"{r['body_pitch_deg'][0]:.3f} / {r['body_pitch_deg'][1]:.3f}",
            f"{r['body_roll_deg'][0]:.3f} / {r['body_roll_deg'][1]:.3f}",
        ]
        for r in rows
        if r["rover"] == rover
    ]
    return (
        f"**Whole rover, {rover}: the six normal forces** (N, A_L / B_L / C_L / A_R / "
        "B_R / C_R; body pitch and roll in deg, MuJoCo / quasi-static):\n\n"
        + _md_table(["terrain", "MuJoCo", "quasi-static", "max diff (N)", "pitch", "roll"], table)
    )


def _tip_over_row(t: dict) -> list[str]:
    """One rover and direction of the tip-over table (deg)."""
    b = t.get("bracket_deg")
    ext = t.get("extrapolated_deg")
    return [
        t["rover"],
        t["direction"],
        f"{t['quasi_static_deg']:.3f} ({t['quasi_static_wheel']})"
        if t["quasi_static_wheel"] != "-"
        else f"none below {t['quasi_static_deg']:.0f}",
        "-" if b is None else f"{b[0]:.3f}-{b[1]:.3f}",
        "-" if t.get("mujoco_deg") is None else f"{t['mujoco_deg']:.3f}",
        "-" if ext is None else f"{ext:.3f}",
        "-" if t.get("difference_deg") is None else f"{t['difference_deg']:+.3f}",
        t.get("mujoco_wheel") or "-",
    ]


def _tip_over_part(tips: list[dict]) -> list[str]:
    """The tip-over angles, :func:`rbtools.full.model.tip_over` beside MuJoCo's
    tilted ground (none without results)."""
    if not tips:
        return []
    header = [
        "rover",
        "ground falls",
        "quasi-static (wheel)",
        "MuJoCo bracket",
        "MuJoCo",
        "extrapolated",
        "MuJoCo - quasi-static",
        "least loaded (MuJoCo)",
    ]
    return [
        "**Whole rover: tip-over angle** (deg; `rbtools.full.model.tip_over` beside the "
        "MuJoCo ground tilted in 5 deg steps until a wheel lifts, then by bisection to "
        "0.01 deg: lifted = a mean normal force under 1e-4 W, a wheel 0.1 mm clear of "
        "the ground or the chassis turned by 1 deg; 'extrapolated' = the least MuJoCo "
        "load of the last tilt that holds and of one about 1.5 deg below it, "
        "extrapolated to zero):\n\n"
        + _md_table(header, [_tip_over_row(t) for t in tips])
        + "\n\nThe uphill wheels unload together (within 1e-4 W of each other near "
        "the limit), so which of them is the least loaded is within MuJoCo's "
        "resolution; the rover tips a little before the loads' zero (the bracket), "
        "where the nearly unloaded wheels slip sideways (one friction constraint per "
        "contact shares the lateral force about evenly)."
        + "".join(f" {t['rover']}: {t['note']}." for t in tips if t.get("note"))
    ]


def _roll_part(roll: list[dict], rover: str, rows: list[dict]) -> list[str]:
    """One wheel (A_L) of ``rover`` on a higher step: the roll and the load it moves
    across against the first-order estimate (N; none without results)."""
    if not roll:
        return []
    header = [
        "step",
        "roll MuJoCo / quasi-static (deg)",
        "max diff / W",
        "raised side, MuJoCo - quasi-static (N)",
        "first order (N)",
    ]
    table = [
        [
            f"{r['step_over_r']:g} r",
            f"{r['body_roll_deg'][0]:.3f} / {r['body_roll_deg'][1]:.3f}",
            _pct(r["max_abs_diff_over_W"]),
            f"{r['left_N']:+.4f}",
            "-" if r["first_order_left_N"] is None else f"{r['first_order_left_N']:+.4f}",
        ]
        for r in roll
    ]
    return [
        f"**Whole rover: one wheel on a higher step** ({rover}, A_L raised; the "
        "quasi-static model keeps the side planes perpendicular to the ground, so its "
        "wheels do not move sideways when the body rolls by phi; in MuJoCo they turn "
        "with the body about the pivots' axis, each by (z_D - z_i) sin(phi) toward the "
        "raised side, which moves load to the other side: to first order "
        "Q / t with Q = sum (Z_i - W_w)(z_D - z_i) sin(phi)):\n\n"
        + _md_table(header, table)
        + "\n\nThe difference is first order in the roll (not of order roll^2): it "
        "is the load the roll moves across, as the first-order estimate says to "
        f"{_first_order_gap(roll):.0e} N. With the step of a whole wheel radius it "
        f"is {_pct(roll[-1]['max_abs_diff_over_W'])} of W, beyond the 0.5 % bound; "
        "the tables above use half a radius." + _roll_note(rows)
    ]


def _whole_rover_parts(fc: dict | None) -> list[str]:
    """The whole-rover cross-check (``dynamics_full_crosscheck.json``):
    MuJoCo's settled normal forces against :func:`rbtools.full_static_reactions`, the
    tip-over angles, the roll sensitivity.  Shown, not counted (no paper values)."""
    if not fc:
        return []
    rows = fc["rows"]
    rovers = list(dict.fromkeys(r["rover"] for r in rows))
    out = [_whole_rover_summary(fc, rovers), _whole_rover_loads(rows, rovers[0])]
    out += _tip_over_part(fc.get("tip_over") or [])
    out += _roll_part(fc.get("roll_sensitivity") or [], rovers[0], rows)
    return out


def _first_order_gap(roll: list[dict]) -> float:
    """The largest |MuJoCo - first-order estimate| of the load moved across (N)."""
    d = [abs(r["left_N"] - r["first_order_left_N"]) for r in roll if r["first_order_left_N"]]
    return max(d) if d else math.nan


def _roll_note(rows: list[dict]) -> str:
    """Where the quasi-static body roll differs from MuJoCo's by more than 0.05 deg (the
    pivots on a track other than the wheels'): the A_L step rows."""
    far = [r for r in rows if r["h_mm"] != [0.0] * 6
           and abs(r["body_roll_deg"][0] - r["body_roll_deg"][1]) > 0.05]  # fmt: skip
    if not far:
        return ""
    first = next((r for r in rows if r["rover"] == rows[0]["rover"] and "raised" in r["terrain"]),
                 None)  # fmt: skip
    pairs = "; ".join(
        f"{r['rover']}, {r['terrain']}: {r['body_roll_deg'][0]:.2f} / {r['body_roll_deg'][1]:.2f}"
        for r in far
    )
    return (
        " Where the pivots' track differs from the wheels', the quasi-static body roll "
        "asin((z_DL - z_DR) / pivot track) also differs from MuJoCo's, which is smaller, "
        "set by the wheels' track (the side planes roll with the body, so the wheels' "
        "heights close the loop, not the pivots'; roll MuJoCo / quasi-static in deg: "
        f"{pairs})."
        + (
            f" Their diagonal pairs roll the body more than the {first['rover']} rover's, "
            f"whose two rises nearly cancel ({first['body_roll_deg'][0]:.2f} deg): hence "
            "their larger diagonal rows."
            if first
            else ""
        )
    )


#: the stored studies shown after the section's tables, in order, and their text
_TEXT_PARTS = (
    ("crosscheck", _crosscheck_part),
    ("full_crosscheck", _whole_rover_parts),
    ("convergence", _convergence_part),
    ("friction_sweep", _friction_sweep_part),
    ("friction", _friction_part),
    ("scenarios", _speed_part),
)


def _text_after(out: Path, note: str) -> str:
    """The section's closing text: a paragraph (and table) of each stored study of
    :data:`_TEXT_PARTS`, then ``note`` (the rendering's)."""
    parts = [p for name, part in _TEXT_PARTS for p in part(_load(out, name))]
    if note:
        parts.append(note)
    return "\n\n".join(parts)

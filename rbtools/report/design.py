"""Report section: design answers (paper Section 6's minimum preload and Fig. 33; beyond
the paper: optimised preload, least-friction traction, climbable step height, minimum
friction).

The figures come from the study scripts ``studies/plot_min_preload_sensitivity.py`` and
``studies/plot_climbable_height.py`` (loaded from the repository by path); the optimiser
comparison (``studies/plot_design_comparison.py``) is redrawn from its stored results.
"""

from __future__ import annotations

import csv
import importlib.util
import math
import sys
from dataclasses import dataclass
from pathlib import Path

import numpy as np

import rbtools as rb
from rbtools._resources import data_dir
from rbtools.report import paper_values as P
from rbtools.report.core import Comparison, Context, Section, Table, save_figure
from rbtools.step.contact import StepContact, StepResponse

#: ``studies/`` of the checkout, or its copy in the installed package
STUDIES = data_dir("studies")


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
    mp = rb.min_preload(rover, fs, mass_model="body")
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
        "",
        _joint_limit_note(),
    ]
    return "\n".join(lines)


#: the bogie stops of the note on joint limits (rad): the MuJoCo model's default
_STOPS = (math.radians(-35.0), math.radians(35.0))


def _joint_limit_note() -> str:
    """Where a joint limit would change a printed value: the paper's model has no stops
    (``Rover.paper()``), so none is used above; with the bogie stopped at +-35 deg the
    printed poses (Tables IV-V) are unchanged and only the climbable height's plateau
    (every phase's grip met, f = 1) moves (docs/model.md, "Joint limits")."""
    free = rb.climbable_height(rb.Rover.paper(), 1.0)
    stop = rb.climbable_height(rb.Rover.paper(bogie_range=_STOPS), 1.0)
    return (
        "Joint limits: the paper's model has no stops on the bogie (`Rover.paper()`, "
        "`bogie_range=None`), and neither has any value above. With the bogie stopped at "
        "+-35 deg from its flat pose (the MuJoCo model's stops) no printed pose changes "
        "(Tables IV-V turn it by -13.5 and +12.9 deg); the climbable height's plateau "
        f"(f = 1) falls from {free.height * 1000:.1f} mm ({free.limited_by}) to "
        f"{stop.height * 1000:.1f} mm ({stop.limited_by})."
    )


# -- Fig. 33: the reactions of Eq. (16) at the minimum preload vs the torque on the wheels
#: How the torques on the driving wheels B and C "increase together in observance of the
#: adhesion limits" (Section 6; not stated): ``"grip_limit"``, in proportion to the loads,
#: reaching their grip limits together (the default rule of :func:`rbtools.min_preload`);
#: ``"equal"``, equal torques until the first wheel reaches its limit.
FIG33_PATHS = ("grip_limit", "equal")
_FIG33_N = 161  # points of each curve, before the two marked points are added
_FIG33_CSV = "fig33_reactions_vs_torque.csv"
_FIG33_PNG = "fig33_reactions_vs_torque.png"


@dataclass(frozen=True)
class Fig33Curve:
    """Wheel A pressed against a step of height r (flat pose, whole weight at D) along one
    drive path; every row is :func:`rbtools.against_step` at that row's drives.

    Attributes
    ----------
    preload_nmm : float
        Spring preload M_k0 (N*mm); Delta psi = 0, so M_k = M_k0 (no stiffness enters).
    path : str
        One of :data:`FIG33_PATHS`.
    friction : float
        Friction coefficient f on ground and face (-).
    wheel_radius : float
        r (m): a drive force F is the wheel torque r F.
    param : (n,) array
        Path parameter: the fraction ``s`` of the grip limits (``F_i = s f R_iZ``, -) for
        ``"grip_limit"``; the common drive force ``F_B = F_C`` (N) for ``"equal"``.
    drives : (n, 3) array
        Drive forces (F_A, F_B, F_C) on the ground (N; F_A = 0, A is pressed).
    torque_nmm : (n,) array
        Mean wheel torque of B and C, ``r (F_B + F_C) / 2`` (N*mm).
    vertical : (n, 3) array
        R_AZ (vertical friction the face must give A), R_BZ, R_CZ (N): Eq. (16).
    push : (n,) array
        Horizontal push of the face on A, R_AX = F_B + F_C (N).
    margins : dict of (n,) arrays
        The grip margins of :attr:`rbtools.step.contact.StepContact.margins` (N).
    engagement, engagement_nmm : float
        Parameter (and mean torque, N*mm) at which the drives reach their adhesion limit:
        ``s = 1`` (both at once) for ``"grip_limit"``, the first of B, C for ``"equal"``.
    engagement_wheel : str
        "B and C", "B" or "C": the wheel(s) at the limit there.
    excess : float
        ``R_AZ - f (F_B + F_C)`` at the engagement (N): 0 when Eq. (10) holds there as an
        equality, > 0 when A still slides down the face.
    equality, equality_nmm : float or None
        Parameter (and mean torque, N*mm) at which Eq. (10) becomes an equality,
        ``R_AZ = f (F_B + F_C)``; None if not reached before a wheel unloads.
    """

    preload_nmm: float
    path: str
    friction: float
    wheel_radius: float
    param: np.ndarray
    drives: np.ndarray
    torque_nmm: np.ndarray
    vertical: np.ndarray
    push: np.ndarray
    margins: dict
    engagement: float
    engagement_nmm: float
    engagement_wheel: str
    excess: float
    equality: float | None
    equality_nmm: float | None

    @property
    def holds_at_engagement(self) -> bool:
        """Eq. (10) is satisfied (as an equality at the minimum preload) by the time the
        drives reach their limit: ``excess <= 1e-9 N``."""
        return self.excess <= 1e-9


def _fig33_drives(resp: StepResponse, path: str, f: float, u: float) -> tuple:
    """Drives (F_A, F_B, F_C) in N at parameter ``u`` of ``path`` (see :class:`Fig33Curve`)."""
    if path == "equal":
        return (0.0, float(u), float(u))
    # F_d = s f N_d(F) with the normal forces affine in F: (I - s f J) F_d = s f N0_d
    J = np.asarray(resp.normal_per_drive)[np.ix_([1, 2], [1, 2])]
    N0 = np.asarray(resp.normal0)[[1, 2]]
    Fd = np.linalg.solve(np.eye(2) - u * f * J, u * f * N0)
    return (0.0, float(Fd[0]), float(Fd[1]))


def _first_rise(g, grid) -> float | None:
    """Where ``g`` first becomes >= 0 on ``grid``, refined by bisection; None if never."""
    lo = float(grid[0])
    if g(lo) >= 0:
        return lo
    for hi in map(float, grid[1:]):
        if g(hi) >= 0:
            for _ in range(80):
                mid = 0.5 * (lo + hi)
                lo, hi = (mid, hi) if g(mid) < 0 else (lo, mid)
            return hi
        lo = hi
    return None


def fig33_curve(
    rover: rb.Rover, friction: float, preload_nmm: float, path: str, n: int = _FIG33_N
) -> Fig33Curve:
    """The reactions of Eq. (16) (wheel A pressed against a step of height r, whole weight
    at D) with the preload ``preload_nmm`` as the torques on B and C grow along ``path``
    (paper Fig. 33); every point from :func:`rbtools.against_step`.

    Parameters
    ----------
    rover : Rover
        Geometry and masses; its spring is replaced by ``preload_nmm`` (k = 0: Delta psi
        = 0 in this pose anyway).
    friction : float
        Friction coefficient f on ground and face (-), Section 6's static 0.55.
    preload_nmm : float
        Spring preload M_k0 (N*mm).
    path : "grip_limit" or "equal"
        How the drives increase together (:data:`FIG33_PATHS`).
    n : int
        Points of the curve, before the engagement and the equality are added.

    Returns
    -------
    Fig33Curve
    """
    if path not in FIG33_PATHS:
        raise ValueError(f"path must be one of {FIG33_PATHS}, got {path!r}")
    f = float(friction)
    rv = rover.with_(spring_preload=preload_nmm / 1000.0, spring_k=0.0)
    resp = rb.step_response(rv, "A", "body")

    def contact(u: float) -> StepContact:
        return rb.against_step(rv, "A", _fig33_drives(resp, path, f, u), f, "body")

    top = 3.0 if path == "grip_limit" else 2.0 * rv.weight  # beyond every event here
    search = np.linspace(0.0, top, 601)
    if path == "grip_limit":
        engagement, wheel = 1.0, "B and C"
    else:
        slips = {
            w: _first_rise(lambda u, w=w: -contact(u).margins[f"{w} grip"], search) for w in "BC"
        }
        wheel = min((w for w in slips if slips[w] is not None), key=slips.get)
        engagement = slips[wheel]
    # Eq. (10) as an equality, searched only while B and C stay on the ground
    unload = _first_rise(lambda u: -min(contact(u).margins[f"{w} loaded"] for w in "BC"), search)
    if unload is not None:
        search = np.append(search[search < unload], unload)
    equality = _first_rise(lambda u: contact(u).margins["A grip"], search)
    if equality is not None and abs(equality - engagement) <= 1e-9 * max(1.0, engagement):
        equality = engagement  # the minimum preload: both at once (bisection round-off)
    hi = 1.2 * max(engagement, equality or 0.0)
    marks = [engagement] + ([equality] if equality is not None else [])
    param = np.unique(np.concatenate([np.linspace(0.0, hi, n), marks]))
    rows = [contact(u) for u in param]
    drives = np.array([_fig33_drives(resp, path, f, u) for u in param])

    def torque(u: float) -> float:
        d = _fig33_drives(resp, path, f, u)
        return 1000.0 * rv.r * (d[1] + d[2]) / 2

    return Fig33Curve(
        preload_nmm=float(preload_nmm),
        path=path,
        friction=f,
        wheel_radius=rv.r,
        param=param,
        drives=drives,
        torque_nmm=1000.0 * rv.r * (drives[:, 1] + drives[:, 2]) / 2,
        vertical=np.array([c.vertical for c in rows]),
        push=np.array([c.push for c in rows]),
        margins={k: np.array([c.margins[k] for c in rows]) for k in rows[0].margins},
        engagement=float(engagement),
        engagement_nmm=torque(engagement),
        engagement_wheel=wheel,
        excess=-contact(engagement).margins["A grip"],
        equality=equality,
        equality_nmm=None if equality is None else torque(equality),
    )


def fig33(rover: rb.Rover, friction: float, preloads_nmm) -> list[Fig33Curve]:
    """:func:`fig33_curve` for each preload (N*mm) and each path of :data:`FIG33_PATHS`,
    in that order (preload-major)."""
    return [fig33_curve(rover, friction, m, p) for m in preloads_nmm for p in FIG33_PATHS]


_PATH_LABEL = {
    "grip_limit": "torques in proportion to the loads (min_preload's rule)",
    "equal": "equal torques on B and C",
}


def _fig33_plot(path: Path, curves: list[Fig33Curve], labels: dict) -> None:
    """Fig. 33: one panel per (preload, drive path); axes in N and N*mm."""
    import matplotlib.pyplot as plt

    preloads = sorted({c.preload_nmm for c in curves}, key=[c.preload_nmm for c in curves].index)
    fig, axes = plt.subplots(len(preloads), len(FIG33_PATHS), figsize=(12, 4.2 * len(preloads)))
    axes = np.atleast_2d(axes)
    colors = {"A": "tab:blue", "B": "tab:orange", "C": "tab:green"}
    for c in curves:
        ax = axes[preloads.index(c.preload_nmm), FIG33_PATHS.index(c.path)]
        x = c.torque_nmm
        for i, w in enumerate("ABC"):
            lab = f"R_{w}Z" + (" (friction needed on the face)" if w == "A" else "")
            ax.plot(x, c.vertical[:, i], color=colors[w], label=lab)
        ax.plot(
            x,
            c.friction * c.push,
            color=colors["A"],
            ls="--",
            label="f (F_B + F_C): grip limit of R_AZ (Eq. 10)",
        )
        ax.axvspan(c.engagement_nmm, x[-1], color="0.85", lw=0)
        ax.axvline(
            c.engagement_nmm,
            color="tab:red",
            ls=":",
            lw=1.2,
            label=f"{c.engagement_wheel} at the grip limit: {c.engagement_nmm:.2f} N*mm",
        )
        if c.equality_nmm is not None:
            k = int(np.argmin(np.abs(x - c.equality_nmm)))
            ax.plot(
                [x[k]],
                [c.vertical[k, 0]],
                "ko",
                ms=6,
                label=f"Eq. 10 as an equality: {c.equality_nmm:.2f} N*mm",
            )
        ax.set_xlim(0, x[-1])
        ax.set_ylim(bottom=0)
        ax.grid(True, alpha=0.3)
        ax.set_xlabel("torque on the wheels, mean of B and C (N*mm)")
        ax.set_ylabel("force (N)")
        ax.set_title(
            f"M_k0 = {c.preload_nmm:.2f} N*mm ({labels[c.preload_nmm]}): {_PATH_LABEL[c.path]}",
            fontsize=9,
        )
        ax.legend(fontsize=7, loc="upper left")
    fig.suptitle(
        f"Fig. 33: reactions of Eq. (16) vs torque on the wheels (wheel A against the step, "
        f"whole weight at D, f = {curves[0].friction:g}; grey: drives beyond the adhesion "
        "limits)",
        fontsize=10,
    )
    fig.tight_layout()
    save_figure(fig, path, dpi=100)
    plt.close(fig)


def _fig33_csv(path: Path, curves: list[Fig33Curve]) -> None:
    with open(path, "w", newline="") as fh:
        wr = csv.writer(fh)
        wr.writerow(
            [
                "preload_Nmm",
                "drive_path",
                "param",
                "F_B_N",
                "F_C_N",
                "T_B_Nmm",
                "T_C_Nmm",
                "T_mean_Nmm",
                "R_AZ_N",
                "R_BZ_N",
                "R_CZ_N",
                "R_AX_N",
                "f_R_AX_N",
                "event",
            ]
        )
        for c in curves:
            r_mm = 1000.0 * c.wheel_radius
            for i, u in enumerate(c.param):
                event = []
                if u == c.engagement:
                    event.append("grip limit " + c.engagement_wheel)
                if c.equality is not None and u == c.equality:
                    event.append("Eq. 10 equality")
                wr.writerow(
                    [
                        f"{c.preload_nmm:.9f}",
                        c.path,
                        f"{u:.10g}",
                        *(f"{v:.9f}" for v in c.drives[i, 1:]),
                        *(f"{r_mm * v:.6f}" for v in c.drives[i, 1:]),
                        f"{c.torque_nmm[i]:.6f}",
                        *(f"{v:.9f}" for v in c.vertical[i]),
                        f"{c.push[i]:.9f}",
                        f"{c.friction * c.push[i]:.9f}",
                        "; ".join(event),
                    ]
                )


def _fig33_rows(curves: list[Fig33Curve], paper_nmm: float, ours_nmm: float) -> list[Comparison]:
    """The paper's claim (Eq. 10 an equality at the engagement with its minimum preload)
    beside ours, for the paper's preload and ours."""
    by = {(c.preload_nmm, c.path): c for c in curves}
    rows = []
    for m, who in ((paper_nmm, "paper"), (ours_nmm, "min_preload")):
        for path in FIG33_PATHS:
            c = by[(m, path)]
            eq = (
                f"the equality comes at {c.equality_nmm:.2f} N*mm"
                if c.equality_nmm is not None
                else "no equality before a wheel unloads"
            )
            holds = c.holds_at_engagement
            verb = "reach" if " and " in c.engagement_wheel else "reaches"
            rows.append(
                Comparison(
                    f"Fig. 33, M_k0 = {m:.2f} N*mm ({who}), {_PATH_LABEL[c.path]}: Eq. 10 "
                    "holds as an equality at the engagement",
                    "yes",
                    "yes" if holds else "no",
                    erratum="" if holds else "e20",
                    note=(
                        f"{c.engagement_wheel} {verb} the grip limit at "
                        f"{c.engagement_nmm:.2f} N*mm; R_AZ - f (F_B + F_C) there "
                        f"{c.excess:+.4f} N; {eq}"
                    ),
                )
            )
    c = by[(paper_nmm, "grip_limit")]
    rows.append(
        Comparison(
            f"Fig. 33, M_k0 = {paper_nmm:.2f} N*mm, drives at their grip limits: "
            "R_AZ - f (F_B + F_C) (0 if Eq. 10 is an equality)",
            0.0,
            round(c.excess, 5),
            "N",
            0.005,
            erratum="e20",
            note="A would still slide down the face" if c.excess > 0 else "",
        )
    )
    return rows


def _reading_rows(path: Path, readings: list[dict]) -> list[Comparison]:
    """Write the minimum preload under each reading of Section 6's unstated inputs to
    ``path`` (CSV, N*mm) and compare each with the paper's 13.5 N*mm.

    Parameters
    ----------
    path : Path
        The CSV file to write (``min_preload_readings.csv``).
    readings : list of dict
        The study's readings: ``label``, ``nmm`` (the minimum preload, N*mm, None where
        it has none), ``error`` and ``note``.

    Returns
    -------
    list of Comparison
        One row per reading (tolerance 0.05 N*mm).
    """
    rows = []
    with open(path, "w", newline="") as fh:
        wr = csv.writer(fh)
        wr.writerow(["reading", "min_preload_Nmm", "error"])
        for r in readings:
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
    return rows


def _friction_row(f13: float) -> Comparison:
    """The friction coefficient (-) at which the most faithful reading gives the paper's
    13.5 N*mm, beside Section 6's static friction (a diagnostic, tolerance 0.005)."""
    return Comparison(
        "friction at which the most faithful reading gives 13.5 N*mm",
        P.FRICTION_SECTION_6[0],
        round(f13, 4),
        "-",
        0.005,
        erratum="e20",
        note="a diagnostic: nothing uses it as an input",
    )


def _climbable_height_csv(path: Path, ch: dict) -> None:
    """Write the climbable step height (mm) over friction (-) and preload (N*mm) to
    ``path`` (CSV): one row per friction, one column per preload.

    Parameters
    ----------
    path : Path
        The CSV file to write (``climbable_height.csv``).
    ch : dict
        ``studies/plot_climbable_height.py``'s ``compute``: ``friction``,
        ``preload_nmm`` and ``height_mm`` (friction x preload).
    """
    with open(path, "w", newline="") as fh:
        wr = csv.writer(fh)
        wr.writerow(["friction", *(f"M_k0={m:g}Nmm" for m in ch["preload_nmm"])])
        for f, row in zip(ch["friction"], ch["height_mm"]):
            wr.writerow([f"{f:.4f}", *(f"{h:.3f}" for h in row)])


def _intro(faithful: float, f13: float, g13: dict) -> str:
    """The section's introduction: Section 6's minimum preload, the readings of its
    unstated inputs and what Fig. 33 shows with the paper's preload.

    Parameters
    ----------
    faithful : float
        The minimum preload of the most faithful reading (N*mm).
    f13 : float
        The friction coefficient (-) at which that reading gives 13.5 N*mm.
    g13 : dict
        Drive path -> :class:`Fig33Curve` with the paper's preload.

    Returns
    -------
    str
        Markdown.
    """
    return (
        "Section 6 gives the minimum preload as Eq. (10) used as an equality at the "
        "instant the front wheel is pressed against the step, 'assuming that the driving "
        "torques on the wheels ... increase together in observance of the adhesion "
        f"limits', and reports {P.MIN_PRELOAD_NMM} N*mm (f_s, f_d = "
        f"{P.FRICTION_SECTION_6}). The drives at engagement, which friction applies "
        "where, the weight and the mass model are not stated; rbtools.min_preload makes "
        "each an explicit parameter and solves the (linear) problem exactly. No reading "
        f"the text supports reaches {P.MIN_PRELOAD_NMM} N*mm: the most faithful gives "
        f"{faithful:.2f} N*mm, and {P.MIN_PRELOAD_NMM} N*mm would need f = {f13:.4f} "
        "(docs/errata.md#e20). Fig. 33 (the reactions of Eq. 16 vs the torque on the "
        f"wheels with that preload) shows it: with {P.MIN_PRELOAD_NMM} N*mm, R_AZ still "
        f"exceeds its limit f (F_B + F_C) by {g13['grip_limit'].excess:.3f} N when B and "
        "C reach their grip limits."
    )


def _fig33_table(curves: list[Fig33Curve], fs: float, ours_nmm: float, g13: dict) -> Table:
    """Fig. 33's table: the paper's claim (Eq. 10 an equality at the engagement) beside
    ours for the paper's preload and min_preload's.

    Parameters
    ----------
    curves : list of Fig33Curve
        :func:`fig33` of both preloads.
    fs : float
        Friction coefficient f on ground and face (-).
    ours_nmm : float
        min_preload's answer (N*mm).
    g13 : dict
        Drive path -> :class:`Fig33Curve` with the paper's preload.

    Returns
    -------
    Table
    """
    return Table(
        f"Fig. 33: reactions of Eq. (16) vs torque on the wheels at the minimum preload (f = {fs})",
        _fig33_rows(curves, P.MIN_PRELOAD_NMM, ours_nmm),
        "Wheel A pressed against a step of height r, all wheels on the lower level "
        "(Delta psi = 0), whole weight at D (Eqs. 10-16), f = f_s on ground and face; "
        "each point from rbtools.against_step. 'Engagement' = the torques on B and C, "
        "rising together, reach the adhesion limit: both at once when they rise in "
        "proportion to the loads (min_preload's rule), the first wheel when they are "
        f"equal. With {P.MIN_PRELOAD_NMM} N*mm, R_AZ reaches its limit f (F_B + F_C) "
        f"only at {g13['grip_limit'].equality_nmm:.2f} N*mm (proportional) or "
        f"{g13['equal'].equality_nmm:.2f} N*mm (equal), beyond the "
        f"{g13['grip_limit'].engagement_nmm:.2f} / {g13['equal'].engagement_nmm:.2f} "
        f"N*mm at which the drives reach their limits; with min_preload's "
        f"{ours_nmm:.2f} N*mm the equality falls on the grip limits. Data: "
        f"data/{_FIG33_CSV}.",
    )


#: the section's figures (file in ``figures/``, caption), in report order
_FIGURES = (
    (
        _FIG33_PNG,
        "Fig. 33: R_AZ, R_BZ, R_CZ (Eq. 16) and the grip limit f (F_B + F_C) of R_AZ "
        "(Eq. 10) vs the torque on the wheels, with the paper's 13.5 N*mm (top) and "
        "min_preload's value (bottom), the torques in proportion to the loads (left) or "
        "equal (right); the dot marks where Eq. 10 becomes an equality, the dotted line "
        "where the drives reach their grip limit.",
    ),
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
)


def build(ctx: Context) -> Section:
    """The section: Section 6's minimum preload under each reading, its multibody
    outcomes, Fig. 33, the climbable height and the design answers beyond the paper
    (figures and their data written to ``ctx``).

    Parameters
    ----------
    ctx : Context
        The report's output folders.

    Returns
    -------
    Section
    """
    rover = rb.Rover.paper()
    sens_mod = _study("plot_min_preload_sensitivity")
    ch_mod = _study("plot_climbable_height")
    data = sens_mod.plot(ctx.figures / "min_preload_sensitivity.png", rover)
    rows = _reading_rows(ctx.data / "min_preload_readings.csv", data["readings"])
    f13 = sens_mod.friction_for(P.MIN_PRELOAD_NMM, rover)
    rows.append(_friction_row(f13))
    ch = ch_mod.compute(rover)
    ch_mod.plot(ctx.figures / "climbable_height.png", ch)
    _climbable_height_csv(ctx.data / "climbable_height.csv", ch)
    faithful = data["readings"][0]["nmm"]
    fs = P.FRICTION_SECTION_6[0]
    ours_nmm = 1000.0 * rb.min_preload(rover, fs, mass_model="body")  # most faithful (E20)
    curves = fig33(rover, fs, (P.MIN_PRELOAD_NMM, ours_nmm))
    _fig33_plot(
        ctx.figures / _FIG33_PNG, curves, {P.MIN_PRELOAD_NMM: "paper", ours_nmm: "min_preload"}
    )
    _fig33_csv(ctx.data / _FIG33_CSV, curves)
    g13 = {c.path: c for c in curves if c.preload_nmm == P.MIN_PRELOAD_NMM}
    sec = Section(
        "Design: minimum and optimal spring preload, friction, climbable height",
        intro=_intro(faithful, f13, g13),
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
    sec.tables.append(_fig33_table(curves, fs, ours_nmm, g13))
    sec.figures += _FIGURES
    sec.text_after = _beyond(rover, ch)
    cmp_text = _comparison(ctx, sec)
    if cmp_text:
        sec.text_after += "\n\n" + cmp_text
    return sec


#: the optimiser comparison's stored results (``studies/plot_design_comparison.py``
#: writes them; about a minute to recompute, so the report only reads them)
COMPARISON_JSON = "design_comparison.json"


def _comparison(ctx: Context, sec: Section) -> str:
    """The optimiser comparison: the figure redrawn from the stored results
    (``out/data`` first, then ``reports/data``) and its table; "" when none is stored."""
    import json

    for f in (ctx.data / COMPARISON_JSON, data_dir("reports/data") / COMPARISON_JSON):
        if f.is_file():
            d = json.loads(f.read_text())
            break
    else:
        return ""
    if not (ctx.data / COMPARISON_JSON).is_file():  # the report's data beside its text
        (ctx.data / COMPARISON_JSON).write_text(f.read_text())
    mod = _study("plot_design_comparison")
    mod.plot(ctx.figures / "design_comparison.png", d)
    sec.figures.append(
        (
            "design_comparison.png",
            "Best climbable step height reached against model evaluations (log scale): "
            "random search, CMA-ES, pymoo's GA and rbtools.optimise_design (IPOPT, exact "
            "derivatives, multi-start), the paper's rover at f = "
            f"{d['friction']}, L1-L4 within +-{100 * d['span']:.0f} % (stored results of "
            "studies/plot_design_comparison.py).",
        )
    )
    g = d["methods"]["gradient (IPOPT)"]["runs"][0]
    first = [p for p in g["per_start_mm"] if p["round"] == 0]
    bad = [p for p in first if p["exact_mm"] < p["nlp_mm"] - 0.1]
    ref = d.get("random_reference")
    parts = [
        "### Design optimisers compared",
        "",
        f"The same problem (maximise the climbable height of the paper's rover at f = "
        f"{d['friction']} over L1-L4 within +-{100 * d['span']:.0f} %) and the same budget "
        f"of {d['budget']} model evaluations for the black-box methods, "
        f"{d['seeds']} seeds each. A black-box evaluation is one design's climbable height "
        "(the stored run used the 48-height scan and bisection that the exact method has "
        "since replaced); the gradient method's is one evaluation of the "
        "NLP's constraints by IPOPT (every phase at every checked height), its derivative "
        "callbacks counted apart. Stored results: data/design_comparison.json "
        "(rerun studies/plot_design_comparison.py to refresh).",
        "",
        mod.markdown(d),
        "",
        "'To within 0.1 mm': the evaluations after which the best design came within "
        "0.1 mm of the best known value (the slowest seed).",
    ]
    if bad:
        parts += [
            "",
            f"The problem is multimodal in the height: {len(bad)} of the gradient method's "
            f"{len(first)} starts (seed 0) first converged to a design whose NLP value "
            f"({bad[0]['nlp_mm']:.1f} mm) fails at a lower step (its exact climbable height "
            f"{bad[0]['exact_mm']:.1f} mm: the feasible set in h is not an interval); the "
            "exchange round added the failing heights and re-solved from the best designs, "
            f"reaching {g['best_mm']:.2f} mm.",
        ]
    values = sorted({round(p["nlp_mm"], 2) for p in first})
    parts[-1] += (
        " Every start reached the same NLP value: the multi-start found no second basin in L1-L4."
        if len(values) == 1
        else f" The starts reached {len(values)} distinct NLP values "
        f"({', '.join(f'{v:.2f}' for v in values)} mm): the best is kept."
    )
    if ref:
        parts += [
            "",
            f"Best of {ref['evaluations']} random designs: {ref['best_mm']:.2f} mm "
            f"({ref['wall_s']:.1f} s).",
        ]
    return "\n".join(parts)

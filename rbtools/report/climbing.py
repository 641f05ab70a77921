"""Report section: a wheel against a step and the torsion spring (paper Sections 3-5,
Eqs. 10-21, Figs. 13-26, Tables IV-V).

Every number comes from the general model (:func:`rbtools.against_step` and its exact
affine map); the paper's printed values and claims are read from
:mod:`rbtools.report.paper_values` only to be shown beside ours.
"""

from __future__ import annotations

import csv
from dataclasses import dataclass

import numpy as np

import rbtools as rb
from rbtools.report import paper_values as P
from rbtools.report.climbing_equations import (
    F_DEFAULT,
    F_SECTION6,
    NMM,
    eq_tables,
    tables_IV_V,
)
from rbtools.report.core import Comparison, Context, Section, Table, save_figure
from rbtools.spring import spring_moment
from rbtools.step.contact import PhaseSweep, feasible_range, phase_sweep, unloading_drive


@dataclass(frozen=True)
class _Fig:
    key: str
    title: str
    wheel: str
    driver: str
    drive: tuple[float, float, float]
    f: float
    preload_nmm: float = 0.0
    k_nmm: float = 0.0
    f_printed: bool = True


def _figs() -> list[_Fig]:
    s19, s26 = P.FIG19_SPRING, P.FIG26_SPRING
    return [
        _Fig(
            "13",
            "A against the step, f = 0.5, F_B = 0",
            "A",
            "C",
            (0.0, P.FIG13["F_B_N"], 0.0),
            P.FIG13["f"],
        ),
        _Fig(
            "15",
            "A against the step, f = 1, F_B = 0",
            "A",
            "C",
            (0.0, P.FIG15["F_B_N"], 0.0),
            P.FIG15["f"],
        ),
        _Fig(
            "16",
            "A against the step, f = 0.5, F_B = 0.05 N",
            "A",
            "C",
            (0.0, P.FIG16["F_B_N"], 0.0),
            P.FIG16["f"],
        ),
        _Fig(
            "19",
            "A against the step with spring (M_k0 = 3 N*mm, k = 20 N*mm/rad), F_B = 0.1 N, f = 0.5",
            "A",
            "C",
            (0.0, s19["F_B_N"], 0.0),
            s19["f"],
            s19["M_k0_Nmm"],
            s19["k_Nmm_per_rad"],
        ),
        _Fig(
            "21",
            "B against the step, A idler, no spring",
            "B",
            "C",
            (0.0, 0.0, 0.0),
            F_DEFAULT,
            f_printed=False,
        ),
        _Fig(
            "22",
            "B against the step, F_A = 1 N, no spring",
            "B",
            "C",
            (P.FIG22["F_A_N"], 0.0, 0.0),
            F_DEFAULT,
            f_printed=False,
        ),
        _Fig(
            "25",
            "C against the step, B driving, A idler, no spring",
            "C",
            "B",
            (0.0, 0.0, 0.0),
            F_DEFAULT,
            f_printed=False,
        ),
        _Fig(
            "26",
            "C against the step with spring (M_k0 = 3 N*mm, k = 20 N*mm/rad)",
            "C",
            "B",
            (0.0, 0.0, 0.0),
            F_DEFAULT,
            s26["M_k0_Nmm"],
            s26["k_Nmm_per_rad"],
            False,
        ),
    ]


def _readings() -> dict[str, tuple[rb.Rover, str]]:
    rv = rb.Rover.paper()
    return {
        "W = 6.435 N at D": (rv, "body"),
        "W = 0.656 N at D": (rv.with_(g=1.0), "body"),  # the printed 0.656 taken as N
        "W = 6.435 N, wheel masses": (rv, "wheels"),
    }


def _with_spring(rv: rb.Rover, fig: _Fig) -> rb.Rover:
    return rv.with_(spring_preload=fig.preload_nmm / NMM, spring_k=fig.k_nmm / NMM)


def _range(rv, fig: _Fig, mass_model, f=None):
    return feasible_range(
        rv, fig.wheel, fig.driver, fig.f if f is None else f, fig.drive, mass_model
    )


def _min_friction(rv, fig: _Fig, mass_model, hi=5.0) -> float | None:
    """Smallest friction coefficient (3 decimals) for which some drive of the figure's
    driver makes the phase feasible (bisection on the exact feasible_range)."""
    if _range(rv, fig, mass_model, hi) is None:
        return None
    lo = 0.0
    while hi - lo > 5e-4:
        mid = 0.5 * (lo + hi)
        if _range(rv, fig, mass_model, mid) is None:
            lo = mid
        else:
            hi = mid
    return hi


def _min_preload_nmm(rv, fig: _Fig, mass_model, top=400.0) -> float | None:
    """Smallest preload (N*mm, 0.01 N*mm) for which the figure's conditions have a
    feasible drive range (scan, then bisection)."""
    grid = np.arange(0.0, top + 1e-9, 1.0)
    prev = None
    for m in grid:
        if _range(rv.with_(spring_preload=m / NMM), fig, mass_model) is not None:
            if prev is None:
                return 0.0
            lo, hi = prev, m
            while hi - lo > 0.005:
                mid = 0.5 * (lo + hi)
                if _range(rv.with_(spring_preload=mid / NMM), fig, mass_model) is None:
                    lo = mid
                else:
                    hi = mid
            return hi
        prev = m
    return None


def _can(rng) -> str:
    return "can start" if rng is not None else "cannot start"


def _fmt_range(rng) -> str:
    if rng is None:
        return "no feasible drive"
    return f"{rng.low:.3f} .. {rng.high:.3f} N ({rng.low_binding} .. {rng.high_binding})"


def _threshold(sw: PhaseSweep, name: str, side: str) -> float | None:
    """First swept value where margin ``name`` turns >= 0 (side 'from') or last where
    it is >= 0 (side 'until'); from the exact affine margins, linear interpolation."""
    m = sw.margins[name]
    ok = m >= 0
    if side == "from":
        idx = np.flatnonzero(ok)
        return float(sw.values[idx[0]]) if idx.size else None
    idx = np.flatnonzero(ok)
    return float(sw.values[idx[-1]]) if idx.size else None


# -- figures ------------------------------------------------------------------------------
def _band_legend(sw: PhaseSweep) -> list:
    """Legend entries of what every panel of a step figure shades or marks."""
    from matplotlib.lines import Line2D
    from matplotlib.patches import Patch

    out = []
    if sw.feasible_range is not None:
        out.append(Patch(color="tab:green", alpha=0.12, lw=0, label="feasible drive range"))
    if sw.bands():
        out.append(
            Patch(
                color="tab:red",
                alpha=0.6,
                lw=0,
                label="out of range: a wheel unloaded or a grip limit exceeded",
            )
        )
    x = sw.values
    if sw.unloading is not None and x[0] <= sw.unloading <= x[-1]:
        out.append(Line2D([], [], color="k", ls=":", lw=1, label="first wheel to unload"))
    return out


#: the colour of each wheel in the step figures
_WHEEL_COLOURS = {"A": "tab:blue", "B": "tab:orange", "C": "tab:green"}


def _unloading_shown(sw: PhaseSweep) -> bool:
    """Whether the drive at which a wheel unloads (N) lies within the swept range."""
    x = sw.values
    return sw.unloading is not None and x[0] <= sw.unloading <= x[-1]


def _shade_panels(axes, fig: _Fig, sw: PhaseSweep) -> None:
    """What every panel shows: the out-of-range bands (red, at the bottom), the
    feasible drive range (green), the drive at which a wheel unloads (dotted)."""
    x = sw.values
    for ax in axes:
        for lo, hi, _names in sw.bands():
            ax.axvspan(lo, hi, ymin=0.0, ymax=0.04, color="tab:red", alpha=0.6, lw=0)
        if sw.feasible_range is not None:
            r = sw.feasible_range
            ax.axvspan(r.low, min(r.high, x[-1]), color="tab:green", alpha=0.12, lw=0)
        if _unloading_shown(sw):
            ax.axvline(sw.unloading, color="k", ls=":", lw=1)
        ax.grid(True, alpha=0.3)
        ax.set_xlabel(f"F_{fig.driver} (N)")


def _plot_vertical(ax, fig: _Fig, sw: PhaseSweep) -> None:
    """Panel (a): the vertical reactions (N), the unloading drive annotated."""
    x = sw.values
    j = "ABC".index(fig.wheel)
    for i, w in enumerate("ABC"):
        lab = f"R_{w}Z" + (" (friction on the face)" if i == j else "")
        ax.plot(x, sw.vertical[:, i], color=_WHEEL_COLOURS[w], label=lab)
    ax.axhline(0, color="k", lw=0.6)
    if _unloading_shown(sw):
        ax.annotate(
            f"F_{fig.driver}* = {sw.unloading:.3f} N ({sw.unloading_wheel} unloads)",
            (sw.unloading, 0),
            xytext=(4, 8),
            textcoords="offset points",
            fontsize=8,
        )
    ax.set_ylabel("vertical force (N)")
    ax.set_title("(a) vertical reactions")
    ax.legend(fontsize=8)


def _plot_ground_wheels(ax, fig: _Fig, sw: PhaseSweep) -> None:
    """Panel (b): each wheel on the ground, its drive against its grip limit (N)."""
    x = sw.values
    j = "ABC".index(fig.wheel)
    for i in (i for i in range(3) if i != j):
        w = "ABC"[i]
        c = _WHEEL_COLOURS[w]
        ax.plot(x, np.abs(sw.tangential[:, i]), color=c, label=f"|F_{w}|")
        ax.plot(x, sw.limits[:, i], color=c, ls="--", label=f"f R_{w}Z (grip limit)")
    ax.set_ylabel("tangential force (N)")
    ax.set_title("(b) ground wheels: drive vs grip limit")
    ax.legend(fontsize=8)


def _plot_face_wheel(ax, fig: _Fig, sw: PhaseSweep) -> None:
    """Panel (c): the pressed wheel's friction on the face against its limit (N)."""
    x = sw.values
    j = "ABC".index(fig.wheel)
    w = fig.wheel
    c = _WHEEL_COLOURS[w]
    ax.plot(x, sw.tangential[:, j], color=c, label=f"R_{w}Z friction needed")
    ax.plot(x, sw.limits[:, j], color=c, ls="--", label=f"f R_{w}X (grip limit)")
    ax.set_ylabel("vertical friction on the face (N)")
    ax.set_title(f"(c) wheel {w} on the face")
    ax.legend(fontsize=8)


def _write_sweep_csv(path, fig: _Fig, sw: PhaseSweep) -> None:
    """The swept drive and the forces of a step figure (N), one row per drive."""
    x = sw.values
    with open(path, "w", newline="") as fh:
        wr = csv.writer(fh)
        wr.writerow(
            [
                f"F_{fig.driver}_N",
                "R_AZ_N",
                "R_BZ_N",
                "R_CZ_N",
                "T_A_N",
                "T_B_N",
                "T_C_N",
                "limit_A_N",
                "limit_B_N",
                "limit_C_N",
                "push_N",
                "feasible",
                "binding",
            ]
        )
        for i in range(len(x)):
            wr.writerow(
                [
                    f"{x[i]:.5f}",
                    *(f"{v:.6f}" for v in sw.vertical[i]),
                    *(f"{v:.6f}" for v in sw.tangential[i]),
                    *(f"{v:.6f}" for v in sw.limits[i]),
                    f"{sw.push[i]:.6f}",
                    int(sw.feasible[i]),
                    sw.binding[i],
                ]
            )


def _plot(ctx: Context, fig: _Fig, sw: PhaseSweep, fname: str, subtitle: str) -> None:
    """The step figure of ``fig`` (three panels over the swept drive) as
    ``figures/fname``, its data as ``data/`` CSV of the same name."""
    import matplotlib.pyplot as plt

    figp, axes = plt.subplots(1, 3, figsize=(15, 4.2))
    _shade_panels(axes, fig, sw)
    _plot_vertical(axes[0], fig, sw)
    _plot_ground_wheels(axes[1], fig, sw)
    _plot_face_wheel(axes[2], fig, sw)
    figp.suptitle(f"Fig. {fig.key}: {fig.title} -- {subtitle}", fontsize=10)
    figp.legend(handles=_band_legend(sw), loc="lower center", ncol=3, fontsize=8, frameon=False)
    figp.tight_layout(rect=(0, 0.06, 1, 1))
    save_figure(figp, ctx.figures / fname, dpi=100)
    plt.close(figp)
    _write_sweep_csv(ctx.data / fname.replace(".png", ".csv"), fig, sw)


def _sweep(rv, fig: _Fig, mass_model, f=None, xmax=None):
    rvs = _with_spring(rv, fig)
    Fs = None
    try:
        Fs = unloading_drive(rvs, fig.wheel, fig.driver, fig.drive, mass_model)
    except ValueError:
        pass
    top = xmax or (1.25 * Fs if Fs and Fs > 0 else 1.0 * rv.weight)
    xs = np.linspace(0.0, top, 401)
    return phase_sweep(
        rvs, fig.wheel, fig.driver, xs, fig.f if f is None else f, fig.drive, mass_model
    )


# -- tables -------------------------------------------------------------------------------
def _spring_table(rover: rb.Rover) -> tuple[Table, list]:
    s19 = P.FIG19_SPRING
    base = rover.with_(spring_preload=s19["M_k0_Nmm"] / NMM, spring_k=s19["k_Nmm_per_rad"] / NMM)
    one = base.with_(spring_one_sided=True)
    rows = []
    mk_iv = spring_moment(base, rb.step_pose(base, "B", base.r).psi) * NMM
    mk_iv1 = spring_moment(one, rb.step_pose(one, "B", one.r).psi) * NMM
    mk_v = spring_moment(base, rb.step_pose(base, "C", base.r).psi) * NMM
    rows.append(
        Comparison(
            "Table IV pose: M_k, Eq. 14 linear",
            P.TABLE_IV_SPRING_NMM,
            round(mk_iv, 3),
            "N*mm",
            0.5,
            erratum="e14",
            note="paper: 'Delta psi negative, M_k can be considered zero'",
        )
    )
    rows.append(
        Comparison(
            "Table IV pose: M_k, one-sided spring",
            P.TABLE_IV_SPRING_NMM,
            round(mk_iv1, 3),
            "N*mm",
            1e-9,
        )
    )
    rows.append(
        Comparison(
            "Table V pose: M_k > M_k0",
            "yes",
            "yes" if mk_v > s19["M_k0_Nmm"] else "no",
            note=f"M_k = {mk_v:.3f} N*mm",
        )
    )
    # which reading reproduces Figs. 21-22 (phase B feasible with A idler)?
    fig21 = [f for f in _figs() if f.key == "21"][0]
    data = []
    for label, rv in (("no spring", rover), ("linear", base), ("one-sided", one)):
        for f in (F_DEFAULT, F_SECTION6):
            for wname, (rw, mm) in _readings().items():
                rvx = rw.with_(
                    spring_preload=rv.spring_preload,
                    spring_k=rv.spring_k,
                    spring_one_sided=rv.spring_one_sided,
                )
                rng = feasible_range(rvx, "B", "C", f, fig21.drive, mm)
                data.append((label, f, wname, rng))
    for label, f, wname, rng in data:
        if wname != "W = 6.435 N at D" and not (wname == "W = 0.656 N at D" and f == F_DEFAULT):
            continue
        spring = "no spring" if label == "no spring" else f"M_k0 = 3 N*mm, {label} spring"
        rows.append(
            Comparison(
                f"Fig. 21 (A idler), {spring}, f = {f}, {wname}",
                "can start",
                _can(rng),
                erratum="" if rng is not None else "e13",
                note=_fmt_range(rng),
            )
        )
    return Table(
        "The spring in the Table IV and V poses (M_k0 = 3 N*mm, k = 20 N*mm/rad)",
        rows,
        "Eq. 14 with psi0 from the flat pose; Figs. 21-22 are printed without "
        "spring, so the rows check whether either reading of the spring changes "
        "their conclusion.",
    ), data


@dataclass(frozen=True)
class _MainReading:
    """The main reading of the figures (W = 6.435 N whole at D), what their rows share.

    Attributes
    ----------
    weight : float
        The rover's weight (N).
    mass_model : str
    sweeps : dict
        Figure key -> :class:`~rbtools.step.contact.PhaseSweep` of the drive.
    rovers : dict
        Figure key -> the rover with the figure's spring (SI).
    figs : dict
        Figure key -> :class:`_Fig`.
    claims : dict
        The paper's claims, :data:`rbtools.report.paper_values.STEP_CLAIMS`.
    """

    weight: float
    mass_model: str
    sweeps: dict
    rovers: dict
    figs: dict
    claims: dict

    def grip_start(self, key: str) -> float:
        """:func:`_a_grip_start` of figure ``key`` (N)."""
        return _a_grip_start(self.rovers[key], self.figs[key], self.mass_model)

    def min_friction(self, key: str) -> float | None:
        """:func:`_min_friction` of figure ``key``."""
        return _min_friction(self.rovers[key], self.figs[key], self.mass_model)

    def section6_range(self, key: str):
        """The feasible drive range of figure ``key`` at the Section 6 friction."""
        return _range(self.rovers[key], self.figs[key], self.mass_model, F_SECTION6)


def _main_reading(ctx: Context, sec: Section) -> _MainReading:
    """Sweep every figure under the main reading, plot each into ``sec``'s figures."""
    main_rv, main_mm = _readings()["W = 6.435 N at D"]
    sweeps = {}
    for fig in _figs():
        sw = _sweep(main_rv, fig, main_mm)
        sweeps[fig.key] = sw
        fname = f"fig{fig.key}_step.png"
        ftxt = f"f = {fig.f}" + ("" if fig.f_printed else " (assumed; not printed)")
        _plot(ctx, fig, sw, fname, f"W = {main_rv.weight:.3f} N at D, {ftxt}")
        sec.figures.append(
            (
                fname,
                f"Fig. {fig.key}: {fig.title}; ours, W = "
                f"{main_rv.weight:.3f} N whole at D, {ftxt}. Green: feasible "
                "drive range; red bottom band: out of range (a wheel unloaded or "
                "a grip limit exceeded); dotted: the first wheel to unload.",
            )
        )
    return _MainReading(
        weight=main_rv.weight,
        mass_model=main_mm,
        sweeps=sweeps,
        rovers={f.key: _with_spring(main_rv, f) for f in _figs()},
        figs={f.key: f for f in _figs()},
        claims=P.STEP_CLAIMS,
    )


def _fig13_14_rows(m: _MainReading) -> list[Comparison]:
    """Fig. 13 (can A begin, its grip only beyond F_C*) and Fig. 14 (the wheel that
    unloads)."""
    sw = m.sweeps["13"]
    c_until = _threshold(sw, "C grip", "until")
    Fs13 = sw.unloading
    a_exact = m.grip_start("13")
    return [
        Comparison(
            "Fig. 13 (f = 0.5, F_B = 0): can A begin to climb?",
            m.claims["13"],
            _can(sw.feasible_range),
            note=f"A's grip holds only from F_C = {a_exact:.3f} N > "
            f"F_C* = {Fs13:.3f} N; C slips above {c_until:.3f} N",
        ),
        Comparison(
            "Fig. 13: R_AZ below its grip limit only beyond F_C*",
            "yes",
            "yes" if a_exact > Fs13 else "no",
        ),
        Comparison(
            "Fig. 14: the wheel that unloads as F_C grows",
            m.claims["14"],
            f"{sw.unloading_wheel} unloads",
            note=f"F_C* = {Fs13:.4f} N (no value printed)",
        ),
    ]


def _fig15_rows(m: _MainReading) -> list[Comparison]:
    """Fig. 15 (f = 1): can A begin, the feasible drives below F_C*."""
    sw = m.sweeps["15"]
    rng = sw.feasible_range
    below = rng is not None and rng.high <= sw.unloading + 1e-9
    return [
        Comparison(
            "Fig. 15 (f = 1): can A begin to climb?",
            m.claims["15"],
            _can(rng),
            note=_fmt_range(rng),
        ),
        Comparison(
            "Fig. 15: the feasible F_C lie below F_C*, C does not slip",
            "yes",
            "yes" if below and rng.high_binding != "C grip" else "no",
            note=f"F_C* = {sw.unloading:.3f} N",
        ),
    ]


def _fig16_rows(m: _MainReading) -> list[Comparison]:
    """Fig. 16 (F_B = 0.05 N): can A begin, F_C* against Fig. 13's, C's grip remark
    (erratum E12)."""
    sw = m.sweeps["16"]
    Fs13 = m.sweeps["13"].unloading
    dF = sw.unloading - Fs13
    c_until = _threshold(sw, "C grip", "until")
    b_until = _threshold(sw, "B grip", "until")
    return [
        Comparison(
            "Fig. 16 (f = 0.5, F_B = 0.05 N): can A begin to climb?",
            m.claims["16"],
            _can(sw.feasible_range),
            note=f"A's grip holds only from F_C = {m.grip_start('16'):.3f} N",
        ),
        Comparison(
            "Fig. 16: F_C* vs Fig. 13",
            m.claims["16 F_C*"],
            "slightly increased" if 0 < dF < 0.05 * Fs13 else f"{dF:+.3g} N",
            note=f"F_C* = {sw.unloading:.4f} N, {dF:+.4f} N",
        ),
        Comparison(
            "Fig. 16: C's grip (F_C <= f R_CZ) near F_C*",
            m.claims["16 C grip"],
            f"fails above {c_until:.2f} N",
            agree=False,
            erratum="e12",
            note=f"read as B's grip (F_B <= f R_BZ): holds up to {b_until:.3f} N,"
            f" just below F_C* = {sw.unloading:.3f} N",
        ),
    ]


def _fig19_rows(m: _MainReading) -> list[Comparison]:
    """Fig. 19 (the spring, F_B = 0.1 N): can A begin, with the friction or preload
    it needs (erratum E12)."""
    sw = m.sweeps["19"]
    fmin = m.min_friction("19")
    mk_need = _min_preload_nmm(m.rovers["19"], m.figs["19"], m.mass_model)
    return [
        Comparison(
            "Fig. 19 (M_k0 = 3 N*mm, F_B = 0.1 N, f = 0.5): can A begin?",
            m.claims["19"],
            _can(sw.feasible_range),
            erratum="e12",
            note=f"A's grip from F_C = "
            f"{m.grip_start('19'):.3f} N, C's grip "
            f"until {_threshold(sw, 'C grip', 'until'):.3f} N; needs f >= "
            f"{fmin:.3f}, or M_k0 >= {_n(mk_need)} N*mm",
        )
    ]


def _can_start_rows(m: _MainReading, key: str, wheel: str, section6: str) -> list[Comparison]:
    """Whether ``wheel`` can begin to climb in figure ``key`` (its friction not
    printed) at the assumed f and at the Section 6 friction (``section6`` follows it in
    the item)."""
    rng = m.sweeps[key].feasible_range
    rng55 = m.section6_range(key)
    return [
        Comparison(
            f"Fig. {key}: can {wheel} begin to climb (f = {F_DEFAULT} assumed)?",
            "can start",
            _can(rng),
            erratum="" if rng else "e13",
            note=f"needs f >= {m.min_friction(key):.3f}",
        ),
        Comparison(
            f"Fig. {key}: can {wheel} begin to climb (f = {F_SECTION6}{section6})?",
            "can start",
            _can(rng55),
            note=_fmt_range(rng55),
        ),
    ]


def _figs21_22_trend_rows(m: _MainReading) -> list[Comparison]:
    """How the reactions of Figs. 21-22 (B against the step) change with the drives
    (the exact affine map; erratum E13)."""
    resp = rb.step_response(m.rovers["21"], "B", m.mass_model)
    rA = resp.normal_per_drive[0][2]
    rB = resp.pressed_per_drive[2]
    rCA = resp.normal_per_drive[2][0]
    rBA = resp.pressed_per_drive[0]
    a_from = _threshold(m.sweeps["22"], "A grip", "from")
    return [
        Comparison(
            "Fig. 21: R_AZ vs F_C",
            m.claims["21 R_AZ"],
            "grows with F_C" if rA > 0 else "falls with F_C",
            note=f"d R_AZ/d F_C = {rA:+.4f}",
        ),
        Comparison(
            "Fig. 21: B's friction needed (R_BZ) vs F_C",
            m.claims["21 R_BZ"],
            "falls with F_C" if rB < 0 else "grows with F_C",
            note=f"d R_BZ/d F_C = {rB:+.4f}",
        ),
        Comparison(
            "Fig. 22: R_CZ (C's driving capacity) vs F_A",
            m.claims["22 R_CZ"],
            "unchanged by F_A" if abs(rCA) < 1e-9 else f"{rCA:+.3g} per N",
        ),
        Comparison(
            "Fig. 22: A (F_A = 1 N) keeps its grip only for higher F_C",
            "yes",
            "yes" if a_from and a_from > 0 else "no",
            note=f"A's grip holds from F_C = {_n(a_from)} N",
        ),
        Comparison(
            "Fig. 22: R_BZ increases with the push (F_A)",
            "increases",
            "unchanged" if abs(rBA) < 1e-9 else f"{rBA:+.3g} per N",
            erratum="e13",
            agree=abs(rBA) > 1e-9 and rBA > 0,
            note="F_A acts at A's contact, at the height of B's face contact: "
            "no moment; only B's grip limit f (F_A + F_C) grows",
        ),
    ]


def _fig25_trend_rows(m: _MainReading) -> list[Comparison]:
    """How the reactions of Fig. 25 (C against the step) change with B's drive."""
    resp25 = rb.step_response(m.rovers["25"], "C", m.mass_model)
    rB = resp25.normal_per_drive[1][1]
    rC = resp25.pressed_per_drive[1]
    return [
        Comparison(
            "Fig. 25: R_BZ vs F_B",
            m.claims["25 R_BZ"],
            "grows with F_B" if rB > 0 else "falls with F_B",
            note=f"d R_BZ/d F_B = {rB:+.4f}",
        ),
        Comparison(
            "Fig. 25: C's vertical friction vs F_B",
            m.claims["25 R_CZ"],
            "falls with F_B" if rC < 0 else "grows with F_B",
            note=f"d R_CZ/d F_B = {rC:+.4f}",
        ),
    ]


def _fig26_spring_rows(m: _MainReading) -> list[Comparison]:
    """The spring's effect on the vertical reactions, Fig. 26 against Fig. 25 (N)."""
    resp26 = rb.step_response(m.rovers["26"], "C", m.mass_model)
    dM = resp26.spring_moment
    d = {
        "A": resp26.normal_per_moment[0] * dM,
        "B": resp26.normal_per_moment[1] * dM,
        "C": resp26.pressed_per_moment * dM,
    }
    return [
        Comparison(
            f"Fig. 26 vs 25: spring's effect on R_{w}Z",
            m.claims[f"26 R_{w}Z"],
            "increases" if d[w] > 0 else "decreases",
            note=f"{d[w]:+.4f} N at M_k = {dM * NMM:.2f} N*mm, any F_B",
        )
        for w in "BAC"
    ]


#: the figures whose printed conclusion is that the wheel can start
_CAN_START = ("15", "19", "21", "22", "25", "26")


def _other_reading_rows() -> list[Comparison]:
    """Every figure's conclusion under the readings of the weight and mass model other
    than the main one (errata E12, E13)."""
    rows = []
    for wname, (rv, mm) in _readings().items():
        if wname == "W = 6.435 N at D":
            continue
        for fig in _figs():
            rvx = _with_spring(rv, fig)
            rng = _range(rvx, fig, mm)
            paper = "can start" if fig.key in _CAN_START else "cannot start"
            fmin = _min_friction(rvx, fig, mm)
            note = _fmt_range(rng) + f"; needs f >= {_n(fmin)}"
            if fig.key == "19":
                note += f"; or M_k0 >= {_n(_min_preload_nmm(rvx, fig, mm))} N*mm"
            rows.append(
                Comparison(
                    f"Fig. {fig.key}, {wname}, f = {fig.f}",
                    paper,
                    _can(rng),
                    erratum=""
                    if _can(rng) == paper
                    else ("e12" if fig.key in ("16", "19") else "e13"),
                    note=note,
                )
            )
    return rows


def _fig_rows(ctx: Context, rover: rb.Rover, sec: Section) -> list[Table]:
    """The paper's conclusions of Figs. 13-26 against ours (the figures drawn into
    ``sec``), under the main reading and under the others."""
    m = _main_reading(ctx, sec)
    rows = _fig13_14_rows(m) + _fig15_rows(m) + _fig16_rows(m) + _fig19_rows(m)
    for key in ("21", "22"):
        rows += _can_start_rows(m, key, "B", ", Section 6")
    rows += _figs21_22_trend_rows(m) + _fig25_trend_rows(m)
    for key in ("25", "26"):
        rows += _can_start_rows(m, key, "C", "")
    rows += _fig26_spring_rows(m)
    other = _other_reading_rows()
    _write_summary_csv(ctx, m.sweeps)
    return [
        Table(
            "Figs. 13-26: the paper's conclusions against our derivation",
            rows,
            f"Ours with the stated masses, W = {m.weight:.3f} N, whole weight at D "
            "(Section 4's assumption; the printed 'W = 0.656 N' is the mass in kg, E3). "
            f"Figs. 21-26 print no friction: f = {F_DEFAULT} (Section 4) and "
            f"{F_SECTION6} (Section 6 static) are both shown.",
        ),
        Table(
            "Figs. 13-26 under other readings of the weight and mass model",
            other,
            "'W = 0.656 N at D' takes the printed number as a weight in N (g = 1 m/s^2 "
            "with the stated masses); 'wheel masses' puts 0.052 kg at each wheel centre.",
        ),
    ]


def _a_grip_start(rv, fig: _Fig, mass_model) -> float:
    """Exact F_C from which A's face friction is within its limit (Eq. 10 as equality)."""
    resp = rb.step_response(rv, "A", mass_model)
    F = list(fig.drive)
    F[2] = 0.0
    t0, tr = float(resp.pressed(F)), resp.pressed_per_drive[2]
    n0, nr = resp.normal(F)[0], resp.normal_per_drive[0][2]
    return (t0 - fig.f * n0) / (fig.f * nr - tr)


def _n(v) -> str:
    return "n/a" if v is None else f"{v:.3f}"


def _write_summary_csv(ctx: Context, sweeps: dict) -> None:
    with open(ctx.data / "step_phases_summary.csv", "w", newline="") as fh:
        wr = csv.writer(fh)
        wr.writerow(
            [
                "figure",
                "friction",
                "unloading_N",
                "unloading_wheel",
                "feasible_low_N",
                "feasible_high_N",
                "low_binding",
                "high_binding",
            ]
        )
        for key, sw in sweeps.items():
            r = sw.feasible_range
            wr.writerow(
                [
                    key,
                    sw.friction.friction,
                    _n(sw.unloading),
                    sw.unloading_wheel or "",
                    *(
                        ("", "", "", "")
                        if r is None
                        else (f"{r.low:.5f}", f"{r.high:.5f}", r.low_binding, r.high_binding)
                    ),
                ]
            )


def build(ctx: Context) -> Section:
    rover = rb.Rover.paper()
    sec = Section(
        "Sections 3-5: a wheel against a step, the torsion spring",
        intro=(
            "Each phase of the climb is the general equilibrium model with one wheel pressed "
            "against the vertical face of a step of height r (A: all wheels below; B: A on "
            "top, the Table IV pose; C: A and B on top, the Table V pose). The pressed wheel "
            "receives a horizontal push and a vertical friction force at its face contact "
            "(the centre height); the wheels on the ground drive with F_A, F_B, F_C; grip "
            "limits f N (Eq. 9 with c = 0). The forces are affine in the drives and the "
            "spring moment, so F_C* (where a wheel unloads) and the feasible drive range "
            "are solved exactly from the linear conditions, no search.\n\n"
            "The spring: M_k = M_k0 + k (psi - psi0), psi0 from the flat pose (Eq. 14)."
        ),
    )
    sec.tables += eq_tables(rover)
    sec.tables.append(tables_IV_V(rover))
    t, _data = _spring_table(rover)
    sec.tables.append(t)
    sec.tables += _fig_rows(ctx, rover, sec)
    sec.text_after = (
        "Where our model and the paper disagree, see docs/errata.md E2, E10-E14: the garbled "
        "first line of Eq. 16 (E2); Eq. 18 is the resting split, with B pressed its friction "
        "acts at the face (E10); two signs of Eq. 21 (E11); Fig. 16's C-grip remark and "
        "Fig. 19's claim are not reproduced under any reading of the weight (E12); "
        "Figs. 21-26 print no friction and need f slightly above 0.5 in our model (E13); "
        "the spring in the Table IV pose (E14)."
    )
    return sec

"""The design report's robustness parts (:mod:`rbtools.report.design_study`): what a
robust optimum guarantees and how it was checked, or the warning that a nominal one is a
knife edge; the climbable height against one length around the optimum (nominal and
guaranteed) with its figure and CSV; the gradient against one-sided differences (of the
guaranteed value for a robust optimum); the MuJoCo climb below and above the optimum.

Units: SI inside; the text prints mm where it says so.
"""

from __future__ import annotations

import math

import numpy as np

from rbtools.design.robust import climb_rows, corners, guaranteed_differences
from rbtools.design.verify import finite_differences
from rbtools.report.design_figures import robustness_figure
from rbtools.step.designs import climbable_height_designs, design_rows

#: the climbable height against one length around the optimum: its relative span and points
CURVE_SPAN, CURVE_POINTS = 0.02, 41


def _mm(v, nd: int = 3) -> str:
    return "-" if v is None or not math.isfinite(v) else f"{1000 * v:.{nd}f}"


def _tolerance_text(tol: dict) -> str:
    """The tolerance box's half-widths, mm on lengths and deg on angles."""
    return ", ".join(
        f"{v} +-{math.degrees(t):g} deg" if v in ("gamma", "beta") else f"{v} +-{1000 * t:g} mm"
        for v, t in tol.items()
        if t
    )


def robust_lines(rep, st) -> list[str]:
    """What a robust optimum guarantees and how it was checked (none for a nominal
    one)."""
    opt = rep.optimum
    ver = opt.verification
    if not st.robust:
        if not ver.get("knife_edge"):
            return []
        tight = [w for w, m in ver["phase_margins"].items() if m <= 1e-6]
        at = ", ".join(f"{w} at {_mm(ver['phase_margin_heights'][w], 3)} mm" for w in tight)
        return [
            f"**Warning: the optimum is a knife edge**: phase{'s' if len(tight) > 1 else ''} "
            f"{at} need{'' if len(tight) > 1 else 's'} the whole friction {st.friction:g}, so a "
            "lower friction or a slightly different rover can lose most of the height; a "
            "friction margin and a tolerance "
            "(`rbtools design`'s defaults) ask for a robust optimum.",
            "",
        ]
    tol = _tolerance_text(ver["tolerance"])
    f, df = ver["friction"], ver["friction_margin"]
    margins = ", ".join(
        f"{w} {ver['phase_margins'][w]:.4f} (at {_mm(ver['phase_margin_heights'][w], 3)} mm)"
        for w in ver["phase_margins"]
    )
    lines = [
        f"Robust design: the guaranteed climbable height {_mm(opt.value, 3)} mm holds with "
        f"the friction lowered by {df:g} (to {f - df:g}) for every rover within the "
        f"tolerance box ({tol or 'none'}; the envelope constraints at the nominal design). "
        f"The optimal rover itself climbs {_mm(opt.nominal_value, 3)} mm at friction "
        f"{f:g} (the nominal value). Checked on {ver['samples']} rovers of the box (its "
        f"centre, every corner and Latin-hypercube samples) at friction {f - df:g}: the "
        f"worst climbs {_mm(ver['worst'], 3)} mm ({ver['worst_limited_by']}). Each "
        f"phase's margin at friction {f:g} (the friction minus the least it needs, at its "
        f"worst corner and height up to the guaranteed one): {margins}.",
        "",
    ]
    if abs(opt.nominal_value - opt.value) > 0.1 * opt.value:
        lines += [
            f"**Warning: the nominal ({_mm(opt.nominal_value, 3)} mm) and the guaranteed "
            f"({_mm(opt.value, 3)} mm) climbable heights differ by more than 10 %.**",
            "",
        ]
    return lines


def robustness_curve(st, opt, files: dict, say) -> dict | None:
    """The climbable height against the first length variable over the optimum +-
    :data:`CURVE_SPAN` of it (:data:`CURVE_POINTS` points, the optimum among them):
    nominal and, for a robust optimum, guaranteed (one batch call each); its figure and
    CSV.  None for another objective or without a length variable."""
    lengths = [v for v in st.variables if v in ("L1", "L2", "L3", "L4", "r")]
    if st.objective != "climbable_height" or not lengths:
        return None
    say("robustness curve")
    field = lengths[0]
    x0 = getattr(opt.rover, field)
    x = x0 * (1 + np.linspace(-CURVE_SPAN, CURVE_SPAN, CURVE_POINTS))
    d, mm = st.direction, st.mass_model
    rows = design_rows(opt.rover, mm, **{field: x})
    f, ff = st.friction, st.face_friction
    nominal = climbable_height_designs(
        rows, f, face_friction=ff, direction=d, tol=1e-9, drives=st.drives
    )[0]
    curve = {"field": field, "x": x, "nominal": nominal, "guaranteed": None}
    ver = opt.verification
    if st.robust:
        df = ver["friction_margin"]
        half = np.array([ver["tolerance"][v] for v in st.variables])
        C = corners(half)
        k = st.variables.index(field)
        moved = np.repeat(np.zeros((x.size, len(st.variables))), C.shape[0], axis=0)
        moved[:, k] = np.repeat(x - x0, C.shape[0])
        h, _ = climb_rows(
            opt.rover,
            st.variables,
            moved + np.tile(C, (x.size, 1)),
            f - df,
            (f if ff is None else ff) - df,
            d,
            mm,
            st.drives,
            1e-9,
        )
        curve["guaranteed"] = h.reshape(x.size, C.shape[0]).min(axis=1)
    robustness_figure(
        out_png := st.out / "figures" / "design_robustness.png",
        field,
        curve,
        x0,
        (opt.nominal_value, opt.value if st.robust else None),
    )
    files["figures"].append(out_png.name)
    cols = {field + "_m": x, "nominal_m": nominal}
    if curve["guaranteed"] is not None:
        cols["guaranteed_m"] = curve["guaranteed"]
    import pandas as pd

    pd.DataFrame(cols).to_csv(st.out / "data" / "design_robustness.csv", index=False)
    files["data"].append("design_robustness.csv")
    return curve


def curve_lines(rep, st) -> list[str]:
    """The figure of the climbable height around the optimum (none without it)."""
    c = rep.curve
    if c is None:
        return []
    field = c["field"]
    lo, hi = np.nanmin(c["nominal"]), np.nanmax(c["nominal"])
    text = (
        f"The climbable height with {field} over the optimum +-{100 * CURVE_SPAN:g} % "
        f"({CURVE_POINTS} points, the others at the optimum): nominal from "
        f"{_mm(lo, 3)} to {_mm(hi, 3)} mm"
    )
    if c["guaranteed"] is not None:
        g = c["guaranteed"]
        text += f", guaranteed from {_mm(np.nanmin(g), 3)} to {_mm(np.nanmax(g), 3)} mm"
    return [
        text + ". The table is [data/design_robustness.csv](data/design_robustness.csv).",
        "",
        '<a id="fig-design-robustness"></a>![Climbable height around the optimum]'
        "(figures/design_robustness.png)",
        "",
        f"*Climbable step height against {field} around the optimum (dotted line): the "
        "optimal rover's own at the friction of the run"
        + (
            " and the guaranteed value (the friction lowered by the margin, the least over "
            "the corners of each point's tolerance box)."
            if c["guaranteed"] is not None
            else "; a narrow peak is a knife edge."
        )
        + "*",
        "",
    ]


def dynamics_check(st, opt, say) -> dict | None:
    """The MuJoCo climb at 0.95x and 1.05x of the optimum's climbable height (the
    guaranteed one for a robust optimum), at the friction of that value (lowered by the
    margin), with the rover's preload and joint stops
    (:func:`rbtools.dynamics.dynamic_agreement`): its ``summary()``, or ``{"skipped":
    reason}``; None where not asked for or not the climbable height."""
    if not st.verify_dynamics or st.objective != "climbable_height" or not opt.value > 0:
        return None
    say("dynamics (MuJoCo)")
    try:
        from rbtools.dynamics.climb import dynamic_agreement
    except ImportError as exc:  # MuJoCo not installed
        return {"skipped": f"MuJoCo is not available ({exc})"}
    f = opt.assumptions.friction if opt.assumptions.friction is not None else st.friction
    try:
        return dynamic_agreement(opt.rover, opt.value, f, direction=st.direction).summary()
    except (ValueError, RuntimeError) as exc:
        return {"skipped": f"the simulation did not run: {exc}"}


def dynamics_lines(rep) -> list[str]:
    """What the MuJoCo climb says about the optimum (none without it)."""
    d = rep.dynamics
    if d is None:
        return []
    if "skipped" in d:
        return [f"Dynamics (MuJoCo): not checked, {d['skipped']}.", ""]
    below, above = d["below"], d["above"]

    def said(c) -> str:
        return "climbs" if c["climbed"] else "does not climb"

    lo, hi = d["factors"]
    return [
        f"Dynamics (MuJoCo, friction {d['friction'][0]:g}, preload {d['preload_Nmm']:.4g} "
        f"N*mm): the optimal rover {said(below)} a step of {below['height_mm']:.3f} mm "
        f"({lo:g} x {d['height_mm']:.3f} mm) and {said(above)} one of "
        f"{above['height_mm']:.3f} mm ({hi:g} x): **{d['verdict']}**"
        + ("" if d["holds"] else " (the statics' promise does not hold in simulation)")
        + ".",
        "",
    ]


def gradient_checks(st, opt) -> list[dict]:
    """The gradient against one-sided differences of rbtools' numeric functions, per
    variable: where they differ the objective has a kink or a jump there and the
    gradient is one-sided (``smooth`` False)."""
    if st.robust:  # the differences of the guaranteed value
        ver = opt.verification
        df = ver["friction_margin"]
        ff = ver["friction"] if st.face_friction is None else st.face_friction
        half = np.array([ver["tolerance"][v] for v in st.variables])
        fd = guaranteed_differences(
            opt.rover,
            st.variables,
            half,
            ver["friction"] - df,
            ff - df,
            st.direction,
            st.mass_model,
            st.drives,
        )
    else:
        fd = finite_differences(
            opt.rover, st.objective, st.variables, st.friction, step_height=st.step_height, **st.kw
        )
    checks = []
    for v, g in zip(st.variables, opt.gradient):
        _, fwd, bwd = fd[v]
        smooth = bool(abs(fwd - bwd) <= 1e-2 * max(abs(fwd), abs(bwd)) + 1e-6)
        checks.append(
            {"variable": v, "gradient": g, "forward": fwd, "backward": bwd, "smooth": smooth}
        )
    return checks


def smoothness_notes(checks: list[dict]) -> list[str]:
    """A note naming the variables along which the objective is not smooth."""
    if all(c["smooth"] for c in checks):
        return []
    rough = ", ".join(c["variable"] for c in checks if not c["smooth"])
    return [
        f"the objective is not smooth at the optimum along {rough} (forward and "
        "backward differences differ): the gradient there is one-sided"
    ]

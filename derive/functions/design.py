"""The step phases, the flat ground and a uniform slope of a design:
``design_phase_<wheel>_<direction>`` (one phase) and ``design_slope`` for the design
NLP's exact derivatives, ``design_phases_<direction>`` (the three phases) and
``design_flat``, row kernels whose every input is a row input (one design per row), for
:mod:`rbtools.step.designs` and :mod:`rbtools.design.nlp`.

A design is ``theta`` (the Rover fields L1, L2, L3, L4, r, gamma, beta, e,
spring_preload, spring_k: m, rad, N*m, N*m/rad), ``wl = (W_b, W_w)`` (N) and
``one_sided`` (1.0 for a one-sided spring).  Each kernel is a composition of the other
generated functions (the hoisted row kernels ``step_phase_<wheel>_<direction>`` and
``reactions_rows_contact`` with their ``_consts``, and ``pose``), evaluated on the
design's own inputs instead of a shared rover, and expanded to one SX function.
"""

from __future__ import annotations

from collections.abc import Callable

import casadi as ca

from derive import step as ST

#: the design vector ``theta``: the Rover fields that are inputs of the generated functions
DESIGN_FIELDS = ("L1", "L2", "L3", "L4", "r", "gamma", "beta", "e", "spring_preload", "spring_k")
#: the design kernels' inputs (what each entry is), all row inputs
DESIGN_INPUTS = {
    "theta": list(DESIGN_FIELDS),
    "wl": ["W_b", "W_w"],
    "one_sided": ["one_sided"],
    "H": ["H"],
}
#: the outputs of ``design_phase_<wheel>_<direction>``: its step phase's
PHASE_OUTPUTS = ("M_eq", "b_eq", "status", "s", "edge_gap", "face_angle", "psi", "points")
#: those of them ``design_phases_<direction>`` gives per phase, with the wheel's name appended
ROW_PHASE_OUTPUTS = ("M_eq", "b_eq", "status", "psi", "points", "face_angle")


def _split(theta, wl):
    """``(geom, loads, M_k0, k)`` of a design: the geometry (7), the loads
    ``(W_b, W_w, e)`` and the spring's preload and stiffness."""
    return theta[0:7], ca.vertcat(wl[0], wl[1], theta[7]), theta[8], theta[9]


def _hoisted_call(built: Callable, name: str, shared: dict, rows: dict) -> dict:
    """Row kernel ``name`` called on ``rows`` after its ``<name>_consts`` on ``shared``."""
    c = built(f"{name}_consts").call(shared)["c"]
    return built(name).call({"c": c, **shared, **rows})


def _symbols():
    return [ca.MX.sym(n, len(k)) for n, k in DESIGN_INPUTS.items()]


def build_design_phase(wheel: str, direction: str, built: Callable):
    """Wheel ``wheel`` pressed against a step of height ``H`` (travel ``direction``): the
    generated ``step_phase_<wheel>_<direction>`` (after its ``_consts``) on the design's
    own inputs.  ``built(name)`` is the generated function ``name`` of the same export."""
    theta, wl, one_sided, H = syms = _symbols()
    geom, loads, M_k0, k = _split(theta, wl)
    name = f"step_phase_{wheel}_{direction}"
    out = _hoisted_call(
        built,
        name,
        {"geom": geom, "loads": loads, "spring": ca.vertcat(k, one_sided)},
        {"H": H, "M_k0": M_k0},
    )
    outs = [out[o] for o in PHASE_OUTPUTS]
    names_in, names_out = list(DESIGN_INPUTS), list(PHASE_OUTPUTS)
    f = ca.Function(f"design_phase_{wheel}_{direction}", syms, outs, names_in, names_out)
    f = f.expand()
    meta = {
        "doc": f"Wheel {wheel} pressed against a step of height H (m), {direction}, of a "
        "design: theta = (L1, L2, L3, L4, r m, gamma, beta rad, e m, spring_preload N*m, "
        "spring_k N*m/rad), wl = (W_b, W_w) N, one_sided 0/1; the outputs M_eq (4x6, "
        f"column-major), b_eq, status, s, edge_gap, face_angle, psi, points of `{name}`.",
        "inputs": dict(DESIGN_INPUTS),
        "outputs": {n: int(f.nnz_out(i)) for i, n in enumerate(PHASE_OUTPUTS)},
    }
    return f, meta


def build_design_phases(direction: str, built: Callable):
    """The three step phases (in the order of ``direction``, each
    ``design_phase_<wheel>_<direction>``) of one design at step height ``H``, and its
    flat pose's bogie angle ``psi0`` (``design_flat``'s ``psi``)."""
    syms = _symbols()
    ins = dict(zip(DESIGN_INPUTS, syms))
    outs, names = [], []
    for wheel in ST.ORDER[direction]:
        out = built(f"design_phase_{wheel}_{direction}").call(ins)
        outs += [out[o] for o in ROW_PHASE_OUTPUTS]
        names += [f"{o}_{wheel}" for o in ROW_PHASE_OUTPUTS]
    outs.append(built("design_flat").call({n: ins[n] for n in list(DESIGN_INPUTS)[:3]})["psi"])
    names.append("psi0")
    name = f"design_phases_{direction}"
    f = ca.Function(name, syms, outs, list(DESIGN_INPUTS), names).expand()
    order = ", ".join(ST.ORDER[direction])
    meta = {
        "doc": f"The step phases of a design ({direction}: wheels {order} pressed in turn) "
        "at step height H (m), every input a row input (theta, wl, one_sided as "
        f"`design_phase_<W>_{direction}`). Per wheel W, from `design_phase_<W>_"
        f"{direction}`: M_eq_W (4x6, column-major), b_eq_W, status_W, psi_W, points_W, "
        "face_angle_W; psi0 (rad) the flat pose's bogie angle (`design_flat`'s psi).",
        "inputs": dict(DESIGN_INPUTS),
        "outputs": {n: int(f.nnz_out(i)) for i, n in enumerate(names)},
        "row_inputs": list(DESIGN_INPUTS),
    }
    return f, meta


def build_design_flat(built: Callable):
    """One design standing on flat ground: the vertical reactions (line "contact", the
    spring moment its preload) and their status, ``reactions_rows_contact``'s, the flat
    pose's reach ratios, points and bogie angle, ``pose``'s, and Eq. 20's ``h_max``."""
    theta, wl, one_sided = syms = _symbols()[:3]
    geom, loads, M_k0, k = _split(theta, wl)
    z3 = ca.DM.zeros(3)
    out = _hoisted_call(
        built,
        "reactions_rows_contact",
        {"geom": geom, "loads": loads, "spring": ca.vertcat(M_k0, k, one_sided)},
        {"h": z3, "alpha": z3},
    )
    pose = built("pose").call({"geom": geom, "h": z3, "alpha": z3})
    h_max = built("h_max").call({"geom": geom})["h_max"]
    names_in = list(DESIGN_INPUTS)[:3]
    names_out = ["Z", "status", "s", "points", "psi", "h_max"]
    outs = [out["Z"], out["status"], pose["s"], pose["points"], pose["psi"], h_max]
    f = ca.Function("design_flat", syms, outs, names_in, names_out).expand()
    meta = {
        "doc": "A design on flat ground, every input a row input (theta, wl, one_sided as "
        "`design_phases_<direction>`): Z (N) the vertical reactions of A, B, C and status "
        "from `reactions_rows_contact` (line contact, the spring moment the preload); s "
        "= (s4, s5), points (A, B, C, D, E as (x, z), m, wheel A's centre at x = 0) and psi "
        "(psi0, rad) of the flat pose, from `pose`; h_max (m) Eq. 20's limit, `h_max`.",
        "inputs": {n: DESIGN_INPUTS[n] for n in names_in},
        "outputs": {n: int(f.nnz_out(i)) for i, n in enumerate(names_out)},
        "row_inputs": names_in,
    }
    return f, meta


def build_design_slope(built: Callable):
    """One design on a uniform slope of ``slope`` rad (positive: the ground rising toward
    the rear): its flat pose turned about wheel A's contact (the suspension does not
    articulate), the contacts at ``h_i = x_i sin(slope)`` with ``x_i`` their flat-ground
    abscissae, every tangent angle the slope; the vertical reactions (line "contact")
    and their status, ``reactions_rows_contact``'s."""
    theta, wl, one_sided = syms = _symbols()[:3]
    slope = ca.MX.sym("slope")
    geom, loads, M_k0, k = _split(theta, wl)
    z3 = ca.DM.zeros(3)
    pts = built("pose").call({"geom": geom, "h": z3, "alpha": z3})["points"]
    out = _hoisted_call(
        built,
        "reactions_rows_contact",
        {"geom": geom, "loads": loads, "spring": ca.vertcat(M_k0, k, one_sided)},
        {"h": ca.vertcat(pts[0], pts[2], pts[4]) * ca.sin(slope), "alpha": ca.repmat(slope, 3)},
    )
    names_in = [*list(DESIGN_INPUTS)[:3], "slope"]
    f = ca.Function(
        "design_slope", [*syms, slope], [out["Z"], out["status"]], names_in, ["Z", "status"]
    )
    meta = {
        "doc": "A design on a uniform slope (rad, positive rising toward the rear; theta, "
        "wl, one_sided as `design_phases_<direction>`), for the design NLP: the "
        "flat pose turned about wheel A's contact, contacts at h_i = x_i sin(slope) (x_i "
        "the flat pose's, `pose`), tangent angles the slope; Z (N) the vertical reactions "
        "of A, B, C and status from `reactions_rows_contact` (line contact).",
        "inputs": {**{n: DESIGN_INPUTS[n] for n in names_in[:3]}, "slope": ["slope"]},
        "outputs": {"Z": 3, "status": 1},
    }
    return f.expand(), meta

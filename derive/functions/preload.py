"""The minimum spring preload of the first step phase (derive/step.py):
``min_preload_<rule>_<wheel>_<direction>`` for the drive rules with a closed form, and
``min_preload_zero_<wheel>_<direction>``, the zero-preload case of the "best" rule."""

from __future__ import annotations

import functools
import itertools
import math

import casadi as ca

from derive.functions.step import build_grip, step_phase_sx

#: drive rules with a generated kernel (``"best"``, a linear programme, is numpy)
PRELOAD_RULES = ("grip_limit", "static_limit", "equal", "rear_only", "middle_only")
#: error codes of a :func:`build_min_preload` row, in the order its checks run
#: (rbtools/step/preload.py uses the same numbers); -1: the phase itself is not valid
PRELOAD_CODES = ("ok", "slope", "no_eq", "lift", "neg_drive", "unloads", "slips",
                 "not_pressed", "pulls", "no_lp")  # fmt: skip
#: the sign checks' tolerance relative to the rover: forces to ``_PRELOAD_RTOL W`` (W the
#: half-rover weight ``|W_b| + 3 |W_w|`` of the ``loads`` input), so that a rover's answer
#: does not depend on its units or size; in each kernel's manifest entry (``rtol``), where
#: rbtools/step/preload.py reads it for its numpy rows
_PRELOAD_RTOL = 1e-10
_CODE = {n: float(k) for k, n in enumerate(PRELOAD_CODES)}


def _affine(e, x) -> ca.SX:
    """``e``, affine in the SX vector ``x``, as the row ``(constant, coefficients)``."""
    zero = ca.DM.zeros(x.numel())
    return ca.horzcat(ca.substitute(e, x, zero), ca.substitute(ca.jacobian(e, x), x, zero))


@functools.cache
def _preload_rows(wheel: str, direction: str) -> dict:
    """The first phase of :func:`build_min_preload` as affine forms in ``x = (M_k0, F_1,
    F_2)`` (the two drivers in wheel order; ``M_k = M_k0``: every wheel on the lower
    level): the step phase's ``q = q0 + J z`` at ``z = (M_k0, drives)``, and the grip
    rows of ``grip_<wheel>`` (derive/step.py) in the pressed pose and with the
    flat-ground loads ``fc + fs M_k0`` (``flat = (fc, fs)``), each a row ``(r0, r_M,
    r_F1, r_F2)`` of ``r0 + r . x >= 0``."""
    j = "ABC".index(wheel)
    i1, i2 = (i for i in range(3) if i != j)
    (geom, loads, spring, H, _M_k0), ph, _parts = step_phase_sx(wheel, direction)
    grip, _ = build_grip(wheel)
    cA, flat = ca.SX.sym("cohesion"), ca.SX.sym("flat", 6)
    fg, ff = ca.SX.sym("friction"), ca.SX.sym("face_friction")
    fc, fs = flat[:3], flat[3:]
    x = ca.SX.sym("x", 3)
    G = ca.reshape(ph["J"], 4, 4)
    q = ph["q0"] + ca.mtimes(ca.horzcat(G[:, 0], G[:, 1 + i1], G[:, 1 + i2]), x)
    drives = {i1: x[1], i2: x[2]}
    T = ca.vertcat(*(q[3] if i == j else drives[i] for i in range(3)))
    args = {"friction": fg, "face_friction": ff, "cohesion": cA}
    pressed = grip(N=q[:3], T=T, **args)["rows"]
    flat_rows = grip(N=fc + fs * x[0], T=T, **args)["rows"]
    return {
        "j": j, "drivers": (i1, i2), "x": x, "q": q, "status": ph["status"],
        "inputs": {"geom": geom, "loads": loads, "spring": spring, "cohesion": cA,
                   "flat": flat, "H": H, "friction": fg, "face_friction": ff},
        "face": _affine(pressed[3 * j], x),
        "limit": {i: _affine(pressed[3 * i], x) for i in (i1, i2)},
        "static_limit": {i: _affine(flat_rows[3 * i], x) for i in (i1, i2)},
        "loaded": {i: _affine(pressed[3 * i + 2], x) for i in range(3)},
        "lifted": _affine(q[3], x),
        "drive": [_affine(x[1], x), _affine(x[2], x)],
    }  # fmt: skip


def _tol(P: dict) -> ca.SX:
    """The force tolerance of the checks (N): :data:`_PRELOAD_RTOL` times the weight."""
    wl = P["inputs"]["loads"]
    return _PRELOAD_RTOL * (ca.fabs(wl[0]) + 3 * ca.fabs(wl[1]))


def _preload_checks(P: dict, xs, code) -> tuple[ca.SX, ca.SX, ca.SX]:
    """``(q, flat loads, code)`` at the solution ``xs`` with ``code`` 0 (ok): the checks
    of :func:`rbtools.step.preload._validate` in its order, the first failure's code
    (each to :func:`_tol`: a flat load, a drive, a load and the face's friction; the
    push must exceed it: a wheel that carries nothing is not pressed, e.g. with f = 0)."""
    tol = _tol(P)
    (i1, i2), j = P["drivers"], P["j"]
    fc, fs = P["inputs"]["flat"][:3], P["inputs"]["flat"][3:]
    cA, fg = P["inputs"]["cohesion"], P["inputs"]["friction"]
    qs = ca.substitute(P["q"], P["x"], xs)
    fl = fc + fs * xs[0]
    F1, F2, q1, q2 = xs[1], xs[2], qs[i1], qs[i2]
    checks = [  # (holds, error code), in order
        (ca.logic_and(ca.logic_and(fl[0] >= -tol, fl[1] >= -tol), fl[2] >= -tol), "lift"),
        (F1 >= -tol, "neg_drive"), (q1 >= -tol, "unloads"), (F1 <= cA + fg * q1 + tol, "slips"),
        (F2 >= -tol, "neg_drive"), (q2 >= -tol, "unloads"), (F2 <= cA + fg * q2 + tol, "slips"),
        (qs[j] > tol, "not_pressed"), (qs[3] >= -tol, "pulls"),
    ]  # fmt: skip
    first = ca.SX(0.0)
    for holds, name in reversed(checks):
        first = ca.if_else(holds, first, _CODE[name])
    return qs, fl, ca.if_else(code == 0, first, code)


def _preload_function(name: str, P: dict, extra: dict, outs: dict, doc: str):
    """The :func:`build_min_preload` kernels' function and manifest entry: the shared
    inputs (geometry, loads, spring, cohesion, flat, then ``extra``) and the row inputs
    H, friction, face_friction."""
    ins = dict(P["inputs"])
    rows = {k: ins.pop(k) for k in ("H", "friction", "face_friction")}
    ins = {**ins, **extra, **rows}
    outs = {k: ca.densify(v) for k, v in outs.items()}
    fn = ca.Function(name, list(ins.values()), list(outs.values()), list(ins), list(outs))
    meta = {
        "doc": doc,
        "inputs": {n: int(fn.nnz_in(i)) for i, n in enumerate(ins)},
        "outputs": {n: int(fn.nnz_out(i)) for i, n in enumerate(outs)},
        "row_inputs": list(rows),
        "codes": list(PRELOAD_CODES),
        "rtol": _PRELOAD_RTOL,
    }
    return fn, meta


def build_min_preload(wheel: str, direction: str, rule: str):
    """One row of :func:`rbtools.step.preload.min_preload_batch` for a drive rule other than
    "best" (:func:`_preload_rows`: the step phase and the grip rows as affine forms in
    ``x = (M_k0, F_1, F_2)``): the rule's two drive equations solved by Cramer's rule as
    ``F(M) = F0 + dF M`` (each candidate in turn: "equal" has two), Eq. 10's margin
    ``m0 + slope M`` and its root ``M* = -m0 / slope`` (``slope > 0`` needed), the
    zero-preload case (the rule's drives at ``M = 0`` suffice; the least signed preload
    of such rows is rbtools/step/preload.py ``_signed_rule``'s, numpy), and
    the checks of the solution (:func:`_preload_checks`), as an error code
    (:data:`PRELOAD_CODES`), the same as ``rbtools.step.preload._solve_rule``."""
    P = _preload_rows(wheel, direction)
    i1, i2 = P["drivers"]
    face, limit, drive = P["face"], P["limit"], P["drive"]
    if rule == "grip_limit":
        cands = [(limit[i1], limit[i2], None)]
    elif rule == "static_limit":
        cands = [(P["static_limit"][i1], P["static_limit"][i2], None)]
    elif rule == "equal":
        eq = drive[0] - drive[1]
        cands = [(eq, limit[i1], limit[i2]), (eq, limit[i2], limit[i1])]
    else:
        rear, middle = (i1, i2) if direction == "rocker_forward" else (i2, i1)
        drv = rear if rule == "rear_only" else middle
        cands = [(limit[drv], drive[1 if drv == i1 else 0], None)]
    tol = _tol(P)
    xs = ca.vertcat(0.0, 0.0, 0.0)  # kept where no candidate answers (codes 1, 2)
    code, slope_out, open_ = ca.SX(_CODE["no_eq"]), ca.SX(0.0), ca.SX(1.0)
    for r1, r2, within in cands:
        b00, b01, b10, b11 = r1[2], r1[3], r2[2], r2[3]
        det = b00 * b11 - b01 * b10
        okB = ca.fabs(det) > 1e-14
        inv = ca.if_else(okB, 1.0 / det, 0.0)
        sol = []
        for k in (0, 1):  # F0 (at M = 0), dF (per unit M)
            s0, s1 = -r1[k], -r2[k]
            sol.append(((s0 * b11 - b01 * s1) * inv, (b00 * s1 - s0 * b10) * inv))
        (F0a, F0b), (dFa, dFb) = sol
        m0 = face[0] + (face[2] * F0a + face[3] * F0b)
        slope = face[1] + (face[2] * dFa + face[3] * dFb)

        def okw(xc, w=within):  # equal drives: the other wheel within its limit
            if w is None:
                return ca.SX(1.0)
            return w[0] + (w[1] * xc[0] + w[2] * xc[1] + w[3] * xc[2]) >= -tol

        x0 = ca.vertcat(0.0, F0a, F0b)
        zero = ca.logic_and(ca.logic_and(open_, okB), ca.logic_and(m0 >= 0, okw(x0)))
        xs = ca.if_else(zero, x0, xs)
        code = ca.if_else(zero, 0.0, code)
        open_ = ca.logic_and(open_, ca.logic_not(zero))
        # the slope against its own terms (N per N*m each): no unit or size enters
        scale = ca.fabs(face[1]) + ca.fabs(face[2] * dFa) + ca.fabs(face[3] * dFb)
        solvable = ca.logic_and(okB, ca.fabs(slope) > 1e-12 * scale)
        M = ca.if_else(solvable, -m0 / slope, 0.0)
        xc = ca.vertcat(M, F0a + dFa * M, F0b + dFb * M)
        cand = ca.logic_and(ca.logic_and(open_, solvable), okw(xc))
        bad = ca.logic_and(cand, ca.logic_not(slope > 0))
        good = ca.logic_and(cand, ca.logic_not(bad))
        code = ca.if_else(bad, _CODE["slope"], ca.if_else(good, 0.0, code))
        slope_out = ca.if_else(bad, slope, slope_out)
        xs = ca.if_else(good, xc, xs)
        open_ = ca.logic_and(open_, ca.logic_not(cand))
    # round-off of a vertex at the bound M_k0 >= 0
    xs = ca.vertcat(ca.if_else(xs[0] < 0, 0.0, xs[0]), xs[1:])
    qs, fl, code = _preload_checks(P, xs, code)
    status = P["status"]
    none = ca.if_else(status == 0, 0.0, math.nan)  # NaN where there is no phase
    outs = {
        "x": xs + none, "q": qs + none, "flat_loads": fl + none, "slope": slope_out,
        "code": ca.if_else(status == 0, code, -1.0), "status": status,
    }  # fmt: skip
    doc = (
        f"One row of min_preload_batch with drive_rule={rule!r}, wheel {wheel} the first "
        f"against a step of height H (m), {direction} (`step_phase_{wheel}_{direction}` at "
        f"M_k = M_k0, the grip rows of `grip_{wheel}`): x = (M_k0 N*m, F_1, F_2 N, the two "
        "drivers in wheel order), q = (N_A, N_B, N_C, t) N at x, flat_loads = fc + fs M_k0 "
        "N (flat = (fc, fs), N and N per N*m), slope (N per N*m, Eq. 10's margin per unit "
        "preload where code is 1, else 0), code (PRELOAD_CODES: 0 ok, 1 slope, 2 no_eq, 3 lift, "
        "4 neg_drive, 5 unloads, 6 slips, 7 not_pressed, 8 pulls; -1 where status, the "
        "phase's, is not 0: then x, q, flat_loads NaN; with codes 1 and 2 no candidate "
        "answers and x = 0, q and flat_loads at it); cohesion = c A (N)."
    )
    return _preload_function(f"min_preload_{rule}_{wheel}_{direction}", P,
                             {}, outs, doc)  # fmt: skip


def build_min_preload_zero(wheel: str, direction: str):
    """The zero-preload case of the "best" rule on the rows of
    :func:`build_min_preload` (``rbtools.step.preload._solve_best`` with ``zero_only``, at
    ``M_k0 = 0``, where the flat-ground loads bound the preload from below at 0): the
    general rows (Eq. 10's, each driver's grip limit, ``F_i >= 0``, every wheel loaded,
    the pressed one by at least twice :func:`_tol` (the checks want its push above it),
    the face's friction lifting the pressed wheel, ``t >= 0``) at ``M_k0 = 0`` are lines
    in the drives' plane; their intersections in pair order, the first that satisfies
    every row (to :func:`_tol`), are the drives; then the checks
    (:func:`_preload_checks`)."""
    P = _preload_rows(wheel, direction)
    i1, i2 = P["drivers"]
    rows = [P["face"]]
    for k, i in enumerate((i1, i2)):
        rows += [P["limit"][i], P["drive"][k], P["loaded"][i]]
    tol = _tol(P)
    pushed = P["loaded"][P["j"]] - ca.horzcat(2 * tol, ca.DM.zeros(1, 3))  # push >= 2 tol
    rows += [pushed, P["lifted"]]
    g = [(r[0], r[2], r[3]) for r in rows]  # at M = 0
    amax = ca.SX(0.0)
    for r in g:
        amax = ca.fmax(amax, ca.fmax(ca.fabs(r[1]), ca.fabs(r[2])))
    floor = 1e-14 * ca.fmax(1.0, amax) ** 2
    y, found = ca.vertcat(0.0, 0.0), ca.SX(0.0)  # y kept where no vertex is feasible
    for a, b in reversed(list(itertools.combinations(range(len(g)), 2))):
        (a0, a1, a2), (b0, b1, b2) = g[a], g[b]
        det = a1 * b2 - a2 * b1
        ok = ca.logic_and(ca.fabs(det) < math.inf, ca.fabs(det) > floor)
        inv = 1.0 / ca.if_else(ok, det, 1.0)
        yv = ((a2 * b0 - a0 * b2) * inv, (a0 * b1 - a1 * b0) * inv)
        feas = ok
        for r in g:
            feas = ca.logic_and(feas, (r[0] + yv[0] * r[1]) + yv[1] * r[2] >= -tol)
        y = ca.if_else(feas, ca.vertcat(*yv), y)  # the first feasible pair wins
        found = ca.if_else(feas, 1.0, found)
    xs = ca.vertcat(0.0, y)
    qs, fl, code = _preload_checks(P, xs, ca.if_else(found == 1, 0.0, _CODE["no_lp"]))
    ok = ca.logic_and(P["status"] == 0, code == 0)
    outs = {"x": xs, "q": qs, "flat_loads": fl, "ok": ok}
    doc = (
        f"The zero-preload case of drive_rule='best' for `min_preload_<rule>_{wheel}_"
        f"{direction}`'s rows (inputs as there), valid where the flat-ground loads bound "
        "M_k0 from below at 0: x = (0, F_1, F_2) the drives (N; the first feasible "
        "vertex of the plane problem, 0 where none is feasible), q and flat_loads at x, "
        "ok = 1 where such drives exist and pass the checks."
    )
    return _preload_function(f"min_preload_zero_{wheel}_{direction}", P, {}, outs, doc)

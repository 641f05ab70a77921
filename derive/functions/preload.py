"""The minimum spring preload of the first step phase (Eq. 10 as an equality, the drive
rules): written once, over a given affine map of the phase, ``q = q0 + J z``.

* ``min_preload_map_<rule>_<wheel>_<direction>`` for every drive rule (``"best"`` the
  linear programme by vertex enumeration, signed or not) and
  ``min_preload_map_zero_<wheel>_<direction>`` (the "best" rule at ``M_k0 = 0``): over
  the map as inputs, which the whole rover (rbtools/full/step.py) feeds its own;
* ``min_preload_<rule>_<wheel>_<direction>`` (the rules with a closed form) and
  ``min_preload_zero_<wheel>_<direction>``: the same over the half rover's step phase
  (``step_phase_sx``), a row per step height."""

from __future__ import annotations

import functools
import itertools
import math

import casadi as ca

from derive.functions.step import build_grip, step_phase_sx

#: drive rules with a closed form (a half-rover kernel each)
PRELOAD_RULES = ("grip_limit", "static_limit", "equal", "rear_only", "middle_only")
#: drive rules with a map kernel: those and ``"best"`` (a linear programme)
MAP_RULES = (*PRELOAD_RULES, "best")
#: error codes of a row, in the order its checks run (rbtools/step/preload.py reads them
#: from the manifest's ``codes``); -1: the phase itself is not valid
PRELOAD_CODES = ("ok", "slope", "no_eq", "lift", "neg_drive", "unloads", "slips",
                 "not_pressed", "pulls", "no_lp")  # fmt: skip
#: the sign checks' tolerance relative to the rover: forces to ``_PRELOAD_RTOL W`` (W the
#: half-rover weight ``|W_b| + 3 |W_w|`` of the ``loads`` input), so that a rover's answer
#: does not depend on its units or size; in each kernel's manifest entry (``rtol``)
_PRELOAD_RTOL = 1e-10
_CODE = {n: float(k) for k, n in enumerate(PRELOAD_CODES)}


def _affine(e, x) -> ca.SX:
    """``e``, affine in the SX vector ``x``, as the row ``(constant, coefficients)``."""
    zero = ca.DM.zeros(x.numel())
    return ca.horzcat(ca.substitute(e, x, zero), ca.substitute(ca.jacobian(e, x), x, zero))


#: the map kernels' row inputs: the phase's affine map ``q = q0 + J z`` and the frictions
#: (shared: the loads, the tolerance's weight; the wheel radius r, the scale of a moment;
#: the cohesion force; the flat-ground loads)
MAP_ROWS = ("q0", "J", "friction", "face_friction")


@functools.cache
def _map_rows(wheel: str) -> dict:
    """The first phase as affine forms in ``x = (M_k0, F_1, F_2)`` (the two drivers in
    wheel order; ``M_k = M_k0``: every wheel on the lower level) over a given affine map
    ``q = q0 + J z`` (the inputs ``q0`` (4) and ``J`` (16, column-major), z = (M_k, F_A,
    F_B, F_C)): ``q`` at ``z = (M_k0, drives)``, and the grip rows of ``grip_<wheel>``
    (derive/step.py) in the pressed pose and with the flat-ground loads ``fc + fs M_k0``
    (``flat = (fc, fs)``), each a row ``(r0, r_M, r_F1, r_F2)`` of ``r0 + r . x >= 0``."""
    j = "ABC".index(wheel)
    i1, i2 = (i for i in range(3) if i != j)
    grip, _ = build_grip(wheel)
    q0, Jv = ca.SX.sym("q0", 4), ca.SX.sym("J", 16)
    loads, ell = ca.SX.sym("loads", 3), ca.SX.sym("r")
    cA, flat = ca.SX.sym("cohesion"), ca.SX.sym("flat", 6)
    fg, ff = ca.SX.sym("friction"), ca.SX.sym("face_friction")
    fc, fs = flat[:3], flat[3:]
    x = ca.SX.sym("x", 3)
    G = ca.reshape(Jv, 4, 4)
    q = q0 + ca.mtimes(ca.horzcat(G[:, 0], G[:, 1 + i1], G[:, 1 + i2]), x)
    drives = {i1: x[1], i2: x[2]}
    T = ca.vertcat(*(q[3] if i == j else drives[i] for i in range(3)))
    args = {"friction": fg, "face_friction": ff, "cohesion": cA}
    pressed = grip(N=q[:3], T=T, **args)["rows"]
    flat_rows = grip(N=fc + fs * x[0], T=T, **args)["rows"]
    P = {
        "j": j,
        "drivers": (i1, i2),
        "x": x,
        "q": q,
        "inputs": {
            "loads": loads,
            "r": ell,
            "cohesion": cA,
            "flat": flat,
            "q0": q0,
            "J": Jv,
            "friction": fg,
            "face_friction": ff,
        },
        "face": _affine(pressed[3 * j], x),
        "limit": {i: _affine(pressed[3 * i], x) for i in (i1, i2)},
        "static_limit": {i: _affine(flat_rows[3 * i], x) for i in (i1, i2)},
        "loaded": {i: _affine(pressed[3 * i + 2], x) for i in range(3)},
        "lifted": _affine(q[3], x),
        "drive": [_affine(x[1], x), _affine(x[2], x)],
        "flat_rows": [ca.horzcat(fc[i], fs[i], 0.0, 0.0) for i in range(3)],
    }
    # the pressed wheel's push at least twice the tolerance (the checks want it above it)
    P["pushed"] = P["loaded"][j] - ca.horzcat(2 * _tol(P), ca.DM.zeros(1, 3))
    return P


def _tol(P: dict) -> ca.SX:
    """The force tolerance of the checks (N): :data:`_PRELOAD_RTOL` times the weight."""
    wl = P["inputs"]["loads"]
    return _PRELOAD_RTOL * (ca.fabs(wl[0]) + 3 * ca.fabs(wl[1]))


def _preload_checks(P: dict, xs, code) -> tuple[ca.SX, ca.SX, ca.SX]:
    """``(q, flat loads, code)`` at the solution ``xs`` with ``code`` 0 (ok): the checks
    in order, the first failure's code (each to :func:`_tol`: a flat load, a drive, a
    load and the face's friction; the push must exceed it: a wheel that carries nothing
    is not pressed, e.g. with f = 0)."""
    tol = _tol(P)
    (i1, i2), j = P["drivers"], P["j"]
    fc, fs = P["inputs"]["flat"][:3], P["inputs"]["flat"][3:]
    cA, fg = P["inputs"]["cohesion"], P["inputs"]["friction"]
    qs = ca.substitute(P["q"], P["x"], xs)
    fl = fc + fs * xs[0]
    F1, F2, q1, q2 = xs[1], xs[2], qs[i1], qs[i2]
    checks = [  # (holds, error code), in order
        (ca.logic_and(ca.logic_and(fl[0] >= -tol, fl[1] >= -tol), fl[2] >= -tol), "lift"),
        (F1 >= -tol, "neg_drive"),
        (q1 >= -tol, "unloads"),
        (F1 <= cA + fg * q1 + tol, "slips"),
        (F2 >= -tol, "neg_drive"),
        (q2 >= -tol, "unloads"),
        (F2 <= cA + fg * q2 + tol, "slips"),
        (qs[j] > tol, "not_pressed"),
        (qs[3] >= -tol, "pulls"),
    ]
    first = ca.SX(0.0)
    for holds, name in reversed(checks):
        first = ca.if_else(holds, first, _CODE[name])
    return qs, fl, ca.if_else(code == 0, first, code)


def _candidates(P: dict, rule: str, direction: str) -> list:
    """The rule's drive equations: ``(row1, row2, within)`` (rows = 0; ``within`` a row
    that must stay >= 0, or None), tried in order."""
    i1, i2 = P["drivers"]
    limit, drive = P["limit"], P["drive"]
    if rule == "grip_limit":
        return [(limit[i1], limit[i2], None)]
    if rule == "static_limit":
        return [(P["static_limit"][i1], P["static_limit"][i2], None)]
    if rule == "equal":
        eq = drive[0] - drive[1]
        return [(eq, limit[i1], limit[i2]), (eq, limit[i2], limit[i1])]
    rear, middle = (i1, i2) if direction == "rocker_forward" else (i2, i1)
    drv = rear if rule == "rear_only" else middle
    return [(limit[drv], drive[1 if drv == i1 else 0], None)]


def _within(w, xc, tol) -> ca.SX:
    """Equal drives: the other wheel within its limit (``w`` its row, None: no such row)."""
    if w is None:
        return ca.SX(1.0)
    return w[0] + (w[1] * xc[0] + w[2] * xc[1] + w[3] * xc[2]) >= -tol


def _solve_rule(P: dict, rule: str, direction: str) -> dict:
    """The rule's answer before the checks: its two drive equations solved by Cramer's
    rule as ``F(M) = F0 + dF M`` (each candidate in turn: "equal" has two), Eq. 10's
    margin ``m0 + slope M`` and its root ``M* = -m0 / slope`` (``slope > 0`` needed), or
    0 where the rule's drives at ``M = 0`` suffice.  Returns ``x`` (0 where no candidate
    answers), ``code`` (0, 1 slope or 2 no_eq), ``slope`` (where code is 1, else 0),
    ``which`` (the candidate that answered, -1: none) and ``lines`` (each candidate's
    ``(F0, dF, within)``)."""
    face, tol = P["face"], _tol(P)
    xs = ca.vertcat(0.0, 0.0, 0.0)  # kept where no candidate answers (codes 1, 2)
    code, slope_out, open_ = ca.SX(_CODE["no_eq"]), ca.SX(0.0), ca.SX(1.0)
    which, lines = ca.SX(-1.0), []
    for c, (r1, r2, within) in enumerate(_candidates(P, rule, direction)):
        b00, b01, b10, b11 = r1[2], r1[3], r2[2], r2[3]
        det = b00 * b11 - b01 * b10
        okB = ca.fabs(det) > 1e-14
        inv = ca.if_else(okB, 1.0 / det, 0.0)
        sol = []
        for k in (0, 1):  # F0 (at M = 0), dF (per unit M)
            s0, s1 = -r1[k], -r2[k]
            sol.append(((s0 * b11 - b01 * s1) * inv, (b00 * s1 - s0 * b10) * inv))
        (F0a, F0b), (dFa, dFb) = sol
        lines.append(((F0a, F0b), (dFa, dFb), within))
        m0 = face[0] + (face[2] * F0a + face[3] * F0b)
        slope = face[1] + (face[2] * dFa + face[3] * dFb)
        x0 = ca.vertcat(0.0, F0a, F0b)
        zero = ca.logic_and(open_, okB)
        zero = ca.logic_and(zero, ca.logic_and(m0 >= 0, _within(within, x0, tol)))
        xs = ca.if_else(zero, x0, xs)
        code = ca.if_else(zero, 0.0, code)
        which = ca.if_else(zero, float(c), which)
        open_ = ca.logic_and(open_, ca.logic_not(zero))
        # the slope against its own terms (N per N*m each): no unit or size enters
        scale = ca.fabs(face[1]) + ca.fabs(face[2] * dFa) + ca.fabs(face[3] * dFb)
        solvable = ca.logic_and(okB, ca.fabs(slope) > 1e-12 * scale)
        M = ca.if_else(solvable, -m0 / slope, 0.0)
        xc = ca.vertcat(M, F0a + dFa * M, F0b + dFb * M)
        cand = ca.logic_and(ca.logic_and(open_, solvable), _within(within, xc, tol))
        bad = ca.logic_and(cand, ca.logic_not(slope > 0))
        good = ca.logic_and(cand, ca.logic_not(bad))
        code = ca.if_else(bad, _CODE["slope"], ca.if_else(good, 0.0, code))
        slope_out = ca.if_else(bad, slope, slope_out)
        xs = ca.if_else(good, xc, xs)
        which = ca.if_else(good, float(c), which)
        open_ = ca.logic_and(open_, ca.logic_not(cand))
    return {"x": xs, "code": code, "slope": slope_out, "which": which, "lines": lines}


def _signed_rule(P: dict, sol: dict) -> ca.SX:
    """The rule's least signed preload (and its drives) on a row that needs none under
    the rule (``sol`` of :func:`_solve_rule` with code 0 and ``M_k0 = 0``), NaN elsewhere.

    Along the answering candidate's line every check is ``a + b M >= 0`` and holds at
    M = 0, so the checks hold down to the largest root ``-a / b`` of those with ``b > 0``
    (Eq. 10's own is its signed root), clamped to <= 0.  Where the other wheel's limit of
    "equal" (its ``within`` row) binds there, the other candidate (that wheel at its
    limit) carries on from that preload."""
    i1, i2 = P["drivers"]
    rows = [
        P["face"],
        *P["drive"],
        P["loaded"][i1],
        P["loaded"][i2],
        P["limit"][i1],
        P["limit"][i2],
        P["pushed"],
        P["lifted"],
        *P["flat_rows"],
    ]
    lines = sol["lines"]

    def lower(c: int, M_from):
        """From ``M_from`` down along candidate ``c``: (least M, its within row binds)."""
        (F0a, F0b), (dFa, dFb), within = lines[c]
        best, binds = None, ca.SX(0.0)
        for k, r in enumerate(rows + ([] if within is None else [within])):
            a = r[0] + (r[2] * F0a + r[3] * F0b)
            b = r[1] + (r[2] * dFa + r[3] * dFb)
            size = ca.fabs(r[1]) + (ca.fabs(r[2]) * ca.fabs(dFa) + ca.fabs(r[3]) * ca.fabs(dFb))
            falls = b > 1e-12 * size  # the row falls with M (constant rows do not bind)
            root = ca.if_else(falls, -a / ca.if_else(falls, b, 1.0), -math.inf)
            root = ca.fmin(root, M_from)
            if best is None:  # the first largest root names the binding row
                best = root
                continue
            up = root > best
            best = ca.if_else(up, root, best)
            binds = ca.if_else(up, 1.0 if k == len(rows) else 0.0, binds)
        return best, ca.logic_and(binds, best > -math.inf)

    def point(c: int, M):
        (F0a, F0b), (dFa, dFb), _ = lines[c]
        return ca.vertcat(M, F0a + dFa * M, F0b + dFb * M)

    x = ca.vertcat(math.nan, math.nan, math.nan)
    for c in range(len(lines)):
        M, switch = lower(c, ca.SX(0.0))
        xc = point(c, M)
        if len(lines) == 2:  # "equal": on with the other wheel at its limit
            M2, _ = lower(1 - c, M)
            xc = ca.if_else(switch, point(1 - c, M2), xc)
        x = ca.if_else(sol["which"] == c, xc, x)
    ok = ca.logic_and(ca.logic_and(sol["code"] == 0, sol["which"] >= 0), ca.fabs(x[0]) < math.inf)
    return ca.if_else(ok, x, ca.vertcat(math.nan, math.nan, math.nan))


def _bounds(P: dict, signed) -> tuple[ca.SX, ca.SX, ca.SX]:
    """``(ok, M_lo, M_hi)``: the bounds on the preload from the rows in it alone, the flat
    loads ``fc + fs M >= 0`` and, unless ``signed`` (0/1), ``M >= 0``; ok 0 when they
    contradict each other (a constant flat load below ``-tol``, N)."""
    flat, tol = P["inputs"]["flat"], _tol(P)
    rows = [(flat[i], flat[3 + i], ca.SX(1.0)) for i in range(3)]
    rows.append((ca.SX(0.0), ca.SX(1.0), ca.logic_not(signed)))
    lo, hi, bad = ca.SX(-math.inf), ca.SX(math.inf), ca.SX(0.0)
    for c0, c1, on in rows:
        bnd = -c0 / ca.if_else(c1 == 0, 1.0, c1)
        lo = ca.if_else(ca.logic_and(on, c1 > 0), ca.fmax(lo, bnd), lo)
        hi = ca.if_else(ca.logic_and(on, c1 < 0), ca.fmin(hi, bnd), hi)
        bad = ca.logic_or(bad, ca.logic_and(on, ca.logic_and(c1 == 0, c0 < -tol)))
    return ca.logic_not(ca.logic_or(bad, lo > hi)), lo, hi


def _lp_rows(P: dict) -> list:
    """The general rows of the "best" rule: Eq. 10's, each driver's grip limit, ``F_i >=
    0``, its load, the pressed wheel's push (at least twice :func:`_tol`) and ``t >= 0``."""
    rows = [P["face"]]
    for k, i in enumerate(P["drivers"]):
        rows += [P["limit"][i], P["drive"][k], P["loaded"][i]]
    return rows + [P["pushed"], P["lifted"]]


def _feasible(rows, y, tol) -> ca.SX:
    """Every row ``r0 + r . y >= -tol`` at the point ``y`` (its terms in order)."""
    ok = ca.SX(1.0)
    for r in rows:
        s = r[0]
        for k, v in enumerate(y):
            s = s + v * r[1 + k]
        ok = ca.logic_and(ok, s >= -tol)
    return ok


def _plane_vertex(g, tol) -> tuple[ca.SX, ca.SX]:
    """``(found, y)``: the first feasible intersection of two lines ``g_0 + g_1 y_1 + g_2
    y_2 = 0`` (pairs in order) in the drives' plane, ``y`` 0 where none is."""
    amax = ca.SX(0.0)
    for r in g:
        amax = ca.fmax(amax, ca.fmax(ca.fabs(r[1]), ca.fabs(r[2])))
    floor = 1e-14 * ca.fmax(1.0, amax) ** 2
    y, found = ca.vertcat(0.0, 0.0), ca.SX(0.0)
    for a, b in reversed(list(itertools.combinations(range(len(g)), 2))):
        (a0, a1, a2), (b0, b1, b2) = g[a], g[b]
        det = a1 * b2 - a2 * b1
        ok = ca.logic_and(ca.fabs(det) < math.inf, ca.fabs(det) > floor)
        inv = 1.0 / ca.if_else(ok, det, 1.0)
        yv = ((a2 * b0 - a0 * b2) * inv, (a0 * b1 - a1 * b0) * inv)
        feas = ca.logic_and(ok, _feasible(g, yv, tol))
        y = ca.if_else(feas, ca.vertcat(*yv), y)  # the first feasible pair wins
        found = ca.if_else(feas, 1.0, found)
    return found, y


def _space_vertex(g, lo, hi, slack, tol) -> tuple[ca.SX, ca.SX]:
    """``(found, y)``: among the intersections of three planes ``g_0 + g_1 y_1 + g_2 y_2 +
    g_3 y_3 = 0`` (triples in order, by Cramer's rule) with ``y_1`` in ``[lo, hi]`` (to
    ``slack``) and every row feasible, the first whose ``y_1`` is the least to ``slack``
    (the optimal drives need not be unique: round-off does not choose among them)."""
    amax = ca.SX(0.0)
    for r in g:
        amax = ca.fmax(amax, ca.fmax(ca.fmax(ca.fabs(r[1]), ca.fabs(r[2])), ca.fabs(r[3])))
    floor = 1e-12 * ca.fmax(1.0, amax**3)
    best, cands = ca.SX(math.inf), []
    for tri in itertools.combinations(range(len(g)), 3):
        A = [[g[t][1 + k] for k in range(3)] for t in tri]
        b = [-g[t][0] for t in tri]

        def cross(u, v):
            return (u[1] * v[2] - u[2] * v[1], u[2] * v[0] - u[0] * v[2], u[0] * v[1] - u[1] * v[0])

        c12, c20, c01 = cross(A[1], A[2]), cross(A[2], A[0]), cross(A[0], A[1])
        det = A[0][0] * c12[0] + A[0][1] * c12[1] + A[0][2] * c12[2]
        ok = ca.logic_and(ca.fabs(det) < math.inf, ca.fabs(det) >= floor)
        inv = 1.0 / ca.if_else(ok, det, 1.0)
        yv = [(b[0] * c12[k] + b[1] * c20[k] + b[2] * c01[k]) * inv for k in range(3)]
        ok = ca.logic_and(ok, ca.logic_and(yv[0] >= lo - slack, yv[0] <= hi + slack))
        feas = ca.logic_and(ok, _feasible(g, yv, tol))
        best = ca.fmin(best, ca.if_else(feas, yv[0], math.inf))
        cands.append((feas, yv))
    y = ca.vertcat(math.nan, math.nan, math.nan)
    for feas, yv in reversed(cands):  # the first of the least wins
        y = ca.if_else(ca.logic_and(feas, yv[0] <= best + slack), ca.vertcat(*yv), y)
    return best < math.inf, y


def _best(P: dict, signed, zero_only: bool = False) -> tuple[ca.SX, ca.SX]:
    """``(x, code)`` of the "best" rule: min M s.t. Eq. 10's margin >= 0, 0 <= F_i <= cA +
    f N_i, N >= 0, t >= 0, flat loads >= 0 (and M >= 0 unless ``signed``): a 3-variable
    linear programme, solved exactly (x NaN and code no_lp where it has no solution).

    The rows in M alone bound M to ``[M_lo, M_hi]`` (:func:`_bounds`).  If the other rows
    (:func:`_lp_rows`) admit drives at ``M = M_lo``, that is the minimum (drives: the first
    feasible vertex of the plane problem); otherwise it is the least M among the feasible
    vertices of three of the other rows (the first of those whose M is the least to
    round-off).  ``zero_only`` stops after the first step.  The
    rows are solved in ``(M / r, F_1, F_2)`` (each a force) and checked to :func:`_tol`,
    so no threshold depends on the rover's units or size."""
    tol, ell = _tol(P), P["inputs"]["r"]
    wl = P["inputs"]["loads"]
    W = ca.fabs(wl[0]) + 3 * ca.fabs(wl[1])
    G = [(r[0], r[1] * ell, r[2], r[3]) for r in _lp_rows(P)]
    ok_b, lo_M, hi_M = _bounds(P, signed)
    lo, hi = lo_M / ell, hi_M / ell
    finite_lo = ca.fabs(lo) < math.inf
    has, y = _plane_vertex([(r[0] + r[1] * lo, r[2], r[3]) for r in G], tol)
    has = ca.logic_and(has, finite_lo)
    nan3 = ca.vertcat(math.nan, math.nan, math.nan)
    x = ca.if_else(has, ca.vertcat(lo_M, y), nan3)
    found = has
    if not zero_only:
        mag = ca.fmax(
            ca.fmax(W, ca.if_else(finite_lo, ca.fabs(lo), 0.0)),
            ca.if_else(ca.fabs(hi) < math.inf, ca.fabs(hi), 0.0),
        )
        good, y3 = _space_vertex(G, lo, hi, 1e-12 * mag, tol)
        x = ca.if_else(has, x, ca.if_else(good, ca.vertcat(y3[0] * ell, y3[1], y3[2]), nan3))
        found = ca.logic_or(has, good)
    found = ca.logic_and(ok_b, found)
    return ca.if_else(found, x, nan3), ca.if_else(found, 0.0, _CODE["no_lp"])


def _clamp(x) -> ca.SX:
    """Round-off of a vertex at the bound ``M_k0 >= 0``."""
    return ca.vertcat(ca.if_else(x[0] < 0, 0.0, x[0]), x[1:])


def _function(name: str, inputs: dict, rows, outs: dict, doc: str):
    """A preload kernel's function and manifest entry (``rows``: the row inputs)."""
    outs = {k: ca.densify(v) for k, v in outs.items()}
    ins = {k: inputs[k] for k in inputs if k not in rows} | {k: inputs[k] for k in rows}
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


_MAP_DOC = (
    "over a given affine map of the first phase: q0 (4) and J (16, column-major) of q = q0 "
    "+ J z, q = (N_A, N_B, N_C, t) N, z = (M_k N*m, F_A, F_B, F_C N, travel frame; M_k = "
    "M_k0), loads = (W_b, W_w, e) (N, N, m; the tolerance rtol (|W_b| + 3 |W_w|)), r (m, "
    "the scale of a moment), cohesion = c A (N), flat = (fc, fs) (N, N per N*m: the "
    "flat-ground loads fc + fs M_k0); "
)
_CODE_DOC = (
    "code (PRELOAD_CODES: 0 ok, 1 slope, 2 no_eq, 3 lift, 4 neg_drive, 5 unloads, 6 slips, "
    "7 not_pressed, 8 pulls, 9 no_lp)"
)


def build_min_preload_map(wheel: str, direction: str, rule: str):
    """One row of the minimum preload for a drive rule over a given affine map
    (:func:`_map_rows`): for a rule other than "best", :func:`_solve_rule` and the checks
    (:func:`_preload_checks`), and its least signed preload (:func:`_signed_rule`, checked:
    ``ok_signed`` where it holds with ``M_k0 <= 0``); for "best" the linear programme
    (:func:`_best`, the shared input ``signed`` 0/1: without ``M_k0 >= 0``) and the
    checks."""
    P = _map_rows(wheel)
    ins = dict(P["inputs"])
    if rule == "best":
        signed = ca.SX.sym("signed")
        ins = {**ins, "signed": signed}
        xb, code = _best(P, signed)
        xb = ca.if_else(signed, xb, _clamp(xb))
        qs, fl, code = _preload_checks(P, xb, code)
        outs = {"x": xb, "q": qs, "flat_loads": fl, "code": code}
        what = (
            "drive_rule='best' (a linear programme by vertex enumeration; signed = 1: "
            "without M_k0 >= 0): x = (M_k0 N*m, F_1, F_2 N, the two drivers in wheel "
            "order), q and flat_loads at x (NaN where code is 9), "
        )
        what2 = ""
    else:
        sol = _solve_rule(P, rule, direction)
        qs, fl, code = _preload_checks(P, _clamp(sol["x"]), sol["code"])
        xsg = _signed_rule(P, sol)
        qsg, flsg, csg = _preload_checks(P, xsg, ca.SX(0.0))
        outs = {
            "x": _clamp(sol["x"]),
            "q": qs,
            "flat_loads": fl,
            "slope": sol["slope"],
            "code": code,
            "x_signed": xsg,
            "q_signed": qsg,
            "flat_loads_signed": flsg,
            "ok_signed": ca.logic_and(csg == 0, xsg[0] <= 0),
        }
        what = (
            f"drive_rule={rule!r}: x = (M_k0 N*m, F_1, F_2 N, the two drivers in wheel "
            "order; 0 where code is 1 or 2), q and flat_loads at x, slope (N per N*m, "
            "Eq. 10's margin per unit preload where code is 1, else 0), "
        )
        what2 = (
            "; x_signed, q_signed, flat_loads_signed: the rule's least signed preload on a "
            "row that needs none (NaN elsewhere), ok_signed = 1 where it passes the checks "
            "with M_k0 <= 0"
        )
    head = f"The minimum preload with wheel {wheel} pressed, {direction}, "
    doc = f"{head}{_MAP_DOC}{what}{_CODE_DOC}{what2}."
    return _function(f"min_preload_map_{rule}_{wheel}_{direction}", ins, MAP_ROWS, outs, doc)


def build_min_preload_map_zero(wheel: str, direction: str):
    """The zero-preload case of the "best" rule over a given affine map (:func:`_best`
    with ``zero_only``, checked): ok where the flat-ground loads bound ``M_k0`` below at 0
    and drives at ``M_k0 = 0`` pass every check."""
    P = _map_rows(wheel)
    signed = ca.SX(0.0)
    x, code = _best(P, signed, zero_only=True)
    qs, fl, code = _preload_checks(P, x, code)
    _, lo, _ = _bounds(P, signed)
    ok = ca.logic_and(ca.logic_and(code == 0, lo == 0), x[0] == 0)
    x = ca.if_else(ok, x, ca.vertcat(0.0, 0.0, 0.0))
    outs = {"x": x, "q": qs, "flat_loads": fl, "ok": ok}
    doc = (
        f"The zero-preload case of drive_rule='best' with wheel {wheel} pressed, "
        f"{direction}, " + _MAP_DOC + "x = (0, F_1, F_2) the drives (N; the first feasible "
        "vertex of the plane problem, 0 where ok is 0), q and flat_loads at x, ok = 1 "
        "where the flat-ground loads bound M_k0 from below at 0 and such drives exist and "
        "pass the checks."
    )
    return _function(f"min_preload_map_zero_{wheel}_{direction}", P["inputs"], MAP_ROWS, outs, doc)


def _compose(wheel: str, direction: str, fmap: ca.Function):
    """``fmap`` (a map kernel) over the half rover's step phase (``step_phase_sx``), the
    inputs geometry, loads, spring, cohesion, flat, H, friction, face_friction: its
    outputs and the phase's status."""
    (geom, loads, spring, H, _M_k0), ph, _parts = step_phase_sx(wheel, direction)
    cA, flat = ca.SX.sym("cohesion"), ca.SX.sym("flat", 6)
    fg, ff = ca.SX.sym("friction"), ca.SX.sym("face_friction")
    vals = {
        "q0": ph["q0"],
        "J": ph["J"],
        "loads": loads,
        "r": geom[4],
        "cohesion": cA,
        "flat": flat,
        "friction": fg,
        "face_friction": ff,
    }
    outs = fmap.call({k: vals[k] for k in fmap.name_in()})
    ins = {
        "geom": geom,
        "loads": loads,
        "spring": spring,
        "cohesion": cA,
        "flat": flat,
        "H": H,
        "friction": fg,
        "face_friction": ff,
    }
    return ins, outs, ph["status"]


_HALF_DOC = (
    "against a step of height H (m), {direction} (`step_phase_{wheel}_{direction}` at "
    "M_k = M_k0, composed with `{map}`; geom, loads, spring as there, cohesion = c A N, "
    "flat = (fc, fs) N and N per N*m): "
)


def build_min_preload(wheel: str, direction: str, rule: str):
    """One row of :func:`rbtools.step.preload.min_preload_batch` for a drive rule other
    than "best": ``min_preload_map_<rule>`` (:func:`build_min_preload_map`) over the half
    rover's step phase, NaN where the phase is not valid (code -1)."""
    fmap, _ = build_min_preload_map(wheel, direction, rule)
    ins, o, status = _compose(wheel, direction, fmap)
    none = ca.if_else(status == 0, 0.0, math.nan)  # NaN where there is no phase
    outs = {
        "x": o["x"] + none,
        "q": o["q"] + none,
        "flat_loads": o["flat_loads"] + none,
        "slope": o["slope"],
        "code": ca.if_else(status == 0, o["code"], -1.0),
        "status": status,
    }
    doc = (
        f"One row of min_preload_batch with drive_rule={rule!r}, wheel {wheel} the first "
        + _HALF_DOC.format(wheel=wheel, direction=direction, map=fmap.name())
        + "x = (M_k0 N*m, F_1, F_2 N, the two drivers in wheel order), q = (N_A, N_B, N_C, "
        "t) N at x, flat_loads = fc + fs M_k0 N, slope (N per N*m, Eq. 10's margin per unit "
        "preload where code is 1, else 0), " + _CODE_DOC + "; -1 where status, the phase's, "
        "is not 0: then x, q, flat_loads NaN; with codes 1 and 2 no candidate answers and x "
        "= 0, q and flat_loads at it."
    )
    return _function(
        f"min_preload_{rule}_{wheel}_{direction}",
        ins,
        ("H", "friction", "face_friction"),
        outs,
        doc,
    )


def build_min_preload_zero(wheel: str, direction: str):
    """The zero-preload case of the "best" rule on the half rover's step phase:
    ``min_preload_map_zero`` (:func:`build_min_preload_map_zero`) composed with it, ok 0
    where the phase is not valid."""
    fmap, _ = build_min_preload_map_zero(wheel, direction)
    ins, o, status = _compose(wheel, direction, fmap)
    outs = {
        "x": o["x"],
        "q": o["q"],
        "flat_loads": o["flat_loads"],
        "ok": ca.logic_and(status == 0, o["ok"]),
    }
    doc = (
        f"The zero-preload case of drive_rule='best' with wheel {wheel} the first "
        + _HALF_DOC.format(wheel=wheel, direction=direction, map=fmap.name())
        + "x = (0, F_1, F_2) the drives (N; 0 where ok is 0), q and flat_loads at x, ok = 1 "
        "where the phase is valid, the flat-ground loads bound M_k0 from below at 0 and "
        "such drives exist and pass the checks."
    )
    return _function(
        f"min_preload_zero_{wheel}_{direction}", ins, ("H", "friction", "face_friction"), outs, doc
    )

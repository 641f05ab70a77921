"""The minimum preload's drive rules in numpy, a test oracle for the generated kernels
(derive/functions/preload.py, ``min_preload_map_<rule>_<wheel>_<direction>``).

For the pressed wheel's phase (its exact affine map in ``(M_k0, F_1, F_2)``, the
preload and the two drives of the wheels on the ground), :class:`Rows` holds every
check as a row ``r0 + r . x >= 0``: Eq. 10 (the pressed wheel relieved), the drives,
the loads, the grip (Eq. 11) and the face lifting the wheel.  :func:`solve_rule` gives a
drive rule's answer (its two drive equations, Eq. 10's root), :func:`signed_rule` its
least signed preload, :func:`solve_best` the least preload over all admissible drives
(the vertices of the plane or space problem) and :func:`validate` the checks in order.
Written independently of the kernels (numpy arrays, not CasADi), so that the tests
compare two implementations.

Units: SI (N, m, N*m).
"""

from __future__ import annotations

import functools
import itertools
import math

import numpy as np

from rbtools.step.phase import Direction, Phase, grip_rows
from rbtools.step.preload_rows import codes, rtol, weight_scale

OK, SLOPE, NO_EQ, _LIFT, _NEG_DRIVE, _UNLOADS, _SLIPS, _NOT_PRESSED, _PULLS, _NO_LP = (
    codes()[k]
    for k in (
        "ok",
        "slope",
        "no_eq",
        "lift",
        "neg_drive",
        "unloads",
        "slips",
        "not_pressed",
        "pulls",
        "no_lp",
    )
)


def _solve2(B, r):
    """``(ok, x)`` of finite 2x2 systems ``B x = r`` (n, 2, 2) with right-hand sides
    ``r`` (n, 2, k), by Cramer's rule; ok where ``|det| > 1e-14``, x 0 elsewhere."""
    det = B[:, 0, 0] * B[:, 1, 1] - B[:, 0, 1] * B[:, 1, 0]
    ok = np.abs(det) > 1e-14
    inv = np.divide(1.0, det, out=np.zeros_like(det), where=ok)[:, None]
    x0 = (r[:, 0] * B[:, 1, 1, None] - B[:, 0, 1, None] * r[:, 1]) * inv
    x1 = (B[:, 0, 0, None] * r[:, 1] - r[:, 0] * B[:, 1, 0, None]) * inv
    return ok, np.stack([x0, x1], axis=1)


@functools.cache
def _triples(n: int) -> np.ndarray:
    """All ``combinations(range(n), 3)`` as an (m, 3) index array."""
    return np.array(list(itertools.combinations(range(n), 3)), dtype=np.intp).reshape(-1, 3)


class Rows:
    """The first phase of N rows as affine forms in ``x = (M_k0, F_1, F_2)`` (the two
    drivers in wheel order): the grip rows of :func:`rbtools.step.phase.grip_rows` in the
    pressed pose and on flat ground, each ``r[..., 0] + r[..., 1:] . x >= 0``."""

    def __init__(self, ph: Phase, fg, ff, cA, fc, fs):
        n = len(ph)
        j, (i1, i2) = ph.j, ph.drivers
        self.j, self.i1, self.i2, self.n = j, i1, i2, n
        q0, G = ph.q0, ph.J[:, :, [0, 1 + i1, 1 + i2]]  # (n, 4), (n, 4, 3)
        if not ph.valid.all():  # rows without a phase: zeros, flagged by the caller
            q0 = np.where(ph.valid[:, None], q0, 0.0)
            G = np.where(ph.valid[:, None, None], G, 0.0)
        self.c, self.G = q0, G
        # the scales: forces to tol (N), moments over ell (m) in the vertex solves
        self.W, self.ell = weight_scale(ph.loads), float(ph.rover.r)
        self.tol = rtol() * self.W
        N = np.empty((n, 3, 4))
        N[:, :, 0] = q0[:, :3]
        N[:, :, 1:] = G[:, :3]
        T = np.zeros((n, 3, 4))
        T[:, i1, 2] = 1.0
        T[:, i2, 3] = 1.0
        T[:, j, 0] = q0[:, 3]
        T[:, j, 1:] = G[:, 3]
        self.pressed = grip_rows(N, T, j, fg, ff, cA)
        self._T, self._args = T, (fg, ff, cA)
        self._flat = None
        self.fc, self.fs = fc, fs

    def face(self):
        """Eq. 10's margin: ``f_face N_j - t``."""
        return self.pressed[:, 3 * self.j]

    def limit(self, i):
        """Eq. 11's margin of driver ``i`` in the pressed pose: ``cA + f N_i - F_i``."""
        return self.pressed[:, 3 * i]

    def static_limit(self, i):
        """The same with the flat-ground load before the engagement."""
        if self._flat is None:
            Nf = np.zeros((self.n, 3, 4))
            Nf[:, :, 0] = self.fc
            Nf[:, :, 1] = self.fs
            self._flat = grip_rows(Nf, self._T, self.j, *self._args)
        return self._flat[:, 3 * i]

    def loaded(self, i):
        return self.pressed[:, 3 * i + 2]

    def pushed(self):
        """The pressed wheel's push at least ``2 tol`` (the checks want it above ``tol``:
        a wheel that carries nothing is not pressed)."""
        return self.loaded(self.j) - np.array([2 * self.tol, 0.0, 0.0, 0.0])

    def lifted(self):
        """``t >= 0``: the face's friction lifts the pressed wheel (the checks' "pulls")."""
        return np.concatenate([self.c[:, 3:], self.G[:, 3]], axis=1)

    def flat(self, i):
        """Wheel ``i``'s flat-ground load before the engagement, ``fc + fs M_k0 >= 0``."""
        r = np.zeros((self.n, 4))
        r[:, 0], r[:, 1] = self.fc[i], self.fs[i]
        return r

    def take(self, idx: np.ndarray) -> Rows:
        """The same rows restricted to the row indices ``idx``."""
        sub = object.__new__(Rows)
        sub.j, sub.i1, sub.i2, sub.n = self.j, self.i1, self.i2, len(idx)
        sub.W, sub.ell, sub.tol = self.W, self.ell, self.tol
        sub.c, sub.G = self.c[idx], self.G[idx]
        sub.pressed, sub._T = self.pressed[idx], self._T[idx]
        fg, ff, cA = self._args
        sub._args = (fg[idx], ff[idx], cA)
        sub._flat = None if self._flat is None else self._flat[idx]
        sub.fc, sub.fs = self.fc, self.fs
        return sub

    def drive(self, k: int):
        """``F_k >= 0`` (k = 1, 2: the drivers in order)."""
        r = np.zeros((self.n, 4))
        r[:, 2 + k] = 1.0
        return r


def _value(row, x):
    return row[:, 0] + np.einsum("ni,ni->n", row[:, 1:], x)


def _rule_candidates(R: Rows, rule: str, direction: Direction):
    """The rule's drive equations: a list of ``(row1, row2, within)`` (rows = 0;
    ``within`` a row that must stay >= 0, or None), tried in order."""
    k1, k2 = (R.i1, R.i2)
    if rule == "grip_limit":
        return [(R.limit(k1), R.limit(k2), None)]
    if rule == "static_limit":
        return [(R.static_limit(k1), R.static_limit(k2), None)]
    if rule == "equal":
        eq = R.drive(0) - R.drive(1)
        return [(eq, R.limit(k1), R.limit(k2)), (eq, R.limit(k2), R.limit(k1))]
    rear, middle = (k1, k2) if direction is Direction.ROCKER_FORWARD else (k2, k1)
    drv = rear if rule == "rear_only" else middle
    idle = R.drive(1 if drv == k1 else 0)
    return [(R.limit(drv), idle, None)]


def solve_rule(R: Rows, rule, direction):
    """``(x, code, slope, which, lines)`` per row for a drive rule other than "best".

    Along a rule the two drive equations give the drives as ``F(M) = F0 + dF M`` and
    Eq. 10's margin as ``m0 + slope M``: the minimum preload is 0 where the rule's drives
    at ``M_k0 = 0`` suffice, else its root ``-m0 / slope`` (more preload must relieve the
    pressed wheel: ``slope > 0``); a rule whose drive equations do not fix the drives is
    singular.  ``which`` (n,) is the candidate that answered (-1: none), ``lines`` each
    candidate's ``(F0, dF, within)`` (:func:`signed_rule` goes on along them)."""
    n = R.n
    x = np.full((n, 3), np.nan)
    code = np.full(n, NO_EQ)
    slope_out = np.full(n, np.nan)
    which = np.full(n, -1)
    open_ = np.ones(n, dtype=bool)
    face = R.face()
    lines = []
    for c, (r1, r2, within) in enumerate(_rule_candidates(R, rule, direction)):
        B = np.stack([r1[:, 2:], r2[:, 2:]], axis=1)  # (n, 2, 2) in (F1, F2)
        rhs = np.stack([-np.stack([r1[:, 0], r2[:, 0]], 1), -np.stack([r1[:, 1], r2[:, 1]], 1)],
                       axis=2)  # fmt: skip
        okB, sol = _solve2(B, rhs)  # columns: F0 (at M = 0) and dF (per unit M)
        F0, dF = sol[:, :, 0], sol[:, :, 1]
        lines.append((F0, dF, within))
        m0 = face[:, 0] + np.einsum("ni,ni->n", face[:, 2:], F0)
        terms = np.abs(face[:, 2:] * dF)
        slope = face[:, 1] + np.einsum("ni,ni->n", face[:, 2:], dF)

        def okw(xc, w=within):  # equal drives: the other wheel within its limit
            return np.ones(n, bool) if w is None else _value(w, xc) >= -R.tol

        # no preload needed if the rule's drives at M_k0 = 0 suffice
        x0 = np.column_stack([np.zeros(n), F0])
        zero = open_ & okB & (m0 >= 0) & okw(x0)
        x[zero] = x0[zero]
        code[zero], which[zero] = OK, c
        open_ &= ~zero
        # the slope against its own terms (N per N*m each): no unit or size enters
        scale = np.abs(face[:, 1]) + terms.sum(axis=1)
        solvable = okB & (np.abs(slope) > 1e-12 * scale)
        M = np.divide(-m0, slope, out=np.zeros(n), where=solvable)
        xc = np.column_stack([M, F0 + dF * M[:, None]])
        cand = open_ & solvable & okw(xc)
        bad_slope = cand & ~(slope > 0)
        code[bad_slope] = SLOPE
        slope_out[bad_slope] = slope[bad_slope]
        good = cand & ~bad_slope
        x[good] = xc[good]
        code[good], which[good] = OK, c
        open_ &= ~cand
    return x, code, slope_out, which, lines


def signed_rule(R: Rows, rule, direction):
    """``x`` (n, 3): the rule's least signed preload (and its drives) on rows that need
    none under the rule (its drives at ``M_k0 = 0`` pass every check).

    Along the answering candidate's line every check is ``a + b M >= 0`` and holds at
    M = 0, so the checks hold down to the largest root ``-a / b`` of those with
    ``b > 0`` (Eq. 10's own is its signed root), clamped to <= 0.  Where the other
    wheel's limit of "equal" (its ``within`` row) binds there, the other candidate (that
    wheel at its limit) carries on from that preload."""
    _, code, _, which, lines = solve_rule(R, rule, direction)
    rows = [R.face(), R.drive(0), R.drive(1), R.loaded(R.i1), R.loaded(R.i2),
            R.limit(R.i1), R.limit(R.i2), R.pushed(), R.lifted(),
            R.flat(0), R.flat(1), R.flat(2)]  # fmt: skip
    n = R.n

    def lower(c: int, M_from: np.ndarray):
        """From ``M_from`` down along candidate ``c``: (least M, its within row binds)."""
        F0, dF, within = lines[c]
        rs = np.stack(rows + ([] if within is None else [within]), axis=1)
        a = rs[:, :, 0] + np.einsum("nri,ni->nr", rs[:, :, 2:], F0)
        b = rs[:, :, 1] + np.einsum("nri,ni->nr", rs[:, :, 2:], dF)
        size = np.abs(rs[:, :, 1]) + np.einsum("nri,ni->nr", np.abs(rs[:, :, 2:]), np.abs(dF))
        falls = b > 1e-12 * size  # the row falls with M (constant rows do not bind)
        with np.errstate(divide="ignore", invalid="ignore"):
            root = np.where(falls, -a / np.where(falls, b, 1.0), -np.inf)
        root = np.minimum(root, M_from[:, None])
        k = np.argmax(root, axis=1)
        M = root[np.arange(n), k]
        return M, (k == len(rows)) & (within is not None) & (M > -np.inf)

    x = np.zeros((n, 3))
    for c in range(len(lines)):
        sel = which == c
        if not sel.any():
            continue
        M, switch = lower(c, np.zeros(n))
        cc = np.full(n, c)
        if len(lines) == 2:  # "equal": on with the other wheel at its limit
            M2, _ = lower(1 - c, M)
            M, cc = np.where(switch, M2, M), np.where(switch, 1 - c, c)
        for d in range(len(lines)):
            on = sel & (cc == d)
            F0, dF, _ = lines[d]
            x[on, 0] = M[on]
            x[on, 1:] = F0[on] + dF[on] * M[on, None]
    ok = (code == OK) & (which >= 0) & np.isfinite(x[:, 0])
    return np.where(ok[:, None], x, np.nan)


@functools.cache
def _pairs(n: int) -> np.ndarray:
    """All ``combinations(range(n), 2)`` as an (m, 2) index array."""
    return np.array(list(itertools.combinations(range(n), 2)), dtype=np.intp).reshape(-1, 2)


def _first_feasible(P, ok, rows, tol=1e-9):
    """Among candidate points ``P`` (c, t, d) (``ok`` where they exist) the first that
    satisfies every row ``rows[..., 0] + rows[..., 1:] . x >= -tol`` (c, m, 1 + d):
    ``(found (c,), index (c,))``."""
    with np.errstate(invalid="ignore"):
        # (c, t, m), written out: faster than einsum on these small axes
        slack = rows[:, None, :, 0] + P[:, :, None, 0] * rows[:, None, :, 1]
        for k in range(1, P.shape[2]):
            slack += P[:, :, None, k] * rows[:, None, :, 1 + k]
        feas = ok & (slack >= -tol).all(axis=2)
    return feas.any(axis=1), np.argmax(feas, axis=1), feas


def _vertices2(g):
    """Intersections of every pair of lines ``g[..., 0] + g[..., 1:] . y = 0`` in the
    plane (c, m, 3): ``(ok (c, t), y (c, t, 2))`` by Cramer's rule."""
    pr = _pairs(g.shape[1])
    a0, a1, a2 = g[:, pr[:, 0], 0], g[:, pr[:, 0], 1], g[:, pr[:, 0], 2]
    b0, b1, b2 = g[:, pr[:, 1], 0], g[:, pr[:, 1], 1], g[:, pr[:, 1], 2]
    det = a1 * b2 - a2 * b1
    amax = np.abs(g[:, :, 1:]).max(axis=(1, 2))[:, None]
    with np.errstate(all="ignore"):
        ok = np.isfinite(det) & (np.abs(det) > 1e-14 * np.maximum(1.0, amax**2))
        inv = 1.0 / np.where(ok, det, 1.0)
        y = np.stack([(a2 * b0 - a0 * b2) * inv, (a0 * b1 - a1 * b0) * inv], axis=-1)
    return ok, y


def _vertices3(g):
    """Intersections of every triple of planes ``g[..., 0] + g[..., 1:] . x = 0`` (c, m,
    4): ``(ok (c, t), x (c, t, 3))`` by Cramer's rule (cross products written out)."""
    tri = _triples(g.shape[1])
    A = [[g[:, tri[:, i], 1 + k] for k in range(3)] for i in range(3)]  # A[row][col]
    b = [-g[:, tri[:, i], 0] for i in range(3)]

    def cross(u, v):
        return (u[1] * v[2] - u[2] * v[1], u[2] * v[0] - u[0] * v[2], u[0] * v[1] - u[1] * v[0])

    c12, c20, c01 = cross(A[1], A[2]), cross(A[2], A[0]), cross(A[0], A[1])
    det = A[0][0] * c12[0] + A[0][1] * c12[1] + A[0][2] * c12[2]
    amax = np.abs(g[:, :, 1:]).max(axis=(1, 2))[:, None]
    with np.errstate(all="ignore"):
        ok = np.isfinite(det) & (np.abs(det) >= 1e-12 * np.maximum(1.0, amax**3))
        inv = 1.0 / np.where(ok, det, 1.0)
        x = np.stack(
            [(b[0] * c12[k] + b[1] * c20[k] + b[2] * c01[k]) * inv for k in range(3)], axis=-1
        )
    return ok, x


def preload_bounds(fc, fs, signed, tol=0.0) -> tuple[float, float] | None:
    """The bounds ``[M_lo, M_hi]`` on the preload from the rows in it alone: the flat
    loads ``fc + fs M >= 0`` and, unless ``signed``, ``M >= 0``; None when they
    contradict each other (a constant flat load below ``-tol``, N)."""
    c0 = np.concatenate([fc, [] if signed else [0.0]])
    c1 = np.concatenate([fs, [] if signed else [1.0]])
    with np.errstate(divide="ignore", invalid="ignore"):
        bnd = -c0 / c1
    lo = max([bnd[i] for i in range(len(c0)) if c1[i] > 0], default=-math.inf)
    hi = min([bnd[i] for i in range(len(c0)) if c1[i] < 0], default=math.inf)
    if any(c1[i] == 0 and c0[i] < -tol for i in range(len(c0))) or lo > hi:
        return None
    return float(lo) + 0.0, float(hi) + 0.0  # + 0.0: no -0.0 preload


def solve_best(R: Rows, signed, zero_only: bool = False, chunk: int = 4096):
    """min M s.t. Eq. 10's margin >= 0, 0 <= F_i <= cA + f N_i, N >= 0, t >= 0, flat
    loads >= 0 (and M >= 0 unless signed): a 3-variable LP per row, solved exactly.

    The rows in M alone (flat loads, M >= 0) bound M to [M_lo, M_hi].  If the other rows
    admit drives at M = M_lo, that is the minimum (drives: the first feasible vertex of
    the plane problem); otherwise it is the least M among the feasible vertices of three
    of the other rows.  ``zero_only`` stops after the first step (is M_lo = 0 enough?).
    The rows are solved in ``(M / r, F_1, F_2)`` (each a force, r the wheel radius) and
    checked to ``R.tol``, so no threshold depends on the rover's units or size; among the
    vertices whose M is the least to round-off (``1e-12`` of the rows' scale) the first
    in order answers.
    """
    rows = [R.face()]
    for k, i in enumerate((R.i1, R.i2)):
        rows += [R.limit(i), R.drive(k), R.loaded(i)]
    rows += [R.pushed(), R.lifted()]
    # (n, 9, 4): general rows in y = (M / r, F1, F2), N each
    G = np.stack(rows, axis=1) * np.array([1.0, R.ell, 1.0, 1.0])
    n, tol = R.n, R.tol
    bounds = preload_bounds(R.fc, R.fs, signed, tol)
    if bounds is None:
        return np.full((n, 3), np.nan), np.full(n, _NO_LP)
    lo_M = bounds[0]
    lo, hi = (b / R.ell for b in bounds)
    x = np.full((n, 3), np.nan)
    found = np.zeros(n, dtype=bool)
    for s in range(0, n, chunk):
        Gc = G[s : s + chunk]
        c = len(Gc)
        if math.isfinite(lo):  # step 1: drives at M = M_lo
            g2 = Gc[:, :, [0, 2, 3]].copy()
            g2[:, :, 0] += Gc[:, :, 1] * lo
            ok, Y = _vertices2(g2)
            has, k, _ = _first_feasible(Y, ok, g2, tol)
            sel = np.flatnonzero(has)
            x[s + sel, 0] = lo_M
            x[s + sel, 1:] = Y[sel, k[sel]]
            found[s + sel] = True
        if zero_only:
            continue
        rest = np.flatnonzero(~found[s : s + c])
        if rest.size == 0:
            continue
        Gr = Gc[rest]
        ok, X = _vertices3(Gr)  # step 2: vertices of three general rows
        slack = 1e-12 * max(
            R.W, abs(lo) if math.isfinite(lo) else 0.0, abs(hi) if math.isfinite(hi) else 0.0
        )
        ok &= (X[:, :, 0] >= lo - slack) & (X[:, :, 0] <= hi + slack)
        _, _, feas = _first_feasible(X, ok, Gr, tol)
        M = np.where(feas, X[:, :, 0], np.inf)
        least = M.min(axis=1)
        good = np.isfinite(least)
        # the first whose M is the least to round-off (the optimal drives need not be unique)
        k = np.argmax(M <= (least + slack)[:, None], axis=1)
        x[s + rest[good]] = X[np.flatnonzero(good), k[good]] * np.array([R.ell, 1.0, 1.0])
        found[s + rest[good]] = True
    return x, np.where(found, OK, _NO_LP)


def validate(R: Rows, x, code, fg, cA):
    """The checks of a solution (in order; the first failure names the row's error),
    each to ``R.tol`` (:func:`rtol` of the weight), the push above it; those of the
    generated kernels
    (derive/functions/preload.py ``_preload_checks``)."""
    q = R.c + np.einsum("nij,nj->ni", R.G, x)
    fl = R.fc + R.fs * x[:, :1]
    F1, F2, q1, q2, tol = x[:, 1], x[:, 2], q[:, R.i1], q[:, R.i2], R.tol
    failed = np.stack(
        [
            ~(fl >= -tol).all(axis=1),
            ~(F1 >= -tol), ~(q1 >= -tol), ~(F1 <= cA + fg * q1 + tol),
            ~(F2 >= -tol), ~(q2 >= -tol), ~(F2 <= cA + fg * q2 + tol),
            ~(q[:, R.j] > tol),
            ~(q[:, 3] >= -tol),
        ], axis=1,
    )  # fmt: skip
    codes = np.array(
        [_LIFT, _NEG_DRIVE, _UNLOADS, _SLIPS, _NEG_DRIVE, _UNLOADS, _SLIPS, _NOT_PRESSED, _PULLS]
    )
    first = codes[np.argmax(failed, axis=1)]
    fail = np.where((code == OK) & failed.any(axis=1), first, code)
    return q, fl, fail


def solve(R: Rows, rule, direction, fg, cA):
    """``(x, q, fl, code, slope)``: the rule's minimum preload (>= 0) on every row,
    checked; the signed answer is :func:`_finish`'s."""
    if rule == "best":
        x, code = solve_best(R, False)
        slope = np.full(R.n, np.nan)
    else:
        x, code, slope, _, _ = solve_rule(R, rule, direction)
    # round-off of a vertex at the bound M_k0 >= 0
    x[:, 0] = np.where(x[:, 0] < 0, 0.0, x[:, 0]) + 0.0
    q, fl, code = validate(R, x, code, fg, cA)
    return x, q, fl, code, slope

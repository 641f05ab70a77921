"""The generated min_preload kernels (derive/functions/preload.py: the half rover's
``min_preload_<rule>_*`` and ``min_preload_zero_*``, the map kernels
``min_preload_map_<rule>_*`` of every rule, "best" and the signed answers included)
against the numpy oracle (tests/support/preload_oracle.py) over the step phase's affine
maps and the whole rover's: the same error code per row (Eq. 10's root, the rule's
drive equations, the linear programme, the checks in order), the same solution, and the
same batch from the half rover's kernels and from the map kernels over its phase."""

from dataclasses import replace

import numpy as np
import pytest

import rbtools as rb
from rbtools.full import step as FS
from rbtools.full.model import FullRover
from rbtools.kernels.runtime import evaluate_rows
from rbtools.statics import loads
from rbtools.step import preload as O
from rbtools.step.phase import Direction, shared_inputs, step_phase
from rbtools.step.preload_rows import flat_loads_map
from tests.support import preload_oracle as PR

RULES = [r for r in O.DRIVE_RULES if r != "best"]
DIRECTIONS = ["bogie_forward", "rocker_forward"]
#: (mass model, cohesion force N) of the compared rows
CASES = [("body", 0.0), ("wheels", 0.3), ("body", 0.3), ("wheels", 0.0)]


def _rows(n: int, seed: int, ties: bool = False):
    """Wide random rows (step heights up to twice r, frictions up to 2, every fourth
    face friction exactly 0); with ``ties`` every eighth ground friction is 0 as well:
    without cohesion the drives are then 0, the face's push is 0 (a flat-ground pose
    balances the drives by the push alone) and Eq. 10's root leaves the pressed wheel's
    flat load 0 too, a tie between "not pressed" and "lifts" that round-off decides."""
    rng = np.random.default_rng(seed)
    H, fg, ff = rng.uniform(0.002, 0.2, n), rng.uniform(0.0, 2.0, n), rng.uniform(0.0, 2.0, n)
    k = np.arange(n)
    if ties:
        fg = np.where(k % 8 == 1, 0.0, fg)
    return H, fg, np.where(k % 4 == 0, 0.0, ff)


def _close(have, want, rtol=1e-12):
    """Equal to ``rtol`` relative to each row's scale (its largest entry, at least 1);
    NaN where NaN."""
    have, want = (a[:, None] if a.ndim == 1 else a for a in map(np.asarray, (have, want)))
    nan = np.isnan(want)
    scale = np.maximum(1.0, np.abs(np.where(nan, 0.0, want)).max(axis=1, initial=0.0))
    err = np.abs(np.where(nan, 0.0, have - want)).max(axis=1, initial=0.0)
    return bool(np.array_equal(np.isnan(have), nan) and np.all(err <= rtol * scale))


def _kernel(rover, wheel, d, rule, mass_model, H, fg, ff, cA):
    wl = loads(rover, mass_model)
    fc, fs = flat_loads_map(rover, wl)
    shared = shared_inputs(rover, wl)
    shared.update(cohesion=np.array([cA]), flat=np.concatenate([fc, fs]))
    rows = {"H": H[:, None], "friction": fg[:, None], "face_friction": ff[:, None]}
    name = f"min_preload_{rule}_{wheel}_{d}"
    out = evaluate_rows(name, shared, rows, len(H), 1)
    zero = evaluate_rows(f"min_preload_zero_{wheel}_{d}", shared, rows, len(H), 1)
    return out, zero, fc, fs


@pytest.mark.parametrize("d", DIRECTIONS)
@pytest.mark.parametrize("rule", RULES)
def test_kernel_codes_and_solutions_equal_the_oracle_rows(rover, d, rule):
    """Per row, the kernel's error code equals the oracle's ``solve_rule`` + ``validate``,
    and its solution (preload, drives), forces and flat loads agree to 1e-12 relative; its
    zero-preload case equals ``solve_best(zero_only=True)`` + ``validate``."""
    wheel = Direction(d).order[0]
    wheel_j = "ABC".index(wheel)
    H, fg, ff = _rows(20000, 11, ties=True)
    for mass_model, cA in CASES:
        out, zero, fc, fs = _kernel(rover, wheel, d, rule, mass_model, H, fg, ff, cA)
        ph = step_phase(rover, wheel, H, d, mass_model, 0.0)
        R = PR.Rows(ph, fg, ff, cA, fc, fs)
        x, q, fl, code, slope = PR.solve(R, rule, Direction(d), fg, cA)
        code = np.where(ph.valid, code, -1)
        kc = out["code"].astype(int)
        # the tie of _rows (flat load and push 0 to round-off): "ok", "lifts" or "not
        # pressed" either way, elsewhere the same code
        tie = (np.abs(fl).min(axis=1) <= 1e-9) & (np.abs(q[:, wheel_j]) <= 1e-9)
        diff = kc != code
        assert not (diff & ~tie).any()
        assert np.isin(kc[diff], [PR.OK, PR._LIFT, PR._NOT_PRESSED]).all()
        assert np.isin(code[diff], [PR.OK, PR._LIFT, PR._NOT_PRESSED]).all()
        ok = (code == PR.OK) & (kc == PR.OK)
        # codes 1 and 2: no candidate answers (the oracle NaN, the kernel x = 0, documented)
        none = np.isin(kc, [PR.SLOPE, PR.NO_EQ]) & ph.valid
        assert (out["x"][none] == 0.0).all() and np.isnan(x[none]).all()
        for have, want in ((out["x"], x), (out["q"], q), (out["flat_loads"], fl)):
            assert _close(have[ok], want[ok])
            assert _close(have[~ok & ph.valid & ~none], want[~ok & ph.valid & ~none], 1e-9)
        sl = code == PR.SLOPE
        # a slope is a quotient whose denominator vanishes near the singular rows (|slope|
        # up to 4e6 here): it carries that conditioning, 1.4e-12 relative on an AMD EPYC
        # (AVX2: other libm and fused paths than the Xeon where 1e-12 held)
        assert _close(out["slope"][sl], slope[sl], 1e-11)
        # the zero-preload case ("best" at M_k0 = 0: the flat loads bound it there)
        assert PR.preload_bounds(fc, fs, False)[0] == 0.0
        xb, cb = PR.solve_best(R, False, zero_only=True)
        qb, flb, cb = PR.validate(R, xb, cb, fg, cA)
        okb = (cb == PR.OK) & (xb[:, 0] == 0.0)
        assert np.array_equal(zero["ok"] == 1.0, okb)
        for have, want in ((zero["x"], xb), (zero["q"], qb), (zero["flat_loads"], flb)):
            assert _close(have[okb], want[okb])


def test_every_error_code_occurs_in_the_compared_rows(rover):
    """The rows of the comparison above reach every code of a rule other than "best"
    (``_NO_LP`` is the "best" rule's own)."""
    H, fg, ff = _rows(20000, 11, ties=True)
    seen = set()
    for d in DIRECTIONS:
        for rule in RULES:
            for mass_model, cA in CASES:
                wheel = Direction(d).order[0]
                out = _kernel(rover, wheel, d, rule, mass_model, H, fg, ff, cA)[0]
                seen |= set(out["code"].astype(int).tolist())
    assert seen >= set(range(PR._NO_LP))


def _sources(rover, fr, face, rule, H, d, signed, on_invalid):
    """The half rover's kernels and the map kernels over its step phase, one problem."""
    p = O._problem(
        rover,
        fr,
        face_friction=face,
        drive_rule=rule,
        mass_model="body",
        weight=None,
        step_height=H,
        direction=d,
        signed=signed,
        on_invalid=on_invalid,
        threads=1,
    )
    return O._HalfRover(p), O._phase_source(p)


@pytest.mark.parametrize("d", DIRECTIONS)
@pytest.mark.parametrize("rule", RULES)
@pytest.mark.parametrize("signed", [False, True])
def test_batch_equals_the_map_kernels_over_the_phase(rover, d, rule, signed):
    """min_preload_batch (the half rover's kernel, its zero-preload kernel on the failed
    rows) and the map kernels over its step phase (as the whole rover's) give the same
    batch: validity, rule used, every message, and the numbers to 1e-12 relative."""
    H, fg, ff = _rows(2000, 12)
    for fr, face in ((fg, ff), (rb.Traction(0.6, cohesion=300.0, contact_area=1e-3), None)):
        half, phase = _sources(rover, fr, face, rule, H, d, signed, "mask")
        a, b = O._batch(phase), O._batch(half)
        assert np.array_equal(a.valid, b.valid)
        assert list(a.rule_used) == list(b.rule_used)
        assert list(a._errors) == list(b._errors)
        v = a.valid
        for have, want in (
            (b.preload, a.preload),
            (b.drives, a.drives),
            (b.normal, a.normal),
            (b.flat_loads, a.flat_loads),
        ):
            assert _close(have[v], want[v])
        assert np.isnan(b.preload[~v]).all()
        assert b.assumptions == a.assumptions


@pytest.mark.parametrize("rule", RULES)
def test_raise_names_the_same_first_row(rover, rule):
    """With on_invalid="raise" both raise the first failing row's message."""
    H, fg, ff = _rows(200, 13)
    msgs = []
    for src in _sources(rover, fg, ff, rule, H, "rocker_forward", False, "raise"):
        with pytest.raises(ValueError) as exc:
            O._batch(src)
        msgs.append(str(exc.value))
    assert msgs[0] == msgs[1] and msgs[0].startswith("row ")


def _map_inputs(ph, fg, ff, cA, fc, fs):
    """The map kernels' inputs for the phase ``ph`` (zeros where it is not valid)."""
    shared = {
        "loads": np.array(ph.loads, dtype=float),
        "r": np.array([ph.rover.r]),
        "cohesion": np.array([cA]),
        "flat": np.concatenate([fc, fs]),
    }
    return shared, O._map_rows(ph, np.arange(len(ph)), fg, ff)


def _compare_maps(ph, fg, ff, cA, fc, fs):
    """Every map kernel of ``ph``'s wheel and direction against the oracle on its rows:
    codes, solutions, forces and flat loads (1e-12 relative), the signed answers and
    the zero-preload case; returns the codes seen."""
    n, d = len(ph), ph.direction
    R = PR.Rows(ph, fg, ff, cA, fc, fs)
    shared, rows = _map_inputs(ph, fg, ff, cA, fc, fs)
    name = f"{ph.wheel}_{d.value}"
    seen = set()
    for rule in O.DRIVE_RULES:
        for signed in (False, True) if rule == "best" else (False,):
            extra = {"signed": np.array([float(signed)])} if rule == "best" else {}
            out = evaluate_rows(f"min_preload_map_{rule}_{name}", {**shared, **extra}, rows, n, 1)
            kc = out["code"].astype(int)
            if rule == "best":
                x, code = PR.solve_best(R, signed)
                if not signed:
                    x[:, 0] = np.where(x[:, 0] < 0, 0.0, x[:, 0])
                with np.errstate(invalid="ignore"):
                    q, fl, code = PR.validate(R, x, code, fg, cA)
            else:
                x, q, fl, code, _ = PR.solve(R, rule, d, fg, cA)
                xs = PR.signed_rule(R, rule, d)
                with np.errstate(invalid="ignore"):
                    qs, fls, cs = PR.validate(R, xs, np.zeros(n, int), fg, cA)
                    keep = (cs == PR.OK) & (xs[:, 0] <= 0.0)
                assert np.array_equal(out["ok_signed"] == 1.0, keep)
                for have, want in (
                    (out["x_signed"], xs),
                    (out["q_signed"], qs),
                    (out["flat_loads_signed"], fls),
                ):
                    assert _close(have[keep], want[keep])
            valid = ph.valid
            assert np.array_equal(kc[valid], code[valid])
            seen |= set(kc[valid].tolist())
            ok = valid & (code == PR.OK)
            for have, want in ((out["x"], x), (out["q"], q), (out["flat_loads"], fl)):
                assert _close(have[ok], want[ok])
    z = evaluate_rows(f"min_preload_map_zero_{name}", shared, rows, n, 1)
    xb, cb = PR.solve_best(R, False, zero_only=True)
    with np.errstate(invalid="ignore"):
        qb, flb, cb = PR.validate(R, xb, cb, fg, cA)
    okb = (cb == PR.OK) & (xb[:, 0] == 0.0) & ph.valid
    assert np.array_equal(z["ok"] == 1.0, okb)
    for have, want in ((z["x"], xb), (z["q"], qb), (z["flat_loads"], flb)):
        assert _close(have[okb], want[okb])
    return seen


@pytest.mark.parametrize("d", DIRECTIONS)
def test_map_kernels_equal_the_oracle_on_the_step_phase(rover, d):
    """The map kernels of every rule ("best" signed and not) over the half rover's step
    phase on wide random rows equal the numpy oracle, row by row."""
    wheel = Direction(d).order[0]
    H, fg, ff = _rows(3000, 21)
    seen = set()
    for mass_model, cA in CASES:
        wl = loads(rover, mass_model)
        fc, fs = flat_loads_map(rover, wl)
        ph = step_phase(rover, wheel, H, d, mass_model, 0.0)
        seen |= _compare_maps(ph, fg, ff, cA, fc, fs)
    assert {PR.OK, PR._LIFT, PR._NEG_DRIVE, PR._UNLOADS, PR._SLIPS} <= seen


@pytest.mark.parametrize("d", DIRECTIONS)
def test_map_kernels_equal_the_oracle_on_the_whole_rovers_phase(d):
    """The same on the whole rover's phase (rbtools/full/step.py: the pressed side's map
    with the other side standing on uneven ground), each height with many frictions."""
    fr = FullRover.paper()
    wheel = Direction(d).order[0]
    rng = np.random.default_rng(5)
    for h in (0.015, 0.033, 0.06):
        fp = FS.full_step_phase(fr, wheel, "left", h, (0.0, 0.01, -0.005), d)
        fc, fs = FS._flat_map(fr, fp)
        n = 400
        ph = replace(
            fp.phase,
            **{
                k: np.repeat(getattr(fp.phase, k), n, axis=0)
                for k in ("step_height", "preload", "q0", "J", "spring_moment", "status", "valid")
            },
        )
        fg, ff = rng.uniform(0.0, 1.5, n), rng.uniform(0.0, 1.5, n)
        for cA in (0.0, 0.3):
            _compare_maps(ph, fg, ff, cA, fc, fs)


@pytest.mark.parametrize("rule", RULES)
def test_scalar_is_row_0_of_the_batch(rover, rule):
    """min_preload is row 0 of the batch (one row through the scalar evaluator, N rows
    through the vectorised kernel: the same to 1e-12)."""
    H = np.array([0.02, 0.03, 0.033])
    b = O.min_preload_batch(rover, 0.8, drive_rule=rule, step_height=H, on_invalid="mask")
    for i, h in enumerate(H):
        try:
            M = O.min_preload(rover, 0.8, drive_rule=rule, step_height=float(h))
        except ValueError as exc:
            assert not b.valid[i] and b.error(i) == str(exc)
            continue
        assert M == pytest.approx(b.preload[i], rel=1e-12, abs=1e-15)

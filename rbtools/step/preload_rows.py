"""What the minimum preload's rows need besides the generated kernels
(derive/functions/preload.py, where the drive rules are written): the checks'
tolerance (:func:`rtol`, :func:`weight_scale`), the flat-ground loads
(:func:`flat_loads_map`), the error codes (:data:`CODES`, from the manifest) and the
message of a row's error (:func:`message`).

Units: SI (N, m, N*m).
"""

from __future__ import annotations

import functools

import numpy as np

from rbtools.kernels.artifacts import manifest
from rbtools.kernels.runtime import evaluate_rows
from rbtools.pose import WHEELS
from rbtools.rover import Rover

#: the kernel whose manifest entry gives the codes and the tolerance (every preload
#: kernel's entry holds the same)
_ENTRY = "min_preload_zero_A_bogie_forward"


@functools.cache
def rtol() -> float:
    """The sign checks' tolerance relative to the rover's weight (derive/functions/preload.py
    ``_PRELOAD_RTOL``, from the generated kernels' manifest): a force passes to
    ``rtol() W``, W the half-rover weight, so no answer depends on units or size."""
    return float(manifest()["functions"][_ENTRY]["rtol"])


@functools.cache
def codes() -> dict[str, int]:
    """The error code of each check by name (derive/functions/preload.py
    ``PRELOAD_CODES``, from the manifest): 0 ok, ..., in the order the checks run; -1 is
    a row without a phase."""
    return {n: k for k, n in enumerate(manifest()["functions"][_ENTRY]["codes"])}


def weight_scale(wl) -> float:
    """``|W_b| + 3 |W_w|`` (N) of the loads ``wl = (W_b, W_w, e)``: the force scale."""
    return abs(float(wl[0])) + 3 * abs(float(wl[1]))


@functools.lru_cache(maxsize=256)
def flat_loads_map(rover: Rover, wl: tuple) -> tuple[np.ndarray, np.ndarray]:
    """Flat-ground vertical reactions ``R = fc + fs M_k0`` (N, N per N*m): on flat ground
    ``psi = psi0`` and the spring moment is the preload (generated
    ``reactions_rows_contact`` at M_k0 = 0 and at a moment of the rover's size, W r, so
    that the difference keeps its digits whatever the units)."""
    Ms = (weight_scale(wl) or 1.0) * float(rover.r)
    out = []
    for M in (0.0, Ms):
        shared = {"geom": np.array(rover.geometry), "loads": np.array(wl),
                  "spring": np.array([M, 0.0, 0.0])}  # fmt: skip
        rows = {"h": np.zeros((1, 3)), "alpha": np.zeros((1, 3))}
        out.append(evaluate_rows("reactions_rows_contact", shared, rows, 1)["Z"][0])
    fc, fs = out[0], (out[1] - out[0]) / Ms
    fc.setflags(write=False)
    fs.setflags(write=False)
    return fc, fs


def message(code, i, drivers, x, q, fl, slope, rule, wheel, fg, cA, tol) -> str:
    """The error of row ``i`` (its ``code``, :func:`codes`) in words: the check that
    failed and its value at the row's solution ``x = (M_k0, F_1, F_2)`` (forces ``q``,
    flat loads ``fl``, N; ``slope`` N per N*m) under drive rule ``rule``, wheel
    ``wheel`` pressed, ``drivers`` the wheels on the ground, ``fg`` the frictions, ``cA``
    the cohesion force and ``tol`` the checks' tolerance (N)."""
    W = WHEELS
    K = codes()
    M = float(x[i, 0])
    where = f"the preload needed (M_k0 = {1000 * M:.4g} N*mm, drive_rule={rule!r})"
    never = "under this drive rule no preload makes the step climbable"
    c = int(code[i])
    if c == K["slope"]:
        return (
            f"drive_rule={rule!r}: more preload does not relieve wheel {wheel} "
            f"(Eq. 10 margin slope {float(slope[i]):.4g} N per N*m <= 0), so no minimum "
            "preload exists"
        )
    if c == K["no_eq"]:
        return (
            f"drive_rule={rule!r}: Eq. 10 cannot be made an equality by the preload "
            f"for wheel {wheel} (singular system, or the other wheel's grip fails first)"
        )
    if c == K["no_lp"]:
        return (
            f"drive_rule='best': no preload and drives 0 <= F_i <= T_max satisfy Eq. 10 for "
            f"wheel {wheel} with every wheel loaded"
        )
    if c == K["lift"]:
        k = int(np.argmin(fl[i]))  # the least loaded wheel: the one lifted
        return (
            f"{where} lifts wheel {W[k]} off flat ground before the step "
            f"(R_{W[k]}Z = {fl[i, k]:.4g} N < 0): {never}"
        )
    # the driver that fails the check the code names most (each check's value, >= 0 ok)
    value = {
        K["neg_drive"]: lambda k, d: float(x[i, 1 + k]),
        K["unloads"]: lambda k, d: float(q[i, d]),
        K["slips"]: lambda k, d: cA + float(fg[i]) * q[i, d] - float(x[i, 1 + k]),
    }.get(c)
    if value is not None:
        fails = [k for k in range(len(drivers)) if not value(k, drivers[k]) >= -tol]
        k = fails[0] if fails else min(range(len(drivers)), key=lambda k: value(k, drivers[k]))
        d, F = drivers[k], float(x[i, 1 + k])
        if c == K["neg_drive"]:
            return f"{where} needs a negative drive F_{W[d]} = {F:.4g} N on the ground: {never}"
        if c == K["unloads"]:
            return (
                f"{where} unloads wheel {W[d]} in the pressed pose (N_{W[d]} = {q[i, d]:.4g} N "
                f"< 0): {never}"
            )
        lim = cA + float(fg[i]) * q[i, d]
        return (
            f"{where}: wheel {W[d]} slips first, its drive F_{W[d]} = {F:.4g} N "
            f"exceeds its grip limit {lim:.4g} N in the pressed pose (Eq. 11): {never}"
        )
    if c == K["not_pressed"]:
        return (
            f"{where}: wheel {wheel} is not pressed against the face (push "
            f"{q[i, WHEELS.index(wheel)]:.4g} N <= 0)"
        )
    return f"{where}: the face would have to pull wheel {wheel} down ({q[i, 3]:.4g} N)"

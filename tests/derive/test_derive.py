"""The symbolic derivation itself: printed Eqs. 6, 7, 12, 13, 15, 16 as special cases."""

import numpy as np
import sympy as sp

from derive import kinematics as K
from derive import statics as S


def test_eq6_coefficients_belong_to_theta1_not_theta2():
    """Eq. (4) is A sin(theta1) + B cos(theta1) + C with the printed Eq. (6) coefficients;
    the paper labels the unknown theta_2 (erratum E1)."""
    lhs = sp.expand_trig(K.loop_eq4)
    rhs = sp.expand_trig(K.eq6_A * sp.sin(K.theta1) + K.eq6_B * sp.cos(K.theta1) + K.eq6_C)
    assert sp.simplify(lhs - rhs) == 0
    t2 = sp.Symbol("theta2", real=True)
    as_theta2 = K.eq6_A * sp.sin(t2) + K.eq6_B * sp.cos(t2) + K.eq6_C
    sub = sp.expand_trig(K.loop_eq4.subs(K.theta1, t2 - K.gamma))
    vals = {
        K.L1: 0.0725,
        K.L2: 0.06,
        K.gamma: 1.3,
        K.h1: 0.0,
        K.h2: 0.01,
        K.r: 0.03,
        K.alpha1: 0.1,
        K.alpha2: -0.1,
        t2: 2.0,
    }
    assert abs(float((sub - as_theta2).subs(vals))) > 1e-3


def test_eq7_is_eq5_in_theta3():
    t2 = sp.Symbol("theta2", real=True)
    t3 = sp.Symbol("theta3", real=True)
    eq5 = K.loop_eq5.subs(K.theta1, t2 - K.gamma).subs(K.theta4, t3 - K.beta)
    eq7 = K.eq7_A * sp.sin(t3) + K.eq7_B * sp.cos(t3) + K.eq7_C
    assert sp.simplify(sp.expand_trig(-eq5 - eq7)) == 0


def _flat_numbers():
    g = {
        K.L1: 0.0725,
        K.L2: 0.0725,
        K.L3: 0.12646,
        K.L4: 0.05623,
        K.r: 0.033,
        K.gamma: sp.pi / 2,
        K.beta: 2 * sp.pi / 3,
    }
    flat = {K.h1: 0, K.h2: 0, K.h3: 0, K.alpha1: 0, K.alpha2: 0, K.alpha3: 0}
    t1 = float(K.theta1_upper.subs(g).subs(flat))
    t4 = float(K.theta4_upper.subs(g).subs(flat))
    return g, t1, t4


def _pressed_A_numeric(W, FB, FC, Mk):
    g, t1, t4 = _flat_numbers()
    sol = S.pressed(0)
    vals = {
        **g,
        S.theta1: t1,
        S.theta4: t4,
        S.a_A: -sp.pi / 2,
        S.a_B: 0,
        S.a_C: 0,
        S.W_b: W,
        S.W_w: 0,
        S.e: 0,
        S.M_k: Mk,
        S.lam: 1,
        S.T_B: FB,
        S.T_C: FC,
    }
    N_A, N_B, N_C, T_A = (float(s.subs(vals)) for s in sol)
    return N_A, N_B, N_C, T_A, g, t1


def test_eqs_12_13_15_16_are_the_general_model_with_A_against_the_step():
    """Wheel A pressed against a vertical face of height r, whole weight at D (Section 4):
    the general model reproduces Eq. 12 (rocker), Eq. 13 (bogie), Eq. 15 (spring terms)
    and Eq. 16 (their sum).  Exactly with the true lever arms; within 0.3 % with the
    paper's rounding (D above B, so (D-E)_x = L/3 and (B-A)_x = 2L/3)."""
    W, FB, FC, Mk = 6.435, 0.07, 0.9, 0.004
    N_A, N_B, N_C, T_A, g, t1 = _pressed_A_numeric(W, FB, FC, Mk)
    r = float(g[K.r])
    A, B, C, D, E = (
        np.array([float(c) for c in P.subs({**g, K.h1: 0, K.alpha1: 0})])
        for P in K.points(t1, _flat_numbers()[2])
    )
    L, h = C[0] - E[0], E[1] - A[1]
    assert abs(L - 0.15375) < 5e-5 and abs(h - 0.05127) < 5e-5  # Section 4 numbers
    dDE, dAE, dAB = D[0] - E[0], E[0] - A[0], B[0] - A[0]

    def paper(dDE, dAE, dAB):
        R_CZ = W * dDE / L + FC * (h + r) / L - Mk / L  # Eq. 12 + Eq. 15
        R_EZ = W - R_CZ  # Eq. 12
        R_BZ = (R_EZ * (dAE + r) + FB * r - FC * h + Mk) / (dAB + r)  # Eq. 13 + Eq. 15
        return R_CZ, R_BZ, R_EZ - R_BZ  # R_AZ = R_EZ - R_BZ (Eq. 13, Eq. 16 line 1)

    R_CZ, R_BZ, R_AZ = paper(dDE, dAE, dAB)
    assert abs(N_C - R_CZ) < 1e-12 and abs(N_B - R_BZ) < 1e-12 and abs(T_A - R_AZ) < 1e-12
    assert abs(N_A - (FB + FC)) < 1e-12  # R_AX = F_B + F_C (Eq. 13)
    # the printed forms, with the paper's L/3 and 2L/3 and the Eq. 15 coefficients
    R_CZ16 = W / 3 + FC * (h + r) / L - Mk / L
    R_EZ12 = 2 * W / 3 - FC * (h + r) / L
    R_BZ16 = (R_EZ12 * (L / 3 + r) + FB * r - FC * h) / (2 * L / 3 + r) + Mk / L * (
        4 * L + 3 * r
    ) / (2 * L + 3 * r)
    R_AZ16 = (
        R_EZ12
        - (R_EZ12 * (L / 3 + r) + FB * r - FC * h) / (2 * L / 3 + r)
        - 2 * Mk / (2 * L + 3 * r)
    )
    for ours, printed in ((N_C, R_CZ16), (N_B, R_BZ16), (T_A, R_AZ16)):
        assert abs(ours - printed) < 3e-3 * W


def test_eq15_spring_terms_exactly_linear_in_preload():
    """Eq. 15: each reaction changes linearly with M_k0 by the printed coefficient."""
    base = _pressed_A_numeric(6.4, 0.1, 0.5, 0.0)
    sprung = _pressed_A_numeric(6.4, 0.1, 0.5, 0.01)
    g, t1 = base[4], base[5]
    r = float(g[K.r])
    A, B, C, D, E = K.points(t1, _flat_numbers()[2])
    L = float((C[0] - E[0]).subs({**g, K.h1: 0, K.alpha1: 0}))
    dC, dB, dA = (sprung[2] - base[2]), (sprung[1] - base[1]), (sprung[3] - base[3])
    assert abs(dC - (-0.01 / L)) < 1e-4 * 0.01 / L * 100
    assert abs(dB - 0.01 / L * (4 * L + 3 * r) / (2 * L + 3 * r)) < 2e-3 * 0.01 / L
    assert abs(dA - (-2 * 0.01 / (2 * L + 3 * r))) < 2e-3 * 0.01 / L

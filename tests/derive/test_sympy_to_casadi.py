"""The strict SymPy -> CasADi converter, checked against lambdify('numpy')."""

import casadi as ca
import numpy as np
import pytest
import sympy as sp

from derive.sympy_to_casadi import UnsupportedExpression, cse_to_casadi, to_casadi

x, y, z = sp.symbols("x y z", real=True)
EXPRS = [
    sp.sin(x) * sp.cos(y) + sp.tan(z / 3),
    sp.asin(x / 2) + sp.acos(y / 3) + sp.atan(z),
    sp.atan2(y, x) - sp.sqrt(x**2 + y**2 + 1),
    sp.exp(-x) * sp.log(1 + y**2) + sp.Abs(z) ** 3,
    (x + y) ** -2 + 1 / (1 + z**2) + x ** sp.Rational(3, 2) * 0 + sp.pi * sp.E,
    sp.Min(x, y) + sp.Max(y, z) + sp.sign(z),
    sp.Piecewise((x, x > y), (y, True)),
    sp.sinh(x) + sp.cosh(y) + sp.tanh(z) + (y**2 + 1) ** (-sp.S.Half),
]


@pytest.mark.parametrize("expr", EXPRS, ids=range(len(EXPRS)))
def test_matches_lambdify_numpy(expr):
    X = ca.SX.sym("X", 3)
    out = to_casadi(expr, {x: X[0], y: X[1], z: X[2]})
    f = ca.Function("f", [X], [out])
    ref = sp.lambdify((x, y, z), expr, "numpy")
    rng = np.random.default_rng(0)
    for _ in range(50):
        v = rng.uniform(-0.9, 0.9, 3)
        assert float(f(v)) == pytest.approx(float(ref(*v)), rel=1e-12, abs=1e-12)


def test_cse_path_matches():
    exprs = [sp.sin(x + y) ** 2 + sp.cos(x + y), sp.sin(x + y) * z]
    X = ca.SX.sym("X", 3)
    outs = cse_to_casadi(exprs, {x: X[0], y: X[1], z: X[2]})
    f = ca.Function("f", [X], [ca.vertcat(*outs)])
    v = np.array([0.3, -0.2, 1.7])
    ref = [float(sp.lambdify((x, y, z), e, "numpy")(*v)) for e in exprs]
    np.testing.assert_allclose(np.asarray(f(v)).ravel(), ref, rtol=1e-14)


def test_rejects_unknown_function():
    with pytest.raises(UnsupportedExpression, match="gamma"):
        to_casadi(sp.gamma(x), {x: ca.SX.sym("x")})


def test_rejects_unmapped_symbol():
    with pytest.raises(UnsupportedExpression, match="free symbol"):
        to_casadi(x + y, {x: ca.SX.sym("x")})


def test_rejects_non_finite_constant():
    with pytest.raises(UnsupportedExpression):
        to_casadi(x + sp.oo, {x: ca.SX.sym("x")})

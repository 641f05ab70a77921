"""A strict SymPy -> CasADi expression converter.

It walks the SymPy expression tree and maps an explicit whitelist of node types onto
CasADi operations; anything else raises ``UnsupportedExpression``.  It deliberately does
not go through ``sympy.lambdify``: with the ``math`` module, ``float()`` of a CasADi SX
returns NaN silently in casadi 3.8, so a lambdified function quietly becomes a NaN
constant.  Shared sub-trees are converted once (memoised on the SymPy node).
"""

from __future__ import annotations

import operator
from collections.abc import Mapping

import casadi as ca
import sympy as sp


class UnsupportedExpression(TypeError):
    """A SymPy node outside the converter's whitelist."""


_UNARY = {
    sp.sin: ca.sin,
    sp.cos: ca.cos,
    sp.tan: ca.tan,
    sp.asin: ca.asin,
    sp.acos: ca.acos,
    sp.atan: ca.atan,
    sp.exp: ca.exp,
    sp.log: ca.log,
    sp.sinh: ca.sinh,
    sp.cosh: ca.cosh,
    sp.tanh: ca.tanh,
    sp.Abs: ca.fabs,
    sp.sign: ca.sign,
}


def to_casadi(expr: sp.Expr, symbols: Mapping[sp.Symbol, ca.SX], _memo=None) -> ca.SX:
    """Convert ``expr`` to a CasADi SX expression.

    Parameters
    ----------
    expr : sympy expression
    symbols : mapping from every free SymPy symbol of ``expr`` to a CasADi SX scalar

    Raises
    ------
    UnsupportedExpression
        for a node type or function outside the whitelist, or a free symbol not mapped.
    """
    memo = {} if _memo is None else _memo
    if expr in memo:
        return memo[expr]
    out = _convert(sp.sympify(expr), symbols, memo)
    memo[expr] = out
    return out


def _convert(x, symbols, memo):
    rec = lambda y: to_casadi(y, symbols, memo)  # noqa: E731
    atom = _atom(x, symbols)
    if atom is not None:
        return atom
    for kind, convert in _COMPOUND:
        if isinstance(x, kind):
            return convert(x, rec)
    func = getattr(x, "func", None)
    if func in _UNARY and len(x.args) == 1:
        return _UNARY[func](rec(x.args[0]))
    raise UnsupportedExpression(f"no CasADi mapping for {type(x).__name__}: {x}")


def _atom(x, symbols):
    """A symbol or a constant as CasADi, None for any other node."""
    if isinstance(x, sp.Symbol):
        if x not in symbols:
            raise UnsupportedExpression(f"free symbol {x!r} has no CasADi counterpart")
        return symbols[x]
    if x is sp.pi:
        return ca.SX(float(sp.pi.evalf(20)))
    if x is sp.E:
        return ca.SX(float(sp.E.evalf(20)))
    if isinstance(x, (sp.Integer, sp.Rational, sp.Float)):
        return ca.SX(float(x))
    if x in (sp.S.NaN, sp.S.Infinity, sp.S.NegativeInfinity, sp.S.ComplexInfinity):
        raise UnsupportedExpression(f"non-finite constant {x!r}")
    return None


def _fold(op):
    """The conversion of an n-ary node: ``op`` applied left to right over its args."""

    def convert(x, rec):
        vals = [rec(a) for a in x.args]
        out = vals[0]
        for v in vals[1:]:
            out = op(out, v)
        return out

    return convert


def _pow(x, rec):
    base, ex = x.args
    b = rec(base)
    if ex == sp.S.Half:
        return ca.sqrt(b)
    if ex == -sp.S.Half:
        return 1 / ca.sqrt(b)
    if isinstance(ex, sp.Integer):
        n = int(ex)
        if n == -1:
            return 1 / b
        if n == 2:
            return b * b
        return ca.power(b, n) if n > 0 else 1 / ca.power(b, -n)
    return ca.power(b, rec(ex))


def _atan2(x, rec):
    return ca.atan2(rec(x.args[0]), rec(x.args[1]))


def _piecewise(x, rec):
    *pieces, (last_val, last_cond) = x.args
    if last_cond is not sp.true:
        raise UnsupportedExpression("Piecewise without an otherwise branch")
    out = rec(last_val)
    for val, cond in reversed(pieces):
        out = ca.if_else(_condition(cond, rec), rec(val), out)
    return out


def _condition(c, rec):
    ops = {
        sp.StrictLessThan: lambda a, b: a < b,
        sp.LessThan: lambda a, b: a <= b,
        sp.StrictGreaterThan: lambda a, b: a > b,
        sp.GreaterThan: lambda a, b: a >= b,
    }
    for kind, op in ops.items():
        if isinstance(c, kind):
            return op(rec(c.lhs), rec(c.rhs))
    raise UnsupportedExpression(f"no CasADi mapping for condition {c}")


#: the compound nodes, in the order they are tried, and their conversions
_COMPOUND = (
    (sp.Add, _fold(operator.add)),
    (sp.Mul, _fold(operator.mul)),
    (sp.Pow, _pow),
    (sp.atan2, _atan2),
    (sp.Min, _fold(ca.fmin)),
    (sp.Max, _fold(ca.fmax)),
    (sp.Piecewise, _piecewise),
)


def cse_to_casadi(exprs, symbols: Mapping[sp.Symbol, ca.SX]) -> list[ca.SX]:
    """Common-subexpression-eliminate ``exprs`` with SymPy, then convert each part."""
    replacements, reduced = sp.cse(list(exprs), optimizations="basic")
    env = dict(symbols)
    memo: dict = {}
    for sym, sub in replacements:
        env[sym] = to_casadi(sub, env, memo)
    return [to_casadi(e, env, memo) for e in reduced]

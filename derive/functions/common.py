"""What every builder of :mod:`derive.functions` uses: a CasADi function from SymPy
expressions (with its manifest entry), the status bits of the row kernels, and the
split of a row kernel into its shared-input-only part and the rest (:func:`hoist`)."""

from __future__ import annotations

import math

import casadi as ca

from derive.sympy_to_casadi import cse_to_casadi


def _sx_inputs(groups: dict[str, tuple]):
    """One SX vector per named input group, and the SymPy->SX symbol map."""
    mapping, args = {}, []
    for name, syms in groups.items():
        v = ca.SX.sym(name, len(syms))
        args.append(v)
        for i, s in enumerate(syms):
            mapping[s] = v[i]
    return args, mapping


def function(name, groups, outputs: dict[str, list], doc: str) -> tuple[ca.Function, dict]:
    """The CasADi function ``name`` of the SymPy ``outputs`` ({name: expressions}, one
    output each) in the input ``groups`` ({name: symbols}, one input each), through one
    common-subexpression elimination, and its manifest entry (``doc``, the inputs' symbols,
    the outputs' sizes)."""
    args, mapping = _sx_inputs(groups)
    flat = [e for exprs in outputs.values() for e in exprs]
    sx = cse_to_casadi(flat, mapping)
    outs, i = [], 0
    for exprs in outputs.values():
        outs.append(ca.vertcat(*sx[i : i + len(exprs)]))
        i += len(exprs)
    f = ca.Function(name, args, outs, list(groups), list(outputs))
    meta = {
        "doc": doc,
        "inputs": {k: [str(s) for s in v] for k, v in groups.items()},
        "outputs": {k: len(v) for k, v in outputs.items()},
    }
    return f, meta


#: status bits of a row (a float holding a sum of these; 0 = valid), by name
STATUS_BITS = {
    "ab_unreachable": 1,  # A-B unreachable (|s4| > 1, Eq. 6)
    "c_unreachable": 2,  # C unreachable (|s5| > 1, Eq. 7)
    "alpha_range": 4,  # alpha out of [-pi/2, pi/2]
    "lift_A": 8,  # A lifts off (Z_A < 0)
    "lift_B": 16,  # B lifts off (Z_B < 0)
    "lift_C": 32,  # C lifts off (Z_C < 0)
    "not_on_top": 64,  # a wheel said to be on top is not past the edge (Eq. 20)
    "singular": 128,  # the pressed-wheel equilibrium has no unique solution
    "no_flat_pose": 256,  # k != 0 but the flat pose (the spring's reference psi0) fails
}


def flag(cond_ok) -> ca.SX:
    """1 where ``cond_ok`` is false (NaN compares false, so NaN is flagged), else 0."""
    return ca.if_else(cond_ok, 0.0, 1.0)


def finite(x) -> ca.SX:
    """1 where every entry of ``x`` is finite (NaN compares false), else 0."""
    ok = ca.SX(1.0)
    for i in range(x.numel()):
        ok = ok * ca.if_else(ca.fabs(x[i]) < math.inf, 1.0, 0.0)
    return ok


def hoist(name: str, f: ca.Function, meta: dict):
    """Row kernel ``name`` (``f``, its manifest entry ``meta``) split in two with
    ``casadi.extract_parametric``: the parts that depend only on the shared inputs
    (geometry, loads, spring: the same for every row) become ``<name>_consts(shared) ->
    c``, evaluated once per batch, and the row kernel takes ``c`` as an extra (shared)
    first input.  Returns ``((rows, meta), (consts, meta))``."""
    rows = meta["row_inputs"]
    syms = [ca.SX.sym(f.name_in(i), f.sparsity_in(i)) for i in range(f.n_in())]
    shared = [i for i in range(f.n_in()) if f.name_in(i) not in rows]
    expr, symbols, parametric = ca.extract_parametric(f.call(syms), [syms[i] for i in shared])
    c = ca.vertcat(*symbols)
    if c.numel() == 0:
        raise RuntimeError(f"{name}: nothing to hoist")
    shared_names = [f.name_in(i) for i in shared]
    consts = ca.Function(
        f"{name}_consts", [syms[i] for i in shared], [ca.vertcat(*parametric)],
        shared_names, ["c"],
    )  # fmt: skip
    rows_f = ca.Function(name, [c, *syms], ca.cse(expr), ["c", *f.name_in()], f.name_out())
    meta = dict(meta)
    meta["doc"] += f" Its shared-input-only parts are hoisted into c = `{name}_consts`."
    meta["inputs"] = {"c": int(c.numel()), **meta["inputs"]}
    meta["consts"] = f"{name}_consts"
    cmeta = {
        "doc": f"The parts of `{name}` that depend only on its shared inputs "
        "(casadi.extract_parametric), its input c.",
        "inputs": {n: meta["inputs"][n] for n in shared_names},
        "outputs": {"c": int(c.numel())},
    }
    return (rows_f, meta), (consts, cmeta)

"""``make derive``: turn the SymPy derivations into serialized CasADi functions.

Writes ``generated/<name>.casadi`` (``casadi.Function.save``) for every function in
``BUILDERS``, ``generated/kernels.c`` (CasADi C code of the same functions, reloaded from
the saved files, plus chunked ``Function.map`` versions of the row kernels for batch
evaluation), ``generated/manifest.json`` (SHA-256 of the derivation sources, of each
artifact, and the library versions) and ``generated/README.md``.  When a C compiler is
present it also compiles ``kernels.c`` into the runtime's cache
(``rbtools._generated.compile_c``), so the first use does not have to.  Run as
``python -m derive.export [--out DIR] [--no-compile]``.
"""

from __future__ import annotations

import argparse
import functools
import hashlib
import json
import platform
import sys
from pathlib import Path

import casadi as ca
import sympy as sp

from derive import kinematics as K
from derive import statics as S
from derive.sympy_to_casadi import cse_to_casadi

ROOT = Path(__file__).resolve().parent.parent
DERIVE_DIR = ROOT / "derive"
DEFAULT_OUT = ROOT / "generated"


def source_hash(derive_dir: Path = DERIVE_DIR) -> tuple[str, dict[str, str]]:
    """SHA-256 over the derivation sources (``derive/*.py``, sorted by name)."""
    files = {}
    total = hashlib.sha256()
    for p in sorted(derive_dir.glob("*.py")):
        digest = hashlib.sha256(p.read_bytes()).hexdigest()
        files[p.name] = digest
        total.update(p.name.encode() + b"\0" + digest.encode() + b"\n")
    return total.hexdigest(), files


def _sx_inputs(groups: dict[str, tuple]):
    """One SX vector per named input group, and the SymPy->SX symbol map."""
    mapping, args = {}, []
    for name, syms in groups.items():
        v = ca.SX.sym(name, len(syms))
        args.append(v)
        for i, s in enumerate(syms):
            mapping[s] = v[i]
    return args, mapping


def _function(name, groups, outputs: dict[str, list], doc: str) -> tuple[ca.Function, dict]:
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


@functools.cache
def build_pose():
    A, B, C, D, E = K.points(K.theta1_upper, K.theta4_upper)
    pts = [c for P in (A, B, C, D, E) for c in P]
    return _function(
        "pose",
        {"geom": K.GEOMETRY, "h": K.HEIGHTS, "alpha": K.ALPHAS},
        {
            "theta": [K.theta1_upper, K.theta1_upper + K.gamma, K.theta3_upper, K.theta4_upper],
            "psi": [K.theta1_upper - K.theta4_upper],
            "s": [K.s4, K.s5],
            "points": pts,
            "theta_lower": [K.theta1_lower, K.theta4_lower],
        },
        "Loop closure, Eqs. 2-7, upper branch. theta=(theta1..theta4) rad; psi rad; "
        "s=(s4, s5) = -C/R of Eqs. 6 and 7 (|s|<=1 reachable); points = (x,z) of "
        "A,B,C,D,E in m with A's centre at x=0; theta_lower = (theta1, theta4) of the "
        "lower branches (theta4 with the upper theta1).",
    )


def _static_groups(with_lam=True, with_T=False):
    g = {"geom": K.GEOMETRY, "theta": (S.theta1, S.theta4), "angles": S.ANGLES}
    if with_lam:
        g["lam"] = (S.lam,)
    g["loads"] = S.LOADS
    g["M_k"] = (S.M_k,)
    if with_T:
        g["T"] = S.TANGENTIALS
    return g


@functools.cache
def build_vertical():
    return _function(
        "vertical",
        _static_groups(),
        {"Z": S.vertical_reactions()},
        "Vertical wheel reactions Z_A, Z_B, Z_C (N) for purely vertical wheel forces "
        "acting through centre - lam*r*n(angles); loads=(W_b, W_w, e) in N, N, m; "
        "M_k spring moment in N*m (Tables II-V, Fig. 10, Eq. 1).",
    )


@functools.cache
def build_pressed(wheel: int):
    letter = "ABC"[wheel]
    sol = [s.subs(S.lam, 1) for s in S.pressed(wheel)]
    return _function(
        f"pressed_{letter}",
        _static_groups(with_lam=False, with_T=True),
        {"N": sol[:3], "T_pressed": [sol[3]]},
        f"Wheel {letter} pressed against a step face (angles[{wheel}] = its contact "
        "normal angle, -pi/2 for a vertical face), the other wheels driving with "
        "tangential forces T (N; the pressed wheel's entry unused). Forces at the "
        "contact points. Returns normals N_A, N_B, N_C (N) and the pressed wheel's "
        "tangential force (N) (Eqs. 10-13, 15-19, 21).",
    )


def build_equilibrium():
    M, b = S.linear_system()
    return _function(
        "equilibrium",
        _static_groups(),
        {"M": [M[i, j] for j in range(6) for i in range(4)], "b": list(b)},
        "General equilibrium M x = b, x = (N_A, N_B, N_C, T_A, T_B, T_C) in N; M is "
        "4x6 stored column-major; rows: horizontal, vertical, bogie moment about E, "
        "rocker moment about E.",
    )


# -- row kernels: compositions of the functions above, for batch evaluation -------------
# status bits of a row (a float holding a sum of these; 0 = valid)
STATUS_BITS = {
    "A-B unreachable (|s4| > 1)": 1,
    "C unreachable (|s5| > 1)": 2,
    "alpha out of [-pi/2, pi/2]": 4,
    "A lifts off (Z_A < 0)": 8,
    "B lifts off (Z_B < 0)": 16,
    "C lifts off (Z_C < 0)": 32,
}


def _flag(cond_ok) -> ca.SX:
    """1 where ``cond_ok`` is false (NaN compares false, so NaN is flagged), else 0."""
    return ca.if_else(cond_ok, 0.0, 1.0)


def _pose_status(s, alpha) -> ca.SX:
    half_pi = float(sp.pi.evalf(20)) / 2
    ok_alpha = ca.logic_and(
        ca.logic_and(ca.fabs(alpha[0]) <= half_pi, ca.fabs(alpha[1]) <= half_pi),
        ca.fabs(alpha[2]) <= half_pi,
    )
    return _flag(ca.fabs(s[0]) <= 1.0) + 2 * _flag(ca.fabs(s[1]) <= 1.0) + 4 * _flag(ok_alpha)


def build_pose_rows():
    pose, _ = build_pose()
    geom, h, alpha = (ca.SX.sym(n, pose.size1_in(n)) for n in ("geom", "h", "alpha"))
    theta, psi, s, _pts, _lower = pose(geom, h, alpha)
    f = ca.Function(
        "pose_rows",
        [geom, h, alpha],
        [theta, psi, _pose_status(s, alpha)],
        ["geom", "h", "alpha"],
        ["theta", "psi", "status"],
    )
    meta = {
        "doc": "One row of a pose batch: `pose` (theta, psi) and a status (sum of "
        "STATUS_BITS 1, 2, 4 of derive/export.py; 0 = reachable, alpha in range; NaN or "
        "infinite input is flagged as unreachable).",
        "inputs": {"geom": [str(x) for x in K.GEOMETRY], "h": ["h1", "h2", "h3"],
                   "alpha": ["alpha1", "alpha2", "alpha3"]},
        "outputs": {"theta": 4, "psi": 1, "status": 1},
        "row_inputs": ["h", "alpha"],
    }  # fmt: skip
    return f, meta


def build_reactions_rows(line: str):
    """``line`` "centre" (lam = 0) or "contact" (lam = 1), fixed so that the terms it
    removes are not evaluated."""
    pose, _ = build_pose()
    vertical, _ = build_vertical()
    geom, h, alpha = (ca.SX.sym(n, pose.size1_in(n)) for n in ("geom", "h", "alpha"))
    lam, loads = {"centre": 0.0, "contact": 1.0}[line], ca.SX.sym("loads", 3)
    spring = ca.SX.sym("spring", 4)  # (M_k0, k, psi0, one_sided)
    theta, psi, s, _pts, _lower = pose(geom, h, alpha)
    Mk = spring[0] + spring[1] * (psi - spring[2])  # Eq. 14, as rbtools.spring_moment
    Mk = ca.if_else(spring[3] > 0, ca.fmax(Mk, 0.0), Mk)
    Z = vertical(geom, ca.vertcat(theta[0], theta[3]), alpha, lam, loads, Mk)
    status = _pose_status(s, alpha) + 8 * (Z[0] < 0) + 16 * (Z[1] < 0) + 32 * (Z[2] < 0)
    f = ca.Function(
        f"reactions_rows_{line}",
        [geom, h, alpha, loads, spring],
        [theta, psi, Mk, Z, status],
        ["geom", "h", "alpha", "loads", "spring"],
        ["theta", "psi", "M_k", "Z", "status"],
    )
    meta = {
        "doc": "One row of a reactions batch: `pose` then the spring moment (Eq. 14; "
        "spring = (M_k0 N*m, k N*m/rad, psi0 rad, one_sided 0/1)) then `vertical` with "
        f"angles = alpha and lam = {lam} (line {line!r}); status = sum of STATUS_BITS "
        "(lift-off: Z < 0).",
        "inputs": {"geom": [str(x) for x in K.GEOMETRY], "h": ["h1", "h2", "h3"],
                   "alpha": ["alpha1", "alpha2", "alpha3"],
                   "loads": ["W_b", "W_w", "e"], "spring": ["M_k0", "k", "psi0", "one_sided"]},
        "outputs": {"theta": 4, "psi": 1, "M_k": 1, "Z": 3, "status": 1},
        "row_inputs": ["h", "alpha"],
    }  # fmt: skip
    return f, meta


def build_step_rows(wheel: int):
    """One row of ``against_step``: the step pose (``pose`` with all alpha = 0), the
    spring moment, then ``pressed_<wheel>``."""
    letter = "ABC"[wheel]
    pose, _ = build_pose()
    pressed, _ = build_pressed(wheel)
    geom, h = ca.SX.sym("geom", 7), ca.SX.sym("h", 3)
    angles, M_k0 = ca.SX.sym("angles", 3), ca.SX.sym("M_k0")
    spring, loads, T = ca.SX.sym("spring", 3), ca.SX.sym("loads", 3), ca.SX.sym("T", 3)
    theta, psi, s, pts, _lower = pose(geom, h, ca.DM.zeros(3))
    Mk = M_k0 + spring[0] * (psi - spring[1])  # Eq. 14, as rbtools.spring_moment
    Mk = ca.if_else(spring[2] > 0, ca.fmax(Mk, 0.0), Mk)
    N, Tp = pressed(geom, ca.vertcat(theta[0], theta[3]), angles, loads, Mk, T)
    names_in = ["geom", "h", "angles", "M_k0", "spring", "loads", "T"]
    names_out = ["N", "T_pressed", "M_k", "psi", "s", "points"]
    f = ca.Function(
        f"step_rows_{letter}",
        [geom, h, angles, M_k0, spring, loads, T],
        [N, Tp, Mk, psi, s, pts],
        names_in,
        names_out,
    )
    meta = {
        "doc": f"One row of a batch of wheel {letter} against a step: `pose` on the "
        "contact heights h (alpha = 0), the spring moment M_k = M_k0 + k (psi - psi0) "
        "(spring = (k N*m/rad, psi0 rad, one_sided 0/1); clipped at 0 if one-sided), then "
        f"`pressed_{letter}`; s and points as `pose`.",
        "inputs": {n: int(f.nnz_in(i)) for i, n in enumerate(names_in)},
        "outputs": {n: int(f.nnz_out(i)) for i, n in enumerate(names_out)},
        "row_inputs": ["h", "angles", "M_k0", "T"],
    }
    return f, meta


ROW_KERNELS = {
    "pose_rows": build_pose_rows,
    "reactions_rows_centre": lambda: build_reactions_rows("centre"),
    "reactions_rows_contact": lambda: build_reactions_rows("contact"),
    "step_rows_A": lambda: build_step_rows(0),
    "step_rows_B": lambda: build_step_rows(1),
    "step_rows_C": lambda: build_step_rows(2),
}


@functools.cache
def hoisted(name: str):
    """Row kernel ``name`` split in two with ``casadi.extract_parametric``: the parts
    that depend only on the shared inputs (geometry, loads, spring: the same for every
    row) become ``<name>_consts(shared) -> c``, evaluated once per batch, and the row
    kernel takes ``c`` as an extra (shared) first input.  Returns
    ``((rows, meta), (consts, meta))``."""
    f, meta = ROW_KERNELS[name]()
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


BUILDERS = {
    "pose": build_pose,
    "vertical": build_vertical,
    "pressed_A": lambda: build_pressed(0),
    "pressed_B": lambda: build_pressed(1),
    "pressed_C": lambda: build_pressed(2),
    "equilibrium": build_equilibrium,
}
for _name in ROW_KERNELS:
    BUILDERS[_name] = functools.partial(lambda n: hoisted(n)[0], _name)
    BUILDERS[f"{_name}_consts"] = functools.partial(lambda n: hoisted(n)[1], _name)

# -- C code ----------------------------------------------------------------------------
C_FILE = "kernels.c"
#: rows per call of the mapped functions in kernels.c; a batch runs whole chunks of the
#: largest size, then of the next, then single rows (the scalar function)
CHUNKS = (4096, 128)


def mapped_name(name: str, n: int) -> str:
    """CasADi's own name of ``f.map(n, "serial")``."""
    return f"map{n}_{name}"


def mapped(f: ca.Function, row_inputs, n: int) -> ca.Function:
    """``f`` evaluated on ``n`` rows at once, every input widened to ``n`` columns (one
    column per row).  The shared inputs are not declared ``reduce_in``: CasADi would
    then copy them ``n`` times on every call (``repmat``) and copy the outputs through
    work vectors (so does any named map, an MX wrapper); the runtime passes them tiled
    ``n`` times once per batch instead, which measured about 15% faster.  ``row_inputs``
    only documents the rows."""
    del row_inputs
    m = f.map(n, "serial")
    assert m.name() == mapped_name(f.name(), n)
    return m


def write_c(out: Path, functions: dict[str, ca.Function], metas: dict[str, dict]) -> Path:
    """Generate ``kernels.c``: every function, and the chunked maps of the row kernels."""
    cg = ca.CodeGenerator(C_FILE, {"with_header": False})
    for name, f in functions.items():
        cg.add(f)
        rows = metas[name].get("row_inputs")
        if rows:
            for n in CHUNKS:
                cg.add(mapped(f, rows, n))
    code = cg.dump()
    path = out / C_FILE
    path.write_text(code)
    return path


README = """# generated/ — do not edit

Everything in this folder is written by `make derive` (`python -m derive.export`) from
the SymPy derivations in `derive/`. Edit `derive/` and run `make derive` instead.
`manifest.json` records the SHA-256 of the derivation sources and of every artifact and
the library versions; `tests/test_generated.py` fails when it is stale.

Functions (CasADi `Function.save` format; the same functions as C in `kernels.c`, with
chunked maps `map<n>_<name>` of the row kernels, compiled on first use into a cache
keyed by the hash of the C file when a compiler is present: see `rbtools.backend()`):
"""


def export(out: Path = DEFAULT_OUT) -> dict:
    out.mkdir(parents=True, exist_ok=True)
    src_hash, src_files = source_hash()
    manifest = {
        "generator": "derive/export.py",
        "source_hash": src_hash,
        "sources": src_files,
        "versions": {
            "python": platform.python_version(),
            "sympy": sp.__version__,
            "casadi": ca.__version__,
        },
        "functions": {},
    }
    lines = [README]
    loaded = {}
    for name, build in BUILDERS.items():
        f, meta = build()
        path = out / f"{name}.casadi"
        f.save(str(path))
        meta["file"] = path.name
        meta["sha256"] = hashlib.sha256(path.read_bytes()).hexdigest()
        manifest["functions"][name] = meta
        lines.append(f"- `{path.name}`: {meta['doc']}")
        loaded[name] = ca.Function.load(str(path))  # C from exactly what was saved
    cpath = write_c(out, loaded, manifest["functions"])
    manifest["c_code"] = {
        "file": cpath.name,
        "sha256": hashlib.sha256(cpath.read_bytes()).hexdigest(),
        "chunks": list(CHUNKS),
        "status_bits": STATUS_BITS,
    }
    lines.append(
        f"- `{cpath.name}`: C code (CasADi CodeGenerator) of all the functions above, and "
        f"`map<n>_<row kernel>` for n in {list(CHUNKS)}."
    )
    (out / "manifest.json").write_text(json.dumps(manifest, indent=2, sort_keys=True) + "\n")
    (out / "README.md").write_text("\n".join(lines) + "\n")
    # generated/ holds only what this run wrote: drop artifacts of functions since removed
    written = {m["file"] for m in manifest["functions"].values()}
    written |= {cpath.name, "manifest.json", "README.md"}
    for stale in out.iterdir():
        if stale.is_file() and stale.name not in written:
            stale.unlink()
    return manifest


def main(argv=None) -> int:
    ap = argparse.ArgumentParser(description=__doc__)
    ap.add_argument("--out", type=Path, default=DEFAULT_OUT)
    ap.add_argument(
        "--no-compile", action="store_true", help="do not compile kernels.c into the cache"
    )
    args = ap.parse_args(argv)
    m = export(args.out)
    print(f"wrote {len(m['functions'])} functions to {args.out} (sources {m['source_hash'][:12]})")
    if not args.no_compile and args.out.resolve() == DEFAULT_OUT.resolve():
        from rbtools import _generated

        cc = _generated.find_compiler()
        if cc is None:
            print("no C compiler found: the runtime will use the serialized functions")
        else:
            print(f"compiled {C_FILE} -> {_generated.compile_c(cc=cc)}")
    return 0


if __name__ == "__main__":
    sys.exit(main())

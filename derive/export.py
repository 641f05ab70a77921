"""``make derive``: turn the SymPy derivations into serialized CasADi functions.

Writes ``generated/<name>.casadi`` (``casadi.Function.save``) for every function in
``FUNCTIONS``, ``generated/manifest.json`` (SHA-256 of the derivation sources, of each
artifact, and the library versions) and ``generated/README.md``.  Run as
``python -m derive.export [--out DIR]``.
"""

from __future__ import annotations

import argparse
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


def build_vertical():
    return _function(
        "vertical",
        _static_groups(),
        {"Z": S.vertical_reactions()},
        "Vertical wheel reactions Z_A, Z_B, Z_C (N) for purely vertical wheel forces "
        "acting through centre - lam*r*n(angles); loads=(W_b, W_w, e) in N, N, m; "
        "M_k spring moment in N*m (Tables II-V, Fig. 10, Eq. 1).",
    )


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


BUILDERS = {
    "pose": build_pose,
    "vertical": build_vertical,
    "pressed_A": lambda: build_pressed(0),
    "pressed_B": lambda: build_pressed(1),
    "pressed_C": lambda: build_pressed(2),
    "equilibrium": build_equilibrium,
}

README = """# generated/ — do not edit

Everything in this folder is written by `make derive` (`python -m derive.export`) from
the SymPy derivations in `derive/`. Edit `derive/` and run `make derive` instead.
`manifest.json` records the SHA-256 of the derivation sources and of every artifact and
the library versions; `tests/test_generated.py` fails when it is stale.

Functions (CasADi `Function.save` format):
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
    for name, build in BUILDERS.items():
        f, meta = build()
        path = out / f"{name}.casadi"
        f.save(str(path))
        meta["file"] = path.name
        meta["sha256"] = hashlib.sha256(path.read_bytes()).hexdigest()
        manifest["functions"][name] = meta
        lines.append(f"- `{path.name}`: {meta['doc']}")
    (out / "manifest.json").write_text(json.dumps(manifest, indent=2, sort_keys=True) + "\n")
    (out / "README.md").write_text("\n".join(lines) + "\n")
    return manifest


def main(argv=None) -> int:
    ap = argparse.ArgumentParser(description=__doc__)
    ap.add_argument("--out", type=Path, default=DEFAULT_OUT)
    args = ap.parse_args(argv)
    m = export(args.out)
    print(f"wrote {len(m['functions'])} functions to {args.out} (sources {m['source_hash'][:12]})")
    return 0


if __name__ == "__main__":
    sys.exit(main())

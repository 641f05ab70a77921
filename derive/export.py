"""``make derive``: turn the SymPy derivations into serialized CasADi functions.

The functions are built by topic in :mod:`derive.functions`; this module collects them
(``BUILDERS``: the row kernels split in two by :func:`hoisted`) and writes
``generated/<name>.casadi`` (``casadi.Function.save``) for each, ``generated/kernels.c``
(CasADi C code of the same functions, reloaded from the saved files, plus chunked
``Function.map`` versions of the row kernels for batch evaluation),
``generated/kernels_simd.c`` (the row kernels as loops for the compiler to vectorise,
``derive/simd.py``), ``generated/manifest.json`` (SHA-256 of the derivation sources,
:func:`rbtools.kernels.freshness.source_hash`, of each artifact, and the library
versions) and ``generated/README.md``.  When a C compiler is present it also compiles
``kernels.c`` into the runtime's cache (``rbtools.kernels.compile.compile_c``), so the
first use does not have to.  Run as ``python -m derive.export [--out DIR] [--no-compile]``.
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

from derive import step as ST
from derive.functions.common import STATUS_BITS, hoist
from derive.functions.design import (
    build_design_flat,
    build_design_phase,
    build_design_phases,
    build_design_slope,
)
from derive.functions.full import (
    build_full_body,
    build_full_pose,
    build_full_statics,
    build_full_traction,
)
from derive.functions.pose import build_pose, build_pose_rows
from derive.functions.preload import (
    MAP_RULES,
    PRELOAD_RULES,
    build_min_preload,
    build_min_preload_map,
    build_min_preload_map_zero,
    build_min_preload_zero,
)
from derive.functions.statics import (
    build_equilibrium,
    build_pressed,
    build_reactions_rows,
    build_spring,
    build_vertical,
)
from derive.functions.step import (
    build_face_force,
    build_grip,
    build_h_max,
    build_step_contact,
    build_step_phase,
)
from derive.simd import soa_source
from rbtools.kernels.freshness import artifact_file, source_hash, tables_hash

ROOT = Path(__file__).resolve().parent.parent
DERIVE_DIR = ROOT / "derive"
DEFAULT_OUT = ROOT / "generated"


# -- the functions ---------------------------------------------------------------------------
#: the row kernels: compositions of the other functions, for batch evaluation
ROW_KERNELS = {
    "pose_rows": build_pose_rows,
    "reactions_rows_centre": lambda: build_reactions_rows("centre"),
    "reactions_rows_contact": lambda: build_reactions_rows("contact"),
}
for _dir, _order in ST.ORDER.items():
    for _w in _order:
        ROW_KERNELS[f"step_phase_{_w}_{_dir}"] = functools.partial(build_step_phase, _w, _dir)
        ROW_KERNELS[f"step_contact_{_w}_{_dir}"] = functools.partial(build_step_contact, _w, _dir)
    for _rule in PRELOAD_RULES:  # the first wheel against the step only
        ROW_KERNELS[f"min_preload_{_rule}_{_order[0]}_{_dir}"] = functools.partial(
            build_min_preload, _order[0], _dir, _rule
        )
    ROW_KERNELS[f"min_preload_zero_{_order[0]}_{_dir}"] = functools.partial(
        build_min_preload_zero, _order[0], _dir
    )
    for _rule in MAP_RULES:  # over a given affine map (the whole rover's too)
        ROW_KERNELS[f"min_preload_map_{_rule}_{_order[0]}_{_dir}"] = functools.partial(
            build_min_preload_map, _order[0], _dir, _rule
        )
    ROW_KERNELS[f"min_preload_map_zero_{_order[0]}_{_dir}"] = functools.partial(
        build_min_preload_map_zero, _order[0], _dir
    )


@functools.cache
def hoisted(name: str):
    """Row kernel ``name`` of :data:`ROW_KERNELS` split in two
    (:func:`derive.functions.common.hoist`), built once for both of its entries:
    ``((rows, meta), (consts, meta))``."""
    return hoist(name, *ROW_KERNELS[name]())


BUILDERS = {
    "pose": build_pose,
    "vertical": build_vertical,
    "pressed_A": lambda: build_pressed(0),
    "pressed_B": lambda: build_pressed(1),
    "pressed_C": lambda: build_pressed(2),
    "equilibrium": build_equilibrium,
    "spring_moment": build_spring,
    "h_max": build_h_max,
    "full_pose": build_full_pose,
    "full_statics": build_full_statics,
    "full_body": build_full_body,
    "full_traction": build_full_traction,
    **{f"grip_{w}": functools.partial(build_grip, w) for w in "ABC"},
    "face_force": build_face_force,
}
for _name in ROW_KERNELS:
    BUILDERS[_name] = functools.partial(lambda n: hoisted(n)[0], _name)
    BUILDERS[f"{_name}_consts"] = functools.partial(lambda n: hoisted(n)[1], _name)


def built(name: str) -> ca.Function:
    """The function ``name`` of :data:`BUILDERS` (for the builders that compose others)."""
    return BUILDERS[name]()[0]


#: the design kernels (one design per row: every input a row input), compositions of the
#: functions above
BUILDERS["design_flat"] = functools.partial(build_design_flat, built)
BUILDERS["design_slope"] = functools.partial(build_design_slope, built)
for _dir, _order in ST.ORDER.items():
    for _w in _order:
        BUILDERS[f"design_phase_{_w}_{_dir}"] = functools.partial(
            build_design_phase, _w, _dir, built
        )
    BUILDERS[f"design_phases_{_dir}"] = functools.partial(build_design_phases, _dir, built)

# -- C code ----------------------------------------------------------------------------
C_FILE = "kernels.c"
SIMD_FILE = "kernels_simd.c"
#: rows per call of the mapped functions in kernels.c; a batch runs whole chunks of the
#: largest size, then of the next, then single rows (the scalar function)
CHUNKS = (4096, 128)


def vectorised(name: str) -> bool:
    """Whether row kernel ``name`` goes into ``kernels_simd.c``: all but the preload map
    kernels (vertex enumerations, large, evaluated on few rows: the whole rover's, the
    signed rows, the "best" rule), which run as ``kernels.c``'s maps."""
    return not name.startswith("min_preload_map_")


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
the library versions; `tests/kernels/test_generated.py` fails when it is stale.

Functions (CasADi `Function.save` format; the same functions as C in `kernels.c`, with
chunked maps `map<n>_<name>` of the row kernels, compiled on first use into a cache
keyed by the hash of the C file when a compiler is present: see `rbtools.backend()`):
"""

TRUST = """
What is verified, and when (`rbtools.kernels.artifacts`, `rbtools.kernels.compile`,
`rbtools.kernels.freshness`; details in `docs/reliability.md`, "The generated-code chain"):

- `manifest.json` must parse (a truncated or invalid one is an error naming it), and
  its `functions`, `c_code` and `step` tables must hash to its `tables_sha256`, so an
  edit that keeps every entry consistent with its file (two entries swapped, file and
  hash together) is refused. Every `file` is a plain file name in this folder (no
  directory, no `..`, no absolute path).
- Each `.casadi` file is hash-checked when it is first loaded, and must hold the
  function its manifest key names, with the inputs and outputs (names and sizes) the
  manifest records.
- The C backend, once per process, hash-checks `kernels.c` and every `.casadi` file.
  A compiled library (`kernels-<key>.so` in the cache) has its SHA-256 recorded beside
  it (`.so.sha256`, written by atomic rename) as soon as the compiler has written it,
  and is loaded only when it hashes as recorded: a truncated, empty or replaced file is
  never opened. On its first load every function it exports, the scalar ones and each
  `map<n>_<row kernel>` on all n rows, must reproduce the serialized function on
  deterministic probe inputs to 1e-12 relative; the pass is recorded (`.so.checked`,
  with the library's hash, `tables_sha256`, the CasADi version and the checker's hash),
  so later processes only hash. A library that fails is recompiled into a new file,
  checked before it replaces the old one; when that is impossible or fails too, the
  serialized functions are used, with one WARNING (`RBTOOLS_BACKEND=c`: an error).
- `rbtools derive-check` (exit 1 when stale) and `tests/kernels/test_freshness.py` check the
  same without SymPy: every hash, `tables_sha256`, the file names and the function
  names; the command line reports a broken artifact in one line (exit 2).
"""


def export(out: Path = DEFAULT_OUT) -> dict:
    out.mkdir(parents=True, exist_ok=True)
    src_hash, src_files = source_hash(DERIVE_DIR)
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
    simd = {n: (loaded[n], m["row_inputs"]) for n, m in manifest["functions"].items()
            if m.get("row_inputs") and vectorised(n)}  # fmt: skip
    spath = out / SIMD_FILE
    spath.write_text(soa_source(simd))
    manifest["c_code"] = {
        "file": cpath.name,
        "sha256": hashlib.sha256(cpath.read_bytes()).hexdigest(),
        "chunks": list(CHUNKS),
        "status_bits": STATUS_BITS,
        "simd": {
            "file": spath.name,
            "sha256": hashlib.sha256(spath.read_bytes()).hexdigest(),
            "kernels": sorted(simd),
        },
    }
    manifest["step"] = {"order": ST.ORDER, "on_top": ST.ON_TOP, "sign": ST.DIRECTIONS}
    lines.append(
        f"- `{cpath.name}`: C code (CasADi CodeGenerator) of all the functions above, and "
        f"`map<n>_<row kernel>` for n in {list(CHUNKS)}."
    )
    lines.append(
        f"- `{spath.name}`: the row kernels as structure-of-arrays loops `<name>_soa` "
        "(derive/simd.py), for the compiler to vectorise."
    )
    lines.append(TRUST)
    for meta in [*manifest["functions"].values(), manifest["c_code"], manifest["c_code"]["simd"]]:
        artifact_file(out, meta["file"])  # a plain file name inside out/, as the runtime asks
    # the tables' hash, over what the runtime reads back (JSON: tuples become lists)
    manifest["tables_sha256"] = tables_hash(json.loads(json.dumps(manifest)))
    (out / "manifest.json").write_text(json.dumps(manifest, indent=2, sort_keys=True) + "\n")
    (out / "README.md").write_text("\n".join(lines) + "\n")
    # generated/ holds only what this run wrote: drop artifacts of functions since removed
    written = {m["file"] for m in manifest["functions"].values()}
    written |= {cpath.name, spath.name, "manifest.json", "README.md"}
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
        from rbtools.kernels.compile import compile_c, find_compiler

        cc = find_compiler()
        if cc is None:
            print("no C compiler found: the runtime will use the serialized functions")
        else:
            print(f"compiled {C_FILE} -> {compile_c(cc=cc)}")
    return 0


if __name__ == "__main__":
    sys.exit(main())

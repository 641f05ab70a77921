#!/usr/bin/env bash
# The wheel as a user gets it (issue 10): build it from a clean copy of the checkout,
# install it with the `dynamics` extra into a fresh virtual environment in a temporary
# directory outside the checkout, and run there
#   - the wheel's contents check (every runtime file, LICENSE, py.typed, one version),
#   - the README's Python example (output equal to the checkout's),
#   - every subcommand of `rbtools --help` with --json (output equal to the checkout's
#     where it is deterministic; simulate for a short time),
#   - `rbtools reproduce --out DIR` (stored MuJoCo results from the package; summary
#     counts equal to the checkout's, index.md identical apart from its header line),
#   - --rover honoured (rover) or refused (reproduce).
# The checkout's side runs in its own environment (.venv, `make setup`).
#
#   tests/wheel_smoke.sh           .ci/run calls it after `make test`
#   KEEP=1 tests/wheel_smoke.sh    keep the temporary directory (printed at the end)
#   PYTHON=python3.12 tests/wheel_smoke.sh   the interpreter of the fresh environment
set -euo pipefail

REPO="$(cd "$(dirname "$0")/.." && pwd)"
PYTHON="${PYTHON:-python3}"
WORK="$(mktemp -d "${TMPDIR:-/tmp}/rbtools-wheel.XXXXXX")"
cleanup() {
    if [ "${KEEP:-0}" = 1 ]; then echo "wheel smoke: kept $WORK"; else rm -rf "$WORK"; fi
}
trap cleanup EXIT

T0=$(date +%s)
stage() {  # stage NAME: say which stage starts, and when (seconds since the start)
    echo "wheel smoke: [+$(($(date +%s) - T0)) s] $1"
}
fail() {
    echo "wheel smoke: FAILED: $*" >&2
    exit 1
}

[ -x "$REPO/.venv/bin/python" ] || make -C "$REPO" setup
CHECKOUT_PY="$REPO/.venv/bin/python"

# -- build from a clean copy (setuptools reuses build/lib: files deleted from the tree,
#    e.g. artifacts `make derive` no longer writes, would stay in a wheel built in place)
stage "copy the checkout into $WORK/src"
mkdir -p "$WORK/src" "$WORK/dist" "$WORK/run" "$WORK/out"
tar -C "$REPO" \
    --exclude=./.git --exclude=./.venv --exclude=./build --exclude=./dist \
    --exclude='*.egg-info' --exclude=__pycache__ --exclude=./.pytest_cache \
    --exclude=./.ruff_cache --exclude=./.hypothesis --exclude=./.benchmarks \
    -cf - . | tar -C "$WORK/src" -xf -

stage "fresh virtual environment ($PYTHON)"
"$PYTHON" -m venv "$WORK/venv"
VPY="$WORK/venv/bin/python"
"$VPY" -m pip install --quiet --upgrade pip

stage "pip wheel"
"$VPY" -m pip wheel --quiet --no-deps -w "$WORK/dist" "$WORK/src"
WHEEL="$(ls "$WORK"/dist/rbtools-*.whl)"
echo "wheel smoke: built $(basename "$WHEEL") ($(du -k "$WHEEL" | cut -f1) kB)"

stage "wheel contents"
"$VPY" - "$WHEEL" "$WORK/src" <<'EOF'
import ast, json, sys, zipfile
from pathlib import Path

whl, src = zipfile.ZipFile(sys.argv[1]), Path(sys.argv[2])
names = set(whl.namelist())
bad = []
def need(name):
    if name not in names:
        bad.append(f"missing {name}")
manifest = json.loads((src / "generated/manifest.json").read_text())
def walk(node):  # every artifact the manifest lists (rbtools.kernels.freshness.manifest_artifacts)
    if isinstance(node, dict):
        if "file" in node:
            yield node["file"]
        for v in node.values():
            yield from walk(v)
    elif isinstance(node, list):
        for v in node:
            yield from walk(v)
# generated/: exactly the checkout's files (nothing stale, nothing missing)
want = {p.name for p in (src / "generated").iterdir() if p.is_file()}
have = {n.rsplit("/", 1)[1] for n in names if n.startswith("rbtools/_data/generated/")}
if want != have:
    bad.append(f"generated/ differs: missing {sorted(want - have)}, extra {sorted(have - want)}")
for f in ["manifest.json", "kernels.c", "README.md", *walk(manifest)]:
    need(f"rbtools/_data/generated/{f}")
for folder, pattern in [("rovers", "*.toml"), ("docs", "*.md"), ("studies", "*.py"),
                        ("reports/data", "dynamics_*.json")]:
    files = sorted((src / folder).glob(pattern))
    if not files:
        bad.append(f"no {folder}/{pattern} in the checkout")
    for p in files:
        need(f"rbtools/_data/{folder}/{p.name}")
need("rbtools/py.typed")
version = next(
    n.value.value for n in ast.parse((src / "rbtools/__init__.py").read_text()).body
    if isinstance(n, ast.Assign) and getattr(n.targets[0], "id", "") == "__version__"
)
info = f"rbtools-{version}.dist-info"
need(f"{info}/licenses/LICENSE")
meta = whl.read(f"{info}/METADATA").decode() if f"{info}/METADATA" in names else ""
if f"\nVersion: {version}\n" not in meta:
    bad.append(f"METADATA does not say Version: {version}")
if "\nLicense-Expression: MIT\n" not in meta:
    bad.append("METADATA does not say License-Expression: MIT")
if bad:
    sys.exit("wheel contents:\n  " + "\n  ".join(bad))
print(f"wheel smoke: {len(names)} files, version {version}, generated/ as in the checkout")
EOF

stage "pip install the wheel [dynamics]"
"$VPY" -m pip install --quiet "$WHEEL[dynamics]"

# -- from here on: outside the checkout, nothing of it on the path ---------------------
cd "$WORK/run"
unset PYTHONPATH
export RBTOOLS_CACHE_DIR="$WORK/cache" # the first use compiles the packaged kernels.c here
export MPLBACKEND=Agg
RB="$WORK/venv/bin/rbtools"

stage "installed package: location, data, backend, version"
"$VPY" - "$REPO" <<'EOF'
import importlib.metadata, os, sys
from pathlib import Path

import rbtools as rb
from rbtools import _resources
from rbtools.kernels import freshness
from rbtools.kernels.backends import backend_info
from rbtools.kernels.compile import find_compiler
from rbtools.files.rover import PAPER_ROVER_FILE

repo = Path(sys.argv[1]).resolve()
pkg = Path(rb.__file__).resolve().parent
assert repo not in pkg.parents, f"rbtools imported from the checkout: {pkg}"
assert not _resources.IN_CHECKOUT, "the installed package believes it runs from a checkout"
for name in _resources.FOLDERS:
    d = _resources.data_dir(name)
    assert d.is_dir() and pkg in d.parents, f"{name}: {d}"
assert freshness.GENERATED_DIR == _resources.data_dir("generated")
assert PAPER_ROVER_FILE.is_file() and pkg in PAPER_ROVER_FILE.parents, PAPER_ROVER_FILE
assert rb.__version__ == importlib.metadata.version("rbtools"), rb.__version__
rb.static_reactions(rb.Rover.paper(), rb.solve_pose(rb.Rover.paper(), h=(0, 0, 0.033)))
info = backend_info()
cache = Path(os.environ["RBTOOLS_CACHE_DIR"]).resolve()
if find_compiler():
    assert info.name == "c", info
    assert cache in Path(info.library).resolve().parents, info.library
print(f"wheel smoke: rbtools {rb.__version__} from {pkg}; backend {info.name} ({info.reason})")
EOF
[ "$("$RB" --version)" = "rbtools $("$VPY" -c 'import rbtools; print(rbtools.__version__)')" ] ||
    fail "rbtools --version"

stage "README Python example"
"$VPY" - "$REPO/README.md" >"$WORK/example.py" <<'EOF'
import sys
text = open(sys.argv[1]).read()
print(text.split("## Python in five lines", 1)[1].split("```python", 1)[1].split("```")[0])
EOF
"$VPY" "$WORK/example.py" >"$WORK/out/example.wheel"
"$CHECKOUT_PY" "$WORK/example.py" >"$WORK/out/example.checkout"
cat "$WORK/out/example.wheel"
cmp -s "$WORK/out/example.wheel" "$WORK/out/example.checkout" ||
    fail "README example: the wheel prints something else than the checkout"

# -- every subcommand with --json -------------------------------------------------------
# arguments per subcommand (a command not listed runs with --json alone); `compare`: the
# JSON must equal the checkout's (floats to 1e-12)
declare -A ARGS=(
    [rover]=""
    [pose]="--h-mm 0 0 33"
    [loads]="--slope-deg 20 --line contact"
    [climb]="--friction 0.8 --drive-n 0 0.5 0.5"
    [min-preload]="--friction 0.55"
    [optimise]="--friction 0.7 --max-disparity 0.3"
    [simulate]="--start front --preload-nmm 13.5 --duration-s 0.3 --quiet"
    [sweep]="--param L1=0.06,0.07 --metrics load_disparity min_friction"
    [design]="--out $WORK/out/design --variables L1 L3 --starts 1 --front-points 0 --sensitivity-n 0 --map-n 0"
)
COMPARE=" rover pose loads climb min-preload optimise "
COMMANDS="$("$VPY" -c '
import argparse
from rbtools.cli import build_parser
sub = next(a for a in build_parser()._actions if isinstance(a, argparse._SubParsersAction))
print(" ".join(sub.choices))')"
echo "wheel smoke: subcommands: $COMMANDS"

json_ok() {  # json_ok FILE [CHECKOUT_FILE]: parses; equal to the checkout's if given
    "$VPY" - "$@" <<'EOF'
import json, math, sys
a = json.load(open(sys.argv[1]))
if len(sys.argv) > 2:
    b = json.load(open(sys.argv[2]))
    def same(x, y, at="$"):
        if isinstance(x, float) or isinstance(y, float):
            ok = isinstance(x, (int, float)) and isinstance(y, (int, float)) and (
                x == y or (math.isnan(x) and math.isnan(y))
                or math.isclose(x, y, rel_tol=1e-12, abs_tol=1e-15))
            if not ok:
                sys.exit(f"{at}: wheel {x!r}, checkout {y!r}")
        elif isinstance(x, dict) and isinstance(y, dict):
            if x.keys() != y.keys():
                sys.exit(f"{at}: keys {sorted(x)} vs {sorted(y)}")
            for k in x:
                same(x[k], y[k], f"{at}.{k}")
        elif isinstance(x, list) and isinstance(y, list):
            if len(x) != len(y):
                sys.exit(f"{at}: {len(x)} items vs {len(y)}")
            for i, (u, v) in enumerate(zip(x, y)):
                same(u, v, f"{at}[{i}]")
        elif x != y:
            sys.exit(f"{at}: wheel {x!r}, checkout {y!r}")
    same(a, b)
EOF
}

for cmd in $COMMANDS; do
    case "$cmd" in
    reproduce) continue ;; # below, with --out
    derive-check)
        # the wheel has generated/ but not the derivation sources derive/*.py: one line,
        # exit status 2, no traceback
        stage "rbtools derive-check --json (installed without derive/)"
        rc=0
        "$RB" derive-check --json >"$WORK/out/derive-check.json" 2>"$WORK/out/derive-check.err" ||
            rc=$?
        [ "$rc" = 2 ] && grep -q "no derivation sources" "$WORK/out/derive-check.err" &&
            [ "$(wc -l <"$WORK/out/derive-check.err")" = 1 ] ||
            fail "derive-check: exit $rc, $(cat "$WORK/out/derive-check.err")"
        continue
        ;;
    esac
    # shellcheck disable=SC2086  # the arguments are words
    set -- ${ARGS[$cmd]-}
    stage "rbtools $cmd $* --json"
    "$RB" "$cmd" "$@" --json >"$WORK/out/$cmd.json" || fail "rbtools $cmd $* --json"
    if [[ "$COMPARE" == *" $cmd "* ]]; then
        "$CHECKOUT_PY" -m rbtools.cli "$cmd" "$@" --json >"$WORK/out/$cmd.checkout.json" ||
            fail "checkout: rbtools $cmd $* --json"
        json_ok "$WORK/out/$cmd.json" "$WORK/out/$cmd.checkout.json" ||
            fail "rbtools $cmd $* --json: the wheel's output differs from the checkout's"
    else
        json_ok "$WORK/out/$cmd.json" || fail "rbtools $cmd $* --json: not JSON"
    fi
done

# -- the whole rover's variants of loads and min-preload, on the packaged rover files -----
for args in "loads --full --h-mm 0 0 33 0 0 0" "min-preload --full --friction 0.55"; do
    # shellcheck disable=SC2086  # the arguments are words
    set -- $args
    stage "rbtools $* --json"
    "$RB" "$@" --json >"$WORK/out/full.json" || fail "rbtools $* --json"
    "$CHECKOUT_PY" -m rbtools.cli "$@" --json >"$WORK/out/full.checkout.json" ||
        fail "checkout: rbtools $* --json"
    json_ok "$WORK/out/full.json" "$WORK/out/full.checkout.json" ||
        fail "rbtools $* --json: the wheel's output differs from the checkout's"
done

# -- --rover honoured or refused ---------------------------------------------------------
stage "--rover honoured (rover) and refused (reproduce)"
SPRING_TOML="$("$VPY" -c 'from rbtools.files.rover import PAPER_ROVER_FILE as p; print(p.parent / "paper_spring.toml")')"
"$RB" rover --rover "$SPRING_TOML" --json >"$WORK/out/rover-spring.json"
"$VPY" - "$WORK/out/rover-spring.json" <<'EOF' || fail "rover --rover paper_spring.toml"
import json, sys
def preloads(node):  # every spring_preload* value, whatever the nesting and the unit
    if isinstance(node, dict):
        for k, v in node.items():
            if k.startswith("spring_preload") and isinstance(v, (int, float)):
                yield k, v
            yield from preloads(v)
found = dict(preloads(json.load(open(sys.argv[1]))))
want = {"spring_preload": 0.0135, "spring_preload_Nm": 0.0135, "spring_preload_Nmm": 13.5}
assert found and all(abs(v - want.get(k, v + 1)) < 1e-9 for k, v in found.items()), found
EOF
rc=0
"$RB" reproduce --rover "$SPRING_TOML" --out "$WORK/refused" 2>"$WORK/out/refused.err" || rc=$?
[ "$rc" = 2 ] && [ ! -e "$WORK/refused" ] ||
    fail "reproduce --rover: exit $rc, $(cat "$WORK/out/refused.err")"

# -- the report ------------------------------------------------------------------------------
stage "rbtools reproduce --out (wheel, outside the checkout)"
"$RB" reproduce --out "$WORK/report-wheel" --quiet | tee "$WORK/out/reproduce.wheel"
stage "rbtools reproduce --out (checkout)"
"$CHECKOUT_PY" -m rbtools.cli reproduce --out "$WORK/report-checkout" --quiet |
    tee "$WORK/out/reproduce.checkout"
counts() { sed -n 's/^wrote .* in [0-9.]* s: //p' "$1"; }
[ -n "$(counts "$WORK/out/reproduce.wheel")" ] || fail "reproduce printed no summary"
[ "$(counts "$WORK/out/reproduce.wheel")" = "$(counts "$WORK/out/reproduce.checkout")" ] ||
    fail "reproduce: summary counts differ from the checkout's"
grep -q "Scenarios (Figs. 28-32)" "$WORK/report-wheel/index.md" ||
    fail "reproduce: the stored MuJoCo results were not found in the package"
[ -s "$WORK/report-wheel/errata.html" ] && grep -Eq "<a id=.e20.>" "$WORK/report-wheel/errata.html" ||
    fail "reproduce: errata.html is empty (docs/errata.md not found in the package)"
ls "$WORK"/report-wheel/figures/dynamics_scenario_*.png >/dev/null ||
    fail "reproduce: no figures of the stored MuJoCo results"
diff <(sed 1,3d "$WORK/report-wheel/index.md") <(sed 1,3d "$WORK/report-checkout/index.md") \
    >"$WORK/out/index.diff" || fail "reproduce: index.md differs from the checkout's:
$(head -20 "$WORK/out/index.diff")"

echo "wheel smoke: OK in $(($(date +%s) - T0)) s"

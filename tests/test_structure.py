"""The shape of the package: a small public face, no import cycle, no reaching into
another module's private names."""

import ast
import subprocess
import sys
from pathlib import Path

import pytest

import rbtools

ROOT = Path(__file__).resolve().parent.parent
PACKAGE = ROOT / "rbtools"

#: what a designer calls; everything else is imported from its module
PUBLIC = {
    "Rover",
    "solve_pose",
    "static_reactions",
    "against_step",
    "min_preload",
    "min_preload_solution",
    "optimise_preload",
    "min_friction",
    "climbable_height",
    "optimise_design",
    "sweep",
    "simulate",
    "solve_pose_batch",
    "static_reactions_batch",
    "reactions_batch",
    "against_step_batch",
    "min_preload_batch",
    "FullRover",
    "full_pose",
    "full_static_reactions",
    "tip_over_angle",
    "full_min_preload",
    "full_optimise_preload",
    "full_traction_distribution",
    "full_pose_on_terrain",
    "Traction",
    "Assumptions",
    "Direction",
    "LiftOffError",
    "RoverFileError",
    "load_rover_file",
    "flat_pose",
    "Profile",
    "pose_on_profile",
    "step_pose",
    "step_response",
    "backend",
}


def test_the_top_level_is_the_designers_verbs():
    assert set(rbtools.__all__) == PUBLIC and len(rbtools.__all__) == len(PUBLIC)
    public = {n for n in dir(rbtools) if not n.startswith("_")}
    submodules = {p.stem for p in PACKAGE.glob("*.py")} | {
        p.parent.name for p in PACKAGE.glob("*/__init__.py")
    }
    assert public - submodules == PUBLIC  # nothing else leaks into the namespace
    assert rbtools.__version__

    for name in PUBLIC:  # each resolves, from the module the package says
        assert getattr(rbtools, name) is getattr(rbtools, name)


def test_import_loads_no_numerics_until_used():
    """``import rbtools`` binds its public names lazily (PEP 562): neither NumPy nor
    CasADi nor a generated function is loaded until a name is used, and a model's file
    reader arrives with the model however it is reached (``from_toml`` works)."""
    code = (
        "import sys, rbtools; print('numpy' in sys.modules, 'casadi' in sys.modules); "
        "from rbtools.full.model import FullRover; "
        "from rbtools.files.rover import PAPER_ROVER_FILE; "
        "print(FullRover.from_toml(PAPER_ROVER_FILE.parent / 'paper_full.toml').side.r > 0)"
    )
    out = subprocess.run([sys.executable, "-c", code], capture_output=True, text=True, check=True)
    assert out.stdout.split() == ["False", "False", "True"]
    with pytest.raises(AttributeError, match="no attribute 'nope'"):
        rbtools.nope  # noqa: B018


def test_the_rest_is_in_its_module():
    from rbtools.batch import PoseBatch, ReactionsBatch  # noqa: F401
    from rbtools.files.rover import Friction  # noqa: F401
    from rbtools.pose import Pose  # noqa: F401
    from rbtools.rover import h_max  # noqa: F401
    from rbtools.spring import psi0, spring_moment  # noqa: F401
    from rbtools.statics import Reactions, reactions_on_slope, slope_limits  # noqa: F401
    from rbtools.step.contact import StepContact, phase_sweep  # noqa: F401
    from rbtools.step.limits import ClimbableHeight, traction_distribution  # noqa: F401
    from rbtools.step.preload import PreloadSolution  # noqa: F401
    from rbtools.step.preload_lp import PreloadOptimum  # noqa: F401


def _modules() -> dict[str, Path]:
    out = {}
    for p in sorted(PACKAGE.rglob("*.py")):
        parts = list(p.relative_to(ROOT).with_suffix("").parts)
        if parts[-1] == "__init__":
            parts = parts[:-1]
        out[".".join(parts)] = p
    return out


def _imports(mods: dict[str, Path]) -> dict[str, dict[str, int]]:
    """module -> {imported rbtools module: line}, function-level imports included;
    ``from pkg import name`` imports ``pkg.name`` when that is a module."""
    edges = {}
    for m, p in mods.items():
        pkg = m if p.name == "__init__.py" else m.rsplit(".", 1)[0]
        found = {}
        for node in ast.walk(ast.parse(p.read_text())):
            targets = []
            if isinstance(node, ast.Import):
                targets = [a.name for a in node.names]
            elif isinstance(node, ast.ImportFrom):
                base = node.module or ""
                if node.level:
                    up = pkg.split(".")[: len(pkg.split(".")) - node.level + 1]
                    base = ".".join(up + ([node.module] if node.module else []))
                targets = [
                    f"{base}.{a.name}" if f"{base}.{a.name}" in mods else base for a in node.names
                ]
            for t in targets:
                while t and t not in mods:
                    t = t.rsplit(".", 1)[0] if "." in t else ""
                if t and t != m:
                    found.setdefault(t, node.lineno)
        edges[m] = found
    return edges


def test_no_import_cycle():
    """No rbtools module reaches, through imports at any level (inside functions too),
    back to itself; ``import rbtools`` counts as importing the package's __init__."""
    mods = _modules()
    edges = _imports(mods)
    cycles = []

    def visit(m, path):
        for t in edges[m]:
            if t in path:
                cycles.append(" -> ".join([*path[path.index(t) :], t]))
            elif t not in done:
                visit(t, [*path, t])
        done.add(m)

    done: set[str] = set()
    for m in mods:
        if m not in done:
            visit(m, [m])
    assert not cycles, cycles


def test_rover_from_toml_without_importing_rbtools_first():
    code = (
        "from rbtools.rover import Rover; from rbtools.files.rover import PAPER_ROVER_FILE; "
        "print(Rover.from_toml(PAPER_ROVER_FILE) == Rover.paper())"
    )
    out = subprocess.run([sys.executable, "-c", code], capture_output=True, text=True, check=True)
    assert out.stdout.strip() == "True"


def _private_uses(path: Path) -> list[str]:
    """``from rbtools.x import _name`` and ``module._name`` on an imported rbtools
    module, and ``getattr``/``hasattr`` on the rbtools package."""
    tree = ast.parse(path.read_text())
    modules, bad = {}, []
    for node in ast.walk(tree):
        if isinstance(node, ast.ImportFrom) and (node.module or "").startswith("rbtools"):
            for a in node.names:
                if a.name.startswith("_") and not a.name.startswith("__"):
                    bad.append(f"{path.name}:{node.lineno}: from {node.module} import {a.name}")
                modules[a.asname or a.name] = node.module
        elif isinstance(node, ast.Import):
            for a in node.names:
                if a.name.startswith("rbtools"):
                    modules[a.asname or a.name.split(".")[0]] = a.name
    for node in ast.walk(tree):
        if (
            isinstance(node, ast.Attribute)
            and isinstance(node.value, ast.Name)
            and node.value.id in modules
            and node.attr.startswith("_")
            and not node.attr.startswith("__")
        ):
            bad.append(f"{path.name}:{node.lineno}: {node.value.id}.{node.attr}")
        if (
            isinstance(node, ast.Call)
            and isinstance(node.func, ast.Name)
            and node.func.id in ("getattr", "hasattr")
            and node.args
            and isinstance(node.args[0], ast.Name)
            and modules.get(node.args[0].id) == "rbtools"
        ):
            bad.append(f"{path.name}:{node.lineno}: {node.func.id}({node.args[0].id}, ...)")
    return bad


@pytest.mark.parametrize("folder", ["rbtools", "studies", "benchmarks"])
def test_no_module_uses_another_modules_private_names(folder):
    bad = [b for p in sorted((ROOT / folder).rglob("*.py")) for b in _private_uses(p)]
    assert not bad, bad


# -- the layering of the house ------------------------------------------------------------
#: the layers from the bottom up; a module imports only from its own layer or below.
#: ``core`` is split in two: the base the kernels stand on, and the models over them.
LAYERS = [
    (
        "base",
        [
            "rbtools.assumptions",
            "rbtools.traction",
            "rbtools.units",
            "rbtools.motor",
            "rbtools.progress",
            "rbtools._resources",
            "rbtools.compat",
        ],
    ),
    ("kernels", ["rbtools.kernels"]),
    (
        "core",
        ["rbtools.rover", "rbtools.pose", "rbtools.spring", "rbtools.statics", "rbtools.batch"],
    ),
    ("step", ["rbtools.step"]),
    ("full", ["rbtools.full"]),
    ("design", ["rbtools.design"]),
    ("files", ["rbtools.files"]),
    ("dynamics", ["rbtools.dynamics"]),
    ("face", ["rbtools"]),
    ("report", ["rbtools.report"]),
    ("cli", ["rbtools.cli"]),
]
#: families of one layer that may not import each other
SIBLINGS = {("rbtools.full", "rbtools.design"), ("rbtools.design", "rbtools.full")}


def _layer(module: str) -> tuple[int, str]:
    """(layer index, family) of a module: its longest matching prefix in :data:`LAYERS`."""
    best = None
    for i, (_, families) in enumerate(LAYERS):
        for fam in families:
            if module == fam or module.startswith(fam + "."):
                if best is None or len(fam) > len(best[1]):
                    best = (i, fam)
    assert best is not None, f"{module} belongs to no layer of LAYERS"
    return best


def test_every_import_goes_down_the_layers():
    """core < kernels-over-base < step < full / design < files < dynamics < the package's
    face < report < cli: no module imports a layer above its own (imports inside
    functions count too), and the whole rover and the design tools stay apart."""
    mods = _modules()
    bad = []
    for m, found in _imports(mods).items():
        lm, fm = _layer(m)
        for t, line in found.items():
            lt, ft = _layer(t)
            if lt > lm or (fm, ft) in SIBLINGS:
                bad.append(f"{m}:{line} imports {t} ({LAYERS[lt][0]} over {LAYERS[lm][0]})")
    assert not bad, bad


def _family(module: str) -> str:
    """A folder of rbtools is one family (``rbtools.step.phase`` -> ``rbtools.step``);
    a flat module is its own."""
    parts = module.split(".")
    if len(parts) > 2 or (len(parts) == 2 and (PACKAGE / parts[1]).is_dir()):
        return ".".join(parts[:2])
    return module


def test_the_import_graph_is_shallow():
    """At most 13 floors: the longest chain of imports between families (a folder is one
    room, a flat module another; imports inside a family do not count)."""
    edges: dict[str, set[str]] = {}
    for m, found in _imports(_modules()).items():
        fam = _family(m)
        edges.setdefault(fam, set()).update(f for t in found if (f := _family(t)) != fam)
    depth: dict[str, int] = {}

    def floor(m: str) -> int:
        if m not in depth:
            depth[m] = 1 + max((floor(t) for t in edges.get(m, ())), default=0)
        return depth[m]

    deepest = max(edges, key=floor)
    assert floor(deepest) <= 13, (deepest, floor(deepest))


def test_no_module_over_1000_lines_and_families_are_folders():
    long = {m: n for m, p in _modules().items() if (n := len(p.read_text().splitlines())) > 1000}
    assert not long, long
    flat = [p.name for p in PACKAGE.glob("*.py")]
    prefixed = [n for n in flat if n.split("_")[0] in ("full", "design", "step", "kernels")]
    assert not prefixed, f"family members outside their folder: {prefixed}"


def test_the_tests_mirror_the_families():
    """Each family (a folder of rbtools/, and derive/) has its tests in a folder of the
    same name; the tests of the flat core stay at the top of tests/."""
    tests = ROOT / "tests"
    families = {p.name for p in PACKAGE.iterdir() if (p / "__init__.py").is_file()}
    folders = {p.name for p in tests.iterdir() if p.is_dir() and any(p.glob("test_*.py"))}
    assert folders == families | {"derive"}, (folders, families)
    names = [p.name for p in tests.rglob("test_*.py")]
    assert len(names) == len(set(names)), "two test modules of the same name"

"""The module names of rbtools 0.1 that moved into the family folders, kept importable
for one release.

``import rbtools.climbing`` (or ``from rbtools.climbing import ...``) gives the module
that now holds its code, :mod:`rbtools.step.contact`, with a :class:`DeprecationWarning`
naming the new place; the object is the same module, so its names, and anything set on
it, are shared.  ``rbtools.full`` and ``rbtools.design`` are packages now: their
``__init__`` keeps the old modules' public names (see each package's docstring).
"""

from __future__ import annotations

import importlib
import importlib.abc
import importlib.machinery
import sys
import warnings

#: old module -> the module that holds its code now
MOVED = {
    "rbtools.geometry": "rbtools.rover",
    "rbtools._generated": "rbtools.kernels.runtime",
    "rbtools.vector_kernels": "rbtools.kernels.simd",
    "rbtools.freshness": "rbtools.kernels.freshness",
    "rbtools.phase": "rbtools.step.phase",
    "rbtools.climbing": "rbtools.step.contact",
    "rbtools.optimise": "rbtools.step.preload",
    "rbtools.design_batch": "rbtools.step.designs",
    "rbtools.design_opt": "rbtools.design.optimise",
    "rbtools.design_sweep": "rbtools.design.sweep",
    "rbtools.design_report": "rbtools.report.design_study",
    "rbtools.full_step": "rbtools.full.step",
    "rbtools.full_traction": "rbtools.full.traction",
    "rbtools.full_terrain": "rbtools.full.terrain",
    "rbtools.full_file": "rbtools.files.full_rover",
    "rbtools.rover_file": "rbtools.files.rover",
    "rbtools.paper_values": "rbtools.report.paper_values",
}


class _Alias(importlib.abc.Loader):
    """Loads an old name as the module it moved to (put in ``sys.modules`` under both)."""

    def __init__(self, target: str):
        self.target = target

    def create_module(self, spec):
        return None  # a placeholder module; exec_module puts the real one in its place

    def exec_module(self, module) -> None:
        warnings.warn(
            f"{module.__name__} moved to {self.target}; the old name goes in the next release",
            DeprecationWarning,
            stacklevel=2,
        )
        sys.modules[module.__name__] = importlib.import_module(self.target)


class MovedFinder(importlib.abc.MetaPathFinder):
    """Finds the names of :data:`MOVED` (and only those)."""

    @staticmethod
    def find_spec(fullname, path=None, target=None):
        new = MOVED.get(fullname)
        if new is None:
            return None
        return importlib.machinery.ModuleSpec(fullname, _Alias(new))


def install() -> None:
    """Put :class:`MovedFinder` on ``sys.meta_path`` (once)."""
    if MovedFinder not in sys.meta_path:
        sys.meta_path.append(MovedFinder)

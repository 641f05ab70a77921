"""Design the rover: gradient-based optimisation of the geometry, payload and spring
(:mod:`rbtools.design.optimise`; its parts :mod:`rbtools.design.problem`,
:mod:`rbtools.design.nlp`, :mod:`rbtools.design.gradient`, :mod:`rbtools.design.verify`)
and sweeps over designs of experiments, locally or on a Dask cluster
(:mod:`rbtools.design.sweep`).

The names of the module ``rbtools.design`` of rbtools 0.1 (``climbable_height``,
``min_friction``, ``traction_distribution`` and their results), which now live in
:mod:`rbtools.step.limits`, are found here for one release, with a
:class:`DeprecationWarning`.
"""

import importlib as _importlib
import warnings as _warnings

_MOVED = (
    "ClimbableHeight",
    "MinFriction",
    "TractionDistribution",
    "climbable_height",
    "min_friction",
    "traction_distribution",
)


def __getattr__(name: str):
    if name not in _MOVED:
        raise AttributeError(f"module 'rbtools.design' has no attribute {name!r}")
    _warnings.warn(
        f"rbtools.design.{name} moved to rbtools.step.limits; the old name goes in the next "
        "release",
        DeprecationWarning,
        stacklevel=2,
    )
    return getattr(_importlib.import_module("rbtools.step.limits"), name)

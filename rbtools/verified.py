"""The design optimum checked in simulation: :func:`optimise_design` with
``verify_dynamics``.

The design family sits below the MuJoCo model in the layers (docs/architecture.md): the
optimiser cannot run the simulation, so the package's face does it after the optimum is
found, as ``rbtools design`` does.  ``rbtools.optimise_design`` is this function.
"""

from __future__ import annotations

import dataclasses
import functools
import inspect

from rbtools.design.optimise import DesignOptimum
from rbtools.design.optimise import optimise_design as _optimise_design

__all__ = ["optimise_design"]

_SIGNATURE = inspect.signature(_optimise_design)


@functools.wraps(_optimise_design)
def optimise_design(*args, verify_dynamics: bool = False, **kwargs) -> DesignOptimum:
    if not verify_dynamics:
        return _optimise_design(*args, **kwargs)
    bound = _SIGNATURE.bind(*args, **kwargs)
    bound.apply_defaults()
    if bound.arguments["objective"] != "climbable_height":
        raise ValueError(
            "verify_dynamics applies to the objective 'climbable_height' (a climb in "
            f"MuJoCo), not to {bound.arguments['objective']!r}"
        )
    try:
        from rbtools.dynamics import dynamic_agreement
    except ImportError as exc:  # MuJoCo is the extra "dynamics"
        raise ImportError(
            f'verify_dynamics needs MuJoCo (pip install "rbtools[dynamics]"): {exc}'
        ) from None
    opt = _optimise_design(*args, **kwargs)
    f = float(bound.arguments["friction"]) - float(bound.arguments["friction_margin"])
    summary = {"verify_dynamics": True}
    if opt.value > 0:
        summary.update(dynamic_agreement(opt.rover, opt.value, f).summary())
    else:
        summary["friction"] = [f, f]
        summary["verdict"] = "no height to check (the climbable height is 0)"
    return dataclasses.replace(opt, verification={**opt.verification, "dynamics": summary})


optimise_design.__doc__ = (
    (_optimise_design.__doc__ or "")
    + """
    verify_dynamics : bool
        Also climb the optimum's step in MuJoCo (the extra ``dynamics``):
        :func:`rbtools.dynamics.dynamic_agreement` at 0.95x and 1.05x of ``value`` (the
        guaranteed height of a robust optimum), at the friction of that height
        (``friction - friction_margin``), with the rover's preload and joint stops;
        its summary in ``verification["dynamics"]`` (``agrees``, ``holds``,
        ``verdict``, each climb's outcome).  Default False.
"""
)

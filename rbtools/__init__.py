"""rbtools: statics, traction and design of rocker-bogie rover suspensions.

Built from symbolic derivations (``derive/``, exported by ``make derive`` into
``generated/``); the runtime never imports SymPy.  SI units throughout: m, kg, N,
N*m, rad.  The paper's rover (Cosenza et al., Robotica 2023, Table I) is
``Rover.paper()``.

The top level holds what a designer calls; the result types and the finer tools live
in their modules:

* :mod:`rbtools.geometry`: ``Rover``, ``h_max`` (Eq. 20)
* :mod:`rbtools.pose`: ``Pose``, ``Profile``, the loop closure
* :mod:`rbtools.statics`: ``Reactions``, ``reactions_on_slope``, ``slope_limits``,
  ``eq1_flat_reactions``
* :mod:`rbtools.spring`: ``spring_moment`` (Eq. 14), ``psi0``
* :mod:`rbtools.climbing`: ``StepContact``, ``StepResponse``, ``PhaseSweep``,
  ``DriveRange``, ``phase_sweep``, ``feasible_range``, ``unloading_drive``,
  ``face_angle``
* :mod:`rbtools.optimise`: ``PreloadSolution``, ``PreloadOptimum``, ``DRIVE_RULES``
* :mod:`rbtools.design`: ``MinFriction``, ``ClimbableHeight``,
  ``traction_distribution``
* :mod:`rbtools.design_opt`: ``DesignOptimum``, ``design_gradient``,
  ``finite_differences`` (the design NLP); :mod:`rbtools.design_batch`: many designs
  at once; :mod:`rbtools.design_sweep`: ``points``, ``evaluate_chunk``
* :mod:`rbtools.batch`: ``PoseBatch``, ``ReactionsBatch``, ``StepBatch``,
  ``PreloadBatch``
* :mod:`rbtools.phase`: the step-phase engine (``step_phase``, ``grip_margins``)
* :mod:`rbtools.assumptions`: the defaults every function and command uses
* :mod:`rbtools.rover_file`: rover files (``Friction``, ``dump_rover``)
* :mod:`rbtools.dynamics`: the MuJoCo model (needs the ``dynamics`` extra)

The top-level names are bound on first use (PEP 562): ``import rbtools`` loads no
NumPy, CasADi or generated function; the first use of a name imports its module (and
the backend checks of :mod:`rbtools._generated` run at the first evaluation).
"""

import importlib as _importlib
import sys as _sys
from typing import TYPE_CHECKING as _TYPE_CHECKING

if _TYPE_CHECKING:  # the names as static tools see them; at run time see _LAZY
    from rbtools._generated import backend
    from rbtools.assumptions import Assumptions
    from rbtools.batch import (
        against_step_batch,
        min_preload_batch,
        reactions_batch,
        solve_pose_batch,
        static_reactions_batch,
    )
    from rbtools.climbing import against_step, step_pose, step_response
    from rbtools.design import climbable_height, min_friction
    from rbtools.design_opt import optimise_design
    from rbtools.design_sweep import sweep
    from rbtools.full import FullRover, full_pose, full_static_reactions, tip_over_angle
    from rbtools.full_step import full_min_preload, full_optimise_preload
    from rbtools.full_terrain import full_pose_on_terrain
    from rbtools.full_traction import full_traction_distribution
    from rbtools.geometry import Rover
    from rbtools.optimise import min_preload, min_preload_solution, optimise_preload
    from rbtools.phase import Direction
    from rbtools.pose import Profile, flat_pose, pose_on_profile, solve_pose
    from rbtools.rover_file import RoverFileError, load_rover_file
    from rbtools.statics import LiftOffError, static_reactions
    from rbtools.traction import Traction

#: public name -> the module that defines it, imported on first use (PEP 562), so that
#: ``import rbtools`` loads neither NumPy nor CasADi nor the generated functions
_LAZY = {
    "backend": "rbtools._generated",
    "Assumptions": "rbtools.assumptions",
    **dict.fromkeys(
        ("against_step_batch", "min_preload_batch", "reactions_batch", "solve_pose_batch",
         "static_reactions_batch"),
        "rbtools.batch",
    ),
    **dict.fromkeys(("against_step", "step_pose", "step_response"), "rbtools.climbing"),
    **dict.fromkeys(("climbable_height", "min_friction"), "rbtools.design"),
    "optimise_design": "rbtools.design_opt",
    "sweep": "rbtools.design_sweep",
    **dict.fromkeys(
        ("FullRover", "full_pose", "full_static_reactions", "tip_over_angle"), "rbtools.full"
    ),
    **dict.fromkeys(("full_min_preload", "full_optimise_preload"), "rbtools.full_step"),
    "full_traction_distribution": "rbtools.full_traction",
    "full_pose_on_terrain": "rbtools.full_terrain",
    "Rover": "rbtools.geometry",
    **dict.fromkeys(("min_preload", "min_preload_solution", "optimise_preload"),
                    "rbtools.optimise"),
    "Direction": "rbtools.phase",
    **dict.fromkeys(("Profile", "flat_pose", "pose_on_profile", "solve_pose"), "rbtools.pose"),
    **dict.fromkeys(("RoverFileError", "load_rover_file"), "rbtools.rover_file"),
    **dict.fromkeys(("LiftOffError", "static_reactions"), "rbtools.statics"),
    "Traction": "rbtools.traction",
}  # fmt: skip


def __getattr__(name: str):
    """The public name ``name``, its module imported on first use (then bound here)."""
    module = _LAZY.get(name)
    if module is None:
        raise AttributeError(f"module 'rbtools' has no attribute {name!r}")
    value = getattr(_importlib.import_module(module), name)
    globals()[name] = value
    return value


def __dir__() -> list[str]:
    return sorted(set(globals()) | set(__all__))


#: a model module -> the file reader that installs itself behind the model's
#: ``from_toml`` (``Rover.from_toml``, ``FullRover.from_toml``): imported right after the
#: model, however the model is reached, so that ``from_toml`` always has its reader
_READERS = {"rbtools.geometry": "rbtools.rover_file", "rbtools.full": "rbtools.full_file"}


class _ThenImport:
    """A module's own loader, then its reader (:data:`_READERS`) imported."""

    def __init__(self, loader, reader: str):
        self._loader, self._reader = loader, reader

    def create_module(self, spec):
        return self._loader.create_module(spec)

    def exec_module(self, module) -> None:
        self._loader.exec_module(module)
        if self._reader not in _sys.modules:
            _importlib.import_module(self._reader)

    def __getattr__(self, name: str):  # get_source, get_filename, ... of the own loader
        return getattr(self._loader, name)


class _ReaderFinder:
    """Finds the model modules of :data:`_READERS` as every other finder would, with
    :class:`_ThenImport` around their loaders."""

    @classmethod
    def find_spec(cls, fullname, path, target=None):
        reader = _READERS.get(fullname)
        if reader is None:
            return None
        for finder in _sys.meta_path:
            if finder is cls or not hasattr(finder, "find_spec"):
                continue
            spec = finder.find_spec(fullname, path, target)
            if spec is not None:
                if spec.loader is not None:
                    spec.loader = _ThenImport(spec.loader, reader)
                return spec
        return None


if _ReaderFinder not in _sys.meta_path:
    _sys.meta_path.insert(0, _ReaderFinder)

__version__ = "0.1.0"


def simulate(rover, start="front", friction=(0.55, 0.5), duration=None, **kw):
    """Drive the full six-wheel rover into a step in MuJoCo (paper Section 6).

    A thin wrapper: MuJoCo is imported only here, so ``import rbtools`` works without
    it.  See :func:`rbtools.dynamics.simulate` for the parameters; returns a
    :class:`rbtools.dynamics.SimResult` (``climbed``, ``t``, ``x``, ``normal_forces``,
    ``real_time_factor``, ...).
    """
    from rbtools.dynamics.simulate import simulate as run

    return run(rover, start=start, friction=friction, duration=duration, **kw)


__all__ = [
    # the rover and its ground
    "Rover",
    "load_rover_file",
    "RoverFileError",
    "solve_pose",
    "flat_pose",
    "pose_on_profile",
    "Profile",
    "step_pose",
    # loads, climbing, design
    "static_reactions",
    "LiftOffError",
    "against_step",
    "step_response",
    "min_preload",
    "min_preload_solution",
    "optimise_preload",
    "min_friction",
    "climbable_height",
    "optimise_design",
    "sweep",
    "simulate",
    # many rows at once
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
    # inputs and settings
    "Traction",
    "Assumptions",
    "Direction",
    "backend",
]

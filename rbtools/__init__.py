"""rbtools: statics, traction and design of rocker-bogie rover suspensions.

Built from symbolic derivations (``derive/``, exported by ``make derive`` into
``generated/``); the runtime never imports SymPy.  SI units throughout: m, kg, N,
N*m, rad.  The paper's rover (Cosenza et al., Robotica 2023, Table I) is
``Rover.paper()``.

The top level holds what a designer calls; the result types and the finer tools live
in their modules:

* :mod:`rbtools.rover`: ``Rover``, ``h_max`` (Eq. 20)
* :mod:`rbtools.pose`: ``Pose``, ``Profile``, the loop closure
* :mod:`rbtools.statics`: ``Reactions``, ``reactions_on_slope``, ``slope_limits``,
  ``eq1_flat_reactions``
* :mod:`rbtools.spring`: ``spring_moment`` (Eq. 14), ``psi0``
* :mod:`rbtools.step.contact`: ``StepContact``, ``StepResponse``, ``PhaseSweep``,
  ``DriveRange``, ``phase_sweep``, ``feasible_range``, ``unloading_drive``,
  ``face_angle``
* :mod:`rbtools.step.preload`: ``PreloadSolution``, ``DRIVE_RULES``;
  :mod:`rbtools.step.preload_lp`: ``PreloadOptimum``
* :mod:`rbtools.step.limits`: ``MinFriction``, ``ClimbableHeight``,
  ``traction_distribution``
* :mod:`rbtools.design.optimise`: ``DesignOptimum`` (the design NLP);
  :mod:`rbtools.design.gradient`: ``design_gradient``; :mod:`rbtools.design.verify`:
  ``finite_differences``, ``envelope``; :mod:`rbtools.step.designs`: many designs at
  once; :mod:`rbtools.design.sweep`: ``points``, ``evaluate_chunk``
* :mod:`rbtools.batch`: ``PoseBatch``, ``ReactionsBatch``; ``StepBatch`` in
  :mod:`rbtools.step.contact`, ``PreloadBatch`` in :mod:`rbtools.step.preload`
* :mod:`rbtools.step.phase`: the step-phase engine (``step_phase``, ``grip_margins``)
* :mod:`rbtools.assumptions`: the defaults every function and command uses
* :mod:`rbtools.files.rover`: rover files (``Friction``, ``dump_rover``)
* :mod:`rbtools.dynamics`: the MuJoCo model (needs the ``dynamics`` extra)

The top-level names are bound on first use (PEP 562): ``import rbtools`` loads no
NumPy, CasADi or generated function; the first use of a name imports its module (and
the backend checks of :mod:`rbtools.kernels.backends` run at the first evaluation).
"""

import importlib as _importlib
from typing import TYPE_CHECKING as _TYPE_CHECKING

from rbtools import compat  # the module names of rbtools 0.1, for one release

compat.install()

if _TYPE_CHECKING:  # the names as static tools see them; at run time see _LAZY
    from rbtools.assumptions import Assumptions
    from rbtools.batch import reactions_batch, solve_pose_batch, static_reactions_batch
    from rbtools.design.sweep import sweep
    from rbtools.files.rover import RoverFileError, load_rover_file
    from rbtools.full.model import FullRover, full_pose, full_static_reactions, tip_over_angle
    from rbtools.full.step import full_min_preload, full_optimise_preload
    from rbtools.full.terrain import full_pose_on_terrain
    from rbtools.full.traction import full_traction_distribution
    from rbtools.kernels.backends import backend
    from rbtools.pose import Profile, flat_pose, pose_on_profile, solve_pose
    from rbtools.rover import Rover
    from rbtools.statics import LiftOffError, static_reactions
    from rbtools.step.contact import against_step, against_step_batch, step_pose, step_response
    from rbtools.step.limits import climbable_height, min_friction
    from rbtools.step.phase import Direction
    from rbtools.step.preload import min_preload, min_preload_batch, min_preload_solution
    from rbtools.step.preload_lp import optimise_preload
    from rbtools.traction import Traction
    from rbtools.verified import optimise_design

#: public name -> the module that defines it, imported on first use (PEP 562), so that
#: ``import rbtools`` loads neither NumPy nor CasADi nor the generated functions
_LAZY = {
    "backend": "rbtools.kernels.backends",
    "Assumptions": "rbtools.assumptions",
    **dict.fromkeys(
        ("reactions_batch", "solve_pose_batch", "static_reactions_batch"),
        "rbtools.batch",
    ),
    **dict.fromkeys(("against_step", "against_step_batch", "step_pose", "step_response"),
                    "rbtools.step.contact"),
    **dict.fromkeys(("climbable_height", "min_friction"), "rbtools.step.limits"),
    "optimise_design": "rbtools.verified",
    "sweep": "rbtools.design.sweep",
    **dict.fromkeys(
        ("FullRover", "full_pose", "full_static_reactions", "tip_over_angle"), "rbtools.full.model"
    ),
    **dict.fromkeys(("full_min_preload", "full_optimise_preload"), "rbtools.full.step"),
    "full_traction_distribution": "rbtools.full.traction",
    "full_pose_on_terrain": "rbtools.full.terrain",
    "Rover": "rbtools.rover",
    **dict.fromkeys(("min_preload", "min_preload_batch", "min_preload_solution"),
                    "rbtools.step.preload"),
    "optimise_preload": "rbtools.step.preload_lp",
    "Direction": "rbtools.step.phase",
    **dict.fromkeys(("Profile", "flat_pose", "pose_on_profile", "solve_pose"), "rbtools.pose"),
    **dict.fromkeys(("RoverFileError", "load_rover_file"), "rbtools.files.rover"),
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

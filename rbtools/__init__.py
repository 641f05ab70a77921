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
"""

from rbtools import full_file  # noqa: F401  (installs the reader behind FullRover.from_toml)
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
from rbtools.geometry import Rover
from rbtools.optimise import min_preload, min_preload_solution, optimise_preload
from rbtools.phase import Direction
from rbtools.pose import Profile, flat_pose, pose_on_profile, solve_pose
from rbtools.rover_file import RoverFileError, load_rover_file
from rbtools.statics import LiftOffError, static_reactions
from rbtools.traction import Traction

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
    # inputs and settings
    "Traction",
    "Assumptions",
    "Direction",
    "backend",
]

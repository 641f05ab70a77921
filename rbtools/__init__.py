"""rbtools: statics, traction and design of rocker-bogie rover suspensions.

Built from symbolic derivations (``derive/``, exported by ``make derive`` into
``generated/``); the runtime never imports SymPy.  SI units throughout: m, kg, N,
N*m, rad.  The paper's rover (Cosenza et al., Robotica 2023, Table I) is
``Rover.paper()``.
"""

from rbtools._generated import backend, backend_info
from rbtools.batch import (
    PoseBatch,
    PreloadBatch,
    ReactionsBatch,
    StepBatch,
    against_step_batch,
    min_preload_batch,
    reactions_batch,
    solve_pose_batch,
    static_reactions_batch,
)
from rbtools.climbing import (
    DriveRange,
    PhaseSweep,
    StepContact,
    StepResponse,
    against_step,
    face_angle,
    feasible_range,
    phase_sweep,
    step_pose,
    step_response,
    unloading_drive,
)
from rbtools.design import (
    ClimbableHeight,
    MinFriction,
    TractionDistribution,
    climbable_height,
    min_friction,
    traction_distribution,
)
from rbtools.geometry import Rover, h_max
from rbtools.optimise import (
    PreloadOptimum,
    PreloadSolution,
    min_preload,
    min_preload_solution,
    optimise_preload,
)
from rbtools.pose import Pose, Profile, flat_pose, pose_on_profile, solve_pose
from rbtools.rover_file import Friction, RoverFileError, load_rover_file
from rbtools.spring import psi0, spring_moment
from rbtools.statics import (
    LiftOffError,
    Reactions,
    eq1_flat_reactions,
    reactions_on_slope,
    slope_limits,
    static_reactions,
)
from rbtools.traction import Traction

__all__ = [
    "backend",
    "backend_info",
    "PoseBatch",
    "ReactionsBatch",
    "StepBatch",
    "against_step_batch",
    "PreloadBatch",
    "min_preload_batch",
    "reactions_batch",
    "solve_pose_batch",
    "static_reactions_batch",
    "Friction",
    "RoverFileError",
    "load_rover_file",
    "StepContact",
    "DriveRange",
    "PhaseSweep",
    "StepResponse",
    "feasible_range",
    "phase_sweep",
    "step_response",
    "unloading_drive",
    "Traction",
    "against_step",
    "face_angle",
    "step_pose",
    "ClimbableHeight",
    "MinFriction",
    "TractionDistribution",
    "climbable_height",
    "min_friction",
    "traction_distribution",
    "LiftOffError",
    "PreloadOptimum",
    "PreloadSolution",
    "optimise_preload",
    "min_preload",
    "min_preload_solution",
    "Pose",
    "Profile",
    "Reactions",
    "Rover",
    "eq1_flat_reactions",
    "flat_pose",
    "h_max",
    "pose_on_profile",
    "psi0",
    "reactions_on_slope",
    "slope_limits",
    "solve_pose",
    "spring_moment",
    "static_reactions",
]

__version__ = "0.1.0"


def simulate(rover, start="front", friction=(0.55, 0.5), duration=None, **kw):
    """Drive the full six-wheel rover into a step in MuJoCo (paper Section 6).

    A thin wrapper: MuJoCo is imported only here, so ``import rbtools`` works without
    it.  See :func:`rbtools.dynamics.simulate` for the parameters; returns a
    :class:`rbtools.dynamics.SimResult` (``climbed``, ``t``, ``x``, ``normal_forces``,
    ``real_time_factor``, ...).
    """
    from rbtools.dynamics.simulate import simulate as _simulate

    return _simulate(rover, start=start, friction=friction, duration=duration, **kw)


__all__.append("simulate")

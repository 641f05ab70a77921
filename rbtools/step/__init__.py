"""A wheel pressed against a step (paper Sections 4-6): the step-phase engine and every
answer built on it.

* :mod:`rbtools.step.problem`: the settings every step answer repeats, checked once
  (:class:`~rbtools.step.problem.StepProblem`);
* :mod:`rbtools.step.phase`: the engine, one wheel against a step for N rows at once;
* :mod:`rbtools.step.contact`: the grip conditions of a phase (``against_step``,
  ``step_response``, ``phase_sweep``; Eqs. 10-13, 15-19, 21);
* :mod:`rbtools.step.preload`: the minimum spring preload (``min_preload``, the drive
  rules);
* :mod:`rbtools.step.preload_lp`: the preload that maximises the grip margins of a
  whole climb (``optimise_preload``, a linear programme);
* :mod:`rbtools.step.limits`: the least friction and the climbable height
  (``min_friction``, ``climbable_height``, ``traction_distribution``);
* :mod:`rbtools.step.designs`: the phases as functions of the whole design (rows =
  designs), for the optimiser and the sweeps.
"""

"""The generated functions and how they are evaluated (no SymPy here).

* :mod:`rbtools.kernels.runtime`: the CasADi functions of ``generated/``, their backends
  (serialized, compiled C), the row evaluator and the self-check;
* :mod:`rbtools.kernels.simd`: the vectorised row kernels (``generated/kernels_simd.c``);
* :mod:`rbtools.kernels.freshness`: is ``generated/`` what ``make derive`` would write?
"""

"""The generated functions and how they are evaluated (no SymPy here).

* :mod:`rbtools.kernels.artifacts`: the manifest and the serialized CasADi functions of
  ``generated/``, hash- and signature-checked when first read;
* :mod:`rbtools.kernels.compile`: ``kernels.c`` compiled into the cache, the hash records
  and the self-check of a compiled library;
* :mod:`rbtools.kernels.backends`: which backend (compiled C or serialized) evaluates,
  and why;
* :mod:`rbtools.kernels.runtime`: the scalar and row evaluators on the active backend;
* :mod:`rbtools.kernels.simd`: the vectorised row kernels (``generated/kernels_simd.c``);
* :mod:`rbtools.kernels.freshness`: is ``generated/`` what ``make derive`` would write?
"""

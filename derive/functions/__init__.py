"""The CasADi builders of ``make derive``, by topic; each ``build_*`` returns
``(casadi.Function, manifest entry)`` (``derive/export.py`` collects and writes them).

* :mod:`derive.functions.common`: a function from SymPy expressions, the status bits;
* :mod:`derive.functions.pose`: the loop closure and its row kernel;
* :mod:`derive.functions.statics`: the equilibria of one side, the spring, the
  reactions row kernels;
* :mod:`derive.functions.full`: the whole rover;
* :mod:`derive.functions.step`: a wheel against a step (phases, face, grip, contact);
* :mod:`derive.functions.preload`: the minimum preload kernels;
* :mod:`derive.functions.design`: the design kernels (one design per row), compositions
  of the step phases and the reactions.
"""

"""The reproduction report (``make reproduce``): the paper's values beside ours.

Sections live one per module and are listed, in report order, in :data:`SECTIONS`:
``statics`` (Section 2), ``climbing`` (Sections 3-5: a wheel against a step),
``design`` (the design answers: minimum and optimal preload, friction, step height),
``whole`` (beyond the paper: the whole rover's loads, tip-over and turning, informative)
and ``dynamics`` (Section 6, MuJoCo; the scenarios run only with ``--dynamics``).
"""

from rbtools.report.core import Comparison, Context, Section, Table

SECTIONS = [
    "rbtools.report.statics",
    "rbtools.report.climbing",
    "rbtools.report.design",
    "rbtools.report.whole",
    "rbtools.report.dynamics",
]

__all__ = ["SECTIONS", "Comparison", "Context", "Section", "Table"]

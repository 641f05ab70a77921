"""The reproduction report (``make reproduce``): the paper's values beside ours.

Sections live one per module (``statics``: Section 2; later ``climbing``: Sections
3-5; ``dynamics``: Section 6) and are listed in :data:`SECTIONS`.
"""

from rbtools.report.core import Comparison, Context, Section, Table

SECTIONS = ["rbtools.report.statics"]
SECTIONS.append("rbtools.report.climbing")  # Sections 3-5: a wheel against a step

__all__ = ["SECTIONS", "Comparison", "Context", "Section", "Table"]

SECTIONS.append("rbtools.report.dynamics")  # Section 6 (MuJoCo); runs only with --dynamics
SECTIONS.append("rbtools.report.design")  # design answers: min/optimal preload, friction, height

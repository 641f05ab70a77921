"""The whole six-wheel rover in three dimensions.

* :mod:`rbtools.full.model`: ``FullRover``, its pose and loads, tip-over, stability,
  turning;
* :mod:`rbtools.full.step`: one-sided obstacles (``full_min_preload``);
* :mod:`rbtools.full.traction`: the least-friction contact forces;
* :mod:`rbtools.full.terrain`: the whole rover on a height function or a grid.

The public names of :mod:`rbtools.full.model` are also bound here, as they were in the
module ``rbtools.full`` of rbtools 0.1.
"""

from rbtools.full.model import *  # noqa: F403
from rbtools.full.model import __all__  # noqa: F401

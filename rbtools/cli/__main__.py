"""``python -m rbtools.cli``: the ``rbtools`` command."""

import sys

from rbtools.cli import main

sys.exit(main())

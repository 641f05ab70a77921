"""Rover files (TOML, the unit of every value in its key): :mod:`rbtools.files.rover`
(one side: ``[geometry]``, ``[mass]``, ``[spring]``, ``[friction]``, ``[motor]``) and
:mod:`rbtools.files.full_rover` (the whole rover: a side plus ``[full]``)."""

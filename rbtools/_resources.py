"""Where rbtools finds the files it reads at run time (no rbtools imports here).

The repository keeps them in top-level folders: ``generated/`` (written by
``make derive``), ``rovers/`` (the built-in rover files), ``docs/`` (the errata the
report links), ``studies/`` (the study scripts the report imports) and
``reports/data/`` (the stored MuJoCo results, ``dynamics_*.json``).  The wheel maps the
same folders into the package as ``rbtools/_data/<folder>`` (``pyproject.toml``,
``[tool.setuptools.package-dir]``).

:func:`data_dir` is the one place that chooses: the checkout's folder when rbtools runs
from its source tree (an editable install or ``PYTHONPATH=.``; recognised by
``pyproject.toml`` and ``derive/export.py`` beside the package), otherwise the package
data, located with :mod:`importlib.resources`.
"""

from __future__ import annotations

from importlib.resources import files
from pathlib import Path

#: the folder that holds the ``rbtools`` package: the checkout, or ``site-packages``
ROOT = Path(__file__).resolve().parent.parent

#: True when running from the source tree (then the top-level folders are used)
IN_CHECKOUT = (ROOT / "pyproject.toml").is_file() and (ROOT / "derive" / "export.py").is_file()

#: the folders :func:`data_dir` resolves (the ones the wheel carries)
FOLDERS = ("generated", "rovers", "docs", "studies", "reports/data")


def data_dir(name: str) -> Path:
    """The folder ``name`` (one of :data:`FOLDERS`, e.g. ``"generated"``): the
    checkout's ``<name>/`` when running from the source tree, else the installed
    package's ``rbtools/_data/<name>/``.

    The path is returned even when the folder does not exist, so that the caller's
    error names where it looked.
    """
    if name not in FOLDERS:
        raise ValueError(f"unknown data folder {name!r}; expected one of {FOLDERS}")
    if IN_CHECKOUT:
        return ROOT / name
    res = files("rbtools").joinpath("_data", *name.split("/"))
    if not isinstance(res, Path):  # e.g. a zipped install: casadi and cc need real files
        raise RuntimeError(
            f"rbtools is installed in a form without a file system ({res!r}); "
            "install it unpacked (pip install)"
        )
    return res

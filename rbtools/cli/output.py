"""What the commands print and write: plain-text tables, strict JSON, the progress
display, the checks of output files and folders, and the one-line error of a refusal,
with the exit statuses."""

from __future__ import annotations

import json
import math
import os
import stat
from collections.abc import Sequence
from enum import Enum
from pathlib import Path

import numpy as np

from rbtools.assumptions import Assumptions
from rbtools.cli.options import UserError

EXIT_USER_ERROR = 2
EXIT_STALE = 1
#: JSON output: a float within this of zero is written 0.0 (round-off such as -4.4e-16)
JSON_ZERO = 1e-12


# -- tables and JSON ----------------------------------------------------------------------
def _fmt(v, nd: int = 4) -> str:
    if v is None:
        return "-"
    if isinstance(v, bool):
        return "yes" if v else "no"
    if isinstance(v, float):
        if not math.isfinite(v):
            return "-"
        return f"{0.0 if abs(v) < 0.5 * 10.0**-nd else v:.{nd}f}"
    return str(v)


def table(headers: Sequence[str], rows: Sequence[Sequence], nd: int = 4) -> str:
    """A plain-text table with right-aligned numbers (``None``: "-")."""
    cells = [[_fmt(c, nd) for c in r] for r in rows]
    n = len(headers)
    widths = [max([len(headers[i])] + [len(r[i]) for r in cells]) for i in range(n)]
    numeric = [
        all(
            r[i] is None or (isinstance(r[i], (int, float)) and not isinstance(r[i], bool))
            for r in rows
        )
        for i in range(n)
    ]
    out = [
        "  ".join(h.rjust(w) if num else h.ljust(w) for h, w, num in zip(headers, widths, numeric)),
        "  ".join("-" * w for w in widths),
    ]
    for r in cells:
        out.append(
            "  ".join(c.rjust(w) if num else c.ljust(w) for c, w, num in zip(r, widths, numeric))
        )
    return "\n".join(line.rstrip() for line in out)


def jsonable(value, path: str = "$", bad: list[str] | None = None):
    """``value`` as plain JSON types: numpy scalars and arrays, tuples and enums
    converted; a float within :data:`JSON_ZERO` of zero becomes 0.0 (round-off such as
    -4.4e-16 at a minimum preload reads 0, -0.0 too); a NaN or infinity becomes ``None``
    and its path is appended to ``bad``."""
    if bad is None:
        bad = []
    if isinstance(value, dict):
        return {str(k): jsonable(v, f"{path}.{k}", bad) for k, v in value.items()}
    if isinstance(value, (list, tuple)):
        return [jsonable(v, f"{path}[{i}]", bad) for i, v in enumerate(value)]
    if isinstance(value, np.ndarray):
        return jsonable(value.tolist(), path, bad)
    if isinstance(value, (bool, np.bool_)):
        return bool(value)
    if isinstance(value, (int, np.integer)):
        return int(value)
    if isinstance(value, (float, np.floating)):
        f = float(value)
        if not math.isfinite(f):
            bad.append(path)
            return None
        return 0.0 if abs(f) < JSON_ZERO else f
    if isinstance(value, Enum):
        return jsonable(value.value, path, bad)
    if value is None or isinstance(value, str):
        return value
    return str(value)


def dumps(data: dict) -> str:
    """Strict JSON of ``data`` (:func:`jsonable`): never NaN or Infinity; a value that
    is not finite is ``null`` and listed under ``"null_reasons"``."""
    bad: list[str] = []
    out = jsonable(data, "$", bad)
    if bad:
        out["null_reasons"] = {p: "not a finite number" for p in bad}
    return json.dumps(out, indent=2, allow_nan=False)


def emit(args, data: dict, text: str, assumptions: Assumptions) -> None:
    """Print ``data`` as JSON, with ``"assumptions"`` (``Assumptions.to_dict``), or
    ``text``, which states them in one line (``Assumptions.describe``)."""
    if args.json:
        print(dumps({**data, "assumptions": assumptions.to_dict()}))
    else:
        print(text)


def tidy(v: float) -> float:
    """``v``, or 0.0 within :data:`JSON_ZERO` of zero (no "-0" from round-off)."""
    return 0.0 if abs(v) < JSON_ZERO else float(v)


def progress(args, total: int, label: str):
    """The progress display on stderr (none with --quiet)."""
    from rbtools.report.core import Progress

    return Progress(total, label, enabled=not getattr(args, "quiet", False))


# -- output files -------------------------------------------------------------------------
def check_output_file(option: str, path: Path) -> None:
    """``path`` can be written as a file: not a directory, its folder exists and is
    writable (checked before the work, so that an hour of simulation is not lost)."""
    try:
        st = os.stat(path)
    except FileNotFoundError:
        st = None
    except OSError as exc:
        raise UserError(f"{option} {path}: {exc.strerror}") from None
    if st is not None:
        if stat.S_ISDIR(st.st_mode):
            raise UserError(f"{option} {path} is a directory; give a file name")
        if not (stat.S_ISREG(st.st_mode) or stat.S_ISCHR(st.st_mode)):
            raise UserError(f"{option} {path} exists and is not a regular file")
        if not os.access(path, os.W_OK):
            raise UserError(f"{option} {path} is not writable")
        return
    parent = path.parent if str(path.parent) else Path(".")
    if not parent.is_dir():
        raise UserError(f"{option} {path}: the folder {parent} does not exist")
    if not os.access(parent, os.W_OK | os.X_OK):
        raise UserError(f"{option} {path}: the folder {parent} is not writable")


def check_output_dir(option: str, path: Path) -> None:
    """``path`` is, or can be made, a writable folder (checked before the work)."""
    if path.exists() and not path.is_dir():
        raise UserError(f"{option} {path} exists and is not a folder; give a folder")
    try:
        path.mkdir(parents=True, exist_ok=True)
    except OSError as exc:
        raise UserError(f"{option} {path}: cannot create the folder: {exc.strerror}") from None
    if not os.access(path, os.W_OK | os.X_OK):
        raise UserError(f"{option} {path}: the folder is not writable")


# -- errors -------------------------------------------------------------------------------
def _given(parser, argv: list[str]) -> str:
    """`` (given --h-mm 0 0 300, ...)``: the options with values the user wrote, for a
    refusal of the library, which names its own parameters (``h_C``, ``max_disparity``)
    but not the options."""
    sub = next(a for a in parser._actions if a.dest == "command")
    sp = sub.choices.get(argv[0]) if argv else None
    if sp is None:
        return ""
    shown, i = [], 1
    while i < len(argv):
        opt, _, inline = argv[i].partition("=")
        action = sp._option_string_actions.get(opt)
        i += 1
        if action is None or action.nargs == 0 or opt in ("--help",):
            continue
        if isinstance(action.nargs, int):
            n = action.nargs
        elif action.nargs in ("+", "*"):  # the values up to the next option
            n = 0
            while i + n < len(argv) and not argv[i + n].startswith("--"):
                n += 1
        else:
            n = 1
        vals = [inline] if inline else argv[i : i + n]
        i += 0 if inline else n
        shown.append(" ".join([opt, *vals]))
    return f" (given {', '.join(shown)})" if shown else ""


def error_message(exc: Exception, parser, argv: list[str]) -> str:
    """The one line of a refusal: the message of ``exc`` on one line, and for the
    library's own refusals (a ``ValueError`` that is neither a :class:`UserError` nor a
    bad rover file) the options given (:func:`_given`)."""
    from rbtools.files.rover import RoverFileError

    msg = " ".join(str(exc).split())
    if isinstance(exc, ValueError) and not isinstance(exc, (UserError, RoverFileError)):
        msg += _given(parser, argv)  # the library's answer to the options given
    return msg

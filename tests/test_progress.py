"""The one progress display (rbtools/progress.py)."""

import io

from rbtools.progress import Progress


def test_progress_lines_when_not_a_terminal():
    """About one line per 10 %, each with the count, the rate and the time left."""
    buf = io.StringIO()
    with Progress(20, "sweep", stream=buf, unit="chunk") as p:
        for _ in range(20):
            p.update()
    lines = buf.getvalue().splitlines()
    assert lines[0].startswith("sweep [") and "20/20" in lines[-1]
    assert 2 <= len(lines) <= 12  # not one per item
    assert all("chunk/s" in ln for ln in lines)
    assert "s left" in lines[1] and "s left" not in lines[-1]  # none left at the end


def test_disabled_progress_is_silent():
    quiet = io.StringIO()
    with Progress(5, "x", stream=quiet, enabled=False) as p:
        p.update(5)
    assert quiet.getvalue() == ""


class _Terminal(io.StringIO):
    def isatty(self):
        return True


def test_a_terminal_gets_a_tqdm_bar():
    out = _Terminal()
    with Progress(4, "traverse", stream=out) as p:
        p.update(4, "done")
    assert "traverse" in out.getvalue() and "4/4" in out.getvalue()

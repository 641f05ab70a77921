"""The one progress display of rbtools (sweeps, simulations, the report, the commands).

On a terminal it is a tqdm bar (count, rate, time left); elsewhere (logs, CI) it prints
a line at every tenth of the work, with the same figures.  Always on stderr unless
another stream is given; ``enabled=False`` makes it silent.
"""

from __future__ import annotations

import sys
import time


class Progress:
    """``with Progress(50, "Fig. 13 sweep") as p: ... p.update()``.

    Parameters
    ----------
    total : int
        Items of work (chunks, points, simulated milliseconds).
    label : str
        What is being done, shown first.
    stream : file-like, optional
        Where to write (default ``sys.stderr``).
    enabled : bool
        False: no output at all.
    unit : str
        The name of one item, for the rate ("it/s" by default).
    """

    def __init__(
        self, total: int, label: str = "", stream=None, enabled: bool = True, unit: str = "it"
    ):
        self.total = max(int(total), 0)
        self.label = label
        self.stream = sys.stderr if stream is None else stream
        self.enabled = enabled
        self.unit = unit
        self.done = 0
        self._t0 = time.perf_counter()
        self._last_decile = -1
        self._bar = None
        if enabled and bool(getattr(self.stream, "isatty", lambda: False)()):
            from tqdm import tqdm

            self._bar = tqdm(
                total=self.total or None,
                desc=label,
                file=self.stream,
                unit=unit,
                leave=True,
                dynamic_ncols=True,
            )

    def __enter__(self) -> Progress:
        self._draw("")
        return self

    def __exit__(self, *exc) -> None:
        self.close()

    def update(self, n: int = 1, note: str = "") -> None:
        """Count ``n`` more items done; ``note`` is shown after the counter."""
        self.set(self.done + n, note)

    def set(self, done: int, note: str = "") -> None:
        """Set the count of items done (e.g. simulated time in ms)."""
        self.done = max(0, min(int(done), self.total)) if self.total else int(done)
        self._draw(note)

    def _line(self, note: str) -> str:
        t = time.perf_counter() - self._t0
        frac = self.done / self.total if self.total else 0.0
        width = 24
        bar = "#" * int(frac * width) + "." * (width - int(frac * width))
        rate = self.done / t if t > 0 else 0.0
        left = (self.total - self.done) / rate if rate > 0 and self.total else float("nan")
        eta = f", {left:.0f} s left" if left == left and self.done < self.total else ""
        return (
            f"{self.label} [{bar}] {self.done}/{self.total} {t:5.1f} s "
            f"({rate:.3g} {self.unit}/s{eta}) {note}"
        ).rstrip()

    def _draw(self, note: str) -> None:
        if not self.enabled:
            return
        if self._bar is not None:
            self._bar.n = self.done
            if note:
                self._bar.set_postfix_str(note, refresh=False)
            self._bar.refresh()
            return
        frac = self.done / self.total if self.total else 0.0
        decile = int(frac * 10)
        if decile != self._last_decile:
            self._last_decile = decile
            self.stream.write(self._line(note) + "\n")
            self.stream.flush()

    def close(self) -> None:
        if self._bar is not None:
            self._bar.close()
            self._bar = None

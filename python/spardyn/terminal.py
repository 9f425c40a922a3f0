"""What the command line draws on the terminal: a progress bar fed by the library's
``progress(fraction)`` callbacks. Only the command layer (:mod:`spardyn.cli` and the commands'
``main``) uses it; the library takes callbacks and never writes to the terminal."""

from __future__ import annotations

import contextlib
import sys
from collections.abc import Callable, Iterator
from typing import TextIO

__all__ = ["progress_callback"]


@contextlib.contextmanager
def progress_callback(description: str, stream: TextIO | None = None) -> Iterator[Callable[[float], None] | None]:
    """A ``progress(fraction)`` callable drawing a tqdm bar on ``stream`` (stderr) when it is a
    terminal, else ``None``; the bar closes when the ``with`` block ends."""
    stream = sys.stderr if stream is None else stream
    if not (hasattr(stream, "isatty") and stream.isatty()):
        yield None
        return
    from tqdm import tqdm

    steps = 1000
    with tqdm(
        total=steps,
        desc=description,
        file=stream,
        leave=False,
        bar_format="{desc}: {percentage:3.0f}%|{bar}| {elapsed}<{remaining}",
    ) as bar:

        def update(fraction: float) -> None:
            done = int(min(max(float(fraction), 0.0), 1.0) * steps)
            if done > bar.n:
                bar.update(done - bar.n)

        yield update

"""What the command line draws on the terminal: a progress bar fed by the library's
``progress(fraction)`` callbacks, and a command's text output on stdout or into ``--out``. Only the command layer (:mod:`spardyn.cli` and the commands'
``main``) uses it; the library takes callbacks and never writes to the terminal."""

from __future__ import annotations

import contextlib
import sys
from collections.abc import Callable, Iterator
from pathlib import Path
from typing import TextIO

__all__ = ["emit_text", "progress_callback"]


def emit_text(text: str, out: Path | None, flag: str = "--out") -> None:
    """``text`` on stdout, or into ``out`` (checked first, then written under a temporary name
    and renamed, :func:`spardyn.outputs.replacing`) with ``wrote OUT`` on stderr."""
    if out is None:
        sys.stdout.write(text)
        return
    from spardyn.outputs import check_file, replacing

    check_file(out, flag)
    with replacing(out) as partial:
        partial.write_text(text, encoding="utf-8")
    print(f"wrote {out}", file=sys.stderr)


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

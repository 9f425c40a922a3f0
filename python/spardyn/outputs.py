"""Where the commands write: the places given with ``--out`` (and ``--csv``, ``--plot``) checked
before any computing, and every file written under a temporary name beside it and renamed, so a
file appears complete or not at all (a crash, SIGKILL or a full disk leave the earlier file, or
none, and at most a hidden ``.NAME.partial-PID.EXT``)."""

from __future__ import annotations

import contextlib
import glob
import os
import tempfile
from collections.abc import Iterable, Iterator
from pathlib import Path

from spardyn.errors import InputError

__all__ = ["check_directory", "check_file", "replacing"]


def _probe(directory: Path, what: str) -> None:
    """That a file can be created in ``directory`` (the one sure test: permissions, a read-only
    or special file system such as /proc)."""
    try:
        with tempfile.NamedTemporaryFile(dir=directory, prefix=".spardyn-probe-"):
            pass
    except OSError as error:
        raise InputError(f"{what}: cannot write in {directory}: {error.strerror or error}") from None


def check_file(path: str | os.PathLike[str], flag: str) -> Path:
    """``path`` as a file to write: not a directory, in a directory that exists and takes files.
    Raises :class:`InputError` naming ``flag`` (``--out``) otherwise."""
    path = Path(path)
    what = f"{flag} {path}"
    if path.is_dir():
        raise InputError(f"{what}: is a directory; give a file name")
    if path.exists() and not path.is_file():
        raise InputError(f"{what}: exists and is not a regular file")
    parent = path.parent
    if not parent.is_dir():
        raise InputError(f"{what}: no such directory {parent}")
    _probe(parent, what)
    return path


def check_directory(
    path: str | os.PathLike[str], flag: str, writes: Iterable[str], *, force: bool, ours: Iterable[str]
) -> Path:
    """``path`` as the directory of a run's files ``writes`` (names), created if needed. One
    holding files already is refused unless ``force``; with it, the files of ``ours`` (the names
    a run may write) that this run does not write are removed, so no stale file of an earlier
    run is left beside the new ones, and any other file is left alone."""
    path = Path(path)
    what = f"{flag} {path}"
    if path.exists() and not path.is_dir():
        raise InputError(f"{what}: exists and is not a directory")
    try:
        path.mkdir(parents=True, exist_ok=True)
    except OSError as error:
        raise InputError(f"{what}: cannot create the directory: {error.strerror or error}") from None
    present = sorted(entry.name for entry in path.iterdir())
    if present and not force:
        shown = ", ".join(present[:5]) + (", ..." if len(present) > 5 else "")
        raise InputError(
            f"{what}: the directory is not empty ({shown}); give an empty or new directory, or --force "
            "to replace an earlier run's files there"
        )
    _probe(path, what)
    stale = set(ours) - set(writes)
    for name in present:
        if name in stale:
            (path / name).unlink()
    return path


def _remove_stale_partials(path: Path) -> None:
    """The temporary files of ``path`` that processes killed while writing it left (SIGKILL
    runs no clean-up); a living process's are left to it."""
    prefix, suffix = f".{path.stem}.partial-", path.suffix
    for stale in path.parent.glob(f"{glob.escape(prefix)}*{glob.escape(suffix)}"):
        pid = stale.name[len(prefix) : len(stale.name) - len(suffix) or None]
        if not pid.isdigit():
            continue
        try:
            os.kill(int(pid), 0)
        except ProcessLookupError:
            stale.unlink(missing_ok=True)
        except PermissionError:  # another user's living process
            pass


@contextlib.contextmanager
def replacing(path: str | os.PathLike[str]) -> Iterator[Path]:
    """A temporary name beside ``path`` (same suffix, so writers that go by it still can) to
    write to; renamed to ``path`` when the block ends without an error, removed otherwise."""
    path = Path(path)
    _remove_stale_partials(path)
    partial = path.with_name(f".{path.stem}.partial-{os.getpid()}{path.suffix}")
    try:
        yield partial
        descriptor = os.open(partial, os.O_RDONLY)
        try:
            os.fsync(descriptor)  # the data on the disk before the name: a power loss leaves either file
        finally:
            os.close(descriptor)
        os.replace(partial, path)
    finally:
        partial.unlink(missing_ok=True)

"""A sweep's journal: the finished chunks of a sweep kept on disk as it runs, so that a sweep
killed (SIGKILL, a crash, a power loss) can be resumed and compute only what is missing.

The journal is a directory beside the output, ``FILE.nc.journal/``:

- ``sweep.json``: what the sweep is (a SHA-256 of the base case's TOML, every member's
  overrides, ``histories``, the instruction set asked for and the spardyn version), so that a
  journal is only resumed by the sweep that wrote it (a build's last bits differ from another's:
  a resumed dataset is one build's);
- one ``chunk-PID-N.npz`` per finished chunk: the core's result for those members as it came
  back (numbers as float64 arrays, text as JSON; no pickles), written to a temporary name,
  flushed to the disk and renamed, so a file there is complete.

A resumed sweep reads every chunk back through the same path a chunk just computed takes, so
its dataset is the uninterrupted run's, value for value (only ``wall_seconds`` differs). The
journal is removed once the output is written.
"""

from __future__ import annotations

import contextlib
import hashlib
import itertools
import json
import os
import shutil
import zipfile
from collections.abc import Iterator, Mapping
from pathlib import Path
from typing import Any

import numpy as np

from spardyn.dofs import DOFS
from spardyn.errors import InputError
from spardyn.sweeps.dataset import STATISTICS_TABLES, STATS

_HEADER = "sweep.json"
_FORMAT = 1
_ARRAYS = ("tension_max", "tension_min", "mean_iterations", "time", "displacement")
_TEXT = ("status", "error_kind", "message", "field", "reason", "involves")


def journal_path(out: str | os.PathLike[str]) -> Path:
    """The journal of the output ``out``: ``out`` with ``.journal`` appended, beside it."""
    out = Path(out)
    return out.with_name(f"{out.name}.journal")


def kept_members(path: str | os.PathLike[str]) -> int:
    """How many members the journal at ``path`` holds (0 when there is none)."""
    members: set[int] = set()
    for file in sorted(Path(path).glob("chunk-*.npz")):
        with (
            contextlib.suppress(OSError, ValueError, KeyError, zipfile.BadZipFile),
            file.open("rb") as stream,
            np.load(stream, allow_pickle=False) as stored,
        ):
            members.update(stored["indices"].tolist())
    return len(members)


def _fingerprint(
    base_toml: str, overrides: list[dict[str, Any]], histories: bool, version: str, instruction_set: str | None
) -> str:
    what: dict[str, Any] = {"base": base_toml, "members": overrides, "histories": histories, "version": version}
    if instruction_set is not None:  # absent for the default: the journals of earlier versions still match
        what["instruction_set"] = instruction_set
    text = json.dumps(what, sort_keys=True, default=repr)
    return hashlib.sha256(text.encode("utf-8")).hexdigest()


def _synced(path: Path) -> None:
    """``path`` (a file or directory) flushed to the disk."""
    descriptor = os.open(path, os.O_RDONLY)
    try:
        os.fsync(descriptor)
    finally:
        os.close(descriptor)


class Journal:
    """The journal directory ``path`` of one sweep (its ``fingerprint``)."""

    def __init__(self, path: Path, fingerprint: str) -> None:
        self.path = path
        self.fingerprint = fingerprint
        self._names = (f"chunk-{os.getpid()}-{n}" for n in itertools.count())

    @classmethod
    def open(
        cls,
        path: str | os.PathLike[str],
        *,
        base_toml: str,
        overrides: list[dict[str, Any]],
        histories: bool,
        version: str,
        resume: bool,
        instruction_set: str | None = None,
    ) -> Journal:
        """The journal at ``path`` for this sweep: kept when ``resume`` (and refused when another
        sweep wrote it), else started afresh. ``instruction_set``: the build asked for (``None``:
        the default)."""
        path = Path(path)
        journal = cls(path, _fingerprint(base_toml, overrides, histories, version, instruction_set))
        header = path / _HEADER
        if resume and path.exists():
            try:
                written = json.loads(header.read_text(encoding="utf-8"))
            except (OSError, ValueError) as error:
                raise InputError(f"--resume: {path} is not a sweep journal ({error})") from None
            if not isinstance(written, dict) or written.get("fingerprint") != journal.fingerprint:
                raise InputError(
                    f"--resume: the journal {path} is of another sweep (the spec, its base case, --set, "
                    "--instruction-set or the spardyn version differ); remove it, or run without --resume to start afresh"
                )
            return journal
        if path.is_dir() and (path / _HEADER).is_file():
            shutil.rmtree(path)  # a journal of an earlier run: this one starts afresh
        try:
            path.mkdir()
        except FileExistsError:
            raise InputError(f"--out: {path} exists and is not a sweep journal; move it away") from None
        journal._write(header, json.dumps({"format": _FORMAT, "fingerprint": journal.fingerprint}).encode())
        _synced(path)
        return journal

    def _write(self, path: Path, data: bytes) -> None:
        partial = path.with_name(f".{path.name}.partial")
        with partial.open("wb") as stream:
            stream.write(data)
            stream.flush()
            os.fsync(stream.fileno())
        os.replace(partial, path)

    def add(self, indices: np.ndarray, result: Mapping[str, Any]) -> None:
        """Keep the core's ``result`` for the members ``indices``, durably, before returning."""
        arrays: dict[str, np.ndarray] = {"indices": np.asarray(indices, dtype=np.int64)}
        for dof in DOFS:
            for stat in STATS:
                arrays[f"{dof}.{stat}"] = np.asarray(result["summary"][dof][stat], dtype=np.float64)
        arrays.update({key: np.asarray(result[key], dtype=np.float64) for key in _ARRAYS if key in result})
        for table in STATISTICS_TABLES:
            for stat, values in result[table].items():
                arrays[f"{table}.{stat}"] = np.asarray(values, dtype=np.float64)
        text: dict[str, Any] = {key: list(result[key]) for key in _TEXT}
        text["threads"] = int(result["threads"])
        text["instruction_set"] = str(result["instruction_set"])
        arrays["text"] = np.array(json.dumps(text))
        name = next(self._names)
        partial = self.path / f".{name}.partial"
        with partial.open("wb") as stream:
            np.savez(stream, **arrays)  # type: ignore[arg-type]  # numpy's stub: allow_pickle
            stream.flush()
            os.fsync(stream.fileno())
        os.replace(partial, self.path / f"{name}.npz")
        _synced(self.path)

    def chunks(self) -> Iterator[tuple[np.ndarray, dict[str, Any]]]:
        """The chunks kept so far, as ``(indices, result)`` in the form the core returns; a file
        that cannot be read (cut short by the disk) is left out, its members computed again."""
        for file in sorted(self.path.glob("chunk-*.npz")):
            chunk = None
            with contextlib.suppress(OSError, ValueError, KeyError, zipfile.BadZipFile):
                chunk = _read_chunk(file)
            if chunk is not None:
                yield chunk

    def remove(self) -> None:
        shutil.rmtree(self.path, ignore_errors=True)


def _read_chunk(file: Path) -> tuple[np.ndarray, dict[str, Any]]:
    with file.open("rb") as stream, np.load(stream, allow_pickle=False) as stored:
        text = json.loads(str(stored["text"]))
        result: dict[str, Any] = {key: text[key] for key in _TEXT}
        result["threads"] = int(text["threads"])
        result["instruction_set"] = str(text["instruction_set"])  # a journal without it: computed again
        result["summary"] = {dof: {stat: stored[f"{dof}.{stat}"] for stat in STATS} for dof in DOFS}
        result.update({key: stored[key] for key in _ARRAYS if key in stored.files})
        for table in STATISTICS_TABLES:
            prefix = f"{table}."
            result[table] = {key[len(prefix) :]: stored[key] for key in stored.files if key.startswith(prefix)}
            if not result[table]:  # a journal of a version without them: computed again
                raise KeyError(table)
        return stored["indices"].astype(np.intp), result

"""Sweep specs: a sweep described in a TOML file, read and checked by :func:`load_sweep_spec`."""

from __future__ import annotations

import dataclasses
import math
import os
import time
from collections.abc import Callable, Mapping
from pathlib import Path
from typing import TYPE_CHECKING, Any

from spardyn._native import instruction_sets
from spardyn.cases import Case, load_case
from spardyn.cases._fields import _kind
from spardyn.cases._reading import _parse_toml, _read
from spardyn.errors import CaseError, InputError
from spardyn.sweeps._values import _MAXIMA, _Cluster, _is_integer, _is_real, _positive, _quoted, _SpecError
from spardyn.sweeps.dataset import NUMERIC_VARIABLES
from spardyn.sweeps.plan import _KINDS, _plan
from spardyn.sweeps.run import _execute

if TYPE_CHECKING:
    import xarray as xr
    from distributed import Client


@dataclasses.dataclass(frozen=True)
class SweepSpec:
    """A sweep read from TOML by :func:`load_sweep_spec`.

    Attributes
    ----------
    path: the spec file.
    base: the base case (``base`` key), validated.
    grid, members, random: the one member description the file gives (the others ``None``),
        in the form :func:`sweep` takes.
    threads, histories, chunk_size, connect_timeout, worker_timeout: the ``[options]``
        (``None``/``False`` when absent).
    text: the file's text.
    reduce: the ``[reduce]`` table (:class:`spardyn.design.ReduceSpec`), or ``None``.
    fatigue: the ``[fatigue]`` table (:class:`spardyn.design.FatigueSpec`), or ``None``: its
        scatter diagram's sea states are then the members, in place of grid, members or random.
    """

    path: Path
    base: Case
    grid: dict[str, list[Any]] | None = None
    members: list[dict[str, Any]] | None = None
    random: dict[str, Any] | None = None
    threads: int | None = None
    histories: bool = False
    chunk_size: int | None = None
    text: str = ""
    reduce: Any = None
    connect_timeout: float | None = None
    worker_timeout: float | None = None
    fatigue: Any = None
    instruction_set: str | None = None

    @property
    def kind(self) -> str:
        if self.fatigue is not None:
            return "fatigue"
        return "grid" if self.grid is not None else "members" if self.members is not None else "random"

    def with_base(self, base: Case) -> SweepSpec:
        """The same sweep from another base case (e.g. the spec's base with ``--set`` applied)."""
        return dataclasses.replace(self, base=base)

    def run(
        self,
        *,
        threads: int | None = None,
        dask: str | Client | None = None,
        chunk_size: int | None = None,
        histories: bool | None = None,
        progress: bool | Callable[[float], None] = False,
        connect_timeout: float | None = None,
        worker_timeout: float | None = None,
        journal: str | os.PathLike[str] | None = None,
        resume: bool = False,
        instruction_set: str | None = None,
    ) -> xr.Dataset:
        """:func:`sweep` of this spec; arguments given here win over the ``[options]``;
        ``instruction_set``: the hot loops' build (``None``: the spec's, else the default), as
        :func:`sweep`'s.

        A ``[fatigue]`` spec runs each sea state once on local threads and returns
        :func:`spardyn.design.line_fatigue.scatter_fatigue`'s dataset (``sea_state``, ``line``);
        ``dask``, ``histories``, ``journal`` and ``resume`` do not apply to it and are refused."""
        start = time.perf_counter()
        threads = _positive("threads", threads if threads is not None else self.threads)
        instruction_set = instruction_set if instruction_set is not None else self.instruction_set
        if self.fatigue is not None:
            refused = (("dask", dask is not None), ("histories", bool(histories)), ("journal", journal is not None))
            refused_names = [name for name, given in (*refused, ("resume", resume)) if given]
            return self._fatigue(threads, refused_names, start, instruction_set)
        chunk_size = _positive("chunk_size", chunk_size if chunk_size is not None else self.chunk_size)
        cluster = _Cluster.of(
            dask,
            connect_timeout if connect_timeout is not None else self.connect_timeout,
            worker_timeout if worker_timeout is not None else self.worker_timeout,
        )
        try:
            plan = _plan(self.base, self.grid, self.members, self.random)
        except _SpecError as error:
            raise CaseError(str(self.path), error.field, error.reason) from None
        keep = self.histories if histories is None else bool(histories)
        extra = {"spec": str(self.path), "spec_toml": self.text}
        return _execute(
            self.base, plan, threads, keep, cluster, chunk_size, progress, start, extra, journal, resume, instruction_set
        )

    def _fatigue(
        self, threads: int | None, refused: list[str], start: float, instruction_set: str | None = None
    ) -> xr.Dataset:
        """The ``[fatigue]`` spec's run: :func:`~spardyn.design.line_fatigue.scatter_fatigue`."""
        if refused:
            raise InputError(
                f"{refused[0]}: does not apply to a [fatigue] spec (its sea states run on local threads, "
                "with the tension records in memory)"
            )
        from spardyn.design.line_fatigue import scatter_fatigue

        fatigue = scatter_fatigue(self.base, self.fatigue, threads, instruction_set=instruction_set)
        fatigue.attrs.update(spec=str(self.path), wall_seconds=time.perf_counter() - start)
        return fatigue


# The keys of a random parameter's own table (spardyn.parameter_distributions): no case key ends
# in one of them, so a table holding one is a parameter's value, not a level of a dotted key.
_DISTRIBUTION_KEYS = frozenset({"distribution", "range", "mean", "std"})


def _flatten(
    table: Mapping[str, Any],
    section: str,
    prefix: str = "",
    out: dict[str, Any] | None = None,
    distributions: bool = False,
) -> dict[str, Any]:
    """``{"waves": {"height": v}}`` (an unquoted dotted key) -> ``{"waves.height": v}``, in the
    file's order. A path given twice (``"waves.height"`` quoted and ``waves.height`` plain) is a
    :class:`_SpecError` against ``section``: one of the two would be dropped. With
    ``distributions``, a table with a key of a distribution (``range``, ``distribution``, ...)
    is a value. (The spec's nesting is bounded when it is read.)"""
    out = {} if out is None else out
    for key, value in table.items():
        path = f"{prefix}.{key}" if prefix else key
        if isinstance(value, Mapping) and not (distributions and _DISTRIBUTION_KEYS & set(value)):
            _flatten(value, section, path, out, distributions)
        elif path in out:
            raise _SpecError(_quoted(section, path), "is given twice (quoted and as a dotted key): give it once")
        else:
            out[path] = value
    return out


_SPEC_KEYS = ("base", *_KINDS, "options", "reduce", "fatigue")
_OPTIONS = {
    "threads": f"an integer in [1, {_MAXIMA['threads']}]",
    "histories": "true or false",
    "chunk_size": f"an integer in [1, {_MAXIMA['chunk_size']}]",
    "connect_timeout": "a number of seconds > 0",
    "worker_timeout": "a number of seconds > 0",
    "instruction_set": " or ".join(f'"{name}"' for name in instruction_sets),
}


def _good_option(key: str, value: Any) -> bool:
    if key == "histories":
        return isinstance(value, bool)
    if key == "instruction_set":
        return value in instruction_sets
    if key in _MAXIMA:
        return _is_integer(value) and 1 <= value <= _MAXIMA[key]
    return _is_real(value) and math.isfinite(value) and value > 0


def _spec_options(raw: Any) -> dict[str, Any]:
    if not isinstance(raw, Mapping):
        raise _SpecError("options", f"must be a table, got {_kind(raw)}")
    options: dict[str, Any] = {}
    for key, value in raw.items():
        if key not in _OPTIONS:
            raise _SpecError(f"options.{key}", f"unknown key; valid keys of [options]: {', '.join(_OPTIONS)}")
        if not _good_option(key, value):
            raise _SpecError(f"options.{key}", f"must be {_OPTIONS[key]}, got {_kind(value)}")
        options[key] = value
    return options


# The overrides of each row of a scatter diagram (spardyn.design.fatigue.scatter_members).
_SEA_STATE_KEYS = ("waves.significant_height", "waves.peak_period")


def _fatigue_spec(
    path: Path, base: Case, table: Mapping[str, Any], options: Mapping[str, Any], text: str
) -> SweepSpec:
    """A spec whose ``[fatigue]`` scatter diagram gives the members, one run a sea state: no
    other member description, no ``[reduce]``, and of the ``[options]`` only ``threads`` (the
    sea states run on local threads with their tension records, not through the ensemble)."""
    from spardyn.design.fatigue import fatigue_spec

    source = str(path)
    for key in (*_KINDS, "reduce"):
        if key in table:
            raise CaseError(source, key, "not with [fatigue]: its scatter diagram gives the members, one a sea state")
    for key in options:
        if key not in ("threads", "instruction_set"):
            raise CaseError(
                source,
                f"options.{key}",
                "does not apply to a [fatigue] spec (of [options], only threads and instruction_set do)",
            )
    fatigue = fatigue_spec(table["fatigue"], source)
    for key in _SEA_STATE_KEYS:
        try:
            base.get(key)
        except KeyError:
            raise CaseError(
                source,
                "fatigue.scatter",
                f"its sea states set {key}, which case {base.name} does not have "
                '(an irregular sea: waves.kind = "jonswap" or "pierson_moskowitz")',
            ) from None
    return SweepSpec(
        path=path,
        base=base,
        threads=options.get("threads"),
        text=text,
        fatigue=fatigue,
        instruction_set=options.get("instruction_set"),
    )


def load_sweep_spec(path: str | os.PathLike[str]) -> SweepSpec:
    """Read and check a sweep spec (TOML; see the module documentation).

    ``base`` is a shipped case name or a case file, relative to the spec's directory. Exactly
    one of ``[grid]``, ``[random]`` or ``[[members]]``; parameter paths may be quoted
    (``"waves.height" = [...]``) or plain dotted keys. Each grid or random parameter must name a
    value of the base case, and the grid and random values are checked here; the members'
    overrides are checked member by member when the sweep runs. A ``[fatigue]`` table
    (docs/design.md) stands in their place: its scatter diagram's rows are the members.

    Raises :class:`~spardyn.errors.CaseError` naming the spec file and the key (or the base
    case file, when that is what does not validate).
    """
    path = Path(path)
    source = str(path)
    # As a case file is read: a regular file of at most 16 MiB, nested at most 32 levels.
    file = _read(path, None, None, kind="sweep spec")
    text = file.text
    table = _parse_toml(file, kind="sweep spec")
    try:
        for key in table:
            if key not in _SPEC_KEYS:
                raise _SpecError(key, f"unknown key; valid keys of a sweep spec: {', '.join(_SPEC_KEYS)}")
        name = table.get("base")
        if not isinstance(name, str) or not name.strip():
            reason = "required key missing" if name is None else f"must be a case name or path, got {_kind(name)}"
            raise _SpecError("base", f"{reason} (a shipped case such as paper-A, or a case file)")
        options = _spec_options(table.get("options", {}))
        grid = _flatten(table["grid"], "grid") if isinstance(table.get("grid"), Mapping) else table.get("grid")
        members = table.get("members")
        if isinstance(members, list):
            members = [
                _flatten(member, f"members[{index}]") if isinstance(member, Mapping) else member
                for index, member in enumerate(members)
            ]
        random = table.get("random")
        if isinstance(random, Mapping) and isinstance(random.get("parameters"), Mapping):
            random = {**random, "parameters": _flatten(random["parameters"], "random.parameters", distributions=True)}
    except _SpecError as error:
        raise CaseError(source, error.field, error.reason) from None

    shipped = not (name.endswith(".toml") or "/" in name or os.sep in name)
    try:
        base = load_case(name if shipped else path.parent / name)
    except CaseError as error:
        if error.field:  # a value of the base case: its own file and field say it best
            raise
        raise CaseError(source, "base", f"{error.file}: {error.reason}") from None
    if "fatigue" in table:
        return _fatigue_spec(path, base, table, options, text)
    try:
        plan = _plan(base, grid, members, random)  # checks the description now, not at run time
    except _SpecError as error:
        raise CaseError(source, error.field, error.reason) from None
    reduce = None
    if "reduce" in table:  # design extremes over seeds (docs/design.md)
        from spardyn.design.extremes import reduce_spec

        reduce = reduce_spec(table["reduce"], source)
        reduce.check(dict(zip(plan.dims, plan.shape, strict=True)), source, NUMERIC_VARIABLES)
    return SweepSpec(
        path=path,
        base=base,
        grid=grid if plan.kind == "grid" else None,
        members=plan.overrides if plan.kind == "members" else None,
        random=random if plan.kind == "random" else None,
        threads=options.get("threads"),
        histories=options.get("histories", False),
        chunk_size=options.get("chunk_size"),
        connect_timeout=options.get("connect_timeout"),
        worker_timeout=options.get("worker_timeout"),
        instruction_set=options.get("instruction_set"),
        text=text,
        reduce=reduce,
    )

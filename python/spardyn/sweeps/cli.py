"""The ``spardyn sweep`` command: the sweep's terminal side (its progress bar, the table or JSON
on stdout, warnings on stderr); the library beneath it takes callbacks and prints nothing."""

from __future__ import annotations

import argparse
import contextlib
import json
import shutil
import sys
from collections.abc import Callable, Iterator
from pathlib import Path
from typing import TYPE_CHECKING

from spardyn._format import jsonable
from spardyn.cases import load_case
from spardyn.commands._common import netcdf_format
from spardyn.errors import InputError
from spardyn.outputs import check_file
from spardyn.sweeps.journal import journal_path, kept_members
from spardyn.sweeps.netcdf import write_netcdf
from spardyn.sweeps.spec import SweepSpec, load_sweep_spec
from spardyn.sweeps.table import _warned, sweep_summary, sweep_table

if TYPE_CHECKING:
    import xarray as xr


@contextlib.contextmanager
def member_bar(total: int, description: str) -> Iterator[Callable[[float], None]]:
    """A ``progress(fraction)`` callable drawing a tqdm bar of ``total`` members on stderr; the
    bar closes when the ``with`` block ends."""
    from tqdm import tqdm

    with tqdm(total=total, desc=description, unit="member", file=sys.stderr, leave=False) as bar:

        def update(fraction: float) -> None:
            done = round(fraction * total)
            if done > bar.n:
                bar.update(done - bar.n)

        yield update


def _report_warnings(dataset: xr.Dataset) -> None:
    """One line on stderr for the members with physically doubtful input, naming the first."""
    warning, warned = _warned(dataset)
    if len(warned):
        first = int(warned[0])
        print(
            f"spardyn: warning: {len(warned)} of {warning.size} members have physically doubtful input "
            f"(the dataset's warning variable); member {first}: {warning[first]}",
            file=sys.stderr,
        )


def _fatigue(
    spec: SweepSpec, threads: int | None, out: Path | None, as_json: bool, instruction_set: str | None = None
) -> int:
    """A ``[fatigue]`` spec: each sea state run once, every line's damage and life; the table
    (or ``--json``: ``spec``, ``out`` and ``fatigue``) on stdout, the dataset into ``out``."""
    from spardyn.design.line_fatigue import fatigue_summary, fatigue_table

    fatigue = spec.run(threads=threads, instruction_set=instruction_set)
    if out is not None:
        write_netcdf(fatigue, out)
    if as_json:
        summary = {"spec": str(spec.path), "out": out, "fatigue": fatigue_summary(fatigue)}
        print(json.dumps(jsonable(summary), allow_nan=False))
    else:
        print(fatigue_table(fatigue))
    if out is not None:
        print(f"wrote {out}", file=sys.stderr)
    return 0


def main(args: argparse.Namespace) -> int:
    """``spardyn sweep SPEC.toml [--case NAME|PATH] [--set ...] [--threads N] [--dask ADDRESS]
    [--instruction-set NAME] [--out FILE.nc [--resume]] [--json]``.

    ``args`` has ``spec``, ``threads``, ``dask``, ``out`` and ``json`` (and ``case``: a base
    case instead of the spec's; ``set``: overrides applied to the base case;
    ``instruction_set``: the hot loops' build, ``None`` for the default;
    ``connect_timeout`` and ``worker_timeout``: seconds, over the spec's ``[options]``;
    ``resume``). With ``out``, each finished chunk is kept in the journal ``OUT.journal`` as the
    sweep goes (:mod:`spardyn.sweeps.journal`), removed once ``out`` is written; ``resume``
    takes what an interrupted run of the same sweep kept there and computes the rest. Returns
    the exit status: 0 when the sweep ran (failed members are reported, not fatal), 2 on a bad
    spec, 130 when interrupted. A ``[fatigue]`` spec runs its sea states on local threads and
    prints each line's fatigue (:func:`_fatigue`); ``--dask`` and ``--resume`` do not apply.
    """
    out = getattr(args, "out", None)
    resume = bool(getattr(args, "resume", False))
    try:
        if resume and out is None:
            raise InputError("--resume: needs --out FILE.nc (the journal is kept beside it)")
        spec = load_sweep_spec(args.spec)
        overrides = getattr(args, "set", None) or []
        case = getattr(args, "case", None)
        if case is not None:  # --case: this base case instead of the spec's
            spec = spec.with_base(load_case(case, overrides))
        elif overrides:
            spec = spec.with_base(spec.base.with_overrides(overrides))
        if spec.fatigue is not None:
            for flag, given in (("--dask", args.dask is not None), ("--resume", resume)):
                if given:
                    raise InputError(f"{flag}: does not apply to a [fatigue] spec (it runs on local threads)")
        if out is not None:  # before the run, not after it
            check_file(out, "--out")
    except InputError as error:
        print(f"spardyn: error: {error}", file=sys.stderr)
        return 2
    instruction_set = getattr(args, "instruction_set", None)
    if spec.fatigue is not None:
        return _fatigue(spec, args.threads, out, args.json, instruction_set)
    journal = None if out is None else journal_path(out)
    if resume and journal is not None and journal.is_dir():
        print(f"spardyn: resuming from {journal}: {kept_members(journal)} members kept", file=sys.stderr)
    try:
        dataset = spec.run(
            threads=args.threads,
            dask=args.dask,
            progress=sys.stderr.isatty(),
            connect_timeout=getattr(args, "connect_timeout", None),
            worker_timeout=getattr(args, "worker_timeout", None),
            journal=journal,
            resume=resume,
            instruction_set=instruction_set,
        )
    except KeyboardInterrupt:
        kept = f"; the finished members are kept in {journal} (--resume)" if journal is not None else ""
        print(f"spardyn: sweep interrupted{kept}", file=sys.stderr)
        return 130
    extremes = None if spec.reduce is None else spec.reduce.apply(dataset, spec.base)
    if out is not None:
        write_netcdf(
            dataset if extremes is None else dataset.merge(extremes),
            out,
            format=netcdf_format(args),
            history=getattr(args, "command_line", None),
        )
        if journal is not None:
            shutil.rmtree(journal, ignore_errors=True)
    _report_warnings(dataset)
    if args.json:
        summary = {**sweep_summary(dataset), "spec": str(spec.path), "out": out}
        if extremes is not None:
            from spardyn.design.extremes import extremes_summary

            summary["extremes"] = extremes_summary(extremes)
        print(json.dumps(jsonable(summary), allow_nan=False))
    else:
        print(sweep_table(dataset, degrees=bool(getattr(args, "degrees", False))))
        if extremes is not None:
            from spardyn.design.extremes import extremes_table

            print(extremes_table(extremes))
    if out is not None:
        print(f"wrote {out}", file=sys.stderr)
    return 0

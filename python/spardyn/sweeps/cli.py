"""The ``spardyn sweep`` command: the sweep's terminal side (its progress bar, the table or JSON
on stdout, warnings on stderr); the library beneath it takes callbacks and prints nothing."""

from __future__ import annotations

import argparse
import contextlib
import json
import sys
from collections.abc import Callable, Iterator
from pathlib import Path
from typing import TYPE_CHECKING

from spardyn._format import jsonable
from spardyn.errors import InputError
from spardyn.sweeps.netcdf import write_netcdf
from spardyn.sweeps.spec import load_sweep_spec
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


def main(args: argparse.Namespace) -> int:
    """``spardyn sweep SPEC.toml [--threads N] [--dask ADDRESS] [--out FILE.nc] [--json]``.

    ``args`` has ``spec``, ``threads``, ``dask``, ``out`` and ``json`` (and ``set``: overrides
    applied to the spec's base case; ``connect_timeout`` and ``worker_timeout``: seconds, over
    the spec's ``[options]``). Returns the exit status: 0 when the sweep ran (failed
    members are reported, not fatal), 2 on a bad spec, 130 when interrupted.
    """
    out = getattr(args, "out", None)
    try:
        spec = load_sweep_spec(args.spec)
        overrides = getattr(args, "set", None)
        if overrides:
            spec = spec.with_base(spec.base.with_overrides(overrides))
        if out is not None and not Path(out).parent.is_dir():  # before the run, not after it
            raise InputError(f"--out {out}: no such directory {Path(out).parent}")
    except InputError as error:
        print(f"spardyn: error: {error}", file=sys.stderr)
        return 2
    try:
        dataset = spec.run(
            threads=args.threads,
            dask=args.dask,
            progress=sys.stderr.isatty(),
            connect_timeout=getattr(args, "connect_timeout", None),
            worker_timeout=getattr(args, "worker_timeout", None),
        )
    except KeyboardInterrupt:
        print("spardyn: sweep interrupted", file=sys.stderr)
        return 130
    if out is not None:
        write_netcdf(dataset, out)
    _report_warnings(dataset)
    if args.json:
        print(json.dumps(jsonable({**sweep_summary(dataset), "spec": str(spec.path), "out": out}), allow_nan=False))
    else:
        print(sweep_table(dataset))
    if out is not None:
        print(f"wrote {out}", file=sys.stderr)
    return 0

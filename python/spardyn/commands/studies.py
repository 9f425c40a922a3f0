"""``spardyn reproduce``, ``spardyn sweep`` and ``spardyn sensitivity``: the studies of many
runs (the paper's section 11, parametric sweeps, global sensitivity)."""

from __future__ import annotations

import argparse
import sys
from pathlib import Path
from typing import Any

from spardyn.commands._common import (
    DEFAULT_CASE,
    add_case_options,
    add_degrees_option,
    add_instruction_set_option,
    add_netcdf3_option,
    dispatch,
    positive_int,
    print_json,
)
from spardyn.errors import InputError
from spardyn.terminal import progress_callback


def register(commands: Any) -> None:
    reproduce = commands.add_parser("reproduce", help="run the paper's cases and compare with its tables")
    add_case_options(reproduce)
    reproduce.add_argument("--out", type=Path, metavar="DIR", help="write the comparison and figures here")
    reproduce.add_argument("--json", action="store_true", help="print the comparison as one JSON object")
    reproduce.add_argument("--quick", action="store_true", help="shorter runs, for a smoke test")
    add_instruction_set_option(reproduce)
    reproduce.set_defaults(handler=_reproduce)

    sweep = commands.add_parser("sweep", help="run a parameter sweep described by a TOML file")
    add_case_options(sweep, "as the base case, instead of the spec's base (default: the spec's)")
    sweep.set_defaults(case=None)  # only a --case given replaces the spec's base
    sweep.add_argument("spec", type=Path, metavar="SPEC.toml", help="the sweep description")
    sweep.add_argument("--threads", type=positive_int, metavar="N", help="worker threads of the local run (default: all cores); with --dask, threads per task (default 1)")
    sweep.add_argument("--dask", metavar="ADDRESS", help="run on this dask distributed scheduler")
    sweep.add_argument("--connect-timeout", type=float, metavar="SECONDS", help="with --dask ADDRESS, seconds to reach the scheduler (default 5)")
    sweep.add_argument("--worker-timeout", type=float, metavar="SECONDS", help="with --dask, seconds the sweep waits while the cluster has no worker (default 60)")
    sweep.add_argument(
        "--out",
        type=Path,
        metavar="FILE.nc",
        help="write the sweep's dataset here (finished members kept in FILE.nc.journal as it goes)",
    )
    sweep.add_argument(
        "--resume",
        action="store_true",
        help="with --out, take the members an interrupted run kept in FILE.nc.journal and compute the rest",
    )
    sweep.add_argument("--json", action="store_true", help="print the sweep's summary as one JSON object")
    add_instruction_set_option(sweep)
    add_degrees_option(sweep)
    add_netcdf3_option(sweep)
    sweep.set_defaults(handler=dispatch("spardyn.sweeps"))

    sensitivity = commands.add_parser("sensitivity", help="global sensitivity (Sobol or Morris) described by a TOML file")
    add_case_options(sensitivity)
    sensitivity.add_argument("spec", type=Path, metavar="SPEC.toml", help="the study (docs/design.md)")
    sensitivity.add_argument("--method", choices=("sobol", "morris"), help="replace the spec's method")
    sensitivity.add_argument("--threads", type=positive_int, metavar="N", help="worker threads of the local run (default: all cores); with --dask, threads per task (default 1)")
    sensitivity.add_argument("--dask", metavar="ADDRESS", help='run on this dask distributed scheduler ("local": a local cluster)')
    sensitivity.add_argument("--out", type=Path, metavar="FILE.nc", help="write the members' sweep dataset here")
    sensitivity.add_argument("--json", action="store_true", help="print the indices as one JSON object")
    sensitivity.add_argument("--plot", type=Path, metavar="FILE", help="draw the indices into an image file")
    add_instruction_set_option(sensitivity)
    sensitivity.set_defaults(handler=dispatch("spardyn.design.sensitivity_report"))


def _reproduce(args: argparse.Namespace) -> int:
    """``spardyn reproduce``: the paper's section 11 beside ours (:mod:`spardyn.reproduce`, which
    prints nothing); prints its tables (or ``--json``) and the files it wrote."""
    if args.case not in (None, DEFAULT_CASE):
        raise InputError(
            "reproduce runs the paper's shipped cases; --case does not apply (use --set to change them all)"
        )
    from spardyn import reproduce

    with progress_callback("reproducing Agarwal & Jain (2003)") as progress:
        report = reproduce.reproduce(
            args.out,
            quick=args.quick,
            progress=progress,
            overrides=tuple(args.set or ()),
            instruction_set=args.instruction_set,
        )
    if args.json:
        print_json(report)
    else:
        print(reproduce.terminal_tables(report))
    for written in report.get("files", {}).values():
        for path in written if isinstance(written, list) else [written]:
            print(f"wrote {path}", file=sys.stderr)
    return 0

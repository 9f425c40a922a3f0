"""``spardyn run``: one case in the time domain, its summary, and with ``--out`` its files."""

from __future__ import annotations

import argparse
import sys
from pathlib import Path
from typing import Any

from spardyn.commands._common import (
    add_case_options,
    add_degrees_option,
    add_instruction_set_option,
    add_netcdf3_option,
    load,
    netcdf_format,
    print_json,
)
from spardyn.results import run_summary, summary_table, tension_table
from spardyn.spectra import DRAG_MODELS
from spardyn.terminal import progress_callback


def register(commands: Any) -> None:
    run = commands.add_parser("run", help="simulate a case and summarise its steady-state response")
    add_case_options(run)
    run.add_argument(
        "--out",
        type=Path,
        metavar="DIR",
        help="write timeseries.nc, summary.json and figures here (a new or empty directory)",
    )
    run.add_argument(
        "--force",
        action="store_true",
        help="with --out, write into a directory that is not empty: an earlier run's files are replaced or removed",
    )
    run.add_argument("--json", action="store_true", help="print the summary as one JSON object (SI, rad)")
    run.add_argument(
        "--rao-drag",
        choices=DRAG_MODELS,
        default="linearized",
        help="drag of the frequency-domain RAO drawn with --out for an irregular sea (default: linearized)",
    )
    add_instruction_set_option(run)
    add_degrees_option(run)
    add_netcdf3_option(run)
    run.set_defaults(handler=handle)


def handle(args: argparse.Namespace) -> int:
    case = load(args)
    if args.out is not None:  # before the run, not after it
        from spardyn.outputs import check_directory
        from spardyn.results import OUTPUT_FILES, output_files

        check_directory(args.out, "--out", output_files(case), force=args.force, ours=OUTPUT_FILES)
    from spardyn.simulation import simulate

    with progress_callback(f"simulating {case.name}") as progress:
        result = simulate(case, progress=progress, instruction_set=args.instruction_set)
    if args.json:
        print_json(run_summary(result))
    else:
        window = case.native()["simulation"]["output_window"]
        print(f"case {case.name} ({case.source}): response over t = {window[0]:g} to {window[1]:g} s")
        print(summary_table(result.summary, degrees=getattr(args, "degrees", False)))
        print("\nline tensions (kN; tz in s)")
        print(tension_table(result.statistics["tensions"]))
        elevation = result.statistics["wave_elevation"]
        print(
            f"\nwave elevation at the spar: Hs {elevation['hs']:.4g} m (4 sigma), Tp {elevation['tp']:.4g} s, "
            f"Tz {elevation['tz']:.4g} s, max {elevation['max']:.4g} m"
        )
    if args.out is not None:
        written = write_run(result, args)
        for path in written.values():
            print(f"wrote {path}", file=sys.stderr)
    return 0


def write_run(result: Any, args: argparse.Namespace) -> dict[str, Path]:
    from spardyn.results import write_outputs

    return write_outputs(
        result,
        args.out,
        rao_drag=args.rao_drag,
        netcdf_format=netcdf_format(args),
        history=getattr(args, "command_line", None),
    )

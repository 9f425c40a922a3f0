"""``spardyn rao``: the frequency-domain RAO of a case, printed and written as netCDF, CSV or a
WAMIT ``.4`` table (:mod:`spardyn.rao_files`)."""

from __future__ import annotations

import argparse
import math
import sys
from pathlib import Path
from typing import Any

import numpy as np

from spardyn.commands._common import (
    add_case_options,
    add_degrees_option,
    add_netcdf3_option,
    load,
    netcdf_format,
    print_json,
)
from spardyn.spectra import DRAG_MODELS

DEFAULT_PERIODS = "2:500:200"
"""200 periods from 2 s to 500 s, evenly spaced in log(period): the wave band and the slow
surge, sway and yaw resonances of a deep-water spar."""

_MAXIMUM_PERIODS = 100_000


def parse_periods(spec: str) -> np.ndarray:
    """``--periods``: ``"P1,P2,..."`` (s), or ``"START:STOP:COUNT"``: COUNT periods from START
    to STOP evenly spaced in log(period). Raises ``argparse.ArgumentTypeError``."""
    try:
        if ":" in spec:
            start_text, stop_text, count_text = spec.split(":")
            start, stop, count = float(start_text), float(stop_text), int(count_text)
            if not (math.isfinite(start) and math.isfinite(stop) and 0.0 < start < stop):
                raise argparse.ArgumentTypeError(f"START:STOP must be finite with 0 < START < STOP, got {spec!r}")
            if not 2 <= count <= _MAXIMUM_PERIODS:
                raise argparse.ArgumentTypeError(f"COUNT must be in [2, {_MAXIMUM_PERIODS}], got {count}")
            return np.geomspace(start, stop, count)
        periods = np.array([float(part) for part in spec.split(",")])
    except ValueError:
        raise argparse.ArgumentTypeError(
            f"expected periods in s as P1,P2,... or START:STOP:COUNT, e.g. 5,10,20 or 2:500:200, got {spec!r}"
        ) from None
    if not (np.all(np.isfinite(periods)) and np.all(periods > 0.0)):
        raise argparse.ArgumentTypeError(f"periods must be finite and > 0 s, got {spec!r}")
    return periods


def register(commands: Any) -> None:
    rao = commands.add_parser(
        "rao", help="the frequency-domain RAO (linearized drag) as a table, netCDF, CSV or WAMIT .4 file"
    )
    add_case_options(rao)
    rao.add_argument(
        "--periods",
        type=parse_periods,
        default=parse_periods(DEFAULT_PERIODS),
        metavar="P1,P2,...|START:STOP:COUNT",
        help=f"wave periods in s (default {DEFAULT_PERIODS}: 200 periods from 2 to 500 s, log-spaced)",
    )
    rao.add_argument("--drag", choices=DRAG_MODELS, default="linearized", help="the drag (default: linearized)")
    rao.add_argument("--out", type=Path, metavar="FILE", help="write the RAO here: netCDF (CF-1.10), or CSV with --csv")
    rao.add_argument("--csv", action="store_true", help="write --out as CSV: one row a period, amplitude and phase per DOF")
    rao.add_argument("--wamit", type=Path, metavar="FILE.4", help="write the RAO as a WAMIT .4 table (docs/outputs.md)")
    rao.add_argument("--json", action="store_true", help="print the RAO as one JSON object (SI, rad)")
    add_degrees_option(rao, "the printed table and the CSV")
    add_netcdf3_option(rao)
    rao.set_defaults(handler=handle)


def handle(args: argparse.Namespace) -> int:
    from spardyn.errors import InputError
    from spardyn.outputs import check_file

    case = load(args)
    if args.csv and args.out is None:
        raise InputError("--csv: needs --out FILE (the CSV is written there)")
    for flag, path in (("--out", args.out), ("--wamit", args.wamit)):
        if path is not None:
            check_file(path, flag)
    from spardyn import rao_files
    from spardyn.spectra import rao

    periods = np.sort(args.periods)[::-1]
    response = rao(case, 1.0 / periods, drag=args.drag)
    if args.json:
        values = response.values
        print_json(
            {
                "case": case.name,
                "drag": args.drag,
                "period_s": periods,
                "frequency_Hz": 1.0 / periods,
                **{
                    dof: {"amplitude": np.abs(values[:, index]), "phase_rad": np.angle(values[:, index])}
                    for index, dof in enumerate(response["dof"].values.tolist())
                },
            }
        )
    else:
        print(f"RAO of case {case.name} ({case.source}), drag {args.drag}, per metre of wave amplitude")
        print(rao_files.rao_table(response, degrees=args.degrees))
    if args.out is not None:
        if args.csv:
            rao_files.write_rao_csv(response, args.out, degrees=args.degrees)
        else:
            rao_files.save_rao(
                response, args.out, case, format=netcdf_format(args), history=getattr(args, "command_line", None)
            )
        print(f"wrote {args.out}", file=sys.stderr)
    if args.wamit is not None:
        rao_files.write_wamit4(response, args.wamit, heading=float(case.get("waves.heading")))
        print(f"wrote {args.wamit}", file=sys.stderr)
    return 0

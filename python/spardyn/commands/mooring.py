"""``spardyn mooring``: one line's force-excursion curve (Fig. 7), its table, CSV and figure,
and the lines' profiles."""

from __future__ import annotations

import argparse
import csv
import math
import sys
from pathlib import Path
from typing import Any

import numpy as np

from spardyn._format import jsonable
from spardyn.cases import Case
from spardyn.commands._common import add_case_options, index_argument, load, print_json

_MAXIMUM_POINTS = 1_000_001


def parse_excursions(spec: str) -> np.ndarray:
    """``"START:STOP:STEP"`` (m) -> the excursions from START by STEP, STOP included when it
    falls on the grid (to a relative 1e-9). Raises ``argparse.ArgumentTypeError``."""
    parts = spec.split(":")
    try:
        if len(parts) != 3:
            raise ValueError
        start, stop, step = (float(part) for part in parts)
    except ValueError:
        raise argparse.ArgumentTypeError(f"expected START:STOP:STEP in m, e.g. -60:60:1, got {spec!r}") from None
    if not all(math.isfinite(value) for value in (start, stop, step)):
        raise argparse.ArgumentTypeError(f"START, STOP and STEP must be finite numbers, got {spec!r}")
    if step <= 0.0:
        raise argparse.ArgumentTypeError(f"STEP must be > 0, got {step:g}")
    if stop < start:
        raise argparse.ArgumentTypeError(f"STOP must not be less than START, got {start:g}:{stop:g}")
    intervals = (stop - start) / step
    count = math.floor(intervals + 1e-9 * max(1.0, intervals)) + 1
    if count > _MAXIMUM_POINTS:
        shown = count if count < 10**12 else f"{count:.6g}"  # not a 300-digit integer
        raise argparse.ArgumentTypeError(f"{spec!r} gives {shown} excursions, more than {_MAXIMUM_POINTS}")
    excursions = start + step * np.arange(count, dtype=np.float64)
    excursions[-1] = min(excursions[-1], stop)  # a rounded grid must not overshoot STOP
    return excursions


def register(commands: Any) -> None:
    mooring = commands.add_parser("mooring", help="force-excursion curve of one mooring line (Fig. 7)")
    add_case_options(mooring)
    mooring.add_argument(
        "--excursions",
        type=parse_excursions,
        default=parse_excursions("-60:60:1"),
        metavar="START:STOP:STEP",
        help="fairlead excursions in m (default -60:60:1, STOP included)",
    )
    mooring.add_argument("--json", action="store_true", help="print the curve as one JSON object")
    mooring.add_argument("--csv", type=Path, metavar="FILE", help="write the curve as CSV")
    mooring.add_argument("--plot", type=Path, metavar="FILE", help="draw the curve (Fig. 7) into an image file")
    mooring.add_argument(
        "--line",
        type=index_argument("line"),
        default=0,
        metavar="N",
        help="the line whose curve: 0, 1, ... in the case's order (default 0)",
    )
    mooring.add_argument(
        "--profile",
        type=Path,
        metavar="FILE",
        help="draw the lines' shapes at the still-water equilibrium into an image file",
    )
    mooring.set_defaults(handler=handle)


_INITIAL_ROWS = (
    ("horizontal_force_N", "horizontal force", 1e-3, "kN"),
    ("vertical_force_N", "vertical force", 1e-3, "kN"),
    ("grounded_length_m", "grounded length", 1.0, "m"),
    ("anchor_radius_m", "anchor radius", 1.0, "m"),
    ("span_m", "span", 1.0, "m"),
    ("fairlead_height_m", "fairlead height", 1.0, "m"),
    ("mooring_line_length_m", "mooring line length", 1.0, "m"),
)


def _format_initial(initial: dict[str, Any]) -> list[str]:
    lines = ["initial configuration of one line:"]
    for key, label, scale, unit in _INITIAL_ROWS[:2]:
        if key in initial:
            lines.append(f"  {label:<22}{initial[key] * scale:12.6g} {unit}")
    for segment, length in dict(initial.get("hanging_length_m", {})).items():
        lines.append(f"  {'hanging ' + segment:<22}{length:12.6g} m")
    for key, label, scale, unit in _INITIAL_ROWS[2:]:
        if key in initial:
            lines.append(f"  {label:<22}{initial[key] * scale:12.6g} {unit}")
    return lines


def mooring_table(case: Case, curve: dict[str, Any]) -> str:
    """The text the ``mooring`` command prints: the initial configuration, then the curve."""
    lines = [f"case {case.name} ({case.source})", *_format_initial(curve["initial"]), ""]
    if "line" in curve:
        lines.append(f"force-excursion curve of line {curve['line']}:")
    lines.append(f"{'excursion (m)':>13}  {'H (kN)':>12}  {'V (kN)':>12}  regime")
    for excursion, horizontal, vertical, regime in zip(
        curve["excursion_m"], curve["horizontal_force_N"], curve["vertical_force_N"], curve["regime"], strict=True
    ):
        lines.append(f"{excursion:13.6g}  {horizontal / 1e3:12.1f}  {vertical / 1e3:12.1f}  {regime}")
    return "\n".join(lines)


_CURVE_COLUMNS = (
    "excursion_m",
    "horizontal_force_N",
    "vertical_force_N",
    "horizontal_stiffness_N_per_m",
    "vertical_stiffness_N_per_m",
    "regime",
    "touchdown_segment",
)


def write_curve_csv(curve: dict[str, Any], path: Path) -> None:
    """Write a force-excursion curve as CSV, one row an excursion."""
    columns = [column for column in _CURVE_COLUMNS if column in curve]
    with path.open("w", newline="", encoding="utf-8") as file:
        writer = csv.writer(file)
        writer.writerow(columns)
        for row in zip(*(jsonable(curve[column]) for column in columns), strict=True):
            writer.writerow(["" if value is None else value for value in row])


def handle(args: argparse.Namespace) -> int:
    case = load(args)
    from spardyn.outputs import check_file

    if args.csv is not None:
        check_file(args.csv, "--csv")
    if args.plot is not None:
        from spardyn import plots

        plots.check_image_path(args.plot, "--plot")
        check_file(args.plot, "--plot")
    from spardyn import mooring

    curve = {"line": args.line, **mooring.curve(case, args.excursions, args.line)}
    if args.json:
        print_json({"case": case.name, **curve})
    else:
        print(mooring_table(case, curve))
    from spardyn.outputs import replacing

    if args.csv is not None:
        with replacing(args.csv) as partial:
            write_curve_csv(curve, partial)
        print(f"wrote {args.csv}", file=sys.stderr)
    if args.plot is not None:
        force = curve["initial"]["horizontal_force_N"]
        with replacing(args.plot) as partial:
            plots.force_excursion({f"H0 = {force / 1e3:g} kN": curve}, partial)
        print(f"wrote {args.plot}", file=sys.stderr)
    if args.profile is not None:
        mooring.profile_figure(case, path=args.profile)
        print(f"wrote {args.profile}", file=sys.stderr)
    return 0

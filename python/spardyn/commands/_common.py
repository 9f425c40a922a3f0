"""What the subcommands share: ``--case``/``--set``, argument types, loading the case, JSON out,
and the unit convention of the printed tables (SI with angles in rad; ``--degrees`` shows the
rotations in degrees)."""

from __future__ import annotations

import argparse
import importlib
import json
import math
import shlex
from collections.abc import Callable, Sequence
from typing import Any

from spardyn._format import jsonable
from spardyn._native import instruction_sets
from spardyn.cases import Case, load_case

DEFAULT_CASE = "paper-A"


def add_case_options(parser: argparse.ArgumentParser, case_help: str = f"(default: {DEFAULT_CASE})") -> None:
    """``--case NAME|PATH`` and repeatable ``--set DOTTED.PATH=VALUE``."""
    parser.add_argument(
        "--case",
        default=DEFAULT_CASE,
        metavar="NAME|PATH",
        help=f"a shipped case name or a TOML case file {case_help}",
    )
    parser.add_argument(
        "--set",
        action="append",
        default=[],
        metavar="DOTTED.PATH=VALUE",
        dest="set",
        help="override a case value, e.g. --set waves.height=5 (repeatable)",
    )


def add_instruction_set_option(parser: argparse.ArgumentParser) -> None:
    """``--instruction-set NAME``: the hot loops' build of the runs (``args.instruction_set``,
    ``None`` for the default). One the processor lacks is the core's ``InputError``."""
    parser.add_argument(
        "--instruction-set",
        choices=instruction_sets,
        metavar="NAME",
        help=(
            "the hot loops' build: baseline, avx2 or avx512 (default: SPARDYN_ISA, else the best the processor "
            "has); the results record it"
        ),
    )


def add_degrees_option(parser: argparse.ArgumentParser, what: str = "the printed table") -> None:
    """``--degrees``: rotations in degrees in ``what`` (files and JSON stay in rad)."""
    parser.add_argument(
        "--degrees",
        action="store_true",
        help=f"show roll, pitch and yaw in degrees in {what} (default rad; JSON and files stay SI, rad)",
    )


def add_netcdf3_option(parser: argparse.ArgumentParser) -> None:
    """``--netcdf3``: the old netCDF-3 file instead of netCDF4."""
    parser.add_argument(
        "--netcdf3",
        action="store_true",
        help="write netCDF-3 (64-bit offset, uncompressed) instead of netCDF4/HDF5, for tools that read nothing newer",
    )


def netcdf_format(args: argparse.Namespace) -> str:
    return "NETCDF3_64BIT" if getattr(args, "netcdf3", False) else "NETCDF4"


def command_line(argv: Sequence[str]) -> str:
    """The command as a shell would take it back, for a file's ``history``."""
    return shlex.join(["spardyn", *argv])


def index_argument(what: str) -> Callable[[str], int]:
    """An argparse type: an index 0, 1, ... of a ``what`` (a line, a row)."""

    def parse(text: str) -> int:
        try:
            index = int(text)
        except ValueError:
            index = -1
        if index < 0:
            raise argparse.ArgumentTypeError(f"must be a {what} index 0, 1, ..., got {text!r}")
        return index

    return parse


def positive_int(text: str) -> int:
    try:
        value = int(text)
    except ValueError:
        raise argparse.ArgumentTypeError(f"expected a whole number, got {text!r}") from None
    if value < 1:
        raise argparse.ArgumentTypeError(f"must be at least 1, got {value}")
    return value


def positive_float(text: str) -> float:
    try:
        value = float(text)
    except ValueError:
        raise argparse.ArgumentTypeError(f"expected a number, got {text!r}") from None
    if not (math.isfinite(value) and value > 0.0):
        raise argparse.ArgumentTypeError(f"must be a finite number > 0, got {text}")
    return value


def load(args: argparse.Namespace) -> Case:
    return load_case(args.case, args.set)


def print_json(value: Any) -> None:
    print(json.dumps(jsonable(value), allow_nan=False))


def dispatch(module: str) -> Callable[[argparse.Namespace], int]:
    """A handler that runs ``module.main(args)`` (imported only when the command runs)."""

    def handler(args: argparse.Namespace) -> int:
        status = importlib.import_module(module).main(args)
        return 0 if status is None else int(status)

    return handler

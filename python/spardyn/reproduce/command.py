"""``spardyn reproduce``: the command's terminal layer. It checks the arguments, draws the
progress bar, calls :func:`spardyn.reproduce.reproduce` and prints the tables (or ``--json``) and
the files written; the library it calls prints nothing."""

from __future__ import annotations

import argparse
import json
import sys

from spardyn._format import jsonable
from spardyn.errors import InputError
from spardyn.reproduce.report import terminal_tables
from spardyn.reproduce.reproduction import reproduce
from spardyn.terminal import progress_callback

__all__ = ["main"]


def main(args: argparse.Namespace) -> int:
    """The ``spardyn reproduce`` command (``args``: ``out``, ``json``, ``quick``, ``case``,
    ``set``); returns the exit status."""
    if getattr(args, "case", "paper-A") not in (None, "paper-A"):
        raise InputError(
            "reproduce runs the paper's shipped cases; --case does not apply (use --set to change them all)"
        )
    overrides = tuple(getattr(args, "set", None) or ())
    with progress_callback("reproducing Agarwal & Jain (2003)") as progress:
        report = reproduce(args.out, quick=args.quick, progress=progress, overrides=overrides)
    if args.json:
        print(json.dumps(jsonable(report), allow_nan=False))
    else:
        print(terminal_tables(report))
    for path in report.get("files", {}).values():
        for item in path if isinstance(path, list) else [path]:
            print(f"wrote {item}", file=sys.stderr)
    return 0

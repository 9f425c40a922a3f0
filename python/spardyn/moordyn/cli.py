"""``spardyn import moordyn``: the command's output, on stdout or into a file."""

from __future__ import annotations

import argparse
import sys

from spardyn.moordyn.translation import read_moordyn
from spardyn.terminal import emit_text


def main(args: argparse.Namespace) -> int:
    """``spardyn import moordyn FILE [--out CASE.toml]``: the table on stdout or into a file,
    what is not carried over also as warnings on stderr."""
    imported = read_moordyn(
        args.file, water_density=args.water_density, gravity=args.gravity, water_depth=args.water_depth
    )
    for item in imported.not_carried:
        print(f"spardyn: warning: not carried over: {item}", file=sys.stderr)
    emit_text(imported.to_toml(), args.out)
    return 0

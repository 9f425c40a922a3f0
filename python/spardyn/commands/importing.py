"""``spardyn import``: another program's input file as case tables (MoorDyn) or a case (RAFT)."""

from __future__ import annotations

from pathlib import Path
from typing import Any

from spardyn.commands._common import dispatch, index_argument, positive_float


def register(commands: Any) -> None:
    imports = commands.add_parser("import", help="another program's input as case tables (MoorDyn) or a whole case (RAFT)")
    formats = imports.add_subparsers(dest="format", metavar="FORMAT", required=True)
    moordyn = formats.add_parser("moordyn", help="a MoorDyn input file's lines as [mooring] (docs/moordyn.md)")
    moordyn.add_argument("file", type=Path, metavar="FILE.dat", help="the MoorDyn input file (v2; v1 tolerated)")
    moordyn.add_argument("--out", type=Path, metavar="CASE.toml", help="write the table here (default: stdout)")
    for flag, unit, default in (
        ("--water-density", "kg/m^3", "the file's OPTIONS rho, else 1025"),
        ("--gravity", "m/s^2", "the file's OPTIONS g, else 9.80665"),
        ("--water-depth", "m", "the file's OPTIONS WtrDpth, else the deepest fixed point's"),
    ):
        moordyn.add_argument(flag, type=positive_float, metavar=unit, help=f"default: {default}")
    moordyn.set_defaults(handler=dispatch("spardyn.moordyn"))
    raft = formats.add_parser("raft", help="a RAFT YAML design as a whole case, for the subset spardyn models (docs/raft.md)")
    raft.add_argument("file", type=Path, metavar="FILE.yaml", help="the RAFT design file")
    raft.add_argument("--out", type=Path, metavar="CASE.toml", help="write the case here (default: stdout)")
    raft.add_argument(
        "--case-index",
        type=index_argument("row"),
        default=0,
        metavar="N",
        help="which row of the design's cases gives the sea state (default 0, the first)",
    )
    raft.set_defaults(handler=dispatch("spardyn.raft"))

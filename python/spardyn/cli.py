"""The ``spardyn`` command.

::

    spardyn [run] [--case NAME|PATH] [--set DOTTED.PATH=VALUE]... [--out DIR] [--json]
    spardyn mooring [--line N] [--excursions START:STOP:STEP] [--json] [--csv FILE] [--plot FILE] [--profile FILE]
    spardyn periods [--json]
    spardyn info [--json]
    spardyn validate oc3-hywind [--json]
    spardyn decay --dof DOF [--amplitude A] [--json] [--plot FILE]
    spardyn reproduce [--out DIR] [--json] [--quick]
    spardyn sweep SPEC.toml [--threads N] [--dask ADDRESS] [--out FILE.nc [--resume]] [--json]
    spardyn sensitivity SPEC.toml [--method sobol|morris] [--threads N] [--dask ADDRESS|local]
                        [--out FILE.nc] [--json] [--plot FILE]
    spardyn import moordyn FILE.dat [--out CASE.toml]
    spardyn import raft DESIGN.yaml [--case-index N] [--out CASE.toml]
    spardyn rao [--periods P1,P2,...|START:STOP:COUNT] [--drag linearized|none] [--out FILE [--csv]]
                [--wamit FILE.4] [--json] [--degrees]
    spardyn docs

The subcommands live in :mod:`spardyn.commands`, one module a group; this module builds the
parser from them and runs the one asked for.

The commands that run the time-domain simulation (``run``, ``periods``, ``decay``, ``reproduce``,
``sweep``, ``sensitivity``) take ``--instruction-set baseline|avx2|avx512``, the hot loops'
build (default: ``SPARDYN_ISA``, else the best the processor has).

Every command but ``import`` and ``validate`` takes ``--case`` (a shipped case name or a TOML file, default ``paper-A``) and
repeatable ``--set`` overrides. A bad case or a failed solve prints ``spardyn: error: ...`` and
exits with status 2.
"""

from __future__ import annotations

import argparse
import os
import sys
import warnings
from collections.abc import Callable, Sequence
from typing import TextIO

from spardyn.cases import shipped_cases
from spardyn.commands import docs, importing, mooring, periods, rao, run, studies, system
from spardyn.commands._common import command_line
from spardyn.commands.mooring import mooring_table, parse_excursions, write_curve_csv
from spardyn.commands.periods import decay_table, periods_table
from spardyn.errors import CaseWarning, SpardynError
from spardyn.terminal import progress_callback

__all__ = [
    "build_parser",
    "decay_table",
    "main",
    "mooring_table",
    "parse_args",
    "parse_excursions",
    "periods_table",
    "progress_callback",
    "write_curve_csv",
]

COMMANDS = (
    "run",
    "mooring",
    "periods",
    "info",
    "validate",
    "decay",
    "reproduce",
    "sweep",
    "sensitivity",
    "import",
    "rao",
    "docs",
)
_GROUPS = (run, mooring, periods, system, studies, importing, rao, docs)


def build_parser() -> argparse.ArgumentParser:
    """The argument parser of the ``spardyn`` command."""
    from spardyn import __version__

    parser = argparse.ArgumentParser(
        prog="spardyn",
        description=(
            "Moored offshore spar platforms in regular and irregular seas (Agarwal & Jain 2003): time-domain "
            "runs, natural periods, decays, RAOs, sweeps. With no command: run."
        ),
        epilog=f"shipped cases: {', '.join(shipped_cases())}. The documentation: spardyn docs.",
    )
    parser.add_argument("--version", action="version", version=f"spardyn {__version__}")
    commands = parser.add_subparsers(dest="command", metavar="COMMAND")
    for group in _GROUPS:
        group.register(commands)
    return parser


def _with_default_command(argv: list[str]) -> list[str]:
    # No command: run. ``--excursions -60:60:1`` is glued into one token, or argparse would take
    # the negative value for an option.
    glued: list[str] = []
    for token in argv:
        if glued and glued[-1] == "--excursions" and token.startswith("-"):
            glued[-1] = f"--excursions={token}"
        else:
            glued.append(token)
    if not glued or (glued[0] not in COMMANDS and glued[0] not in ("-h", "--help", "--version")):
        glued.insert(0, "run")
    return glued


def parse_args(argv: Sequence[str] | None = None) -> argparse.Namespace:
    """Parse the command line (``sys.argv[1:]`` when ``argv`` is ``None``); exits on bad syntax."""
    arguments = list(sys.argv[1:] if argv is None else argv)
    args = build_parser().parse_args(_with_default_command(arguments))
    args.command_line = command_line(arguments)  # the files' history
    return args


def _showing_case_warnings(default: Callable[..., None]) -> Callable[..., None]:
    """A ``warnings.showwarning`` that prints a :class:`CaseWarning` as one ``spardyn: warning:``
    line on stderr and leaves the others to ``default``."""

    def show(
        message: Warning | str,
        category: type[Warning],
        filename: str,
        lineno: int,
        file: TextIO | None = None,
        line: str | None = None,
    ) -> None:
        if issubclass(category, CaseWarning):
            print(f"spardyn: warning: {message}", file=sys.stderr)
        else:
            default(message, category, filename, lineno, file, line)

    return show


def main(argv: Sequence[str] | None = None) -> int:
    """Run the ``spardyn`` command; returns the exit status."""
    args = parse_args(argv)
    try:
        with warnings.catch_warnings():
            warnings.simplefilter("always", CaseWarning)
            warnings.showwarning = _showing_case_warnings(warnings.showwarning)
            return args.handler(args)
    except SpardynError as error:
        print(f"spardyn: error: {error}", file=sys.stderr)
        return 2
    except KeyboardInterrupt:
        # Ctrl-C: the core has stopped at its next check; no traceback for the user.
        print("spardyn: interrupted", file=sys.stderr)
        return 130
    except BrokenPipeError:
        # The reader (``| head``) went away: stop quietly.
        os.dup2(os.open(os.devnull, os.O_WRONLY), sys.stdout.fileno())
        return 1
    except OSError as error:
        print(f"spardyn: error: {error}", file=sys.stderr)
        return 1


if __name__ == "__main__":
    sys.exit(main())

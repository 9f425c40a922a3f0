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

Every command but ``import`` and ``validate`` takes ``--case`` (a shipped case name or a TOML file, default ``paper-A``) and
repeatable ``--set`` overrides. A bad case or a failed solve prints ``spardyn: error: ...`` and
exits with status 2.
"""

from __future__ import annotations

import argparse
import csv
import importlib
import json
import math
import os
import sys
import warnings
from collections.abc import Callable, Mapping, Sequence
from pathlib import Path
from typing import Any, TextIO

import numpy as np

from spardyn._format import jsonable
from spardyn.cases import Case, load_case, shipped_cases
from spardyn.decay import DEFAULT_AMPLITUDES, Decay
from spardyn.decay import UNITS as DECAY_UNITS
from spardyn.errors import CaseWarning, InputError, SpardynError
from spardyn.results import DOFS, run_summary, summary_table, tension_table, write_outputs
from spardyn.spectra import DRAG_MODELS
from spardyn.terminal import progress_callback

__all__ = ["build_parser", "main", "parse_args", "parse_excursions", "progress_callback"]

DEFAULT_CASE = "paper-A"
COMMANDS = ("run", "mooring", "periods", "info", "validate", "decay", "reproduce", "sweep", "sensitivity", "import")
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


def _common(parser: argparse.ArgumentParser, case_help: str = f"(default: {DEFAULT_CASE})") -> None:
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


def build_parser() -> argparse.ArgumentParser:
    """The argument parser of the ``spardyn`` command."""
    from spardyn import __version__

    parser = argparse.ArgumentParser(
        prog="spardyn",
        description="Moored offshore spar platforms in regular waves (Agarwal & Jain 2003). With no command: run.",
        epilog=f"shipped cases: {', '.join(shipped_cases())}. The case format: docs/case-format.md.",
    )
    parser.add_argument("--version", action="version", version=f"spardyn {__version__}")
    commands = parser.add_subparsers(dest="command", metavar="COMMAND")

    run = commands.add_parser("run", help="simulate a case and summarise its steady-state response")
    _common(run)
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
    run.add_argument("--json", action="store_true", help="print the summary as one JSON object")
    run.add_argument(
        "--rao-drag",
        choices=DRAG_MODELS,
        default="linearized",
        help="drag of the frequency-domain RAO drawn with --out for an irregular sea (default: linearized)",
    )
    run.set_defaults(handler=_run)

    mooring = commands.add_parser("mooring", help="force-excursion curve of one mooring line (Fig. 7)")
    _common(mooring)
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
        type=_line_index,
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
    mooring.set_defaults(handler=_mooring)

    periods = commands.add_parser("periods", help="natural periods at t = 0 and in the steady state (Table 3)")
    _common(periods)
    periods.add_argument("--json", action="store_true", help="print the periods as one JSON object")
    periods.set_defaults(handler=_periods)

    info = commands.add_parser(
        "info", help="the system's mass, CG and inertia; the lines and periods in still water"
    )
    _common(info)
    info.add_argument("--json", action="store_true", help="print it as one JSON object")
    info.set_defaults(handler=_info)

    validate = commands.add_parser("validate", help="a shipped case against published numbers (OC3-Hywind vs FAST)")
    validate.add_argument("name", choices=("oc3-hywind",), help="the validation to run")
    validate.add_argument("--json", action="store_true", help="print it as one JSON object")
    validate.set_defaults(handler=_validate)

    decay = commands.add_parser(
        "decay", help="free decay in still water: period and damping ratio cycle by cycle (OC3 load case 1.4)"
    )
    _common(decay)
    decay.add_argument("--dof", required=True, choices=DOFS, help="the degree of freedom displaced and read")
    decay.add_argument(
        "--amplitude",
        type=float,
        metavar="A",
        help="initial displacement from the equilibrium, m or deg (default: "
        + ", ".join(f"{dof} {value:g}" for dof, value in DEFAULT_AMPLITUDES.items())
        + ")",
    )
    decay.add_argument("--json", action="store_true", help="print the cycles as one JSON object")
    decay.add_argument("--plot", type=Path, metavar="FILE", help="draw the record and its cycles into an image file")
    decay.set_defaults(handler=_decay)

    reproduce = commands.add_parser("reproduce", help="run the paper's cases and compare with its tables")
    _common(reproduce)
    reproduce.add_argument("--out", type=Path, metavar="DIR", help="write the comparison and figures here")
    reproduce.add_argument("--json", action="store_true", help="print the comparison as one JSON object")
    reproduce.add_argument("--quick", action="store_true", help="shorter runs, for a smoke test")
    reproduce.set_defaults(handler=_reproduce)

    sweep = commands.add_parser("sweep", help="run a parameter sweep described by a TOML file")
    _common(sweep, "as the base case, instead of the spec's base (default: the spec's)")
    sweep.set_defaults(case=None)  # only a --case given replaces the spec's base
    sweep.add_argument("spec", type=Path, metavar="SPEC.toml", help="the sweep description")
    sweep.add_argument("--threads", type=_positive_int, metavar="N", help="worker threads of the local run (default: all cores); with --dask, threads per task (default 1)")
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
    sweep.set_defaults(handler=_dispatch("spardyn.sweeps"))

    sensitivity = commands.add_parser("sensitivity", help="global sensitivity (Sobol or Morris) described by a TOML file")
    _common(sensitivity)
    sensitivity.add_argument("spec", type=Path, metavar="SPEC.toml", help="the study (docs/design.md)")
    sensitivity.add_argument("--method", choices=("sobol", "morris"), help="replace the spec's method")
    sensitivity.add_argument("--threads", type=_positive_int, metavar="N", help="worker threads of the local run (default: all cores); with --dask, threads per task (default 1)")
    sensitivity.add_argument("--dask", metavar="ADDRESS", help='run on this dask distributed scheduler ("local": a local cluster)')
    sensitivity.add_argument("--out", type=Path, metavar="FILE.nc", help="write the members' sweep dataset here")
    sensitivity.add_argument("--json", action="store_true", help="print the indices as one JSON object")
    sensitivity.add_argument("--plot", type=Path, metavar="FILE", help="draw the indices into an image file")
    sensitivity.set_defaults(handler=_dispatch("spardyn.design.sensitivity"))

    imports = commands.add_parser("import", help="turn another program's input file into case tables")
    formats = imports.add_subparsers(dest="format", metavar="FORMAT", required=True)
    moordyn = formats.add_parser("moordyn", help="a MoorDyn input file's lines as [mooring] (docs/moordyn.md)")
    moordyn.add_argument("file", type=Path, metavar="FILE.dat", help="the MoorDyn input file (v2; v1 tolerated)")
    moordyn.add_argument("--out", type=Path, metavar="CASE.toml", help="write the table here (default: stdout)")
    for flag, unit, default in (
        ("--water-density", "kg/m^3", "the file's OPTIONS rho, else 1025"),
        ("--gravity", "m/s^2", "the file's OPTIONS g, else 9.80665"),
        ("--water-depth", "m", "the file's OPTIONS WtrDpth, else the deepest fixed point's"),
    ):
        moordyn.add_argument(flag, type=_positive_float, metavar=unit, help=f"default: {default}")
    moordyn.set_defaults(handler=_dispatch("spardyn.moordyn"))
    return parser


def _positive_int(text: str) -> int:
    try:
        value = int(text)
    except ValueError:
        raise argparse.ArgumentTypeError(f"expected a whole number, got {text!r}") from None
    if value < 1:
        raise argparse.ArgumentTypeError(f"must be at least 1, got {value}")
    return value


def _positive_float(text: str) -> float:
    try:
        value = float(text)
    except ValueError:
        raise argparse.ArgumentTypeError(f"expected a number, got {text!r}") from None
    if not (math.isfinite(value) and value > 0.0):
        raise argparse.ArgumentTypeError(f"must be a finite number > 0, got {text}")
    return value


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
    return build_parser().parse_args(_with_default_command(list(sys.argv[1:] if argv is None else argv)))


def _load(args: argparse.Namespace) -> Case:
    return load_case(args.case, args.set)


def _print_json(value: Any) -> None:
    print(json.dumps(jsonable(value), allow_nan=False))


def _run(args: argparse.Namespace) -> int:
    case = _load(args)
    if args.out is not None:  # before the run, not after it
        from spardyn.outputs import check_directory
        from spardyn.results import OUTPUT_FILES, output_files

        check_directory(args.out, "--out", output_files(case), force=args.force, ours=OUTPUT_FILES)
    from spardyn.simulation import simulate

    with progress_callback(f"simulating {case.name}") as progress:
        result = simulate(case, progress=progress)
    if args.json:
        _print_json(run_summary(result))
    else:
        window = case.native()["simulation"]["output_window"]
        print(f"case {case.name} ({case.source}): response over t = {window[0]:g} to {window[1]:g} s")
        print(summary_table(result.summary))
        print("\nline tensions (kN; tz in s)")
        print(tension_table(result.statistics["tensions"]))
        elevation = result.statistics["wave_elevation"]
        print(
            f"\nwave elevation at the spar: Hs {elevation['hs']:.4g} m (4 sigma), Tp {elevation['tp']:.4g} s, "
            f"Tz {elevation['tz']:.4g} s, max {elevation['max']:.4g} m"
        )
    if args.out is not None:
        for path in write_outputs(result, args.out, rao_drag=args.rao_drag).values():
            print(f"wrote {path}", file=sys.stderr)
    return 0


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


def _line_index(text: str) -> int:
    """``--line``: a line index, 0 or more."""
    try:
        index = int(text)
    except ValueError:
        index = -1
    if index < 0:
        raise argparse.ArgumentTypeError(f"must be a line index 0, 1, ..., got {text!r}")
    return index


def _mooring(args: argparse.Namespace) -> int:
    case = _load(args)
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
        _print_json({"case": case.name, **curve})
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


_METHODS = ("diagonal", "eigen")


def _periods_by_dof(periods: Mapping[str, Any]) -> dict[str, dict[str, float]]:
    """``{"diagonal": [6 periods] or {dof: period}, "eigen": ...}`` -> ``{method: {dof: s}}``."""
    out = {}
    for method in _METHODS:
        values = periods[method]
        if isinstance(values, Mapping):
            values = [values[dof] for dof in DOFS]
        out[method] = dict(zip(DOFS, (float(value) for value in values), strict=True))
    return out


def periods_table(case: Case, periods: Mapping[str, Mapping[str, Mapping[str, float]]]) -> str:
    """Table 3 of the paper: natural periods in s, by instant (``t0``, ``steady``) and method
    (``diagonal``, ``eigen``), one column a degree of freedom."""
    names = {"t0": "t = 0", "steady": "steady state"}
    lines = [f"natural periods (s), case {case.name}"]
    lines.append(f"{'instant':<13} {'method':<9}" + "".join(f"{dof:>9}" for dof in DOFS))
    for instant, by_method in periods.items():
        for method in _METHODS:
            values = "".join(f"{by_method[method][dof]:9.2f}" for dof in DOFS)
            lines.append(f"{names.get(instant, instant):<13} {method:<9}{values}")
    return "\n".join(lines)


def _periods(args: argparse.Namespace) -> int:
    case = _load(args)
    from spardyn import _native
    from spardyn.simulation import simulate, steady_periods

    at_equilibrium = case.core(_native.periods, about=None)
    initial = _periods_by_dof(at_equilibrium)
    with progress_callback(f"simulating {case.name} to its steady state") as progress:
        result = simulate(case, progress=progress)
    periods = {"t0": initial, "steady": _periods_by_dof(steady_periods(case, result=result))}
    if args.json:
        # The eigenproblem's mode shapes at t = 0 (about the still-water equilibrium), {mode:
        # {dof: component}} in m and rad, each scaled so that its own DOF's component is 1.
        shapes = zip(DOFS, at_equilibrium["modes"], strict=True)
        modes = {mode: dict(zip(DOFS, map(float, shape), strict=True)) for mode, shape in shapes}
        _print_json({**periods, "modes": modes})
    else:
        print(periods_table(case, periods))
    return 0


def decay_table(result: Decay) -> str:
    """The text the ``decay`` command prints: each cycle's period and damping ratio, then the
    means."""
    unit = DECAY_UNITS[result.dof]
    lines = [
        f"case {result.case.name}: {result.dof} decay from {result.amplitude:g} {unit} "
        f"(natural period {result.natural_period:.6g} s)",
        f"{'cycle':>5}  {'start (s)':>10}  {'peak (' + unit + ')':>12}  {'period (s)':>10}  {'damping ratio':>13}",
    ]
    for cycle, (start, peak, period, ratio) in enumerate(
        zip(result.peak_times, result.peaks, result.periods, result.damping_ratios), start=1
    ):
        lines.append(f"{cycle:5d}  {start:10.2f}  {peak:12.6g}  {period:10.4f}  {ratio:13.5f}")
    lines.append(f"mean: period {result.period:.4f} s, damping ratio {result.damping_ratio:.5f}")
    return "\n".join(lines)


def _decay(args: argparse.Namespace) -> int:
    case = _load(args)
    from spardyn.decay import decay, decay_figure

    result = decay(case, args.dof, args.amplitude)
    if args.json:
        _print_json(result.summary())
    else:
        print(decay_table(result))
    if args.plot is not None:
        decay_figure(result, args.plot)
        print(f"wrote {args.plot}", file=sys.stderr)
    return 0


def _reproduce(args: argparse.Namespace) -> int:
    """``spardyn reproduce``: the paper's section 11 beside ours (:mod:`spardyn.reproduce`, which
    prints nothing); prints its tables (or ``--json``) and the files it wrote."""
    if args.case not in (None, DEFAULT_CASE):
        raise InputError(
            "reproduce runs the paper's shipped cases; --case does not apply (use --set to change them all)"
        )
    from spardyn import reproduce

    with progress_callback("reproducing Agarwal & Jain (2003)") as progress:
        report = reproduce.reproduce(args.out, quick=args.quick, progress=progress, overrides=tuple(args.set or ()))
    if args.json:
        _print_json(report)
    else:
        print(reproduce.terminal_tables(report))
    for written in report.get("files", {}).values():
        for path in written if isinstance(written, list) else [written]:
            print(f"wrote {path}", file=sys.stderr)
    return 0



def _info(args: argparse.Namespace) -> int:
    case = _load(args)
    from spardyn.structure import info, info_text

    state = info(case)
    if args.json:
        _print_json({"case": case.name, **state})
    else:
        print(info_text(case.name, state))
    return 0


def _validate(args: argparse.Namespace) -> int:
    from spardyn import validation_oc3

    result = validation_oc3.check()
    if args.json:
        _print_json(result.as_dict())
    else:
        print(validation_oc3.markdown(result.as_dict()), end="")
    return 0 if result.passed else 1


def _dispatch(module: str) -> Callable[[argparse.Namespace], int]:
    def handler(args: argparse.Namespace) -> int:
        status = importlib.import_module(module).main(args)
        return 0 if status is None else int(status)

    return handler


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

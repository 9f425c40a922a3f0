"""``spardyn periods`` and ``spardyn decay``: the natural periods (Table 3) and mode shapes, and
free decays read cycle by cycle."""

from __future__ import annotations

import argparse
import sys
from collections.abc import Mapping
from pathlib import Path
from typing import Any

from spardyn.cases import Case
from spardyn.commands._common import add_case_options, add_instruction_set_option, load, print_json
from spardyn.decay import DEFAULT_AMPLITUDES, Decay
from spardyn.decay import UNITS as DECAY_UNITS
from spardyn.dofs import DOFS
from spardyn.terminal import progress_callback


def register(commands: Any) -> None:
    periods = commands.add_parser("periods", help="natural periods at t = 0 and in the steady state (Table 3)")
    add_case_options(periods)
    add_instruction_set_option(periods)
    periods.add_argument("--json", action="store_true", help="print the periods as one JSON object")
    periods.set_defaults(handler=_periods)


    decay = commands.add_parser(
        "decay", help="free decay in still water: period and damping ratio cycle by cycle (OC3 load case 1.4)"
    )
    add_case_options(decay)
    add_instruction_set_option(decay)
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
    case = load(args)
    from spardyn import _native
    from spardyn.simulation import simulate, steady_periods

    at_equilibrium = case.core(_native.periods, about=None)
    initial = _periods_by_dof(at_equilibrium)
    with progress_callback(f"simulating {case.name} to its steady state") as progress:
        result = simulate(case, progress=progress, instruction_set=args.instruction_set)
    periods = {"t0": initial, "steady": _periods_by_dof(steady_periods(case, result=result))}
    if args.json:
        # The eigenproblem's mode shapes at t = 0 (about the still-water equilibrium), {mode:
        # {dof: component}} in m and rad, each scaled so that its own DOF's component is 1.
        shapes = zip(DOFS, at_equilibrium["modes"], strict=True)
        modes = {mode: dict(zip(DOFS, map(float, shape), strict=True)) for mode, shape in shapes}
        print_json({**periods, "modes": modes})
    else:
        print(periods_table(case, periods))
    return 0


def decay_table(result: Decay) -> str:
    """The text the ``decay`` command prints: each cycle's period and damping ratio, then the
    means."""
    unit = DECAY_UNITS[result.dof]
    lines = [
        (f"case {result.case.name}: {result.dof} decay from {result.amplitude:g} {unit} "
        f"(natural period {result.natural_period:.6g} s)"),
        f"{'cycle':>5}  {'start (s)':>10}  {'peak (' + unit + ')':>12}  {'period (s)':>10}  {'damping ratio':>13}",
    ]
    for cycle, (start, peak, period, ratio) in enumerate(
        zip(result.peak_times, result.peaks, result.periods, result.damping_ratios), start=1
    ):
        lines.append(f"{cycle:5d}  {start:10.2f}  {peak:12.6g}  {period:10.4f}  {ratio:13.5f}")
    lines.append(f"mean: period {result.period:.4f} s, damping ratio {result.damping_ratio:.5f}")
    return "\n".join(lines)


def _decay(args: argparse.Namespace) -> int:
    case = load(args)
    from spardyn.decay import decay, decay_figure

    result = decay(case, args.dof, args.amplitude, instruction_set=args.instruction_set)
    if args.json:
        print_json(result.summary())
    else:
        print(decay_table(result))
    if args.plot is not None:
        decay_figure(result, args.plot)
        print(f"wrote {args.plot}", file=sys.stderr)
    return 0

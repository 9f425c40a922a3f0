"""A sensitivity study's report (:mod:`spardyn.design.sensitivity`): what ``spardyn
sensitivity`` prints (``--json`` or a table a statistic), the indices' figure, and the command
itself."""

from __future__ import annotations

import argparse
import json
import math
import os
import sys
from collections.abc import Mapping
from pathlib import Path
from typing import Any

import numpy as np

from spardyn.design.sensitivity import load_sensitivity_spec, run_sensitivity
from spardyn.errors import InputError

__all__ = ["JSON_INDICES", "json_summary", "main", "plot", "sensitivity_table"]

JSON_INDICES = {"sobol": ("S1", "S1_conf", "ST", "ST_conf"), "morris": ("mu_star", "sigma")}
"""The indices ``--json`` prints for each output and parameter, by method."""


def json_summary(summary: Mapping[str, Any]) -> dict[str, Any]:
    """What ``spardyn sensitivity --json`` prints: ``{"method", "members", "failed", "indices":
    {STATISTIC: {PARAMETER: {"S1", "S1_conf", "ST", "ST_conf"}}}}`` (Morris: ``mu_star``,
    ``sigma``); ``failed`` counts the members left out (with their blocks, see the module
    documentation). An index that could not be estimated is ``null``."""
    keys = JSON_INDICES[summary["method"]]
    return {
        "method": summary["method"],
        "members": summary["members"],
        "failed": summary["failed"],
        "indices": {
            output: {
                parameter: {key: _finite_or_none(entry[key]) for key in keys}
                for parameter, entry in by_parameter.items()
            }
            for output, by_parameter in summary["indices"].items()
        },
    }


def _finite_or_none(value: float) -> float | None:
    return float(value) if math.isfinite(value) else None


def _cell(value: float) -> str:
    return "-" if not math.isfinite(value) else f"{value:.3f}"


def sensitivity_table(summary: Mapping[str, Any]) -> str:
    """The text ``spardyn sensitivity`` prints: one table an output, one row a parameter."""
    header = (
        f"{summary['method']} study of {summary['base']}: {summary['members']} members "
        f"({summary['samples']} samples), {summary['failed']} failed, {summary['wall_seconds']:.3g} s "
        f"on {summary['threads']} threads"
    )
    lines = [header]
    morris = summary["method"] == "morris"
    keys = ("mu_star", "mu_star_conf", "sigma") if morris else ("S1", "S1_conf", "ST", "ST_conf")
    for output, by_parameter in summary["indices"].items():
        lines.append(f"{output} ({summary['used'][output]} members used):")
        width = max(len(name) for name in by_parameter)
        lines.append(f"  {'parameter':<{width}}" + "".join(f"{key:>14}" for key in keys))
        for name, entry in by_parameter.items():
            lines.append(f"  {name:<{width}}" + "".join(f"{_cell(entry[key]):>14}" for key in keys))
    return "\n".join(lines)


def plot(summary: Mapping[str, Any], path: str | os.PathLike[str]) -> None:
    """Bars of S1 and ST with their intervals (Sobol), or mu_star against sigma (Morris), one
    panel an output."""
    from matplotlib.backends.backend_agg import FigureCanvasAgg
    from matplotlib.figure import Figure

    outputs = list(summary["indices"])
    figure = Figure(figsize=(8.0, 3.0 * len(outputs)), layout="constrained")
    FigureCanvasAgg(figure)
    axes = figure.subplots(len(outputs), 1, squeeze=False)[:, 0]
    for ax, output in zip(axes, outputs, strict=True):
        entries = summary["indices"][output]
        names = list(entries)
        if summary["method"] == "morris":
            for name in names:
                ax.scatter(entries[name]["mu_star"], entries[name]["sigma"])
                ax.annotate(name, (entries[name]["mu_star"], entries[name]["sigma"]))
            ax.set_xlabel("mu* (output units per unit quantile)")
            ax.set_ylabel("sigma")
        else:
            x = np.arange(len(names))
            for offset, key in ((-0.2, "S1"), (0.2, "ST")):
                ax.bar(
                    x + offset,
                    [entries[n][key] for n in names],
                    0.4,
                    yerr=[entries[n][f"{key}_conf"] for n in names],
                    label=key,
                    capsize=3,
                )
            ax.set_xticks(x, names, rotation=15, ha="right")
            ax.set_ylabel("Sobol index")
            ax.legend()
        ax.set_title(output)
    figure.savefig(path, dpi=150)


def main(args: argparse.Namespace) -> int:
    """``spardyn sensitivity SPEC.toml [--method sobol|morris] [--threads N] [--dask ADDRESS|local]
    [--instruction-set NAME] [--out FILE] [--json] [--plot FILE]``: ``--out`` writes the members' sweep dataset (netCDF),
    ``--plot`` the indices' figure. Exit status 0, 2 on a bad spec, 130 when interrupted."""
    from spardyn.sweeps import write_netcdf

    spec = load_sensitivity_spec(args.spec, method=args.method)
    if getattr(args, "set", None):
        spec = spec.with_base(spec.base.with_overrides(args.set))
    for option in ("out", "plot"):
        target = getattr(args, option)
        if target is not None and not Path(target).parent.is_dir():
            raise InputError(f"--{option} {target}: no such directory {Path(target).parent}")
    try:
        result = run_sensitivity(
            spec,
            threads=args.threads,
            dask=args.dask,
            progress=sys.stderr.isatty(),
            instruction_set=getattr(args, "instruction_set", None),
        )
    except KeyboardInterrupt:
        print("spardyn: sensitivity study interrupted", file=sys.stderr)
        return 130
    if args.out is not None:
        write_netcdf(result.dataset, args.out)
        print(f"wrote {args.out}", file=sys.stderr)
    if args.plot is not None:
        plot(result.summary, args.plot)
        print(f"wrote {args.plot}", file=sys.stderr)
    if args.json:
        print(json.dumps(json_summary(result.summary), allow_nan=False))
    else:
        print(sensitivity_table(result.summary))
    return 0

"""Benchmarks of spardyn.design: the fatigue of a 3-hour tension record and a Sobol study.

    python benchmarks/design_bench.py                     # both at full size
    python benchmarks/design_bench.py --only fatigue      # or sobol
    python benchmarks/design_bench.py --samples 64        # a quicker Sobol study

1. Fatigue: the windward line's fairlead tension of paper-jonswap (3 hours at dt = 0.1 s,
   108,001 samples) rainflow-counted and summed on a T-N curve with its damage-equivalent load
   (``FatigueSpec.evaluate``), best of --repeat; target under 50 ms.
2. Sobol: six parameters of paper-A (the five of sensitivity-paper-A.toml and the wave heading),
   N = --samples (512: 7,168 members with second-order indices), 600 s at dt = 0.1 s each,
   summary only, through ``run_sensitivity`` on 1 and on 2 threads; target under 60 s on two
   cores, and the indices identical on both.
The figures, and the machine they came from, are in benches/README.md ("Python scripts").
"""

from __future__ import annotations

import argparse
import json
import os
import time
from pathlib import Path
from typing import Any

PARTS = ("fatigue", "sobol")
EXAMPLE = Path(__file__).resolve().parents[1] / "python/spardyn/sweeps_examples/sensitivity-paper-A.toml"


def fatigue(repeat: int) -> dict[str, Any]:
    import spardyn
    from spardyn.design import fatigue_spec
    from spardyn.design.cycle_counting import turning_points
    from spardyn.design.line_tensions import window_tension

    record = window_tension(spardyn.simulate("paper-jonswap"))[:, 2]
    table = {
        "curve": "stranded_rope",
        "area": 0.0032,
        "design_life": 20,
        "scatter": [{"hs": 7.0, "tp": 12.5, "probability": 1.0}],
    }
    spec = fatigue_spec(table, "design_bench")
    times = []
    for _ in range(repeat):
        start = time.perf_counter()
        spec.evaluate([record], 10800.0)
        times.append(time.perf_counter() - start)
    return {
        "samples": int(record.size),
        "turning_points": int(turning_points(record).size),
        "best_s": min(times),
        "target_s": 0.05,
    }


def sobol(samples: int) -> dict[str, Any]:
    from spardyn.design import load_sensitivity_spec, run_sensitivity
    from spardyn.design.sensitivity import sensitivity_spec

    five = load_sensitivity_spec(EXAMPLE)
    parameters = {
        p.path: {"range": [float(p.distribution.ppf(0.0)), float(p.distribution.ppf(1.0))]} for p in five.parameters
    }
    parameters["waves.heading"] = {"range": [-10.0, 10.0]}
    base = five.base.with_overrides({"simulation.duration": 600.0, "simulation.time_step": 0.1})
    spec = sensitivity_spec(base, parameters, list(five.outputs), samples=samples, seed=1)
    out: dict[str, Any] = {"members": spec.members, "target_s": 60.0}
    indices = {}
    for threads in (1, 2):
        start = time.perf_counter()
        summary = run_sensitivity(spec, threads=threads).summary
        out[f"threads_{threads}_s"] = time.perf_counter() - start
        indices[threads] = summary["indices"]
    out["identical"] = indices[1] == indices[2]
    return out


def main() -> None:
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("--only", choices=PARTS)
    parser.add_argument("--repeat", type=int, default=5, help="fatigue: repeats, the best is kept")
    parser.add_argument("--samples", type=int, default=512, help="Sobol: N, a power of 2")
    parser.add_argument("--json", action="store_true")
    args = parser.parse_args()
    results: dict[str, Any] = {"load_average": os.getloadavg()[0]}
    if args.only in (None, "fatigue"):
        results["fatigue"] = fatigue(args.repeat)
    if args.only in (None, "sobol"):
        results["sobol"] = sobol(args.samples)
    print(json.dumps(results) if args.json else json.dumps(results, indent=2))


if __name__ == "__main__":
    main()

"""Speed of one spardyn simulation from Python, against a straightforward NumPy implementation.

    python benchmarks/simulation_bench.py                 # paper-A, 3600 s at dt = 0.05 s
    python benchmarks/simulation_bench.py --numpy-steps 400 --repeat 5

1. spardyn: paper-A (72,000 steps, every nonlinear term on), best of --repeat runs, through
   ``spardyn._native.simulate`` (the core plus the arrays it returns) and ``spardyn.simulate``
   (plus the labelled Dataset); target under 50 ms. Also summary only, as ``cargo bench``'s
   ``simulation/paper_a_3600s`` runs it: ``spardyn._native.ensemble`` of the one case on one
   thread (what a sweep member costs), and with Newton's tangent at every iteration
   (``simulation.tangent_interval = 1``; the default keeps it 20 steps).
2. NumPy: ``benchmarks/numpy_reference.py``, the same model and step in vectorized NumPy, on
   --numpy-steps steps (default 1000, 50 s) of paper-A, extrapolated per step to 72,000; its
   --iterations load evaluations per step (default 1: spardyn averages 1.000 at 0.01 % on paper-A).
3. spardyn in an irregular sea: ``paper-jonswap`` (paper-A in a 3-hour JONSWAP sea, 200
   components, 112,000 steps of 0.1 s) through ``spardyn._native.simulate``; target under 1 s.
   The instruction set the wave sums run on is printed (``spardyn.instruction_set``).
4. Agreement: both run 50 s from the abrupt start (surge transient to 12 m, all terms
   working), and the largest difference of surge, heave and pitch is printed relative to the
   response, to show the two compute the same thing.

The figures, and the machine they came from, are in benches/README.md ("Python scripts").
"""

from __future__ import annotations

import argparse
import os
import sys
import time
from pathlib import Path
from typing import Any

import numpy as np

sys.path.insert(0, str(Path(__file__).resolve().parent))
from numpy_reference import Reference

STEPS = 72_000


def best(repeat: int, function: Any, *args: Any, **kwargs: Any) -> tuple[float, float, Any]:
    """Best wall time and best CPU time of the process (s) over ``repeat`` calls, and the value.

    The core runs on a worker thread while the caller sleeps, so the process CPU time is the
    work's own, and less sensitive than the wall time to other jobs on a shared machine.
    """
    walls, cpus, value = [], [], None
    for _ in range(repeat):
        wall, cpu = time.perf_counter(), time.process_time()
        value = function(*args, **kwargs)
        walls.append(time.perf_counter() - wall)
        cpus.append(time.process_time() - cpu)
    return min(walls), min(cpus), value


def main() -> None:
    import spardyn
    from spardyn import _native

    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("--repeat", type=int, default=3, help="runs of each, the best is kept (default 3)")
    parser.add_argument("--numpy-steps", type=int, default=1000, help="steps of the NumPy run (default 1000)")
    parser.add_argument("--iterations", type=int, default=1, help="NumPy load evaluations per step (default 1)")
    args = parser.parse_args()
    print(f"load average {os.getloadavg()[0]:.1f} on {os.cpu_count()} cores")

    case = spardyn.load_case("paper-A")
    native = case.native()
    assert round(native["simulation"]["duration"] / native["simulation"]["time_step"]) == STEPS
    core, core_cpu, raw = best(args.repeat, _native.simulate, native)
    full, full_cpu, _ = best(args.repeat, spardyn.simulate, case)
    iterations = float(raw["mean_iterations"])
    summary, summary_cpu, _ = best(args.repeat, _native.ensemble, [native], threads=1)
    every = case.with_overrides({"simulation.tangent_interval": 1}).native()
    newton, newton_cpu, _ = best(args.repeat, _native.ensemble, [every], threads=1)
    print(
        f"spardyn._native.simulate  paper-A 3600 s: {core * 1e3:7.1f} ms wall, {core_cpu * 1e3:7.1f} ms CPU, "
        f"{core / STEPS * 1e6:.2f} us per step (target 50 ms)"
    )
    print(
        f"spardyn.simulate          paper-A 3600 s: {full * 1e3:7.1f} ms wall, {full_cpu * 1e3:7.1f} ms CPU "
        f"({iterations:.3f} iterations per step)"
    )
    print(
        f"spardyn._native.ensemble  paper-A 3600 s, summary only, 1 thread: {summary * 1e3:7.1f} ms wall, "
        f"{summary_cpu * 1e3:7.1f} ms CPU (target 50 ms); with the tangent at every iteration "
        f"{newton * 1e3:.1f} ms wall, {newton_cpu * 1e3:.1f} ms CPU"
    )
    jonswap = spardyn.load_case("paper-jonswap").native()
    sea, sea_cpu, raw_sea = best(args.repeat, _native.simulate, jonswap)
    sea_steps = round(jonswap["simulation"]["duration"] / jonswap["simulation"]["time_step"])
    print(
        f"spardyn._native.simulate  paper-jonswap 3 h: {sea:7.3f} s wall, {sea_cpu:7.3f} s CPU, "
        f"{sea / sea_steps * 1e6:.2f} us per step, {float(raw_sea['mean_iterations']):.3f} iterations per step "
        f"(target 1 s; instruction set {spardyn.instruction_set})"
    )

    dt = native["simulation"]["time_step"]
    start = time.perf_counter()
    reference = Reference(native)
    setup = time.perf_counter() - start
    elapsed, elapsed_cpu, (_, _, loads) = best(
        args.repeat, reference.run, dt, args.numpy_steps, native["simulation"]["ramp_duration"], args.iterations
    )
    per_step = elapsed / args.numpy_steps
    print(
        f"NumPy reference           {args.numpy_steps} steps: {elapsed:.3f} s wall, {elapsed_cpu:.3f} s CPU, "
        f"{per_step * 1e6:.1f} us per step ({elapsed / loads * 1e6:.1f} us per load, {args.iterations} per step; "
        f"set-up {setup * 1e3:.0f} ms), {per_step * STEPS:.1f} s for 72,000 steps"
    )
    print(
        f"ratio NumPy / spardyn core per step: {per_step / (core / STEPS):.0f} (wall), "
        f"{elapsed_cpu / args.numpy_steps / (core_cpu / STEPS):.0f} (CPU)"
    )

    abrupt = spardyn.load_case(
        "paper-A",
        {
            "simulation.start": "abrupt",
            "simulation.duration": 50.0,
            "simulation.ramp_duration": 0.0,
            "simulation.output_window": [0.0, 50.0],
        },
    ).native()
    ours = _native.simulate(abrupt)["displacement"]
    _, theirs, _ = Reference(abrupt).run(dt, len(ours) - 1, 0.0, args.iterations)
    for name, dof in (("surge", 0), ("heave", 2), ("pitch", 4)):
        scale = np.abs(ours[:, dof]).max()
        difference = np.abs(ours[:, dof] - theirs[:, dof]).max()
        print(f"agreement over 50 s, abrupt start, {name}: {difference:.2e} of {scale:.3e} ({difference / scale:.1e})")


if __name__ == "__main__":
    main()

"""Benchmarks of spardyn sweeps from Python: parallel efficiency, throughput, peak memory.

    python benchmarks/sweep_bench.py                      # all three at full size
    python benchmarks/sweep_bench.py --only efficiency    # one of them
    python benchmarks/sweep_bench.py --throughput-members 1000 --memory-members 10000   # quicker

1. Parallel efficiency: the same members (default 64) of paper-A on 1 and on 2 threads;
   efficiency = T1 / (2 T2), target >= 90 %, from the best of --repeat interleaved runs. Measured end to end through ``spardyn.sweep`` and
   for the core alone (``spardyn._native.ensemble`` on case dicts built beforehand).
2. Throughput: 10,000 members of paper-A at dt = 0.1 s for 600 s simulated each, summary only,
   on all cores; target under 120 s (the ratio printed is target / measured: >= 1 meets it).
3. Memory: the peak resident set of a separate process running a 100,000-member summary-only
   sweep, target under 1 GiB. Summary mode keeps no history, so the peak does not depend on the
   simulated duration: this one simulates 60 s per member by default (--memory-duration) to
   finish in minutes.

Members vary the wave (height 3-7 m, period 10-15 s; uniform random samples, seeded, for the
throughput and memory runs) so no two are equal.
The figures, and the machine they came from, are in benches/README.md ("Python scripts").
"""

from __future__ import annotations

import argparse
import json
import os
import resource
import subprocess
import sys
import time
from typing import Any

PARTS = ("efficiency", "throughput", "memory")
WAVES = {"waves.height": [3.0, 7.0], "waves.period": [10.0, 15.0]}
GIB = 1024**3


def base_case(time_step: float, duration: float) -> Any:
    from spardyn.cases import load_case

    # The window of the statistics: the last third, after paper-A's 400 s ramp when it fits.
    ramp = min(400.0, duration / 2.0)
    return load_case(
        "paper-A",
        {
            "simulation.time_step": time_step,
            "simulation.duration": duration,
            "simulation.ramp_duration": ramp,
            "simulation.output_window": [duration * 2.0 / 3.0, duration],
        },
    )


def sample(count: int, seed: int = 2003) -> dict[str, Any]:
    return {"count": count, "seed": seed, "parameters": WAVES}


def timed(function: Any, *args: Any, **kwargs: Any) -> tuple[float, Any]:
    start = time.perf_counter()
    value = function(*args, **kwargs)
    return time.perf_counter() - start, value


def wave_members(count: int) -> list[dict[str, float]]:
    """``count`` distinct waves: heights 3 to 7 m, periods 10 to 15 s, spread over the range."""
    return [
        {"waves.height": 3.0 + 4.0 * index / count, "waves.period": 10.0 + 5.0 * (index * 7919 % count) / count}
        for index in range(count)
    ]


def efficiency(options: argparse.Namespace) -> dict[str, Any]:
    from spardyn import _native
    from spardyn.sweeps import sweep

    base = base_case(options.time_step, options.duration)
    members = wave_members(options.efficiency_members)
    natives = [base.with_overrides(member).native() for member in members]
    runs = {
        "sweep": lambda threads: sweep(base, members=members, threads=threads)["status"].values,
        "core": lambda threads: _native.ensemble(natives, threads=threads)["status"],
    }
    sweep(base, members=members[:2])  # warm-up: lazy imports, first-touch allocations
    out: dict[str, Any] = {"members": len(members), "repeats": options.repeat}
    for label, run in runs.items():
        # Interleaved repeats, the fastest of each kept: other work on a shared machine only
        # ever adds time.
        times: dict[int, list[float]] = {1: [], 2: []}
        for _ in range(options.repeat):
            for threads in (1, 2):
                seconds, status = timed(run, threads)
                times[threads].append(seconds)
        one, two = min(times[1]), min(times[2])
        failed = sum(1 for value in status if value != "ok")
        out[label] = {"one_thread_s": times[1], "two_threads_s": times[2], "efficiency": one / (2 * two)}
        print(
            f"parallel efficiency, {label:<5} ({len(members)} members, dt = {options.time_step:g} s, "
            f"{options.duration:g} s, {failed} failed, best of {options.repeat}): 1 thread {one:.2f} s, "
            f"2 threads {two:.2f} s -> speed-up {one / two:.3f}, efficiency {100 * one / (2 * two):.1f} % "
            "(target >= 90 %)",
            flush=True,
        )
    return out


def throughput(options: argparse.Namespace) -> dict[str, Any]:
    from spardyn.sweeps import sweep

    base = base_case(options.time_step, options.duration)
    count = options.throughput_members
    wall, ds = timed(sweep, base, random=sample(count), threads=options.threads)
    steps = round(options.duration / options.time_step)
    estimate = wall * 10_000 / count
    print(
        f"throughput ({count} members, dt = {options.time_step:g} s, {options.duration:g} s each, summary only, "
        f"{ds.attrs['threads']} threads, {ds.attrs['failed']} failed): {wall:.1f} s, {count / wall:.1f} members/s, "
        f"{count * steps / wall / 1e6:.3f} M steps/s; 10,000 members in {estimate:.1f} s, "
        f"target 120 s / that = {120.0 / estimate:.2f} (>= 1 meets it)",
        flush=True,
    )
    return {
        "members": count,
        "threads": int(ds.attrs["threads"]),
        "failed": int(ds.attrs["failed"]),
        "wall_s": wall,
        "members_per_s": count / wall,
        "ten_thousand_s": estimate,
        "target_ratio": 120.0 / estimate,
    }


def _peak_rss_bytes() -> int:
    return resource.getrusage(resource.RUSAGE_SELF).ru_maxrss * 1024  # KiB on Linux


def memory_child(options: argparse.Namespace) -> None:
    """In its own process: the peak RSS after the imports, and after the sweep."""
    import spardyn.sweeps
    from spardyn import _native  # noqa: F401  (the extension's own memory counts as baseline)

    base = base_case(options.time_step, options.memory_duration)
    baseline = _peak_rss_bytes()
    wall, ds = timed(spardyn.sweeps.sweep, base, random=sample(options.memory_members), threads=options.threads)
    print(
        json.dumps(
            {
                "members": options.memory_members,
                "baseline_bytes": baseline,
                "peak_bytes": _peak_rss_bytes(),
                "dataset_bytes": int(ds.nbytes),
                "wall_s": wall,
                "failed": int(ds.attrs["failed"]),
            }
        )
    )


def memory(options: argparse.Namespace) -> dict[str, Any]:
    command = [
        sys.executable, os.path.abspath(__file__), "--memory-child",
        "--memory-members", str(options.memory_members),
        "--memory-duration", str(options.memory_duration),
        "--time-step", str(options.time_step),
    ]  # fmt: skip
    if options.threads:
        command += ["--threads", str(options.threads)]
    done = subprocess.run(command, capture_output=True, text=True, check=True)
    facts = json.loads(done.stdout.strip().splitlines()[-1])
    peak, baseline = facts["peak_bytes"], facts["baseline_bytes"]
    print(
        f"memory ({facts['members']} members, summary only, {options.memory_duration:g} s each, "
        f"{facts['failed']} failed, {facts['wall_s']:.0f} s): peak RSS {peak / 2**20:.0f} MiB "
        f"(after imports {baseline / 2**20:.0f} MiB, dataset {facts['dataset_bytes'] / 2**20:.0f} MiB); "
        f"peak / 1 GiB = {peak / GIB:.3f} (< 1 meets the target)",
        flush=True,
    )
    return {**facts, "peak_over_gib": peak / GIB}


def _load() -> str:
    return " ".join(f"{value:.2f}" for value in os.getloadavg())


def parse(argv: list[str] | None = None) -> argparse.Namespace:
    parser = argparse.ArgumentParser(description=__doc__.split("\n\n")[0])
    parser.add_argument("--only", default=",".join(PARTS), help=f"comma-separated subset of {', '.join(PARTS)}")
    parser.add_argument("--efficiency-members", type=int, default=64, help="members of the 1 vs 2 thread runs")
    parser.add_argument("--throughput-members", type=int, default=10_000, help="members of the throughput run")
    parser.add_argument("--memory-members", type=int, default=100_000, help="members of the memory run")
    parser.add_argument("--time-step", type=float, default=0.1, help="s (default 0.1)")
    parser.add_argument("--duration", type=float, default=600.0, help="s simulated per member (default 600)")
    parser.add_argument("--memory-duration", type=float, default=60.0, help="s per member of the memory run")
    parser.add_argument("--threads", type=int, default=None, help="threads of the throughput and memory runs")
    parser.add_argument("--repeat", type=int, default=3, help="repeats of each efficiency run (the best is kept)")
    parser.add_argument("--json", metavar="FILE", help="also write the figures to FILE as JSON")
    parser.add_argument("--memory-child", action="store_true", help=argparse.SUPPRESS)
    options = parser.parse_args(argv)
    options.parts = [part.strip() for part in options.only.split(",") if part.strip()]
    unknown = set(options.parts) - set(PARTS)
    if unknown:
        parser.error(f"--only: unknown {', '.join(sorted(unknown))}; choose from {', '.join(PARTS)}")
    return options


def main(argv: list[str] | None = None) -> int:
    options = parse(argv)
    if options.memory_child:
        memory_child(options)
        return 0
    print(f"spardyn sweep benchmarks on {os.cpu_count()} cores, load average {_load()}", flush=True)
    figures = {part: globals()[part](options) for part in options.parts}
    print(f"load average at the end {_load()}", flush=True)
    if options.json:
        with open(options.json, "w", encoding="utf-8") as file:
            json.dump(figures, file, indent=2)
    return 0


if __name__ == "__main__":
    sys.exit(main())

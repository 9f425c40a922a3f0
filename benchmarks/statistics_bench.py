"""The window statistics' share of a member's cost.

    python benchmarks/statistics_bench.py [--members 8] [--rounds 5]

paper-A, 3600 s at dt = 0.05 s, summary only, one thread, no ramp: its output window set to each
third of the record (the last, 2400-3600 s, is the shipped window) and to the whole record, each
against a window of the last second, rounds alternated, the median kept. What the difference measures is every window
statistic (max, min, mean, std, up-crossings, MPM of the six DOFs and of each line's fairlead and
anchor tension, the elevation's Hs and Welch Tp) over the extra steps: an upper bound of what the
statistics add to a member. The figures, and the machine they came from, are in benches/README.md.
"""

from __future__ import annotations

import argparse
import statistics
import time
import warnings

import spardyn


def per_member(window: list[float], members: int) -> float:
    """Seconds a member of a one-thread sweep of ``members`` identical paper-A members."""
    member = {"simulation.output_window": window, "simulation.ramp_duration": 0.0}
    started = time.perf_counter()
    ds = spardyn.sweep("paper-A", members=[member] * members, threads=1)
    elapsed = time.perf_counter() - started
    if not (ds["status"].values == "ok").all():
        raise SystemExit("a member failed")
    return elapsed / members


def main() -> None:
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("--members", type=int, default=8)
    parser.add_argument("--rounds", type=int, default=5)
    args = parser.parse_args()
    warnings.simplefilter("ignore")  # a window inside no ramp: nothing to warn of here
    baseline_window = [3599.0, 3600.0]
    windows = (
        ("first third", [0.0, 1200.0]),
        ("second third", [1200.0, 2400.0]),
        ("shipped window, last third", [2400.0, 3600.0]),
        ("whole record", [0.0, 3600.0]),
    )
    for name, window in windows:
        wide, narrow = [], []
        for _ in range(args.rounds):
            wide.append(per_member(window, args.members))
            narrow.append(per_member(baseline_window, args.members))
        w, n = statistics.median(wide), statistics.median(narrow)
        print(f"{name}: {w * 1e3:.2f} ms a member against {n * 1e3:.2f} ms: statistics add {100 * (w / n - 1):.1f} %")


if __name__ == "__main__":
    main()

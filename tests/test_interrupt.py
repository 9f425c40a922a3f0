"""Ctrl-C stops a running ensemble promptly and leaves the interpreter usable."""

from __future__ import annotations

import _thread
import threading
import time

import pytest

from spardyn import _native, load_case


def test_keyboard_interrupt_stops_a_running_ensemble_within_a_second():
    # 64 members of 3600 s: several seconds of work on 2 cores, so the interrupt lands mid-run.
    cases = [load_case("paper-A", [f"waves.height={3.0 + i / 16}"]).native() for i in range(64)]
    timer = threading.Timer(0.5, _thread.interrupt_main)
    start = time.perf_counter()
    timer.start()
    with pytest.raises(KeyboardInterrupt):
        _native.ensemble(cases, threads=2)
    elapsed = time.perf_counter() - start
    timer.join()
    # The interrupt comes at 0.5 s; the watcher polls every 0.1 s and running members check the
    # cancel flag every 256 steps (about a millisecond), so 1.5 s total leaves a second of margin.
    assert elapsed < 1.5, elapsed
    # The interpreter and the core are still usable afterwards.
    out = _native.ensemble(cases[:1], threads=1)
    assert out["status"] == ["ok"]


def test_histories_too_large_for_memory_are_refused_before_running():
    from spardyn.errors import InputError

    case = load_case("paper-A").native()  # 72,001 samples of 7 numbers: 4 MB a member
    with pytest.raises(InputError, match="histories"):
        _native.ensemble([case] * 2000, threads=1, histories=True)

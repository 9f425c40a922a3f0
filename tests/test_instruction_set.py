"""The builds of the hot loops (spardyn_isa) give the same response.

Every build sums the same terms in the same order; the vector ones fuse their multiply-adds
(one rounding instead of two). `SPARDYN_ISA=baseline` makes a process run the baseline build,
so a run in a subprocess compares the two on this machine.
"""

import json
import os
import subprocess
import sys

import numpy as np
import pytest

import spardyn

# 600 s of paper-jonswap's sea (200 components, the irregular sum is the hot path) and of
# paper-A's regular wave (the Morison strips and the lines' sums are).
CASES = ["paper-jonswap", "paper-A"]
OVERRIDES = ["simulation.duration=600.0", "simulation.ramp_duration=100.0", "simulation.output_window=[0.0, 600.0]"]

RUN = """
import json, sys, spardyn
result = spardyn.simulate(sys.argv[2], json.loads(sys.argv[1]))
print(json.dumps({"isa": spardyn.instruction_set,
                  "surge": result.dataset["displacement"].values[:, 0].tolist(),
                  "pitch": result.dataset["displacement"].values[:, 4].tolist()}))
"""


def run_with(isa: str | None, case: str = "paper-jonswap") -> dict:
    env = dict(os.environ)
    env.pop("SPARDYN_ISA", None)
    if isa is not None:
        env["SPARDYN_ISA"] = isa
    out = subprocess.run(
        [sys.executable, "-c", RUN, json.dumps(OVERRIDES), case], env=env, check=True, capture_output=True, text=True
    )
    return json.loads(out.stdout)


def test_the_process_reports_its_build() -> None:
    assert spardyn.instruction_set in ("baseline", "avx2", "avx512")
    assert run_with("baseline")["isa"] == "baseline"
    # An unknown name leaves the best build.
    assert run_with("fastest-please")["isa"] == run_with(None)["isa"]


@pytest.mark.parametrize("case", CASES)
def test_the_baseline_build_gives_the_same_response(case: str) -> None:
    best, baseline = run_with(None, case), run_with("baseline", case)
    for dof in ("surge", "pitch"):
        a, b = np.asarray(best[dof]), np.asarray(baseline[dof])
        scale = np.abs(b).max()
        # The runs move (measured over the 600 s: 0.99 m of surge and 0.016 rad of pitch in
        # paper-jonswap, 1.16 m and 0.013 rad in paper-A): a floor ten times lower, so that the
        # comparison is not of near-zero records.
        assert scale > 0.1 if dof == "surge" else scale > 1e-3
        # Rounding (1e-16 per operation) amplified by 6,000 integrated steps: measured 1e-13 of
        # the largest value in paper-jonswap, 4.6e-13 in paper-A; bound 1e-10 (on a
        # baseline-only machine the two are identical).
        np.testing.assert_allclose(a, b, rtol=0, atol=1e-10 * scale)


@pytest.mark.parametrize("case", CASES)
def test_the_vector_builds_give_the_same_bits(case: str) -> None:
    best = run_with(None, case)
    if best["isa"] != "avx512":
        pytest.skip(f"one vector build at most on this machine ({best['isa']})")
    avx2 = run_with("avx2", case)
    assert avx2["isa"] == "avx2"
    assert avx2["surge"] == best["surge"] and avx2["pitch"] == best["pitch"]

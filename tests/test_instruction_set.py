"""The builds of the hot loops (spardyn_isa) give the same response.

Every build sums the same terms in the same order; the vector ones fuse their multiply-adds
(one rounding instead of two). `SPARDYN_ISA=baseline` makes the baseline build a process's
default, so a run in a subprocess compares the two on this machine; the `instruction_set=`
argument chooses the build of one call.
"""

import json
import os
import subprocess
import sys

import numpy as np
import pytest

import spardyn
from spardyn import _native
from spardyn.errors import InputError

# 600 s of paper-jonswap's sea (200 components, the irregular sum is the hot path) and of
# paper-A's regular wave (the Morison strips and the lines' sums are).
CASES = ["paper-jonswap", "paper-A"]
OVERRIDES = ["simulation.duration=600.0", "simulation.ramp_duration=100.0", "simulation.output_window=[0.0, 600.0]"]

RUN = """
import json, sys, spardyn
result = spardyn.simulate(sys.argv[2], json.loads(sys.argv[1]))
print(json.dumps({"isa": spardyn.instruction_set,
                  "ran": result.dataset.attrs["instruction_set"],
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


def test_the_process_reports_its_default_build() -> None:
    assert spardyn.instruction_set in ("baseline", "avx2", "avx512")
    baseline = run_with("baseline")
    assert baseline["isa"] == baseline["ran"] == "baseline"
    best = run_with(None)
    assert best["isa"] == best["ran"] == spardyn.instruction_set


def test_an_unknown_name_is_an_input_error_naming_it() -> None:
    with pytest.raises(InputError, match=r"^instruction_set: must be one of baseline, avx2, avx512 \(got avx3\)$"):
        spardyn.simulate("paper-A", instruction_set="avx3")
    # From the environment: the module still loads (its default left at the best) and each
    # call names the variable.
    env = dict(os.environ, SPARDYN_ISA="fastest-please")
    script = (
        "import spardyn\n"
        "try:\n    spardyn.simulate('paper-A', ['simulation.duration=10.0', 'simulation.output_window=[0.0, 10.0]'])\n"
        "except spardyn.errors.InputError as error:\n    print(spardyn.instruction_set, error)"
    )
    out = subprocess.run([sys.executable, "-c", script], env=env, check=True, capture_output=True, text=True)
    assert out.stdout.strip() == (
        f"{run_with(None)['isa']} SPARDYN_ISA: must be one of baseline, avx2, avx512 (got fastest-please)"
    )


# OVERRIDES with the window after the ramp (no CaseWarning in this process): the same histories.
AFTER_RAMP = [*OVERRIDES[:2], "simulation.output_window=[100.0, 600.0]"]


def test_the_argument_chooses_the_build_of_one_call_and_an_ensemble() -> None:
    # The same bits as the baseline process, in this one, whatever its default.
    expected = run_with("baseline")
    result = spardyn.simulate("paper-jonswap", AFTER_RAMP, instruction_set="baseline")
    assert result.dataset.attrs["instruction_set"] == "baseline"
    surge = result.dataset["displacement"].values[:, 0]
    assert surge.tolist() == expected["surge"]
    # Each member of an ensemble on two threads, on whichever worker runs it.
    case = spardyn.load_case("paper-jonswap", AFTER_RAMP)
    seeds = [case.with_overrides([f"waves.seed={seed}"]).native() for seed in (1, 2, 3)]
    raw = _native.ensemble(seeds, threads=2, histories=True, instruction_set="baseline")
    assert raw["instruction_set"] == "baseline"
    np.testing.assert_array_equal(raw["displacement"][0, :, 0], surge)
    for member, seed in zip(raw["displacement"], (1, 2, 3), strict=True):
        one = spardyn.simulate("paper-jonswap", [*AFTER_RAMP, f"waves.seed={seed}"], instruction_set="baseline")
        np.testing.assert_array_equal(member, one.dataset["displacement"].values)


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

"""The builds of the hot loops (spardyn_isa) give the same response.

Every build sums the same terms in the same order; the vector ones fuse their multiply-adds
(one rounding instead of two). `SPARDYN_ISA=baseline` makes the baseline build a process's
default, so a run in a subprocess compares the two on this machine; the `instruction_set=`
argument chooses the build of one call, of a sweep (locally; on Dask in tests/test_dask.py) and
of the commands' runs (`--instruction-set`).
"""

import json
import os
import subprocess
import sys
from pathlib import Path

import numpy as np
import pytest

import spardyn
from spardyn import _native, cli
from spardyn.design import seed_study
from spardyn.dofs import DOFS
from spardyn.errors import InputError
from spardyn.netcdf import open_dataset
from spardyn.sweeps import write_netcdf
from subprocesses import python_env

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


# Short runs of a few members for the sweeps and the commands: 200 s, the window after the ramp.
SHORT = {"simulation.duration": 200.0, "simulation.ramp_duration": 50.0, "simulation.output_window": [50.0, 200.0]}
SHORT_SET = [f"--set={key}={json.dumps(value)}" for key, value in SHORT.items()]
HEIGHTS = {"waves.height": [5.0, 7.0]}


def test_a_sweep_runs_and_records_the_build_it_is_given(tmp_path) -> None:
    base = spardyn.load_case("paper-A", SHORT)
    baseline = spardyn.sweep(base, grid=HEIGHTS, instruction_set="baseline")
    assert baseline.attrs["instruction_set"] == "baseline"
    assert (baseline["status"] == "ok").all()
    # Each member the single baseline run, bit for bit.
    for height in HEIGHTS["waves.height"]:
        one = spardyn.simulate(base, {"waves.height": height}, instruction_set="baseline")
        member = baseline.sel({"waves.height": height})
        for dof in DOFS:
            for stat in ("mean", "std", "max", "min"):
                assert float(member[f"{dof}_{stat}"]) == one.summary[dof][stat], (dof, stat)
    # The default run records the default and gives the same numbers but for the rounding of
    # the fused multiply-adds (the bound of test_the_baseline_build_gives_the_same_response).
    default = spardyn.sweep(base, grid=HEIGHTS)
    assert default.attrs["instruction_set"] == spardyn.instruction_set
    scale = float(np.abs(baseline["surge_max"]).max())
    assert scale > 0.1
    np.testing.assert_allclose(default["surge_max"], baseline["surge_max"], rtol=0, atol=1e-10 * scale)
    # The file keeps the build that ran, not the process's default.
    path = write_netcdf(baseline, tmp_path / "sweep.nc")
    assert open_dataset(path).attrs["instruction_set"] == "baseline"


def test_a_specs_options_choose_the_build_and_the_argument_wins(tmp_path) -> None:
    spec = tmp_path / "spec.toml"
    spec.write_text('base = "paper-A"\nmembers = [{}]\n[options]\ninstruction_set = "baseline"\n')
    loaded = spardyn.load_sweep_spec(spec).with_base(spardyn.load_case("paper-A", SHORT))
    assert loaded.run().attrs["instruction_set"] == "baseline"
    assert loaded.run(instruction_set=spardyn.instruction_set).attrs["instruction_set"] == spardyn.instruction_set


def test_a_sweep_refuses_a_bad_name_before_any_member_runs(monkeypatch) -> None:
    base = spardyn.load_case("paper-A", SHORT)
    sent: list[int] = []  # the members each ensemble call was sent
    ensemble = _native.ensemble

    def counting(cases, **options):
        sent.append(len(cases))
        return ensemble(cases, **options)

    monkeypatch.setattr(_native, "ensemble", counting)
    with pytest.raises(InputError, match=r"^instruction_set: must be one of baseline, avx2, avx512 \(got avx3\)$"):
        spardyn.sweep(base, grid=HEIGHTS, instruction_set="avx3")
    with pytest.raises(InputError, match=r"^instruction_set: must be a build's name .* got int$"):
        spardyn.sweep(base, grid=HEIGHTS, instruction_set=2)  # type: ignore[arg-type]
    assert sum(sent) == 0
    # The design runners check it once, too, rather than fail every member.
    with pytest.raises(InputError, match=r"^instruction_set: must be one of"):
        seed_study(spardyn.load_case("paper-jonswap", SHORT), [1, 2, 3], instruction_set="avx3")


def test_a_seed_study_runs_the_build_it_is_given() -> None:
    case = spardyn.load_case("paper-jonswap", SHORT)
    study = seed_study(case, [1, 2, 3], instruction_set="baseline")
    assert study.seeds.attrs["instruction_set"] == "baseline"
    one = spardyn.simulate(case, {"waves.seed": 2}, instruction_set="baseline")
    assert float(study.seeds["surge_max"].sel({"waves.seed": 2})) == one.summary["surge"]["max"]


def spardyn_command(*arguments: str) -> subprocess.CompletedProcess[str]:
    return subprocess.run(
        [sys.executable, "-m", "spardyn.cli", *arguments],
        env=python_env(),
        capture_output=True,
        text=True,
        timeout=300,
        check=False,
    )


def test_the_command_runs_and_records_the_build_it_is_given(tmp_path) -> None:
    out = tmp_path / "run"
    done = spardyn_command("run", "--instruction-set", "baseline", "--json", "--out", str(out), *SHORT_SET)
    assert done.returncode == 0, done.stderr
    printed = json.loads(done.stdout)
    assert printed["instruction_set"] == "baseline"
    expected = spardyn.simulate("paper-A", SHORT, instruction_set="baseline")
    assert printed["surge"]["max"] == expected.summary["surge"]["max"]
    assert open_dataset(out / "timeseries.nc").attrs["instruction_set"] == "baseline"
    # A name of no build: the parser's usage error, status 2.
    done = spardyn_command("run", "--instruction-set", "avx3", *SHORT_SET)
    assert done.returncode == 2
    assert "argument --instruction-set: invalid choice: 'avx3' (choose from 'baseline', 'avx2', 'avx512')" in done.stderr


SPECS = Path(spardyn.__file__).parent / "sweeps_examples"
COMMANDS = {
    "run": ["run", *SHORT_SET],
    "periods": ["periods", *SHORT_SET],
    "decay": ["decay", "--dof", "heave"],
    "sweep": ["sweep", str(SPECS / "wave-grid.toml")],
    "sensitivity": ["sensitivity", str(SPECS / "sensitivity-paper-A.toml")],
    "reproduce": ["reproduce", "--quick"],
}


@pytest.mark.parametrize("command", COMMANDS)
def test_every_command_that_simulates_takes_the_build(command, capsys) -> None:
    assert cli.parse_args(COMMANDS[command]).instruction_set is None  # the default: the environment's
    assert cli.parse_args([*COMMANDS[command], "--instruction-set", "avx2"]).instruction_set == "avx2"
    if spardyn.instruction_set == "avx512":
        pytest.skip("every build runs on this processor: none to refuse")
    # One the processor lacks: the core's input error, before any run, as the command's error.
    assert cli.main([*COMMANDS[command], "--instruction-set", "avx512"]) == 2
    err = capsys.readouterr().err
    assert err.splitlines()[-1] == (
        f"spardyn: error: instruction_set: this processor does not have it (its best is {spardyn.instruction_set}) "
        "(got avx512)"
    )
    assert "Traceback" not in err

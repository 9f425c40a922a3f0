"""Issue 21's bad input, as a user writes it in a spec file: an empty or degenerate range, a
distribution with invalid parameters, a statistic that does not exist, fewer seeds than a
Gumbel fit needs (a scatter diagram whose probabilities do not sum to 1 is in
test_design_fatigue_sweep.py). Each is an error naming the file and the key, found when the
spec loads (before anything runs), and from the command line a message, not a traceback."""

from __future__ import annotations

import subprocess
import sys
from pathlib import Path

import numpy as np
import pytest

import spardyn
from spardyn.cli import main
from spardyn.design import load_sensitivity_spec
from spardyn.errors import CaseError
from spardyn.sweeps.dataset import NUMERIC_VARIABLES


def sensitivity_file(tmp_path: Path, parameter: str, method: str = "sobol") -> Path:
    spec = tmp_path / "study.toml"
    spec.write_text(
        f'base = "paper-A"\nmethod = "{method}"\nsamples = 8\noutputs = ["surge_amplitude"]\n'
        f'[parameters]\n"waves.height" = {parameter}\n'
    )
    return spec


@pytest.mark.parametrize(
    ("parameter", "key", "reason"),
    [
        ("{ range = [] }", "range", "must be [low, high], two numbers, got []"),
        ("{ range = [9.0] }", "range", "must be [low, high], two numbers"),
        ("{ range = [9.0, 9.0] }", "range", "must be [low, high] with low < high, got [9.0, 9.0]"),
        ("{ range = [9.0, 3.0] }", "range", "must be [low, high] with low < high"),
        ("{ range = [3.0, inf] }", "range[1]", "must be a finite number, got inf"),
        ('{ distribution = "normal", mean = 7.0, std = -1.0 }', "std", "must be > 0, got -1.0"),
        ('{ distribution = "normal", mean = 7.0, std = nan }', "std", "must be a finite number, got nan"),
        ('{ distribution = "normal", mean = 7.0 }', "std", "required key missing for a normal parameter"),
        ('{ distribution = "lognormal", mean = 0.0, std = 1.0 }', "mean", "must be > 0 for a lognormal parameter"),
        ('{ distribution = "lognormal", mean = -7.0, std = 1.0 }', "mean", "must be > 0 for a lognormal parameter"),
        ('{ distribution = "lognormal", mean = 7.0, std = 0.0 }', "std", "must be > 0, got 0.0"),
        (
            '{ distribution = "truncated_normal", mean = 7.0, std = 1.0, range = [5.0, 5.0] }',
            "range",
            "must be [low, high] with low < high",
        ),
        ('{ distribution = "truncated_normal", mean = 7.0, std = 0.0, range = [3.0, 9.0] }', "std", "must be > 0"),
        ('{ distribution = "normal", mean = 7.0, std = 1.0, range = [3.0, 9.0] }', "range", "unknown key"),
        ('{ distribution = "weibull", mean = 7.0 }', "distribution", "must be one of"),
    ],
)
def test_a_bad_parameter_names_the_file_and_key(
    tmp_path: Path, capsys: pytest.CaptureFixture[str], parameter: str, key: str, reason: str
) -> None:
    spec = sensitivity_file(tmp_path, parameter)
    expected = f'study.toml: parameters."waves.height".{key}: {reason}'
    with pytest.raises(CaseError) as raised:
        load_sensitivity_spec(spec)
    assert expected in str(raised.value)
    assert main(["sensitivity", str(spec)]) == 2
    assert expected in capsys.readouterr().err


def test_an_unbounded_distribution_cannot_be_screened(tmp_path: Path) -> None:
    spec = sensitivity_file(tmp_path, '{ distribution = "normal", mean = 7.0, std = 1.0 }', "morris")
    with pytest.raises(CaseError, match="study.toml: .*a Morris grid reaches the 0 and 1 quantiles"):
        load_sensitivity_spec(spec)


def seed_spec(tmp_path: Path, seeds: list[int], reduce: str) -> Path:
    spec = tmp_path / "seeds.toml"
    spec.write_text(f'base = "paper-jonswap"\n[grid]\n"waves.seed" = {seeds}\n[reduce]\n{reduce}')
    return spec


@pytest.mark.parametrize(
    ("seeds", "reduce", "expected"),
    [
        (
            [1, 2],
            "",
            "seeds.toml: reduce.over: a Gumbel fit needs at least 3 seeds, the sweep has 2 along 'waves.seed'",
        ),
        ([1], "", "seeds.toml: reduce.over: a Gumbel fit needs at least 3 seeds, the sweep has 1"),
        (
            [1, 2, 3],
            'variables = ["surge_max", "heave_maxx"]\n',
            "seeds.toml: reduce.variables[1]: no variable 'heave_maxx' in a sweep's dataset",
        ),
        (
            [1, 2, 3],
            'variables = ["surge_mean"]\n',
            "seeds.toml: reduce.variables[0]: 'surge_mean' is not a maximum or minimum",
        ),
    ],
)
def test_a_bad_reduction_is_refused_before_the_sweep_runs(
    tmp_path: Path, seeds: list[int], reduce: str, expected: str
) -> None:
    spec = seed_spec(tmp_path, seeds, reduce)
    with pytest.raises(CaseError) as raised:
        spardyn.load_sweep_spec(spec)
    assert str(raised.value).startswith(f"{spec}: {expected.removeprefix('seeds.toml: ')}")
    command = [sys.executable, "-m", "spardyn.cli", "sweep", str(spec)]
    done = subprocess.run(command, check=False, capture_output=True, text=True, timeout=120)
    assert done.returncode == 2 and expected in done.stderr and "Traceback" not in done.stderr


def test_the_names_a_spec_may_give_are_a_sweeps_variables() -> None:
    short = {
        "simulation.duration": 20.0,
        "simulation.time_step": 0.2,
        "simulation.ramp_duration": 5.0,
        "simulation.output_window": [10.0, 20.0],
    }
    dataset = spardyn.sweep(spardyn.load_case("paper-A", short), members=[{}], threads=1)
    numeric = {
        str(name)
        for name, variable in dataset.data_vars.items()
        if "member" in variable.dims and np.issubdtype(variable.dtype, np.number)
    }
    assert numeric == set(NUMERIC_VARIABLES)

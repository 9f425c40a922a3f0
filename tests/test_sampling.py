"""Random sweeps beyond uniform: Latin hypercube and Sobol samples (scipy.stats.qmc) and
per-parameter distributions, seeded and reproducible (spardyn.sweeps.sampling).

The sampling is checked on the plan (no simulation); the runs are short (60 s at dt = 0.2 s).
"""

from __future__ import annotations

import json
import math
import subprocess
import sys
import textwrap
from pathlib import Path

import numpy as np
import pytest
import scipy.stats
from scipy.stats import qmc

from spardyn.cases import load_case
from spardyn.errors import CaseError
from spardyn.sweeps import load_sweep_spec, sweep
from spardyn.sweeps.plan import _plan
from spardyn.sweeps.sampling import unit_sample
from subprocesses import python_env

SHORT = {
    "simulation.duration": 60.0,
    "simulation.time_step": 0.2,
    "simulation.output_window": [30.0, 60.0],
    "simulation.ramp_duration": 20.0,
}
SET_SHORT = [
    "--set",
    "simulation.duration=60.0",
    "--set",
    "simulation.time_step=0.2",
    "--set",
    "simulation.output_window=[30.0,60.0]",
    "--set",
    "simulation.ramp_duration=20.0",
]


@pytest.fixture(scope="module")
def paper_a():
    return load_case("paper-A")


def members(base, random) -> np.ndarray:
    """The plan's sample, ``(count, D)``, in the order of ``random["parameters"]``."""
    plan = _plan(base, None, None, random)
    return np.array([[member[path] for path in random["parameters"]] for member in plan.overrides])


def write(path: Path, text: str) -> Path:
    path.write_text(textwrap.dedent(text), encoding="utf-8")
    return path


# ---------------------------------------------------------------------------------------------
# The default: today's members, bit for bit.


def test_an_existing_spec_keeps_its_members_bit_for_bit(tmp_path, paper_a):
    spec = load_sweep_spec(
        write(
            tmp_path / "random.toml",
            """\
            base = "paper-A"
            [random]
            count = 4
            seed = 11
            [random.parameters]
            "waves.height" = [3.0, 6.0]
            waves.period = [10.0, 14.0]
            """,
        )
    )
    sample = members(spec.base, spec.random)
    # The members main drew before methods existed (repr of each float).
    before = [
        [3.385710608307599, 11.99711144976046],
        [4.804495072870072, 10.114756033487778],
        [3.4437782537323676, 13.712844091841479],
        [3.2112617284625906, 10.519095797597192],
    ]
    assert sample.tolist() == before
    # ... which are low + (high - low) u of numpy's PCG64(seed) draws.
    u = np.random.Generator(np.random.PCG64(11)).random((4, 2))
    assert np.array_equal(sample, np.array([3.0, 10.0]) + np.array([3.0, 4.0]) * u)
    # method = "uniform" and the { range = ... } table are the same members.
    as_tables = {
        **spec.random,
        "method": "uniform",
        "parameters": {
            "waves.height": {"range": [3.0, 6.0]},
            "waves.period": {"distribution": "uniform", "range": [10.0, 14.0]},
        },
    }
    assert np.array_equal(members(paper_a, as_tables), sample)


# ---------------------------------------------------------------------------------------------
# The unit hypercube.


@pytest.mark.parametrize("count", [1, 7, 50, 256])
def test_a_latin_hypercube_holds_one_point_in_each_slice(count):
    unit = unit_sample("lhs", count, 3, seed=4)
    assert unit.shape == (count, 3)
    for column in unit.T:
        assert sorted(np.floor(column * count).astype(int).tolist()) == list(range(count))
    # Seeded: the same seed the same design, another seed another.
    assert np.array_equal(unit_sample("lhs", count, 3, seed=4), unit)
    if count > 1:
        assert not np.array_equal(unit_sample("lhs", count, 3, seed=5), unit)


def test_lhs_members_are_stratified_in_each_parameters_quantiles(paper_a):
    random = {
        "count": 40,
        "seed": 2,
        "method": "lhs",
        "parameters": {
            "waves.height": [3.0, 7.0],
            "waves.period": {"distribution": "normal", "mean": 12.0, "std": 1.0},
        },
    }
    sample = members(paper_a, random)
    # Each of 40 equal-probability bins of each parameter holds exactly one member.
    for column, distribution in zip(
        sample.T, (scipy.stats.uniform(3.0, 4.0), scipy.stats.norm(12.0, 1.0)), strict=True
    ):
        edges = distribution.ppf(np.linspace(0.0, 1.0, 41))
        counts, _ = np.histogram(column, bins=edges)
        assert counts.tolist() == [1] * 40


def test_sobol_is_balanced_and_beats_uniform_discrepancy():
    count = 256
    unit = unit_sample("sobol", count, 3, seed=9)
    assert ((unit > 0.0) & (unit < 1.0)).all()
    # A (t, m, s)-net: each coordinate's 256 slices hold one point each, and the first two
    # coordinates (t = 0) one point in each of the 16 x 16 boxes of area 1/256.
    for column in unit.T:
        assert sorted(np.floor(column * count).astype(int).tolist()) == list(range(count))
    boxes = np.floor(unit[:, 0] * 16).astype(int) * 16 + np.floor(unit[:, 1] * 16).astype(int)
    assert sorted(boxes.tolist()) == list(range(256))
    # Lower (centred L2) discrepancy than independent draws, seed after seed.
    for seed in range(5):
        sobol = qmc.discrepancy(unit_sample("sobol", count, 3, seed))
        uniform = qmc.discrepancy(unit_sample("uniform", count, 3, seed))
        assert sobol < 0.5 * uniform, seed
    # A larger power of 2 with the same seed extends the sample.
    assert np.array_equal(unit_sample("sobol", 512, 3, seed=9)[:256], unit)


# ---------------------------------------------------------------------------------------------
# The quantile mapping against scipy.stats.


def test_distributions_map_through_their_quantiles(paper_a):
    count = 4096
    parameters = {
        "waves.height": {"distribution": "normal", "mean": 5.0, "std": 0.5},
        "waves.period": {"distribution": "lognormal", "mean": 12.0, "std": 1.5},
        "damping.ratio": {"distribution": "truncated_normal", "mean": 0.05, "std": 0.02, "range": [0.03, 0.06]},
        "hydrodynamics.drag_coefficient": {"range": [0.6, 1.2]},
    }
    for method in ("uniform", "lhs", "sobol"):
        sample = members(paper_a, {"count": count, "seed": 3, "method": method, "parameters": parameters})
        height, period, ratio, drag = sample.T
        # Independent draws: within 4 standard errors (mean s/sqrt(n), std about s/sqrt(2n)
        # for a normal); LHS and Sobol are closer still.
        assert abs(height.mean() - 5.0) < 4 * 0.5 / math.sqrt(count), method
        assert abs(height.std() - 0.5) < 4 * 0.5 / math.sqrt(2 * count), method
        # The lognormal's own mean and standard deviation are the given ones (its kurtosis is
        # larger: 8 standard errors for the std).
        assert abs(period.mean() - 12.0) < 4 * 1.5 / math.sqrt(count), method
        assert abs(period.std() - 1.5) < 8 * 1.5 / math.sqrt(2 * count), method
        # The truncated normal stays in its range, with the closed-form mean
        # mu + sigma (phi(a) - phi(b)) / (Phi(b) - Phi(a)).
        assert ((ratio >= 0.03) & (ratio <= 0.06)).all(), method
        a, b = (0.03 - 0.05) / 0.02, (0.06 - 0.05) / 0.02
        phi, big_phi = scipy.stats.norm.pdf, scipy.stats.norm.cdf
        expected = 0.05 + 0.02 * (phi(a) - phi(b)) / (big_phi(b) - big_phi(a))
        assert abs(ratio.mean() - expected) < 4 * 0.02 / math.sqrt(count), method
        assert ((drag >= 0.6) & (drag < 1.2)).all(), method
        # Each a sample of its scipy.stats distribution (Kolmogorov-Smirnov; the seed is fixed).
        sigma = math.sqrt(math.log1p((1.5 / 12.0) ** 2))
        lognormal = scipy.stats.lognorm(s=sigma, scale=12.0 * math.exp(-0.5 * sigma * sigma))
        assert scipy.stats.kstest(period, lognormal.cdf).pvalue > 0.01, method
        assert scipy.stats.kstest(height, scipy.stats.norm(5.0, 0.5).cdf).pvalue > 0.01, method


# ---------------------------------------------------------------------------------------------
# Runs: Python and the command, reproducible.


def test_a_python_sweep_takes_the_same_description_and_is_reproducible(paper_a):
    base = load_case("paper-A", SHORT)
    random = {
        "count": 4,
        "seed": 21,
        "method": "sobol",
        "parameters": {
            "waves.height": {"distribution": "truncated_normal", "mean": 5.0, "std": 1.0, "range": [3.0, 7.0]},
            "waves.period": [10.0, 14.0],
        },
    }
    one = sweep(base, random=random, threads=1)
    two = sweep(base, random=random, threads=2, chunk_size=1)
    assert set(one.variables) == set(two.variables)
    for name in one.variables:
        assert np.array_equal(one[name].values, two[name].values, equal_nan=one[name].dtype.kind == "f"), name
    assert (one["status"].values == "ok").all()
    assert np.array_equal(one["waves.height"].values, members(base, random)[:, 0])
    assert one.attrs["sampling_method"] == "sobol" and one.attrs["seed"] == 21
    assert json.loads(one.attrs["sampling_distributions"]) == random["parameters"]
    assert one.attrs["sweep_kind"] == "random" and json.loads(one.attrs["parameters"]) == [
        "waves.height",
        "waves.period",
    ]


def test_the_same_description_draws_the_same_members_in_another_process(paper_a):
    random = {
        "count": 16,
        "seed": 6,
        "parameters": {
            "waves.height": {"distribution": "lognormal", "mean": 5.0, "std": 1.0},
            "waves.period": [10.0, 14.0],
        },
    }
    code = (
        "import json, sys\n"
        "from spardyn.cases import load_case\n"
        "from spardyn.sweeps.plan import _plan\n"
        "random = json.loads(sys.argv[1])\n"
        "for method in ('uniform', 'lhs', 'sobol'):\n"
        "    plan = _plan(load_case('paper-A'), None, None, {**random, 'method': method})\n"
        "    print(json.dumps([[repr(v) for v in member.values()] for member in plan.overrides]))\n"
    )
    env = python_env()
    done = subprocess.run(
        [sys.executable, "-c", code, json.dumps(random)],
        env=env,
        capture_output=True,
        text=True,
        timeout=120,
        check=False,
    )
    assert done.returncode == 0, done.stderr
    for method, line in zip(("uniform", "lhs", "sobol"), done.stdout.splitlines(), strict=True):
        here = members(paper_a, {**random, "method": method})
        assert json.loads(line) == [[repr(float(v)) for v in row] for row in here], method


def test_the_sweep_command_runs_a_sampled_spec(tmp_path, capsys):
    from spardyn.cli import main

    spec = write(
        tmp_path / "lhs.toml",
        """\
        base = "paper-A"
        [random]
        count = 3
        seed = 8
        method = "lhs"
        [random.parameters]
        waves.height = { distribution = "normal", mean = 5.0, std = 0.5 }
        "waves.period" = [10.0, 14.0]
        [options]
        threads = 1
        """,
    )
    out = tmp_path / "lhs.nc"
    assert main(["sweep", str(spec), *SET_SHORT, "--json", "--out", str(out)]) == 0
    facts = json.loads(capsys.readouterr().out)
    assert facts["kind"] == "random" and facts["members"] == 3 and facts["failed"] == 0
    assert facts["sampling"] == {"method": "lhs", "seed": 8}
    assert facts["parameters"] == ["waves.height", "waves.period"]
    import xarray as xr

    loaded = load_sweep_spec(spec)
    with xr.open_dataset(out) as back:
        assert back.attrs["sampling_method"] == "lhs" and back.attrs["seed"] == 8
        assert np.array_equal(back["waves.height"].values, members(loaded.base, loaded.random)[:, 0])


def test_the_shipped_sampling_example_loads():
    example = Path(__file__).parents[1] / "python/spardyn/sweeps_examples/sobol-paper-A.toml"
    spec = load_sweep_spec(example)
    assert spec.kind == "random" and spec.random is not None and spec.random["method"] == "sobol"
    sample = members(spec.base, spec.random)
    assert sample.shape == (spec.random["count"], len(spec.random["parameters"]))


# ---------------------------------------------------------------------------------------------
# Bad input names the key.

RANGE = {"waves.height": [3.0, 6.0]}


@pytest.mark.parametrize(
    ("random", "field", "reason"),
    [
        (
            {"count": 4, "seed": 1, "method": "halton", "parameters": RANGE},
            "random.method",
            "one of uniform, lhs, sobol",
        ),
        ({"count": 4, "seed": 1, "method": 2, "parameters": RANGE}, "random.method", "one of uniform, lhs, sobol"),
        (
            {"count": 4, "seed": 1, "methods": "lhs", "parameters": RANGE},
            "random.methods",
            "count, seed, parameters, method",
        ),
        ({"count": 100, "seed": 1, "method": "sobol", "parameters": RANGE}, "random.count", "take 64 or 128"),
        ({"count": 3, "seed": 1, "method": "sobol", "parameters": RANGE}, "random.count", "power of 2"),
        (
            {"count": 4, "seed": 1, "method": "sobol", "parameters": {f"p{i}": [0.0, 1.0] for i in range(21202)}},
            "random.parameters",
            "at most 21201 parameters",
        ),
        (
            {
                "count": 4,
                "seed": 1,
                "parameters": {"waves.height": {"distribution": "normal", "mean": 5.0, "std": 0.0}},
            },
            'random.parameters."waves.height".std',
            "must be > 0",
        ),
        (
            {"count": 4, "seed": 1, "parameters": {"waves.height": {"distribution": "weibull", "mean": 5.0}}},
            'random.parameters."waves.height".distribution',
            "must be one of uniform, normal, lognormal, truncated_normal",
        ),
        (
            {
                "count": 4,
                "seed": 1,
                "parameters": {"waves.height": {"distribution": "lognormal", "mean": -1.0, "std": 1.0}},
            },
            'random.parameters."waves.height".mean',
            "must be > 0 for a lognormal",
        ),
        (
            {"count": 4, "seed": 1, "parameters": {"waves.height": {"distribution": "normal", "mean": 5.0}}},
            'random.parameters."waves.height".std',
            "required key missing",
        ),
        (
            {
                "count": 4,
                "seed": 1,
                "parameters": {"waves.height": {"distribution": "normal", "mean": 5.0, "std": 1.0, "range": [1, 2]}},
            },
            'random.parameters."waves.height".range',
            "unknown key for a normal parameter",
        ),
        (
            {
                "count": 4,
                "seed": 1,
                "parameters": {
                    "waves.height": {"distribution": "truncated_normal", "mean": 5.0, "std": 1.0, "range": [6, 4]}
                },
            },
            'random.parameters."waves.height".range',
            "low < high",
        ),
        (
            {"count": 4, "seed": 1, "parameters": {"waves.height": {"range": [2.0, 2.0]}}},
            'random.parameters."waves.height".range',
            "low < high",
        ),
        (
            {"count": 4, "seed": 1, "parameters": {"waves.height": {"range": [-1.7e308, 1.7e308]}}},
            'random.parameters."waves.height".range',
            "high - low must be a finite number",
        ),
        (
            {"count": 4, "seed": 1, "parameters": {"waves.height": "3 to 6"}},
            'random.parameters."waves.height"',
            "a distribution table",
        ),
        (
            {
                "count": 4,
                "seed": 1,
                "parameters": {"waves.hieght": {"distribution": "normal", "mean": 5.0, "std": 1.0}},
            },
            'random.parameters."waves.hieght"',
            "not a parameter of case paper-A",
        ),
    ],
)
def test_bad_sampling_is_a_case_error_naming_the_key(paper_a, random, field, reason):
    with pytest.raises(CaseError) as caught:
        sweep(paper_a, random=random)
    assert caught.value.field == field
    assert reason in caught.value.reason


def test_a_bad_spec_names_the_file_and_the_key(tmp_path):
    path = write(
        tmp_path / "bad.toml",
        """\
        base = "paper-A"
        [random]
        count = 48
        seed = 1
        method = "sobol"
        [random.parameters]
        waves.height = { distribution = "normal", mean = 5.0, std = 0.5 }
        """,
    )
    with pytest.raises(CaseError) as caught:
        load_sweep_spec(path)
    assert caught.value.file == str(path) and caught.value.field == "random.count"
    assert "take 32 or 64" in caught.value.reason
    path.write_text(path.read_text().replace("count = 48", "count = 32").replace("std = 0.5", "std = -0.5"))
    with pytest.raises(CaseError) as caught:
        load_sweep_spec(path)
    assert caught.value.field == 'random.parameters."waves.height".std'

"""spardyn.sweep, sweep specs and the ``spardyn sweep`` command (local runs; Dask in test_dask.py).

Every simulation is short (60 s at dt = 0.2 s) so the suite stays fast on two cores.
"""

from __future__ import annotations

import argparse
import json
import textwrap
from pathlib import Path

import numpy as np
import pytest
import xarray as xr

import spardyn
from spardyn.cases import load_case
from spardyn.errors import CaseError, InputError
from spardyn.simulation import simulate
from spardyn.sweeps import DOFS, STATS, load_sweep_spec, main, sweep, sweep_summary, sweep_table, write_netcdf

SHORT = {
    "simulation.duration": 60.0,
    "simulation.time_step": 0.2,
    "simulation.output_window": [30.0, 60.0],
    "simulation.ramp_duration": 20.0,
}
SHORT_TOML = """\
extends = "paper-A"
name = "paper-A-short"

[simulation]
duration = 60.0
time_step = 0.2
output_window = [30.0, 60.0]
ramp_duration = 20.0
"""
SUMMARY_VARIABLES = [f"{dof}_{stat}" for dof in DOFS for stat in STATS]


@pytest.fixture(scope="module")
def base():
    return load_case("paper-A", SHORT)


@pytest.fixture(scope="module")
def grid_result(base):
    return sweep(base, grid={"waves.height": [3.0, 5.0], "waves.period": [10.0, 12.5, 14.0]})


def assert_same(first: xr.Dataset, second: xr.Dataset) -> None:
    """Every variable and coordinate bit-identical (NaN equal to NaN), same names and dims."""
    assert set(first.variables) == set(second.variables)
    for name in first.variables:
        a, b = first[name], second[name]
        assert a.dims == b.dims, name
        assert np.array_equal(a.values, b.values, equal_nan=a.dtype.kind == "f"), name


def test_the_native_ensemble_is_built():
    # The tests below run the real core; without it they fail, this one says why.
    assert hasattr(spardyn._native, "ensemble"), "spardyn._native.ensemble missing: rebuild (maturin develop)"


# ---------------------------------------------------------------------------------------------
# Grids.


def test_grid_parameters_are_dimensions_with_their_values(grid_result):
    ds = grid_result
    assert ds.sizes["waves.height"] == 2 and ds.sizes["waves.period"] == 3
    assert ds["waves.height"].values.tolist() == [3.0, 5.0]
    assert ds["waves.period"].values.tolist() == [10.0, 12.5, 14.0]
    for name in [*SUMMARY_VARIABLES, "mean_iterations", "status", "message", "error_kind"]:
        assert ds[name].dims == ("waves.height", "waves.period"), name
    assert ds["tension_max"].dims == ("waves.height", "waves.period", "line")
    assert ds.sizes["line"] == 4  # paper-A's four lines
    assert (ds["status"].values == "ok").all()
    assert (ds["message"].values == "").all()
    assert np.isfinite(ds["surge_amplitude"].values).all()
    assert ds.attrs["base_case"] == "paper-A" and ds.attrs["sweep_kind"] == "grid"
    assert ds.attrs["members"] == 6 and ds.attrs["failed"] == 0
    assert ds.attrs["wall_seconds"] > 0.0 and ds.attrs["threads"] >= 1


def test_each_grid_cell_is_the_run_of_its_own_parameters(base, grid_result):
    # An independent path: the single-case simulator on the cell's case.
    case = base.with_overrides({"waves.height": 5.0, "waves.period": 12.5})
    alone = simulate(case).summary
    cell = grid_result.sel({"waves.height": 5.0, "waves.period": 12.5})
    for dof in DOFS:
        for stat in ("max", "min", "mean", "amplitude", "record_max", "record_min", "record_peak"):
            assert float(cell[f"{dof}_{stat}"]) == pytest.approx(alone[dof][stat], rel=1e-9, abs=1e-12), (dof, stat)


def test_larger_waves_give_larger_surge_and_tension(grid_result):
    # Physics as a check that each member got its own wave: at every period the 5 m wave moves
    # the spar more, and pulls the lines harder, than the 3 m one.
    surge = grid_result["surge_amplitude"]
    assert (surge.sel({"waves.height": 5.0}) > surge.sel({"waves.height": 3.0})).all()
    tension = grid_result["tension_max"].max("line")
    assert (tension.sel({"waves.height": 5.0}) > tension.sel({"waves.height": 3.0})).all()


def test_grid_over_integers_past_64_bits():
    # A seed may be any 64-bit unsigned integer; as a grid coordinate, 2**64 - 1 did not fit
    # numpy's int64 and the sweep died in an OverflowError. Past int64, the values are text.
    jonswap = load_case("paper-jonswap", SHORT)
    ds = sweep(jonswap, grid={"waves.seed": [0, 2**64 - 1]})
    assert (ds["status"].values == "ok").all()
    assert ds["waves.seed"].values.tolist() == ["0", str(2**64 - 1)]
    assert ds["surge_max"].values[0] != ds["surge_max"].values[1]  # two seas, two responses


def test_grid_over_strings_and_booleans(base):
    ds = sweep(base, grid={"stiffness.coupled": [True, False], "mooring.model": ["exact", "paper"]})
    assert ds["stiffness.coupled"].dtype == bool
    assert ds["mooring.model"].values.tolist() == ["exact", "paper"]
    assert (ds["status"].values == "ok").all()


# ---------------------------------------------------------------------------------------------
# Member lists and random samples.


def test_a_member_the_core_refuses_over_a_key_is_blamed_like_a_single_run(base):
    # A spar heavier than its whole hull afloat: only the core knows the hull's volume. The
    # member's message is the single run's CaseError, against the override that set the weight.
    heavy = {"spar.weight": 1e12}
    with pytest.raises(CaseError) as alone:
        simulate(base, heavy)
    ds = sweep(base, members=[{"waves.height": 4.0}, heavy])
    assert ds["status"].values.tolist() == ["ok", "failed"]
    assert ds["error_kind"].values.tolist() == ["", "CaseError"]
    message = ds["message"].values[1]
    assert message == str(alone.value)
    assert message.startswith("shipped:paper-A: spar.weight: ") and "set by an override" in message


# A member the core refuses to build: no initial mooring configuration with a 1 N pretension,
# an input error the core names by its key (a CaseError blaming the override).
NO_MOORING = {"mooring.initial_horizontal_force": 1.0}


def test_failed_members_fail_alone(base):
    members = [
        {"waves.height": 4.0},
        NO_MOORING,  # fails in the core, at its input
        {"waves.height": -1.0},  # fails validation: never reaches the core
        {"waves.hieght": 5.0},
        {"damping.ratio": 0.02},
    ]
    ds = sweep(base, members=members)
    assert ds["status"].values.tolist() == ["ok", "failed", "failed", "failed", "ok"]
    assert ds["error_kind"].values.tolist() == ["", "CaseError", "CaseError", "CaseError", ""]
    message = ds["message"].values[1]
    assert message.startswith("shipped:paper-A: mooring.initial_horizontal_force: ") and "no initial configuration" in message
    assert "waves.height" in ds["message"].values[2] and "must be >= 0" in ds["message"].values[2]
    assert "waves.hieght" in ds["message"].values[3] and "unknown key" in ds["message"].values[3]
    for name in [*SUMMARY_VARIABLES, "mean_iterations", "tension_max", "tension_min"]:
        assert np.isnan(ds[name].values[1:4]).all(), name
    # The others are exactly what they would be alone.
    alone = sweep(base, members=[members[0], members[4]])
    for name in [*SUMMARY_VARIABLES, "tension_max", "tension_min", "mean_iterations"]:
        assert np.isfinite(alone[name].values).all(), name
        assert np.array_equal(ds[name].values[[0, 4]], alone[name].values), name
    # Coordinates: the value each member asked for, else the base case's.
    assert ds["waves.height"].values.tolist() == [4.0, 7.0, -1.0, 7.0, 7.0]
    assert ds["damping.ratio"].values.tolist() == [0.05, 0.05, 0.05, 0.05, 0.02]
    assert ds["mooring.initial_horizontal_force"].values.tolist() == [2.5e6, 1.0, 2.5e6, 2.5e6, 2.5e6]
    assert ds.attrs["failed"] == 3


def test_random_samples_are_reproducible_by_seed(base):
    spec = {"count": 6, "seed": 11, "parameters": {"waves.height": [3.0, 6.0], "waves.period": [10.0, 14.0]}}
    first = sweep(base, random=spec)
    again = sweep(base, random=spec)
    assert_same(first, again)
    heights = first["waves.height"].values
    assert ((heights >= 3.0) & (heights < 6.0)).all() and len(set(heights)) == 6
    periods = first["waves.period"].values
    assert ((periods >= 10.0) & (periods < 14.0)).all()
    other = sweep(base, random={**spec, "seed": 12, "count": 2})
    assert not np.array_equal(other["waves.height"].values, heights[:2])
    # A larger count with the same seed extends the sample.
    more = sweep(base, random={**spec, "count": 2})
    assert np.array_equal(more["waves.height"].values, heights[:2])
    assert np.array_equal(more["surge_max"].values, first["surge_max"].values[:2])
    assert first.attrs["seed"] == 11


# ---------------------------------------------------------------------------------------------
# Determinism.


def test_one_thread_equals_two_threads_exactly(base):
    members = [{"waves.height": h, "waves.period": t} for h, t in [(3.0, 10.0), (6.0, 12.5), (4.5, 14.0)]]
    members.insert(1, {"waves.period": 0.0})  # failed members in the middle: validation,
    members.insert(3, {"waves.height": 200.0})  # the core (a line overstretched at t = 19.8 s)
    one = sweep(base, members=members, threads=1, histories=True)
    two = sweep(base, members=members, threads=2, histories=True)
    assert one.attrs["threads"] == 1 and two.attrs["threads"] == 2
    assert one["status"].values.tolist() == ["ok", "failed", "ok", "failed", "ok"]
    assert one["error_kind"].values.tolist() == ["", "CaseError", "", "CatenaryError", ""]
    assert_same(one, two)
    # Chunking (one ensemble call per member) changes nothing either.
    assert_same(one, sweep(base, members=members, threads=2, histories=True, chunk_size=1))


def test_histories_are_the_summarised_response(base):
    ds = sweep(base, grid={"waves.height": [3.0, 6.0]}, histories=True)
    assert ds["displacement"].dims == ("waves.height", "time", "dof")
    assert ds["dof"].values.tolist() == list(DOFS)
    step = np.diff(ds["time"].values)
    assert step == pytest.approx(0.2, rel=1e-9)
    assert ds["time"].values[-1] == pytest.approx(60.0, rel=1e-9)
    surge = ds["displacement"].sel(dof="surge")
    assert np.array_equal(surge.max("time").values, ds["surge_record_max"].values)
    assert np.array_equal(surge.min("time").values, ds["surge_record_min"].values)
    window = surge.sel(time=slice(30.0 - 1e-6, 60.0 + 1e-6))
    assert np.array_equal(window.max("time").values, ds["surge_max"].values)


def test_members_with_different_time_steps_keep_their_own_times(base):
    ds = sweep(base, members=[{}, {"simulation.time_step": 0.25}], histories=True)
    assert "time" not in ds.coords
    times = ds["member_time"].values
    assert ds["member_time"].dims == ("member", "time") and times.shape == (2, 301)
    assert np.diff(times[0]) == pytest.approx(0.2, rel=1e-9)
    assert np.diff(times[1, :241]) == pytest.approx(0.25, rel=1e-9)
    assert np.isnan(times[1, 241:]).all() and np.isnan(ds["displacement"].values[1, 241:]).all()


def test_progress_reaches_one(base):
    seen = []
    sweep(base, members=[{"waves.height": 3.0}, {"waves.height": -1.0}, {}], progress=seen.append)
    assert seen and seen[-1] == 1.0
    assert seen == sorted(seen) and all(0.0 <= fraction <= 1.0 for fraction in seen)


# ---------------------------------------------------------------------------------------------
# Bad arguments.


@pytest.mark.parametrize(
    ("arguments", "field", "reason"),
    [
        ({}, "", "exactly one of grid, members or random"),
        ({"grid": {"waves.height": [3.0]}, "members": [{}]}, "", "got grid and members"),
        ({"grid": {"waves.height": []}}, 'grid."waves.height"', "non-empty"),
        ({"grid": {"waves.height": [3.0, 3.0]}}, 'grid."waves.height"', "distinct"),
        ({"grid": {"waves.height": 3.0}}, 'grid."waves.height"', "array of values"),
        ({"grid": {"waves.hieght": [3.0]}}, 'grid."waves.hieght"', "not a parameter of case paper-A"),
        ({"members": []}, "members", "non-empty"),
        ({"random": {"count": 0, "seed": 1, "parameters": {"waves.height": [1, 2]}}}, "random.count", ">= 1"),
        ({"random": {"count": 2, "parameters": {"waves.height": [1, 2]}}}, "random.seed", "required"),
        # A runaway count is refused before the samples are drawn (1e9 members: 11 GB at once).
        (
            {"random": {"count": 10**9, "seed": 1, "parameters": {"waves.height": [1, 2]}}},
            "random.count",
            "at most 1000000 in one sweep",
        ),
        (
            {"grid": {"waves.height": list(range(1, 1001)), "waves.period": list(range(1, 1002))}},
            "grid",
            "1001000 members",
        ),
        (
            {"random": {"count": 2, "seed": 1, "parameters": {"waves.height": [2, 1]}}},
            'random.parameters."waves.height"',
            "low < high",
        ),
        # high - low overflowed: a numpy warning and infinite members.
        (
            {"random": {"count": 2, "seed": 1, "parameters": {"waves.height": [-1.7e308, 1.7e308]}}},
            'random.parameters."waves.height"',
            "high - low must be a finite number",
        ),
        (
            {"random": {"count": 2, "seed": 1, "parameters": {"waves.height": [1, 10**400]}}},
            'random.parameters."waves.height"',
            "finite low < high",
        ),
        # Values that are not TOML's: an OverflowError and a TypeError from the plan.
        ({"grid": {"waves.height": [10**400, 3.0]}}, 'grid."waves.height"[0]', "beyond the range of a number"),
        ({"grid": {"waves.height": [3.0, object()]}}, 'grid."waves.height"[1]', "must be a TOML value"),
        ({"grid": {"waves.height": [[[[1.0]]], {1: 2}]}}, 'grid."waves.height"[1]', "must be a TOML value"),
        ({"members": [{"waves.height": object()}]}, 'members[0]."waves.height"', "must be a TOML value"),
        ({"members": [{"waves.height": -(10**400)}]}, 'members[0]."waves.height"', "beyond the range"),
    ],
)
def test_a_bad_sweep_description_is_a_case_error(base, arguments, field, reason):
    with pytest.raises(CaseError) as caught:
        sweep(base, **arguments)
    assert caught.value.field == field
    assert reason in caught.value.reason


def test_bad_thread_counts_are_input_errors(base):
    with pytest.raises(InputError, match="threads"):
        sweep(base, members=[{}], threads=0)
    # 1e5 threads took minutes to start for two members; 2**64 overflowed in the binding.
    for threads in (100_000, 2**64):
        with pytest.raises(InputError, match=r"threads must be a whole number in \[1, 1024\]"):
            sweep(base, members=[{}], threads=threads)
    with pytest.raises(InputError, match="chunk_size"):
        sweep(base, members=[{}], chunk_size=2.5)


# ---------------------------------------------------------------------------------------------
# netCDF.


def test_netcdf_round_trip(base, tmp_path):
    members = [{"waves.height": 3.0}, {"waves.height": "tall"}, {"mooring.headings": [0.0, 120.0, 240.0]}]
    ds = sweep(base, members=members, histories=True)
    assert ds.sizes["line"] == 4 and np.isnan(ds["tension_max"].values[2, 3])  # three lines, padded
    path = write_netcdf(ds, tmp_path / "sweep.nc")
    with xr.open_dataset(path) as back:
        back.load()
    xr.testing.assert_identical(ds, back)
    assert back["message"].values[1].startswith("shipped:paper-A: waves.height: must be a number")
    assert list(tmp_path.iterdir()) == [path]  # no partial file left behind


# ---------------------------------------------------------------------------------------------
# Sweep specs.


def write(path: Path, text: str) -> Path:
    path.write_text(textwrap.dedent(text), encoding="utf-8")
    return path


@pytest.fixture
def short_case(tmp_path):
    return write(tmp_path / "short.toml", SHORT_TOML)


def test_grid_spec(tmp_path, short_case):
    spec = load_sweep_spec(
        write(
            tmp_path / "grid.toml",
            """\
            base = "short.toml"
            [grid]
            "waves.height" = [3.0, 5.0]
            waves.period = [10.0, 12.5]
            [options]
            threads = 1
            chunk_size = 3
            """,
        )
    )
    assert spec.base.name == "paper-A-short" and spec.kind == "grid"
    assert spec.grid == {"waves.height": [3.0, 5.0], "waves.period": [10.0, 12.5]}
    assert (spec.threads, spec.chunk_size, spec.histories) == (1, 3, False)
    ds = spec.run()
    assert dict(ds.sizes) == {"waves.height": 2, "waves.period": 2, "line": 4}
    assert ds.attrs["threads"] == 1 and ds.attrs["spec"] == str(tmp_path / "grid.toml")
    assert ds.attrs["base_case"] == "paper-A-short"


def test_random_and_members_specs(tmp_path, short_case):
    random = load_sweep_spec(
        write(
            tmp_path / "random.toml",
            """\
            base = "short.toml"
            [random]
            count = 3
            seed = 5
            [random.parameters]
            "waves.height" = [3.0, 6.0]
            """,
        )
    )
    assert random.random == {"count": 3, "seed": 5, "parameters": {"waves.height": [3.0, 6.0]}}
    members = load_sweep_spec(
        write(
            tmp_path / "members.toml",
            """\
            base = "short.toml"
            [[members]]
            "waves.height" = 3.0
            [[members]]
            "waves.height" = 5.0
            "damping.ratio" = 0.02
            """,
        )
    )
    assert members.members == [{"waves.height": 3.0}, {"waves.height": 5.0, "damping.ratio": 0.02}]


@pytest.mark.parametrize(
    ("text", "field", "reason"),
    [
        ('base = "paper-A"\nbogus = 1\n[grid]\n"waves.height" = [1.0]\n', "bogus", "unknown key"),
        ('[grid]\n"waves.height" = [1.0]\n', "base", "required key missing"),
        ('base = "nowhere.toml"\n[grid]\n"waves.height" = [1.0]\n', "base", "no such file"),
        ('base = "paper-Z"\n[grid]\n"waves.height" = [1.0]\n', "base", "no shipped case"),
        ('base = "paper-A"\n', "", "exactly one of grid, members or random"),
        ('base = "paper-A"\n[grid]\n"waves.height" = [1.0]\n[random]\ncount = 1\n', "", "got grid and random"),
        ('base = "paper-A"\n[grid]\n"waves.height" = []\n', 'grid."waves.height"', "non-empty"),
        ('base = "paper-A"\n[grid]\n"waves.heigth" = [1.0]\n', 'grid."waves.heigth"', "not a parameter"),
        (
            'base = "paper-A"\n[random]\ncount = 2\nseed = -1\n[random.parameters]\n"waves.height" = [1, 2]\n',
            "random.seed",
            ">= 0",
        ),
        ('base = "paper-A"\n[random]\ncount = 2\nseed = 1\nparameters = {}\n', "random.parameters", "non-empty"),
        (
            'base = "paper-A"\n[grid]\n"waves.height" = [1.0]\n[options]\nthreads = 0\n',
            "options.threads",
            "an integer in [1, 1024]",
        ),
        (
            'base = "paper-A"\n[grid]\n"waves.height" = [1.0]\n[options]\nthreads = 100000\n',
            "options.threads",
            "an integer in [1, 1024]",
        ),
        (
            'base = "paper-A"\n[grid]\n"waves.height" = [1.0]\n[options]\nhistories = 1\n',
            "options.histories",
            "true or false",
        ),
        (
            'base = "paper-A"\n[grid]\n"waves.height" = [1.0]\n[options]\nprogress = true\n',
            "options.progress",
            "unknown key",
        ),
        (
            'base = "paper-A"\n[grid]\n"waves.height" = [1.0]\n[options]\ninstruction_set = "sse2"\n',
            "options.instruction_set",
            'must be "baseline" or "avx2" or "avx512", got the string "sse2"',
        ),
        ('base = "paper-A"\nmembers = [1, 2]\n', "members[0]", "table of overrides"),
        ('base = "paper-A"\n[grid\n', "", "not valid TOML"),
        # Both spellings of one path: 3.0 was silently dropped.
        (
            'base = "paper-A"\n[grid]\n"waves.height" = [3.0]\nwaves.height = [5.0]\n',
            'grid."waves.height"',
            "is given twice",
        ),
        (
            'base = "paper-A"\n[[members]]\n"waves.height" = 3.0\nwaves.height = 5.0\n',
            'members[0]."waves.height"',
            "is given twice",
        ),
        (
            ('base = "paper-A"\n[random]\ncount = 2\nseed = 1\n[random.parameters]\n'
            '"waves.height" = [1, 2]\nwaves.height = [3, 4]\n'),
            'random.parameters."waves.height"',
            "is given twice",
        ),
        ('base = "paper-A"\n[grid]\n"waves.height" = ' + "[" * 3000 + "]" * 3000 + "\n", "", "nested"),
    ],
)
def test_bad_specs_name_the_file_and_the_key(tmp_path, text, field, reason):
    path = write(tmp_path / "bad.toml", text)
    with pytest.raises(CaseError) as caught:
        load_sweep_spec(path)
    assert caught.value.file == str(path)
    assert caught.value.field == field
    assert reason in caught.value.reason


def test_the_shipped_example_spec_loads():
    from importlib import resources

    with resources.as_file(resources.files("spardyn") / "sweeps_examples" / "wave-grid.toml") as path:
        spec = load_sweep_spec(path)
    assert spec.kind == "grid" and spec.base.name == "paper-A"
    assert spec.grid == {"waves.height": [3.0, 5.0, 7.0, 9.0], "waves.period": [10.0, 12.5, 15.0]}


def test_a_base_case_that_does_not_validate_names_its_own_file(tmp_path):
    write(tmp_path / "broken.toml", 'extends = "paper-A"\n[waves]\nheight = -2.0\n')
    path = write(tmp_path / "spec.toml", 'base = "broken.toml"\n[grid]\n"waves.period" = [10.0]\n')
    with pytest.raises(CaseError) as caught:
        load_sweep_spec(path)
    assert caught.value.file == str(tmp_path / "broken.toml") and caught.value.field == "waves.height"


# ---------------------------------------------------------------------------------------------
# The command.


def arguments(spec: Path, **given) -> argparse.Namespace:
    values = {"spec": spec, "threads": None, "dask": None, "out": None, "json": False, "case": None, "set": []}
    values.update(given)
    return argparse.Namespace(**values)


@pytest.fixture
def spec_with_a_failure(tmp_path, short_case):
    return write(
        tmp_path / "spec.toml",
        """\
        base = "short.toml"
        [grid]
        "waves.height" = [3.0, -1.0]
        """,
    )


def test_command_json(spec_with_a_failure, tmp_path, capsys):
    out = tmp_path / "out.nc"
    status = main(arguments(spec_with_a_failure, json=True, threads=1, out=out))
    assert status == 0  # failed members are reported, not fatal
    printed = capsys.readouterr().out
    facts = json.loads(printed)
    assert facts["members"] == 2 and facts["failed"] == 1 and facts["ok"] == 1
    assert facts["threads"] == 1 and facts["wall_seconds"] > 0.0
    assert facts["dimensions"] == {"waves.height": 2}
    (failure,) = facts["failures"]
    assert failure["index"] == 1 and failure["parameters"] == {"waves.height": -1.0}
    assert failure["error_kind"] == "CaseError" and "must be >= 0" in failure["message"]
    with xr.open_dataset(out) as back:
        assert back["status"].values.tolist() == ["ok", "failed"]
    assert sweep_summary(sweep(load_case("paper-A", SHORT), grid={"waves.height": [3.0]}))["failed"] == 0


def assert_ran_with(out: Path, case, overrides: dict) -> None:
    """The sweep written to ``out`` ran its ``waves.height = 3`` member on ``case`` with the
    ``overrides``: its statistics are those of that case simulated on its own (to round-off: the
    same core, the ensemble or one run), and not those of the case without them."""
    member = {"waves.height": 3.0}
    given = simulate(case.with_overrides({**member, **overrides})).summary
    without = simulate(case.with_overrides(member)).summary
    with xr.open_dataset(out) as back:
        swept = back.sel(member)
        for dof in ("surge", "heave", "pitch"):
            assert float(swept[f"{dof}_amplitude"]) == pytest.approx(given[dof]["amplitude"], rel=1e-12), dof
        assert any(
            float(swept[f"{dof}_amplitude"]) != pytest.approx(without[dof]["amplitude"], rel=1e-9)
            for dof in ("surge", "heave", "pitch")
        )


def test_command_table_and_set(spec_with_a_failure, tmp_path, capsys):
    out = tmp_path / "set.nc"
    status = main(arguments(spec_with_a_failure, set=["damping.ratio=0.04"], out=out))
    assert status == 0
    printed = capsys.readouterr().out
    assert printed.startswith("sweep of paper-A-short (grid: waves.height x2): 2 members, 1 ok, 1 failed")
    assert "failed members:" in printed and "must be >= 0" in printed
    # The --set reached the member (paper-A's own ratio is 0.05).
    assert load_case("paper-A").get("damping.ratio") == 0.05
    assert_ran_with(out, load_case(spec_with_a_failure.parent / "short.toml"), {"damping.ratio": 0.04})


def test_command_bad_spec_exits_2(tmp_path, capsys):
    path = write(tmp_path / "bad.toml", 'base = "paper-A"\n[grid]\n"waves.height" = []\n')
    assert main(arguments(path, json=True)) == 2
    captured = capsys.readouterr()
    assert captured.out == "" and 'grid."waves.height"' in captured.err


def test_case_replaces_the_specs_base(spec_with_a_failure, tmp_path, capsys):
    # --case was ignored (exit 0, the spec's base run all the same).
    other = write(tmp_path / "other.toml", SHORT_TOML.replace('name = "paper-A-short"', 'name = "other"'))
    out = tmp_path / "other.nc"
    status = main(arguments(spec_with_a_failure, json=True, case=str(other), set=["damping.ratio=0.04"], out=out))
    assert status == 0
    facts = json.loads(capsys.readouterr().out)
    assert facts["base"] == "other" and facts["members"] == 2
    assert_ran_with(out, load_case(other), {"damping.ratio": 0.04})  # --set applies to --case's base
    from spardyn.cli import parse_args

    assert parse_args(["sweep", "s.toml"]).case is None  # no --case: the spec's base
    bad = write(tmp_path / "bad.toml", 'extends = "paper-A"\n[waves]\nheight = -2.0\n')
    assert main(arguments(spec_with_a_failure, case=str(bad))) == 2
    assert "bad.toml" in capsys.readouterr().err


def test_a_spec_that_is_not_a_regular_file_is_refused(tmp_path):
    import os

    fifo = tmp_path / "spec.toml"
    os.mkfifo(fifo)  # reading it would block forever
    with pytest.raises(CaseError, match="not a regular file"):
        load_sweep_spec(fifo)


def test_the_spardyn_command_dispatches_here(spec_with_a_failure, capsys):
    from spardyn.cli import main as spardyn_main

    assert spardyn_main(["sweep", str(spec_with_a_failure), "--threads", "2", "--json"]) == 0
    facts = json.loads(capsys.readouterr().out)
    assert facts["members"] == 2 and facts["failed"] == 1 and facts["threads"] == 2


def test_table_of_a_large_sweep_shows_ranges(base):
    ds = sweep(base, random={"count": 21, "seed": 3, "parameters": {"waves.height": [3.0, 4.0]}}, chunk_size=8)
    text = sweep_table(ds)
    assert "21 members, 21 ok, 0 failed" in text
    assert text.splitlines()[2].split()[0] == "min" and text.splitlines()[3].split()[0] == "max"

"""The design sea state over seeds (spardyn.design.seeds, the [reduce] table of a sweep spec),
the ULS check against the case's minimum_breaking_load and the fatigue of every line over a
scatter diagram (spardyn.design.line_fatigue), on short JONSWAP runs of paper-A."""

from __future__ import annotations

import dataclasses
import json
import math
import subprocess
import sys
from pathlib import Path

import numpy as np
import pytest
import xarray as xr

import spardyn
from spardyn import load_case
from spardyn.design import extremes_summary, extremes_table, fatigue_spec, reduce_over, tension_damage, tn_curve
from spardyn.design.extremes import ReduceSpec
from spardyn.design.fatigue import SECONDS_PER_YEAR
from spardyn.design.line_fatigue import load_fatigue_study, scatter_fatigue
from spardyn.design.line_tensions import MEAN_TENSION, window_tension
from spardyn.design.seeds import seed_study, uls
from spardyn.errors import CaseError, InputError

SHORT = {
    "simulation.duration": 300.0,
    "simulation.ramp_duration": 100.0,
    "simulation.output_window": [100.0, 300.0],
    "waves.component_count": 50,
}
SEEDS = [1, 2, 3, 4]
MBL = {"mooring.segments[0].minimum_breaking_load": 8.0e6, "mooring.segments[2].minimum_breaking_load": 6.0e6}


@pytest.fixture(scope="module")
def case():
    return load_case("paper-jonswap").with_overrides({**SHORT, **MBL})


@pytest.fixture(scope="module")
def study(case):
    return seed_study(case, SEEDS, threads=2)


def test_per_seed_statistics_are_the_sweeps(case, study) -> None:
    # The sweep's numbers come from the core's own summary: the same runs, the same maxima.
    ds = spardyn.sweep(case, grid={"waves.seed": SEEDS}, threads=2)
    for name in ("surge_max", "pitch_min", "tension_max", "tension_min"):
        np.testing.assert_allclose(study.seeds[name].values, ds[name].values, rtol=1e-12, err_msg=name)
    # and so are the extremes: reduce_over of either is the same fit.
    swept = reduce_over(ds, "waves.seed", ["surge_max", "tension_max"])
    for name in ("surge_max_mpm", "tension_max_fractile", "tension_max_gumbel_scale"):
        np.testing.assert_allclose(study.extremes[name].values, swept[name].values, rtol=1e-9, err_msg=name)
    assert (study.extremes["tension_max_seeds"].values == 4).all()


def test_mean_tension_is_the_window_average(case, study) -> None:
    result = spardyn.simulate(case.with_overrides({"waves.seed": 3}))
    tension = window_tension(result)
    start, end = case.native()["simulation"]["output_window"]
    assert tension.shape[0] == np.count_nonzero((result.dataset.time >= start) & (result.dataset.time <= end))
    np.testing.assert_allclose(study.seeds[MEAN_TENSION].sel({"waves.seed": 3}).values, tension.mean(axis=0))
    assert (study.seeds["tension_min"] < study.seeds[MEAN_TENSION]).all()
    assert (study.seeds[MEAN_TENSION] < study.seeds["tension_max"]).all()
    expected = study.seeds[MEAN_TENSION].mean("waves.seed").values
    np.testing.assert_allclose(study.extremes["fairlead_tension_mean_average"].values, expected, rtol=1e-12)


def test_uls_of_every_line_and_segment(study) -> None:
    check = uls(study)  # consequence class 1: 1.1 on the mean, 1.5 on the dynamic tension
    mean = study.extremes["fairlead_tension_mean_average"].values
    extreme = study.extremes["tension_max_mpm"].values
    for segment, mbl in ((0, 8.0e6), (2, 6.0e6)):
        by_hand = (1.1 * mean + 1.5 * (extreme - mean)) / (0.95 * mbl)
        np.testing.assert_allclose(check["utilisation"].isel(segment=segment).values, by_hand, rtol=1e-12)
    assert np.isnan(check["utilisation"].isel(segment=1).values).all()  # no breaking load given
    names = [segment["name"] for segment in study.case.data["mooring"]["segments"]]
    assert list(check.segment.values) == names
    # The anchor line has the smaller breaking load under the same fairlead tension: it governs.
    assert (check["governing_segment"].values == check.segment.values[2]).all()
    assert bool(check["passes"].isel(segment=[0, 2]).all()) and not check["passes"].isel(segment=1).any()
    class2 = uls(study, consequence_class=2)
    assert (class2["utilisation"].isel(segment=0) > check["utilisation"].isel(segment=0)).all()
    given = uls(study, gamma_mean=1.0, gamma_dyn=1.0)
    np.testing.assert_allclose(given["design_tension"].isel(segment=0).values, extreme, rtol=1e-12)


def test_the_reduce_table_checks_the_lines_too(case, study) -> None:
    # A [reduce] of the per-seed dataset is the study's extremes, with the ULS as uls_ variables.
    reduced = ReduceSpec(consequence_class=2).apply(study.seeds, case)
    assert reduced.attrs["uls"] == "checked"
    np.testing.assert_allclose(
        reduced["uls_utilisation"].values, uls(study, consequence_class=2)["utilisation"].values, rtol=1e-12
    )
    summary = extremes_summary(reduced)
    assert summary["uls"]["checked"] and summary["uls"]["segments"] == list(reduced.segment.values)
    assert summary["uls"]["gamma_mean"] == 1.4 and len(summary["uls"]["utilisation"]) == case_lines(case)
    text = extremes_table(reduced)
    assert "ULS utilisation T_d / (0.95 MBS) (gamma_mean 1.4, gamma_dyn 2.1):" in text and "line[2]" in text
    without = ReduceSpec(variables=("surge_max",)).apply(study.seeds, case)
    assert without.attrs["uls"] == "not checked: reduce.variables leaves out tension_max"
    # Without breaking loads there is nothing to check.
    assert "uls" not in ReduceSpec().apply(study.seeds, load_case("paper-jonswap")).attrs
    # A summary-only sweep has each line's mean tension once the core reports it; until then
    # the reduction says why it did not check.
    ds = spardyn.sweep(case, grid={"waves.seed": SEEDS}, threads=2)
    swept = ReduceSpec().apply(ds, case)
    if MEAN_TENSION in ds:
        np.testing.assert_allclose(swept["uls_utilisation"].values, uls(study)["utilisation"].values, rtol=1e-9)
    else:
        assert swept.attrs["uls"].startswith("not checked: the sweep has no tension_mean (each line's mean")
        assert "ULS: not checked" in extremes_table(swept)


def case_lines(case) -> int:
    return len(case.data["mooring"]["headings"])


def test_uls_needs_a_breaking_load(study) -> None:
    bare = dataclasses.replace(study, case=load_case("paper-jonswap"))
    with pytest.raises(CaseError, match=r"mooring.segments\[0\].minimum_breaking_load: no segment has"):
        uls(bare)
    with pytest.raises(InputError, match="consequence_class: must be 1 or 2"):
        uls(study, consequence_class=3)


def test_a_failed_seed_is_reported_and_left_out(case) -> None:
    study = seed_study(case, [1, 2, 3, -1], threads=2)  # -1: not a valid seed
    status = study.seeds["status"].values
    assert list(status) == ["ok", "ok", "ok", "failed"]
    assert "waves.seed" in study.seeds["message"].values[3]
    assert np.isnan(study.seeds["tension_max"].values[3]).all()
    assert (study.extremes["tension_max_seeds"].values == 3).all()
    with pytest.raises(InputError, match="seeds: a Gumbel fit needs at least 3 distinct seeds"):
        seed_study(case, [1, 2])
    with pytest.raises(InputError, match="waves.kind: case paper-A has a regular wave"):
        seed_study("paper-A", SEEDS)


def test_the_breaking_load_is_a_case_key_the_core_does_not_see() -> None:
    case = load_case("paper-A", ["mooring.segments[0].minimum_breaking_load=9.5e6"])
    assert case.data["mooring"]["segments"][0]["minimum_breaking_load"] == 9.5e6
    assert all("minimum_breaking_load" not in segment for segment in case.native()["mooring"]["segments"])
    with pytest.raises(CaseError, match=r"mooring.segments\[0\].minimum_breaking_load: must be > 0"):
        load_case("paper-A", ["mooring.segments[0].minimum_breaking_load=-1"])


FATIGUE = {
    "curve": "stranded_rope",
    "area": 0.0032,
    "design_life": 20,
    "scatter": [
        {"hs": 3.0, "tp": 9.0, "probability": 0.6},
        {"hs": 7.0, "tp": 12.5, "probability": 0.4},
    ],
}


def test_scatter_fatigue_of_every_line(case) -> None:
    spec = fatigue_spec(FATIGUE, "test")
    fatigue = scatter_fatigue(case, spec, threads=2)
    lines = len(case.data["mooring"]["headings"])
    assert fatigue.sizes == {"sea_state": 2, "line": lines}
    assert list(fatigue["status"].values) == ["ok", "ok"]
    # Each record's damage is its own rainflow count on the rope's curve ...
    member = case.with_overrides({"waves.significant_height": 7.0, "waves.peak_period": 12.5})
    record = window_tension(spardyn.simulate(member))
    for line in range(lines):
        damage = tension_damage(record[:, line], 0.0032, tn_curve("stranded_rope"))
        assert fatigue["damage"].sel(sea_state=1, line=line).item() == pytest.approx(damage, rel=1e-12)
    # ... and the life damage their time-weighted sum: D = T_life sum p_k D_k / T_k, T_k = 200 s.
    life = 20 * SECONDS_PER_YEAR
    by_hand = life * (0.6 * fatigue["damage"].isel(sea_state=0) + 0.4 * fatigue["damage"].isel(sea_state=1)) / 200.0
    np.testing.assert_allclose(fatigue["life_damage"].values, by_hand.values, rtol=1e-12)
    np.testing.assert_allclose(fatigue["life_years"].values, 20.0 / fatigue["life_damage"].values, rtol=1e-12)
    # The larger sea does more damage on every line.
    assert (fatigue["damage"].isel(sea_state=1) > fatigue["damage"].isel(sea_state=0)).all()


@pytest.mark.filterwarnings("ignore::spardyn.errors.CaseWarning")
def test_a_failed_sea_state_of_some_probability_is_an_error(case) -> None:
    table = {
        **FATIGUE,
        "scatter": [{"hs": 3.0, "tp": 9.0, "probability": 0.6}, {"hs": 7.0, "tp": 0.01, "probability": 0.4}],
    }
    with pytest.raises(InputError, match=r"fatigue.scatter\[1\]: no damage"):
        scatter_fatigue(case, fatigue_spec(table, "test"), threads=2)


def write_seed_spec(tmp_path: Path, reduce: str) -> Path:
    spec = tmp_path / "seeds.toml"
    spec.write_text(f'base = "paper-jonswap"\n[grid]\n"waves.seed" = [1, 2, 3, 4]\n{reduce}')
    return spec


def short_sets() -> list[str]:
    sets = [f"{key}={value}" for key, value in SHORT.items()]
    return [item for value in sets for item in ("--set", value)]


def test_the_sweep_command_reduces_over_seeds(tmp_path: Path, case, study) -> None:
    spec = write_seed_spec(tmp_path, '[reduce]\nover = "waves.seed"\nfractile = 0.9\n')
    out = tmp_path / "seeds.nc"
    done = subprocess.run(
        [
            sys.executable,
            "-m",
            "spardyn.cli",
            "sweep",
            str(spec),
            *short_sets(),
            "--threads",
            "2",
            "--json",
            "--out",
            str(out),
        ],
        check=False,
        capture_output=True,
        text=True,
        timeout=600,
    )
    assert done.returncode == 0, done.stderr
    extremes = json.loads(done.stdout)["extremes"]
    assert (extremes["over"], extremes["fractile"], extremes["method"]) == ("waves.seed", 0.9, "mle")
    surge = extremes["variables"]["surge_max"]
    assert surge["units"] == "m" and surge["dims"] == [] and surge["seeds"] == 4
    assert surge["mpm"] == pytest.approx(study.extremes["surge_max_mpm"].item(), rel=1e-9)
    tension = extremes["variables"]["tension_max"]
    assert tension["dims"] == ["line"]
    assert tension["fractile"] == pytest.approx(study.extremes["tension_max_fractile"].values.tolist(), rel=1e-9)
    with xr.open_dataset(out) as written:
        assert "tension_max_mpm" in written and written.sizes["waves.seed"] == 4
    text = subprocess.run(
        [sys.executable, "-m", "spardyn.cli", "sweep", str(spec), *short_sets(), "--threads", "2"],
        check=False,
        capture_output=True,
        text=True,
        timeout=600,
    ).stdout
    assert "Gumbel extremes over waves.seed (mle):" in text and "tension_max[2]" in text


@pytest.mark.parametrize(
    ("reduce", "message"),
    [
        ('[reduce]\nover = "waves.height"\n', "reduce.over: 'waves.height' is not a dimension of the sweep"),
        ("[reduce]\nfractile = 1.5\n", "reduce.fractile: must be a probability strictly between 0 and 1"),
        ('[reduce]\nmethod = "lmoments"\n', "reduce.method: must be one of mle, moments"),
        ('[reduce]\nover = "waves.seed"\nwhat = 1\n', "reduce.what: unknown key"),
        ("[reduce]\nconsequence_class = 3\n", "reduce.consequence_class: must be 1 or 2"),
        ("[reduce]\ngamma_dyn = -1.0\n", "reduce.gamma_dyn: must be a finite number > 0"),
    ],
)
def test_a_bad_reduce_table_names_the_key(tmp_path: Path, reduce: str, message: str) -> None:
    spec = write_seed_spec(tmp_path, reduce)
    with pytest.raises(CaseError, match=message.replace("(", r"\(").replace(")", r"\)")):
        spardyn.load_sweep_spec(spec)


def test_the_shipped_seed_example_loads() -> None:
    example = Path(__file__).parents[1] / "python/spardyn/sweeps_examples/seeds-paper-jonswap.toml"
    spec = spardyn.load_sweep_spec(example)
    assert spec.reduce.over == "waves.seed" and spec.grid["waves.seed"] == list(range(1, 11))
    assert math.isclose(spec.reduce.fractile, 0.9)


def test_the_shipped_fatigue_study_loads(tmp_path: Path) -> None:
    example = Path(__file__).parents[1] / "python/spardyn/sweeps_examples/fatigue-paper-jonswap.toml"
    case, spec = load_fatigue_study(example)
    assert case.name == "paper-jonswap" and spec.curve == tn_curve("stranded_rope")
    assert [member["waves.significant_height"] for member in spec.members] == [3.0, 5.0, 7.0]
    assert spec.design_life == 20 * SECONDS_PER_YEAR
    bad = tmp_path / "bad.toml"
    bad.write_text('base = "paper-jonswap"\n[fatigue]\ncurve = "rope"\n')
    with pytest.raises(CaseError, match="bad.toml: fatigue.design_life: required key missing"):
        load_fatigue_study(bad)
    bad.write_text('[fatigue]\ncurve = "rope"\n')
    with pytest.raises(CaseError, match="bad.toml: base: required key missing"):
        load_fatigue_study(bad)
    bad.write_text('base = "paper-jonswap"\nfatigues = 1\n')
    with pytest.raises(CaseError, match="bad.toml: fatigues: unknown key"):
        load_fatigue_study(bad)

"""Physically doubtful input: warned of (CaseWarning), not refused, and named like an error."""

from __future__ import annotations

import math
import pickle
import warnings
from pathlib import Path

import pytest

import spardyn
from spardyn import cli
from spardyn.cases import load_case, shipped_cases
from spardyn.errors import CaseWarning
from spardyn.sweeps import sweep, sweep_summary

SHORT = {
    "simulation.duration": 60.0,
    "simulation.time_step": 0.2,
    "simulation.output_window": [30.0, 60.0],
    "simulation.ramp_duration": 20.0,
}


def _breaking_height(case: spardyn.Case) -> float:
    """Miche's 0.142 L tanh(kh) of the case's wave, with its own dispersion solve (bisection)."""
    g, depth, period = case.get("site.gravity"), case.get("site.water_depth"), case.get("waves.period")
    omega = 2.0 * math.pi / period
    low, high = 1e-9, 10.0
    for _ in range(200):
        k = 0.5 * (low + high)
        low, high = (k, high) if g * k * math.tanh(k * depth) < omega**2 else (low, k)
    return 0.142 * 2.0 * math.pi / k * math.tanh(k * depth)


@pytest.mark.parametrize("name", shipped_cases())
def test_the_shipped_cases_have_none(name: str) -> None:
    assert load_case(name).warnings == []


def test_a_breaking_wave_is_named_against_the_override() -> None:
    base = load_case("paper-A", SHORT)
    limit = _breaking_height(base)
    assert base.with_overrides({"waves.height": 0.999 * limit}).warnings == []
    (warning,) = base.with_overrides({"waves.height": 1.001 * limit}).warnings
    assert (warning.file, warning.field) == ("shipped:paper-A", "waves.height")
    assert f"above the breaking height {limit:.6g} m" in warning.reason
    assert warning.reason.endswith(
        "(waves.height set by an override; waves.period set in shipped:paper-A; "
        "site.water_depth set in shipped:paper-A; site.gravity set in shipped:paper-A)"
    )
    assert pickle.loads(pickle.dumps(warning)).reason == warning.reason


def test_a_coarse_step_and_a_window_in_the_ramp(tmp_path: Path) -> None:
    path = tmp_path / "coarse.toml"
    path.write_text('extends = "paper-A"\n[simulation]\ntime_step = 1.25\noutput_window = [100.0, 3600.0]\n')
    found = {w.field: w for w in load_case(path).warnings}
    assert set(found) == {"simulation.time_step", "simulation.output_window"}
    # (pi / 10) / atan(pi / 10) - 1 = 3.21 % at ten steps a period.
    assert "by 3.21 %" in found["simulation.time_step"].reason
    # The window is this file's (the ramp paper-A's): blamed on this file.
    assert found["simulation.output_window"].file == str(path)
    assert "starts at 100 s, inside the 400 s start-up ramp" in found["simulation.output_window"].reason


def test_a_warning_is_blamed_on_whoever_made_the_input_doubtful(tmp_path: Path) -> None:
    # paper-A's 7 m height breaks at a 3 s period set by a grandchild: the grandchild is named.
    (tmp_path / "child.toml").write_text('extends = "paper-A"\n[damping]\nratio = 0.02\n')
    (tmp_path / "short.toml").write_text('extends = "child.toml"\n[waves]\nperiod = 3.0\n')
    (warning,) = load_case(tmp_path / "short.toml").warnings
    assert (warning.file, warning.field) == (str(tmp_path / "short.toml"), "waves.height")
    assert warning.reason.endswith(
        f"(waves.height set in shipped:paper-A; waves.period set in {tmp_path / 'short.toml'}; "
        "site.water_depth set in shipped:paper-A; site.gravity set in shipped:paper-A)"
    )
    # The same by an override.
    (warning,) = load_case(tmp_path / "child.toml", {"waves.period": 3.0}).warnings
    assert warning.file == str(tmp_path / "child.toml")
    assert "waves.period set by an override" in warning.reason


def test_a_derived_window_comes_from_where_the_duration_does(tmp_path: Path) -> None:
    # No output_window anywhere: the last third of a 500 s run starts inside the 400 s ramp,
    # and the file that shortened the run is the one named.
    text = load_case("paper-A", {"simulation.ramp_duration": 400.0}).to_toml()
    assert "output_window" not in text
    (tmp_path / "parent.toml").write_text(text)
    (tmp_path / "short.toml").write_text('extends = "parent.toml"\n[simulation]\nduration = 500.0\n')
    (warning,) = load_case(tmp_path / "short.toml").warnings
    assert (warning.file, warning.field) == (str(tmp_path / "short.toml"), "simulation.output_window")
    assert warning.reason.endswith(
        f"(simulation.output_window derived from simulation.duration set in {tmp_path / 'short.toml'}; "
        f"simulation.ramp_duration set in {tmp_path / 'parent.toml'})"
    )


def test_tabulated_seas_are_judged_by_their_hs_and_tp() -> None:
    table = {"kind": "table", "frequencies": [0.05, 0.08, 0.12], "densities": [0.0, 5e5, 0.0]}
    (warning,) = load_case("paper-A", {**SHORT, "waves": table}).warnings
    assert warning.field == "waves.densities"
    # Hs = 4 sqrt(m0), m0 = 5e5 x 0.07 / 2 = 17500 m2; Tp = 1 / 0.08 s.
    assert f"Hs = {4.0 * math.sqrt(17500.0):.6g} m at a 12.5 s peak period" in warning.reason


def test_simulate_warns_and_runs() -> None:
    with pytest.warns(CaseWarning, match="waves.height: 40 m is above the breaking height"):
        result = spardyn.simulate("paper-A", {**SHORT, "waves.height": 40.0})
    assert math.isfinite(result.summary["surge"]["amplitude"])
    assert result.dataset.attrs["warnings"].startswith("shipped:paper-A: waves.height: 40 m is above")
    with warnings.catch_warnings():
        warnings.simplefilter("error")
        assert spardyn.simulate("paper-A", SHORT).dataset.attrs["warnings"] == ""


def test_the_cli_prints_one_line_and_runs(capsys: pytest.CaptureFixture[str]) -> None:
    argv = ["run", "--json", *(f"--set={key}={value}" for key, value in SHORT.items()), "--set=waves.height=40"]
    assert cli.main(argv) == 0
    (line,) = [line for line in capsys.readouterr().err.splitlines() if line.startswith("spardyn: warning:")]
    assert line.startswith("spardyn: warning: shipped:paper-A: waves.height: 40 m is above the breaking height")


def test_a_sweep_records_each_members_warnings_and_runs_them() -> None:
    base = load_case("paper-A", SHORT)
    ds = sweep(base, members=[{"waves.height": 3.0}, {"waves.height": 40.0}])
    assert ds["status"].values.tolist() == ["ok", "ok"]
    assert ds["warning"].values[0] == ""
    assert ds["warning"].values[1].startswith("waves.height: 40 m is above the breaking height")
    assert ds.attrs["warned"] == 1
    summary = sweep_summary(ds)
    assert summary["warned"] == 1
    assert [w["index"] for w in summary["warnings"]] == [1]
    # A dataset written before sweeps kept warnings has none to report.
    older = sweep_summary(ds.drop_vars("warning"))
    assert (older["warned"], older["warnings"]) == (0, [])

"""A sweep spec with a ``[fatigue]`` table (docs/design.md): its scatter diagram's sea states
are the members, and ``spardyn sweep`` gives each line's damage over the design life."""

from __future__ import annotations

import json
import subprocess
import sys
from pathlib import Path

import numpy as np
import pytest
import xarray as xr

import spardyn
from spardyn.design import tension_damage, tn_curve
from spardyn.design.fatigue import SECONDS_PER_YEAR
from spardyn.design.line_fatigue import fatigue_table, load_fatigue_study
from spardyn.design.line_tensions import window_tension
from spardyn.errors import CaseError, InputError

SHORT = {
    "simulation.duration": 300.0,
    "simulation.ramp_duration": 100.0,
    "simulation.output_window": [100.0, 300.0],
    "waves.component_count": 50,
}
WINDOW = 200.0  # s, the output window of SHORT: each record's duration T_k
FATIGUE = """
[fatigue]
curve = "stranded_rope"
area = 0.0032
design_life = 20
[[fatigue.scatter]]
hs = 3.0
tp = 9.0
probability = 0.6
[[fatigue.scatter]]
hs = 7.0
tp = 12.5
probability = 0.4
"""
EXAMPLE = Path(__file__).parents[1] / "python/spardyn/sweeps_examples/fatigue-paper-jonswap.toml"


def write_spec(tmp_path: Path, text: str, base: str = "paper-jonswap") -> Path:
    spec = tmp_path / "fatigue.toml"
    spec.write_text(f'base = "{base}"\n{text}')
    return spec


def spardyn_cli(*args: str) -> subprocess.CompletedProcess[str]:
    return subprocess.run(
        [sys.executable, "-m", "spardyn.cli", *args], check=False, capture_output=True, text=True, timeout=600
    )


def short_sets() -> list[str]:
    return [item for key, value in SHORT.items() for item in ("--set", f"{key}={value}")]


def test_the_shipped_fatigue_study_is_a_sweep_spec() -> None:
    spec = spardyn.load_sweep_spec(EXAMPLE)
    assert spec.kind == "fatigue" and spec.grid is None and spec.reduce is None
    case, fatigue = load_fatigue_study(EXAMPLE)
    assert (fatigue.curve, fatigue.area, fatigue.members) == (spec.fatigue.curve, 0.0032, spec.fatigue.members)
    np.testing.assert_array_equal(fatigue.probabilities, [0.5, 0.35, 0.15])
    assert case.name == spec.base.name == "paper-jonswap"


def test_the_sweep_command_gives_the_design_life_damage(tmp_path: Path) -> None:
    spec = write_spec(tmp_path, FATIGUE)
    out = tmp_path / "fatigue.nc"
    done = spardyn_cli("sweep", str(spec), *short_sets(), "--threads", "2", "--json", "--out", str(out))
    assert done.returncode == 0, done.stderr
    summary = json.loads(done.stdout)
    assert summary["spec"] == str(spec) and summary["out"] == str(out)
    fatigue = summary["fatigue"]
    assert (fatigue["curve"], fatigue["area"], fatigue["design_life_years"]) == ("stranded_rope", 0.0032, 20.0)
    states = fatigue["sea_states"]
    assert [(state["hs"], state["tp"], state["probability"]) for state in states] == [(3.0, 9.0, 0.6), (7.0, 12.5, 0.4)]
    assert [state["status"] for state in states] == ["ok", "ok"]
    assert [state["duration"] for state in states] == [WINDOW, WINDOW]
    # One record recounted here, from its own simulation: Miner's sum on DNV's stranded-rope
    # curve (a_D = 3.4e14, m = 4) of the rope's 0.0032 m^2.
    case = spardyn.load_case("paper-jonswap").with_overrides(
        {**SHORT, "waves.significant_height": 7.0, "waves.peak_period": 12.5}
    )
    record = window_tension(spardyn.simulate(case))
    lines = record.shape[1]
    by_hand = [tension_damage(record[:, line], 0.0032, tn_curve("stranded_rope")) for line in range(lines)]
    np.testing.assert_allclose(states[1]["damage"], by_hand, rtol=1e-12)
    # D_life = T_life sum_k p_k D_k / T_k, and the life T_life / D_life.
    damage = np.array([state["damage"] for state in states])
    life = 20 * SECONDS_PER_YEAR * (0.6 * damage[0] + 0.4 * damage[1]) / WINDOW
    np.testing.assert_allclose(fatigue["life_damage"], life, rtol=1e-12)
    np.testing.assert_allclose(fatigue["life_years"], 20.0 / life, rtol=1e-12)
    with xr.open_dataset(out) as written:
        assert written.sizes == {"sea_state": 2, "line": lines}
        np.testing.assert_array_equal(written["life_damage"].values, fatigue["life_damage"])
        assert written.attrs["curve"] == "stranded_rope"
        text = fatigue_table(written.load())
    assert "over the design life:" in text and "life (years)" in text
    shown = spardyn_cli("sweep", str(spec), *short_sets(), "--threads", "2")
    assert shown.returncode == 0, shown.stderr
    assert shown.stdout.strip() == text


@pytest.mark.parametrize(
    ("text", "base", "message"),
    [
        (FATIGUE + '[grid]\n"waves.seed" = [1, 2]\n', "paper-jonswap", "grid: not with [fatigue]"),
        (FATIGUE + '[reduce]\nover = "waves.seed"\n', "paper-jonswap", "reduce: not with [fatigue]"),
        (FATIGUE + "[options]\nchunk_size = 4\n", "paper-jonswap", "options.chunk_size: does not apply"),
        (FATIGUE, "paper-A", "fatigue.scatter: its sea states set waves.significant_height, which case paper-A"),
        (FATIGUE.replace("0.4", "0.3"), "paper-jonswap", "fatigue.scatter: the probabilities must sum to 1"),
        (FATIGUE.replace("design_life = 20", ""), "paper-jonswap", "fatigue.design_life: required key missing"),
        (FATIGUE.replace('"stranded_rope"', '"rope"'), "paper-jonswap", "fatigue.curve: unknown preset 'rope'"),
        (FATIGUE.replace("area", "areas"), "paper-jonswap", "fatigue.areas: unknown key"),
    ],
)
def test_a_bad_fatigue_spec_names_the_key(tmp_path: Path, text: str, base: str, message: str) -> None:
    spec = write_spec(tmp_path, text, base)
    with pytest.raises(CaseError, match="fatigue.toml: " + message.replace("[", r"\[").replace("(", r"\(")):
        spardyn.load_sweep_spec(spec)
    done = spardyn_cli("sweep", str(spec))
    assert done.returncode == 2 and message in done.stderr and "Traceback" not in done.stderr


@pytest.mark.parametrize(
    ("flags", "message"),
    [
        (["--dask", "local"], "--dask: does not apply to a [fatigue] spec"),
        (["--out", "x.nc", "--resume"], "--resume: does not apply to a [fatigue] spec"),
    ],
)
def test_the_command_refuses_what_a_fatigue_spec_does_not_use(tmp_path: Path, flags: list[str], message: str) -> None:
    spec = write_spec(tmp_path, FATIGUE)
    done = spardyn_cli("sweep", str(spec), *flags)
    assert done.returncode == 2 and message in done.stderr and "Traceback" not in done.stderr
    with pytest.raises(InputError, match=message.lstrip("-").replace("[", r"\[")):
        spardyn.load_sweep_spec(spec).run(**({"dask": "local"} if "--dask" in flags else {"resume": True}))


def test_a_failed_sea_state_says_why(tmp_path: Path) -> None:
    spec = write_spec(tmp_path, FATIGUE.replace("tp = 12.5", "tp = 0.01"))
    done = spardyn_cli("sweep", str(spec), *short_sets())
    assert done.returncode == 2 and "Traceback" not in done.stderr
    assert "fatigue.scatter[1]: no damage (a failed member) for a sea state of probability 0.4: " in done.stderr

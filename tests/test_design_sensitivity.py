"""Global sensitivity with SALib (spardyn.design.sensitivity): the Ishigami function and a
linear model with known indices, failed members left out by block, a tiny study of paper-A end
to end and the ``spardyn sensitivity`` command."""

from __future__ import annotations

import json
import math
import subprocess
import sys
from pathlib import Path

import numpy as np
import pytest
import xarray as xr
from SALib.analyze import sobol

from spardyn import load_case
from spardyn.cli import main
from spardyn.design import analyse, load_sensitivity_spec, run_sensitivity, sensitivity_spec
from spardyn.design.sensitivity import member_overrides, unit_samples
from spardyn.design.sensitivity_report import json_summary
from spardyn.errors import CaseError

SHORT = ["simulation.duration=100", "simulation.output_window=[50,100]"]
# Three numeric keys of paper-A, standing for x1, x2, x3: analyse() never runs them.
KEYS = ("waves.height", "waves.period", "damping.ratio")


@pytest.fixture(scope="module")
def base():
    return load_case("paper-A")


def ishigami(x: np.ndarray, a: float = 7.0, b: float = 0.1) -> np.ndarray:
    return np.sin(x[:, 0]) + a * np.sin(x[:, 1]) ** 2 + b * x[:, 2] ** 4 * np.sin(x[:, 0])


def ishigami_indices(a: float = 7.0, b: float = 0.1) -> tuple[list[float], list[float]]:
    """The analytic indices (Ishigami & Homma 1990; Sobol' & Levitan 1999)."""
    v1 = 0.5 * (1 + b * math.pi**4 / 5) ** 2
    v2 = a * a / 8
    v13 = b * b * math.pi**8 * (1 / 18 - 1 / 50)
    total = v1 + v2 + v13
    return [v1 / total, v2 / total, 0.0], [(v1 + v13) / total, v2 / total, v13 / total]


def values_of(spec, unit: np.ndarray) -> np.ndarray:
    members = member_overrides(spec, unit)
    return np.array([[member[key] for key in KEYS] for member in members])


def test_ishigami_analytic_indices() -> None:
    first, total = ishigami_indices()
    assert first == pytest.approx([0.3139, 0.4424, 0.0], abs=1e-4)
    assert total == pytest.approx([0.5576, 0.4424, 0.2437], abs=1e-4)


def closed_form(function, keys=KEYS, failing=()):
    """An evaluator of ``function`` of the members' ``keys``: the step of ``run_sensitivity``
    that is otherwise the sweep; the members numbered in ``failing`` fail (NaN, "failed")."""

    def evaluate(members):
        x = np.array([[member[key] for key in keys] for member in members])
        y = function(x)
        status = np.full(len(members), "ok", dtype=object)
        status[list(failing)] = "failed"
        y[list(failing)] = math.nan
        return xr.Dataset({"y": ("member", y), "status": ("member", status)})

    return evaluate


def write_spec(tmp_path: Path, parameters: dict[str, str], method: str, samples: int, seed: int) -> Path:
    path = tmp_path / f"{method}.toml"
    table = "\n".join(f'"{key}" = {value}' for key, value in parameters.items())
    path.write_text(
        f'base = "paper-A"\nmethod = "{method}"\nsamples = {samples}\nseed = {seed}\noutputs = ["y"]\n'
        f"[parameters]\n{table}\n"
    )
    return path


def test_sobol_indices_of_the_ishigami_function(tmp_path: Path) -> None:
    # The command's path (a spec file, run_sensitivity, the --json summary) with the Ishigami
    # function in place of the sweep.
    path = write_spec(
        tmp_path, dict.fromkeys(KEYS, "{ range = [-3.141592653589793, 3.141592653589793] }"), "sobol", 1024, 1
    )
    spec = load_sensitivity_spec(path)
    assert spec.members == 1024 * 8
    summary = run_sensitivity(spec, evaluate=closed_form(ishigami)).summary
    assert summary["used"]["y"] == spec.members and summary["failed"] == 0
    printed = json_summary(summary)
    assert set(printed) == {"method", "members", "failed", "indices"}
    assert (printed["method"], printed["members"], printed["failed"]) == ("sobol", 8192, 0)
    first, total = ishigami_indices()
    for key, s1, st in zip(KEYS, first, total, strict=True):
        entry = printed["indices"]["y"][key]
        assert set(entry) == {"S1", "S1_conf", "ST", "ST_conf"}
        assert entry["S1"] == pytest.approx(s1, abs=0.03)
        assert entry["ST"] == pytest.approx(st, abs=0.03)
        assert 0.0 < entry["S1_conf"] < 0.1
    # The x1-x3 interaction is the only second-order term: S2_13 = ST_3 here.
    indices = summary["indices"]["y"]
    assert indices[KEYS[0]]["S2"][KEYS[2]] == pytest.approx(total[2], abs=0.06)
    assert indices[KEYS[2]]["S2"][KEYS[0]] == indices[KEYS[0]]["S2"][KEYS[2]]
    assert abs(indices[KEYS[0]]["S2"][KEYS[1]]) < 0.06


def test_failed_members_drop_their_block(base) -> None:
    spec = sensitivity_spec(base, {key: {"range": [-math.pi, math.pi]} for key in KEYS}, ["y"], samples=1024, seed=1)
    unit = unit_samples(spec)
    failed = np.random.default_rng(0).choice(spec.members, 200, replace=False)
    summary = run_sensitivity(spec, evaluate=closed_form(ishigami, failing=failed)).summary
    assert summary["failed"] == 200 == json_summary(summary)["failed"]
    blocks = len(set(failed // spec.block))
    assert summary["used"]["y"] == (1024 - blocks) * spec.block
    # The same estimate as the study of the remaining base points alone.
    y = ishigami(values_of(spec, unit))
    keep = np.repeat(~np.isin(np.arange(1024), failed // spec.block), spec.block)
    alone = sobol.analyze(spec.problem, y[keep], num_resamples=100, seed=spec.seed)
    assert summary["indices"]["y"][KEYS[1]]["S1"] == pytest.approx(float(alone["S1"][1]), rel=1e-12)
    first, _ = ishigami_indices()
    assert summary["indices"]["y"][KEYS[1]]["S1"] == pytest.approx(first[1], abs=0.05)


def test_sobol_indices_of_a_linear_model_with_distributions(base) -> None:
    # Y = x1 + 3 x2, x1 ~ N(0, 2^2), x2 ~ U(0, 2): V = 4 + 9/3 = 7; S1 = ST = 4/7, 3/7; S2 = 0.
    parameters = {
        KEYS[0]: {"distribution": "normal", "mean": 0.0, "std": 2.0},
        KEYS[1]: {"range": [0.0, 2.0]},
    }
    spec = sensitivity_spec(base, parameters, ["y"], samples=2048, seed=5)
    unit = unit_samples(spec)
    members = member_overrides(spec, unit)
    x = np.array([[member[KEYS[0]], member[KEYS[1]]] for member in members])
    assert x[:, 0].std() == pytest.approx(2.0, rel=0.02)
    indices = analyse(spec, unit, {"y": x[:, 0] + 3.0 * x[:, 1]})["y"]["indices"]
    for key, share in ((KEYS[0], 4 / 7), (KEYS[1], 3 / 7)):
        assert indices[key]["S1"] == pytest.approx(share, abs=0.02)
        assert indices[key]["ST"] == pytest.approx(share, abs=0.02)
    assert indices[KEYS[0]]["S2"][KEYS[1]] == pytest.approx(0.0, abs=0.03)


def test_morris_of_a_linear_model(tmp_path: Path) -> None:
    # Y = 2 x1 - 3 x2 + 0 x3 on uniform ranges of widths 1, 2, 4: each elementary effect over a
    # unit quantile step is the coefficient times the width: mu* = 2, 6, 0 and sigma = 0.
    ranges = {KEYS[0]: "{ range = [0.0, 1.0] }", KEYS[1]: "{ range = [5.0, 7.0] }", KEYS[2]: "{ range = [0.0, 4.0] }"}
    spec = load_sensitivity_spec(write_spec(tmp_path, ranges, "morris", 20, 2))
    assert spec.members == 20 * 4
    summary = run_sensitivity(spec, evaluate=closed_form(lambda x: 2.0 * x[:, 0] - 3.0 * x[:, 1])).summary
    printed = json_summary(summary)
    assert set(printed) == {"method", "members", "failed", "indices"} and printed["method"] == "morris"
    for key, mu_star in zip(KEYS, (2.0, 6.0, 0.0), strict=True):
        entry = printed["indices"]["y"][key]
        assert set(entry) == {"mu_star", "sigma"}
        assert entry["mu_star"] == pytest.approx(mu_star, abs=1e-9)
        assert entry["sigma"] == pytest.approx(0.0, abs=1e-9)
    assert summary["indices"]["y"][KEYS[1]]["mu"] == pytest.approx(-6.0, abs=1e-9)


def test_spec_errors_name_the_key(base, tmp_path: Path) -> None:
    ok = {"waves.height": {"range": [3.0, 9.0]}}
    with pytest.raises(CaseError, match="samples: must be a power of 2"):
        sensitivity_spec(base, ok, ["surge_amplitude"], samples=500)
    with pytest.raises(CaseError, match=r'parameters."waves.height".range: must be \[low, high\] with low < high'):
        sensitivity_spec(base, {"waves.height": {"range": [9.0, 9.0]}}, ["surge_amplitude"])
    with pytest.raises(CaseError, match=r'parameters."waves.height".std: must be > 0'):
        sensitivity_spec(base, {"waves.height": {"distribution": "normal", "mean": 7.0, "std": 0.0}}, ["x"])
    with pytest.raises(CaseError, match=r'parameters."waves.height".distribution: must be one of'):
        sensitivity_spec(base, {"waves.height": {"distribution": "weibull"}}, ["x"])
    with pytest.raises(CaseError, match=r'parameters."waves.hieght": is not a parameter of case paper-A'):
        sensitivity_spec(base, {"waves.hieght": {"range": [3.0, 9.0]}}, ["x"])
    with pytest.raises(CaseError, match="a Morris grid reaches the 0 and 1 quantiles"):
        sensitivity_spec(
            base, {"waves.height": {"distribution": "lognormal", "mean": 7.0, "std": 1.0}}, ["x"], "morris"
        )
    spec = tmp_path / "study.toml"
    spec.write_text(
        'base = "paper-A"\noutputs = ["surge_amplitude"]\nsample = 8\n[parameters]\n"waves.height" = { range = [3.0, 9.0] }\n'
    )
    with pytest.raises(CaseError, match="study.toml: sample: unknown key"):
        load_sensitivity_spec(spec)


def test_unquoted_keys_and_the_shipped_example() -> None:
    example = Path(__file__).parents[1] / "python/spardyn/sweeps_examples/sensitivity-paper-A.toml"
    spec = load_sensitivity_spec(example)
    assert [p.path for p in spec.parameters][:2] == ["waves.height", "waves.period"]
    assert spec.members == 512 * 12
    assert load_sensitivity_spec(example, method="morris").members == 512 * 6


def write_tiny(
    tmp_path: Path, low_damping: float = 0.03, outputs: str = '["surge_amplitude", "tension_max[0]"]'
) -> Path:
    spec = tmp_path / "tiny.toml"
    spec.write_text(
        f'base = "paper-A"\nmethod = "sobol"\nsamples = 8\nseed = 3\noutputs = {outputs}\n'
        "[parameters]\n"
        "waves.height = { range = [3.0, 9.0] }\n"
        f'"damping.ratio" = {{ range = [{low_damping}, 0.07] }}\n'
    )
    return spec


def test_run_sensitivity_end_to_end(tmp_path: Path) -> None:
    spec = load_sensitivity_spec(write_tiny(tmp_path))
    spec = spec.with_base(spec.base.with_overrides(SHORT))
    result = run_sensitivity(spec, threads=1)
    summary = result.summary
    assert summary["members"] == 8 * 6 == result.dataset.sizes["member"]
    assert summary["failed"] == 0
    surge = summary["indices"]["surge_amplitude"]
    # In a regular wave the surge amplitude grows with the wave height; damping matters little.
    assert surge["waves.height"]["ST"] > 0.5 > surge["damping.ratio"]["ST"]
    assert set(summary["indices"]["tension_max[0]"]) == {"waves.height", "damping.ratio"}
    # The members are the design's, the same on one or two threads.
    again = run_sensitivity(spec, threads=2).summary
    assert again["indices"] == summary["indices"]


def test_run_sensitivity_with_failed_members(tmp_path: Path) -> None:
    spec = load_sensitivity_spec(write_tiny(tmp_path, low_damping=-0.01))
    spec = spec.with_base(spec.base.with_overrides(SHORT))
    summary = run_sensitivity(spec, threads=1).summary
    assert summary["failed"] > 0
    used = summary["used"]["surge_amplitude"]
    assert used % 6 == 0 and used <= summary["members"] - summary["failed"]


def test_unknown_output_is_refused_before_the_study(tmp_path: Path) -> None:
    spec = load_sensitivity_spec(write_tiny(tmp_path, outputs='["surge_amplitude", "surge_amplitud"]'))
    with pytest.raises(CaseError, match=r"tiny.toml: outputs\[1\]: no statistic 'surge_amplitud'"):
        run_sensitivity(spec.with_base(spec.base.with_overrides(SHORT)), threads=1)


def test_the_command(tmp_path: Path, capsys: pytest.CaptureFixture[str]) -> None:
    spec = write_tiny(tmp_path)
    sets = [item for pair in zip(["--set"] * 2, SHORT, strict=True) for item in pair]
    plot, out = tmp_path / "indices.png", tmp_path / "members.nc"
    status = main(["sensitivity", str(spec), *sets, "--threads", "1", "--json", "--plot", str(plot), "--out", str(out)])
    assert status == 0
    printed = json.loads(capsys.readouterr().out)
    assert set(printed) == {"method", "members", "failed", "indices"}
    assert set(printed["indices"]) == {"surge_amplitude", "tension_max[0]"}
    assert set(printed["indices"]["surge_amplitude"]) == {"waves.height", "damping.ratio"}
    assert set(printed["indices"]["surge_amplitude"]["waves.height"]) == {"S1", "S1_conf", "ST", "ST_conf"}
    assert plot.stat().st_size > 0 and out.stat().st_size > 0
    status = main(["sensitivity", str(spec), *sets, "--threads", "1", "--method", "morris"])
    assert status == 0
    text = capsys.readouterr().out
    assert text.startswith("morris study of paper-A: 24 members (8 samples), 0 failed")
    assert "mu_star" in text


def test_the_command_as_a_subprocess(tmp_path: Path) -> None:
    # A damping range reaching below 0: those members fail validation, are counted and left out.
    spec = write_tiny(tmp_path, low_damping=-0.01)
    sets = [item for pair in zip(["--set"] * 2, SHORT, strict=True) for item in pair]
    done = subprocess.run(
        [sys.executable, "-m", "spardyn.cli", "sensitivity", str(spec), *sets, "--threads", "2", "--json"],
        check=False,
        capture_output=True,
        text=True,
        timeout=600,
    )
    assert done.returncode == 0, done.stderr
    printed = json.loads(done.stdout)
    assert set(printed) == {"method", "members", "failed", "indices"}
    assert printed["method"] == "sobol" and printed["members"] == 48
    low = load_sensitivity_spec(spec)
    damping = member_overrides(low, unit_samples(low))
    assert printed["failed"] == sum(member["damping.ratio"] < 0.0 for member in damping) > 0
    for output in ("surge_amplitude", "tension_max[0]"):
        for entry in printed["indices"][output].values():
            assert set(entry) == {"S1", "S1_conf", "ST", "ST_conf"}


def test_the_command_on_a_bad_spec(tmp_path: Path, capsys: pytest.CaptureFixture[str]) -> None:
    spec = tmp_path / "bad.toml"
    spec.write_text(
        'base = "paper-A"\noutputs = ["surge_amplitude"]\nsamples = 6\n[parameters]\n"waves.height" = { range = [3.0, 9.0] }\n'
    )
    assert main(["sensitivity", str(spec)]) == 2
    assert "bad.toml: samples: must be a power of 2" in capsys.readouterr().err


def test_run_sensitivity_on_dask_is_the_local_result(tmp_path: Path) -> None:
    distributed = pytest.importorskip("distributed")
    spec = load_sensitivity_spec(write_tiny(tmp_path))
    spec = spec.with_base(spec.base.with_overrides(SHORT))
    with (
        distributed.LocalCluster(
            n_workers=1,
            threads_per_worker=2,
            processes=False,
            dashboard_address=":0",
            scheduler_kwargs={"dashboard": False},
        ) as cluster,
        distributed.Client(cluster) as client,
    ):
        remote = run_sensitivity(spec, dask=client).summary
    assert remote["members"] == 48 and remote["failed"] == 0
    assert remote["indices"] == run_sensitivity(spec, threads=1).summary["indices"]

"""Outputs that fit the ecosystem: every file spardyn writes (``run --out``'s time series,
``sweep --out``, ``rao --out``) opened with plain xarray, pint-xarray and cf_xarray; CF-1.10
metadata; netCDF4 compressed and chunked by time, or netCDF-3, read back bit for bit."""

from __future__ import annotations

import tomllib
from pathlib import Path

import cf_xarray
import cf_xarray.units
import numpy as np
import pint_xarray  # noqa: F401  (the .pint accessor)
import pytest
import xarray as xr

import spardyn
from spardyn import cli, netcdf

SHORT = [
    "simulation.duration=120",
    "simulation.ramp_duration=20",
    "simulation.output_window=[40, 120]",
    "simulation.time_step=0.1",
]
SWEEP_SPEC = """\
base = "paper-A"
[grid]
"waves.height" = [3.0, 5.0]
"waves.period" = [10.0, 12.5]
"""


def _sets(overrides: list[str]) -> list[str]:
    return [item for override in overrides for item in ("--set", override)]


@pytest.fixture(scope="module")
def outputs(tmp_path_factory: pytest.TempPathFactory) -> dict[str, Path]:
    """The three netCDF files, each written by its command."""
    where = tmp_path_factory.mktemp("outputs")
    assert cli.main(["run", "--out", str(where / "run"), "--json", *_sets(SHORT)]) == 0
    spec = where / "sweep.toml"
    spec.write_text(SWEEP_SPEC)
    assert cli.main(["sweep", str(spec), "--out", str(where / "sweep.nc"), "--json", *_sets(SHORT)]) == 0
    assert cli.main(["rao", "--periods", "5,10,20,50", "--out", str(where / "rao.nc"), "--json"]) == 0
    return {"run": where / "run" / "timeseries.nc", "sweep": where / "sweep.nc", "rao": where / "rao.nc"}


KINDS = ("run", "sweep", "rao")


@pytest.mark.parametrize("kind", KINDS)
def test_every_output_is_cf_with_units_pint_and_cf_xarray_parse(outputs: dict[str, Path], kind: str) -> None:
    with xr.open_dataset(outputs[kind]) as dataset:  # plain xarray, its default engine
        dataset.load()
    attrs = dataset.attrs
    assert attrs["Conventions"] == "CF-1.10"
    assert attrs["source"] == f"spardyn {spardyn.__version__}"
    assert attrs["instruction_set"] == spardyn.instruction_set
    made, *_, written = attrs["history"].splitlines()
    assert made.startswith(f"spardyn {spardyn.__version__}: ")  # how the data was made
    assert written[:4].isdigit() and f"Z spardyn {spardyn.__version__}: spardyn {kind} " in written  # the command
    toml = attrs.get("case_toml", attrs.get("base_case_toml"))
    assert tomllib.loads(toml)["site"]["water_depth"] == 914.4
    # Every numeric variable and coordinate has a long_name and a unit, its own or, over dof,
    # the dof_unit coordinate's; an index (line, member) and text need none.
    for name, variable in dataset.variables.items():
        if variable.dtype.kind not in "fc" or name in ("line", "member"):
            continue
        assert "long_name" in variable.attrs, name
        assert "units" in variable.attrs or ("dof" in variable.dims and "dof_unit" in dataset.coords), name
    # pint-xarray parses every units attribute, with pint's registry and with cf_xarray's.
    quantified = dataset.pint.quantify()
    dataset.pint.quantify(unit_registry=cf_xarray.units.units)
    units = {str(name): str(quantified[name].pint.units) for name in quantified.data_vars if quantified[name].pint.units}
    assert units, kind
    # cf_xarray reads the standard names and the time axis.
    assert all(dataset.cf.standard_names.values())
    if kind == "run":
        assert dataset.cf["time"].attrs["units"] == "s" and dataset.cf.axes["T"] == ["time"]


def test_the_time_series_by_dof_converts_with_pint(outputs: dict[str, Path]) -> None:
    with xr.open_dataset(outputs["run"]) as dataset:
        dataset.load()
    assert list(dataset["dof_unit"].values) == ["m", "m", "m", "rad", "rad", "rad"]
    assert list(dataset["dof_velocity_unit"].values) == ["m/s"] * 3 + ["rad/s"] * 3
    split = netcdf.by_dof(dataset).pint.quantify()
    pitch = dataset["displacement"].sel(dof="pitch").values
    # 1 rad = 180/pi degree exactly; pint's conversion rounds once.
    np.testing.assert_allclose(split["pitch"].pint.to("degree").pint.magnitude, pitch * 180.0 / np.pi, rtol=1e-15)
    assert str(split["surge"].pint.units) == "meter"
    speed = netcdf.by_dof(dataset, "velocity", "dof_velocity_unit").pint.quantify()
    assert str(speed["heave"].pint.units) == "meter / second"


def test_sweep_coordinates_have_units_and_plain_names_for_sel(outputs: dict[str, Path]) -> None:
    opened = spardyn.open_dataset(outputs["sweep"])
    height = opened["waves.height"]
    assert height.attrs["units"] == "m" and height.attrs["case_key"] == "waves.height"
    assert opened["waves.period"].attrs["units"] == "s"
    by_keyword = opened.sel(waves_height=5.0, waves_period=12.5)
    by_name = opened.sel({"waves.height": 5.0, "waves.period": 12.5})
    assert float(by_keyword["surge_amplitude"]) == float(by_name["surge_amplitude"])
    assert opened.pint.quantify()["waves.height"].pint.units == "meter"
    assert opened.cf["sea_surface_wave_significant_height"].name == "wave_elevation_hs"


@pytest.mark.parametrize(
    ("path", "expected"),
    [
        ("waves.height", "waves_height"),
        ("mooring.segments[1].length", "mooring_segments_1_length"),
        ("site.water_depth", "site_water_depth"),
    ],
)
def test_plain_names(path: str, expected: str) -> None:
    assert netcdf.plain_name(path) == expected


def _same_bits(first: xr.Dataset, second: xr.Dataset) -> None:
    assert set(first.variables) == set(second.variables)
    for name in first.variables:
        a, b = first[name].values, second[name].values
        if a.dtype.kind == "f":
            assert a.dtype == b.dtype and a.shape == b.shape, name
            assert np.array_equal(a.view(np.uint64), b.view(np.uint64)), name  # the same bits, NaN too
        else:
            assert np.array_equal(a.astype(str), b.astype(str)), name
        assert first[name].attrs == second[name].attrs, name


@pytest.mark.parametrize("file_format", netcdf.FORMATS)
def test_a_run_reads_back_bit_for_bit(tmp_path: Path, file_format: str) -> None:
    result = spardyn.simulate("paper-jonswap", SHORT)
    dataset = result.dataset
    path = netcdf.write(dataset, tmp_path / "run.nc", format=file_format)
    assert netcdf.engine_of(path) == ("h5netcdf" if file_format == "NETCDF4" else "scipy")
    back = spardyn.open_dataset(path)
    _same_bits(dataset, back)
    xr.testing.assert_identical(dataset, back)  # attributes too: no history added
    assert list(tmp_path.iterdir()) == [path]


def test_netcdf4_is_compressed_and_chunked_by_time(tmp_path: Path) -> None:
    import h5py

    dataset = spardyn.simulate("paper-A", ["simulation.duration=600"]).dataset
    new = netcdf.write(dataset, tmp_path / "new.nc")
    old = netcdf.write(dataset, tmp_path / "old.nc", format="NETCDF3_64BIT")
    with h5py.File(new) as file:
        displacement = file["displacement"]
        assert displacement.compression == "gzip" and displacement.shuffle
        assert displacement.chunks == (netcdf.TIME_CHUNK, 6)  # 12,001 samples: two chunks
        assert file["fairlead_tension"].chunks == (netcdf.TIME_CHUNK, 4)
    # Lossless compression of float64 noise gains little: measured 1.78 MB netCDF-3 against
    # 1.33 MB (600 s), 10.7 MB against 7.6 MB for the hour; at least a fifth smaller.
    assert new.stat().st_size < 0.8 * old.stat().st_size


def test_an_unknown_format_is_an_input_error(tmp_path: Path) -> None:
    with pytest.raises(spardyn.InputError, match="format: must be one of NETCDF4, NETCDF3_64BIT"):
        netcdf.write(xr.Dataset(), tmp_path / "x.nc", format="NETCDF5")


def test_run_netcdf3_flag_writes_the_old_format(tmp_path: Path, capsys: pytest.CaptureFixture[str]) -> None:
    out = tmp_path / "run"
    assert cli.main(["run", "--out", str(out), "--netcdf3", "--json", *_sets(SHORT)]) == 0
    capsys.readouterr()
    assert (out / "timeseries.nc").read_bytes()[:3] == b"CDF"
    with xr.open_dataset(out / "timeseries.nc", engine="scipy") as dataset:
        assert dataset.attrs["Conventions"] == "CF-1.10"

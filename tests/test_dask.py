"""Sweeps on a real Dask cluster: two worker processes on loopback give the local result exactly.

The cluster is started once for the module and closed at its end (``filterwarnings = error``
would turn a leaked cluster's warnings into failures).
"""

from __future__ import annotations

import argparse
import json

import numpy as np
import pytest
from hypothesis import given, settings
from hypothesis import strategies as st

import spardyn
from spardyn.cases import load_case
from spardyn.errors import InputError
from spardyn.sweeps import main, sweep

distributed = pytest.importorskip("distributed")

pytestmark = pytest.mark.timeout(300)

SHORT = {
    "simulation.duration": 60.0,
    "simulation.time_step": 0.2,
    "simulation.output_window": [30.0, 60.0],
    "simulation.ramp_duration": 20.0,
}
# The attributes that describe where and from what file a sweep ran, not what it computed.
# How and when a sweep ran, not what it computed (history: the command line, time-stamped).
RUN_ATTRIBUTES = {
    *("threads", "wall_seconds", "dask_scheduler", "dask_workers", "chunk_size"),
    *("spec", "spec_toml", "history"),
}


@pytest.fixture(scope="module")
def client():
    with (
        distributed.LocalCluster(
            n_workers=2,
            threads_per_worker=1,
            processes=True,
            host="127.0.0.1",
            # No dashboard, and the scheduler's HTTP server on a free port: 8787 may be taken.
            dashboard_address=":0",
            scheduler_kwargs={"dashboard": False},
        ) as cluster,
        distributed.Client(cluster) as client,
    ):
        yield client


@pytest.fixture(scope="module")
def base():
    return load_case("paper-A", SHORT)


def assert_same(local, remote) -> None:
    assert set(local.variables) == set(remote.variables)
    for name in local.variables:
        a, b = local[name], remote[name]
        assert a.dims == b.dims, name
        assert np.array_equal(a.values, b.values, equal_nan=a.dtype.kind == "f"), name
    assert {key: value for key, value in local.attrs.items() if key not in RUN_ATTRIBUTES} == {
        key: value for key, value in remote.attrs.items() if key not in RUN_ATTRIBUTES
    }


def test_grid_on_dask_equals_the_local_run(client, base):
    # -1 m fails validation (never sent to a worker); 200 m fails in the core (a line overstretched).
    grid = {"waves.height": [3.0, -1.0, 200.0, 5.0], "waves.period": [10.0, 12.5, 14.0]}
    local = sweep(base, grid=grid, threads=2)
    remote = sweep(base, grid=grid, dask=client, chunk_size=2)
    assert remote.attrs["dask_workers"] == 2 and remote.attrs["threads"] == 2
    assert remote.attrs["chunk_size"] == 2
    assert (remote["error_kind"].sel({"waves.height": -1.0}) == "CaseError").all()
    assert (remote["error_kind"].sel({"waves.height": 200.0}) == "CatenaryError").all()
    assert (remote["status"].sel({"waves.height": [3.0, 5.0]}) == "ok").all()
    assert "must be >= 0" in str(remote["message"].values[1, 0])
    assert_same(local, remote)


def test_members_with_histories_on_dask_by_address(client, base):
    members = [
        {"waves.height": 4.0},
        {"waves.period": "long"},
        {"mooring.headings": [0.0, 120.0, 240.0]},
        {"waves.height": 200.0},  # the core fails mid-run (a line overstretched)
        {},
    ]
    local = sweep(base, members=members, histories=True)
    remote = sweep(base, members=members, histories=True, dask=client.scheduler.address)
    assert remote["status"].values.tolist() == ["ok", "failed", "ok", "failed", "ok"]
    assert remote["error_kind"].values.tolist() == ["", "CaseError", "", "CatenaryError", ""]
    assert_same(local, remote)


def test_the_instruction_set_travels_to_the_workers(client, base):
    # The dataset's build is what the workers' ensembles answer: "baseline" only if the name
    # reached them (their default is the best their processor has).
    grid = {"waves.height": [3.0, 5.0]}
    local = sweep(base, grid=grid, instruction_set="baseline")
    remote = sweep(base, grid=grid, dask=client, instruction_set="baseline")
    assert remote.attrs["instruction_set"] == local.attrs["instruction_set"] == "baseline"
    assert_same(local, remote)
    if spardyn.instruction_set != "avx512":  # one the workers lack: their input error, here
        with pytest.raises(InputError, match=r"^instruction_set: this processor does not have it"):
            sweep(base, grid=grid, dask=client, instruction_set="avx512")


def test_command_on_dask(client, base, tmp_path, capsys):
    spec = tmp_path / "spec.toml"
    spec.write_text('base = "paper-A"\n[grid]\n"waves.height" = [3.0, -1.0]\n', encoding="utf-8")
    overrides = [f"{path}={json.dumps(value)}" for path, value in SHORT.items()]
    args = argparse.Namespace(
        spec=spec, threads=None, dask=client.scheduler.address, out=None, json=True, case="paper-A", set=overrides
    )
    assert main(args) == 0
    facts = json.loads(capsys.readouterr().out)
    assert facts["members"] == 2 and facts["failed"] == 1 and facts["threads"] == 2
    assert facts["dask"] == client.scheduler.address


def test_a_local_cluster_for_the_run(base):
    # dask="local" starts its own LocalCluster and closes it afterwards.
    members = [{"waves.height": 3.0}, {"waves.height": 4.0}]
    remote = sweep(base, members=members, dask="local")
    assert_same(sweep(base, members=members), remote)
    assert remote.attrs["dask_workers"] >= 1


def test_a_malformed_scheduler_address_is_an_input_error(base):
    # distributed's ValueError became a traceback on the command line.
    from spardyn.errors import InputError

    with pytest.raises(InputError, match="no Dask scheduler at 'garbage'"):
        sweep(base, members=[{}], dask="garbage")


@settings(max_examples=200)
@given(
    count=st.integers(0, 5000),
    threads=st.integers(1, 64),
    per_thread=st.integers(1, 8),
    largest=st.integers(1, 2000),
)
def test_guided_chunks_cover_the_members_once_and_shrink(count, threads, per_thread, largest):
    from spardyn.sweeps.chunks import _guided_chunks

    chunks = list(_guided_chunks(np.arange(count), threads, per_thread, largest))
    assert [member for chunk in chunks for member in chunk] == list(range(count))
    sizes = [len(chunk) for chunk in chunks]
    assert all(1 <= size <= largest for size in sizes)
    assert sizes == sorted(sizes, reverse=True)  # the last tasks are the smallest
    if sizes:
        # Each chunk is at most 1 / (per_thread * threads) of what was left (rounded up).
        left = count
        for size in sizes:
            assert size <= max(1, -(-left // (per_thread * threads)))
            left -= size

"""The command line starts without the heavy libraries: xarray (with pandas), matplotlib, scipy,
dask and tqdm are imported by the commands that use them, not by ``import spardyn.cli`` (xarray
alone took 1.1 s of a 1.5 s ``spardyn mooring``). Checked on ``sys.modules`` in a fresh
interpreter, not by timing."""

from __future__ import annotations

import json
import subprocess
import sys

import pytest

from subprocesses import python_env

HEAVY = ("xarray", "pandas", "matplotlib", "scipy", "dask", "distributed", "tqdm")


def imported_after(code: str) -> list[str]:
    """The heavy top-level packages in ``sys.modules`` after running ``code`` in a fresh
    interpreter (its stdout goes to stderr, so the last stdout line is ours)."""
    script = (
        "import contextlib, json, sys\n"
        f"with contextlib.redirect_stdout(sys.stderr):\n    exec({code!r})\n"
        f"print(json.dumps(sorted({{name.split('.')[0] for name in sys.modules}} & set({list(HEAVY)!r}))))\n"
    )
    env = python_env()
    done = subprocess.run(
        [sys.executable, "-c", script], env=env, capture_output=True, text=True, timeout=120, check=False
    )
    assert done.returncode == 0, done.stderr
    return json.loads(done.stdout.strip().splitlines()[-1])


@pytest.mark.parametrize(
    "code",
    [
        "import spardyn.cli",
        "import spardyn",
        "import spardyn.sweeps",
        "from spardyn.cli import main\nassert main(['mooring', '--excursions', '0:1:1', '--json']) == 0",
        "from spardyn.cli import parse_args\nparse_args(['periods', '--json'])",
        "from spardyn.cli import parse_args\nparse_args(['sweep', 'x.toml', '--dask', 'tcp://127.0.0.1:1'])",
    ],
)
def test_the_command_line_starts_without_heavy_imports(code):
    assert imported_after(code) == []


def test_a_local_sweep_imports_xarray_but_not_distributed():
    code = (
        "import spardyn\n"
        "short = {'simulation.duration': 20.0, 'simulation.time_step': 0.2, 'simulation.ramp_duration': 5.0,"
        " 'simulation.output_window': [10.0, 20.0]}\n"
        "spardyn.sweep(spardyn.load_case('paper-A', short), members=[{}], threads=1)"
    )
    # xarray brings pandas, and looks for dask and scipy itself; a local sweep needs no cluster,
    # no plots and no progress bar.
    imported = imported_after(code)
    assert "xarray" in imported
    assert not {"distributed", "matplotlib", "tqdm"} & set(imported)

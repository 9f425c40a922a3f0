"""The environment of a test's child Python process (a command, a Dask worker): it imports the
spardyn under test, the installed package or an editable checkout's ``python/``, whatever its
working directory. A child given the checkout's ``python/`` instead would import the source tree,
which holds no built extension after ``pip install .``."""

from __future__ import annotations

import os
from pathlib import Path

import spardyn

PACKAGE_ROOT = Path(spardyn.__file__).resolve().parents[1]


def python_env() -> dict[str, str]:
    """This process's environment with :data:`PACKAGE_ROOT` first on ``PYTHONPATH``."""
    env = dict(os.environ)
    env["PYTHONPATH"] = os.pathsep.join(filter(None, [str(PACKAGE_ROOT), env.get("PYTHONPATH")]))
    return env

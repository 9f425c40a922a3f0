"""The README's Python example runs as written."""

from __future__ import annotations

import re
from pathlib import Path

README = Path(__file__).resolve().parents[1] / "README.md"


def test_readme_python_example_runs():
    blocks = re.findall(r"```python\n(.*?)```", README.read_text(), flags=re.DOTALL)
    assert blocks, "README.md has no python example"
    namespace: dict[str, object] = {}
    exec(compile(blocks[0], str(README), "exec"), namespace)  # noqa: S102 - our own README
    assert namespace["result"].summary["surge"]["amplitude"] > 0.0
    assert namespace["ds"]["surge_amplitude"].shape == (3, 2)
    assert abs(namespace["decay"].damping_ratio - 0.05) < 1e-3  # paper-A's heave: the modal 5 %
    assert namespace["K"].shape == (6, 6) and len(namespace["T"]["fairlead"]) == 4
    assert namespace["points"].shape[1] == 3

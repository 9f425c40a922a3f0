"""The README's Python example runs as written."""

from __future__ import annotations

import re
from pathlib import Path

from closed_forms import steady_amplitudes

README = Path(__file__).resolve().parents[1] / "README.md"


def test_readme_python_example_runs():
    blocks = re.findall(r"```python\n(.*?)```", README.read_text(), flags=re.DOTALL)
    assert blocks, "README.md has no python example"
    namespace: dict[str, object] = {}
    exec(compile(blocks[0], str(README), "exec"), namespace)  # noqa: S102 - our own README
    # The example's 5 m wave against the rigid cylinder's closed forms (tests/closed_forms.py:
    # surge 0.49 m, heave 3.5e-3 m): the model's pitch coupling, drag and keel terms put ours
    # 6 % (surge) and 14 % (heave) below them; 25 % bounds both.
    result = namespace["result"]
    assert result.case.get("waves.height") == 5.0
    for dof, expected in steady_amplitudes(result.case).items():
        assert abs(result.summary[dof]["amplitude"] / expected - 1.0) < 0.25, dof
    assert namespace["ds"]["surge_amplitude"].shape == (3, 2)
    assert abs(namespace["decay"].damping_ratio - 0.05) < 1e-3  # paper-A's heave: the modal 5 %
    assert namespace["K"].shape == (6, 6) and len(namespace["T"]["fairlead"]) == 4
    assert namespace["points"].shape[1] == 3

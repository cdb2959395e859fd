"""docs/python.md's code, run as written: every ```python block, in order, in one namespace,
in a fresh directory."""

import os
import re

from conftest import SOURCE_DIR


def test_the_python_guide_runs(workdir, capsys):
    with open(os.path.join(SOURCE_DIR, "docs", "python.md")) as f:
        blocks = re.findall(r"```python\n(.*?)```", f.read(), re.S)
    assert len(blocks) >= 4
    namespace = {}
    for block in blocks:
        exec(compile(block, "docs/python.md", "exec"), namespace)
    out = capsys.readouterr().out
    assert "did you mean 'controller.te'" in out
    assert "twisting: mu* = " in out and "qc3: mu* = " in out
    assert "paper Kanayama ok" in out and "mujoco Kanayama ok" in out
    assert (workdir / "sweeps" / "tight" / "results.json").exists()

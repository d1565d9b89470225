"""The README's notebook example (between <!-- python-example:begin/end -->) runs as written."""
import pathlib
import re

import pytest

README = pathlib.Path(__file__).resolve().parents[2] / "README.md"


def test_readme_notebook_example_runs():
    matplotlib = pytest.importorskip("matplotlib")  # python3-matplotlib (scripts/install-deps.sh)
    matplotlib.use("Agg")
    text = README.read_text(encoding="utf-8")
    block = re.search(r"<!-- python-example:begin -->\n```python\n(.*?)```\n"
                      r"<!-- python-example:end -->", text, re.DOTALL)
    assert block, "README.md has no python-example block"
    namespace = {}
    exec(compile(block.group(1), "README.md python-example", "exec"), namespace)
    assert namespace["image"].shape == (360, 640, 4)
    assert len(namespace["ax"].get_lines()) == 5

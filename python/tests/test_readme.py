"""The Python examples of README.md and python/README.md run, and print what
the READMEs show (a ```python block followed by a ```text block is compared
line for line). The Dask block, which needs a cluster's address and zarr
archives, is not run: test_dask.py runs the same calls."""

from __future__ import annotations

import contextlib
import io
import os
import re

import pytest

ROOT = os.path.dirname(os.path.dirname(os.path.dirname(os.path.abspath(__file__))))
BLOCK = re.compile(r"```python\n(.*?)```(?:\s*```text\n(.*?)```)?", re.S)


def blocks():
    out = []
    for name in ["README.md", os.path.join("python", "README.md")]:
        text = open(os.path.join(ROOT, name), encoding="utf-8").read()
        for i, m in enumerate(BLOCK.finditer(text)):
            if "Client(" in m.group(1):
                continue
            out.append(pytest.param(m.group(1), m.group(2), id=f"{name} block {i + 1}"))
    return out


@pytest.mark.parametrize("code,shown", blocks())
def test_readme_python_examples_print_what_they_show(code, shown):
    printed = io.StringIO()
    with contextlib.redirect_stdout(printed):
        exec(compile(code, "<readme>", "exec"), {})  # noqa: S102 - our own README
    if shown is not None:
        assert printed.getvalue().strip().splitlines() == shown.strip().splitlines()

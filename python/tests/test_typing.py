"""The type stubs pass ``mypy --strict`` on a small usage file."""

from __future__ import annotations

import os
import subprocess
import sys

import pytest

HERE = os.path.dirname(os.path.abspath(__file__))


def test_the_stubs_pass_mypy_strict_on_a_usage_file():
    pytest.importorskip("mypy")
    proc = subprocess.run(
        [sys.executable, "-m", "mypy", "--strict", "--no-incremental",
         os.path.join(HERE, "typing_usage.py")],
        capture_output=True, text=True, cwd=HERE,
    )
    assert proc.returncode == 0, proc.stdout + proc.stderr

"""Create the harness's pinned Python environment and re-run a script in it.

Standard library only, so it runs under any Python 3.9+ before anything is
installed. The environment lives in ``python-check/.venv``; it is rebuilt
when ``requirements.txt`` changes (its SHA-256 is stamped in the venv).
"""

from __future__ import annotations

import hashlib
import os
import subprocess
import sys
import venv

HERE = os.path.dirname(os.path.abspath(__file__))
VENV = os.path.join(HERE, ".venv")
REQUIREMENTS = os.path.join(HERE, "requirements.txt")


def ensure_environment(script: str) -> None:
    """Return if running inside the environment; else make it and exec ``script`` there."""
    python = os.path.join(VENV, "bin", "python")
    if os.path.realpath(sys.prefix) == os.path.realpath(VENV):
        return
    with open(REQUIREMENTS, "rb") as f:
        digest = hashlib.sha256(f.read()).hexdigest()
    stamp = os.path.join(VENV, ".requirements-sha256")
    current = open(stamp).read().strip() if os.path.exists(stamp) else None
    if current != digest or not os.path.exists(python):
        print("python-check: installing the pinned environment in python-check/.venv", flush=True)
        if not os.path.exists(python):
            venv.create(VENV, with_pip=True)
        subprocess.run(
            [python, "-m", "pip", "install", "--quiet", "--disable-pip-version-check",
             "-r", REQUIREMENTS],
            check=True,
        )
        with open(stamp, "w") as f:
            f.write(digest + "\n")
    os.execv(python, [python, os.path.abspath(script), *sys.argv[1:]])

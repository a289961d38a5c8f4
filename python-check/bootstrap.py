"""Create the harness's pinned Python environment, with the tristimulus
package built into it, and re-run a script there.

Standard library only, so it runs under any Python 3.9+ before anything is
installed. The environment lives in ``python-check/.venv``; it is rebuilt
when ``requirements.txt`` changes (its SHA-256 is stamped in the venv), and
the package (``python/``, built by maturin in release mode, through cargo's
own incremental build in ``target/``) is reinstalled whenever a file it is
built from changes: the package crate, the library's sources and data, and
the Cargo manifests (a digest of them is stamped beside the first).
"""

from __future__ import annotations

import hashlib
import os
import subprocess
import sys
import venv

HERE = os.path.dirname(os.path.abspath(__file__))
ROOT = os.path.dirname(HERE)
VENV = os.path.join(HERE, ".venv")
REQUIREMENTS = os.path.join(HERE, "requirements.txt")
#: What the package is built from (directories are walked).
PACKAGE_INPUTS = ["python/src", "python/pysrc", "python/Cargo.toml", "python/pyproject.toml",
                  "src", "data", "build.rs", "Cargo.toml", "Cargo.lock"]


def _package_digest() -> str:
    h = hashlib.sha256()
    for item in PACKAGE_INPUTS:
        path = os.path.join(ROOT, item)
        files = []
        if os.path.isdir(path):
            for d, dirs, names in os.walk(path):
                dirs[:] = sorted(x for x in dirs if x != "__pycache__")
                files += [os.path.join(d, n) for n in sorted(names)
                          if not n.endswith((".so", ".pyc"))]
        elif os.path.exists(path):
            files = [path]
        for f in files:
            h.update(os.path.relpath(f, ROOT).encode() + b"\0")
            with open(f, "rb") as fh:
                h.update(hashlib.sha256(fh.read()).digest())
    return h.hexdigest()


def _stamp(name: str) -> str | None:
    path = os.path.join(VENV, name)
    return open(path).read().strip() if os.path.exists(path) else None


def install_package(python: str) -> None:
    """Build ``python/`` into the environment unless it is current."""
    digest = _package_digest()
    if _stamp(".package-sha256") == digest:
        return
    print("python-check: building the tristimulus package (python/) into python-check/.venv",
          flush=True)
    subprocess.run(
        [python, "-m", "pip", "install", "--quiet", "--disable-pip-version-check",
         "--no-build-isolation", "--no-deps", "--force-reinstall", os.path.join(ROOT, "python")],
        check=True,
        # maturin's build backend runs the `maturin` executable of the environment.
        env={**os.environ, "PATH": os.path.join(VENV, "bin") + os.pathsep + os.environ.get("PATH", "")},
    )
    with open(os.path.join(VENV, ".package-sha256"), "w") as f:
        f.write(digest + "\n")


def ensure_environment(script: str) -> None:
    """Return if running inside a current environment; else make it and exec ``script`` there."""
    python = os.path.join(VENV, "bin", "python")
    inside = os.path.realpath(sys.prefix) == os.path.realpath(VENV)
    with open(REQUIREMENTS, "rb") as f:
        digest = hashlib.sha256(f.read()).hexdigest()
    if _stamp(".requirements-sha256") != digest or not os.path.exists(python):
        print("python-check: installing the pinned environment in python-check/.venv", flush=True)
        if not os.path.exists(python):
            venv.create(VENV, with_pip=True)
        subprocess.run(
            [python, "-m", "pip", "install", "--quiet", "--disable-pip-version-check",
             "-r", REQUIREMENTS],
            check=True,
        )
        with open(os.path.join(VENV, ".requirements-sha256"), "w") as f:
            f.write(digest + "\n")
    install_package(python)
    if inside:
        return
    os.execv(python, [python, os.path.abspath(script), *sys.argv[1:]])


if __name__ == "__main__":
    # `python3 python-check/bootstrap.py`: make the environment current (the
    # pinned packages and a fresh build of tristimulus) and stop.
    ensure_environment(__file__)

#!/usr/bin/env bash
# Every test of tristimulus: formatting, lints, docs, the Rust tests, the
# Python package's tests (with Dask and mypy) and the colour-science harness.
# The pinned Python environment (python-check/.venv) is created on first run
# and the package (python/) is built into it whenever its sources change.
# Run from anywhere: bash scripts/test.sh
set -euo pipefail
cd "$(dirname "$0")/.."

echo "== cargo fmt --check"
cargo fmt --all -- --check
echo "== cargo clippy --all-targets -- -D warnings"
cargo clippy --all-targets -- -D warnings
echo "== cargo clippy -p tristimulus-python (the Python package's crate)"
cargo clippy -p tristimulus-python --all-targets -- -D warnings
echo "== the library alone (no CLI), and with serde"
cargo clippy --no-default-features --lib -- -D warnings
cargo clippy --no-default-features --features serde --lib -- -D warnings
echo "== cargo doc (warnings are errors)"
RUSTDOCFLAGS="-D warnings" cargo doc --no-deps --quiet
echo "== cargo test"
cargo test
echo "== cargo build --release --bin tristim"
cargo build --release --bin tristim
cargo test --release --test round_trips_million -- --ignored
echo "== python-check/bootstrap.py (the pinned environment, and the package built into it)"
python3 python-check/bootstrap.py
echo "== pytest python/tests (the package: colour-science parity, Dask cluster, mypy --strict)"
python-check/.venv/bin/python -m pytest python/tests -q -p no:cacheprovider
echo "== python-check/hostile_sweep.py --quick (hostile CLI input: no data loss, abort, hang or bad exit 0)"
python3 python-check/hostile_sweep.py --quick --jobs 2 --binary "$PWD/target/release/tristim"
echo "== python-check/harness.py (tristimulus against colour-science)"
TRISTIM="$PWD/target/release/tristim" python3 python-check/harness.py

#!/usr/bin/env bash
# Runs every test: Rust (unit, integration, doc), packaging, and the Python
# tests through fmpy. Creates .venv from requirements.txt on first use.
# Everything is built once, in the release profile.
set -euo pipefail
cd "$(dirname "$0")/.."

PY=${PYTHON:-python3}
if [ ! -x .venv/bin/python ]; then
    "$PY" -m venv .venv
fi
.venv/bin/python -m pip install -q --disable-pip-version-check -r requirements.txt

cargo fmt --all -- --check
cargo clippy --release --workspace --all-targets -- -D warnings
cargo test --release --workspace
cargo run --release -p fmu -- --no-demo
.venv/bin/python -m pytest tests/python -q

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

.venv/bin/rerun analytics disable >/dev/null 2>&1 || true

cargo fmt --all -- --check
# (clippy: `cargo clippy --release --workspace --all-targets -- -D warnings`
#  before committing; not here, its check build of rerun would double CI's cold build)
cargo test --release --workspace
# build everything once with the workspace's unified features, then run the
# packager binary itself (a `cargo run -p fmu` would resolve features anew)
cargo build --release --workspace
"${CARGO_TARGET_DIR:-target}/release/fmu" --no-demo
.venv/bin/python -m pytest tests/python -q

#!/usr/bin/env bash
# The fresh-machine check of the README's two commands, timed.
#
#   scripts/fresh_clone_check.sh [WORKDIR]
#
# Clones this checkout's HEAD into WORKDIR/repo and runs, there, with an empty
# CARGO_HOME (cold registry: the index and every crate are downloaded), an
# empty CARGO_TARGET_DIR, no .venv and an empty pip cache:
#   1. the main job, `cargo run --release -p fmu && cargo run --release -p
#      viewer -- demo` (with --timings added: the same builds, plus the
#      per-crate reports cargo-timing*.html in WORKDIR/target/cargo-timings)
#   2. the test command, `./scripts/test.sh`
# and prints the wall time of each. It refuses to run where libclang is
# installed (a build that needed it would pass here and fail elsewhere).
set -euo pipefail
src=$(cd "$(dirname "$0")/.." && pwd)
work=${1:-$(mktemp -d /tmp/hydroservo-fresh.XXXXXX)}
mkdir -p "$work"
work=$(cd "$work" && pwd)

if ldconfig -p 2>/dev/null | grep -qE 'libclang(-[0-9.]+)?\.so'; then
    echo "fresh_clone_check: libclang is installed here; remove it (apt-get remove libclang-dev 'libclang1-*') so the check is honest" >&2
    exit 2
fi
rm -rf "$work/repo" "$work/cargo-home" "$work/target" "$work/pip-cache"
git clone -q "$src" "$work/repo"
export CARGO_HOME="$work/cargo-home" CARGO_TARGET_DIR="$work/target" PIP_CACHE_DIR="$work/pip-cache"
export PATH="$HOME/.cargo/bin:$PATH"   # rustup's cargo; its registry is now CARGO_HOME's
cd "$work/repo"

t0=$(date +%s)
cargo run --release -p fmu --timings
cargo run --release -p viewer --timings -- demo
t1=$(date +%s)
./scripts/test.sh
t2=$(date +%s)
echo "fresh_clone_check: command 1 (main job, cold) $((t1 - t0)) s; command 2 (tests, after it) $((t2 - t1)) s"
echo "fresh_clone_check: timings in $CARGO_TARGET_DIR/cargo-timings/"

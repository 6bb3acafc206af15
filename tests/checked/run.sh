#!/usr/bin/env bash
# CI: softgl under checkers (issue 19).
#  1. valgrind memcheck on every C API program of tests/api but limits (too slow there) (SOFTGL_MEMCHECK=1 cargo test
#     --test api): any invalid read or write, use of an uninitialised value or bad free fails.
#  2. valgrind memcheck on fuzz seeds (each forked child under memcheck; an error fails the seed).
#  3. The fuzz set against a debug build of libsoftgl (overflow checks, debug assertions on):
#     an arithmetic overflow reachable from C panics there, and --fail-on-panic fails the run
#     on any panic softgl caught, not only on crashes.
# About 8 minutes on 2 cores (most of it the debug build).
#
#   VALGRIND_SEEDS=0..200 DEBUG_SEEDS=0..20000 bash tests/checked/run.sh   # longer
set -euo pipefail
cd "$(dirname "$0")/../.."

VALGRIND_SEEDS=${VALGRIND_SEEDS:-0..100}
DEBUG_SEEDS=${DEBUG_SEEDS:-0..2500}

command -v valgrind >/dev/null || { echo "checked/run.sh: valgrind is not installed (apt-get install -y valgrind)" >&2; exit 1; }

cargo build --release -p softgl -p softgl-fuzz
echo "== valgrind memcheck: tests/api programs"
SOFTGL_MEMCHECK=1 cargo test --release --test api -- --test-threads=2

echo "== valgrind memcheck: fuzz seeds $VALGRIND_SEEDS"
valgrind -q --error-exitcode=99 ./target/release/softgl-fuzz --lib target/release/libsoftgl.so \
    --seeds "$VALGRIND_SEEDS" --calls 300 --timeout 600 --quiet --show 3 --fail-on-panic

echo "== debug build (overflow checks): fuzz seeds $DEBUG_SEEDS"
cargo build -p softgl
./target/release/softgl-fuzz --lib target/debug/libsoftgl.so --seeds "$DEBUG_SEEDS" --calls 300 \
    --jobs 2 --timeout 120 --quiet --show 3 --fail-on-panic
echo "checked/run.sh: all checks passed"

#!/usr/bin/env bash
# CI: softgl-fuzz (tools/fuzz, docs/FUZZING.md) on a fixed seed set against softgl's release
# library. Fails on any crash, hang, guard-page access or write outside an output region that
# tests/fuzz/known-failures.txt does not list. About a minute on 2 cores.
#
#   bash tests/fuzz/run.sh                     # the CI set
#   SEEDS=0..100000 CALLS=1000 bash tests/fuzz/run.sh   # a long run (100 million calls)
#   LIB=/usr/lib/x86_64-linux-gnu/libOSMesa.so.8 bash tests/fuzz/run.sh   # the same on Mesa
#   VALGRIND_SEEDS=0..40 bash tests/fuzz/run.sh   # also those seeds under valgrind memcheck
#                                                 # (about 3 s a seed; an error fails the seed)
set -euo pipefail
cd "$(dirname "$0")/../.."

SEEDS=${SEEDS:-0..2500}
CALLS=${CALLS:-300}
JOBS=${JOBS:-2}
LIB=${LIB:-target/release/libsoftgl.so}

cargo build --release -p softgl -p softgl-fuzz
known=()
# The known failures are softgl's, for the default parameters.
if [[ "$LIB" == target/release/libsoftgl.so && "$SEEDS" == 0..2500 && "$CALLS" == 300 ]]; then
    known=(--known tests/fuzz/known-failures.txt)
fi
# Mesa's llvmpipe, single-threaded, when Mesa is the library under test.
export GALLIUM_DRIVER=llvmpipe LP_NUM_THREADS=1
./target/release/softgl-fuzz --lib "$LIB" --seeds "$SEEDS" --calls "$CALLS" --jobs "$JOBS" \
    --timeout 60 --quiet --show 3 "${known[@]}"
if [[ -n "${VALGRIND_SEEDS:-}" ]]; then
    # Each forked child runs under memcheck too; its errors make it exit 99, reported with
    # valgrind's output as the seed's stderr.
    valgrind -q --error-exitcode=99 ./target/release/softgl-fuzz --lib "$LIB" \
        --seeds "$VALGRIND_SEEDS" --calls "$CALLS" --timeout 600 --quiet --show 3 "${known[@]}"
fi

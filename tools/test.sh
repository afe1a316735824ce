#!/usr/bin/env bash
# Builds (through setup.sh) and runs the whole test suite; prints ctest's summary.
# Extra arguments go to ctest, e.g. tools/test.sh -L unit  or  -LE slow.
set -euo pipefail
cd "$(dirname "$0")/.."
tools/setup.sh
ctest --test-dir "${C2G2_BUILD_DIR:-build}" --output-on-failure -j "$(nproc)" "$@"

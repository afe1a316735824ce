#!/usr/bin/env bash
# Builds (through setup.sh) and runs the whole test suite; prints ctest's summary.
# Extra arguments go to ctest, e.g. tools/test.sh -L unit  or  -LE slow.
# Without a display, ctest runs under Xvfb so the viewer's window tests run too.
# A run of the whole suite (no arguments) then, when clang is installed, runs
# every fuzz harness over its seeds plus a fixed number of inputs
# (tools/fuzz.sh --smoke; C2G2_FUZZ_SMOKE_RUNS, default 2000, 0 skips it).
set -euo pipefail
cd "$(dirname "$0")/.."
tools/setup.sh
run=(ctest --test-dir "${C2G2_BUILD_DIR:-build}" --output-on-failure -j "$(nproc)" "$@")
if [[ -z ${DISPLAY:-} ]] && command -v xvfb-run >/dev/null; then
  run=(xvfb-run -a -s "-screen 0 1280x800x24" "${run[@]}")
fi
"${run[@]}"
if (($# == 0)) && command -v clang++ >/dev/null && [[ ${C2G2_FUZZ_SMOKE_RUNS:-2000} != 0 ]]; then
  tools/fuzz.sh --smoke "${C2G2_FUZZ_SMOKE_RUNS:-2000}"
fi

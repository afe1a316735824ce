#!/usr/bin/env bash
# Builds (through setup.sh) and runs the whole test suite; prints ctest's summary.
# Extra arguments go to ctest, e.g. tools/test.sh -L unit  or  -LE slow.
# Without a display, ctest runs under Xvfb so the viewer's window tests run too.
set -euo pipefail
cd "$(dirname "$0")/.."
tools/setup.sh
run=(ctest --test-dir "${C2G2_BUILD_DIR:-build}" --output-on-failure -j "$(nproc)" "$@")
if [[ -z ${DISPLAY:-} ]] && command -v xvfb-run >/dev/null; then
  run=(xvfb-run -a -s "-screen 0 1280x800x24" "${run[@]}")
fi
"${run[@]}"

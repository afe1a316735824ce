#!/usr/bin/env bash
# Builds the tests under a sanitizer and runs them:
#   tools/sanitize.sh address   AddressSanitizer + UBSan (build-asan/): the unit,
#                               C ABI, plugin and viewer tests
#   tools/sanitize.sh thread    ThreadSanitizer (build-tsan/): the tests that
#                               run the SDK on several threads
# Extra arguments go to ctest (e.g. -R CApi). The configure and test presets
# (CMakePresets.json: asan, tsan) hold the flags and the sanitizer options;
# docs/sanitizers.md says what is covered and why each suppression exists.
# Builds niced, on C2G2_JOBS jobs (2).
set -euo pipefail
cd "$(dirname "$0")/.."
mode=${1:-}
shift || true

# The address run builds everything (so a test added later is covered without
# a list to keep) and runs the unit and viewer tests; the slow ones take
# minutes each under ASan.
asan_selection=(-L "unit|viewer" -LE slow)

# The thread run builds only what it runs.
tsan_targets=(test_gesture_session test_capi test_capi_run_options test_fast_noise_predictor test_gesture_stream
              test_capi_stream viewer_generation_worker_test viewer_app_controller_test)
# Sessions on several threads, cancels from another thread, the thread team
# of the fused predictor, live streams (audio, game and worker threads), the
# viewer's generation worker and its controller.
tsan_selection=(-R "^(Session|CApi|CApiLibrary|RunOptions|FastKernels|FastNoisePredictorVsModule|Stream|CApiStream|GenerationWorkerTest|ViewerControllerTest)\.")

case $mode in
  address) preset=asan; targets=(all); selection=("${asan_selection[@]}") ;;
  thread) preset=tsan; targets=("${tsan_targets[@]}"); selection=("${tsan_selection[@]}") ;;
  *) echo "usage: tools/sanitize.sh address|thread [ctest arguments]" >&2; exit 2 ;;
esac

cmake --preset "$preset" >/dev/null
nice -n 5 cmake --build --preset "$preset" --parallel "${C2G2_JOBS:-2}" --target "${targets[@]}"
run=(ctest --preset "$preset" -j "${C2G2_JOBS:-2}" "${selection[@]}" "$@")
if [[ -z ${DISPLAY:-} ]] && command -v xvfb-run >/dev/null; then
  run=(xvfb-run -a -s "-screen 0 1280x800x24" "${run[@]}")
fi
"${run[@]}"

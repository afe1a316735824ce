#!/usr/bin/env bash
# Builds the libFuzzer harnesses into build-fuzz/ (clang, ASan + UBSan), writes
# their seed corpora and runs every harness, two at a time, then prints one
# line per harness (docs/fuzzing.md explains it).
#   tools/fuzz.sh [SECONDS] [HARNESS...]    each for SECONDS (default 60), e.g.
#                                           tools/fuzz.sh 600 bvh npy
#   tools/fuzz.sh --smoke RUNS [HARNESS...] each over its seeds plus RUNS
#                                           inputs from a fixed seed (CI)
# A timed run grows each harness's corpus in build-fuzz/corpus/<harness>/; a
# smoke run starts from the seeds alone in build-fuzz/smoke/<harness>/. What a
# harness finds (crash-*, leak-*, timeout-*, oom-*) lands in
# build-fuzz/artifacts/<harness>/ and its log in build-fuzz/logs/<harness>.log.
# Exit status: 0 when no harness found anything.
set -euo pipefail
cd "$(dirname "$0")/.."
build=${C2G2_FUZZ_BUILD_DIR:-build-fuzz}
jobs=${C2G2_FUZZ_JOBS:-2}
if [[ ${1:-} == --smoke ]]; then
  limit=(-runs="${2:?--smoke needs a number of runs}" -seed=1)
  corpus=$build/smoke
  shift 2
else
  limit=(-max_total_time="${1:-60}")
  corpus=$build/corpus
  shift || true
fi

# Quiet when it works; the build's own output when it does not.
quiet() {
  local log
  log=$(mktemp)
  if ! "$@" >"$log" 2>&1; then
    tail -n 60 "$log" >&2
    echo "tools/fuzz.sh: '$*' failed" >&2
    rm -f "$log"
    return 1
  fi
  rm -f "$log"
}
if [[ ! -f $build/build.ninja ]]; then
  quiet env CC=clang CXX=clang++ cmake -S . -B "$build" -G Ninja -DC2G2_BUILD_FUZZERS=ON
fi
quiet nice -n 5 cmake --build "$build" --parallel "$(nproc)"
[[ $corpus == "$build/smoke" ]] && rm -rf "$corpus"
"$build/bin/c2g2-fuzz-seeds" . "$corpus"

# harness → dictionary and options of its own.
declare -A dict=(
  [model_pack_manifest]=model_pack [motion_json]=motion [seed_pose_pin]=motion [retarget_map]=retarget_map
  [speaker_profile]=speaker [training_recipe]=training_recipe [clip_dataset_index]=clip_dataset
  [joint_map]=joint_map [bvh]=bvh [gltf_character]=gltf [safetensors]=safetensors [clip_shard]=safetensors
  [npy]=npy [npz_smplx]=npy [viewer_session]=viewer [viewer_script]=viewer)
declare -A extra=()

if (($#)); then
  harnesses=("$@")
else
  harnesses=()
  for exe in "$build"/bin/fuzz_*; do harnesses+=("${exe##*/fuzz_}"); done
fi

run_one() {
  local h=$1 log=$build/logs/$1.log
  local args=("${limit[@]}" -timeout=10 -rss_limit_mb=2048 -detect_leaks=1 -print_final_stats=1
              -artifact_prefix="$build/artifacts/$h/" ${extra[$h]:-})
  [[ -n ${dict[$h]:-} ]] && args+=(-dict="fuzz/dict/${dict[$h]}.dict")
  rm -rf "$build/artifacts/$h"
  mkdir -p "$build/artifacts/$h" "$corpus/$h"
  set +e
  "$build/bin/fuzz_$h" "${args[@]}" "$corpus/$h" >"$log" 2>&1
  echo $? >"$build/logs/$h.status"
  set -e
}

# libvorbis (through libsndfile) leaks its info block on truncated Ogg files.
export LSAN_OPTIONS=suppressions=$PWD/fuzz/lsan.supp:print_suppressions=0
mkdir -p "$build/logs"
for h in "${harnesses[@]}"; do
  while (($(jobs -rp | wc -l) >= jobs)); do wait -n || true; done
  rm -f "$build/logs/$h.status"
  run_one "$h" &
done
wait

found=0
printf '%-20s %10s %7s %7s %7s %5s %5s %8s %6s\n' harness execs/s cov ft crashes leaks timeouts ooms status
for h in "${harnesses[@]}"; do
  log=$build/logs/$h.log
  stats=$(grep -E '^#[0-9]+' "$log" | tail -1)
  cov=$(sed -nE 's/.* cov: ([0-9]+).*/\1/p' <<<"$stats")
  ft=$(sed -nE 's/.* ft: ([0-9]+).*/\1/p' <<<"$stats")
  rate=$(sed -nE 's/^stat::average_exec_per_sec: *([0-9]+).*/\1/p' "$log" | tail -1)
  count() { find "$build/artifacts/$h" -name "$1-*" | wc -l; }
  crashes=$(count crash) leaks=$(count leak) timeouts=$(count timeout) ooms=$(count oom)
  status=$(cat "$build/logs/$h.status" 2>/dev/null || echo "?")
  printf '%-20s %10s %7s %7s %7s %5s %5s %8s %6s\n' "$h" "${rate:-?}" "${cov:-?}" "${ft:-?}" \
    "$crashes" "$leaks" "$timeouts" "$ooms" "$status"
  ((crashes + leaks + timeouts + ooms)) || [[ $status != 0 ]] && found=1
done
exit $found

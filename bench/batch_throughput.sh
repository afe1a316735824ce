#!/usr/bin/env bash
# Lines per minute of `c2g2 batch` with 1 and 2 workers: eight short
# espeak-ng lines onto the built-in mannequin (.glb), the shipped model.
# usage: bench/batch_throughput.sh [sampler (ddim)] [steps (50)] [build dir (build)]
set -euo pipefail
cd "$(dirname "$0")/.."
sampler=${1:-ddim} steps=${2:-50} build=${3:-build}
work=$(mktemp -d)
trap 'rm -rf "$work"' EXIT
sentences=("Watch out, they are coming." "I told you, the bridge is out."
           "Follow me, and keep your head down." "We rest here until dawn.")
for i in 0 1 2 3; do espeak-ng -w "$work/voice$i.wav" "${sentences[$i]}"; done
echo "speech,seed,sampler,steps,out" > "$work/lines.csv"
for i in $(seq 0 7); do echo "voice$((i % 4)).wav,$i,$sampler,$steps,line$i.glb" >> "$work/lines.csv"; done
for workers in 1 2; do
  "$build/bin/c2g2" batch -q --workers "$workers" --manifest "$work/lines.csv" --out "$work/out$workers" >/dev/null
  python3 - "$work/out$workers/batch_summary.json" "$workers" "$sampler" "$steps" <<'PY'
import json, sys
s = json.load(open(sys.argv[1]))
print(f"workers {sys.argv[2]} ({s['threads_per_worker']} threads each), {sys.argv[3]} {sys.argv[4]} steps: "
      f"{s['done']} lines in {s['seconds']:.2f} s = {60 * s['done'] / s['seconds']:.0f} lines per minute")
PY
done

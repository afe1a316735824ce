#!/usr/bin/env bash
# The SDK's sampler against the official Python sampler's computation
# (bench/python_reference.py), measured one after the other in one run on 2
# threads: first the same computation (bench_noise_predictor's BM_Window: the
# guided DDPM-500 and DDIM-50 loops around the noise predictor, the context
# given), then end to end (bench_generation: a DDPM-500 window and a DDIM-50
# window with the audio encoder and decoding, and 60 s of speech with
# DDIM-50), each in AVX-512 fp32, AVX-512 bf16 and AVX2 fp32 (best of 3).
# Prints a line per row, the DDPM-500 rows with their speed-up over the
# Python window.
# usage: bench/against_python.sh [build dir (build)]; PYTHON: a python3 with
#        PyTorch (default /usr/bin/python3, Debian's python3-torch)
set -euo pipefail
cd "$(dirname "$0")/.."
build=${1:-build} python=${PYTHON:-/usr/bin/python3}
work=$(mktemp -d)
trap 'rm -rf "$work"' EXIT
lscpu | sed -n 's/^Model name: *//p'
"$python" bench/python_reference.py --threads 2 --json "$work/python.json"
# engine 1: the hand kernels in fp32, 3: bf16; isa 2: AVX-512, 1: AVX2.
loops='BM_Window/engine:(1/threads:2/isa:[12]|3/threads:2/isa:2)/ddpm:(500|0)'
"$build/bench/bench_noise_predictor" --benchmark_filter="$loops" --benchmark_repetitions=3 \
  --benchmark_format=json --benchmark_out="$work/loops.json" --benchmark_out_format=json >/dev/null
rows='BM_Window_DDPM500_Guided/threads:2/fast:1/|BM_Window_DDIM50_Guided/threads:2/fast:1/|BM_Speech60s_DDIM50'
"$build/bench/bench_generation" --benchmark_filter="$rows" --benchmark_repetitions=3 \
  --benchmark_format=json --benchmark_out="$work/sdk.json" --benchmark_out_format=json >/dev/null
"$python" - "$work/python.json" "$work/loops.json" "$work/sdk.json" <<'PY'
import json, sys
python = json.load(open(sys.argv[1]))
window = python["ddpm500_window_s"]
print(f"python reference: DDPM-500 window {window:.2f} s, guided step {python['guided_step_ms']:.2f} ms")
for path in sys.argv[2:]:
    best = {}
    for b in json.load(open(path))["benchmarks"]:
        if b.get("run_type") != "iteration":
            continue
        key = (b["run_name"], b.get("label", ""))
        best[key] = min(best.get(key, float("inf")), b["real_time"] * {"ms": 1e-3, "us": 1e-6, "ns": 1e-9, "s": 1}[b["time_unit"]])
    for (name, label), seconds in best.items():
        if "DDPM500" in name or "ddpm:500" in name:
            print(f"{name} ({label}): {seconds:.2f} s, {window / seconds:.2f}x the python reference")
        else:
            print(f"{name} ({label}): {seconds * 1000:.0f} ms")
PY

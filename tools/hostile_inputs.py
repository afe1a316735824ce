#!/usr/bin/env python3
"""Feeds the command-line tools hostile inputs and tabulates how they fail.

For every kind of input the tools read, a valid file is made with the tools
themselves, then damaged in the ways a hostile user would: empty, truncated,
random bytes, bit flips, absurd size fields, NaN/Inf and huge numbers, wrong
JSON types, deep nesting, a directory or a device instead of a file, a missing
file. Each damaged input runs the command that reads it with an output whose
previous version must survive. A case is counted as

  crash    the process died of a signal
  hang     it ran past the timeout
  unclear  it failed without naming the input file in its message
  partial  it failed but left a new file, or changed the existing output

A run that succeeds is fine (a bit flip in a name is still a valid file), as
long as it wrote its output completely. Prints a Markdown table; exits 1 when
any case crashed, hung, was unclear or left a partial file.

  tools/hostile_inputs.py [--build build] [--cases-per-kind 40] [--kinds a,b]
"""
import argparse
import concurrent.futures
import json
import math
import os
import random
import shutil
import struct
import subprocess
import sys
import tempfile
import wave
from pathlib import Path

ROOT = Path(__file__).resolve().parent.parent
TIMEOUT_S = 60
DEEP = 100000  # brackets of nesting: 0.2 MB


def run(cmd, timeout=TIMEOUT_S, env=None):
    try:
        p = subprocess.run(cmd, capture_output=True, timeout=timeout, env=env)
        return p.returncode, (p.stdout + p.stderr).decode(errors="replace")
    except subprocess.TimeoutExpired:
        return None, "timeout"


# ------------------------------------------------------------------ damage

def binary_damage(data, rng, count):
    """(name, bytes) pairs: generic damage of any file."""
    out = [("empty", b""), ("one byte", data[:1]), ("header only", data[:16]),
           ("half", data[: len(data) // 2]), ("last byte cut", data[:-1]),
           ("random bytes", bytes(rng.getrandbits(8) for _ in range(min(len(data), 4096)))),
           ("doubled", data + data)]
    for i in range(4, min(len(data), 64) - 4, 4):  # absurd size/count fields in headers
        out.append((f"0xffffffff at {i}", data[:i] + b"\xff\xff\xff\xff" + data[i + 4:]))
    while len(out) < count:
        flipped = bytearray(data)
        for _ in range(rng.randint(1, 8)):
            at = rng.randrange(len(flipped))
            flipped[at] ^= 1 << rng.randrange(8)
        out.append((f"bit flips #{len(out)}", bytes(flipped)))
    return out[:count]


def json_damage(text, rng, count):
    """Damage that keeps the file JSON-shaped, plus the binary kinds."""
    doc = json.loads(text)
    out = [("deep nesting", ("[" * DEEP + "]" * DEEP).encode()),
           ("deep nesting inside", json.dumps({**doc, "extras": 0}).replace('"extras": 0', '"extras": ' + "[" * DEEP + "]" * DEEP).encode()),
           ("array for object", b"[]"), ("number for object", b"42"), ("null", b"null"),
           ("huge string", json.dumps({**doc, "name": "x" * (8 << 20)}).encode()),
           ("truncated JSON", text[: len(text) * 2 // 3].encode())]
    # Each leaf once replaced by a hostile value of another type or range.
    leaves = []

    def walk(node, path):
        if isinstance(node, dict):
            for k, v in node.items():
                walk(v, path + [k])
        elif isinstance(node, list):
            for i, v in enumerate(node[:4]):
                walk(v, path + [i])
        else:
            leaves.append(path)
    walk(doc, [])
    rng.shuffle(leaves)
    hostile = ["NaN", "Infinity", "-Infinity", "1e39", "-1e308", "1e400", '"text"', "[]", "{}", "null", "-1",
               "18446744073709551617", "true"]
    for path in leaves:
        if len(out) >= count * 2 // 3:
            break
        value = rng.choice(hostile)
        marker = "\u0000HOSTILE\u0000"
        patched = json.loads(text)
        node = patched
        for key in path[:-1]:
            node = node[key]
        node[path[-1]] = marker
        out.append((f"{'/'.join(map(str, path))} = {value}", json.dumps(patched).replace(json.dumps(marker), value).encode()))
    return (out + binary_damage(text.encode(), rng, count))[:count]


# ------------------------------------------------------------------ kinds

class Kind:
    """One input kind: how to make a valid file and the command that reads it."""

    def __init__(self, name, suffix, make, command, text, prepare=lambda: None):
        self.name, self.suffix, self.make, self.command, self.text = name, suffix, make, command, text
        self.prepare = prepare  # makes what the command needs besides the input, once


def make_kinds(c2g2, viewer, work):
    fixtures = work / "fixtures"
    fixtures.mkdir()
    model = ROOT / "models" / "default"
    fast = ["--sampler", "ddim", "--steps", "2", "--threads", "1", "--quiet"]

    def generated(name):
        path = fixtures / name
        if not path.exists():
            code, out = run([c2g2, "generate", "--text", "Hello there.", "--out", str(path), *fast], timeout=300)
            if code != 0:
                sys.exit(f"cannot make {path}: {out}")
        return path

    def unit_json():
        return generated("take.json").read_bytes()

    def c2m():
        return generated("take.c2m").read_bytes()

    def speaker():  # the first pose of a take at 0.2 m a bone
        take = json.loads(unit_json())
        return json.dumps({"format": "c2g2-speaker", "format_version": 1, "name": "hostile", "skeleton": take["skeleton"],
                           "bone_vectors": [[0.2 * x for x in v] for v in take["dirs"][0]]}, indent=1).encode()

    def glb():
        return generated("mannequin.glb").read_bytes()

    def gltf():
        return generated("mannequin.gltf").read_bytes()

    def wav():
        path = fixtures / "speech.wav"
        if not path.exists():  # two seconds of voiced, syllable-paced tone: enough for the encoder
            rate = 16000
            samples = [0.3 * math.sin(2 * math.pi * 4 * t / rate) ** 2 *
                       sum(math.sin(2 * math.pi * 140 * h * t / rate) / h for h in range(1, 6)) for t in range(2 * rate)]
            with wave.open(str(path), "wb") as w:
                w.setnchannels(1)
                w.setsampwidth(2)
                w.setframerate(rate)
                w.writeframes(b"".join(struct.pack("<h", int(32767 * max(-1, min(1, x)))) for x in samples))
        return path.read_bytes()

    def pack_file(name):
        return lambda: (model / name).read_bytes()

    def retarget_map():
        # The mixamo preset renamed to the mannequin's joints (the humanoid bone names themselves).
        preset = json.loads((ROOT / "assets_schema" / "retarget_maps" / "mixamo.json").read_text())
        preset.update(name="mannequin", naming={"convention": "vrm", "prefix": ""},
                      bones={bone: bone for bone in preset["bones"]})
        return json.dumps(preset, indent=1).encode()

    def recipe():  # the shipped VQ-VAE recipe at a batch the two-take dataset can fill
        recipe = json.loads((ROOT / "recipes" / "default" / "vqvae.json").read_text())
        recipe.update(batch_size=2, steps=2)
        return json.dumps(recipe, indent=1).encode()

    def dataset():
        path = fixtures / "dataset"
        if not path.exists():
            code, out = run([c2g2, "corpus", "--out", str(path), "--speakers", "1", "--takes", "2", "--min-sentences",
                             "1", "--max-sentences", "1", "--quiet"], timeout=600)
            if code != 0:
                sys.exit(f"cannot make {path}: {out}")
        return path

    def script():
        return json.dumps({"format": "c2g2-viewer-script", "format_version": 1,
                           "actions": [{"action": "playhead", "frame": 0}]}).encode()

    def with_pack(replaced):
        """A copy of the shipped pack with one file replaced by `path`."""
        def build(path, case_dir):
            pack = case_dir / "pack"
            pack.mkdir()
            for f in ("manifest.json", "weights.safetensors"):
                target = pack / f
                if f == replaced:
                    if path.is_dir():
                        target.mkdir()
                    elif path.exists():
                        shutil.copyfile(path, target) if path.is_file() else target.symlink_to(path)
                else:
                    target.symlink_to(model / f)
            return ["generate", "--model", str(pack), "--text", "Hi.", *fast], "pack"
        return build

    gen = lambda *extra: (lambda path, case_dir: (["generate", "--text", "Hi.", *fast, *[
        e.replace("{}", str(path)) for e in extra]], "output"))
    ret = lambda *extra: (lambda path, case_dir: (["retarget", *[
        e.replace("{}", str(path)).replace("{take}", str(fixtures / "take.json")) for e in extra]], "output"))

    kinds = [
        Kind("model manifest", "manifest.json", pack_file("manifest.json"), with_pack("manifest.json"), True),
        Kind("model weights", "weights.safetensors", pack_file("weights.safetensors"), with_pack("weights.safetensors"), False),
        Kind("speech audio (WAV)", ".wav", wav, lambda p, d: (["generate", "--audio", str(p), *fast], "output"), False),
        Kind("motion JSON", ".json", unit_json, ret("--motion", "{}"), True),
        Kind("motion .c2m", ".c2m", c2m, ret("--motion", "{}"), False),
        Kind("character .glb", ".glb", glb, ret("--motion", "{take}", "--character", "{}"), False, prepare=unit_json),
        Kind("character .gltf", ".gltf", gltf, ret("--motion", "{take}", "--character", "{}"), True, prepare=unit_json),
        Kind("retarget map", ".json", retarget_map, ret("--motion", "{take}", "--map", "{}"), True, prepare=unit_json),
        Kind("speaker profile", ".json", speaker, gen("--real-length", "--reference", "{}"), True),
        Kind("seed poses", ".json", unit_json, gen("--seed-poses", "{}"), True),
        Kind("pin pose", ".json", unit_json, gen("--pin", "10:{}"), True),
        Kind("training recipe", ".json", recipe,
             lambda p, d: (["train", "vqvae", "--data", str(dataset()), "--recipe", str(p), "--stop-after", "1",
                            "--threads", "1", "--quiet"], "train"), True, prepare=dataset),
        Kind("viewer script", ".json", script, lambda p, d: ([viewer, "--headless", "--script", str(p)], "viewer"), True),
    ]
    return kinds


def special_cases():
    """Inputs that are not files: a directory, a device, a missing file."""
    return [("directory", lambda p: p.mkdir()), ("/dev/zero", lambda p: p.symlink_to("/dev/zero")),
            ("missing", lambda p: None)]


def run_case(c2g2, kind, label, data, work, index):
    case_dir = work / f"case{index}"
    case_dir.mkdir()
    path = case_dir / ("input" + kind.suffix if kind.suffix.startswith(".") else kind.suffix)
    if isinstance(data, bytes):
        path.write_bytes(data)
    else:
        data(path)
    args, role = kind.command(path, case_dir)
    out_dir = case_dir / "out"
    out_dir.mkdir()
    if role == "viewer":
        cmd = args + ["--out", str(out_dir)]
        existing = None
    elif role == "train":
        cmd = [c2g2] + args + ["--out", str(out_dir / "trained")]
        existing = None
    else:
        suffix = ".glb" if args[0] == "retarget" else ".json"
        existing = out_dir / ("previous" + suffix)
        existing.write_bytes(b"previous output\n")
        cmd = [c2g2] + args + ["--out", str(existing)]
    before = sorted(os.listdir(out_dir))
    code, message = run(cmd)
    verdict = "ok"
    if code is None:
        verdict = "hang"
    elif code < 0 or code >= 128:
        verdict = "crash"
    elif code != 0:
        named = str(path) in message or path.name in message
        left = sorted(os.listdir(out_dir)) != before or (existing and existing.read_bytes() != b"previous output\n")
        verdict = "partial" if left else ("unclear" if not named else "refused")
    shutil.rmtree(case_dir, ignore_errors=True)
    return kind.name, label, verdict, code, message.strip().splitlines()[-1:] if message.strip() else []


def main():
    ap = argparse.ArgumentParser(description=__doc__.split("\n")[0])
    ap.add_argument("--build", default=str(ROOT / "build"))
    ap.add_argument("--cases-per-kind", type=int, default=40)
    ap.add_argument("--kinds", default="", help="comma-separated substrings of kind names")
    ap.add_argument("--jobs", type=int, default=2)
    ap.add_argument("--seed", type=int, default=24)
    args = ap.parse_args()
    c2g2 = str(Path(args.build) / "bin" / "c2g2")
    viewer = str(Path(args.build) / "bin" / "c2g2-viewer")
    rng = random.Random(args.seed)
    work = Path(tempfile.mkdtemp(prefix="c2g2_hostile_"))
    try:
        kinds = make_kinds(c2g2, viewer, work)
        if args.kinds:
            kinds = [k for k in kinds if any(s in k.name for s in args.kinds.split(","))]
        for kind in kinds:  # every fixture before any case runs: the cases run in parallel
            kind.make()
            kind.prepare()
        cases = []
        for kind in kinds:
            valid = kind.make()
            damaged = (json_damage(valid.decode(), rng, args.cases_per_kind) if kind.text
                       else binary_damage(valid, rng, args.cases_per_kind))
            cases += [(kind, label, data) for label, data in damaged]
            cases += [(kind, label, make) for label, make in special_cases()]
        results = []
        with concurrent.futures.ThreadPoolExecutor(args.jobs) as pool:
            futures = [pool.submit(run_case, c2g2, k, label, data, work, i) for i, (k, label, data) in enumerate(cases)]
            for f in futures:
                results.append(f.result())
    finally:
        shutil.rmtree(work, ignore_errors=True)

    bad = [r for r in results if r[2] not in ("ok", "refused")]
    print("| input kind | cases | refused | accepted | crashes | hangs | unclear messages | partial files |")
    print("|---|---|---|---|---|---|---|---|")
    for kind in dict.fromkeys(r[0] for r in results):
        rows = [r for r in results if r[0] == kind]
        n = lambda v: sum(1 for r in rows if r[2] == v)
        print(f"| {kind} | {len(rows)} | {n('refused')} | {n('ok')} | {n('crash')} | {n('hang')} | {n('unclear')} | {n('partial')} |")
    n = lambda v: sum(1 for r in results if r[2] == v)
    print(f"| **all** | {len(results)} | {n('refused')} | {n('ok')} | {n('crash')} | {n('hang')} | {n('unclear')} | {n('partial')} |")
    for kind, label, verdict, code, last in bad:
        print(f"\n{verdict}: {kind}, {label} (exit {code}): {' '.join(last)[:300]}")
    return 1 if bad else 0


if __name__ == "__main__":
    sys.exit(main())

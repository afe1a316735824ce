#!/usr/bin/python3
"""Tests of tools/convert/convert_ted_lmdb.py on small caches written here in
the official derived-cache layout (reference spec §2.5). The converted files
are read back with a safetensors reader of this test's own."""

import io
import json
import os
import pickle
import struct
import subprocess
import sys
import tempfile
import unittest

try:
    import lmdb
    import numpy as np
except ImportError as missing:
    print(f"skipped: {missing.name} is not installed (apt install python3-lmdb python3-numpy)")
    sys.exit(77)

HERE = os.path.dirname(os.path.abspath(__file__))
TOOL = os.path.join(HERE, "..", "..", "tools", "convert", "convert_ted_lmdb.py")
sys.path.insert(0, os.path.dirname(TOOL))
import convert_ted_lmdb as tool  # noqa: E402

PAIRS = tool.SKELETONS[43][1]
RNG = np.random.default_rng(7)
MEAN = RNG.uniform(-0.5, 0.5, size=(42, 3))  # any constant: the tool must recover it


def window(vid, start, audio_len=36267, mean=MEAN, frames=42):
    poses = RNG.normal(size=(frames, 43, 3))
    real = poses[:, [c for _, c in PAIRS]] - poses[:, [p for p, _ in PAIRS]]
    dir_vec = real / np.linalg.norm(real, axis=-1, keepdims=True) - mean
    audio = RNG.uniform(-1, 1, size=audio_len).astype(np.float32)
    aux = {"vid": vid, "start_frame_no": start, "end_frame_no": start + 42, "start_time": np.float64(start / 15),
           "end_time": (start + 42) / 15, "is_correct_motion": True, "filtering_message": "PASS"}
    return [[["hello", 0.1, 0.4], ["world", 0.5, 0.9]], poses, dir_vec, audio, audio[:10], aux]


def write_lmdb(path, items, raw=None):
    env = lmdb.open(path, map_size=1 << 28)
    with env.begin(write=True) as txn:
        for i, item in enumerate(items):
            txn.put(f"{i:010d}".encode(), pickle.dumps(item))
        for key, value in (raw or {}).items():
            txn.put(key, value)
    env.close()


def read_safetensors(path):
    with open(path, "rb") as f:
        data = f.read()
    (n,) = struct.unpack("<Q", data[:8])
    header = json.loads(data[8:8 + n])
    meta = header.pop("__metadata__")
    dtypes = {"F32": "<f4", "I64": "<i8"}
    tensors = {}
    for name, t in header.items():
        b, e = t["data_offsets"]
        tensors[name] = np.frombuffer(data[8 + n + b:8 + n + e], dtype=dtypes[t["dtype"]]).reshape(t["shape"])
    return tensors, meta


def run_tool(*args):
    return subprocess.run([sys.executable, TOOL, *args], capture_output=True, text=True)


class ConvertTedLmdbTest(unittest.TestCase):
    def setUp(self):
        self.tmp = tempfile.TemporaryDirectory()
        self.dir = self.tmp.name

    def tearDown(self):
        self.tmp.cleanup()

    def path(self, name):
        return os.path.join(self.dir, name)

    def test_converts_splits_into_the_dataset_format(self):
        train = [window("vidA", 0), window("vidA", 10, audio_len=30000), window("vidB", 5)]
        val = [window("vidC", 20, audio_len=44800)]
        write_lmdb(self.path("train_cache"), train)
        write_lmdb(self.path("val_cache"), val)
        out = self.path("ds")
        r = run_tool("--split", f"train={self.path('train_cache')}", "--split", f"val={self.path('val_cache')}",
                     "--out", out, "--clips-per-shard", "2")
        self.assertEqual(r.returncode, 0, r.stderr)

        with open(os.path.join(out, "dataset.json")) as f:
            doc = json.load(f)
        self.assertEqual(doc["format"], "c2g2-clip-dataset")
        self.assertEqual(doc["skeleton"], "ted_expressive")
        self.assertEqual((doc["clip_count"], doc["splits"]), (4, {"train": 3, "val": 1}))
        self.assertEqual([s["name"] for s in doc["speakers"]], ["vidA", "vidB", "vidC"])
        self.assertEqual([(s["file"], s["split"], s["clips"]) for s in doc["shards"]],
                         [("clips-00000.safetensors", "train", 2), ("clips-00001.safetensors", "train", 1),
                          ("clips-00002.safetensors", "val", 1)])
        np.testing.assert_allclose(np.array(doc["mean_dir_vec"]["values"]), MEAN.reshape(-1), atol=1e-12)

        expected = train + val
        clip = 0
        for shard in doc["shards"]:
            t, meta = read_safetensors(os.path.join(out, shard["file"]))
            self.assertEqual(meta, {"format": "c2g2-clip-dataset-shard", "split": shard["split"]})
            n = shard["clips"]
            self.assertEqual(t["dir_vec"].shape, (n, 34, 126))
            self.assertEqual(t["real"].shape, (n, 34, 126))
            self.assertEqual(t["audio"].shape, (n, 36267))
            for i in range(n):
                _, poses, dir_vec, audio, _, aux = expected[clip]
                real = poses[:34, [c for _, c in PAIRS]] - poses[:34, [p for p, _ in PAIRS]]
                np.testing.assert_array_equal(t["real"][i], real.reshape(34, 126).astype(np.float32))
                np.testing.assert_array_equal(t["dir_vec"][i], dir_vec[:34].reshape(34, 126).astype(np.float32))
                fitted = np.pad(audio, (0, max(0, 36267 - audio.size)), mode="symmetric")[:36267]
                np.testing.assert_array_equal(t["audio"][i], fitted)
                names = [s["name"] for s in doc["speakers"]]
                self.assertEqual(names[t["speaker"][i]], aux["vid"])
                self.assertEqual(doc["sources"][t["source"][i]], aux["vid"])
                self.assertEqual(t["start_frame"][i], aux["start_frame_no"])
                clip += 1
        self.assertEqual(clip, 4)
        # Short audio was mirrored: sample 30000 repeats sample 29999.
        t, _ = read_safetensors(os.path.join(out, "clips-00000.safetensors"))
        self.assertEqual(t["audio"][1][30000], t["audio"][1][29999])
        self.assertEqual(t["audio"][1][30001], t["audio"][1][29998])

    def test_refuses_pickles_that_call_anything(self):
        class Evil:
            def __reduce__(self):
                return (os.system, ("echo pwned > " + os.path.join(self_dir, "pwned"),))
        self_dir = self.dir
        write_lmdb(self.path("evil"), [], raw={b"0000000000": pickle.dumps([Evil()] * 6)})
        r = run_tool("--split", f"train={self.path('evil')}", "--out", self.path("ds"))
        self.assertEqual(r.returncode, 2)
        self.assertIn("refusing to load", r.stderr)
        self.assertIn("entry 0000000000", r.stderr)
        self.assertFalse(os.path.exists(os.path.join(self.dir, "pwned")))

    def test_refuses_inconsistent_caches(self):
        cases = {
            "two means": [window("v", 0), window("v", 10, mean=MEAN + 0.01)],
            "bad dir_vec": [window("v", 0)[:2] + [np.zeros((42, 41, 3))] + window("v", 0)[3:]],
            "short poses": [window("v", 0, frames=20)],
            "nan": [window("v", 0)[:3] + [np.full(36267, np.nan)] + window("v", 0)[4:]],
        }
        for name, items in cases.items():
            with self.subTest(name):
                cache = self.path(name.replace(" ", "_"))
                write_lmdb(cache, items)
                out = self.path("out_" + name.replace(" ", "_"))
                r = run_tool("--split", f"train={cache}", "--out", out)
                self.assertEqual(r.returncode, 2, name)
                self.assertIn(cache, r.stderr)
                self.assertFalse(os.path.exists(os.path.join(out, "dataset.json")))

    def test_refuses_bad_keys_and_non_empty_output(self):
        write_lmdb(self.path("keys"), [], raw={b"clip-1": pickle.dumps(window("v", 0))})
        r = run_tool("--split", f"train={self.path('keys')}", "--out", self.path("ds"))
        self.assertEqual(r.returncode, 2)
        self.assertIn("10-digit", r.stderr)
        os.makedirs(self.path("full"))
        open(os.path.join(self.path("full"), "x"), "w").close()
        write_lmdb(self.path("ok"), [window("v", 0)])
        r = run_tool("--split", f"train={self.path('ok')}", "--out", self.path("full"))
        self.assertEqual(r.returncode, 2)
        self.assertIn("not empty", r.stderr)


if __name__ == "__main__":
    unittest.main()

#!/usr/bin/python3
"""Convert the official TED derived-cache LMDBs into a C2G2 clip dataset.

The input is the cache the official preprocessing writes (reference spec §2.5,
directories like `train_cache_mel_audio_combine`): one entry per 42-frame
window, key a 10-digit index, value a pickled list
[words, poses (42, J, 3), normalized_dir_vec (42, J-1, 3), audio, spectrogram, aux].
The output is the format of docs/formats/clip_dataset.md: dataset.json plus
clips-NNNNN.safetensors shards, one split per --split argument.

Per window: the first 34 frames of normalized_dir_vec (the official model input)
and of the real-length vectors child - parent of the poses (spec §2.6); the
audio cropped to 36 267 samples, or mirror-padded when shorter (the dataset
item's rule); speaker and source the video id of aux; start frame aux's
start_frame_no. The mean_dir_vec the cache subtracted is recovered from it
(unit vectors of the poses minus normalized_dir_vec) and checked on every
window, so a cache built with another mean, or damaged, is refused.

Pickles are read by an unpickler that only builds numpy arrays and plain
Python values; anything else in a cache is refused, never executed.

Needs /usr/bin/python3 with numpy and lmdb (Debian: python3-numpy python3-lmdb).
Exit status: 0 success, 2 bad input or output problem.
"""

import argparse
import io
import json
import os
import pickle
import re
import struct
import sys

try:
    import lmdb
    import numpy as np
except ImportError as missing:
    print(f"error: {missing.name} is not installed for {sys.executable}; this tool needs numpy and lmdb "
          f"(Debian: apt install python3-numpy python3-lmdb, then run it with /usr/bin/python3)", file=sys.stderr)
    sys.exit(2)

CLIP_FRAMES = 34
AUDIO_SAMPLES = 36267  # round(34/15 * 16000)
MEAN_TOLERANCE = 1e-4  # float32 rounding of caches built in float64 stays far below this

# Bone pairs (parent, child) in direction-vector order, by joint count
# (sdk/runtime/motion/ted_*_tables.cpp hold the same tables).
SKELETONS = {
    43: ("ted_expressive", [
        (0, 1), (1, 2), (1, 3), (2, 4), (4, 6), (6, 8), (8, 9), (9, 10), (6, 11), (11, 12), (12, 13), (6, 14),
        (14, 15), (15, 16), (6, 17), (17, 18), (18, 19), (6, 20), (20, 21), (21, 22), (3, 5), (5, 7), (7, 23),
        (23, 24), (24, 25), (7, 26), (26, 27), (27, 28), (7, 29), (29, 30), (30, 31), (7, 32), (32, 33), (33, 34),
        (7, 35), (35, 36), (36, 37), (1, 38), (38, 39), (38, 40), (39, 41), (40, 42)]),
    10: ("ted_gesture", [(0, 1), (1, 2), (2, 3), (1, 4), (4, 5), (5, 6), (1, 7), (7, 8), (8, 9)]),
}

SPLIT_NAME = re.compile(r"[a-z0-9_]{1,32}")


class ConversionError(Exception):
    pass


class NumpyOnlyUnpickler(pickle.Unpickler):
    """Builds numpy arrays, scalars and plain Python values; refuses any other global."""

    ALLOWED = {
        ("numpy.core.multiarray", "_reconstruct"), ("numpy._core.multiarray", "_reconstruct"),
        ("numpy.core.multiarray", "scalar"), ("numpy._core.multiarray", "scalar"),
        ("numpy", "ndarray"), ("numpy", "dtype"),
    }

    def find_class(self, module, name):
        if (module, name) in self.ALLOWED:
            return super().find_class(module, name)
        raise pickle.UnpicklingError(f"refusing to load {module}.{name}")


def mirror_fit(audio, length):
    """Crop to `length`, or extend as numpy.pad(mode='symmetric')."""
    if audio.size >= length:
        return audio[:length]
    return np.pad(audio, (0, length - audio.size), mode="symmetric")


def unit(vectors):
    return vectors / np.linalg.norm(vectors, axis=-1, keepdims=True)


class Window:
    def __init__(self, label, value):
        try:
            item = NumpyOnlyUnpickler(io.BytesIO(value)).load()
        except Exception as e:  # any unpickling failure is a damaged or hostile entry
            raise ConversionError(f"{label}: cannot unpickle ({e})")
        if not isinstance(item, (list, tuple)) or len(item) != 6:
            raise ConversionError(f"{label}: expected a 6-item list [words, poses, dir_vec, audio, spectrogram, aux]")
        _, poses, dir_vec, audio, _, aux = item
        poses = np.asarray(poses, dtype=np.float64)
        if poses.ndim != 3 or poses.shape[0] < CLIP_FRAMES or poses.shape[2] != 3 or poses.shape[1] not in SKELETONS:
            raise ConversionError(f"{label}: poses have shape {poses.shape}, expected (42, 43 or 10, 3)")
        self.skeleton, pairs = SKELETONS[poses.shape[1]]
        parents, children = zip(*pairs)
        dir_vec = np.asarray(dir_vec, dtype=np.float64)
        if dir_vec.shape != (poses.shape[0], len(pairs), 3):
            raise ConversionError(f"{label}: normalized_dir_vec has shape {dir_vec.shape}, "
                                  f"expected {(poses.shape[0], len(pairs), 3)}")
        audio = np.asarray(audio, dtype=np.float64).reshape(-1)
        if audio.size == 0:
            raise ConversionError(f"{label}: audio is empty")
        if not isinstance(aux, dict) or not isinstance(aux.get("vid"), str) or not aux["vid"]:
            raise ConversionError(f"{label}: aux has no video id 'vid'")
        real = poses[:, children] - poses[:, parents]
        for name, array in (("poses", poses), ("normalized_dir_vec", dir_vec), ("audio", audio)):
            if not np.all(np.isfinite(array)):
                raise ConversionError(f"{label}: {name} holds a NaN or infinite value")
        # What the cache subtracted, frame by frame; it must be one constant.
        means = unit(real) - dir_vec
        self.mean = means.mean(axis=0)
        if np.abs(means - self.mean).max() > MEAN_TOLERANCE:
            raise ConversionError(f"{label}: normalized_dir_vec is not the unit vectors of the poses minus one mean")
        self.real = real[:CLIP_FRAMES].reshape(CLIP_FRAMES, -1).astype(np.float32)
        self.dir_vec = dir_vec[:CLIP_FRAMES].reshape(CLIP_FRAMES, -1).astype(np.float32)
        self.audio = mirror_fit(audio, AUDIO_SAMPLES).astype(np.float32)
        self.vid = aux["vid"]
        self.start_frame = int(aux.get("start_frame_no", 0))
        if self.start_frame < 0:
            raise ConversionError(f"{label}: start_frame_no {self.start_frame} is negative")


def encode_safetensors(tensors, metadata):
    header, blobs, offset = {"__metadata__": metadata}, [], 0
    for name, array in tensors:
        data = np.ascontiguousarray(array).astype(array.dtype.newbyteorder("<"), copy=False).tobytes()
        dtype = {np.dtype(np.float32): "F32", np.dtype(np.int64): "I64"}[array.dtype]
        header[name] = {"dtype": dtype, "shape": list(array.shape), "data_offsets": [offset, offset + len(data)]}
        blobs.append(data)
        offset += len(data)
    text = json.dumps(header, separators=(",", ":")).encode()
    text += b" " * (-len(text) % 8)  # the data section starts 8-byte aligned
    return struct.pack("<Q", len(text)) + text + b"".join(blobs)


def write_atomic(path, data):
    tmp = path + ".tmp"
    with open(tmp, "wb") as f:
        f.write(data)
        f.flush()
        os.fsync(f.fileno())
    os.replace(tmp, path)


class DatasetWriter:
    def __init__(self, out_dir, clips_per_shard):
        if os.path.exists(out_dir) and os.listdir(out_dir):
            raise ConversionError(f"{out_dir}: the output directory exists and is not empty")
        os.makedirs(out_dir, exist_ok=True)
        self.out_dir, self.clips_per_shard = out_dir, clips_per_shard
        self.speakers, self.sources, self.shards = [], [], []
        self.skeleton, self.mean, self.pending = None, None, []

    def add(self, split, label, window):
        if self.skeleton is None:
            self.skeleton, self.mean = window.skeleton, window.mean
        if window.skeleton != self.skeleton:
            raise ConversionError(f"{label}: skeleton {window.skeleton} differs from the first window's {self.skeleton}")
        if np.abs(window.mean - self.mean).max() > MEAN_TOLERANCE:
            raise ConversionError(f"{label}: built with another mean_dir_vec than the first window")
        for names, name in ((self.speakers, window.vid), (self.sources, window.vid)):
            if name not in names:
                names.append(name)
        self.pending.append(window)
        if len(self.pending) == self.clips_per_shard:
            self.flush(split)

    def flush(self, split):
        if not self.pending:
            return
        name = f"clips-{len(self.shards):05d}.safetensors"
        w = self.pending
        tensors = [
            ("dir_vec", np.stack([c.dir_vec for c in w])),
            ("real", np.stack([c.real for c in w])),
            ("audio", np.stack([c.audio for c in w])),
            ("speaker", np.array([self.speakers.index(c.vid) for c in w], dtype=np.int64)),
            ("source", np.array([self.sources.index(c.vid) for c in w], dtype=np.int64)),
            ("start_frame", np.array([c.start_frame for c in w], dtype=np.int64)),
        ]
        write_atomic(os.path.join(self.out_dir, name),
                     encode_safetensors(tensors, {"format": "c2g2-clip-dataset-shard", "split": split}))
        self.shards.append({"file": name, "split": split, "clips": len(w)})
        self.pending = []

    def finish(self, provenance):
        if self.skeleton is None:
            raise ConversionError("the caches hold no windows")
        splits = {}
        for s in self.shards:
            splits[s["split"]] = splits.get(s["split"], 0) + s["clips"]
        doc = {
            "format": "c2g2-clip-dataset", "version": 1, "skeleton": self.skeleton, "fps": 15,
            "clip_frames": CLIP_FRAMES, "dir_vec_width": int(self.mean.size), "audio_sample_rate": 16000,
            "audio_samples": AUDIO_SAMPLES,
            # Recovered from the cache, so "official" for the official caches.
            "mean_dir_vec": {"source": "official", "values": [float(v) for v in self.mean.reshape(-1)]},
            "clip_count": sum(splits.values()), "splits": splits,
            "speakers": [{"id": i, "name": n} for i, n in enumerate(self.speakers)],
            "sources": self.sources, "shards": self.shards, "provenance": provenance,
        }
        write_atomic(os.path.join(self.out_dir, "dataset.json"), (json.dumps(doc, indent=1) + "\n").encode())
        return doc


def convert(splits, out_dir, clips_per_shard):
    writer = DatasetWriter(out_dir, clips_per_shard)
    for split, path in splits:
        if not os.path.isdir(path):
            raise ConversionError(f"{path}: not an LMDB directory")
        env = lmdb.open(path, readonly=True, lock=False, subdir=True)
        try:
            with env.begin() as txn:
                for key, value in txn.cursor():
                    label = f"{path}: entry {key.decode(errors='replace')}"
                    if not re.fullmatch(rb"[0-9]{10}", key):
                        raise ConversionError(f"{label}: key is not a 10-digit index")
                    writer.add(split, label, Window(label, value))
        finally:
            env.close()
        writer.flush(split)
    return writer.finish({"tool": "tools/convert/convert_ted_lmdb.py",
                          "inputs": {split: os.path.abspath(p) for split, p in splits}})


def parse_split(text):
    name, sep, path = text.partition("=")
    if not sep or not SPLIT_NAME.fullmatch(name) or not path:
        raise argparse.ArgumentTypeError(f"expected NAME=LMDB_DIR with NAME in [a-z0-9_]{{1,32}}, got '{text}'")
    return name, path


def main(argv=None):
    parser = argparse.ArgumentParser(description=__doc__.split("\n\n")[0])
    parser.add_argument("--split", action="append", type=parse_split, required=True, metavar="NAME=LMDB_DIR",
                        help="a derived-cache LMDB and the split it becomes (repeatable)")
    parser.add_argument("--out", required=True, help="output dataset directory (absent or empty)")
    parser.add_argument("--clips-per-shard", type=int, default=512)
    args = parser.parse_args(argv)
    if args.clips_per_shard < 1:
        parser.error("--clips-per-shard must be positive")
    if len({name for name, _ in args.split}) != len(args.split):
        parser.error("each split name may appear once")
    try:
        doc = convert(args.split, args.out, args.clips_per_shard)
    except (ConversionError, lmdb.Error, OSError) as e:
        print(f"error: {e}", file=sys.stderr)
        return 2
    print(f"{args.out}: {doc['clip_count']} clips, splits {doc['splits']}, {len(doc['speakers'])} speakers")
    return 0


if __name__ == "__main__":
    sys.exit(main())

#!/usr/bin/python3
"""Tests of tools/convert/convert_official_checkpoint.py.

Builds checkpoint-shaped .bin files from the golden manifests (every state-dict key, shape
and dtype of the official modules, TED Expressive), runs the converter as a subprocess and
checks the pack with a safetensors reader and a JSON-Schema validator written here, so that
neither shares code with the converter. Needs /usr/bin/python3 with torch and numpy; exits
with status 77 (skipped) when the golden data is absent.
"""

import argparse
import concurrent.futures
import contextlib
import copy
import hashlib
import json
import math
import os
import re
import shutil
import struct
import subprocess
import sys
import tempfile
import types
import unittest
from pathlib import Path

import numpy as np
import torch

REPO = Path(__file__).resolve().parents[2]
CONVERTER = REPO / "tools" / "convert" / "convert_official_checkpoint.py"
SCHEMA = REPO / "assets_schema" / "model_pack.schema.json"
# C2G2_GOLDEN_DIR from the environment, else the build's default (ctest passes
# the C2G2_GOLDEN_DIR CMake option as C2G2_DEFAULT_GOLDEN_DIR), else ../shared.
GOLDEN = Path(os.environ.get("C2G2_GOLDEN_DIR") or os.environ.get("C2G2_DEFAULT_GOLDEN_DIR")
              or REPO.parent / "shared" / "golden")
SKIPPED = 77  # ctest SKIP_RETURN_CODE
GOLDEN_FILES = ("manifest_vqvae.json", "manifest_srd.json", "manifest_pose_latent_diffusion.json",
                "sampler_500.safetensors")
SCHEDULE = ("betas", "alphas", "alpha_bars", "sigmas_flex", "sigmas_inflex")
DUPLICATES = ("diffusion_net.vqvae.", "encoder.")


# ---------------------------------------------------------------------------
# Independent readers

def read_safetensors(path):
    """Returns (metadata, {name: array}) and asserts the layout the C++ loader relies on."""
    blob = Path(path).read_bytes()
    (header_len,) = struct.unpack("<Q", blob[:8])
    if header_len % 8:
        raise AssertionError(f"header length {header_len} is not a multiple of 8")
    header = json.loads(blob[8:8 + header_len].decode("utf-8"))
    data = blob[8 + header_len:]
    metadata = header.pop("__metadata__", {})
    dtypes = {"F32": "<f4", "I64": "<i8"}
    tensors, expected_begin = {}, 0
    for name, entry in header.items():  # json keeps the file's order
        begin, end = entry["data_offsets"]
        if begin != expected_begin:
            raise AssertionError(f"{name}: data starts at {begin}, expected {expected_begin} (gap or overlap)")
        dtype = np.dtype(dtypes[entry["dtype"]])
        if end - begin != math.prod(entry["shape"]) * dtype.itemsize:
            raise AssertionError(f"{name}: {end - begin} bytes for {entry['dtype']} {entry['shape']}")
        tensors[name] = np.frombuffer(data[begin:end], dtype=dtype).reshape(entry["shape"])
        expected_begin = end
    if expected_begin != len(data):
        raise AssertionError(f"{len(data) - expected_begin} trailing bytes after the last tensor")
    return metadata, tensors


def golden_entries(name):
    manifest = json.loads((GOLDEN / f"manifest_{name}.json").read_text())
    return [(e["key"], tuple(e["shape"]), e["dtype"]) for e in manifest["state_dict"]]


def _json_equal(a, b):
    return type(a) is bool and type(b) is bool and a == b if bool in (type(a), type(b)) else a == b


def _is_type(value, name):
    if name == "integer":
        return isinstance(value, int) and not isinstance(value, bool)
    if name == "number":
        return isinstance(value, (int, float)) and not isinstance(value, bool)
    return isinstance(value, {"object": dict, "array": list, "string": str, "boolean": bool,
                              "null": type(None)}[name])


ANNOTATIONS = {"$schema", "$id", "title", "description", "$comment", "definitions"}


def schema_errors(value, schema, root, where="$"):
    """The draft-07 keywords model_pack.schema.json uses; an unknown keyword fails loudly."""
    errors = []
    unknown = set(schema) - ANNOTATIONS - {
        "$ref", "type", "enum", "const", "properties", "required", "additionalProperties", "items",
        "minItems", "maxItems", "minimum", "maximum", "exclusiveMinimum", "exclusiveMaximum",
        "minLength", "maxLength", "pattern", "allOf", "anyOf", "if", "then", "else"}
    if unknown:
        raise AssertionError(f"test validator does not implement {sorted(unknown)} (at {where})")
    if "$ref" in schema:
        target = root
        for part in schema["$ref"].lstrip("#/").split("/"):
            target = target[part]
        errors += schema_errors(value, target, root, where)
    if "type" in schema:
        names = schema["type"] if isinstance(schema["type"], list) else [schema["type"]]
        if not any(_is_type(value, n) for n in names):
            return errors + [f"{where}: {value!r} is not of type {names}"]
    if "enum" in schema and not any(_json_equal(value, e) for e in schema["enum"]):
        errors.append(f"{where}: {value!r} not in {schema['enum']}")
    if "const" in schema and not _json_equal(value, schema["const"]):
        errors.append(f"{where}: {value!r} != {schema['const']!r}")
    if isinstance(value, dict):
        for key in schema.get("required", []):
            if key not in value:
                errors.append(f"{where}: missing {key}")
        properties = schema.get("properties", {})
        for key, item in value.items():
            if key in properties:
                errors += schema_errors(item, properties[key], root, f"{where}.{key}")
            elif schema.get("additionalProperties") is False:
                errors.append(f"{where}: unexpected {key}")
    if isinstance(value, list):
        if "items" in schema:
            for i, item in enumerate(value):
                errors += schema_errors(item, schema["items"], root, f"{where}[{i}]")
        if len(value) < schema.get("minItems", 0) or len(value) > schema.get("maxItems", math.inf):
            errors.append(f"{where}: {len(value)} items outside [{schema.get('minItems')}, {schema.get('maxItems')}]")
    if _is_type(value, "number"):
        if value < schema.get("minimum", -math.inf) or value > schema.get("maximum", math.inf):
            errors.append(f"{where}: {value} outside [minimum, maximum]")
        if value <= schema.get("exclusiveMinimum", -math.inf) or value >= schema.get("exclusiveMaximum", math.inf):
            errors.append(f"{where}: {value} outside the exclusive bounds")
    if isinstance(value, str):
        if len(value) < schema.get("minLength", 0):
            errors.append(f"{where}: shorter than {schema['minLength']}")
        if "maxLength" in schema and len(value) > schema["maxLength"]:
            errors.append(f"{where}: longer than {schema['maxLength']}")
        if "pattern" in schema and not re.search(schema["pattern"], value):
            errors.append(f"{where}: {value!r} does not match {schema['pattern']}")
    for sub in schema.get("allOf", []):
        errors += schema_errors(value, sub, root, where)
    if "anyOf" in schema and all(schema_errors(value, s, root, where) for s in schema["anyOf"]):
        errors.append(f"{where}: matches none of anyOf")
    if "if" in schema:
        branch = "else" if schema_errors(value, schema["if"], root, where) else "then"
        if branch in schema:
            errors += schema_errors(value, schema[branch], root, where)
    return errors


# ---------------------------------------------------------------------------
# Checkpoint fixtures

class Vocab:
    """Stands for the official utils.vocab.Vocab; importable only while fake_official_code() is active."""

    def __init__(self, words):
        self.word2index = {w: i for i, w in enumerate(words)}
        self.n_words = len(words)


@contextlib.contextmanager
def fake_official_code():
    package, module = types.ModuleType("utils"), types.ModuleType("utils.vocab")
    module.Vocab, package.vocab = Vocab, module
    Vocab.__module__ = "utils.vocab"
    saved = {name: sys.modules.get(name) for name in ("utils", "utils.vocab")}
    sys.modules.update({"utils": package, "utils.vocab": module})
    try:
        yield
    finally:
        for name, old in saved.items():
            if old is None:
                sys.modules.pop(name, None)
            else:
                sys.modules[name] = old
        Vocab.__module__ = __name__


class Hostile:
    """Unpickling this runs a shell command unless the loader refuses os.system."""

    def __init__(self, marker):
        self.marker = marker

    def __reduce__(self):
        return os.system, (f"touch {self.marker}",)


def ted_gesture_shape(group, key, shape):
    """TED Gesture shapes from the Expressive ones, per spec sections 3.7, 4 and 6.2 (TED in brackets):
    pose_dim 126 -> 27, hidden channels and latent 128 -> 64; the speaker code (D -> 128 -> 64 -> 64),
    the discriminator width, the codebook size and the noise predictor's width 256 stay."""
    def scaled(table):
        return tuple(table.get(s, s) for s in shape)
    vq = {126: 27, 128: 64, 256: 128, 384: 192, 512: 256}
    if group == "ldm":
        if key == "null_cond_emb":
            return (1, 96)  # latent 64 + audio 32
        if key == "diffusion_net.net.linear.weight":
            return (256, 163)  # 2 * 64 + 35
        if key.startswith("diffusion_net.net.out.2."):
            return scaled({128: 64}) if key.endswith("bias") else (64, 128)
        return shape
    if key.startswith(("loss.discriminator.", "decoder.emb.", "decoder.linear_cond.")):
        return scaled({126: 27})
    if group == "srd" and key.startswith("decoder.out_transencoder."):
        return scaled({192: 128, 576: 384, 768: 512})  # width latent + speaker code = 64 + 64
    if group == "srd" and key == "decoder.conv_in.weight":
        return (192, 128)
    return scaled(vq)


class Fixture:
    """One consistent set of official-style checkpoints, kept in memory and on disk."""

    def __init__(self, directory, tag, shape_of, schedule, seed):
        gen = torch.Generator().manual_seed(seed)

        def random(key, shape, dtype):
            if dtype == "int64":
                return torch.randint(0, 10000, shape, dtype=torch.int64, generator=gen)
            return torch.randn(shape, generator=gen)

        self.vq = {k: random(k, shape_of("vq", k, s), dt) for k, s, dt in golden_entries("vqvae")}
        self.srd = {}
        for k, s, dt in golden_entries("srd"):
            # The official fine-tune copies and freezes the VQ-VAE's encoder and quant_conv.
            shared = k.startswith(("encoder.", "quant_conv."))
            self.srd[k] = self.vq[k].clone() if shared else random(k, shape_of("srd", k, s), dt)
        self.ldm = {}
        for k, s, dt in golden_entries("pose_latent_diffusion"):
            if k.startswith("vqvae."):
                self.ldm[k] = self.vq[k[len("vqvae."):]].clone()
            elif k.startswith("diffusion_net.vqvae."):
                self.ldm[k] = self.vq[k[len("diffusion_net.vqvae."):]].clone()
            elif k.startswith("encoder."):
                self.ldm[k] = self.vq[k].clone()
            elif k.startswith("diffusion_net.var_sched."):
                self.ldm[k] = torch.from_numpy(schedule[k.rsplit(".", 1)[1]].copy())
            else:
                self.ldm[k] = random(k, shape_of("ldm", k, s), dt)
        pose_dim = self.vq["encoder.conv_in.weight"].shape[1]
        self.args = argparse.Namespace(pose_dim=pose_dim, diff_hidden_dim=256, block_depth=8, name="c2g2")
        self.paths = {}
        for role, state_dict, epoch in (("ldm", self.ldm, 321), ("vqvae", self.vq, 300), ("srd", self.srd, 499)):
            self.paths[role] = self.save(directory / f"{tag}_{role}.bin", state_dict, epoch=epoch)

    def save(self, path, state_dict, epoch=321, bare=False, legacy=False, **extra):
        if bare:
            obj = dict(state_dict)
        else:
            obj = {"args": self.args, "epoch": epoch, "lang_model": Vocab(["<pad>", "hello", "world"]),
                   "speaker_model": Vocab(["speaker_0"]), "pose_dim": self.args.pose_dim,
                   "state_dict": dict(state_dict), **extra}
        with fake_official_code():
            torch.save(obj, path, _use_new_zipfile_serialization=not legacy)
        return path


def run_converter(*args, env=None):
    result = subprocess.run([sys.executable, str(CONVERTER), *map(str, args)], capture_output=True, text=True,
                            timeout=600, env={**os.environ, **(env or {})})
    return result.returncode, result.stdout, result.stderr


def launch(*args, env=None):
    """run_converter in the background (most of a run is importing torch, so runs overlap well)."""
    return POOL.submit(run_converter, *args, env=env)


def sha256(path):
    return hashlib.sha256(Path(path).read_bytes()).hexdigest()


def setUpModule():
    global TMP, POOL, SCHEDULE_500, EXPRESSIVE, TED, SCHEMA_JSON
    TMP = Path(tempfile.mkdtemp(prefix="c2g2_convert_test_"))
    # Runs wait on I/O a good part of the time, so a few more than the cores keep them busy.
    POOL = concurrent.futures.ThreadPoolExecutor(max_workers=max(4, os.cpu_count() or 1))
    _, golden = read_safetensors(GOLDEN / "sampler_500.safetensors")
    SCHEDULE_500 = {name: golden[f"schedule.{name}"] for name in SCHEDULE}  # the official 500-step buffers
    EXPRESSIVE = Fixture(TMP, "expressive", lambda group, key, shape: shape, SCHEDULE_500, seed=1)
    TED = Fixture(TMP, "ted", ted_gesture_shape, SCHEDULE_500, seed=2)
    SCHEMA_JSON = json.loads(SCHEMA.read_text())


def tearDownModule():
    POOL.shutdown()
    shutil.rmtree(TMP, ignore_errors=True)


# ---------------------------------------------------------------------------

class FullConversion(unittest.TestCase):
    """LDM + VQ-VAE + SRD of TED Expressive, converted once."""

    @classmethod
    def setUpClass(cls):
        cls.out = TMP / "pack_full"
        cls.rc, cls.stdout, cls.stderr = run_converter(
            "--ldm", EXPRESSIVE.paths["ldm"], "--vqvae", EXPRESSIVE.paths["vqvae"], "--srd", EXPRESSIVE.paths["srd"],
            "--out", cls.out, "--name", "test pack", "--licence", "test licence")
        if cls.rc == 0:
            cls.metadata, cls.tensors = read_safetensors(cls.out / "weights.safetensors")
            cls.manifest = json.loads((cls.out / "manifest.json").read_text())

    def setUp(self):
        self.assertEqual(self.rc, 0, self.stderr)

    def test_runs_cleanly_without_the_official_code(self):
        self.assertNotIn("warning", self.stderr)
        self.assertIn("utils.vocab.Vocab", self.stderr)  # reported as stood in, not imported
        self.assertEqual(sorted(os.listdir(self.out)), ["manifest.json", "weights.safetensors"])

    @unittest.skipUnless(os.environ.get("C2G2_CLI"), "C2G2_CLI (the c2g2 executable) not given")
    def test_the_sdk_loads_the_pack_strictly(self):
        # The C++ loader refuses missing and unknown tensors, so this checks the
        # converter's key set and shapes from the consumer's side.
        result = subprocess.run([os.environ["C2G2_CLI"], "info", str(self.out)], capture_output=True, text=True)
        self.assertEqual(result.returncode, 0, result.stderr)
        self.assertIn("ted_expressive", result.stdout)
        self.assertIn("speaker (SRD)  yes", result.stdout)
        self.assertIn("prediction     epsilon, time input 1·β_t", result.stdout)

    def test_key_set(self):
        ldm_kept = [k for k, _, _ in golden_entries("pose_latent_diffusion")
                    if not k.startswith(("vqvae.",) + DUPLICATES)]
        self.assertEqual(len(ldm_kept), 136)
        expected = ({"vqvae." + k for k, _, _ in golden_entries("vqvae")} | set(ldm_kept)
                    | {"srd." + k for k, _, _ in golden_entries("srd")})
        self.assertEqual(len(expected), 292 + 136 + 320)
        self.assertEqual(set(self.tensors), expected)

    def test_every_tensor_is_bit_identical_to_its_source(self):
        for name, array in self.tensors.items():
            if name.startswith("srd."):
                source = EXPRESSIVE.srd[name[len("srd."):]]
            else:
                source = EXPRESSIVE.ldm[name]
            with self.subTest(name=name):
                self.assertEqual(array.dtype, {torch.float32: np.float32, torch.int64: np.int64}[source.dtype])
                self.assertEqual(list(array.shape), list(source.shape))
                self.assertEqual(array.tobytes(), source.numpy().tobytes())

    def test_dtypes_follow_the_manifests(self):
        for k, _, dtype in golden_entries("vqvae"):
            self.assertEqual(self.tensors["vqvae." + k].dtype, np.dtype(dtype), k)
        self.assertEqual(self.tensors["audio_encoder.feat_extractor.1.num_batches_tracked"].dtype, np.int64)
        self.assertEqual(self.metadata.get("format"), "c2g2-model-pack")

    def test_manifest_fields(self):
        m = copy.deepcopy(self.manifest)
        provenance = m.pop("provenance")
        mean = m.pop("mean_dir_vec")
        self.assertEqual(m, {
            "format": "c2g2-model-pack", "format_version": 1, "name": "test pack", "skeleton": "ted_expressive",
            "pose_dim": 126, "n_poses": 34, "n_pre_poses": 4, "fps": 15,
            "audio": {"sample_rate": 16000, "window_samples": 36267},
            "vqvae": {"hidden_channels": 128, "latent_dim": 128, "codebook_size": 1024, "codebook_dim": 128},
            "diffusion": {"hidden_dim": 256, "depth": 4, "decoder_depth": 4, "num_heads": 8,
                          "schedule": {"num_steps": 500, "beta_1": 0.0001, "beta_T": 0.02, "mode": "linear"},
                          "guidance_scale": 1.15, "smoothing_t0": 25, "null_cond_prob": 0.1},
            "srd": {"cond_dim": 64},
            "sampler_defaults": {"sampler": "ddpm", "steps": 500, "ddim_eta": 0.0, "seed": 10},
            "licence": "test licence",
        })
        _, golden = read_safetensors(GOLDEN / "sampler_500.safetensors")
        self.assertEqual(len(mean), 126)
        np.testing.assert_allclose(mean, golden["const.mean_dir_vec"], rtol=0, atol=1e-7)
        self.assertEqual(provenance["converted_by"], "tools/convert/convert_official_checkpoint.py")
        self.assertRegex(provenance["created"], r"^\d{4}-\d\d-\d\dT\d\d:\d\d:\d\dZ$")
        self.assertIsInstance(provenance["source"], str)
        for role, epoch in (("ldm", 321), ("vqvae", 300), ("srd", 499)):
            path = EXPRESSIVE.paths[role]
            self.assertEqual(provenance["inputs"][role], {"file": path.name, "sha256": sha256(path), "epoch": epoch})

    def test_manifest_matches_the_schema(self):
        self.assertEqual(schema_errors(self.manifest, SCHEMA_JSON, SCHEMA_JSON), [])
        self.assertEqual(set(SCHEMA_JSON["required"]), set(self.manifest))

    def test_schema_rejects_broken_manifests(self):
        def broken(edit):
            m = copy.deepcopy(self.manifest)
            edit(m)
            return schema_errors(m, SCHEMA_JSON, SCHEMA_JSON)
        self.assertTrue(broken(lambda m: m.pop("licence")))
        self.assertTrue(broken(lambda m: m.update(pose_dim=100)))
        self.assertTrue(broken(lambda m: m.update(pose_dim=27)))  # contradicts the skeleton
        self.assertTrue(broken(lambda m: m["mean_dir_vec"].pop()))
        self.assertTrue(broken(lambda m: m["mean_dir_vec"].__setitem__(0, "x")))
        self.assertTrue(broken(lambda m: m.update(extra=1)))
        self.assertTrue(broken(lambda m: m.update(format_version=2)))
        self.assertTrue(broken(lambda m: m.update(srd={})))
        self.assertTrue(broken(lambda m: m["diffusion"]["schedule"].update(mode="cosine")))
        self.assertTrue(broken(lambda m: m["provenance"]["inputs"]["ldm"].update(sha256="abc")))
        self.assertTrue(broken(lambda m: m["provenance"].update(created="yesterday")))
        self.assertFalse(broken(lambda m: m.update(srd=None)))
        self.assertFalse(broken(lambda m: m["provenance"]["inputs"].update(vqvae=None)))


class Variants(unittest.TestCase):
    """Other accepted inputs; the converter runs for all of them at once."""

    @classmethod
    def setUpClass(cls):
        cls.runs, cls.inputs = {}, {}

        def run(name, *args, env=None):
            out = TMP / f"variant_{name}"
            cls.runs[name] = (launch(*args, "--out", out, env=env), out)

        path = EXPRESSIVE.save(TMP / "bare_legacy_ldm.bin", EXPRESSIVE.ldm, bare=True, legacy=True)
        cls.inputs["bare"] = path
        run("bare", "--ldm", path, env={"SOURCE_DATE_EPOCH": "1700000000"})

        vq = dict(EXPRESSIVE.vq, **{"decoder.conv_out.bias": EXPRESSIVE.vq["decoder.conv_out.bias"] + 1})
        run("vq_differs", "--ldm", EXPRESSIVE.paths["ldm"], "--vqvae", EXPRESSIVE.save(TMP / "vq_differs.bin", vq))

        cls.mean = np.linspace(-1, 1, 126, dtype=np.float32)
        np.save(TMP / "mean_dir_vec.npy", cls.mean.reshape(42, 3))
        official_args = EXPRESSIVE.args
        EXPRESSIVE.args = argparse.Namespace(**vars(official_args), mean_dir_vec=[[float(v) + 0.5 for v in cls.mean]])
        try:
            path = EXPRESSIVE.save(TMP / "ldm_args_mean.bin", EXPRESSIVE.ldm)
        finally:
            EXPRESSIVE.args = official_args
        run("mean", "--ldm", path, "--mean-dir-vec", TMP / "mean_dir_vec.npy", "--num-heads", "4")

        ldm = dict(EXPRESSIVE.ldm)
        ldm["diffusion_net.var_sched.alpha_bars"] = ldm["diffusion_net.var_sched.alpha_bars"] * 1.001
        run("schedule", "--ldm", EXPRESSIVE.save(TMP / "ldm_schedule.bin", ldm))

        run("ted", "--ldm", TED.paths["ldm"], "--vqvae", TED.paths["vqvae"], "--srd", TED.paths["srd"])

        srd = dict(EXPRESSIVE.srd, **{"quant_conv.bias": EXPRESSIVE.srd["quant_conv.bias"] * 2})
        run("srd_encoder", "--ldm", EXPRESSIVE.paths["ldm"], "--srd", EXPRESSIVE.save(TMP / "srd_encoder.bin", srd))

    def result(self, name):
        future, out = self.runs[name]
        rc, stdout, stderr = future.result()
        self.assertEqual(rc, 0, stderr)
        manifest = json.loads((out / "manifest.json").read_text())
        self.assertEqual(schema_errors(manifest, SCHEMA_JSON, SCHEMA_JSON), [])
        return stderr, manifest, read_safetensors(out / "weights.safetensors")[1]

    def test_bare_legacy_state_dict_without_vqvae_or_srd(self):
        stderr, manifest, tensors = self.result("bare")
        path = self.inputs["bare"]
        self.assertIsNone(manifest["srd"])
        self.assertEqual(manifest["name"], "c2g2-ted-expressive")
        self.assertEqual(manifest["provenance"]["created"], "2023-11-14T22:13:20Z")
        ldm_input = {"file": path.name, "sha256": sha256(path), "epoch": None}
        self.assertEqual(manifest["provenance"]["inputs"], {"ldm": ldm_input, "vqvae": None, "srd": None})
        self.assertEqual(len(tensors), 292 + 136)
        self.assertFalse(any(k.startswith("srd.") for k in tensors))

    def test_differing_vqvae_checkpoint_only_warns(self):
        stderr, _, tensors = self.result("vq_differs")
        self.assertRegex(stderr, r"warning: .*decoder\.conv_out\.bias")
        self.assertEqual(tensors["vqvae.decoder.conv_out.bias"].tobytes(),
                         EXPRESSIVE.ldm["vqvae.decoder.conv_out.bias"].numpy().tobytes())

    def test_mean_dir_vec_file_and_args_cross_check(self):
        stderr, manifest, _ = self.result("mean")
        self.assertRegex(stderr, r"warning: .*args\.mean_dir_vec")
        self.assertEqual(np.array(manifest["mean_dir_vec"], dtype=np.float32).tobytes(), self.mean.tobytes())
        self.assertEqual(manifest["diffusion"]["num_heads"], 4)

    def test_schedule_that_is_not_linear_warns(self):
        stderr, _, _ = self.result("schedule")
        self.assertRegex(stderr, r"warning: .*alpha_bars")
        self.assertNotIn("sigmas_flex", stderr)

    def test_srd_fine_tuned_from_another_vqvae_warns(self):
        stderr, manifest, tensors = self.result("srd_encoder")
        self.assertRegex(stderr, r"warning: .*srd_encoder\.bin: its encoder differs .*quant_conv\.bias")
        self.assertEqual(manifest["srd"], {"cond_dim": 64})
        self.assertEqual(tensors["srd.quant_conv.bias"].tobytes(),
                         (EXPRESSIVE.srd["quant_conv.bias"] * 2).numpy().tobytes())

    def test_ted_gesture_shaped_checkpoints(self):
        stderr, manifest, tensors = self.result("ted")
        self.assertNotIn("warning", stderr)
        self.assertEqual((manifest["skeleton"], manifest["pose_dim"]), ("ted_gesture", 27))
        self.assertEqual(manifest["vqvae"], {"hidden_channels": 64, "latent_dim": 64, "codebook_size": 1024,
                                             "codebook_dim": 64})
        self.assertEqual(manifest["srd"], {"cond_dim": 64})
        self.assertEqual(len(manifest["mean_dir_vec"]), 27)
        self.assertEqual(manifest["mean_dir_vec"][:3], [0.0154009, -0.9690125, -0.0884354])  # spec 2.3, bone 0
        self.assertEqual(len(tensors), 292 + 136 + 320)
        self.assertEqual(tensors["srd.decoder.conv_in.weight"].tobytes(),
                         TED.srd["decoder.conv_in.weight"].numpy().tobytes())


class Refusals(unittest.TestCase):
    """Bad input: exit status 2, a message naming the file and the problem, and no output.
    The converter runs for all cases at once; each test checks one."""

    @classmethod
    def setUpClass(cls):
        cls.cases = {}
        work = Path(tempfile.mkdtemp(dir=TMP))

        def refuse(name, args, mention, out=None):
            out = out or work / f"{name}_pack"
            cls.cases[name] = (launch(*args, "--out", out), out, mention)

        def ldm_with(tag, edit):
            ldm = dict(EXPRESSIVE.ldm)
            edit(ldm)
            return EXPRESSIVE.save(work / f"ldm_{tag}.bin", ldm, bare=True)

        for prefix, key in zip(DUPLICATES, ("diffusion_net.vqvae.quantize.codebook", "encoder.conv_in.weight")):
            def nudge(ldm, key=key):
                t = ldm[key].clone()
                t.view(-1)[7] = torch.nextafter(t.view(-1)[7], torch.tensor(math.inf))  # one ulp
                ldm[key] = t
            path = ldm_with(prefix.rstrip("."), nudge)
            # An existing empty output directory must stay empty.
            refuse(f"copy_{prefix}", ["--ldm", path], [path, key], out=Path(tempfile.mkdtemp(dir=work)))

        key = "diffusion_net.net.blocks.2.mlp.fc1.bias"
        path = ldm_with("missing", lambda ldm: ldm.pop(key))
        refuse("missing_key", ["--ldm", path], [path, key, "missing"])

        key = "diffusion_net.net.linear.weight"
        path = ldm_with("anchor", lambda ldm: ldm.pop(key))
        refuse("missing_anchor", ["--ldm", path], [path, key])

        key = "diffusion_net.net.blocks.1.attn.proj.weight"
        path = ldm_with("shape", lambda ldm: ldm.update({key: torch.zeros(256, 255)}))
        refuse("wrong_shape", ["--ldm", path], [path, key, "[256, 255]"])

        key = "audio_encoder.feat_extractor.3.weight"
        path = ldm_with("dtype", lambda ldm: ldm.update({key: ldm[key].double()}))
        refuse("wrong_dtype", ["--ldm", path], [path, key, "float64"])

        path = work / "truncated.bin"
        path.write_bytes(EXPRESSIVE.paths["srd"].read_bytes()[:1 << 20])
        refuse("truncated", ["--ldm", EXPRESSIVE.paths["ldm"], "--srd", path], [path, "not a readable"])

        path = work / "notes.bin"
        path.write_text("these are not weights\n")
        refuse("not_torch", ["--ldm", path], [path, "not a readable"])

        refuse("missing_file", ["--ldm", work / "absent.bin"], [work / "absent.bin", "no such file"])

        refuse("wrong_role", ["--ldm", EXPRESSIVE.paths["ldm"], "--vqvae", EXPRESSIVE.paths["srd"]],
               [EXPRESSIVE.paths["srd"], "--srd"])

        refuse("heads", ["--ldm", EXPRESSIVE.paths["ldm"], "--num-heads", "7"], ["--num-heads"])

        cls.marker = work / "hostile_ran"
        path = EXPRESSIVE.save(work / "hostile.bin", {"x": torch.zeros(2)}, payload=Hostile(cls.marker))
        refuse("hostile", ["--ldm", path], [path])

        refuse("srd_of_other_dataset", ["--ldm", EXPRESSIVE.paths["ldm"], "--srd", TED.paths["srd"]],
               [TED.paths["srd"], "cannot decode"])

    def check(self, name):
        future, out, mention = self.cases[name]
        rc, stdout, stderr = future.result()
        self.assertEqual(rc, 2, stdout + stderr)
        self.assertRegex(stderr, r"(?m)^error: ")
        for text in mention:
            self.assertIn(str(text), stderr)
        self.assertTrue(not out.exists() or not os.listdir(out), f"output left in {out}")

    def test_duplicated_vqvae_copies_must_be_identical(self):
        for prefix in DUPLICATES:
            with self.subTest(prefix=prefix):
                self.check(f"copy_{prefix}")

    def test_missing_key_is_named(self):
        self.check("missing_key")

    def test_missing_dimension_anchor_is_named(self):
        self.check("missing_anchor")

    def test_wrong_shape_is_named(self):
        self.check("wrong_shape")

    def test_wrong_dtype_is_named(self):
        self.check("wrong_dtype")

    def test_truncated_checkpoint(self):
        self.check("truncated")

    def test_not_a_torch_file(self):
        self.check("not_torch")

    def test_missing_file(self):
        self.check("missing_file")

    def test_checkpoint_given_in_the_wrong_role(self):
        self.check("wrong_role")

    def test_heads_must_divide_the_width(self):
        self.check("heads")

    def test_hostile_pickle_is_not_executed(self):
        self.check("hostile")
        self.assertFalse(self.marker.exists())

    def test_srd_of_another_dataset_is_refused(self):
        self.check("srd_of_other_dataset")

    def test_non_empty_output_needs_force(self):
        out = TMP / "occupied"
        out.mkdir()
        (out / "manifest.json").write_text("{}")
        rc, _, stderr = run_converter("--ldm", EXPRESSIVE.paths["ldm"], "--out", out)
        self.assertEqual(rc, 2)
        self.assertIn("--force", stderr)
        self.assertEqual((out / "manifest.json").read_text(), "{}")
        rc, _, stderr = run_converter("--ldm", EXPRESSIVE.paths["ldm"], "--out", out, "--force")
        self.assertEqual(rc, 0, stderr)
        self.assertEqual(json.loads((out / "manifest.json").read_text())["skeleton"], "ted_expressive")
        self.assertEqual(sorted(os.listdir(out)), ["manifest.json", "weights.safetensors"])


if __name__ == "__main__":
    missing = [name for name in GOLDEN_FILES if not (GOLDEN / name).is_file()]
    if missing:
        print(f"SKIPPED: golden data not found ({', '.join(missing)} under {GOLDEN}); set C2G2_GOLDEN_DIR")
        sys.exit(SKIPPED)
    unittest.main(verbosity=2)

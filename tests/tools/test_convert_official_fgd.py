#!/usr/bin/python3
"""Tests of tools/convert/convert_official_fgd.py.

Builds a random-weight module with the official TED Expressive evaluator's state-dict layout
(HA2G's MotionAE: encoder = PoseEncoderConv, plus a decoder), saves it as the official
checkpoint {'pose_dim', 'latent_dim', 'motion_ae'}, converts it against the repository's
model pack (models/default) with the converter run as a subprocess, and checks the result
against models/default/fgd (the layout `c2g2 train fgd` writes and `c2g2 eval --fgd` loads)
and, through a plain torch re-implementation of the SDK's encoder, that the converted network
computes the official module's features. Needs /usr/bin/python3 with torch and numpy.
"""

import argparse
import concurrent.futures
import hashlib
import json
import os
import shutil
import subprocess
import sys
import tempfile
import unittest
from pathlib import Path

import numpy as np
import torch
import torch.nn as nn
import torch.nn.functional as F

REPO = Path(__file__).resolve().parents[2]
CONVERTER = REPO / "tools" / "convert" / "convert_official_fgd.py"
SCHEMA = REPO / "assets_schema" / "fgd_network.schema.json"
PACK = REPO / "models" / "default"
REFERENCE = PACK / "fgd" / "weights.safetensors"  # written by `c2g2 train fgd`

# The independent safetensors reader and draft-07 validator of the checkpoint converter's test.
sys.path.insert(0, str(Path(__file__).resolve().parent))
import test_convert_official_checkpoint as sibling  # noqa: E402

try:
    import jsonschema
except ImportError:
    jsonschema = None

# official state-dict prefix -> the SDK's (docs/official_weights.md)
MAPPING = {
    **{f"encoder.net.{i}.0.": f"encoder.net.{i}.conv." for i in range(3)},
    **{f"encoder.net.{i}.1.": f"encoder.net.{i}.norm." for i in range(3)},
    "encoder.net.3.": "encoder.net.3.",
    "encoder.out_net.0.": "encoder.out_net.0.", "encoder.out_net.1.": "encoder.out_net.1.",
    "encoder.out_net.3.": "encoder.out_net.2.", "encoder.out_net.4.": "encoder.out_net.3.",
    "encoder.out_net.6.": "encoder.out_net.4.",
}
NOT_SUPPORTED = "TED Gesture FGD weights are not supported yet"


# ---------------------------------------------------------------------------
# The official layout, written for this test from spec section 9.2

def conv_block(c_in, c_out, downsample):
    kernel, stride = (4, 2) if downsample else (3, 1)
    return nn.Sequential(nn.Conv1d(c_in, c_out, kernel, stride), nn.BatchNorm1d(c_out), nn.LeakyReLU(0.2, True))


class OfficialEncoder(nn.Module):
    """PoseEncoderConv: keys net.{0,1,2}.{0,1}.*, net.3.*, out_net.{0,1,3,4,6}.*."""

    def __init__(self, pose_dim, latent_dim):
        super().__init__()
        self.net = nn.Sequential(conv_block(pose_dim, 32, False), conv_block(32, 64, False), conv_block(64, 64, True),
                                 nn.Conv1d(64, 32, 3))
        # nn.LeakyReLU(True) is the official spelling: negative_slope True == 1, so an identity.
        self.out_net = nn.Sequential(nn.Linear(384, 256), nn.BatchNorm1d(256), nn.LeakyReLU(True),
                                     nn.Linear(256, 128), nn.BatchNorm1d(128), nn.LeakyReLU(True),
                                     nn.Linear(128, latent_dim))

    def forward(self, poses):  # B x 34 x D
        return self.out_net(self.net(poses.transpose(1, 2)).flatten(1))


class OfficialDecoder(nn.Module):
    """Stands for the official decoder: only its keys matter (the converter ignores them)."""

    def __init__(self, pose_dim, latent_dim):
        super().__init__()
        self.pre_net = nn.Sequential(nn.Linear(latent_dim, 64), nn.BatchNorm1d(64), nn.LeakyReLU(True),
                                     nn.Linear(64, 4 * 34))
        self.net = nn.Sequential(nn.ConvTranspose1d(4, 32, 3), nn.BatchNorm1d(32), nn.LeakyReLU(0.2, True),
                                 nn.Conv1d(32, pose_dim, 3))


class MotionAE(nn.Module):
    def __init__(self, pose_dim, latent_dim):
        super().__init__()
        self.encoder = OfficialEncoder(pose_dim, latent_dim)
        self.decoder = OfficialDecoder(pose_dim, latent_dim)


def random_motion_ae(pose_dim, latent_dim, seed):
    torch.manual_seed(seed)
    model = MotionAE(pose_dim, latent_dim)
    with torch.no_grad():  # random affine parameters and running statistics, so BN is not the identity
        for module in model.modules():
            if isinstance(module, nn.BatchNorm1d):
                module.weight.copy_(1 + 0.5 * torch.randn_like(module.weight))
                module.bias.copy_(0.5 * torch.randn_like(module.bias))
                module.running_mean.copy_(0.5 * torch.randn_like(module.running_mean))
                module.running_var.copy_(0.5 + torch.rand_like(module.running_var))
                module.num_batches_tracked.fill_(int(torch.randint(1, 100000, ())))
    return model.eval()


# ---------------------------------------------------------------------------
# The SDK's encoder (sdk/runtime/model/fgd_autoencoder.cpp), in plain torch, from our key names

def our_features(w, clips):
    """conv/BN/LeakyReLU(0.2) x 3, conv, flatten, Linear BN Linear BN Linear; eval mode."""
    def bn(x, p):
        return F.batch_norm(x, w[p + "running_mean"], w[p + "running_var"], w[p + "weight"], w[p + "bias"],
                            training=False, eps=1e-5)
    h = clips.transpose(1, 2)
    for i in range(3):
        p = f"encoder.net.{i}."
        h = F.conv1d(h, w[p + "conv.weight"], w[p + "conv.bias"], stride=2 if i == 2 else 1)
        h = F.leaky_relu(bn(h, p + "norm."), 0.2)
    h = F.conv1d(h, w["encoder.net.3.weight"], w["encoder.net.3.bias"]).flatten(1)
    for i in range(2):
        h = bn(F.linear(h, w[f"encoder.out_net.{2 * i}.weight"], w[f"encoder.out_net.{2 * i}.bias"]),
               f"encoder.out_net.{2 * i + 1}.")
    return F.linear(h, w["encoder.out_net.4.weight"], w["encoder.out_net.4.bias"])


def official_to_ours(official_key):
    prefix, _, name = official_key.rpartition(".")
    return MAPPING[prefix + "."] + name


# ---------------------------------------------------------------------------

def save_checkpoint(path, obj):
    torch.save(obj, path)
    return path


def run_converter(*args):
    result = subprocess.run([sys.executable, str(CONVERTER), *map(str, args)], capture_output=True, text=True,
                            timeout=600, env={**os.environ, "SOURCE_DATE_EPOCH": "1700000000"})
    return result.returncode, result.stdout, result.stderr


def launch(*args):
    """run_converter in the background (a run is mostly torch's import, so runs overlap well)."""
    return POOL.submit(run_converter, *args)


def sha256(path):
    return hashlib.sha256(Path(path).read_bytes()).hexdigest()


def as_tensors(arrays):
    return {k: torch.from_numpy(np.array(v)) for k, v in arrays.items()}


def schema_errors(manifest):
    schema = json.loads(SCHEMA.read_text())
    if jsonschema is not None:
        return [e.message for e in jsonschema.Draft7Validator(schema).iter_errors(manifest)]
    return sibling.schema_errors(manifest, schema, schema)


def setUpModule():
    global TMP, POOL, MODEL, CHECKPOINT, PACK_MANIFEST
    TMP = Path(tempfile.mkdtemp(prefix="c2g2_convert_fgd_test_"))
    POOL = concurrent.futures.ThreadPoolExecutor(max_workers=max(4, os.cpu_count() or 1))
    MODEL = random_motion_ae(126, 32, seed=1)
    CHECKPOINT = save_checkpoint(TMP / "ted_expressive_fgd.bin", {
        "pose_dim": 126, "latent_dim": 32, "motion_ae": MODEL.state_dict(),
        "args": argparse.Namespace(name="motion_ae", epochs=100), "epoch": 100})
    PACK_MANIFEST = json.loads((PACK / "manifest.json").read_text())


def tearDownModule():
    POOL.shutdown()
    shutil.rmtree(TMP, ignore_errors=True)


class Conversion(unittest.TestCase):
    """The TED Expressive evaluator converted against models/default."""

    @classmethod
    def setUpClass(cls):
        cls.out = TMP / "fgd"
        cls.rc, cls.stdout, cls.stderr = run_converter("--checkpoint", CHECKPOINT, "--pack", PACK,
                                                       "--out", cls.out, "--name", "test fgd")
        if cls.rc == 0:
            cls.metadata, arrays = sibling.read_safetensors(cls.out / "weights.safetensors")
            cls.tensors = as_tensors(arrays)
            cls.manifest = json.loads((cls.out / "manifest.json").read_text())

    def setUp(self):
        self.assertEqual(self.rc, 0, self.stderr)

    def test_writes_exactly_the_two_files(self):
        self.assertEqual(sorted(os.listdir(self.out)), ["manifest.json", "weights.safetensors"])
        self.assertEqual(self.metadata, {"format": "c2g2-fgd-network"})
        self.assertNotIn("error", self.stderr)

    def test_warns_that_the_default_pack_is_not_the_official_model_space(self):
        # models/default is trained on the synthetic corpus, whose mean pose is not the official one.
        self.assertRegex(self.stderr, r"warning: .*mean_dir_vec is not the official ted_expressive")

    def test_manifest(self):
        m = self.manifest
        self.assertEqual(schema_errors(m), [])
        self.assertEqual((m["format"], m["format_version"], m["name"]), ("c2g2-fgd-network", 1, "test fgd"))
        self.assertEqual((m["skeleton"], m["pose_dim"], m["frames"], m["feature_dim"]),
                         (PACK_MANIFEST["skeleton"], 126, 34, 32))
        self.assertEqual(m["mean_dir_vec"], PACK_MANIFEST["mean_dir_vec"])
        provenance = m["provenance"]
        self.assertEqual(provenance["converted_by"], "tools/convert/convert_official_fgd.py")
        self.assertEqual(provenance["created"], "2023-11-14T22:13:20Z")  # SOURCE_DATE_EPOCH
        self.assertEqual(provenance["checkpoint"]["path"], str(CHECKPOINT))
        self.assertEqual(provenance["checkpoint"]["sha256"], sha256(CHECKPOINT))
        self.assertEqual(provenance["checkpoint"]["epoch"], 100)

    def test_schema_check_is_not_vacuous(self):
        self.assertTrue(schema_errors({**self.manifest, "frames": 3}))
        self.assertTrue(schema_errors({**self.manifest, "extra": 1}))

    def test_layout_is_the_one_the_sdk_writes(self):
        _, reference = sibling.read_safetensors(REFERENCE)
        encoder = {k: v for k, v in reference.items() if k.startswith("encoder.")}
        # The loader reads encoder.* strictly; the rest of the reference is its own decoder.
        self.assertTrue(all(k.startswith("decoder.") for k in set(reference) - set(encoder)))
        self.assertEqual(set(self.tensors), set(encoder))
        for key, array in encoder.items():
            with self.subTest(key=key):
                self.assertEqual(self.tensors[key].numpy().dtype, array.dtype)
                self.assertEqual(tuple(self.tensors[key].shape), array.shape)

    def test_every_tensor_is_its_source(self):
        source = {k: v for k, v in MODEL.state_dict().items() if k.startswith("encoder.")}
        self.assertEqual({official_to_ours(k) for k in source}, set(self.tensors))
        for key, tensor in source.items():
            with self.subTest(key=key):
                self.assertTrue(torch.equal(self.tensors[official_to_ours(key)], tensor))

    def test_features_equal_the_official_encoder(self):
        torch.manual_seed(2)
        clips = 0.5 * torch.randn(64, 34, 126)
        with torch.no_grad():
            expected = MODEL.encoder(clips)
            got = our_features(self.tensors, clips)
        self.assertEqual(tuple(got.shape), (64, 32))
        self.assertGreater(float(expected.std()), 0.1)  # a real signal, not all zeros
        torch.testing.assert_close(got, expected, rtol=0, atol=1e-5)


class Variant(unittest.TestCase):
    """A double-precision bare state dict with another latent width: read off the weights, stored as float32."""

    def test_double_precision_latent_16(self):
        model = random_motion_ae(126, 16, seed=3).double()
        path = save_checkpoint(TMP / "double_16.bin", model.state_dict())
        out = TMP / "fgd_double_16"
        rc, _, stderr = run_converter("--checkpoint", path, "--pack", PACK, "--out", out)
        self.assertEqual(rc, 0, stderr)
        manifest = json.loads((out / "manifest.json").read_text())
        self.assertEqual(schema_errors(manifest), [])
        self.assertEqual((manifest["feature_dim"], manifest["name"]), (16, "official-ted-expressive-fgd"))
        tensors = as_tensors(sibling.read_safetensors(out / "weights.safetensors")[1])
        self.assertEqual(tensors["encoder.net.0.norm.num_batches_tracked"].dtype, torch.int64)
        self.assertEqual(tensors["encoder.out_net.4.weight"].dtype, torch.float32)
        clips = 0.5 * torch.randn(16, 34, 126, generator=torch.Generator().manual_seed(4))
        with torch.no_grad():
            expected = model.encoder(clips.double()).float()
            torch.testing.assert_close(our_features(tensors, clips), expected, rtol=1e-4, atol=1e-4)


class Refusals(unittest.TestCase):
    """Bad input: exit status 1, one line naming the file and the problem, and no output.
    The converter runs for all cases at once; each test checks one."""

    @classmethod
    def setUpClass(cls):
        cls.cases = {}
        work = Path(tempfile.mkdtemp(dir=TMP))

        def refuse(name, path, mention, out=None, pack=PACK, names=None):
            """`names`: the file the message must name (default: the checkpoint)."""
            out = out or work / f"{name}_out"
            cls.cases[name] = (launch("--checkpoint", path, "--pack", pack, "--out", out), out,
                               [names or path, *mention])

        def with_state_dict(tag, edit, **entries):
            sd = dict(MODEL.state_dict())
            edit(sd)
            return save_checkpoint(work / f"{tag}.bin", {"pose_dim": 126, "latent_dim": 32, "motion_ae": sd,
                                                         **entries})

        refuse("missing_file", work / "absent.bin", ["no such file"])

        path = work / "notes.bin"
        path.write_text("these are not weights\n")
        refuse("not_a_checkpoint", path, ["not a readable"])

        # Yoon et al.'s EmbeddingNet: pose_encoder.{net,out_net,fc_mu,fc_logvar}.*, decoder.*.
        gesture = random_motion_ae(27, 32, seed=5)
        gen_dict = {"pose_encoder." + k[len("encoder."):]: v for k, v in gesture.state_dict().items()
                    if k.startswith("encoder.")}
        for head in ("fc_mu", "fc_logvar"):
            gen_dict[f"pose_encoder.{head}.weight"], gen_dict[f"pose_encoder.{head}.bias"] = (
                torch.randn(32, 32), torch.randn(32))
        gen_dict.update({k: v for k, v in gesture.state_dict().items() if k.startswith("decoder.")})
        path = save_checkpoint(work / "ted_gesture_fgd.bin", {"pose_dim": 27, "gen_dict": gen_dict})
        refuse("ted_gesture", path, [NOT_SUPPORTED, "fc_mu"])

        # A bare state dict of a MotionAE-like net with an fc_mu head is the same case.
        sd = dict(MODEL.state_dict(), **{"encoder.fc_mu.weight": torch.randn(32, 32),
                                         "encoder.fc_mu.bias": torch.randn(32)})
        path = save_checkpoint(work / "fc_mu_bare.bin", sd)
        refuse("fc_mu_bare", path, [NOT_SUPPORTED, "encoder.fc_mu.weight"])

        path = save_checkpoint(work / "pose_dim_27.bin", {"pose_dim": 27, "latent_dim": 32,
                                                          "motion_ae": random_motion_ae(27, 32, 6).state_dict()})
        refuse("pose_dim_vs_pack", path, ["pose_dim 27", "pose_dim 126", str(PACK)])

        path = with_state_dict("pose_dim_entry", lambda sd: None, pose_dim=27)
        refuse("pose_dim_entry", path, ["pose_dim entry says 27"])

        key = "encoder.out_net.4.running_var"
        path = with_state_dict("missing_key", lambda sd: sd.pop(key))
        refuse("missing_key", path, ["missing keys", key])

        key = "encoder.out_net.3.weight"
        path = with_state_dict("wrong_shape", lambda sd: sd.update({key: torch.zeros(128, 255)}))
        refuse("wrong_shape", path, [key, "[128, 255]"])

        key = "encoder.extra.weight"
        path = with_state_dict("unexpected_key", lambda sd: sd.update({key: torch.zeros(3)}))
        refuse("unexpected_key", path, ["unexpected keys", key])

        key = "encoder.net.1.0.bias"
        path = with_state_dict("nan", lambda sd: sd.update({key: torch.full((64,), float("nan"))}))
        # An existing empty output directory must stay empty.
        refuse("nan", path, ["NaN", "encoder.net.1.conv.bias"], out=Path(tempfile.mkdtemp(dir=work)))

        pack = work / "not_a_pack"
        pack.mkdir()
        refuse("not_a_pack", CHECKPOINT, ["not a model pack"], pack=pack, names=pack)

    def check(self, name):
        future, out, mention = self.cases[name]
        rc, stdout, stderr = future.result()
        self.assertEqual(rc, 2, stdout + stderr)
        self.assertRegex(stderr, r"(?m)^error: ")
        error = [line for line in stderr.splitlines() if line.startswith("error: ")]
        self.assertEqual(len(error), 1, stderr)
        self.assertFalse(stderr[stderr.index("error: "):].rstrip("\n").count("\n"), "error message is not one line")
        for text in mention:
            self.assertIn(str(text), error[0])
        self.assertTrue(not out.exists() or not os.listdir(out), f"output left in {out}")  # temporaries too

    def test_missing_file(self):
        self.check("missing_file")

    def test_not_a_checkpoint(self):
        self.check("not_a_checkpoint")

    def test_ted_gesture_evaluator_is_refused(self):
        self.check("ted_gesture")

    def test_fc_mu_head_is_refused(self):
        self.check("fc_mu_bare")

    def test_pose_dim_must_match_the_pack(self):
        self.check("pose_dim_vs_pack")

    def test_pose_dim_entry_must_match_the_weights(self):
        self.check("pose_dim_entry")

    def test_missing_key_is_named(self):
        self.check("missing_key")

    def test_wrong_shape_is_named(self):
        self.check("wrong_shape")

    def test_unexpected_key_is_named(self):
        self.check("unexpected_key")

    def test_non_finite_weights(self):
        self.check("nan")

    def test_pack_without_manifest(self):
        self.check("not_a_pack")

    def test_non_empty_output_is_refused(self):
        out = TMP / "occupied"
        out.mkdir()
        (out / "manifest.json").write_text("{}")
        rc, _, stderr = run_converter("--checkpoint", CHECKPOINT, "--pack", PACK, "--out", out)
        self.assertEqual(rc, 2, stderr)
        self.assertIn(f"error: {out}: directory is not empty", stderr)
        self.assertEqual(sorted(os.listdir(out)), ["manifest.json"])
        self.assertEqual((out / "manifest.json").read_text(), "{}")


if __name__ == "__main__":
    unittest.main(verbosity=2)

#!/usr/bin/python3
"""Convert the official FGD evaluator checkpoint (TED Expressive) into a C2G2 FGD network directory.

The official TED Expressive evaluator is HA2G's motion autoencoder: a torch.save'd dict
with 'pose_dim' (126), 'latent_dim' and 'motion_ae', the MotionAE state dict. Its encoder
(PoseEncoderConv, spec section 9.2) is the FGD feature network; this tool stores it under the
names that `c2g2 eval --fgd DIR` loads (sdk/runtime/model/fgd_autoencoder.cpp):

  official (motion_ae)               ours (weights.safetensors)
  encoder.net.{0,1,2}.0.*            encoder.net.{0,1,2}.conv.*    Conv1d k3 s1, k3 s1, k4 s2
  encoder.net.{0,1,2}.1.*            encoder.net.{0,1,2}.norm.*    BatchNorm1d
  encoder.net.3.*                    encoder.net.3.*               Conv1d 64 -> 32, k3
  encoder.out_net.0 / .1             encoder.out_net.0 / .1        Linear 384 -> 256, BatchNorm1d 256
  encoder.out_net.3 / .4             encoder.out_net.2 / .3        Linear 256 -> 128, BatchNorm1d 128
  encoder.out_net.6                  encoder.out_net.4             Linear 128 -> latent_dim

The official out_net.2 and out_net.5 are "LeakyReLU(True)", a negative slope of True == 1: an
identity without parameters, which our encoder leaves out. The decoder.* entries only trained
the autoencoder and are not converted.

The network works in a model space (unit bone directions minus mean_dir_vec); the manifest
takes skeleton and mean_dir_vec from the model pack given with --pack.

The TED Gesture evaluator (Yoon et al. EmbeddingNet, checkpoint entry 'gen_dict') is refused:
its feature is the output of a further fc_mu Linear(32, 32) that our encoder has no layer for.

Needs only Python 3, numpy and PyTorch. Exit status: 0 written, 1 bad input or output problem
(nothing written).
"""

import argparse
import json
import math
import os
import sys

try:
    import numpy  # noqa: F401  (needed by convert_official_checkpoint)
    import torch
except ImportError as missing:
    print(f"error: {missing.name} is not installed for {sys.executable}; this tool needs PyTorch and numpy "
          f"(Debian: apt install python3-torch python3-numpy, then run it with /usr/bin/python3)", file=sys.stderr)
    sys.exit(2)

sys.path.insert(0, os.path.dirname(os.path.abspath(__file__)))
import convert_official_checkpoint as official  # noqa: E402  (the restricted checkpoint loader and writers)

FORMAT = "c2g2-fgd-network"
FORMAT_VERSION = 1
CONVERTED_BY = "tools/convert/convert_official_fgd.py"
SOURCE = "official TED Expressive FGD evaluator (HA2G motion autoencoder, MotionAE)"
FAILED = 2  # exit status for bad input or an output problem, as convert_official_checkpoint.py

FRAMES = 34  # the evaluator's clip length; the 384-wide flatten is 32 channels x 12 frames of 34
CONV_CHANNELS = (32, 64, 64)
FINAL_CHANNELS = 32
HIDDEN = (256, 128)


def conv_frames(frames):
    """Frames left after the convolutions: -2, -2, (. - 4) / 2 + 1, -2."""
    return (frames - 4 - 4) // 2 + 1 - 2


class Fail(official.ConversionError):
    pass


# ---------------------------------------------------------------------------
# The two layouts and the key map between them

def official_encoder_layout(pose_dim, latent_dim):
    """The encoder.* entries of the official MotionAE state dict, in module order."""
    L = official.Layout()
    c_in = pose_dim
    for i, c_out in enumerate(CONV_CHANNELS):
        L.conv1d(f"encoder.net.{i}.0", c_out, c_in, 4 if i == 2 else 3)
        L.batch_norm(f"encoder.net.{i}.1", c_out)
        c_in = c_out
    L.conv1d("encoder.net.3", FINAL_CHANNELS, c_in, 3)
    flat = FINAL_CHANNELS * conv_frames(FRAMES)
    L.linear("encoder.out_net.0", HIDDEN[0], flat)
    L.batch_norm("encoder.out_net.1", HIDDEN[0])
    L.linear("encoder.out_net.3", HIDDEN[1], HIDDEN[0])
    L.batch_norm("encoder.out_net.4", HIDDEN[1])
    L.linear("encoder.out_net.6", latent_dim, HIDDEN[1])
    return L


# official module prefix -> ours
PREFIX_MAP = {
    **{f"encoder.net.{i}.0.": f"encoder.net.{i}.conv." for i in range(3)},
    **{f"encoder.net.{i}.1.": f"encoder.net.{i}.norm." for i in range(3)},
    "encoder.net.3.": "encoder.net.3.",
    "encoder.out_net.0.": "encoder.out_net.0.",
    "encoder.out_net.1.": "encoder.out_net.1.",
    "encoder.out_net.3.": "encoder.out_net.2.",
    "encoder.out_net.4.": "encoder.out_net.3.",
    "encoder.out_net.6.": "encoder.out_net.4.",
}


def our_key(official_key):
    prefix, _, name = official_key.rpartition(".")
    return PREFIX_MAP[prefix + "."] + name


# ---------------------------------------------------------------------------
# Inputs

def read_pack(pack_dir):
    """skeleton, pose_dim, mean_dir_vec and name of a model pack's manifest.json."""
    path = os.path.join(pack_dir, "manifest.json")
    try:
        with open(path, encoding="utf-8") as f:
            manifest = json.load(f)
    except FileNotFoundError:
        raise Fail(f"{pack_dir}: not a model pack (no manifest.json)") from None
    except (OSError, UnicodeDecodeError, json.JSONDecodeError) as e:
        raise Fail(f"{path}: not a readable JSON manifest ({e})") from None
    if not isinstance(manifest, dict) or manifest.get("format") != official.FORMAT:
        raise Fail(f"{path}: not a model pack manifest (format is not \"{official.FORMAT}\")")
    skeleton, pose_dim, mean = manifest.get("skeleton"), manifest.get("pose_dim"), manifest.get("mean_dir_vec")
    if skeleton not in official.SKELETONS.values():
        raise Fail(f"{path}: skeleton {skeleton!r} is not one of {sorted(official.SKELETONS.values())}")
    if official._as_int(pose_dim) is None or official.SKELETONS.get(pose_dim) != skeleton:
        raise Fail(f"{path}: pose_dim {pose_dim!r} does not match the skeleton {skeleton}")
    if (not isinstance(mean, list) or len(mean) != pose_dim
            or not all(isinstance(v, (int, float)) and not isinstance(v, bool) and math.isfinite(v) for v in mean)):
        raise Fail(f"{path}: mean_dir_vec must be {pose_dim} finite numbers")
    return {"skeleton": skeleton, "pose_dim": pose_dim, "mean_dir_vec": [float(v) for v in mean],
            "name": manifest.get("name")}


def refuse_ted_gesture(ckpt):
    fc_mu = sorted(k for k in ckpt.state_dict if ".fc_mu." in k or k.startswith("fc_mu."))
    if ckpt.entry == "gen_dict" or fc_mu:
        found = "'gen_dict' entry" if ckpt.entry == "gen_dict" else f"fc_mu layer ({official._some(fc_mu)})"
        raise Fail(f"{ckpt.path}: TED Gesture FGD weights are not supported yet: this is the Yoon et al. "
                   f"EmbeddingNet evaluator ({found}), whose feature is the output of an extra fc_mu "
                   f"Linear(32, 32) after the encoder, and the SDK's FGD encoder has no layer for it "
                   f"(only the TED Expressive MotionAE evaluator, entry 'motion_ae', converts)")


def check_state_dict(ckpt):
    """Returns (pose_dim, latent_dim, official encoder layout, encoder state dict in float32/int64) after
    checking every key, shape and dtype."""
    sd = ckpt.state_dict
    shapes = official._Shapes(sd, "", ckpt.path)
    pose_dim = shapes.dim("encoder.net.0.0.weight", 3, 1)
    latent_dim = shapes.dim("encoder.out_net.6.weight", 2, 0)
    layout = official_encoder_layout(pose_dim, latent_dim)
    # decoder.* only trained the autoencoder: ignored. Anything else must be the encoder, exactly.
    checked = {k: v for k, v in sd.items() if not k.startswith("decoder.")}
    for key, value in checked.items():  # any float precision and integer counter becomes ours
        if isinstance(value, torch.Tensor) and key in layout.entries:
            wanted = layout.entries[key][1]
            if wanted == "int64" and not value.is_floating_point() and not value.is_complex() \
                    and value.dtype != torch.bool:
                checked[key] = value.to(torch.int64)
            elif wanted == "float32" and value.is_floating_point():
                checked[key] = value.to(torch.float32)
    official.check_layout(checked, layout, ckpt.path,
                          f"TED Expressive MotionAE encoder (pose_dim {pose_dim}, latent_dim {latent_dim})")
    return pose_dim, latent_dim, layout, checked


def convert(args):
    """Validates everything, then returns (manifest, [(name, tensor)]) without writing anything."""
    pack = read_pack(args.pack)
    ckpt = official.load_checkpoint(args.checkpoint, entries=("motion_ae", "gen_dict"))
    if ckpt.stood_in:
        print(f"note: {ckpt.path}: read without the official code; not needed for the weights, "
              f"{official._some(sorted(ckpt.stood_in))} became inert stand-ins", file=sys.stderr)
    refuse_ted_gesture(ckpt)
    if not any(k.startswith("encoder.") for k in ckpt.state_dict):
        raise Fail(f"{ckpt.path}: holds no encoder.* weights; not an official TED Expressive FGD evaluator "
                   f"(a MotionAE checkpoint with 'pose_dim', 'latent_dim' and 'motion_ae')")
    pose_dim, latent_dim, layout, sd = check_state_dict(ckpt)

    if ckpt.pose_dim is not None and ckpt.pose_dim != pose_dim:
        raise Fail(f"{ckpt.path}: its pose_dim entry says {ckpt.pose_dim} but the weights take {pose_dim}")
    stated_latent = official._as_int((ckpt.meta or {}).get("latent_dim"))
    if stated_latent is not None and stated_latent != latent_dim:
        raise Fail(f"{ckpt.path}: its latent_dim entry says {stated_latent} but the weights give {latent_dim}")
    if pose_dim != pack["pose_dim"]:
        raise Fail(f"{ckpt.path}: the evaluator takes pose_dim {pose_dim} but the model pack {args.pack} is "
                   f"{pack['skeleton']} with pose_dim {pack['pose_dim']}")

    tensors = [(our_key(k), sd[k].detach().contiguous()) for k in layout.entries]
    nonfinite = [name for name, t in tensors if t.is_floating_point() and not bool(torch.isfinite(t).all())]
    if nonfinite:
        raise Fail(f"{ckpt.path}: NaN or infinite values in {official._some(nonfinite)}")

    official_mean = official.MEAN_DIR_VEC[pack["skeleton"]]
    if max(abs(a - b) for a, b in zip(pack["mean_dir_vec"], official_mean)) > 1e-5:
        official.warn(f"{args.pack}: its mean_dir_vec is not the official {pack['skeleton']} one that the evaluator "
                      f"was trained with; the network is recorded in the pack's model space, as `c2g2 eval` "
                      f"requires, but its FGD is not comparable with the paper's")

    manifest = {
        "format": FORMAT,
        "format_version": FORMAT_VERSION,
        "name": args.name or f"official-{pack['skeleton'].replace('_', '-')}-fgd",
        "skeleton": pack["skeleton"],
        "pose_dim": pose_dim,
        "frames": FRAMES,
        "feature_dim": latent_dim,
        "mean_dir_vec": pack["mean_dir_vec"],
        "provenance": {
            "source": SOURCE,
            "converted_by": CONVERTED_BY,
            "created": official.created_timestamp(),
            "checkpoint": {"path": args.checkpoint, "sha256": ckpt.sha256, "entry": ckpt.entry,
                           "epoch": ckpt.epoch},
            "model_pack": {"path": args.pack, "name": pack["name"]},
            "feature": "encoder output (official encoder.out_net.6), eval mode",
        },
    }
    return manifest, tensors


# ---------------------------------------------------------------------------

def check_output_dir(path):
    if os.path.exists(path) and not os.path.isdir(path):
        raise Fail(f"{path}: exists and is not a directory")
    if os.path.isdir(path) and os.listdir(path):
        raise Fail(f"{path}: directory is not empty; give a new or empty --out directory")


def parse_args(argv):
    parser = argparse.ArgumentParser(
        description="Convert the official TED Expressive FGD evaluator (HA2G MotionAE checkpoint) into a C2G2 "
                    "FGD network directory (manifest.json + weights.safetensors) for `c2g2 eval --fgd DIR`.",
        epilog="Example: %(prog)s --checkpoint ted_expressive_fgd.bin --pack packs/ted_expressive "
               "--out fgd/ted_expressive. See docs/official_weights.md.")
    parser.add_argument("--checkpoint", required=True, metavar="FILE",
                        help="the evaluator checkpoint ('pose_dim', 'latent_dim', 'motion_ae')")
    parser.add_argument("--pack", required=True, metavar="MODEL_PACK_DIR",
                        help="model pack whose skeleton and mean_dir_vec (model space) the network is used in")
    parser.add_argument("--out", required=True, metavar="DIR", help="output directory (new or empty)")
    parser.add_argument("--name", help="network name recorded in the manifest (default: official-<skeleton>-fgd)")
    return parser.parse_args(argv)


def main(argv=None):
    args = parse_args(argv)
    try:
        check_output_dir(args.out)
        manifest, tensors = convert(args)
        official.write_pack(args.out, manifest, tensors, metadata={"format": FORMAT})
    except official.ConversionError as e:  # one line: a layout mismatch lists its problems on several
        print("error: " + "; ".join(line.strip() for line in str(e).splitlines() if line.strip()), file=sys.stderr)
        return FAILED
    except OSError as e:  # e.g. the output's parent cannot be created
        print(f"error: {args.out}: cannot write the FGD network ({e})", file=sys.stderr)
        return FAILED
    print(f"wrote {args.out}: {manifest['skeleton']}, pose_dim {manifest['pose_dim']}, "
          f"feature_dim {manifest['feature_dim']}, {len(tensors)} tensors")
    return 0


if __name__ == "__main__":
    sys.exit(main())

#!/usr/bin/python3
"""Convert the official C2G2 PyTorch checkpoints into a C2G2 model pack.

A model pack is a directory holding `weights.safetensors` and `manifest.json`
(assets_schema/model_pack.schema.json describes the manifest). The pack keeps

  vqvae.*                    the VQ-VAE, taken from the latent-diffusion checkpoint,
  null_cond_emb, audio_encoder.*, diffusion_net.net.*, diffusion_net.var_sched.*
                             the rest of the latent-diffusion checkpoint, unchanged,
  srd.*                      the speaker-related decoder, when --srd is given.

The latent-diffusion checkpoint registers one VQ-VAE three times (vqvae.*,
diffusion_net.vqvae.*, encoder.*); the copies must be bit-identical and only the
first is stored. Every state dict is checked against the layout that the
official architecture implies for the dimensions read off a few tensors.

Needs only Python 3, numpy and PyTorch; the official C2G2 code is not needed.
Exit status: 0 success (warnings go to stderr), 2 bad input or output problem.
"""

import argparse
import contextlib
import datetime
import hashlib
import inspect
import json
import os
import pickle
import struct
import sys
import types
from collections.abc import Mapping
from dataclasses import dataclass

try:
    import numpy as np
    import torch
except ImportError as missing:
    print(f"error: {missing.name} is not installed for {sys.executable}; this tool needs PyTorch and numpy "
          f"(Debian: apt install python3-torch python3-numpy, then run it with /usr/bin/python3)", file=sys.stderr)
    sys.exit(2)

FORMAT = "c2g2-model-pack"
FORMAT_VERSION = 1
CONVERTED_BY = "tools/convert/convert_official_checkpoint.py"
SOURCE = "official C2G2 checkpoints (GitHub C2G2-Gesture/C2G2)"
DEFAULT_LICENCE = ("Weights of the official C2G2 release; they remain under the terms stated by the "
                   "C2G2 authors (GitHub C2G2-Gesture/C2G2) and by the TED datasets they were trained on.")

N_POSES = 34
N_PRE_POSES = 4
FPS = 15
SAMPLE_RATE = 16000
WINDOW_SAMPLES = round(N_POSES / FPS * SAMPLE_RATE)  # 36267, as the official dataset loader computes it
AUDIO_FEATURES = 32  # WavEncoder output channels; fixed by its architecture
GUIDANCE_SCALE = 1.15
SMOOTHING_T0 = 25
NULL_COND_PROB = 0.1
DEFAULT_DIFFUSION_HEADS = 8  # not visible in any tensor shape

SKELETONS = {126: "ted_expressive", 27: "ted_gesture"}

# mean_dir_vec of the official configs (spec section 2.3): bone direction xyz, bones in skeleton order.
MEAN_DIR_VEC = {
    "ted_gesture": (
        0.0154009, -0.9690125, -0.0884354, -0.0022264, -0.8655276, 0.4342174,
        -0.0035145, -0.8755367, -0.4121039, -0.9236511, 0.3061306, -0.0012415,
        -0.5155854, 0.8129665, 0.0871897, 0.2348464, 0.1846561, 0.8091402,
        0.9271948, 0.2960011, -0.013189, 0.5233978, 0.8092403, 0.0725451,
        -0.2037076, 0.1924306, 0.8196916,
    ),
    "ted_expressive": (
        -0.0737964, -0.9968923, -0.1082858, 0.9111595, 0.2399522, -0.102547,
        -0.8936886, 0.3131501, -0.1039348, 0.2093927, 0.958293, 0.0824881,
        -0.1689021, -0.0353824, -0.7588258, -0.2794763, -0.2495191, -0.614666,
        -0.3877234, 0.005006, -0.5301695, -0.5098616, 0.2257808, 0.0053111,
        -0.2393621, -0.1022204, -0.6583039, -0.4992898, 0.1228059, -0.3292085,
        -0.4753748, 0.2132857, 0.1742853, -0.2062069, 0.2305175, -0.5897119,
        -0.5452555, 0.1303197, -0.2181693, -0.5221036, 0.1211322, 0.1337591,
        -0.2164441, 0.0743345, -0.6464546, -0.5284583, 0.0457585, -0.319634,
        -0.5074904, 0.1537192, 0.1365934, -0.4354402, -0.3836682, -0.3850554,
        -0.4927187, -0.2417618, -0.3054556, -0.3556116, -0.281753, -0.5164358,
        -0.3064435, 0.9284261, -0.067134, 0.2764367, 0.006997, -0.7365526,
        0.2421269, -0.225798, -0.6387642, 0.3788997, 0.0283412, -0.5451686,
        0.5753376, 0.1935219, 0.0632555, 0.2122412, -0.0624179, -0.6755542,
        0.5212831, 0.1043523, -0.345288, 0.5443628, 0.128029, 0.2073687,
        0.2197118, 0.2821399, -0.580695, 0.573988, 0.0786667, -0.2133071,
        0.5532452, -0.0006157, 0.1598754, 0.2093099, 0.124119, -0.6504359,
        0.5465003, 0.0114155, -0.3203954, 0.5512083, 0.0489287, 0.1676814,
        0.4190787, -0.4018607, -0.3912126, 0.4841548, -0.2668508, -0.3557675,
        0.3416916, -0.2419564, -0.5509825, 0.0485515, -0.6343101, -0.6817347,
        -0.4705639, -0.6380668, 0.4641643, 0.4540192, -0.6486361, 0.4604001,
        -0.3256226, 0.1883097, 0.8057457, 0.3257385, 0.1292366, 0.815372,
    ),
}

SAFETENSORS_DTYPES = {torch.float32: ("F32", "<f4"), torch.int64: ("I64", "<i8")}
SCHEDULE_BUFFERS = ("betas", "alphas", "alpha_bars", "sigmas_flex", "sigmas_inflex")
LIST_LIMIT = 8  # how many keys an error or warning names before it summarises


class ConversionError(Exception):
    """A problem with the inputs or the output directory; reported with exit status 2."""


def warn(message):
    print(f"warning: {message}", file=sys.stderr)


def _some(keys, separator=", "):
    keys = list(keys)
    shown = separator.join(keys[:LIST_LIMIT])
    return shown + (f" ... ({len(keys)} in all)" if len(keys) > LIST_LIMIT else "")


# ---------------------------------------------------------------------------
# Loading checkpoints without the official code

_STANDARD_MODULE_NAMES = {"__builtin__": "builtins", "copy_reg": "copyreg"}  # protocol-2 pickles use Python 2 names

# Globals a checkpoint may really need. Everything else (the official Vocab class, but also
# anything a hostile file names, such as os.system) is replaced by an inert stand-in class.
_ALLOWED_GLOBALS = {
    "collections": {"OrderedDict"},
    "argparse": {"Namespace"},
    "builtins": {"set", "frozenset", "slice", "range", "complex", "bytearray"},
    "_codecs": {"encode"},  # how protocol 2 spells bytes
    "torch": {"Size", "device"},
    "torch._utils": {"_rebuild_tensor", "_rebuild_tensor_v2", "_rebuild_parameter",
                     "_rebuild_parameter_with_state"},
    "torch._tensor": {"_rebuild_from_type_v2"},
    "torch.nn.parameter": {"Parameter"},
    "numpy": {"ndarray", "dtype"},
    "numpy.core.multiarray": {"_reconstruct", "scalar"},
    "numpy._core.multiarray": {"_reconstruct", "scalar"},
}


class _StandIn:
    """Takes the place of a class (or function) that the weights do not need."""

    def __new__(cls, *args, **kwargs):
        return object.__new__(cls)

    def __init__(self, *args, **kwargs):
        pass

    def __setstate__(self, state):
        # Keep a dict state readable as attributes (an official args object, say).
        if isinstance(state, dict):
            self.__dict__.update(state)
        else:
            self.__dict__["_state"] = state

    def __repr__(self):
        return f"<stand-in for {type(self).__module__}.{type(self).__qualname__}>"


def _allowed(module, name):
    module = _STANDARD_MODULE_NAMES.get(module, module)
    if name in _ALLOWED_GLOBALS.get(module, ()):
        return True
    # Storage classes and dtypes: plain data, needed by tensors and by a few pickled args.
    return module == "torch" and (name.endswith("Storage") or isinstance(getattr(torch, name, None), torch.dtype))


def _checkpoint_pickle_module(stood_in):
    """A pickle-compatible module whose Unpickler resolves only _ALLOWED_GLOBALS."""
    stand_ins = {}

    class Unpickler(pickle.Unpickler):
        def find_class(self, module, name):
            if _allowed(module, name):
                try:
                    return super().find_class(module, name)
                except (ImportError, AttributeError):
                    pass  # e.g. numpy 2 names under numpy 1: a stand-in is the best we can do
            qualified = f"{module}.{name}"
            stood_in.add(qualified)
            if qualified not in stand_ins:
                stand_ins[qualified] = type(name, (_StandIn,), {"__module__": module, "__qualname__": name})
            return stand_ins[qualified]

    module = types.ModuleType("c2g2_checkpoint_pickle")
    module.__dict__.update({k: v for k, v in vars(pickle).items() if not k.startswith("__")})
    module.Unpickler = Unpickler
    module.load = lambda file, **kwargs: Unpickler(file, **kwargs).load()
    return module


@contextlib.contextmanager
def _torch_uses_pickle_module(module):
    # torch 1.13 (Debian's python3-torch) replaces any pickle_module by the standard pickle
    # module when weights_only is false; pointing torch.serialization's own reference at our
    # module makes the restricted Unpickler apply whichever way a torch version behaves.
    saved = torch.serialization.pickle
    torch.serialization.pickle = module
    try:
        yield
    finally:
        torch.serialization.pickle = saved


@dataclass
class Checkpoint:
    path: str
    state_dict: dict
    epoch: object  # int or None
    args: object  # the official argparse namespace, or None
    pose_dim: object  # the latent checkpoint's top-level pose_dim entry, or None
    sha256: str
    stood_in: set
    entry: object = None  # the top-level entry that held the state dict; None for a bare state dict
    meta: Mapping = None  # the checkpoint's top-level entries ({} for a bare state dict)


def _sha256(path):
    digest = hashlib.sha256()
    with open(path, "rb") as f:
        for block in iter(lambda: f.read(1 << 20), b""):
            digest.update(block)
    return digest.hexdigest()


def _as_int(value):
    return int(value) if isinstance(value, (int, np.integer)) and not isinstance(value, bool) else None


def load_checkpoint(path, entries=("state_dict",)):
    """Reads a checkpoint: a dict whose first present key of `entries` holds the state dict, or a bare state dict."""
    if not os.path.isfile(path):
        raise ConversionError(f"{path}: no such file")
    stood_in = set()
    module = _checkpoint_pickle_module(stood_in)
    kwargs = {"map_location": "cpu", "pickle_module": module}
    if "weights_only" in inspect.signature(torch.load).parameters:
        kwargs["weights_only"] = False  # the restricted Unpickler above does that job
    try:
        with _torch_uses_pickle_module(module):
            obj = torch.load(path, **kwargs)
    except Exception as e:  # torch raises RuntimeError, UnpicklingError, EOFError, ... for bad files
        raise ConversionError(f"{path}: not a readable PyTorch checkpoint ({type(e).__name__}: {e})") from None

    entry = next((e for e in entries if e in obj), None) if isinstance(obj, Mapping) else None
    if entry is not None:
        state_dict, meta = obj[entry], obj
    elif isinstance(obj, Mapping) and obj and all(isinstance(v, torch.Tensor) for v in obj.values()):
        state_dict, meta = obj, {}
    else:
        names = " or ".join(f"'{e}'" for e in entries)
        raise ConversionError(f"{path}: neither a checkpoint with a {names} entry nor a bare state dict "
                              f"(it holds a {type(obj).__name__})")
    if not isinstance(state_dict, Mapping) or not all(isinstance(k, str) for k in state_dict):
        raise ConversionError(f"{path}: '{entry or 'state_dict'}' is not a mapping from names to tensors")
    return Checkpoint(path, dict(state_dict), _as_int(meta.get("epoch")), meta.get("args"),
                      _as_int(meta.get("pose_dim")), _sha256(path), stood_in, entry, meta)


def guess_kind(state_dict):
    if any(k.startswith("diffusion_net.") for k in state_dict):
        return "latent-diffusion"
    if "decoder.emb.conv1.weight" in state_dict:
        return "SRD"
    if "encoder.conv_in.weight" in state_dict:
        return "VQ-VAE"
    return None


KIND_OPTIONS = {"latent-diffusion": ("a latent-diffusion", "--ldm"), "SRD": ("an SRD", "--srd"),
                "VQ-VAE": ("a VQ-VAE", "--vqvae")}


def require_kind(ckpt, kind, option):
    found = guess_kind(ckpt.state_dict)
    if found != kind:
        what = (f"looks like {KIND_OPTIONS[found][0]} checkpoint (pass it with {KIND_OPTIONS[found][1]})"
                if found else "is not a C2G2 checkpoint")
        raise ConversionError(f"{ckpt.path}: given as {option} but {what}")


# ---------------------------------------------------------------------------
# Expected state-dict layouts, in the order the official modules produce them

class Layout:
    def __init__(self):
        self.entries = {}  # key -> (shape, dtype name)

    def add(self, key, shape, dtype="float32"):
        self.entries[key] = (tuple(shape), dtype)

    def linear(self, prefix, out, inp):
        self.add(f"{prefix}.weight", (out, inp))
        self.add(f"{prefix}.bias", (out,))

    def conv1d(self, prefix, out, inp, kernel):
        self.add(f"{prefix}.weight", (out, inp, kernel))
        self.add(f"{prefix}.bias", (out,))

    def layer_norm(self, prefix, width):
        self.add(f"{prefix}.weight", (width,))
        self.add(f"{prefix}.bias", (width,))

    def batch_norm(self, prefix, width):
        self.layer_norm(prefix, width)
        self.add(f"{prefix}.running_mean", (width,))
        self.add(f"{prefix}.running_var", (width,))
        self.add(f"{prefix}.num_batches_tracked", (), "int64")

    def resnet_block(self, prefix, c_in, c_out):
        self.layer_norm(f"{prefix}.norm1", c_in)
        self.linear(f"{prefix}.conv1", c_out, c_in)
        self.layer_norm(f"{prefix}.norm2", c_out)
        self.linear(f"{prefix}.conv2", c_out, c_out)
        if c_in != c_out:
            self.linear(f"{prefix}.nin_shortcut", c_out, c_in)

    def vit_blocks(self, prefix, width, depth):
        for i in range(depth):
            p = f"{prefix}.{i}"
            self.layer_norm(f"{p}.norm1", width)
            self.linear(f"{p}.attn.qkv", 3 * width, width)
            self.linear(f"{p}.attn.proj", width, width)
            self.layer_norm(f"{p}.norm2", width)
            self.linear(f"{p}.mlp.fc1", 4 * width, width)
            self.linear(f"{p}.mlp.fc2", width, 4 * width)

    def transformer_encoder(self, prefix, width, depth, n_poses):
        self.add(f"{prefix}.pos_embedding", (1, n_poses, width))
        self.linear(f"{prefix}.linear", width, width)
        self.vit_blocks(f"{prefix}.blocks", width, depth)
        self.layer_norm(f"{prefix}.norm", width)
        self.linear(f"{prefix}.out.0", width, width)
        self.linear(f"{prefix}.out.2", width, width)

    def include(self, prefix, other, only=""):
        for key, entry in other.entries.items():
            if key.startswith(only):
                self.entries[prefix + key] = entry


ENCODER_CH_MULT = (1, 2, 4)
DECODER_CH_MULT = (1, 2, 3)
NUM_RES_BLOCKS = 2


@dataclass(frozen=True)
class VQDims:
    """Dimensions of a VQModel / CondVQModel; cond_* are 0 for the plain VQModel."""
    pose_dim: int
    hidden_channels: int
    latent_dim: int
    codebook_size: int
    n_poses: int
    encoder_depth: int
    decoder_depth: int
    disc_channels: int
    disc_kernel: int
    cond_emb: int = 0
    cond_dim: int = 0

    def core(self):
        """What the diffusion model and an SRD fed with its latents must agree on."""
        return (self.pose_dim, self.hidden_channels, self.latent_dim, self.codebook_size, self.n_poses)

    def describe(self):
        text = (f"pose_dim {self.pose_dim}, hidden channels {self.hidden_channels}, latent {self.latent_dim}, "
                f"codebook {self.codebook_size}, {self.n_poses} frames")
        return text + (f", speaker code {self.cond_dim}" if self.cond_dim else "")


def vq_layout(dims):
    L = Layout()
    ch, d, D = dims.hidden_channels, dims.latent_dim, dims.pose_dim
    L.linear("encoder.conv_in", ch, D)
    c_in = ch
    for level, mult in enumerate(ENCODER_CH_MULT):
        for b in range(NUM_RES_BLOCKS):
            L.resnet_block(f"encoder.down.{level}.block.{b}", c_in, ch * mult)
            c_in = ch * mult
    L.resnet_block("encoder.mid.block_1", c_in, c_in)  # constructed but never run
    L.resnet_block("encoder.mid.block_2", c_in, c_in)
    L.layer_norm("encoder.norm_out", c_in)
    L.linear("encoder.conv_out", d, c_in)
    L.transformer_encoder("encoder.out_transencoder", d, dims.encoder_depth, dims.n_poses)

    top = ch * DECODER_CH_MULT[-1]
    decoder_width = d + dims.cond_dim  # the SRD appends its speaker code to the latent
    L.linear("decoder.conv_in", top, decoder_width)
    L.resnet_block("decoder.mid.block_1", top, top)
    L.resnet_block("decoder.mid.block_2", top, top)
    for level, mult in enumerate(DECODER_CH_MULT):
        c_in = ch * DECODER_CH_MULT[level + 1] if level + 1 < len(DECODER_CH_MULT) else top
        for b in range(NUM_RES_BLOCKS + 1):
            L.resnet_block(f"decoder.up.{level}.block.{b}", c_in if b == 0 else ch * mult, ch * mult)
    L.layer_norm("decoder.norm_out", ch)
    L.linear("decoder.conv_out", D, ch)
    if dims.cond_dim:
        L.resnet_block("decoder.emb", D, dims.cond_emb)
        L.resnet_block("decoder.linear_cond.0", dims.cond_emb, dims.cond_dim)
        L.resnet_block("decoder.linear_cond.1", dims.cond_dim, dims.cond_dim)
    L.transformer_encoder("decoder.out_transencoder", decoder_width, dims.decoder_depth, dims.n_poses)

    # PatchGAN discriminator of the training loss (3 strided layers, channels capped at 8x).
    nf = dims.disc_channels
    L.conv1d("loss.discriminator.main.0", nf, D, dims.disc_kernel)
    index = 2
    for n in range(1, 4):
        prev, nf = nf, dims.disc_channels * min(2 ** n, 8)
        L.conv1d(f"loss.discriminator.main.{index}", nf, prev, dims.disc_kernel)
        L.batch_norm(f"loss.discriminator.main.{index + 1}", nf)
        index += 3
    L.conv1d(f"loss.discriminator.main.{index}", 1, nf, dims.disc_kernel)

    L.add("quantize.codebook", (dims.codebook_size, d))
    L.conv1d("quant_conv", d, d, 1)
    L.conv1d("post_quant_conv", d, d, 1)
    return L


@dataclass(frozen=True)
class LDMDims:
    vq: VQDims
    hidden_dim: int
    depth: int
    decoder_depth: int
    head_hidden: int
    num_steps: int


def ldm_layout(dims):
    vq = vq_layout(dims.vq)
    d, H = dims.vq.latent_dim, dims.hidden_dim
    context = d + AUDIO_FEATURES
    L = Layout()
    L.add("null_cond_emb", (1, context))
    L.include("vqvae.", vq)
    audio = [(1, 16), (16, 32), (32, 64), (64, AUDIO_FEATURES)]  # WavEncoder convs, kernel 15
    for i, (c_in, c_out) in enumerate(audio):
        L.conv1d(f"audio_encoder.feat_extractor.{3 * i}", c_out, c_in, 15)
        if i < len(audio) - 1:
            L.batch_norm(f"audio_encoder.feat_extractor.{3 * i + 1}", c_out)
    net = "diffusion_net.net"
    L.add(f"{net}.pos_embedding", (1, dims.vq.n_poses, H))
    L.linear(f"{net}.linear", H, d + 3 + context)  # [x_t, beta, sin beta, cos beta, context]
    L.vit_blocks(f"{net}.blocks", H, dims.depth)
    L.layer_norm(f"{net}.norm", H)
    L.vit_blocks(f"{net}.decoder_blocks", H, dims.decoder_depth)
    L.layer_norm(f"{net}.decoder_norm", H)
    L.linear(f"{net}.out.0", dims.head_hidden, H)
    L.linear(f"{net}.out.2", d, dims.head_hidden)
    for name in SCHEDULE_BUFFERS:
        L.add(f"diffusion_net.var_sched.{name}", (dims.num_steps + 1,))
    L.include("diffusion_net.vqvae.", vq)
    L.include("", vq, only="encoder.")  # the VQ-VAE's encoder, registered once more at the top level
    return L


# ---------------------------------------------------------------------------
# Inferring dimensions and checking a state dict against its layout

def _sub(state_dict, prefix):
    return {k[len(prefix):]: v for k, v in state_dict.items() if k.startswith(prefix)}


class _Shapes:
    """Reads dimensions off named tensors of one (prefixed) state dict, naming the key on failure."""

    def __init__(self, state_dict, prefix, source):
        self.sd, self.prefix, self.source = state_dict, prefix, source

    def dim(self, key, ndim, axis):
        t = self.sd.get(key)
        if not isinstance(t, torch.Tensor) or t.dim() != ndim:
            got = ("is missing" if t is None else f"has shape {list(t.shape)}" if isinstance(t, torch.Tensor)
                   else f"is a {type(t).__name__}, not a tensor")
            raise ConversionError(f"{self.source}: {self.prefix}{key} {got}; the model's dimensions are read "
                                  f"off this {ndim}-D tensor")
        return int(t.shape[axis])

    def count(self, prefix):
        """Number of sub-modules prefix.0, prefix.1, ... (gaps show up as missing keys later)."""
        found = {k[len(prefix):].split(".", 1)[0] for k in self.sd if k.startswith(prefix)}
        indices = [int(i) for i in found if i.isdigit()]
        return max(indices) + 1 if indices else 0


def infer_vq_dims(state_dict, prefix, source, conditional):
    s = _Shapes(_sub(state_dict, prefix), prefix, source)
    return VQDims(
        pose_dim=s.dim("encoder.conv_in.weight", 2, 1),
        hidden_channels=s.dim("encoder.conv_in.weight", 2, 0),
        latent_dim=s.dim("quant_conv.weight", 3, 0),
        codebook_size=s.dim("quantize.codebook", 2, 0),
        n_poses=s.dim("encoder.out_transencoder.pos_embedding", 3, 1),
        encoder_depth=s.count("encoder.out_transencoder.blocks."),
        decoder_depth=s.count("decoder.out_transencoder.blocks."),
        disc_channels=s.dim("loss.discriminator.main.0.weight", 3, 0),
        disc_kernel=s.dim("loss.discriminator.main.0.weight", 3, 2),
        cond_emb=s.dim("decoder.emb.conv1.weight", 2, 0) if conditional else 0,
        cond_dim=s.dim("decoder.linear_cond.1.conv2.weight", 2, 0) if conditional else 0,
    )


def infer_ldm_dims(state_dict, source):
    s = _Shapes(state_dict, "", source)
    return LDMDims(
        vq=infer_vq_dims(state_dict, "vqvae.", source, conditional=False),
        hidden_dim=s.dim("diffusion_net.net.linear.weight", 2, 0),
        depth=s.count("diffusion_net.net.blocks."),
        decoder_depth=s.count("diffusion_net.net.decoder_blocks."),
        head_hidden=s.dim("diffusion_net.net.out.0.weight", 2, 0),
        num_steps=s.dim("diffusion_net.var_sched.betas", 1, 0) - 1,
    )


def check_layout(state_dict, layout, source, description):
    problems = []
    missing = [k for k in layout.entries if k not in state_dict]
    unexpected = [k for k in state_dict if k not in layout.entries]
    if missing:
        problems.append(f"missing keys: {_some(missing)}")
    if unexpected:
        problems.append(f"unexpected keys: {_some(unexpected)}")
    wrong = []
    for key, (shape, dtype) in layout.entries.items():
        t = state_dict.get(key)
        if t is None:
            continue
        if not isinstance(t, torch.Tensor):
            wrong.append(f"{key} is a {type(t).__name__}, not a tensor")
            continue
        got = str(t.dtype).replace("torch.", "")
        if got != dtype:
            wrong.append(f"{key} has dtype {got}, expected {dtype}")
        elif tuple(t.shape) != shape:
            wrong.append(f"{key} has shape {list(t.shape)}, expected {list(shape)}")
    if wrong:
        problems.append(_some(wrong, separator="; "))
    if problems:
        raise ConversionError(f"{source}: does not match the {description} layout\n  " + "\n  ".join(problems))


def _bit_equal(a, b):
    if a.shape != b.shape or a.dtype != b.dtype:
        return False
    if a.dtype == torch.float32:  # compare bits, so that NaNs and signed zeros count too
        a, b = a.contiguous().view(torch.int32), b.contiguous().view(torch.int32)
    return torch.equal(a, b)


def differing_keys(sd_a, prefix_a, sd_b, prefix_b, keys):
    return [k for k in keys if not _bit_equal(sd_a[prefix_a + k], sd_b[prefix_b + k])]


# ---------------------------------------------------------------------------
# Variance schedule and other manifest values

def shortest_float32(value):
    """The shortest decimal that reads back as the same float32 (so 1e-4 stays 0.0001)."""
    return float(np.format_float_positional(np.float32(value), unique=True, trim="-"))


def linear_schedule(num_steps, beta_1, beta_T):
    """The official VarianceSchedule buffers, computed in float32 the way the official code does."""
    betas = torch.cat([torch.zeros(1), torch.linspace(beta_1, beta_T, num_steps)])
    alphas = 1 - betas
    log_alpha_bars = torch.log(alphas).numpy().copy()
    for i in range(1, len(log_alpha_bars)):  # sequential float32 sums (torch.cumsum would add in double)
        log_alpha_bars[i] += log_alpha_bars[i - 1]
    alpha_bars = torch.exp(torch.from_numpy(log_alpha_bars))
    inflex = torch.zeros_like(betas)
    inflex[1:] = (1 - alpha_bars[:-1]) / (1 - alpha_bars[1:]) * betas[1:]
    return dict(zip(SCHEDULE_BUFFERS, (betas, alphas, alpha_bars, torch.sqrt(betas), torch.sqrt(inflex))))


def check_schedule(state_dict, source):
    """Returns (beta_1, beta_T) and warns when the stored buffers are not that linear schedule."""
    stored = {n: state_dict[f"diffusion_net.var_sched.{n}"] for n in SCHEDULE_BUFFERS}
    betas = stored["betas"]
    beta_1, beta_T = shortest_float32(betas[1]), shortest_float32(betas[-1])
    expected = linear_schedule(len(betas) - 1, beta_1, beta_T)
    for name in SCHEDULE_BUFFERS:
        a, b = stored[name].double(), expected[name].double()
        if not torch.allclose(a, b, rtol=1e-5, atol=1e-8):
            warn(f"{source}: diffusion_net.var_sched.{name} is not the linear schedule "
                 f"{beta_1}..{beta_T} over {len(betas) - 1} steps (largest difference "
                 f"{(a - b).abs().max().item():.3g}); the pack keeps the stored buffers")
    return beta_1, beta_T


def _flat_numbers(value):
    if isinstance(value, (list, tuple)):
        out = []
        for v in value:
            sub = _flat_numbers(v)
            if sub is None:
                return None
            out.extend(sub)
        return out
    if isinstance(value, (int, float, np.floating, np.integer)) and not isinstance(value, bool):
        return [float(value)]
    return None


def mean_dir_vec(skeleton, pose_dim, npy_path, ldm):
    if npy_path:
        try:
            array = np.load(npy_path, allow_pickle=False)
        except (OSError, ValueError) as e:
            raise ConversionError(f"{npy_path}: not a readable .npy file ({e})") from None
        if array.dtype.kind != "f" or array.size != pose_dim or not np.all(np.isfinite(array)):
            raise ConversionError(f"{npy_path}: needs {pose_dim} finite numbers for mean_dir_vec, "
                                  f"found {array.dtype} {list(array.shape)}")
        values = [float(np.format_float_positional(v, unique=True, trim="-")) for v in array.ravel()]
        origin = npy_path
    else:
        values = list(MEAN_DIR_VEC[skeleton])
        origin = f"the {skeleton} table of the official configs"
    # The official args carry the config's mean_dir_vec: a second opinion worth checking.
    from_args = _flat_numbers(getattr(ldm.args, "mean_dir_vec", None))
    if from_args is not None and (len(from_args) != pose_dim
                                  or max(abs(a - b) for a, b in zip(from_args, values)) > 1e-6):
        warn(f"{ldm.path}: args.mean_dir_vec differs from {origin}, which the pack uses "
             f"(pass --mean-dir-vec FILE.npy to choose another)")
    return values


def input_record(ckpt):
    if ckpt is None:
        return None
    return {"file": os.path.basename(ckpt.path), "sha256": ckpt.sha256, "epoch": ckpt.epoch}


def created_timestamp():
    # SOURCE_DATE_EPOCH lets a build reproduce a pack byte for byte.
    epoch = os.environ.get("SOURCE_DATE_EPOCH")
    when = (datetime.datetime.fromtimestamp(int(epoch), datetime.timezone.utc) if epoch and epoch.isdigit()
            else datetime.datetime.now(datetime.timezone.utc))
    return when.replace(microsecond=0).strftime("%Y-%m-%dT%H:%M:%SZ")


# ---------------------------------------------------------------------------
# Conversion

DUPLICATE_PREFIXES = ("diffusion_net.vqvae.", "encoder.")


def check_duplicates(ldm, vq_keys):
    """The official model registers one VQ-VAE as vqvae, diffusion_net.vqvae and (its encoder) encoder."""
    encoder_keys = [k[len("encoder."):] for k in vq_keys if k.startswith("encoder.")]
    for duplicate, original, keys in (("diffusion_net.vqvae.", "vqvae.", vq_keys),
                                      ("encoder.", "vqvae.encoder.", encoder_keys)):
        differ = differing_keys(ldm.state_dict, duplicate, ldm.state_dict, original, keys)
        if differ:
            raise ConversionError(f"{ldm.path}: the {duplicate}* copy of the VQ-VAE is not identical to "
                                  f"{original}* (the official model registers one module under both names); "
                                  f"differing: {_some(duplicate + k for k in differ)}")


def check_vqvae_checkpoint(vq, ldm, ldm_vq_dims, vq_keys):
    """The separate VQ-VAE file is only compared: the official pipeline overwrites it with the LDM's copy."""
    dims = infer_vq_dims(vq.state_dict, "", vq.path, conditional=False)
    check_layout(vq.state_dict, vq_layout(dims), vq.path, f"VQ-VAE ({dims.describe()})")
    if dims != ldm_vq_dims:
        warn(f"{vq.path}: this VQ-VAE ({dims.describe()}) is not the one inside {ldm.path} "
             f"({ldm_vq_dims.describe()}); the pack uses the latter, as the official code does")
        return
    differ = differing_keys(vq.state_dict, "", ldm.state_dict, "vqvae.", vq_keys)
    if differ:
        warn(f"{vq.path}: differs from the vqvae.* weights of {ldm.path} in {_some(differ)}; "
             f"the pack uses the latter, which overwrite it in the official pipeline")


def check_srd_checkpoint(srd, ldm, ldm_vq_dims, vq_keys):
    dims = infer_vq_dims(srd.state_dict, "", srd.path, conditional=True)
    check_layout(srd.state_dict, vq_layout(dims), srd.path, f"SRD ({dims.describe()})")
    if dims.core() != ldm_vq_dims.core():
        raise ConversionError(f"{srd.path}: this SRD ({dims.describe()}) cannot decode the latents of "
                              f"{ldm.path} ({ldm_vq_dims.describe()})")
    # The SRD is fine-tuned with the VQ-VAE's encoder frozen; another encoder means another latent space.
    if dims.encoder_depth == ldm_vq_dims.encoder_depth:
        shared = [k for k in vq_keys if k.startswith(("encoder.", "quant_conv."))]
        differ = differing_keys(srd.state_dict, "", ldm.state_dict, "vqvae.", shared)
        if differ:
            warn(f"{srd.path}: its encoder differs from the VQ-VAE of {ldm.path} ({_some(differ)}); "
                 f"it was probably fine-tuned from another VQ-VAE and may decode these latents poorly")
    return dims

def convert(args):
    """Validates everything, then returns (manifest, [(name, tensor)]) without writing anything."""
    ldm = load_checkpoint(args.ldm)
    require_kind(ldm, "latent-diffusion", "--ldm")
    vq = load_checkpoint(args.vqvae) if args.vqvae else None
    if vq:
        require_kind(vq, "VQ-VAE", "--vqvae")
    srd = load_checkpoint(args.srd) if args.srd else None
    if srd:
        require_kind(srd, "SRD", "--srd")
    for ckpt in (ldm, vq, srd):
        if ckpt and ckpt.stood_in:
            print(f"note: {ckpt.path}: read without the official code; not needed for the weights, "
                  f"{_some(sorted(ckpt.stood_in))} became inert stand-ins", file=sys.stderr)

    dims = infer_ldm_dims(ldm.state_dict, ldm.path)
    ldm_sd = ldm.state_dict
    layout = ldm_layout(dims)
    check_layout(ldm_sd, layout, ldm.path, f"latent-diffusion ({dims.vq.describe()}, "
                 f"transformer {dims.hidden_dim} wide, {dims.depth}+{dims.decoder_depth} blocks, "
                 f"{dims.num_steps} steps)")
    pose_dim = dims.vq.pose_dim
    skeleton = SKELETONS.get(pose_dim)
    if skeleton is None:
        raise ConversionError(f"{ldm.path}: pose_dim {pose_dim} is neither TED Expressive (126) nor TED Gesture (27)")
    if dims.vq.n_poses != N_POSES:
        raise ConversionError(f"{ldm.path}: the model works on {dims.vq.n_poses}-frame windows; "
                              f"packs support {N_POSES}")
    if ldm.pose_dim is not None and ldm.pose_dim != pose_dim:
        warn(f"{ldm.path}: its pose_dim entry says {ldm.pose_dim} but the weights are for {pose_dim}")
    if dims.num_steps < 1:
        raise ConversionError(f"{ldm.path}: diffusion_net.var_sched.betas holds no diffusion step")
    if args.num_heads < 1 or dims.hidden_dim % args.num_heads:
        raise ConversionError(f"--num-heads {args.num_heads} does not divide the transformer width {dims.hidden_dim}")

    vq_keys = list(vq_layout(dims.vq).entries)
    check_duplicates(ldm, vq_keys)
    if vq:
        check_vqvae_checkpoint(vq, ldm, dims.vq, vq_keys)
    srd_dims = check_srd_checkpoint(srd, ldm, dims.vq, vq_keys) if srd else None

    beta_1, beta_T = check_schedule(ldm_sd, ldm.path)
    tensors = [(k, ldm_sd[k]) for k in layout.entries if not k.startswith(DUPLICATE_PREFIXES)]
    if srd:
        tensors += [("srd." + k, srd.state_dict[k]) for k in vq_layout(srd_dims).entries]
    nonfinite = [name for name, t in tensors if t.is_floating_point() and not bool(torch.isfinite(t).all())]
    if nonfinite:
        warn(f"NaN or infinite values in {_some(nonfinite)}")

    manifest = {
        "format": FORMAT,
        "format_version": FORMAT_VERSION,
        "name": args.name or f"c2g2-{skeleton.replace('_', '-')}",
        "skeleton": skeleton,
        "pose_dim": pose_dim,
        "n_poses": N_POSES,
        "n_pre_poses": N_PRE_POSES,
        "fps": FPS,
        "audio": {"sample_rate": SAMPLE_RATE, "window_samples": WINDOW_SAMPLES},
        "vqvae": {"hidden_channels": dims.vq.hidden_channels, "latent_dim": dims.vq.latent_dim,
                  "codebook_size": dims.vq.codebook_size, "codebook_dim": dims.vq.latent_dim},
        "diffusion": {"hidden_dim": dims.hidden_dim, "depth": dims.depth, "decoder_depth": dims.decoder_depth,
                      "num_heads": args.num_heads,
                      "schedule": {"num_steps": dims.num_steps, "beta_1": beta_1, "beta_T": beta_T, "mode": "linear"},
                      "guidance_scale": GUIDANCE_SCALE, "smoothing_t0": SMOOTHING_T0,
                      "null_cond_prob": NULL_COND_PROB},
        "srd": {"cond_dim": srd_dims.cond_dim} if srd else None,
        "mean_dir_vec": mean_dir_vec(skeleton, pose_dim, args.mean_dir_vec, ldm),
        "sampler_defaults": {"sampler": "ddpm", "steps": dims.num_steps, "ddim_eta": 0.0, "seed": 10},
        "provenance": {"source": SOURCE, "converted_by": CONVERTED_BY, "created": created_timestamp(),
                       "inputs": {"ldm": input_record(ldm), "vqvae": input_record(vq), "srd": input_record(srd)}},
        "licence": args.licence,
    }
    return manifest, tensors


# ---------------------------------------------------------------------------
# Writing the pack

def write_safetensors(f, tensors, metadata):
    header = {"__metadata__": metadata}
    arrays, offset = [], 0
    for name, t in tensors:
        st_dtype, np_dtype = SAFETENSORS_DTYPES[t.dtype]
        array = t.detach().cpu().contiguous().numpy().astype(np_dtype, copy=False)  # little-endian, no gaps
        header[name] = {"dtype": st_dtype, "shape": list(array.shape), "data_offsets": [offset, offset + array.nbytes]}
        arrays.append(array)
        offset += array.nbytes
    blob = json.dumps(header, separators=(",", ":")).encode("utf-8")
    blob += b" " * (-len(blob) % 8)  # keeps the data 8-byte aligned
    f.write(struct.pack("<Q", len(blob)))
    f.write(blob)
    for array in arrays:
        f.write(array.tobytes())


def prepare_output_dir(path, force):
    if os.path.exists(path) and not os.path.isdir(path):
        raise ConversionError(f"{path}: exists and is not a directory")
    if os.path.isdir(path) and os.listdir(path) and not force:
        raise ConversionError(f"{path}: directory is not empty (use --force to replace the pack in it)")


def write_pack(out_dir, manifest, tensors, metadata=None):
    """Writes both files through temporary names, renaming them only once both are complete.
    `metadata`: the safetensors header's __metadata__ (default: the model pack's)."""
    created_dir = not os.path.isdir(out_dir)
    os.makedirs(out_dir, exist_ok=True)
    if metadata is None:
        metadata = {"format": FORMAT, "format_version": str(FORMAT_VERSION)}
    writers = {
        "weights.safetensors": lambda f: write_safetensors(f, tensors, metadata),
        "manifest.json": lambda f: f.write((json.dumps(manifest, indent=2) + "\n").encode("utf-8")),
    }
    temps, done = {}, False
    try:
        for name, write in writers.items():
            temps[name] = os.path.join(out_dir, f".{name}.{os.getpid()}.tmp")
            fd = os.open(temps[name], os.O_WRONLY | os.O_CREAT | os.O_EXCL, 0o666)  # 0o666: honour the umask
            with os.fdopen(fd, "wb") as f:
                write(f)
                f.flush()
                os.fsync(f.fileno())
        for name, temp in temps.items():  # weights first: a manifest never points at missing weights
            os.replace(temp, os.path.join(out_dir, name))
        done = True
    except OSError as e:
        raise ConversionError(f"{out_dir}: cannot write the pack ({e})") from None
    finally:
        if not done:
            leftovers = list(temps.values())
            if created_dir:  # nothing else can be in a directory made by this run
                leftovers += [os.path.join(out_dir, name) for name in writers]
            for path in leftovers:
                with contextlib.suppress(OSError):
                    os.unlink(path)
            if created_dir:
                with contextlib.suppress(OSError):
                    os.rmdir(out_dir)


def parse_args(argv):
    parser = argparse.ArgumentParser(
        description="Convert the official C2G2 checkpoints (torch .bin files) into a C2G2 model pack "
                    "(manifest.json + weights.safetensors) for `c2g2 generate --model PACK_DIR`.",
        epilog="Example (file names vary): %(prog)s --ldm ldm_best.bin "
               "--vqvae vqvae_300.bin --srd srd_499.bin --out packs/ted_expressive. "
               "See docs/official_weights.md.")
    parser.add_argument("--ldm", required=True, metavar="LDM.bin",
                        help="latent-diffusion checkpoint (PoseLatentDiffusion); also provides the VQ-VAE")
    parser.add_argument("--vqvae", metavar="VQ.bin",
                        help="stage-1 VQ-VAE checkpoint, only cross-checked against the VQ-VAE inside --ldm")
    parser.add_argument("--srd", metavar="SRD.bin", help="speaker-related decoder checkpoint (CondVQModel)")
    parser.add_argument("--out", required=True, metavar="PACK_DIR", help="output directory (created if missing)")
    parser.add_argument("--name", help="pack name recorded in the manifest (default: c2g2-<skeleton>)")
    parser.add_argument("--licence", default=DEFAULT_LICENCE, metavar="TEXT",
                        help="licence text recorded in the manifest")
    parser.add_argument("--mean-dir-vec", metavar="FILE.npy",
                        help="mean direction vector to record instead of the official config's constants")
    parser.add_argument("--num-heads", type=int, default=DEFAULT_DIFFUSION_HEADS, metavar="N",
                        help="attention heads of the noise predictor (default %(default)s; not visible in the weights)")
    parser.add_argument("--force", action="store_true", help="replace the pack in a non-empty PACK_DIR")
    return parser.parse_args(argv)


def main(argv=None):
    args = parse_args(argv)
    try:
        prepare_output_dir(args.out, args.force)
        manifest, tensors = convert(args)
        write_pack(args.out, manifest, tensors)
    except ConversionError as e:
        print(f"error: {e}", file=sys.stderr)
        return 2
    nbytes = sum(t.numel() * t.element_size() for _, t in tensors)
    print(f"wrote {args.out}: {manifest['skeleton']}, pose_dim {manifest['pose_dim']}, latent "
          f"{manifest['vqvae']['latent_dim']}, SRD {'included' if manifest['srd'] else 'absent'}, "
          f"{len(tensors)} tensors, {nbytes / 1e6:.1f} MB")
    return 0


if __name__ == "__main__":
    sys.exit(main())

"""Models, sessions and motions (c2g2.h)."""
from __future__ import annotations

import ctypes
import json
import types
from typing import Any, Callable, Dict, List, Optional, Sequence, Tuple, Union

from . import _native
from ._handle import Handle, PathLike, copy_array, floats, out_handle, text
from .errors import check

SAMPLERS = {"ddpm": 0, "ddim": 1}
UNIT, REAL_LENGTH = 0, 1
JSON, C2M = 0, 1


ISAS = {"native": 0, "portable": 1, "avx2": 2, "avx512": 3}


def _isa_id(isa: str) -> int:
    if isa not in ISAS:
        raise ValueError("isa must be one of %s, got %r" % (", ".join(ISAS), isa))
    return ISAS[isa]


def kernel_isa(isa: str = "native") -> str:
    """The instruction set the fused kernels use under the cap `isa` on this CPU, $C2G2_ISA applied."""
    out = ctypes.c_int32()
    check(_native.lib().kernel_isa(_isa_id(isa), ctypes.byref(out)))
    return {v: k for k, v in ISAS.items()}[out.value]


PRECISIONS = {"default": 0, "fp32": 1, "bf16": 2}


def _precision_id(precision: str) -> int:
    if precision not in PRECISIONS:
        raise ValueError("precision must be one of %s, got %r" % (", ".join(PRECISIONS), precision))
    return PRECISIONS[precision]


DEVICES = {"cpu": 0, "cuda": 1}


def _device_id(device: str) -> int:
    if device not in DEVICES:
        raise ValueError("device must be one of %s, got %r" % (", ".join(DEVICES), device))
    return DEVICES[device]


def kernel_precision(precision: str = "default") -> str:
    """What a run asking for `precision` computes in on this CPU ("fp32" or "bf16"), $C2G2_PRECISION and
    $C2G2_ISA applied: bf16 only where the CPU has AVX-512 bf16 or AMX."""
    out = ctypes.c_int32()
    check(_native.lib().kernel_precision(_precision_id(precision), ctypes.byref(out)))
    return {v: k for k, v in PRECISIONS.items()}[out.value]


def _sampler_id(sampler):
    if sampler not in SAMPLERS:
        raise ValueError("sampler must be one of %s, got %r" % (", ".join(SAMPLERS), sampler))
    return SAMPLERS[sampler]


class RunOptions:
    """The options of one run (Session.generate / inbetween `options=`): the
    keywords of Session.configure plus pin_radius; None keeps a field at its
    default (the pack's sampler_defaults, the model's guidance)."""

    def __init__(self, sampler: Optional[str] = None, steps: Optional[int] = None, eta: Optional[float] = None,
                 guidance: Optional[float] = None, seed: Optional[int] = None, threads: Optional[int] = None,
                 as_run: Optional[bool] = None, fast_kernels: Optional[bool] = None,
                 pin_radius: Optional[int] = None, isa: Optional[str] = None,
                 precision: Optional[str] = None, device: Optional[str] = None) -> None:
        self.struct = _native.new_struct(_native.RunOptions, "run_options_init")
        fields = {"sampler": None if sampler is None else _sampler_id(sampler), "steps": steps, "ddim_eta": eta,
                  "guidance_scale": guidance, "seed": seed, "threads": threads,
                  "as_run": None if as_run is None else int(bool(as_run)),
                  "fast_kernels": None if fast_kernels is None else int(bool(fast_kernels)), "pin_radius": pin_radius,
                  "isa": None if isa is None else _isa_id(isa),
                  "precision": None if precision is None else _precision_id(precision),
                  "device": None if device is None else _device_id(device)}
        for name, value in fields.items():
            if value is not None:
                setattr(self.struct, name, value)


def _run_options(options):
    """The ctypes pointer for a run: None (the sticky options) or a RunOptions."""
    if options is None:
        return None
    if not isinstance(options, RunOptions):
        raise TypeError("options must be a c2g2.RunOptions, got %r" % type(options).__name__)
    return ctypes.byref(options.struct)


def version() -> str:
    return _native.lib().version_string().decode()


def set_compute_threads(threads: int) -> None:
    check(_native.lib().set_compute_threads(threads))


class Model(Handle):
    """Loaded weights; immutable and shareable between threads and sessions."""

    _destroy = "model_destroy"

    @classmethod
    def load(cls, pack_dir: PathLike) -> Model:
        h = out_handle()
        check(_native.lib().model_load_from_file(text(str(pack_dir)), ctypes.byref(h)))
        return cls(h.value)

    @classmethod
    def from_memory(cls, manifest_json: Union[str, bytes], weights: bytes, label: Optional[str] = None) -> Model:
        h = out_handle()
        manifest = manifest_json.encode("utf-8") if isinstance(manifest_json, str) else bytes(manifest_json)
        weights = bytes(weights)
        check(_native.lib().model_load_from_memory(manifest, len(manifest), weights, len(weights), text(label),
                                                   ctypes.byref(h)))
        return cls(h.value)

    @property
    def name(self) -> str:
        return self._get("model_name", ctypes.c_char_p).decode()

    @property
    def skeleton(self) -> str:
        return self._get("model_skeleton", ctypes.c_char_p).decode()

    @property
    def fps(self) -> float:
        return self._get("model_fps", ctypes.c_double)

    @property
    def pose_dim(self) -> int:
        return self._get("model_pose_dim", ctypes.c_int32)

    @property
    def seed_frame_count(self) -> int:
        return self._get("model_seed_frame_count", ctypes.c_int32)

    @property
    def has_speaker_decoder(self) -> bool:
        return bool(self._get("model_has_speaker_decoder", ctypes.c_int32))

    @property
    def guidance_scale(self) -> float:
        return self._get("model_guidance_scale", ctypes.c_double)

    @property
    def parameter_count(self) -> int:
        return self._get("model_parameter_count", ctypes.c_int64)

    @property
    def manifest(self) -> Dict[str, Any]:
        """manifest.json as a dict."""
        return json.loads(self._get("model_manifest_json", ctypes.c_char_p).decode())

    def option_limits(self) -> types.SimpleNamespace:
        """Every run option's range and default for this model (c2g2_option_limits's fields;
        default_sampler as a name of SAMPLERS)."""
        limits = _native.new_struct(_native.OptionLimits, "option_limits_init")
        check(_native.lib().model_option_limits(self, ctypes.byref(limits)))
        values = {name: getattr(limits, name) for name, _ in limits._fields_ if name not in ("struct_size", "reserved")}
        names = {v: k for k, v in SAMPLERS.items()}
        values["default_sampler"] = names.get(values["default_sampler"], values["default_sampler"])
        return types.SimpleNamespace(**values)


class Motion(Handle):
    """A gesture clip: frames × bones × 3 direction vectors."""

    _destroy = "motion_destroy"

    @classmethod
    def create(cls, skeleton: str, dirs: Sequence[float], frames: int, representation: int = UNIT,
               fps: float = 15.0) -> Motion:
        array, count = floats(dirs)
        h = out_handle()
        check(_native.lib().motion_create(text(skeleton), representation, fps, frames, array, count, ctypes.byref(h)))
        return cls(h.value)

    @classmethod
    def read(cls, path: PathLike) -> Motion:
        h = out_handle()
        check(_native.lib().motion_read_file(text(str(path)), ctypes.byref(h)))
        return cls(h.value)

    @classmethod
    def decode(cls, data: bytes, fmt: int = JSON) -> Motion:
        data = bytes(data)
        h = out_handle()
        check(_native.lib().motion_decode(data, len(data), fmt, ctypes.byref(h)))
        return cls(h.value)

    def write(self, path: PathLike, include_joints: bool = False) -> None:
        check(_native.lib().motion_write_file(self, text(str(path)), 1 if include_joints else 0))

    def encode(self, fmt: int = JSON) -> bytes:
        size = ctypes.c_size_t()
        check(_native.lib().motion_encode(self, fmt, None, 0, ctypes.byref(size)))
        buf = ctypes.create_string_buffer(size.value)
        check(_native.lib().motion_encode(self, fmt, buf, size.value, ctypes.byref(size)))
        return buf.raw[: size.value]

    @property
    def frames(self) -> int:
        return self._get("motion_frame_count", ctypes.c_int64)

    @property
    def fps(self) -> float:
        return self._get("motion_fps", ctypes.c_double)

    @property
    def bone_count(self) -> int:
        return self._get("motion_bone_count", ctypes.c_int32)

    @property
    def representation(self) -> int:
        return self._get("motion_representation", ctypes.c_int32)

    @property
    def skeleton(self) -> str:
        return self._get("motion_skeleton", ctypes.c_char_p).decode()

    def dirs(self) -> List[float]:
        return copy_array("motion_copy_dirs", ctypes.c_float, self)

    def joint_positions(self) -> List[float]:
        return copy_array("motion_copy_joint_positions", ctypes.c_float, self)

    def joint_parents(self) -> List[int]:
        """Parent joint of each joint, -1 for the root."""
        return copy_array("motion_joint_parents", ctypes.c_int32, self)

    def provenance(self, key: str) -> str:
        value = ctypes.c_char_p()
        check(_native.lib().motion_provenance(self, text(key), ctypes.byref(value)))
        return value.value.decode()

    def strokes(self) -> List[float]:
        """Gesture strokes in seconds (the BC metric's motion beats); unit-direction motions only."""
        return copy_array("motion_strokes", ctypes.c_double, self)


class Session(Handle):
    """Generation state on a model; one thread at a time (cancel() from any)."""

    _destroy = "session_destroy"

    def __init__(self, model: Model) -> None:
        h = out_handle()
        check(_native.lib().session_create(model, ctypes.byref(h)))
        super().__init__(h.value)
        self._model = model  # the C side keeps it alive too; this keeps the Python object
        self._progress = None  # the ctypes callback must outlive the runs

    def configure(self, sampler: Optional[str] = None, steps: Optional[int] = None, eta: Optional[float] = None,
                  guidance: Optional[float] = None, seed: Optional[int] = None, threads: Optional[int] = None,
                  as_run: Optional[bool] = None, fast_kernels: Optional[bool] = None,
                  isa: Optional[str] = None, precision: Optional[str] = None,
                  device: Optional[str] = None) -> Session:
        lib = _native.lib()
        if sampler is not None:
            check(lib.session_set_sampler(self, _sampler_id(sampler)))
        if steps is not None:
            check(lib.session_set_steps(self, steps))
        if eta is not None:
            check(lib.session_set_ddim_eta(self, eta))
        if guidance is not None:
            check(lib.session_set_guidance_scale(self, guidance))
        if seed is not None:
            check(lib.session_set_seed(self, seed))
        if threads is not None:
            check(lib.session_set_threads(self, threads))
        if as_run is not None:
            check(lib.session_set_as_run(self, 1 if as_run else 0))
        if fast_kernels is not None:
            check(lib.session_set_fast_kernels(self, 1 if fast_kernels else 0))
        if isa is not None:
            check(lib.session_set_isa(self, _isa_id(isa)))
        if precision is not None:
            check(lib.session_set_precision(self, _precision_id(precision)))
        if device is not None:
            check(lib.session_set_device(self, _device_id(device)))
        return self

    def set_seed_poses(self, dirs: Optional[Sequence[float]]) -> None:
        array, count = floats(dirs) if dirs else (None, 0)
        check(_native.lib().session_set_seed_poses(self, array, count))

    def set_reference(self, bone_vectors: Optional[Sequence[float]]) -> None:
        array, count = floats(bone_vectors) if bone_vectors else (None, 0)
        check(_native.lib().session_set_reference(self, array, count))

    def set_reference_file(self, path: PathLike, frame: int = 0) -> None:
        check(_native.lib().session_set_reference_file(self, text(str(path)), frame))

    def set_progress(self, callback: Optional[Callable[[int, int], bool]]) -> None:
        """callback(done, total) -> True to cancel; None removes it."""
        if callback is None:
            self._progress = None
            check(_native.lib().session_set_progress_callback(self, _native.PROGRESS_FN(), None))
            return
        self._progress = _native.PROGRESS_FN(lambda done, total, _user: 1 if callback(done, total) else 0)
        check(_native.lib().session_set_progress_callback(self, self._progress, None))

    def set_speech_file(self, path: PathLike) -> None:
        check(_native.lib().session_set_speech_file(self, text(str(path))))

    def set_speech_encoded(self, data: bytes) -> None:
        data = bytes(data)
        check(_native.lib().session_set_speech_encoded(self, data, len(data)))

    def set_speech_samples(self, samples: Sequence[float], sample_rate: int = 16000, channels: int = 1) -> None:
        array, count = floats(samples)
        check(_native.lib().session_set_speech_samples(self, array, count // channels, channels, sample_rate))

    @property
    def take_frame_count(self) -> int:
        n = ctypes.c_int64()
        check(_native.lib().session_take_frame_count(self, ctypes.byref(n)))
        return n.value

    def generate(self, options: Optional[RunOptions] = None) -> Tuple[Motion, Optional[Motion]]:
        """(unit Motion, real-length Motion or None); `options` (a RunOptions)
        replaces the configure()d options for this run only."""
        unit, real = out_handle(), out_handle()
        check(_native.lib().session_generate_with_options(self, _run_options(options), ctypes.byref(unit),
                                                          ctypes.byref(real)))
        return Motion(unit.value), (Motion(real.value) if real.value else None)

    def inbetween(self, keep: Motion, begin: int, end: int,
                  options: Optional[RunOptions] = None) -> Tuple[Motion, Optional[Motion]]:
        unit, real = out_handle(), out_handle()
        check(_native.lib().session_inbetween_with_options(self, _run_options(options), keep, begin, end,
                                                           ctypes.byref(unit), ctypes.byref(real)))
        return Motion(unit.value), (Motion(real.value) if real.value else None)

    def cancel(self) -> None:
        check(_native.lib().session_cancel(self))

    def set_pin(self, frame: int, dirs: Sequence[float]) -> None:
        """Pins the take to `dirs` (pose_dim unit direction vectors) at `frame`."""
        array, count = floats(dirs)
        check(_native.lib().session_set_pin(self, frame, array, count))

    def set_pin_from_motion(self, frame: int, motion: Motion, motion_frame: int) -> None:
        check(_native.lib().session_set_pin_from_motion(self, frame, motion, motion_frame))

    def remove_pin(self, frame: int) -> None:
        check(_native.lib().session_remove_pin(self, frame))

    def clear_pins(self) -> None:
        check(_native.lib().session_clear_pins(self))

    def pin_frames(self) -> List[int]:
        return copy_array("session_pin_frames", ctypes.c_int64, self)

    def set_pin_radius(self, frames: int) -> None:
        check(_native.lib().session_set_pin_radius(self, frames))

    def speech(self) -> List[float]:
        """The session's speech, 16 kHz mono samples."""
        return copy_array("session_copy_speech", ctypes.c_float, self)


def detect_onsets(samples: Sequence[float], sample_rate: int = 16000) -> List[float]:
    """Onset times (seconds) of mono speech, as the BC metric detects them."""
    array, count = floats(samples)
    return copy_array("detect_onsets", ctypes.c_double, array, count, sample_rate)


_STREAM_EVENT_KINDS = {0: "stroke", 1: "speech_onset"}  # C2G2_STREAM_EVENT_*


class Stream(Handle):
    """A live stream on a model: push speech as it arrives, read poses back.

    worker=True gives the stream its own compute thread; otherwise call
    process() (e.g. once a frame). Reads of poses not computed yet raise
    NotReadyError."""

    _destroy = "stream_destroy"

    def __init__(self, model: Model, lookahead: Optional[float] = None, hop_frames: Optional[int] = None,
                 steps: Optional[int] = None, seed: Optional[int] = None, threads: Optional[int] = None,
                 worker: bool = False, history: Optional[float] = None,
                 isa: Optional[str] = None, precision: Optional[str] = None,
                 device: Optional[str] = None) -> None:
        lib = _native.lib()
        o = _native.new_struct(_native.StreamOptions, "stream_options_init")
        if lookahead is not None:
            o.lookahead_seconds = lookahead
        if hop_frames is not None:
            o.hop_frames = hop_frames
        if steps is not None:
            o.steps = steps
        if seed is not None:
            o.seed = seed
        if threads is not None:
            o.threads = threads
        if history is not None:
            o.history_seconds = history
        if isa is not None:
            o.isa = _isa_id(isa)
        if precision is not None:
            o.precision = _precision_id(precision)
        if device is not None:
            o.device = _device_id(device)
        o.worker_thread = 1 if worker else 0
        h = out_handle()
        check(lib.stream_create(model, ctypes.byref(o), ctypes.byref(h)))
        super().__init__(h.value)
        self._model = model
        self._pose_dim = model.pose_dim

    def push(self, samples: Sequence[float], sample_rate: int = 16000, channels: int = 1) -> None:
        """Float samples (interleaved when channels > 1)."""
        array, count = floats(samples)
        check(_native.lib().stream_push_float(self, array, count // channels, channels, sample_rate))

    def end_speech(self) -> None:
        check(_native.lib().stream_end_speech(self))

    def insert_keyframe(self, seconds: float, dirs: Sequence[float]) -> None:
        """The stream passes exactly through `dirs` (pose_dim unit direction floats) at `seconds`."""
        array, count = floats(dirs)
        check(_native.lib().stream_insert_keyframe(self, seconds, array, count))

    def insert_keyframe_from_motion(self, seconds: float, motion: Motion, motion_frame: int = 0) -> None:
        check(_native.lib().stream_insert_keyframe_from_motion(self, seconds, motion, motion_frame))

    def start_from(self, dirs: Sequence[float]) -> None:
        """The line starts from these poses (1 to 4 poses of pose_dim unit direction floats, flat): before the first
        frames are computed."""
        array, count = floats(dirs)
        check(_native.lib().stream_start_from(self, array, count))

    def set_reference(self, bone_vectors: Optional[Sequence[float]]) -> None:
        """Real-length output: pose_dim real-length bone vectors of the speaker (None removes it); before the first
        frames are computed, or after reset(), which keeps it."""
        array, count = floats(bone_vectors) if bone_vectors else (None, 0)
        check(_native.lib().stream_set_reference(self, array, count))

    def set_reference_from_motion(self, motion: Motion, frame: int = 0) -> None:
        check(_native.lib().stream_set_reference_from_motion(self, motion, frame))

    def set_reference_file(self, path: PathLike, frame: int = 0) -> None:
        check(_native.lib().stream_set_reference_file(self, text(str(path)), frame))

    def reset(self) -> None:
        check(_native.lib().stream_reset(self))

    def process(self) -> int:
        """Computes the hops that are due; returns the frames ready."""
        n = ctypes.c_int64()
        check(_native.lib().stream_process(self, ctypes.byref(n)))
        return n.value

    @staticmethod
    def process_all(streams: Sequence["Stream"]) -> int:
        """process() for several streams (without workers) in one call: hops due
        together in streams that sample alike run as one batch. Returns the hops
        computed."""
        handles = (_native.c_handle * len(streams))(*[s._as_parameter_.value for s in streams])
        n = ctypes.c_int64()
        check(_native.lib().streams_process(handles, len(streams), ctypes.byref(n)))
        return n.value

    @property
    def frames_ready(self) -> int:
        return self._get("stream_frames_ready", ctypes.c_int64)

    @property
    def finished(self) -> bool:
        return bool(self._get("stream_finished", ctypes.c_int32))

    @property
    def latency(self) -> float:
        """The longest wait in seconds from a sample to its pose, compute time aside."""
        return self._get("stream_latency_seconds", ctypes.c_double)

    @property
    def playback_delay(self) -> float:
        """How far behind the speech clock to read so that the poses are ready:
        the latency, one frame, the longest chunk pushed and twice the slowest
        hop's compute so far. Read it once a line's first chunk is pushed."""
        return self._get("stream_playback_delay_seconds", ctypes.c_double)

    def read_frame(self, frame: int) -> List[float]:
        return self._read("stream_read_frame", ctypes.c_int64(frame))

    def read_time(self, seconds: float) -> List[float]:
        return self._read("stream_read_time", ctypes.c_double(seconds))

    def read_frame_real(self, frame: int) -> List[float]:
        """The real-length bone vectors of frame `frame` (needs set_reference)."""
        return self._read("stream_read_frame_real", ctypes.c_int64(frame))

    def read_time_real(self, seconds: float) -> List[float]:
        return self._read("stream_read_time_real", ctypes.c_double(seconds))

    def events(self) -> List[Tuple[str, float]]:
        """The events not taken yet, oldest first: [("stroke" or "speech_onset", seconds), ...]."""
        out = []
        has, kind, seconds = ctypes.c_int32(), ctypes.c_int32(), ctypes.c_double()
        while True:
            check(_native.lib().stream_poll_event(self, ctypes.byref(has), ctypes.byref(kind), ctypes.byref(seconds)))
            if not has.value:
                return out
            out.append((_STREAM_EVENT_KINDS.get(kind.value, "unknown"), seconds.value))

    def _read(self, function, where):
        pose = (ctypes.c_float * self._pose_dim)()
        written = ctypes.c_size_t()
        check(getattr(_native.lib(), function)(self, where, pose, self._pose_dim, ctypes.byref(written)))
        return list(pose[:written.value])

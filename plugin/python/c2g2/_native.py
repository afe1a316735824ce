"""Loads libc2g2 and declares the prototypes of the C ABI (c2g2.h, c2g2_plugin.h).

The library is the first of: the C2G2_LIBRARY environment variable (a path);
a libc2g2 beside this package (a wheel that bundles it); the build tree of the
source checkout this package lives in ($C2G2_BUILD_DIR, default build/, then
its lib/); the system loader's usual search for libc2g2.
"""
import ctypes
import ctypes.util
import os

# The ABI this binding mirrors; checked against the library on load.
ABI_VERSION = 1

# c2g2_check_struct_size's ids (C2G2_STRUCT_*).
(STRUCT_MODEL_READER, STRUCT_RUN_OPTIONS, STRUCT_OPTION_LIMITS, STRUCT_RETARGET_OPTIONS, STRUCT_EXPORT_OPTIONS,
 STRUCT_CHARACTER_LOAD_OPTIONS, STRUCT_STREAM_OPTIONS) = range(7)

c_status = ctypes.c_int32
c_handle = ctypes.c_void_p
PROGRESS_FN = ctypes.CFUNCTYPE(ctypes.c_int32, ctypes.c_int64, ctypes.c_int64, ctypes.c_void_p)
LOG_FN = ctypes.CFUNCTYPE(None, ctypes.c_int32, ctypes.c_char_p, ctypes.c_void_p)
STREAM_READY_FN = ctypes.CFUNCTYPE(None, ctypes.c_int64, ctypes.c_void_p)


class ModelReader(ctypes.Structure):
    _fields_ = [
        ("struct_size", ctypes.c_uint32),
        ("reserved", ctypes.c_uint32),
        ("user_data", ctypes.c_void_p),
        ("size", ctypes.CFUNCTYPE(ctypes.c_int64, ctypes.c_char_p, ctypes.c_void_p)),
        ("read", ctypes.CFUNCTYPE(ctypes.c_int64, ctypes.c_char_p, ctypes.c_uint64, ctypes.c_void_p, ctypes.c_size_t,
                                  ctypes.c_void_p)),
    ]


class RunOptions(ctypes.Structure):
    _fields_ = [
        ("struct_size", ctypes.c_uint32),
        ("reserved", ctypes.c_uint32),
        ("sampler", ctypes.c_int32),
        ("threads", ctypes.c_int32),
        ("steps", ctypes.c_int64),
        ("ddim_eta", ctypes.c_double),
        ("guidance_scale", ctypes.c_double),
        ("seed", ctypes.c_uint64),
        ("as_run", ctypes.c_int32),
        ("fast_kernels", ctypes.c_int32),
        ("pin_radius", ctypes.c_int64),
        ("isa", ctypes.c_int32),
        ("precision", ctypes.c_int32),
        ("device", ctypes.c_int32),
    ]


class StreamOptions(ctypes.Structure):
    _fields_ = [
        ("struct_size", ctypes.c_uint32),
        ("reserved", ctypes.c_uint32),
        ("lookahead_seconds", ctypes.c_double),
        ("hop_frames", ctypes.c_int32),
        ("threads", ctypes.c_int32),
        ("steps", ctypes.c_int64),
        ("ddim_eta", ctypes.c_double),
        ("guidance_scale", ctypes.c_double),
        ("seed", ctypes.c_uint64),
        ("fast_kernels", ctypes.c_int32),
        ("worker_thread", ctypes.c_int32),
        ("history_seconds", ctypes.c_double),
        ("keyframe_radius", ctypes.c_int64),
        ("isa", ctypes.c_int32),
        ("precision", ctypes.c_int32),
        ("device", ctypes.c_int32),
    ]


class OptionLimits(ctypes.Structure):
    _fields_ = [
        ("struct_size", ctypes.c_uint32),
        ("reserved", ctypes.c_uint32),
        ("default_sampler", ctypes.c_int32),
        ("max_threads", ctypes.c_int32),
        ("default_ddpm_steps", ctypes.c_int64),
        ("max_ddpm_steps", ctypes.c_int64),
        ("default_ddim_steps", ctypes.c_int64),
        ("max_ddim_steps", ctypes.c_int64),
        ("default_ddim_eta", ctypes.c_double),
        ("max_ddim_eta", ctypes.c_double),
        ("default_guidance_scale", ctypes.c_double),
        ("max_guidance_scale", ctypes.c_double),
        ("default_seed", ctypes.c_uint64),
        ("default_pin_radius", ctypes.c_int64),
        ("min_pin_radius", ctypes.c_int64),
        ("max_pin_radius", ctypes.c_int64),
    ]


class RetargetOptions(ctypes.Structure):
    _fields_ = [
        ("struct_size", ctypes.c_uint32),
        ("reserved", ctypes.c_uint32),
        ("mask", ctypes.c_char_p),
        ("base_clip", ctypes.c_char_p),
        ("weight", ctypes.c_double),
        ("body_correction", ctypes.c_int32),
        ("proportions", ctypes.c_int32),
    ]


class BodyCapsule(ctypes.Structure):
    _fields_ = [
        ("joint", ctypes.c_int32),
        ("part", ctypes.c_int32),
        ("side", ctypes.c_int32),
        ("ax", ctypes.c_float), ("ay", ctypes.c_float), ("az", ctypes.c_float),
        ("bx", ctypes.c_float), ("by", ctypes.c_float), ("bz", ctypes.c_float),
        ("radius", ctypes.c_float),
    ]


class Marker(ctypes.Structure):
    _fields_ = [
        ("seconds", ctypes.c_double),
        ("kind", ctypes.c_char_p),
        ("label", ctypes.c_char_p),
    ]


class ExportOptions(ctypes.Structure):
    _fields_ = [
        ("struct_size", ctypes.c_uint32),
        ("reserved", ctypes.c_uint32),
        ("animation_name", ctypes.c_char_p),
        ("markers", ctypes.POINTER(Marker)),
        ("marker_count", ctypes.c_size_t),
    ]


class CharacterLoadOptions(ctypes.Structure):
    _fields_ = [
        ("struct_size", ctypes.c_uint32),
        ("reserved", ctypes.c_uint32),
        ("allow_outside_uris", ctypes.c_int32),
    ]


P = ctypes.POINTER
_i32, _i64, _u64, _dbl, _sz, _str = ctypes.c_int32, ctypes.c_int64, ctypes.c_uint64, ctypes.c_double, ctypes.c_size_t, ctypes.c_char_p
_fptr, _vptr = P(ctypes.c_float), ctypes.c_void_p

# name: (restype, argtypes)
_PROTOTYPES = {
    "version_string": (_str, []),
    "version_number": (_i32, []),
    "abi_version": (_i32, []),
    "check_abi": (c_status, [_i32, _sz]),
    "check_struct_size": (c_status, [_i32, _sz]),
    "last_error_message": (_str, []),
    "status_string": (_str, [c_status]),
    "set_log_callback": (None, [LOG_FN, _vptr]),
    "set_compute_threads": (c_status, [_i32]),
    "model_load_from_file": (c_status, [_str, P(c_handle)]),
    "model_load_from_memory": (c_status, [_str, _sz, _vptr, _sz, _str, P(c_handle)]),
    "model_load_from_reader": (c_status, [P(ModelReader), _str, P(c_handle)]),
    "model_destroy": (None, [c_handle]),
    "model_name": (c_status, [c_handle, P(_str)]),
    "model_skeleton": (c_status, [c_handle, P(_str)]),
    "model_fps": (c_status, [c_handle, P(_dbl)]),
    "model_pose_dim": (c_status, [c_handle, P(_i32)]),
    "model_seed_frame_count": (c_status, [c_handle, P(_i32)]),
    "model_has_speaker_decoder": (c_status, [c_handle, P(_i32)]),
    "model_parameter_count": (c_status, [c_handle, P(_i64)]),
    "model_guidance_scale": (c_status, [c_handle, P(_dbl)]),
    "model_manifest_json": (c_status, [c_handle, P(_str)]),
    "option_limits_init": (None, [P(OptionLimits)]),
    "model_option_limits": (c_status, [c_handle, P(OptionLimits)]),
    "motion_create": (c_status, [_str, _i32, _dbl, _i64, _fptr, _sz, P(c_handle)]),
    "motion_read_file": (c_status, [_str, P(c_handle)]),
    "motion_decode": (c_status, [_vptr, _sz, _i32, P(c_handle)]),
    "motion_write_file": (c_status, [c_handle, _str, _i32]),
    "motion_encode": (c_status, [c_handle, _i32, _vptr, _sz, P(_sz)]),
    "motion_destroy": (None, [c_handle]),
    "motion_frame_count": (c_status, [c_handle, P(_i64)]),
    "motion_fps": (c_status, [c_handle, P(_dbl)]),
    "motion_bone_count": (c_status, [c_handle, P(_i32)]),
    "motion_joint_count": (c_status, [c_handle, P(_i32)]),
    "motion_representation": (c_status, [c_handle, P(_i32)]),
    "motion_skeleton": (c_status, [c_handle, P(_str)]),
    "motion_copy_dirs": (c_status, [c_handle, _fptr, _sz, P(_sz)]),
    "motion_copy_joint_positions": (c_status, [c_handle, _fptr, _sz, P(_sz)]),
    "motion_provenance": (c_status, [c_handle, _str, P(_str)]),
    "motion_strokes": (c_status, [c_handle, P(_dbl), _sz, P(_sz)]),
    "motion_joint_parents": (c_status, [c_handle, P(_i32), _sz, P(_sz)]),
    "session_create": (c_status, [c_handle, P(c_handle)]),
    "run_options_init": (None, [P(RunOptions)]),
    "session_destroy": (None, [c_handle]),
    "session_set_sampler": (c_status, [c_handle, _i32]),
    "session_set_steps": (c_status, [c_handle, _i64]),
    "session_set_ddim_eta": (c_status, [c_handle, _dbl]),
    "session_set_guidance_scale": (c_status, [c_handle, _dbl]),
    "session_set_seed": (c_status, [c_handle, _u64]),
    "session_set_as_run": (c_status, [c_handle, _i32]),
    "session_set_threads": (c_status, [c_handle, _i32]),
    "session_set_fast_kernels": (c_status, [c_handle, _i32]),
    "session_set_isa": (c_status, [c_handle, _i32]),
    "kernel_isa": (c_status, [_i32, P(_i32)]),
    "session_set_precision": (c_status, [c_handle, _i32]),
    "session_set_device": (c_status, [c_handle, _i32]),
    "kernel_precision": (c_status, [_i32, P(_i32)]),
    "session_set_seed_poses": (c_status, [c_handle, _fptr, _sz]),
    "session_set_seed_poses_from_motion": (c_status, [c_handle, c_handle]),
    "session_set_reference": (c_status, [c_handle, _fptr, _sz]),
    "session_set_reference_from_motion": (c_status, [c_handle, c_handle, _i64]),
    "session_set_reference_file": (c_status, [c_handle, _str, _i64]),
    "session_set_progress_callback": (c_status, [c_handle, PROGRESS_FN, _vptr]),
    "session_set_speech_file": (c_status, [c_handle, _str]),
    "session_set_speech_encoded": (c_status, [c_handle, _vptr, _sz]),
    "session_set_speech_samples": (c_status, [c_handle, _fptr, _i64, _i32, _i32]),
    "session_speech_sample_count": (c_status, [c_handle, P(_i64)]),
    "session_take_frame_count": (c_status, [c_handle, P(_i64)]),
    "session_generate": (c_status, [c_handle, P(c_handle), P(c_handle)]),
    "session_inbetween": (c_status, [c_handle, c_handle, _i64, _i64, P(c_handle), P(c_handle)]),
    "session_generate_with_options": (c_status, [c_handle, P(RunOptions), P(c_handle), P(c_handle)]),
    "session_inbetween_with_options": (c_status, [c_handle, P(RunOptions), c_handle, _i64, _i64, P(c_handle),
                                                  P(c_handle)]),
    "session_cancel": (c_status, [c_handle]),
    "session_set_pin": (c_status, [c_handle, _i64, _fptr, _sz]),
    "session_set_pin_from_motion": (c_status, [c_handle, _i64, c_handle, _i64]),
    "session_remove_pin": (c_status, [c_handle, _i64]),
    "session_clear_pins": (c_status, [c_handle]),
    "session_pin_frames": (c_status, [c_handle, P(_i64), _sz, P(_sz)]),
    "session_set_pin_radius": (c_status, [c_handle, _i64]),
    "session_copy_speech": (c_status, [c_handle, _fptr, _sz, P(_sz)]),
    "detect_onsets": (c_status, [_fptr, _i64, _i32, P(_dbl), _sz, P(_sz)]),
    "stream_options_init": (None, [P(StreamOptions)]),
    "stream_create": (c_status, [c_handle, P(StreamOptions), P(c_handle)]),
    "stream_destroy": (None, [c_handle]),
    "stream_push_float": (c_status, [c_handle, _fptr, _i64, _i32, _i32]),
    "stream_push_int16": (c_status, [c_handle, P(ctypes.c_int16), _i64, _i32, _i32]),
    "stream_end_speech": (c_status, [c_handle]),
    "stream_reset": (c_status, [c_handle]),
    "stream_insert_keyframe": (c_status, [c_handle, _dbl, _fptr, _sz]),
    "stream_insert_keyframe_from_motion": (c_status, [c_handle, _dbl, c_handle, _i64]),
    "stream_start_from": (c_status, [c_handle, _fptr, _sz]),
    "stream_process": (c_status, [c_handle, P(_i64)]),
    "streams_process": (c_status, [P(c_handle), _sz, P(_i64)]),
    "stream_set_ready_callback": (c_status, [c_handle, STREAM_READY_FN, _vptr]),
    "stream_frames_ready": (c_status, [c_handle, P(_i64)]),
    "stream_finished": (c_status, [c_handle, P(_i32)]),
    "stream_latency_seconds": (c_status, [c_handle, P(_dbl)]),
    "stream_playback_delay_seconds": (c_status, [c_handle, P(_dbl)]),
    "stream_read_frame": (c_status, [c_handle, _i64, _fptr, _sz, P(_sz)]),
    "stream_read_time": (c_status, [c_handle, _dbl, _fptr, _sz, P(_sz)]),
    "stream_poll_event": (c_status, [c_handle, P(_i32), P(_i32), P(_dbl)]),
    "stream_set_reference": (c_status, [c_handle, _fptr, _sz]),
    "stream_set_reference_from_motion": (c_status, [c_handle, c_handle, _i64]),
    "stream_set_reference_file": (c_status, [c_handle, _str, _i64]),
    "stream_read_frame_real": (c_status, [c_handle, _i64, _fptr, _sz, P(_sz)]),
    "stream_read_time_real": (c_status, [c_handle, _dbl, _fptr, _sz, P(_sz)]),
    # c2g2_plugin.h
    "character_load_file": (c_status, [_str, P(c_handle)]),
    "character_load_options_init": (None, [P(CharacterLoadOptions)]),
    "character_load_file_with_options": (c_status, [_str, P(CharacterLoadOptions), P(c_handle)]),
    "character_load_glb": (c_status, [_vptr, _sz, _str, P(c_handle)]),
    "character_create_mannequin": (c_status, [_i32, P(c_handle)]),
    "character_destroy": (None, [c_handle]),
    "character_joint_count": (c_status, [c_handle, P(_i32)]),
    "character_joint_name": (c_status, [c_handle, _i32, P(_str)]),
    "character_joint_parent": (c_status, [c_handle, _i32, P(_i32)]),
    "character_find_joint": (c_status, [c_handle, _str, P(_i32)]),
    "character_clip_count": (c_status, [c_handle, P(_i32)]),
    "character_encode_glb": (c_status, [c_handle, _vptr, _sz, P(_sz)]),
    "character_clip_name": (c_status, [c_handle, _i32, P(_str)]),
    "retarget_preset_count": (c_status, [P(_i32)]),
    "retarget_preset_name": (c_status, [_i32, P(_str)]),
    "retarget_map_from_preset": (c_status, [_str, P(c_handle)]),
    "retarget_map_load_file": (c_status, [_str, P(c_handle)]),
    "retarget_map_decode": (c_status, [_str, _sz, _str, P(c_handle)]),
    "retarget_map_detect": (c_status, [c_handle, P(c_handle)]),
    "retarget_map_destroy": (None, [c_handle]),
    "retarget_map_name": (c_status, [c_handle, P(_str)]),
    "retarget_map_detection_confidence": (c_status, [c_handle, P(_dbl)]),
    "retarget_map_detection_report": (c_status, [c_handle, _vptr, _sz, P(_sz)]),
    "retarget_options_init": (None, [P(RetargetOptions)]),
    "retarget": (c_status, [c_handle, c_handle, c_handle, P(RetargetOptions), P(c_handle)]),
    "clip_destroy": (None, [c_handle]),
    "pose_retargeter_create": (c_status, [c_handle, c_handle, P(RetargetOptions), P(c_handle)]),
    "pose_retargeter_destroy": (None, [c_handle]),
    "pose_retargeter_joint_count": (c_status, [c_handle, P(_i32)]),
    "pose_retargeter_apply": (c_status, [c_handle, _fptr, _sz, _fptr, _sz, _fptr, _sz]),
    "pose_retargeter_capture": (c_status, [c_handle, _fptr, _sz, _fptr, _sz]),
    "clip_frame_count": (c_status, [c_handle, P(_i64)]),
    "clip_fps": (c_status, [c_handle, P(_dbl)]),
    "clip_duration": (c_status, [c_handle, P(_dbl)]),
    "clip_joint_count": (c_status, [c_handle, P(_i32)]),
    "clip_report": (c_status, [c_handle, P(_str)]),
    "clip_sample_pose": (c_status, [c_handle, _dbl, _i32, _fptr, _sz, _fptr, _sz]),
    "export_options_init": (None, [P(ExportOptions)]),
    "clip_export_file": (c_status, [c_handle, _str, P(ExportOptions)]),
    "clip_encode_glb": (c_status, [c_handle, P(ExportOptions), _vptr, _sz, P(_sz)]),
    "clip_export_preview_png": (c_status, [c_handle, _str, P(_i64), _sz]),
    "motion_export_ted_bvh": (c_status, [c_handle, _str]),
    "character_speaker_reference": (c_status, [c_handle, c_handle, c_handle, _i32, _fptr, _sz, P(_sz)]),
    "character_body_capsules": (c_status, [c_handle, c_handle, P(BodyCapsule), _sz, P(_sz)]),
}


class _Library:
    """The loaded library; attributes are the C functions without the c2g2_ prefix."""

    def __init__(self, path):
        self.path = path
        self._dll = ctypes.CDLL(path)
        for name, (restype, argtypes) in _PROTOTYPES.items():
            fn = getattr(self._dll, "c2g2_" + name)
            fn.restype = restype
            fn.argtypes = argtypes
            setattr(self, name, fn)


# The library's file names, per platform.
LIBRARY_NAMES = ("libc2g2.so", "libc2g2.dylib", "c2g2.dll")
_PACKAGE_DIR = os.path.dirname(os.path.abspath(__file__))


def _beside_package():
    for name in LIBRARY_NAMES:
        path = os.path.join(_PACKAGE_DIR, name)
        if os.path.isfile(path):
            return path
    return None


def _in_build_tree():
    """lib/libc2g2 of the build folder, when this package is plugin/python/c2g2 of a source checkout."""
    root = os.path.normpath(os.path.join(_PACKAGE_DIR, "..", "..", ".."))
    if not os.path.isfile(os.path.join(root, "sdk", "include", "c2g2", "c2g2.h")):
        return None
    build = os.path.join(root, os.environ.get("C2G2_BUILD_DIR") or "build")
    for name in LIBRARY_NAMES:
        path = os.path.join(build, "lib", name)
        if os.path.isfile(path):
            return path
    return None


def library_path():
    """The library this binding loads: C2G2_LIBRARY, beside the package, the build tree, the system
    loader's search; None when there is none."""
    return (os.environ.get("C2G2_LIBRARY") or _beside_package() or _in_build_tree()
            or ctypes.util.find_library("c2g2"))


_lib = None

# A library newer than this binding has larger structs, and its *_init
# functions write their whole size: new_struct lets them write into this much
# scratch memory and keeps the fields the binding knows.
_STRUCT_SCRATCH_BYTES = 4096


def new_struct(struct_type, init_function):
    """A struct_type at the library's defaults (its `init_function`, e.g. "run_options_init"), with struct_size
    this binding's size, so the library reads only the fields the binding declares."""
    scratch = ctypes.create_string_buffer(_STRUCT_SCRATCH_BYTES)
    init = getattr(lib(), init_function)
    init(ctypes.cast(scratch, init.argtypes[0]))
    value = struct_type.from_buffer_copy(scratch.raw[:ctypes.sizeof(struct_type)])
    value.struct_size = ctypes.sizeof(struct_type)
    return value


def load_library(path):
    """Loads and ABI-checks the library at `path` now, instead of searching on first use (a host such as a
    Blender add-on that has its own setting). OSError when that file is no usable libc2g2, or when another
    file is already loaded: a process keeps the first library it loads."""
    global _lib
    path = os.path.abspath(path)
    if _lib is not None:
        if os.path.realpath(_lib.path) != os.path.realpath(path):
            raise OSError("%s is loaded already; restart the program to use %s" % (_lib.path, path))
        return _lib
    if not os.path.isfile(path):
        raise OSError("%s: no such file (the path of libc2g2 was expected)" % path)
    _lib = _checked(path)
    return _lib


def _checked(path):
    """The library at `path`, with what C2G2_CHECK_ABI() checks for a C program: the version and every struct."""
    loaded = _Library(path)
    status = loaded.check_abi(ABI_VERSION, ctypes.sizeof(ModelReader))
    for struct_id, struct in ((STRUCT_RUN_OPTIONS, RunOptions), (STRUCT_OPTION_LIMITS, OptionLimits),
                              (STRUCT_RETARGET_OPTIONS, RetargetOptions), (STRUCT_EXPORT_OPTIONS, ExportOptions),
                              (STRUCT_CHARACTER_LOAD_OPTIONS, CharacterLoadOptions),
                              (STRUCT_STREAM_OPTIONS, StreamOptions)):
        if status == 0:
            status = loaded.check_struct_size(struct_id, ctypes.sizeof(struct))
    if status != 0:
        raise OSError("%s: %s" % (path, loaded.last_error_message().decode("utf-8", "replace")))
    return loaded


def lib():
    """The library, loaded and ABI-checked on first use (OSError when absent)."""
    global _lib
    if _lib is None:
        path = library_path()
        if not path:
            raise OSError("libc2g2 not found: set C2G2_LIBRARY to the path of libc2g2.so, or put the library beside "
                          "the c2g2 package (%s) or on the system loader's path" % _PACKAGE_DIR)
        _lib = _checked(path)
    return _lib

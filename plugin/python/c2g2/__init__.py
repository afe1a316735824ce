"""Python binding of the C2G2 co-speech gesture SDK, over its C ABI (ctypes).

    import c2g2
    model = c2g2.Model.load("pack.c2g2")
    session = c2g2.Session(model).configure(sampler="ddim", seed=3)
    session.set_speech_file("speech.wav")
    take, _ = session.generate()
    faster, _ = session.generate(options=c2g2.RunOptions(sampler="ddim", steps=10))
    clip = c2g2.retarget(c2g2.Character.mannequin(), take)
    rotations, translations = clip.sample_pose(1.5)
    clip.export("talking.glb")
    live = c2g2.Stream(model, lookahead=0.5)
    live.push(chunk_of_samples, sample_rate=48000); live.process()
    pose = live.read_frame(0)

The library comes from C2G2_LIBRARY (a path to libc2g2.so), beside the
package, the checkout's build tree or the system loader's search path
(c2g2._native.library_path()), unless c2g2.load_library(path) chose one
first. Failing calls raise C2g2Error with the
library's message.
"""
from ._native import load_library
from .errors import C2g2Error, CancelledError, NotReadyError
from .plugin import CLAMP, LOOP, Character, Clip, PoseRetargeter, RetargetMap, export_ted_bvh, retarget, retarget_presets
from .sdk import (C2M, JSON, REAL_LENGTH, UNIT, Model, Motion, RunOptions, Session, Stream, detect_onsets,
                  kernel_isa, kernel_precision, set_compute_threads, version)

__all__ = [
    "C2g2Error", "CancelledError", "NotReadyError", "CLAMP", "LOOP", "Character", "Clip", "PoseRetargeter", "RetargetMap", "export_ted_bvh", "retarget",
    "retarget_presets", "C2M", "JSON", "REAL_LENGTH", "UNIT", "Model", "Motion", "RunOptions", "Session", "Stream",
    "detect_onsets", "kernel_isa", "kernel_precision", "load_library", "set_compute_threads", "version",
]

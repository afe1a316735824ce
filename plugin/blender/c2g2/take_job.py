"""One generation or in-between, computed off Blender's main thread.

A TakeRequest is filled on the main thread from the scene (nothing in it touches bpy); TakeJob runs it,
in the calling thread (run) or a thread of its own (start), reports progress and can be cancelled from
any thread. The result is the unit motion (kept on the Action for later in-betweens) and, for every
Blender frame of the take, the character's local joint rotations.
"""
import threading
from dataclasses import dataclass, field
from typing import List, Optional, Tuple

from . import binding


@dataclass
class TakeRequest:
    model: object                     # binding.Model
    character_glb: bytes              # the armature (armature_character.character_glb)
    character_label: str
    speech_path: str
    map_source: str = "auto"          # auto | preset | file
    map_value: str = ""               # the preset's name or the map file's path
    mask: str = "full"
    sampler: str = "ddim"
    steps: int = 50
    seed: int = 0
    guidance: Optional[float] = None  # None: the model's own
    use_speaker: bool = False        # the real-length take for the armature's bone lengths (speaker decoder)
    body_correction: bool = True     # keep the hands out of the body (the SDK's retarget option)
    proportions: str = "auto"        # auto | on | off: short arms' hands by the gesture's positions (the same)
    pins: List[Tuple[int, List[float]]] = field(default_factory=list)  # (model frame, unit dirs)
    keep_motion: Optional[bytes] = None  # in-between: the take's unit motion (JSON) and its frames
    keep_real: Optional[bytes] = None    # and its real-length motion, when the take was one
    begin: int = 0
    end: int = 0
    scene_fps: float = 24.0           # the take is sampled at every Blender frame from its first


@dataclass
class TakeResult:
    motion_json: bytes                 # the unit motion, what an in-between keeps
    real_json: Optional[bytes]         # the real-length motion the Action shows, for a speaker-conditioned take
    joint_names: List[str]
    rotations: List[List[List[float]]]  # per Blender frame from the take's first, per joint: [x, y, z, w]
    kept_rotations: Optional[List[List[List[float]]]]  # in-between: the kept take at the same frames
    map_name: str
    detection: Optional[dict]  # the detection report of a detected map (None for presets and map files)


def retarget_map(map_source, map_value, character):
    """The map a panel or operator names: a preset, a map file, or detected on `character`."""
    if map_source == "preset":
        return binding.RetargetMap.preset(map_value)
    if map_source == "file":
        return binding.RetargetMap.load(map_value)
    return binding.RetargetMap.detect(character)


def scene_frame_count(model_frames, model_fps, scene_fps):
    """Blender frames from the take's first up to its last motion frame."""
    return int((model_frames - 1) / model_fps * scene_fps + 1e-6) + 1


def _sampled(clip, frames, scene_fps):
    return [clip.sample_pose(k / scene_fps)[0] for k in range(frames)]


class TakeJob:
    def __init__(self, request: TakeRequest):
        self.request = request
        self.progress = (0, 1)  # (done, total) steps
        self.result: Optional[TakeResult] = None
        self.error: Optional[BaseException] = None
        self._session = binding.Session(request.model)
        self._thread = None

    def run(self):
        """Computes the take in this thread; the outcome lands in result or error."""
        try:
            self.result = self._compute()
        except BaseException as e:  # handed to the main thread, which reports it
            self.error = e

    def start(self):
        self._thread = threading.Thread(target=self.run, name="c2g2 take", daemon=True)
        self._thread.start()

    @property
    def running(self):
        return self._thread is not None and self._thread.is_alive()

    def cancel(self):
        """From any thread: the run stops at its next step and ends with binding.CancelledError."""
        self._session.cancel()

    def wait(self):
        if self._thread is not None:
            self._thread.join()

    def _on_progress(self, done, total):
        self.progress = (done, max(total, 1))
        return False

    def _compute(self):
        r = self.request
        character = binding.Character.from_glb(r.character_glb, r.character_label)
        bone_map = retarget_map(r.map_source, r.map_value, character)
        session = self._session
        session.configure(sampler=r.sampler, steps=r.steps, seed=r.seed)
        if r.guidance is not None:
            session.configure(guidance=r.guidance)
        session.set_speech_file(r.speech_path)
        speaker = r.use_speaker and r.model.has_speaker_decoder
        if speaker:
            session.set_reference(character.speaker_reference(r.model, bone_map))
        frames = session.take_frame_count
        for frame, dirs in r.pins:
            if 0 <= frame < frames:  # pins past this speech's end belong to a longer take
                session.set_pin(frame, dirs)
        session.set_progress(self._on_progress)
        kept = None
        if r.keep_motion is None:
            motion, real = session.generate()
        else:
            keep = binding.Motion.decode(r.keep_motion, binding.JSON)
            motion, real = session.inbetween(keep, r.begin, r.end)
        shown = real if speaker else motion
        frames = scene_frame_count(motion.frames, motion.fps, r.scene_fps)
        if r.keep_motion is not None:
            kept_shown = binding.Motion.decode(r.keep_real, binding.JSON) if speaker and r.keep_real else keep
            kept_clip = binding.retarget(character, kept_shown, bone_map, mask=r.mask, body_correction=r.body_correction,
                                         proportions=r.proportions)
            kept = _sampled(kept_clip, frames, r.scene_fps)
        clip = binding.retarget(character, shown, bone_map, mask=r.mask, body_correction=r.body_correction,
                                proportions=r.proportions)
        return TakeResult(motion_json=motion.encode(binding.JSON),
                          real_json=real.encode(binding.JSON) if speaker else None,
                          joint_names=character.joint_names(), rotations=_sampled(clip, frames, r.scene_fps),
                          kept_rotations=kept, map_name=bone_map.name,
                          detection=bone_map.detection_report() if r.map_source == "auto" else None)

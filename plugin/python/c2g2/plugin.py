"""Characters, retarget maps, clips and export (c2g2_plugin.h)."""
from __future__ import annotations

import ctypes
import json
from typing import Any, Dict, List, Optional, Sequence, Tuple

from . import _native
from ._handle import Handle, PathLike, copy_array, copy_bytes, names, out_handle, text
from .errors import check
from .sdk import Model, Motion

CLAMP, LOOP = 0, 1


def retarget_presets() -> List[str]:
    return names("retarget_preset_count", "retarget_preset_name")


class Character(Handle):
    """A rigged glTF humanoid, or the built-in mannequin."""

    _destroy = "character_destroy"

    @classmethod
    def load(cls, path: PathLike, allow_outside_uris: bool = False) -> Character:
        """allow_outside_uris: a .gltf may name buffer and image files outside its folder."""
        options = _native.new_struct(_native.CharacterLoadOptions, "character_load_options_init")
        options.allow_outside_uris = 1 if allow_outside_uris else 0
        h = out_handle()
        check(_native.lib().character_load_file_with_options(text(str(path)), ctypes.byref(options), ctypes.byref(h)))
        return cls(h.value)

    @classmethod
    def from_glb(cls, data: bytes, label: Optional[str] = None) -> Character:
        data = bytes(data)
        h = out_handle()
        check(_native.lib().character_load_glb(data, len(data), text(label), ctypes.byref(h)))
        return cls(h.value)

    @classmethod
    def mannequin(cls, with_mesh: bool = True) -> Character:
        h = out_handle()
        check(_native.lib().character_create_mannequin(1 if with_mesh else 0, ctypes.byref(h)))
        return cls(h.value)

    @property
    def joint_count(self) -> int:
        return self._get("character_joint_count", ctypes.c_int32)

    def joint_names(self) -> List[str]:
        return names("character_joint_count", "character_joint_name", self)

    def joint_parent(self, joint: int) -> int:
        parent = ctypes.c_int32()
        check(_native.lib().character_joint_parent(self, joint, ctypes.byref(parent)))
        return parent.value

    def find_joint(self, name: str) -> int:
        joint = ctypes.c_int32()
        check(_native.lib().character_find_joint(self, text(name), ctypes.byref(joint)))
        return joint.value

    def clip_names(self) -> List[str]:
        return names("character_clip_count", "character_clip_name", self)

    def encode_glb(self) -> bytes:
        """The character's own document (mesh, skin, textures) as .glb bytes."""
        return copy_bytes("character_encode_glb", self)

    def speaker_reference(self, model: Model, retarget_map: Optional[RetargetMap] = None,
                          normalize: bool = True) -> List[float]:
        """The character's own bone lengths as a real-length reference frame for Session.set_reference."""
        return copy_array("character_speaker_reference", ctypes.c_float, self, retarget_map, model,
                          1 if normalize else 0)

    def body_capsules(self, retarget_map: Optional[RetargetMap] = None) -> List[Dict[str, Any]]:
        """The capsules retargeting keeps the hands out of: {"joint", "part" ("torso", "head", "upper_arm",
        "forearm", "hand"), "side" ("middle", "left", "right"), "a", "b" (rest-pose ends), "radius"}."""
        parts = ("torso", "head", "upper_arm", "forearm", "hand")
        sides = ("middle", "left", "right")
        return [{"joint": c.joint, "part": parts[c.part], "side": sides[c.side], "a": [c.ax, c.ay, c.az],
                 "b": [c.bx, c.by, c.bz], "radius": c.radius}
                for c in copy_array("character_body_capsules", _native.BodyCapsule, self, retarget_map)]


class RetargetMap(Handle):
    """Where the canonical humanoid's bones are in a skeleton."""

    _destroy = "retarget_map_destroy"

    @classmethod
    def preset(cls, name: str) -> RetargetMap:
        h = out_handle()
        check(_native.lib().retarget_map_from_preset(text(name), ctypes.byref(h)))
        return cls(h.value)

    @classmethod
    def load(cls, path: PathLike) -> RetargetMap:
        h = out_handle()
        check(_native.lib().retarget_map_load_file(text(str(path)), ctypes.byref(h)))
        return cls(h.value)

    @classmethod
    def from_json(cls, json_text: str, label: Optional[str] = None) -> RetargetMap:
        data = json_text.encode("utf-8")
        h = out_handle()
        check(_native.lib().retarget_map_decode(data, len(data), text(label), ctypes.byref(h)))
        return cls(h.value)

    @classmethod
    def detect(cls, character: Character) -> RetargetMap:
        h = out_handle()
        check(_native.lib().retarget_map_detect(character, ctypes.byref(h)))
        return cls(h.value)

    @property
    def name(self) -> str:
        return self._get("retarget_map_name", ctypes.c_char_p).decode()

    @property
    def detection_confidence(self) -> float:
        """0..1, for a map from detect() (C2g2Error for presets and files)."""
        return self._get("retarget_map_detection_confidence", ctypes.c_double)

    def detection_report(self) -> Dict[str, Any]:
        """What detection decided and why, as a dict (assets_schema/retarget_detection.schema.json)."""
        return json.loads(copy_bytes("retarget_map_detection_report", self).rstrip(b"\0").decode("utf-8"))


def _export_options(animation_name, markers=None):
    """The options and what must outlive them. `markers`: (kind, seconds) or (kind, seconds, label) items, as
    Stream.events() gives them."""
    options = _native.new_struct(_native.ExportOptions, "export_options_init")
    keep = [text(animation_name)]
    options.animation_name = keep[0]
    items = list(markers or [])
    if items:
        array = (_native.Marker * len(items))()
        for slot, item in zip(array, items):
            slot.kind, slot.seconds = text(item[0]), float(item[1])
            slot.label = text(item[2]) if len(item) > 2 else None
        keep.append(array)
        options.markers = ctypes.cast(array, ctypes.POINTER(_native.Marker))
        options.marker_count = len(items)
    return options, keep


class Clip(Handle):
    """A motion retargeted onto a character; sample it at any time or export it."""

    _destroy = "clip_destroy"

    def __init__(self, handle: int, character: Character) -> None:
        super().__init__(handle)
        self._character = character

    @property
    def frames(self) -> int:
        return self._get("clip_frame_count", ctypes.c_int64)

    @property
    def fps(self) -> float:
        return self._get("clip_fps", ctypes.c_double)

    @property
    def duration(self) -> float:
        return self._get("clip_duration", ctypes.c_double)

    @property
    def joint_count(self) -> int:
        return self._get("clip_joint_count", ctypes.c_int32)

    @property
    def report(self) -> str:
        return self._get("clip_report", ctypes.c_char_p).decode()

    def sample_pose(self, time_s: float, playback: int = CLAMP) -> Tuple[List[List[float]], List[List[float]]]:
        """([x, y, z, w] per joint, [x, y, z] per joint) at `time_s` seconds."""
        joints = self.joint_count
        rotations = (ctypes.c_float * (4 * joints))()
        translations = (ctypes.c_float * (3 * joints))()
        check(_native.lib().clip_sample_pose(self, time_s, playback, rotations, 4 * joints, translations, 3 * joints))
        return ([list(rotations[4 * j:4 * j + 4]) for j in range(joints)],
                [list(translations[3 * j:3 * j + 3]) for j in range(joints)])

    def export(self, path: PathLike, animation_name: Optional[str] = None,
               markers: Optional[Sequence[Sequence[Any]]] = None) -> None:
        """`markers`: (kind, seconds[, label]) items written into the animation's extras, e.g. Stream.events()."""
        options, _keep = _export_options(animation_name, markers)
        check(_native.lib().clip_export_file(self, text(str(path)), ctypes.byref(options)))

    def export_preview(self, path: PathLike, frames: Optional[Sequence[int]] = None) -> None:
        """A PNG of `frames` (default: four spread over the take) side by side."""
        frames = list(frames or [])
        array = (ctypes.c_int64 * len(frames))(*frames) if frames else None
        check(_native.lib().clip_export_preview_png(self, text(str(path)), array, len(frames)))

    def encode_glb(self, animation_name: Optional[str] = None,
                   markers: Optional[Sequence[Sequence[Any]]] = None) -> bytes:
        options, _keep = _export_options(animation_name, markers)
        return copy_bytes("clip_encode_glb", self, ctypes.byref(options))


# c2g2_retarget_options.proportions (C2G2_PROPORTIONS_*).
_PROPORTIONS = {"auto": 0, "off": 1, "on": 2}


def _retarget_options(mask, weight, base_clip, body_correction, proportions):
    if proportions not in _PROPORTIONS:
        raise ValueError(f"proportions must be one of {', '.join(_PROPORTIONS)}, not {proportions!r}")
    options = _native.new_struct(_native.RetargetOptions, "retarget_options_init")
    options.mask = text(mask)
    options.base_clip = text(base_clip)
    options.weight = weight
    options.body_correction = 1 if body_correction else 0
    options.proportions = _PROPORTIONS[proportions]
    return options


def retarget(character: Character, motion: Motion, retarget_map: Optional[RetargetMap] = None, mask: str = "full",
             weight: float = 1.0, base_clip: Optional[str] = None, body_correction: bool = True,
             proportions: str = "auto") -> Clip:
    """`body_correction` keeps the hands and forearms out of the body; `proportions` ("auto", "off", "on")
    places the hands of arms short for their shoulders by the gesture's positions relative to the shoulders
    ("auto": only where the arms are short). The clip's report says what each did."""
    options = _retarget_options(mask, weight, base_clip, body_correction, proportions)
    h = out_handle()
    check(_native.lib().retarget(character, retarget_map, motion, ctypes.byref(options), ctypes.byref(h)))
    return Clip(h.value, character)


class PoseRetargeter(Handle):
    """Puts one pose at a time on a character, as a game plays a live stream:
    apply(Stream.read_time(t)) gives ([x, y, z, w] per joint, [x, y, z] per joint);
    capture(rotations) turns a pose of the character back into direction vectors.
    One per thread."""

    _destroy = "pose_retargeter_destroy"

    def __init__(self, character: Character, retarget_map: Optional[RetargetMap] = None, mask: str = "full",
                 weight: float = 1.0, base_clip: Optional[str] = None, body_correction: bool = True,
                 proportions: str = "auto") -> None:
        options = _retarget_options(mask, weight, base_clip, body_correction, proportions)
        h = out_handle()
        check(_native.lib().pose_retargeter_create(character, retarget_map, ctypes.byref(options), ctypes.byref(h)))
        super().__init__(h.value)
        self._character = character
        self._joints = self._get("pose_retargeter_joint_count", ctypes.c_int32)

    @property
    def joint_count(self) -> int:
        return self._joints

    def apply(self, unit_dirs: Sequence[float]) -> Tuple[List[List[float]], List[List[float]]]:
        pose = (ctypes.c_float * len(unit_dirs))(*unit_dirs)
        rotations = (ctypes.c_float * (4 * self._joints))()
        translations = (ctypes.c_float * (3 * self._joints))()
        check(_native.lib().pose_retargeter_apply(self, pose, len(unit_dirs), rotations, 4 * self._joints,
                                                  translations, 3 * self._joints))
        return ([list(rotations[4 * j:4 * j + 4]) for j in range(self._joints)],
                [list(translations[3 * j:3 * j + 3]) for j in range(self._joints)])

    def capture(self, rotations: Sequence[Sequence[float]], pose_dim: int = 126) -> List[float]:
        """The inverse of apply: the character's pose ([x, y, z, w] local rotation per joint) as `pose_dim`
        unit direction vectors (Model.pose_dim) that retarget back onto it, e.g. for Session.set_pin."""
        flat = [float(c) for q in rotations for c in q]
        array = (ctypes.c_float * len(flat))(*flat)
        dirs = (ctypes.c_float * pose_dim)()
        check(_native.lib().pose_retargeter_capture(self, array, len(flat), dirs, pose_dim))
        return list(dirs)


def export_ted_bvh(motion: Motion, path: PathLike) -> None:
    check(_native.lib().motion_export_ted_bvh(motion, text(str(path))))

"""The add-on's operators, on the active armature: c2g2.generate, c2g2.inbetween, c2g2.pin, c2g2.clear_pins.

From a script (bpy.ops.c2g2.generate(audio_path=...)) a run blocks until its Action is written; from the
interface (invoke) it runs on a thread of its own, shows its progress in the status bar, keeps the
interface live and stops on Esc. Options left unset come from the scene's C2G2 panel. Errors are
Blender reports carrying the SDK's message.
"""
import json
import math
import os

import bpy

from . import action_keys, armature_character, library, preferences, settings
from .take_job import TakeJob, TakeRequest, retarget_map

_running = set()  # the jobs of modal runs in flight

PINS = "c2g2_pins"            # on the armature object: {Blender frame: unit dirs}, used by the next run
DETECTION = "c2g2_detection"  # on the armature object: the last detected map's report (JSON)


def running_jobs():
    """The TakeJobs that runs started from the interface are computing now."""
    return set(_running)


class TakeError(Exception):
    """A problem with the scene or the options, reported as it is."""


def _armature(context):
    obj = context.active_object
    if obj is None or obj.type != "ARMATURE":
        raise TakeError("select an armature: the active object is %s" % ("none" if obj is None else
                                                                           "a " + obj.type.lower()))
    return obj


def scene_fps(scene):
    return scene.render.fps / scene.render.fps_base


def _sound_strip(scene):
    editor = scene.sequence_editor
    if editor is None:
        return None
    active = editor.active_strip
    if active is not None and active.type == "SOUND":
        return active
    return next((s for s in editor.sequences_all if s.type == "SOUND"), None)


def _speech(context, settings_, audio_path):
    """(speech file, first Blender frame of the take, whether it is a file to add to the sequencer)."""
    if audio_path or settings_.speech_source == "file":
        path = bpy.path.abspath(audio_path or settings_.audio_path)
        if not path:
            raise TakeError("no speech: choose a speech file")
        if not os.path.isfile(path):
            raise TakeError("%s: no such speech file" % path)
        return path, 1, True
    strip = _sound_strip(context.scene)
    if strip is None:
        raise TakeError("no sound strip in the sequencer")
    return bpy.path.abspath(strip.sound.filepath), int(strip.frame_start), False


def _add_sound(scene, path):
    editor = scene.sequence_editor or scene.sequence_editor_create()
    if any(s.type == "SOUND" and bpy.path.abspath(s.sound.filepath) == path for s in editor.sequences_all):
        return
    channel = 1 + max((s.channel for s in editor.sequences_all), default=0)
    editor.sequences.new_sound(os.path.basename(path), path, channel, 1)


def _map_value(settings_, map_source):
    """The panel's preset or map file, for `map_source`."""
    return settings_.preset if map_source == "preset" else bpy.path.abspath(settings_.map_path)


def _pins(obj, first, fps, model_fps):
    stored = json.loads(obj.get(PINS, "{}"))
    return [(round((int(f) - first) / fps * model_fps), dirs) for f, dirs in sorted(stored.items(), key=lambda i: int(i[0]))
            if int(f) >= first]


class _TakeOperator:
    """What generate and in-between share: options, the request, the run (blocking or modal), the reports."""

    sampler: bpy.props.EnumProperty(name="Sampler", items=settings.SAMPLERS)
    steps: bpy.props.IntProperty(name="Steps", min=1, max=1000)
    seed: bpy.props.IntProperty(name="Seed", min=0)
    guidance: bpy.props.FloatProperty(name="Guidance", min=0.0, max=20.0)
    mask: bpy.props.EnumProperty(name="Mask", items=settings.MASKS)
    map_source: bpy.props.EnumProperty(name="Map", items=settings.MAP_SOURCES)
    map_value: bpy.props.StringProperty(name="Preset or map file")
    use_speaker: bpy.props.BoolProperty(name="Armature's proportions")
    body_correction: bpy.props.BoolProperty(name="Keep hands out of the body")
    proportions: bpy.props.EnumProperty(name="Fit short arms", items=settings.PROPORTIONS)

    verb = "generating"

    def _option(self, name, scene_value):
        return getattr(self, name) if self.properties.is_property_set(name) else scene_value

    def _request(self, context, obj, speech_path, first):
        s = context.scene.c2g2
        model = library.model(preferences.get(context))
        map_source = self._option("map_source", s.map_source)
        map_value = self._option("map_value", _map_value(s, map_source))
        guidance = (self.guidance if self.properties.is_property_set("guidance")
                    else None if s.use_model_guidance else s.guidance)
        return TakeRequest(
            model=model, character_glb=armature_character.character_glb(obj), character_label=obj.name,
            speech_path=speech_path, map_source=map_source, map_value=map_value, mask=self._option("mask", s.mask),
            sampler=self._option("sampler", s.sampler), steps=self._option("steps", s.steps),
            seed=self._option("seed", s.seed), guidance=guidance,
            use_speaker=self._option("use_speaker", s.use_speaker),
            body_correction=self._option("body_correction", s.body_correction),
            proportions=self._option("proportions", s.proportions),
            pins=_pins(obj, first, scene_fps(context.scene), model.fps), scene_fps=scene_fps(context.scene))

    # -- running ---------------------------------------------------------------------------------------------
    def _prepare(self, context):
        """The job, or None after reporting why there is none."""
        try:
            self._obj = _armature(context)
            self._job = TakeJob(self.request(context, self._obj))
            return self._job
        except (TakeError, RuntimeError, library.binding.C2g2Error) as e:
            self.report({"ERROR"}, str(e))
            return None

    def execute(self, context):
        job = self._prepare(context)
        if job is None:
            return {"CANCELLED"}
        job.run()
        return self._finish(context)

    def invoke(self, context, event):
        if context.window is None:
            return self.execute(context)
        job = self._prepare(context)
        if job is None:
            return {"CANCELLED"}
        job.start()
        _running.add(job)
        wm = context.window_manager
        self._timer = wm.event_timer_add(0.1, window=context.window)
        wm.progress_begin(0, 1000)
        self._status(context)
        wm.modal_handler_add(self)
        return {"RUNNING_MODAL"}

    def modal(self, context, event):
        if event.type == "ESC" and event.value == "PRESS":
            self._job.cancel()
            return {"RUNNING_MODAL"}  # the run stops at its next step; the next timer tick finishes
        if event.type != "TIMER":
            return {"PASS_THROUGH"}
        if self._job.running:
            done, total = self._job.progress
            context.window_manager.progress_update(int(1000 * done / total))
            self._status(context)
            return {"RUNNING_MODAL"}
        self._end_modal(context)
        return self._finish(context)

    def cancel(self, context):
        """Blender ends the operator (a file is loaded, the window closes): stop the run and wait for it."""
        self._job.cancel()
        self._job.wait()
        self._end_modal(context)

    def _status(self, context):
        done, total = self._job.progress
        context.workspace.status_text_set("C2G2: %s, step %d of %d (Esc cancels)" % (self.verb, done, total))

    def _end_modal(self, context):
        _running.discard(self._job)
        context.window_manager.event_timer_remove(self._timer)
        context.window_manager.progress_end()
        context.workspace.status_text_set(None)

    def _finish(self, context):
        job = self._job
        if isinstance(job.error, library.binding.CancelledError):
            self.report({"WARNING"}, "C2G2: %s cancelled; nothing was changed" % self.verb)
            return {"CANCELLED"}
        if job.error is not None:
            self.report({"ERROR"}, str(job.error))
            return {"CANCELLED"}
        try:
            self.apply(context, self._obj, job.result)
        except TakeError as e:
            self.report({"ERROR"}, str(e))
            return {"CANCELLED"}
        if job.result.detection is not None:
            self._obj[DETECTION] = json.dumps(job.result.detection)
        elif DETECTION in self._obj:
            del self._obj[DETECTION]
        return {"FINISHED"}


def _pose_rotations(obj, joint_names, rotations, skip_rest):
    """{bone: [Quaternion per frame]} of a take's clip rotations; with skip_rest, bones that never leave their
    rest pose are left out."""
    rest = armature_character.rest_rotations(obj)
    per_frame = [armature_character.pose_rotations(obj, joint_names, r, rest) for r in rotations]
    out = {bone: [frame[bone] for frame in per_frame] for bone in per_frame[0]} if per_frame else {}
    if skip_rest:
        out = {b: qs for b, qs in out.items() if any(q.rotation_difference(q.__class__()).angle > 1e-6 for q in qs)}
    return out


class C2G2_OT_generate(_TakeOperator, bpy.types.Operator):
    """Generate gestures for the speech as a new Action on the active armature"""

    bl_idname = "c2g2.generate"
    bl_label = "Generate"
    bl_options = {"REGISTER", "UNDO"}

    audio_path: bpy.props.StringProperty(name="Speech file", subtype="FILE_PATH",
                                         description="Empty: the panel's speech (a file or the sound strip)")

    def request(self, context, obj):
        path, first, from_file = _speech(context, context.scene.c2g2, self.audio_path)
        self._speech_path, self._first, self._from_file = path, first, from_file
        return self._request(context, obj, path, first)

    def apply(self, context, obj, result):
        frames = [self._first + k for k in range(len(result.rotations))]
        rotations = _pose_rotations(obj, result.joint_names, result.rotations, skip_rest=True)
        action = bpy.data.actions.new(os.path.splitext(os.path.basename(self._speech_path))[0])
        action.use_fake_user = False
        for bone in rotations:
            obj.pose.bones[bone].rotation_mode = "QUATERNION"
        action_keys.write_rotations(action, frames, rotations)
        action_keys.store_motions(action, result.motion_json, result.real_json)
        action[action_keys.SPEECH] = self._speech_path
        action[action_keys.FIRST_FRAME] = self._first
        if obj.animation_data is None:
            obj.animation_data_create()
        obj.animation_data.action = action
        scene = context.scene
        if self._from_file:
            _add_sound(scene, self._speech_path)
        scene.frame_end = max(scene.frame_end, frames[-1])
        self.report({"INFO"}, "C2G2: %s, %d frames on %s (map %s)" % (action.name, len(frames), obj.name,
                                                                     result.map_name))


def _differ(a, b):
    """Whether two rotations differ at all. Both come from the library's float32 poses, so an unchanged
    frame gives the same numbers; mathutils' single-precision angles would miss changes under about 0.02°."""
    return min(max(abs(x - y) for x, y in zip(a, b)), max(abs(x + y) for x, y in zip(a, b))) > 1e-7


def _selected_key_range(action):
    frames = [k.co[0] for c in action.fcurves for k in c.keyframe_points if k.select_control_point]
    return (math.floor(min(frames)), math.ceil(max(frames))) if frames else None


class C2G2_OT_inbetween(_TakeOperator, bpy.types.Operator):
    """Regenerate the frames of the preview range (or the selected keyframes' range) and keep the rest"""

    bl_idname = "c2g2.inbetween"
    bl_label = "In-between"
    bl_options = {"REGISTER", "UNDO"}

    frame_start: bpy.props.IntProperty(name="First frame", description="Unset: the preview range's or the "
                                                                        "selected keyframes' first")
    frame_end: bpy.props.IntProperty(name="Last frame", description="Included")

    verb = "in-betweening"

    def _range(self, context, action):
        scene = context.scene
        if self.properties.is_property_set("frame_start") and self.properties.is_property_set("frame_end"):
            return self.frame_start, self.frame_end
        if scene.use_preview_range:
            return scene.frame_preview_start, scene.frame_preview_end
        selected = _selected_key_range(action)
        if selected is None:
            raise TakeError("no range: set a preview range, select keyframes, or give frame_start and frame_end")
        return selected

    def request(self, context, obj):
        action = obj.animation_data.action if obj.animation_data else None
        if action is None or action_keys.MOTION not in action:
            raise TakeError("%s has no C2G2 take to in-between: generate one first" % obj.name)
        first = int(action[action_keys.FIRST_FRAME])
        start, end = self._range(context, action)
        fps, model = scene_fps(context.scene), library.model(preferences.get(context))
        keep = action[action_keys.MOTION].encode("utf-8")
        frames = library.binding.Motion.decode(keep, library.binding.JSON).frames
        begin = max(0, math.ceil((start - first) / fps * model.fps - 1e-6))
        stop = min(frames, math.floor((end - first) / fps * model.fps + 1e-6) + 1)
        if start > end or begin >= stop:
            raise TakeError("frames %d to %d hold no frame of the take (frames %d to %d)" % (
                start, end, first, first + math.floor((frames - 1) / model.fps * fps)))
        self._action, self._first = action, first
        request = self._request(context, obj, action[action_keys.SPEECH], first)
        request.keep_motion, request.begin, request.end = keep, begin, stop
        if action_keys.REAL_MOTION in action:
            request.keep_real = action[action_keys.REAL_MOTION].encode("utf-8")
        return request

    def apply(self, context, obj, result):
        if obj.animation_data is None or obj.animation_data.action != self._action:
            raise TakeError("%s's Action changed while in-betweening; nothing was written" % obj.name)
        frames = [self._first + k for k in range(len(result.rotations))]
        new = _pose_rotations(obj, result.joint_names, result.rotations, skip_rest=False)
        kept = _pose_rotations(obj, result.joint_names, result.kept_rotations, skip_rest=False)
        differs = {b: [_differ(q, kept[b][k]) for k, q in enumerate(qs)] for b, qs in new.items()}
        changed = {f for k, f in enumerate(frames) if any(d[k] for d in differs.values())}
        moving = {b: new[b] for b, d in differs.items() if any(d)}
        for bone in moving:
            obj.pose.bones[bone].rotation_mode = "QUATERNION"
        action_keys.write_rotations(self._action, frames, moving, only_frames=changed)
        action_keys.store_motions(self._action, result.motion_json, result.real_json)
        self.report({"INFO"}, "C2G2: %d frames regenerated on %s" % (len(changed), obj.name))


class C2G2_OT_pin(bpy.types.Operator):
    """Pin the armature's current pose at the current frame: the next generate or in-between passes through it"""

    bl_idname = "c2g2.pin"
    bl_label = "Pin"
    bl_options = {"REGISTER", "UNDO"}

    frame: bpy.props.IntProperty(name="Frame", description="Unset: the current frame")

    def execute(self, context):
        try:
            obj = _armature(context)
            s = context.scene.c2g2
            binding = library.load(preferences.get(context))
            model = library.model(preferences.get(context))
            character = binding.Character.from_glb(armature_character.character_glb(obj), obj.name)
            bone_map = retarget_map(s.map_source, _map_value(s, s.map_source), character)
            local = armature_character.local_rotations(obj)
            rotations = [local[name] for name in character.joint_names()]
            dirs = binding.PoseRetargeter(character, bone_map).capture(rotations, model.pose_dim)
        except (TakeError, RuntimeError, library.binding.C2g2Error) as e:
            self.report({"ERROR"}, str(e))
            return {"CANCELLED"}
        frame = self.frame if self.properties.is_property_set("frame") else context.scene.frame_current
        pins = json.loads(obj.get(PINS, "{}"))
        pins[str(frame)] = dirs
        obj[PINS] = json.dumps(pins)
        self.report({"INFO"}, "C2G2: pose pinned at frame %d on %s" % (frame, obj.name))
        return {"FINISHED"}


class C2G2_OT_clear_pins(bpy.types.Operator):
    """Remove the armature's pins"""

    bl_idname = "c2g2.clear_pins"
    bl_label = "Clear pins"
    bl_options = {"REGISTER", "UNDO"}

    def execute(self, context):
        try:
            obj = _armature(context)
        except TakeError as e:
            self.report({"ERROR"}, str(e))
            return {"CANCELLED"}
        if PINS in obj:
            del obj[PINS]
        return {"FINISHED"}


classes = (C2G2_OT_generate, C2G2_OT_inbetween, C2G2_OT_pin, C2G2_OT_clear_pins)


def register():
    for cls in classes:
        bpy.utils.register_class(cls)


def unregister():
    for cls in reversed(classes):
        bpy.utils.unregister_class(cls)

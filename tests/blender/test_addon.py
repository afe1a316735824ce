"""The Blender add-on's operators as scripts call them, in headless Blender: run by run_in_blender.py
(blender -b --factory-startup). Every Action is checked against the library's own retargeted clip of the
motion it holds, onto the original character file, at every Blender frame.
"""
import json
import math
import os
import sys
import unittest

import bpy
from mathutils import Quaternion

sys.path.insert(0, os.path.dirname(os.path.abspath(__file__)))
from blender_support import (ARGS, MODEL_FPS, Character, blender_deltas, degrees, evaluated,  # noqa: E402
                             import_character, local_quaternions, sdk, take_frames, write_mannequin)

BLEND = 4  # motion frames either side of an in-between that fade (docs/sampling.md)


class RecordingLayout:
    """Stands in for a panel's layout: records the labels, properties and operators drawn."""

    def __init__(self, texts=None, operators=None):
        self.texts = [] if texts is None else texts
        self.operators = [] if operators is None else operators

    def label(self, text="", icon="NONE"):
        self.texts.append(text)

    def prop(self, data, name, text=None, **_):
        self.texts.append("%s=%r" % (name, getattr(data, name)))

    def operator(self, idname, text=None, icon="NONE"):
        self.operators.append(idname)

    def _nested(self, *_, **__):
        return RecordingLayout(self.texts, self.operators)

    column = row = box = _nested


class AddonTests(unittest.TestCase):
    mannequin = None

    @classmethod
    def setUpClass(cls):
        cls.mannequin = write_mannequin()

    def setUp(self):
        scene = bpy.context.scene
        scene.render.fps, scene.render.fps_base = 24, 1.0
        scene.use_preview_range = False
        # The checks against the library's clip compare bone for bone; keeping the hands out of the body fits its
        # capsules to the armature's proportions here and to the file's mesh there, so it has a test of its own.
        scene.c2g2.body_correction = False

    def assert_action_is_the_librarys_clip(self, obj, character, limit_deg=0.01):
        """Every Blender frame of the take against the library's clip of the Action's motion onto the
        original file, sampled at that frame's time."""
        action = obj.animation_data.action
        motion, frames, fps = take_frames(action)
        clip = sdk.retarget(character.sdk, motion, sdk.RetargetMap.detect(character.sdk), body_correction=False)
        got = evaluated(obj, frames, blender_deltas)
        worst = (0.0, "")
        for k, f in enumerate(frames):
            expected = character.deltas(clip.sample_pose(k / fps)[0])
            for name, q in expected.items():
                if name in got[f]:
                    worst = max(worst, (degrees(got[f][name], q), "%s at frame %d" % (name, f)))
        self.assertLess(worst[0], limit_deg, "worst: " + worst[1])
        return motion, frames

    def test_generate_keys_the_librarys_clip_on_every_frame(self):
        obj = import_character(self.mannequin)
        result = bpy.ops.c2g2.generate(audio_path=ARGS.speech, steps=10, seed=3)
        self.assertEqual(result, {"FINISHED"})
        action = obj.animation_data.action
        self.assertEqual(action.name, os.path.splitext(os.path.basename(ARGS.speech))[0])
        motion, frames = self.assert_action_is_the_librarys_clip(obj, Character(self.mannequin))
        # Resampled from 15 fps to the scene's 24, from frame 1, a key on every frame.
        self.assertEqual(frames[0], 1)
        self.assertEqual(len(frames), int((motion.frames - 1) / 15 * 24 + 1e-6) + 1)
        for curve in action.fcurves:
            self.assertEqual([round(k.co[0]) for k in curve.keyframe_points], frames, curve.data_path)
        sounds = [s for s in bpy.context.scene.sequence_editor.sequences_all if s.type == "SOUND"]
        self.assertEqual([(bpy.path.abspath(s.sound.filepath), s.frame_start) for s in sounds],
                         [(ARGS.speech, 1)])
        # Gestures, not a held pose: the arms move by degrees over the take.
        deltas = evaluated(obj, [frames[0], frames[len(frames) // 2]], blender_deltas)
        self.assertGreater(degrees(deltas[frames[0]]["leftLowerArm"], deltas[frames[len(frames) // 2]]["leftLowerArm"]),
                           1.0)

    def test_the_same_seed_gives_the_same_action(self):
        obj = import_character(self.mannequin)
        bpy.ops.c2g2.generate(audio_path=ARGS.speech, steps=10, seed=5)
        first = obj.animation_data.action
        bpy.ops.c2g2.generate(audio_path=ARGS.speech, steps=10, seed=5)
        second = obj.animation_data.action
        self.assertNotEqual(first, second)
        self.assertEqual(first["c2g2_motion"], second["c2g2_motion"])
        bpy.ops.c2g2.generate(audio_path=ARGS.speech, steps=10, seed=6)
        self.assertNotEqual(first["c2g2_motion"], obj.animation_data.action["c2g2_motion"])

    def test_inbetween_changes_only_its_range_and_the_blend(self):
        obj = import_character(self.mannequin)
        bpy.ops.c2g2.generate(audio_path=ARGS.speech, steps=10, seed=3)
        action = obj.animation_data.action
        _, frames, fps = take_frames(action)
        before = evaluated(obj, frames, local_quaternions)
        start, end = frames[len(frames) // 3], frames[len(frames) // 2]
        self.assertEqual(bpy.ops.c2g2.inbetween(frame_start=start, frame_end=end, seed=11), {"FINISHED"})
        self.assertIs(obj.animation_data.action, action)
        after = evaluated(obj, frames, local_quaternions)
        begin = math.ceil((start - 1) / fps * MODEL_FPS - 1e-6)
        stop = math.floor((end - 1) / fps * MODEL_FPS + 1e-6) + 1
        changed_inside = 0
        for f in frames:
            lo, hi = math.floor((f - 1) / fps * MODEL_FPS), math.ceil((f - 1) / fps * MODEL_FPS)
            worst = max(degrees(after[f][b], before[f][b]) for b in before[f])
            if hi < begin - BLEND or lo >= stop + BLEND:
                self.assertLess(worst, 1e-4, "frame %d is outside %d..%d and its blend" % (f, start, end))
            elif start <= f <= end:
                changed_inside += worst > 0.5
        self.assertGreater(changed_inside, (end - start) // 2)
        # And every frame is still the library's clip of the Action's (new) motion.
        self.assert_action_is_the_librarys_clip(obj, Character(self.mannequin))

    def test_inbetween_takes_the_preview_range(self):
        obj = import_character(self.mannequin)
        bpy.ops.c2g2.generate(audio_path=ARGS.speech, steps=10, seed=3)
        _, frames, _ = take_frames(obj.animation_data.action)
        before = evaluated(obj, frames, local_quaternions)
        scene = bpy.context.scene
        scene.use_preview_range = True
        scene.frame_preview_start, scene.frame_preview_end = frames[-20], frames[-1]
        self.assertEqual(bpy.ops.c2g2.inbetween(seed=12), {"FINISHED"})
        after = evaluated(obj, frames, local_quaternions)
        self.assertEqual(max(degrees(after[frames[10]][b], before[frames[10]][b]) for b in before[frames[10]]), 0)
        self.assertGreater(max(degrees(after[frames[-5]][b], before[frames[-5]][b]) for b in before[frames[-5]]), 0.5)

    def test_a_pinned_pose_is_where_the_next_take_passes(self):
        obj = import_character(self.mannequin)
        bpy.ops.c2g2.generate(audio_path=ARGS.speech, steps=10, seed=3)
        scene = bpy.context.scene
        frame = 1 + 8 * 5  # motion frame 25 (24 fps against 15)
        scene.frame_set(frame)
        # An animator's pose: the left arm lowered and its elbow bent.
        arm, forearm = obj.pose.bones["leftUpperArm"], obj.pose.bones["leftLowerArm"]
        arm.rotation_quaternion = arm.rotation_quaternion @ Quaternion((1, 0, 0), math.radians(35))
        forearm.rotation_quaternion = forearm.rotation_quaternion @ Quaternion((0, 0, 1), math.radians(-50))
        bpy.context.view_layer.update()
        posed = {b: (obj.pose.bones[b].tail - obj.pose.bones[b].head).normalized() for b in ("leftUpperArm", "leftLowerArm")}
        self.assertEqual(bpy.ops.c2g2.pin(), {"FINISHED"})
        self.assertEqual(list(json.loads(obj["c2g2_pins"])), [str(frame)])
        bpy.ops.c2g2.generate(audio_path=ARGS.speech, steps=10, seed=4)
        scene.frame_set(frame)
        for bone, direction in posed.items():
            pb = obj.pose.bones[bone]
            self.assertLess(math.degrees((pb.tail - pb.head).angle(direction)), 0.5, bone)
        # Without the pin the same seed goes elsewhere.
        self.assertEqual(bpy.ops.c2g2.clear_pins(), {"FINISHED"})
        self.assertNotIn("c2g2_pins", obj)
        bpy.ops.c2g2.generate(audio_path=ARGS.speech, steps=10, seed=4)
        scene.frame_set(frame)
        pb = obj.pose.bones["leftLowerArm"]
        self.assertGreater(math.degrees((pb.tail - pb.head).angle(posed["leftLowerArm"])), 5.0)

    def test_speech_from_the_sequencers_sound_strip(self):
        obj = import_character(self.mannequin)
        scene = bpy.context.scene
        editor = scene.sequence_editor or scene.sequence_editor_create()
        strip = editor.sequences.new_sound("line", ARGS.speech, 3, 20)
        editor.active_strip = strip
        scene.c2g2.speech_source = "sequencer"
        try:
            self.assertEqual(bpy.ops.c2g2.generate(steps=10, seed=3), {"FINISHED"})
        finally:
            scene.c2g2.speech_source = "file"
            editor.sequences.remove(strip)
        action = obj.animation_data.action
        self.assertEqual(action["c2g2_first_frame"], 20)
        _, frames = self.assert_action_is_the_librarys_clip(obj, Character(self.mannequin))
        self.assertEqual(frames[0], 20)

    def test_a_mask_keys_only_its_bones(self):
        obj = import_character(self.mannequin)
        self.assertEqual(bpy.ops.c2g2.generate(audio_path=ARGS.speech, steps=10, seed=3, mask="hands"), {"FINISHED"})
        keyed = {c.data_path.split('"')[1] for c in obj.animation_data.action.fcurves}
        hands = ("Hand", "Thumb", "Index", "Middle", "Ring", "Little")
        self.assertTrue(keyed, "no bone keyed")
        self.assertTrue(all(any(part in bone for part in hands) for bone in keyed), sorted(keyed))
        self.assertGreaterEqual(len(keyed), 20)

    def test_the_armatures_proportions_give_the_speaker_decoders_take(self):
        obj = import_character(self.mannequin)
        self.assertEqual(bpy.ops.c2g2.generate(audio_path=ARGS.speech, steps=10, seed=3, use_speaker=True),
                         {"FINISHED"})
        action = obj.animation_data.action
        self.assertIn("c2g2_motion_real", action)
        real = sdk.Motion.decode(action["c2g2_motion_real"].encode(), sdk.JSON)
        self.assertEqual(real.representation, sdk.REAL_LENGTH)
        self.assert_action_is_the_librarys_clip(obj, Character(self.mannequin))
        # An in-between keeps showing the real-length take.
        _, frames, _ = take_frames(action)
        self.assertEqual(bpy.ops.c2g2.inbetween(frame_start=frames[10], frame_end=frames[30], seed=9,
                                                use_speaker=True), {"FINISHED"})
        self.assert_action_is_the_librarys_clip(obj, Character(self.mannequin))

    def test_the_panel_shows_the_library_the_armature_and_the_detection(self):
        obj = import_character(self.mannequin)
        bpy.ops.c2g2.generate(audio_path=ARGS.speech, steps=10, seed=3)
        bpy.ops.c2g2.pin()
        layout = RecordingLayout()
        panel = bpy.types.C2G2_PT_gestures
        panel.draw(type("Panel", (), {"layout": layout})(), bpy.context)
        text = "\n".join(layout.texts)
        self.assertIn("libc2g2 " + sdk.version(), text)
        self.assertIn("Armature: " + obj.name, text)
        self.assertIn("Detected map: confidence 0.99", text)
        self.assertIn("Pins at frames %d" % bpy.context.scene.frame_current, text)
        self.assertIn("Take: " + obj.animation_data.action.name, text)
        self.assertEqual([o for o in layout.operators if o != "c2g2.clear_pins"],
                         ["c2g2.generate", "c2g2.inbetween", "c2g2.pin"])

    def test_keeping_the_hands_out_of_the_body_turns_only_the_upper_arms(self):
        obj = import_character(self.mannequin)
        bpy.ops.c2g2.generate(audio_path=ARGS.speech, steps=10, seed=4)
        plain = obj.animation_data.action
        _, frames, _ = take_frames(plain)
        before = evaluated(obj, frames, local_quaternions)
        bpy.ops.c2g2.generate(audio_path=ARGS.speech, steps=10, seed=4, body_correction=True)
        self.assertEqual(plain["c2g2_motion"], obj.animation_data.action["c2g2_motion"])
        after = evaluated(obj, frames, local_quaternions)
        arms = {"leftUpperArm", "rightUpperArm"}
        turned = max(degrees(after[f][b], before[f][b]) for f in frames for b in arms)
        self.assertGreater(turned, 1.0)  # seed 4 reaches into the mannequin's body
        others = max(degrees(after[f][b], before[f][b]) for f in frames for b in before[f] if b not in arms)
        self.assertLess(others, 1e-3)

    def test_errors_are_reports_with_the_sdks_message(self):
        obj = import_character(self.mannequin)
        missing = os.path.join(ARGS.work, "no_such_speech.wav")
        with self.assertRaisesRegex(RuntimeError, "no_such_speech.wav: no such speech file"):
            bpy.ops.c2g2.generate(audio_path=missing)
        not_speech = os.path.join(ARGS.work, "not_speech.wav")
        with open(not_speech, "wb") as f:
            f.write(b"RIFF\x10\x00\x00\x00WAVEjunk")
        with self.assertRaisesRegex(RuntimeError, "not_speech.wav"):
            bpy.ops.c2g2.generate(audio_path=not_speech)
        with self.assertRaisesRegex(RuntimeError, "has no C2G2 take to in-between"):
            bpy.ops.c2g2.inbetween(frame_start=1, frame_end=10)
        with self.assertRaisesRegex(RuntimeError, "unknown_rig.*preset|preset.*unknown_rig"):
            bpy.ops.c2g2.generate(audio_path=ARGS.speech, map_source="preset", map_value="unknown_rig")
        self.assertIsNone(obj.animation_data and obj.animation_data.action)
        bpy.context.view_layer.objects.active = None
        with self.assertRaisesRegex(RuntimeError, "select an armature"):
            bpy.ops.c2g2.generate(audio_path=ARGS.speech)

    def test_characters_from_shared_assets(self):
        if not ARGS.assets:
            self.skipTest("no ../shared/assets")
        for name in ("mixamo_michelle/Michelle.glb", "rpm_brunette/brunette-t.glb",
                     "quaternius_superhero_male/Superhero_Male_FullBody.gltf"):
            path = os.path.join(ARGS.assets, "characters", name)
            with self.subTest(character=name):
                obj = import_character(path)
                self.assertEqual(bpy.ops.c2g2.generate(audio_path=ARGS.speech, steps=10, seed=3), {"FINISHED"})
                self.assert_action_is_the_librarys_clip(obj, Character(path))


if __name__ == "__main__":
    result = unittest.TextTestRunner(verbosity=2).run(unittest.defaultTestLoader.loadTestsFromTestCase(AddonTests))
    sys.exit(0 if result.wasSuccessful() else 1)

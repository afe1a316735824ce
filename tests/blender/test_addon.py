"""The Blender add-on in Blender itself: run by run_in_blender.py as
    blender -b --factory-startup --python-exit-code 1 --python test_addon.py -- --zip Z --work DIR --speech WAV
        [--assets DIR]
It installs the add-on from its zip, imports characters with Blender's own glTF importer, and checks the
Actions it writes against the library's retargeted clips, computed here independently of the add-on.
"""
import argparse
import json
import math
import os
import struct
import sys
import unittest

import bpy
from mathutils import Matrix, Quaternion

ARGS = argparse.ArgumentParser()
ARGS.add_argument("--zip", required=True)
ARGS.add_argument("--work", required=True)
ARGS.add_argument("--speech", required=True)
ARGS.add_argument("--assets")
ARGS = ARGS.parse_args(sys.argv[sys.argv.index("--") + 1:])

bpy.ops.preferences.addon_install(filepath=ARGS.zip, overwrite=True)
bpy.ops.preferences.addon_enable(module="c2g2")
import c2g2  # noqa: E402  (the add-on, installed just above)

sdk = c2g2.binding
# Blender is Z-up, glTF Y-up: a Blender vector (x, y, z) is glTF's (x, z, -y).
TO_GLTF = Matrix.Rotation(-math.pi / 2, 4, "X").to_quaternion()
MODEL_FPS = 15.0
BLEND = 4  # motion frames either side of an in-between that fade (docs/sampling.md)


def degrees(a, b):
    """The angle between two rotations, whatever the quaternions' signs."""
    angle = a.rotation_difference(b).angle
    return math.degrees(min(angle, 2 * math.pi - angle))


def gltf_document(path):
    with open(path, "rb") as f:
        data = f.read()
    if data[:4] != b"glTF":
        return json.loads(data)
    length, = struct.unpack_from("<I", data, 12)
    return json.loads(data[20:20 + length])


def node_rotation(node):
    if "matrix" in node:
        m = node["matrix"]
        return Matrix([m[0:4], m[4:8], m[8:12], m[12:16]]).transposed().decompose()[1]
    x, y, z, w = node.get("rotation", [0, 0, 0, 1])
    return Quaternion((w, x, y, z))


class Character:
    """What the test knows of a glTF character without the add-on: each joint's rest rotation and parent,
    and the rotation of the nodes above its skeleton."""

    def __init__(self, path):
        self.path = path
        self.sdk = sdk.Character.load(path)
        self.names = self.sdk.joint_names()
        document = gltf_document(path)
        nodes = document["nodes"]
        by_name = {n.get("name"): i for i, n in enumerate(nodes)}
        parent_of = {c: i for i, n in enumerate(nodes) for c in n.get("children", [])}
        self.rest = [node_rotation(nodes[by_name[name]]) for name in self.names]
        self.parents = [self.sdk.joint_parent(j) for j in range(len(self.names))]
        above = Quaternion()
        node = parent_of.get(by_name[self.names[0]])
        while node is not None:
            above = node_rotation(nodes[node]) @ above
            node = parent_of.get(node)
        self.above = above

    def world(self, local):
        out = []
        for j, q in enumerate(local):
            p = self.parents[j]
            out.append((out[p] if p >= 0 else self.above) @ q)
        return out

    def deltas(self, clip_rotations):
        """{joint name: world-space rotation from the rest pose} of one clip pose, in glTF axes."""
        posed = self.world([Quaternion((w, x, y, z)) for x, y, z, w in clip_rotations])
        rest = self.world(self.rest)
        return {name: p @ r.inverted() for name, p, r in zip(self.names, posed, rest)}


def blender_deltas(obj):
    """{bone: world-space rotation from the rest pose} of the armature's evaluated pose, in glTF axes."""
    out = {}
    for pb in obj.pose.bones:
        posed = (obj.matrix_world @ pb.matrix).decompose()[1]
        rest = (obj.matrix_world @ pb.bone.matrix_local).decompose()[1]
        out[pb.name] = TO_GLTF @ (posed @ rest.inverted()) @ TO_GLTF.inverted()
    return out


def import_character(path):
    """The armature Blender's glTF importer makes of `path`, in an emptied scene, made active."""
    for obj in list(bpy.data.objects):
        bpy.data.objects.remove(obj)
    for action in list(bpy.data.actions):
        bpy.data.actions.remove(action)
    # Blender 3.4's importer uses np.bool, which numpy 1.24 removed; it meant the built-in bool
    # (docs/integration/blender.md).
    import numpy
    if "bool" not in numpy.__dict__:
        numpy.bool = bool
    # The file's own rest pose, as the library reads it (not a bind pose guessed from the skin).
    bpy.ops.import_scene.gltf(filepath=path, guess_original_bind_pose=False)
    armatures = [o for o in bpy.context.scene.objects if o.type == "ARMATURE"]
    assert armatures, "%s: the importer made no armature" % path
    obj = max(armatures, key=lambda o: len(o.data.bones))
    # The file's own clips (Michelle dances) stop here: the bones a take does not drive keep the pose they
    # have, and these tests compare with the library's clip, which leaves them at rest.
    if obj.animation_data:
        obj.animation_data.action = None
    for pb in obj.pose.bones:
        pb.matrix_basis = Matrix.Identity(4)
    bpy.context.view_layer.objects.active = obj
    return obj


def take_frames(action):
    first = int(action["c2g2_first_frame"])
    motion = sdk.Motion.decode(action["c2g2_motion"].encode(), sdk.JSON)
    fps = bpy.context.scene.render.fps / bpy.context.scene.render.fps_base
    last = first + int((motion.frames - 1) / MODEL_FPS * fps + 1e-6)
    return motion, list(range(first, last + 1)), fps


def evaluated(obj, frames, what):
    scene = bpy.context.scene
    out = {}
    for f in frames:
        scene.frame_set(f)
        out[f] = what(obj)
    return out


def local_quaternions(obj):
    return {pb.name: pb.rotation_quaternion.copy() for pb in obj.pose.bones}


class AddonTests(unittest.TestCase):
    mannequin = None

    @classmethod
    def setUpClass(cls):
        # The add-on finds libc2g2 as a user's would: no preference and no $C2G2_LIBRARY, so the build tree.
        c2g2.library.load(c2g2.preferences.get(bpy.context))
        cls.mannequin = os.path.join(ARGS.work, "mannequin.glb")
        with open(cls.mannequin, "wb") as f:
            f.write(sdk.Character.mannequin().encode_glb())

    def setUp(self):
        scene = bpy.context.scene
        scene.render.fps, scene.render.fps_base = 24, 1.0
        scene.use_preview_range = False

    def assert_action_is_the_librarys_clip(self, obj, character, limit_deg=0.01):
        """Every Blender frame of the take against the library's clip of the Action's motion onto the
        original file, sampled at that frame's time."""
        action = obj.animation_data.action
        motion, frames, fps = take_frames(action)
        clip = sdk.retarget(character.sdk, motion, sdk.RetargetMap.detect(character.sdk))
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

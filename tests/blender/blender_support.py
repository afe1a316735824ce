"""What the Blender tests share (run_in_blender.py starts Blender with a test script and these arguments after
`--`: --zip Z --work DIR --speech WAV [--assets DIR]): the add-on installed from its zip, characters imported
with Blender's own glTF importer, and what the library's clips and Blender's evaluated poses say, computed
independently of the add-on."""
import argparse
import json
import math
import os
import struct
import sys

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

# The add-on finds libc2g2 as a user's would: no preference and no $C2G2_LIBRARY, so the build tree.
c2g2.library.load(c2g2.preferences.get(bpy.context))

sdk = c2g2.binding
# Blender is Z-up, glTF Y-up: a Blender vector (x, y, z) is glTF's (x, z, -y).
TO_GLTF = Matrix.Rotation(-math.pi / 2, 4, "X").to_quaternion()
MODEL_FPS = 15.0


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
    """(the motion the Action shows: the real-length one of a speaker-conditioned take, else the unit one;
    its Blender frames; the scene's frame rate)."""
    first = int(action["c2g2_first_frame"])
    shown = action.get("c2g2_motion_real") or action["c2g2_motion"]
    motion = sdk.Motion.decode(shown.encode(), sdk.JSON)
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


def write_mannequin():
    path = os.path.join(ARGS.work, "mannequin.glb")
    with open(path, "wb") as f:
        f.write(sdk.Character.mannequin().encode_glb())
    return path

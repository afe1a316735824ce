"""An armature's rest pose as a glTF character the SDK can read, and the rotations that relate the two.

glTF is Y-up with the character facing +Z; Blender is Z-up facing -Y: a glTF vector (x, y, z) is Blender's
(x, -z, y). The glTF nodes take the bones' own rest frames (Blender's bone.matrix_local, Y along the bone), so
a joint's local rotation in the SDK's clip is the bone's rest rotation times its pose rotation: the pose
bone's rotation_quaternion is rest_local⁻¹ · clip_local, whatever the bones' roll.
"""
import json
import math
import struct

from mathutils import Matrix, Quaternion

# Blender armature space → glTF.
TO_GLTF = Matrix.Rotation(-math.pi / 2, 4, "X")


def rest_locals(obj):
    """{bone name: (translation, rotation, scale)} of each bone's rest pose relative to its parent, in glTF
    terms; the roots are relative to the scene, with the armature object's own transform."""
    out = {}
    for bone in obj.data.bones:
        matrix = (bone.parent.matrix_local.inverted() @ bone.matrix_local if bone.parent
                  else TO_GLTF @ obj.matrix_world @ bone.matrix_local)
        out[bone.name] = matrix.decompose()
    return out


def _glb(document):
    body = json.dumps(document, separators=(",", ":")).encode("utf-8")
    body += b" " * (-len(body) % 4)
    return struct.pack("<4sII", b"glTF", 2, 12 + 8 + len(body)) + struct.pack("<I4s", len(body), b"JSON") + body


def character_glb(obj):
    """The armature object's bones (names, hierarchy, rest pose) as .glb bytes for
    binding.Character.from_glb."""
    bones = list(obj.data.bones)
    index = {bone.name: i for i, bone in enumerate(bones)}
    locals_ = rest_locals(obj)
    nodes = []
    for bone in bones:
        t, q, s = locals_[bone.name]
        node = {"name": bone.name, "translation": list(t), "rotation": [q.x, q.y, q.z, q.w]}
        if max(abs(c - 1.0) for c in s) > 1e-6:
            node["scale"] = list(s)
        children = [index[c.name] for c in bone.children]
        if children:
            node["children"] = children
        nodes.append(node)
    roots = [index[b.name] for b in bones if b.parent is None]
    document = {"asset": {"version": "2.0", "generator": "C2G2 Blender add-on"}, "scene": 0,
                "scenes": [{"nodes": roots}], "nodes": nodes}
    return _glb(document)


def rest_rotations(obj):
    return {name: q for name, (_, q, _) in rest_locals(obj).items()}


def pose_rotations(obj, joint_names, clip_rotations, rest=None):
    """{bone name: Quaternion} pose-bone rotations (rotation_quaternion) that put `clip_rotations` ([x, y, z, w]
    local rotations, one per joint of `joint_names`) on the armature object's bones. `rest`: the object's
    rest rotations when known (rest_rotations), for many poses in a row."""
    rest = rest or rest_rotations(obj)
    out = {}
    for name, (x, y, z, w) in zip(joint_names, clip_rotations):
        if name in rest:
            out[name] = rest[name].inverted() @ Quaternion((w, x, y, z))
    return out


def local_rotations(obj):
    """The inverse of pose_rotations: {bone name: [x, y, z, w]} clip-style local rotations of the armature
    object's current pose (its pose bones' rotations in any rotation mode)."""
    rest = rest_rotations(obj)
    out = {}
    for pose_bone in obj.pose.bones:
        q = rest[pose_bone.name] @ pose_bone.matrix_basis.to_quaternion()
        out[pose_bone.name] = [q.x, q.y, q.z, q.w]
    return out

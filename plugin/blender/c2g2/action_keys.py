"""Pose-bone rotations keyed on an Action, one key per Blender frame, and the take's data kept beside them."""
import bpy

# Custom properties of a take's Action.
MOTION = "c2g2_motion"          # the unit motion (JSON), what an in-between keeps
REAL_MOTION = "c2g2_motion_real"  # the real-length motion (JSON) a speaker-conditioned take shows
SPEECH = "c2g2_speech"          # the speech file
FIRST_FRAME = "c2g2_first_frame"  # the Blender frame of the motion's frame 0


def store_motions(action, unit_json, real_json):
    """The take's motions on its Action: the unit one always, the real-length one when the take shows it."""
    action[MOTION] = unit_json.decode("utf-8")
    if real_json is not None:
        action[REAL_MOTION] = real_json.decode("utf-8")
    elif REAL_MOTION in action:
        del action[REAL_MOTION]


def _path(bone):
    return 'pose.bones["%s"].rotation_quaternion' % bpy.utils.escape_identifier(bone)


def _curves(action, bone):
    path = _path(bone)
    return [action.fcurves.find(path, index=axis) or action.fcurves.new(path, index=axis, action_group=bone)
            for axis in range(4)]


_LINEAR = bpy.types.Keyframe.bl_rna.properties["interpolation"].enum_items["LINEAR"].value


def write_rotations(action, frames, rotations, only_frames=None):
    """Keys `rotations` ({bone: [Quaternion per frame of `frames`]}) on `action`, linear between frames, each
    quaternion in the hemisphere of the key before it so that curves interpolate the short way. With
    `only_frames` (a set), only those frames' keys are written and every other key stays as it is."""
    for bone, quaternions in rotations.items():
        curves = _curves(action, bone)
        # A bone the Action has no keys for yet gets them on every frame: with keys on some frames only, its
        # curves would hold their end values over the rest.
        if only_frames is None or not any(len(c.keyframe_points) for c in curves):
            previous, co = None, [[] for _ in range(4)]
            for f, q in zip(frames, quaternions):
                q = -q if previous is not None and previous.dot(q) < 0 else q
                for axis in range(4):
                    co[axis] += (f, q[axis])
                previous = q
            for axis, curve in enumerate(curves):
                curve.keyframe_points.clear()
                curve.keyframe_points.add(len(frames))
                curve.keyframe_points.foreach_set("co", co[axis])
                curve.keyframe_points.foreach_set("interpolation", [_LINEAR] * len(frames))
                curve.update()
            continue
        keys = [{round(k.co[0]): k for k in curve.keyframe_points} for curve in curves]
        previous = None
        for f, q in zip(frames, quaternions):
            if f not in only_frames:
                previous = q.__class__([keys[axis][f].co[1] for axis in range(4)]) if f in keys[0] else None
                continue
            q = -q if previous is not None and previous.dot(q) < 0 else q
            for axis, curve in enumerate(curves):
                key = keys[axis].get(f)
                if key is None:
                    curve.keyframe_points.insert(f, q[axis], options={"FAST"}).interpolation = "LINEAR"
                else:
                    key.co[1] = key.handle_left[1] = key.handle_right[1] = q[axis]
            previous = q
        for curve in curves:
            curve.update()

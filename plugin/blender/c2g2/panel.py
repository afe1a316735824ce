"""The C2G2 tab of the 3D viewport's sidebar."""
import json

import bpy

from . import action_keys, library, operators, preferences


def _library_line(layout, context):
    try:
        binding = library.load(preferences.get(context))
        layout.label(text="libc2g2 %s" % binding.version(), icon="CHECKMARK")
    except RuntimeError as e:
        layout.label(text=str(e), icon="ERROR")


def _detection(layout, obj):
    report = json.loads(obj.get(operators.DETECTION, "null") or "null")
    if not report:
        return
    box = layout.box()
    counts = report.get("counts", {})
    box.label(text="Detected map: confidence %.2f, %d bones" % (report.get("confidence", 0.0),
                                                                 sum(counts.values())))
    box.label(text="by name and structure %d, structure %d, name %d" % (
        counts.get("both", 0), counts.get("structure", 0), counts.get("name", 0)))
    for line in (report.get("conflicts", []) + report.get("notes", []))[:6]:
        box.label(text=str(line), icon="INFO")


class C2G2_PT_gestures(bpy.types.Panel):
    bl_label = "Co-speech gestures"
    bl_idname = "C2G2_PT_gestures"
    bl_space_type = "VIEW_3D"
    bl_region_type = "UI"
    bl_category = "C2G2"

    def draw(self, context):
        layout = self.layout
        s = context.scene.c2g2
        _library_line(layout, context)
        obj = context.active_object
        layout.label(text="Armature: " + (obj.name if obj and obj.type == "ARMATURE" else "(select one)"),
                     icon="ARMATURE_DATA")

        col = layout.column()
        col.prop(s, "speech_source")
        if s.speech_source == "file":
            col.prop(s, "audio_path", text="")
        col.prop(s, "map_source")
        if s.map_source == "preset":
            col.prop(s, "preset")
        elif s.map_source == "file":
            col.prop(s, "map_path", text="")
        col.prop(s, "mask")
        col.prop(s, "body_correction")
        col.prop(s, "proportions")

        col = layout.column(heading="Sampling")
        col.prop(s, "sampler")
        col.prop(s, "steps")
        col.prop(s, "seed")
        col.prop(s, "use_model_guidance")
        if not s.use_model_guidance:
            col.prop(s, "guidance")
        col.prop(s, "use_speaker")

        layout.operator("c2g2.generate", icon="PLAY_SOUND")
        row = layout.row(align=True)
        row.operator("c2g2.inbetween", icon="IPO_EASE_IN_OUT")
        row.operator("c2g2.pin", icon="PINNED")
        if obj is not None and obj.type == "ARMATURE":
            pins = json.loads(obj.get(operators.PINS, "{}"))
            if pins:
                row = layout.row()
                row.label(text="Pins at frames " + ", ".join(sorted(pins, key=int)))
                row.operator("c2g2.clear_pins", text="", icon="X")
            action = obj.animation_data.action if obj.animation_data else None
            if action is not None and action_keys.MOTION in action:
                layout.label(text="Take: %s (from frame %d)" % (action.name, action[action_keys.FIRST_FRAME]))
            _detection(layout, obj)


def register():
    bpy.utils.register_class(C2G2_PT_gestures)


def unregister():
    bpy.utils.unregister_class(C2G2_PT_gestures)

"""The add-on's preferences: where libc2g2 and the model pack are (empty: $C2G2_LIBRARY / $C2G2_MODEL, then
the build tree)."""
import bpy


class C2G2Preferences(bpy.types.AddonPreferences):
    bl_idname = __package__

    library_path: bpy.props.StringProperty(
        name="Library", subtype="FILE_PATH",
        description="libc2g2.so (or .dylib, .dll); empty: $C2G2_LIBRARY, then the build tree")
    model_path: bpy.props.StringProperty(
        name="Model pack", subtype="DIR_PATH",
        description="The model pack folder; empty: $C2G2_MODEL, then the build tree's models/default")

    def draw(self, context):
        self.layout.prop(self, "library_path")
        self.layout.prop(self, "model_path")
        self.layout.label(text="A changed library takes effect after Blender restarts.")


def get(context):
    return context.preferences.addons[__package__].preferences


def register():
    bpy.utils.register_class(C2G2Preferences)


def unregister():
    bpy.utils.unregister_class(C2G2Preferences)

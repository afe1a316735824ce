"""The panel's settings, kept per scene; the operators take each as a keyword too."""
import bpy

SAMPLERS = [("ddim", "DDIM", "Deterministic steps; fast"), ("ddpm", "DDPM", "The model's full noise schedule; slow")]
MASKS = [("full", "Full body", "Every mapped bone"), ("upper", "Upper body", "Everything but the legs and hips"),
         ("arms", "Arms", "Arms and hands"), ("hands", "Hands", "Fingers only")]
MAP_SOURCES = [("auto", "Detect", "Find the humanoid bones by name and structure"),
               ("preset", "Preset", "A built-in map for a known rig family"),
               ("file", "Map file", "A retarget map JSON file")]
PROPORTIONS = [("auto", "Auto", "Place the hands by the gesture's positions where the arms are short for the shoulders"),
               ("on", "On", "Always place the hands by the gesture's positions relative to the shoulders"),
               ("off", "Off", "Copy the bone directions")]
SPEECH_SOURCES = [("file", "File", "A speech file; it is added to the sequencer at frame 1"),
                  ("sequencer", "Sound strip", "The active (or first) sound strip of the sequencer")]


def _presets(self, context):
    from . import library, preferences
    try:
        names = library.load(preferences.get(context)).retarget_presets()
    except Exception:  # the list is empty until the library loads; the panel says why
        names = []
    _presets.items = [(n, n, "") for n in names] or [("", "(library not loaded)", "")]
    return _presets.items


class C2G2Settings(bpy.types.PropertyGroup):
    speech_source: bpy.props.EnumProperty(name="Speech", items=SPEECH_SOURCES, default="file")
    audio_path: bpy.props.StringProperty(name="Speech file", subtype="FILE_PATH")
    map_source: bpy.props.EnumProperty(name="Map", items=MAP_SOURCES, default="auto")
    preset: bpy.props.EnumProperty(name="Preset", items=_presets)
    map_path: bpy.props.StringProperty(name="Map file", subtype="FILE_PATH")
    sampler: bpy.props.EnumProperty(name="Sampler", items=SAMPLERS, default="ddim")
    steps: bpy.props.IntProperty(name="Steps", default=50, min=1, max=1000)
    seed: bpy.props.IntProperty(name="Seed", default=0, min=0)
    use_model_guidance: bpy.props.BoolProperty(name="Model's guidance", default=True)
    guidance: bpy.props.FloatProperty(name="Guidance", default=1.0, min=0.0, max=20.0)
    use_speaker: bpy.props.BoolProperty(
        name="Armature's proportions", default=False,
        description="Models with a speaker decoder: the take is its real-length output for the armature's own "
                    "bone lengths")
    mask: bpy.props.EnumProperty(name="Mask", items=MASKS, default="full")
    body_correction: bpy.props.BoolProperty(
        name="Keep hands out of the body", default=True,
        description="Turn the upper arms the least that keeps the hands and forearms out of the torso, the head and "
                    "the other arm (capsules from the armature's proportions)")
    proportions: bpy.props.EnumProperty(name="Fit short arms", items=PROPORTIONS, default="auto")


def register():
    bpy.utils.register_class(C2G2Settings)
    bpy.types.Scene.c2g2 = bpy.props.PointerProperty(type=C2G2Settings)


def unregister():
    del bpy.types.Scene.c2g2
    bpy.utils.unregister_class(C2G2Settings)

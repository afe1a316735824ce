"""C2G2 co-speech gestures for Blender: speech in, an Action on the active armature out.

The add-on's module is `c2g2`; it carries the SDK's Python binding as `c2g2.binding` and loads libc2g2 from
the add-on preference, then $C2G2_LIBRARY, then the build tree it was made from (see library.py).
"""
bl_info = {
    "name": "C2G2 co-speech gestures",
    "author": "C2G2 SDK",
    "version": (0, 1, 0),
    "blender": (3, 4, 0),
    "location": "3D Viewport > Sidebar > C2G2",
    "description": "Generates speech-driven body and finger gestures as an Action on the active armature",
    "category": "Animation",
}

from . import operators, panel, preferences, settings

_MODULES = (preferences, settings, operators, panel)


def register():
    for module in _MODULES:
        module.register()


def unregister():
    for module in reversed(_MODULES):
        module.unregister()

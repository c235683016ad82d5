"""celkit in Blender: lint the selection's vertex-colour controls and outline geometry with
the `celkit` binary, select a finding's vertices, paint the controls as data, export with
outline normals baked, and preview the cel-shaded render.

The add-on is glue: every check, bake and render is the `celkit` binary's (on PATH, or the
path set in the add-on preferences), run on what Blender's glTF exporter writes.
"""

bl_info = {
    "name": "celkit",
    "author": "celkit",
    "version": (0, 1, 0),
    "blender": (3, 4, 0),
    "location": "3D Viewport > Sidebar (N) > celkit",
    "description": "Lint cel-shading vertex-colour controls with celkit; paint them as data",
    "category": "Import-Export",
}

import bpy  # noqa: E402  (bl_info must come first for Blender's add-on scan)

from . import ops_controls, ops_export, ops_lint, panel, preferences, state  # noqa: E402

_CLASSES = (
    preferences.CelkitPreferences,
    *ops_lint.CLASSES,
    *ops_controls.CLASSES,
    *ops_export.CLASSES,
    *panel.CLASSES,
)


def register():
    """Registers the properties, operators and panel."""
    state.register()
    for cls in _CLASSES:
        bpy.utils.register_class(cls)


def unregister():
    """Unregisters them in reverse order."""
    for cls in reversed(_CLASSES):
        bpy.utils.unregister_class(cls)
    state.unregister()

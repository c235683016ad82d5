"""Sets up Blender's UI for the README's screenshot of the panel (run by screenshot.sh):

    blender --factory-startup --python screenshot_scene.py -- CELKIT ZIP READY_FILE

Installs the add-on from ZIP, builds the test mesh (tools/blender/test/scene.py), lints it,
selects the seam finding, opens the sidebar and shows the A-channel preview in an image
editor; then writes READY_FILE with the sidebar's screen rectangle `x y width height`
(X11 coordinates) so the caller can switch the sidebar to the celkit tab and capture.
"""

import os
import sys

import bpy
from mathutils import Matrix

HERE = os.path.dirname(os.path.abspath(__file__))
sys.path.insert(0, os.path.join(HERE, "test"))
import scene  # noqa: E402

CELKIT, ZIP, READY = sys.argv[sys.argv.index("--") + 1 :][:3]


def _areas(window, kind):
    return [a for a in window.screen.areas if a.type == kind]


def _region(area, kind):
    return next(r for r in area.regions if r.type == kind)


def setup():
    """Runs once the window is up (a timer: the startup script runs before it exists)."""
    window = bpy.context.window_manager.windows[0]
    bpy.ops.preferences.addon_install(filepath=ZIP, overwrite=True)
    bpy.ops.preferences.addon_enable(module="celkit_blender")
    bpy.context.preferences.addons["celkit_blender"].preferences.celkit_path = CELKIT
    for obj in list(bpy.data.objects):
        bpy.data.objects.remove(obj)
    bpy.context.view_layer.update()
    obj, _ = scene.build()
    # The object's origin to the bottom edge, off the seam corner it would hide.
    obj.data.transform(Matrix.Translation((0.0, 0.0, 1.0)))
    obj.location.z = -1.0
    bpy.context.scene.cursor.location = (0.0, 0.0, -3.0)  # out of the picture

    view3d = _areas(window, "VIEW_3D")[0]
    view3d.spaces.active.show_region_ui = True
    view3d.spaces.active.shading.type = "SOLID"
    bpy.context.preferences.themes[0].view_3d.vertex_size = 7
    # The properties editor becomes the image editor the preview shows in.
    _areas(window, "PROPERTIES")[0].type = "IMAGE_EDITOR"

    override = {"window": window, "area": view3d, "region": _region(view3d, "WINDOW")}
    with bpy.context.temp_override(**override):
        bpy.ops.view3d.view_axis(type="FRONT")
        bpy.ops.celkit.lint()
        results = bpy.context.window_manager.celkit
        seam = next(k for k, f in enumerate(results.findings) if f.code == "CONTROL_SEAM")
        options = bpy.context.scene.celkit
        options.preview_debug = "vc-a"
        options.preview_size = 256
        options.value = scene.A_AT_SEAM  # what the seam corner needs
        bpy.ops.celkit.preview()
        bpy.ops.celkit.show_finding(index=seam)
        bpy.ops.view3d.view_all(center=False)
    image_editor = _areas(window, "IMAGE_EDITOR")[0]
    with bpy.context.temp_override(
        window=window, area=image_editor, region=_region(image_editor, "WINDOW")
    ):
        bpy.ops.image.view_all(fit_view=True)

    sidebar = _region(view3d, "UI")
    top = window.height - (sidebar.y + sidebar.height)
    with open(READY, "w") as file:
        file.write(f"{sidebar.x} {top} {sidebar.width} {sidebar.height}\n")
    return None


bpy.context.preferences.view.show_splash = False
bpy.app.timers.register(setup, first_interval=2.0)

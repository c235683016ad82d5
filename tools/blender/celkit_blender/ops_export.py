"""Export for the engine (with outline normals baked), and the preview render."""

import os

import bpy
from bpy_extras.io_utils import ExportHelper

from . import cli, pipeline, preferences, state

PREVIEW_IMAGE = "celkit preview"


class CELKIT_OT_export(pipeline.OnSelectedMeshes, bpy.types.Operator, ExportHelper):
    """Export the selection as glTF with Blender's exporter (vertex colours and custom
    attributes kept) and bake _OUTLINE_NORMAL into it with celkit"""

    bl_idname = "celkit.export"
    bl_label = "Export glTF"
    bl_options = {"REGISTER"}

    filename_ext = ".glb"
    filter_glob: bpy.props.StringProperty(default="*.glb;*.gltf", options={"HIDDEN"})

    def execute(self, context):
        bake = state.options(context).bake_outline_normals
        try:
            pipeline.export(context, self.filepath, bake)
        except (cli.CelkitError, pipeline.PipelineError, OSError) as error:
            self.report({"ERROR"}, str(error))
            return {"CANCELLED"}
        baked = " with _OUTLINE_NORMAL baked" if bake else ""
        self.report({"INFO"}, f"wrote {self.filepath}{baked}")
        return {"FINISHED"}


def show_image(context, image) -> bool:
    """Shows `image` in an open image editor, else in a new window; False in background mode."""
    wm = context.window_manager
    for window in wm.windows:
        for area in window.screen.areas:
            if area.type == "IMAGE_EDITOR":
                area.spaces.active.image = image
                return True
    if bpy.app.background or context.window is None:
        return False
    bpy.ops.wm.window_new()
    area = wm.windows[-1].screen.areas[0]
    area.type = "IMAGE_EDITOR"
    area.spaces.active.image = image
    return True


class CELKIT_OT_preview(pipeline.OnSelectedMeshes, bpy.types.Operator):
    """Render the selection as it exports now with `celkit render` and show it in an image editor"""

    bl_idname = "celkit.preview"
    bl_label = "Render preview"
    bl_options = {"REGISTER"}

    def execute(self, context):
        options = state.options(context)
        debug = None if options.preview_debug == "NONE" else options.preview_debug
        output = os.path.join(pipeline.work_dir(), "preview.png")
        try:
            model = pipeline.export_for_check(context, "preview.glb")
            cli.render(
                preferences.binary(context),
                model,
                output,
                preferences.profile(context),
                options.preview_size,
                options.preview_view,
                debug,
            )
        except (cli.CelkitError, pipeline.PipelineError, OSError) as error:
            self.report({"ERROR"}, str(error))
            return {"CANCELLED"}
        image = bpy.data.images.get(PREVIEW_IMAGE)
        if image is None:
            image = bpy.data.images.load(output)
            image.name = PREVIEW_IMAGE
        else:
            image.filepath = output
            image.reload()
        show_image(context, image)
        self.report({"INFO"}, f"preview: {options.preview_view}, {options.preview_debug.lower()}")
        return {"FINISHED"}


CLASSES = (CELKIT_OT_export, CELKIT_OT_preview)

"""Export the selection through Blender's glTF exporter, optionally bake outline normals
into it, and lint it: the steps every button starts from."""

import contextlib
import os
import tempfile

import bpy

from . import cli, controls, preferences, report
from .glb import Glb


class PipelineError(RuntimeError):
    """A step could not run; the message is for the user."""


def work_dir() -> str:
    """A folder for the add-on's temporary files, inside Blender's own temporary folder."""
    folder = os.path.join(bpy.app.tempdir or tempfile.gettempdir(), "celkit")
    os.makedirs(folder, exist_ok=True)
    return folder


def meshes_in_selection(context):
    """The selected mesh objects (the poll of every button that exports or paints)."""
    return [o for o in context.selected_objects if o.type == "MESH"]


class OnSelectedMeshes:
    """Operator mixin: available while at least one mesh object is selected."""

    @classmethod
    def poll(cls, context):
        return bool(meshes_in_selection(context))


def selected_meshes(context):
    """The selected mesh objects, or an error saying what to select."""
    meshes = meshes_in_selection(context)
    if not meshes:
        raise PipelineError("select the mesh objects to check first")
    return meshes


@contextlib.contextmanager
def object_mode(context):
    """Object mode for the duration (edit-mode changes reach the mesh data), then back."""
    obj = context.view_layer.objects.active
    mode = obj.mode if obj is not None else "OBJECT"
    if mode != "OBJECT":
        bpy.ops.object.mode_set(mode="OBJECT")
    try:
        yield
    finally:
        if mode != "OBJECT" and context.view_layer.objects.active is obj:
            bpy.ops.object.mode_set(mode=mode)


def exporter_settings(path: str, apply_modifiers: bool, animations: bool) -> dict:
    """glTF exporter options that keep COLOR_0 and custom attributes (`_OUTLINE_NORMAL`),
    limited to the options the installed exporter knows (they changed between versions)."""
    wanted = {
        "filepath": path,
        "export_format": "GLB" if path.lower().endswith(".glb") else "GLTF_SEPARATE",
        "use_selection": True,
        "export_apply": apply_modifiers,
        "export_yup": True,
        "export_normals": True,
        "export_texcoords": True,
        "export_colors": True,  # up to Blender 4.1
        "export_vertex_color": "ACTIVE",  # Blender 4.2+
        "export_attributes": True,
        "export_animations": animations,
    }
    known = bpy.ops.export_scene.gltf.get_rna_type().properties.keys()
    return {k: v for k, v in wanted.items() if k in known}


def export(context, path: str, bake: bool, animations: bool = True) -> None:
    """Exports the selected objects to `path` and, with `bake`, writes `_OUTLINE_NORMAL` into it."""
    selected_meshes(context)
    prefs = preferences.get(context)
    binary = preferences.binary(context) if bake else None
    with object_mode(context):
        result = bpy.ops.export_scene.gltf(
            **exporter_settings(path, prefs.apply_modifiers, animations)
        )
    if "FINISHED" not in result or not os.path.isfile(path):
        raise PipelineError(f"Blender's glTF exporter did not write {path}")
    if bake:
        cli.bake_outline_normals(binary, path, preferences.profile(context))


def export_for_check(context, name: str = "check.glb") -> str:
    """Exports the selection (baked as the scene's options say) into the work folder."""
    path = os.path.join(work_dir(), name)
    export(context, path, context.scene.celkit.bake_outline_normals, animations=False)
    return path


def corner_colour_warnings(context):
    """Names of selected meshes whose controls the installed exporter writes wrongly."""
    return [o.name for o in selected_meshes(context) if controls.corner_colours_misexported(o.data)]


def lint(context):
    """Exports the selection and lints it: `(path, findings, objects_of_mesh)`, where
    `objects_of_mesh[m]` names the Blender objects that instance glTF mesh `m`."""
    path = export_for_check(context)
    text = cli.lint_json(preferences.binary(context), path, preferences.profile(context))
    found = report.findings(text)
    glb = Glb(path)
    meshes = range(len(glb.document.get("meshes", [])))
    return path, found, {m: glb.node_names_of_mesh(m) for m in meshes}

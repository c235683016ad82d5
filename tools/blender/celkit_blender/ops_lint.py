"""Lint the selection, and show a finding's places on the mesh."""

import bpy
import numpy as np

from . import cli, pipeline, report, state
from .glb import Glb, GlbError
from .mapping import MeshArrays, blender_vertices

_FAILURES = (cli.CelkitError, pipeline.PipelineError, report.ReportError, GlbError, OSError)


class CELKIT_OT_lint(pipeline.OnSelectedMeshes, bpy.types.Operator):
    """Export the selection with Blender's glTF exporter and lint it with celkit"""

    bl_idname = "celkit.lint"
    bl_label = "Lint selection"
    bl_options = {"REGISTER"}

    def execute(self, context):
        results = state.results(context)
        try:
            for name in pipeline.corner_colour_warnings(context):
                self.report(
                    {"WARNING"},
                    f"{name}: Blender 3.4's glTF exporter writes face-corner colours to the wrong "
                    "vertices; use 'Convert to vertex colours' first",
                )
            path, found, objects_of_mesh = pipeline.lint(context)
        except _FAILURES as error:
            self.report({"ERROR"}, str(error))
            return {"CANCELLED"}
        results.findings.clear()
        for finding in found:
            primitive = finding.primitive
            objects = objects_of_mesh.get(primitive[0], []) if primitive else []
            results.findings.add().fill(finding, objects)
        results.active = 0
        results.export_path = path
        results.checked = True
        results.stale = False
        serious = sum(f.severity in ("error", "warning") for f in found)
        if report.is_clean(found):
            infos = f" ({len(found)} info finding(s))" if found else ""
            self.report({"INFO"}, f"celkit: clean{infos}")
        else:
            self.report({"WARNING"}, f"celkit: {serious} finding(s) at warning level or worse")
        return {"FINISHED"}


def _clear_selection(mesh):
    for collection in (mesh.vertices, mesh.edges, mesh.polygons):
        collection.foreach_set("select", np.zeros(len(collection), dtype=bool))


def _select(mesh, vertices):
    selected = np.zeros(len(mesh.vertices), dtype=bool)
    selected[sorted(vertices)] = True
    mesh.vertices.foreach_set("select", selected)


def places_on_mesh(finding: report.Finding, glb: Glb, obj):
    """The Blender vertices of the finding's places on `obj`, and how many places had none."""
    mesh_index, primitive_index = finding.primitive
    arrays = MeshArrays(obj)
    vertices, missing = set(), 0
    for place in finding.places:
        if place.index is None:
            continue
        vertex = glb.vertex(mesh_index, primitive_index, place.index)
        found = blender_vertices(arrays, vertex, finding.is_corner_rule)
        missing += not found
        vertices |= found
    return vertices, missing


def _frame_selected(context):
    """Frames the selection in every 3D viewport of the window (none in background mode)."""
    window = context.window
    if window is None:
        return
    for area in window.screen.areas:
        if area.type != "VIEW_3D":
            continue
        region = next((r for r in area.regions if r.type == "WINDOW"), None)
        if region is not None:
            with context.temp_override(window=window, area=area, region=region):
                bpy.ops.view3d.view_selected()


class CELKIT_OT_show_finding(bpy.types.Operator):
    """Select the vertices of the finding in edit mode, frame them, and show the hint"""

    bl_idname = "celkit.show_finding"
    bl_label = "Select places"
    bl_options = {"REGISTER", "UNDO"}

    index: bpy.props.IntProperty(
        name="Finding", default=-1, description="-1: the one highlighted in the list"
    )

    @classmethod
    def poll(cls, context):
        return state.results(context).active_finding() is not None

    def execute(self, context):
        results = state.results(context)
        if self.index >= 0:
            results.active = self.index
        item = results.active_finding()
        finding = item.as_finding()
        if finding.primitive is None or not finding.places:
            self.report(
                {"WARNING"}, f"{finding.code} has no vertex places to select. {finding.hint}"
            )
            return {"CANCELLED"}
        objects = [bpy.data.objects.get(name) for name in item.objects()]
        objects = [o for o in objects if o is not None and o.type == "MESH"]
        if not objects:
            self.report({"ERROR"}, "the finding's object is gone: lint again")
            return {"CANCELLED"}
        try:
            glb = Glb(results.export_path)
        except (GlbError, OSError) as error:
            self.report({"ERROR"}, f"the checked export is gone ({error}): lint again")
            return {"CANCELLED"}
        active = context.view_layer.objects.active
        if active is not None and active.mode != "OBJECT":
            bpy.ops.object.mode_set(mode="OBJECT")
        for obj in context.selected_objects:
            if obj.type == "MESH":
                _clear_selection(obj.data)
        total, missing = 0, 0
        for obj in objects:
            vertices, lost = places_on_mesh(finding, glb, obj)
            _select(obj.data, vertices)
            obj.select_set(True)
            total += len(vertices)
            missing += lost
        context.view_layer.objects.active = objects[0]
        context.tool_settings.mesh_select_mode = (True, False, False)
        bpy.ops.object.mode_set(mode="EDIT")
        _frame_selected(context)
        listed = f"the {len(finding.places)} place(s) listed of {finding.count}"
        note = f"; {missing} made by a modifier, not in the mesh" if missing else ""
        self.report(
            {"INFO"},
            f"{finding.code}: {total} vertices selected for {listed}{note}. {finding.hint}",
        )
        return {"FINISHED"}


CLASSES = (CELKIT_OT_lint, CELKIT_OT_show_finding)

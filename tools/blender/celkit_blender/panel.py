"""The celkit panel in the 3D viewport's sidebar (N, tab "celkit")."""

import textwrap

import bpy

from . import controls, state

_SEVERITY_ICONS = {"error": "CANCEL", "warning": "ERROR", "info": "INFO", "hint": "QUESTION"}


class CELKIT_UL_findings(bpy.types.UIList):
    """One row per finding: severity, code, message."""

    bl_idname = "CELKIT_UL_findings"

    def draw_item(self, context, layout, data, item, icon, active_data, active_property, index=0):
        row = layout.row(align=True)
        row.label(text=item.code, icon=_SEVERITY_ICONS.get(item.severity, "DOT"))
        if item.count:
            row.label(text=f"{item.count} of {item.total}")


def _wrapped(layout, text: str, width: int, icon: str = "NONE"):
    column = layout.column(align=True)
    for k, line in enumerate(textwrap.wrap(text, width) or [""]):
        column.label(text=line, icon=icon if k == 0 else "BLANK1")


def _text_width(context) -> int:
    """Characters that fit on a line of the sidebar."""
    region = context.region
    return max(20, int((region.width if region else 300) / 7))


class CELKIT_PT_panel(bpy.types.Panel):
    """Lint, select findings, paint controls, export and preview."""

    bl_idname = "CELKIT_PT_panel"
    bl_label = "celkit"
    bl_space_type = "VIEW_3D"
    bl_region_type = "UI"
    bl_category = "celkit"

    def draw(self, context):
        layout = self.layout
        options = state.options(context)
        results = state.results(context)
        width = _text_width(context)

        box = layout.box()
        box.label(text="Check", icon="VIEWZOOM")
        box.prop(options, "bake_outline_normals")
        box.operator("celkit.lint", icon="CHECKMARK")
        if results.checked:
            self._draw_findings(box, results, width)

        box = layout.box()
        box.label(text="Controls (COLOR_0, linear)", icon="VPAINT_HLT")
        obj = context.active_object
        if obj is not None and obj.type == "MESH":
            attribute = controls.control_attribute(obj.data)
            if attribute is None:
                box.label(text="no colour attribute: Set creates one", icon="INFO")
            else:
                box.label(text=f"{attribute.name}: {attribute.domain.lower()}, {attribute.data_type.lower()}")
                if controls.corner_colours_misexported(obj.data):
                    _wrapped(box, "Blender 3.4's exporter writes face-corner colours to the wrong vertices", width, "ERROR")
                    box.operator("celkit.convert_corner_colours", icon="VERTEXSEL")
        row = box.row(align=True)
        row.prop(options, "channel", expand=True)
        row = box.row(align=True)
        row.prop(options, "value")
        op = row.operator("celkit.set_control")
        op.channel, op.value = options.channel, options.value
        box.operator("celkit.repair_srgb", icon="BRUSH_DATA")

        box = layout.box()
        box.label(text="Export and preview", icon="EXPORT")
        box.operator("celkit.export", icon="EXPORT")
        row = box.row(align=True)
        row.prop(options, "preview_view", text="")
        row.prop(options, "preview_debug", text="")
        box.prop(options, "preview_size")
        box.operator("celkit.preview", icon="RENDER_STILL")

    def _draw_findings(self, layout, results, width):
        if results.stale:
            layout.label(text="changed since the lint: lint again", icon="FILE_REFRESH")
        if not results.findings:
            layout.label(text="no findings", icon="CHECKMARK")
            return
        layout.template_list("CELKIT_UL_findings", "", results, "findings", results, "active", rows=4)
        item = results.active_finding()
        if item is None:
            return
        _wrapped(layout, item.message, width)
        if item.hint:
            _wrapped(layout, item.hint, width, "LIGHT")
        layout.operator("celkit.show_finding", icon="RESTRICT_SELECT_OFF").index = results.active


CLASSES = (CELKIT_UL_findings, CELKIT_PT_panel)

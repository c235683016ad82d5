"""The celkit panel in the 3D viewport's sidebar (N, tab "celkit")."""

import textwrap

import bpy

from . import controls, state

_PLURALS = {"vertex": "vertices", "edge": "edges", "triangle": "triangles", "texel": "texels"}
_SEVERITY_ICONS = {"error": "CANCEL", "warning": "ERROR", "info": "INFO", "hint": "QUESTION"}


class CELKIT_UL_findings(bpy.types.UIList):
    """One row per finding: its severity and code."""

    bl_idname = "CELKIT_UL_findings"

    def draw_item(self, context, layout, data, item, icon, active_data, active_property, index=0):
        layout.label(text=item.code, icon=_SEVERITY_ICONS.get(item.severity, "DOT"))


def _wrapped(layout, context, text: str, icon: str = "NONE"):
    """Labels for `text` wrapped to the sidebar's width, continuation lines under the first."""
    column = layout.column(align=True)
    column.scale_y = 0.8
    width = _text_width(context, icon != "NONE")
    for k, line in enumerate(textwrap.wrap(text, width) or [""]):
        column.label(text=line, icon=icon if k == 0 or icon == "NONE" else "BLANK1")


def _text_width(context, icon: bool = False) -> int:
    """Characters that fit on a line of the sidebar (about 7 pixels each at scale 1)."""
    region = context.region
    pixels = (region.width if region else 300) - (60 if icon else 40)
    return max(16, int(pixels / (7 * context.preferences.system.ui_scale)))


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

        box = layout.box()
        box.label(text="Check", icon="VIEWZOOM")
        box.prop(options, "bake_outline_normals")
        box.operator("celkit.lint", icon="CHECKMARK")
        if results.checked:
            self._draw_findings(context, box, results)

        box = layout.box()
        box.label(text="Controls, as linear data", icon="VPAINT_HLT")
        obj = context.active_object
        if obj is not None and obj.type == "MESH":
            attribute = controls.control_attribute(obj.data)
            if attribute is None:
                box.label(text="no colour attribute: Set creates one", icon="INFO")
            else:
                box.label(
                    text=f"{attribute.name}: {attribute.domain.lower()}, "
                    f"{attribute.data_type.lower()}"
                )
                if controls.corner_colours_misexported(obj.data):
                    _wrapped(
                        box,
                        context,
                        "Blender 3.4's exporter writes face-corner colours to the wrong vertices",
                        "ERROR",
                    )
                    box.operator("celkit.convert_corner_colours", icon="VERTEXSEL")
        row = box.row(align=True)
        row.prop(options, "channel", expand=True)
        box.prop(options, "value", slider=True)
        op = box.operator(
            "celkit.set_control", text=f"Set {options.channel} to {options.value:.3f}"
        )
        op.channel, op.value = options.channel, options.value
        box.operator("celkit.repair_srgb", text="Repair sRGB controls", icon="BRUSH_DATA")

        box = layout.box()
        box.label(text="Export and preview", icon="EXPORT")
        box.operator("celkit.export", icon="EXPORT")
        row = box.row(align=True)
        row.prop(options, "preview_view", text="")
        row.prop(options, "preview_debug", text="")
        box.prop(options, "preview_size")
        box.operator("celkit.preview", icon="RENDER_STILL")

    def _draw_findings(self, context, layout, results):
        if results.stale:
            layout.label(text="changed since the lint: lint again", icon="FILE_REFRESH")
        if not results.findings:
            layout.label(text="no findings", icon="CHECKMARK")
            return
        layout.template_list(
            "CELKIT_UL_findings", "", results, "findings", results, "active", rows=4
        )
        item = results.active_finding()
        if item is None:
            return
        _wrapped(layout, context, item.message)
        if item.count:
            layout.label(text=f"{item.count} of {item.total} {_PLURALS.get(item.kind, 'places')}")
        if item.hint:
            _wrapped(layout, context, item.hint, "LIGHT")
        layout.operator("celkit.show_finding", icon="RESTRICT_SELECT_OFF").index = results.active


CLASSES = (CELKIT_UL_findings, CELKIT_PT_panel)

"""Paint the control channels as data, repair sRGB-converted controls, and convert
face-corner colours for an exporter that misplaces them."""

import bpy

from . import controls, pipeline, state


class CELKIT_OT_set_control(pipeline.OnSelectedMeshes, bpy.types.Operator):
    """Set one control channel of the selected vertices (edit mode) or of the selected objects
    (object mode) to a number, stored linear so it exports unchanged"""

    bl_idname = "celkit.set_control"
    bl_label = "Set"
    bl_options = {"REGISTER", "UNDO"}

    channel: bpy.props.EnumProperty(
        name="Channel",
        items=[(c, c, "") for c in controls.CHANNELS],
        default="A",
    )
    value: bpy.props.FloatProperty(name="Value", min=0.0, max=1.0, default=0.5, precision=3)

    def execute(self, context):
        in_edit_mode = context.mode == "EDIT_MESH"
        changed = 0
        with pipeline.object_mode(context):
            for obj in pipeline.meshes_in_selection(context):
                changed += controls.set_channel(obj.data, self.channel, self.value, in_edit_mode)
        state.results(context).stale = True
        where = "the selected vertices" if in_edit_mode else "the selected objects"
        self.report(
            {"INFO"},
            f"{self.channel} = {self.value:g} (linear): {changed} values written on {where}",
        )
        return {"FINISHED"}


def _suspect_channels(context):
    """Object name → channel letters the last lint found sRGB-converted."""
    named = {}
    for item in state.results(context).findings:
        if item.code == "COLOR_SRGB_SUSPECT":
            for name in item.objects():
                named.setdefault(name, set()).update(item.channels)
    return {
        name: "".join(c for c in controls.CHANNELS if c in letters)
        for name, letters in named.items()
    }


class CELKIT_OT_repair_srgb(bpy.types.Operator):
    """sRGB-encode the control channels the last lint found converted by the colour picker
    (0.214 back to 0.5), on the objects it found them on"""

    bl_idname = "celkit.repair_srgb"
    bl_label = "Repair sRGB-converted controls"
    bl_options = {"REGISTER", "UNDO"}

    @classmethod
    def poll(cls, context):
        return bool(_suspect_channels(context))

    def execute(self, context):
        repaired = []
        with pipeline.object_mode(context):
            for name, channels in sorted(_suspect_channels(context).items()):
                obj = bpy.data.objects.get(name)
                if (
                    obj is not None
                    and obj.type == "MESH"
                    and controls.repair_srgb(obj.data, channels)
                ):
                    repaired.append(f"{name} ({','.join(channels)})")
        if not repaired:
            self.report({"WARNING"}, "nothing to repair: the objects of the finding are gone")
            return {"CANCELLED"}
        state.results(context).stale = True
        self.report({"INFO"}, "repaired " + "; ".join(repaired) + ": lint again to confirm")
        return {"FINISHED"}


class CELKIT_OT_convert_corner_colours(bpy.types.Operator):
    """Convert the active object's control attribute to per-vertex float colours, which every
    glTF exporter version writes correctly (corners of one vertex are averaged)"""

    bl_idname = "celkit.convert_corner_colours"
    bl_label = "Convert to vertex colours"
    bl_options = {"REGISTER", "UNDO"}

    @classmethod
    def poll(cls, context):
        obj = context.active_object
        return (
            obj is not None
            and obj.type == "MESH"
            and controls.control_attribute(obj.data) is not None
        )

    def execute(self, context):
        mesh = context.active_object.data
        attribute = controls.control_attribute(mesh)
        name = attribute.name
        mesh.attributes.active = mesh.attributes[name]
        with pipeline.object_mode(context):
            bpy.ops.geometry.attribute_convert(
                mode="GENERIC", domain="POINT", data_type="FLOAT_COLOR"
            )
        # The converted attribute replaces the old one under the same name; it stays what exports.
        colors = mesh.color_attributes
        colors.active_color = colors[name]
        colors.render_color_index = colors.find(name)
        state.results(context).stale = True
        return {"FINISHED"}


CLASSES = (CELKIT_OT_set_control, CELKIT_OT_repair_srgb, CELKIT_OT_convert_corner_colours)

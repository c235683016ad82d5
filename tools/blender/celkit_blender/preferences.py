"""The add-on preferences: where celkit is, which profile, how to export."""

import bpy

from . import cli

ADDON = __package__


class CelkitPreferences(bpy.types.AddonPreferences):
    """Preferences > Add-ons > celkit."""

    bl_idname = ADDON

    celkit_path: bpy.props.StringProperty(
        name="celkit binary",
        description="Path of the celkit binary; empty to use celkit on PATH",
        subtype="FILE_PATH",
        default="",
    )
    profile: bpy.props.StringProperty(
        name="Profile",
        description="A built-in profile name (ggxrd, ggxrd-multiplicative) or a profile JSON file",
        default="ggxrd",
    )
    apply_modifiers: bpy.props.BoolProperty(
        name="Apply modifiers",
        description=(
            "Export with modifiers applied. Places made by a modifier (a mirrored half) "
            "then have no vertex in the mesh to select"
        ),
        default=False,
    )

    def draw(self, context):
        layout = self.layout
        layout.prop(self, "celkit_path")
        layout.prop(self, "profile")
        layout.prop(self, "apply_modifiers")


def get(context) -> CelkitPreferences:
    """This add-on's preferences."""
    return context.preferences.addons[ADDON].preferences


def binary(context) -> str:
    """The celkit binary the preferences point to (raises `cli.CelkitError` with advice)."""
    return cli.find_binary(bpy.path.abspath(get(context).celkit_path))


def profile(context) -> str:
    """The profile argument, a path made absolute when it names a file."""
    value = get(context).profile.strip()
    if value.endswith(".json"):
        return bpy.path.abspath(value)
    return value

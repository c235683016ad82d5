"""The four control channels of COLOR_0 as Blender colour-attribute data.

Blender's colour picker shows sRGB values and stores linear ones, so a 0.5
typed into it is stored (and exported) as 0.214: right for a colour, wrong
for a control, which is data (CONVENTIONS.md §1). Everything here writes the
attribute's linear `color` directly, so 0.5 exports as 0.5.
"""

import sys

import numpy as np

#: The ggxrd profile's standard values (R shadow offset, G outline distance,
#: B outline z-offset, A outline thickness), given to a new control attribute.
STANDARD = (1.0, 0.5, 0.0, 0.5)

#: Channel letters in COLOR_0 order.
CHANNELS = "RGBA"

#: The name of the attribute the add-on creates when a mesh has no colour attribute.
NEW_ATTRIBUTE = "Controls"


def srgb_to_linear(values: np.ndarray) -> np.ndarray:
    """The sRGB decode (IEC 61966-2-1), what the colour picker applies to a typed value."""
    values = np.clip(values, 0.0, 1.0)
    return np.where(values <= 0.04045, values / 12.92, ((values + 0.055) / 1.055) ** 2.4)


def linear_to_srgb(values: np.ndarray) -> np.ndarray:
    """The sRGB encode (IEC 61966-2-1): undoes [`srgb_to_linear`]."""
    values = np.clip(values, 0.0, 1.0)
    return np.where(values <= 0.0031308, values * 12.92, 1.055 * values ** (1 / 2.4) - 0.055)


def control_attribute(mesh, create: bool = False):
    """The colour attribute the glTF exporter writes as COLOR_0 (the render colour), or the
    active one; with `create`, a new point-domain float attribute at the standard values."""
    colors = mesh.color_attributes
    index = colors.render_color_index
    if 0 <= index < len(colors):
        return colors[index]
    if colors.active_color is not None:
        return colors.active_color
    if not create:
        return None
    attribute = colors.new(NEW_ATTRIBUTE, "FLOAT_COLOR", "POINT")
    attribute.data.foreach_set("color", np.tile(STANDARD, len(attribute.data)).astype(np.float32))
    colors.active_color = attribute
    colors.render_color_index = colors.find(attribute.name)
    return attribute


def read(attribute) -> np.ndarray:
    """The attribute's linear RGBA values, one row per element (vertex or face corner)."""
    values = np.empty(len(attribute.data) * 4, dtype=np.float32)
    attribute.data.foreach_get("color", values)
    return values.reshape(-1, 4)


def write(attribute, values: np.ndarray) -> None:
    """Stores linear RGBA rows back into the attribute."""
    attribute.data.foreach_set("color", np.ascontiguousarray(values, dtype=np.float32).ravel())


def selected_elements(mesh, attribute, only_selected: bool) -> np.ndarray:
    """Which elements of `attribute` belong to the selection (every one without `only_selected`)."""
    if not only_selected:
        return np.ones(len(attribute.data), dtype=bool)
    selected = np.zeros(len(mesh.vertices), dtype=bool)
    mesh.vertices.foreach_get("select", selected)
    if attribute.domain == "POINT":
        return selected
    loop_vertex = np.empty(len(mesh.loops), dtype=np.int32)
    mesh.loops.foreach_get("vertex_index", loop_vertex)
    return selected[loop_vertex]


def set_channel(mesh, channel: str, value: float, only_selected: bool) -> int:
    """Sets `channel` (R, G, B or A) to `value`, linear, on the selected vertices (all of their
    corners, which also welds a seam); returns how many vertices or corners changed."""
    attribute = control_attribute(mesh, create=True)
    values = read(attribute)
    picked = selected_elements(mesh, attribute, only_selected)
    values[picked, CHANNELS.index(channel)] = value
    write(attribute, values)
    mesh.update()
    return int(picked.sum())


def repair_srgb(mesh, channels: str) -> bool:
    """sRGB-encodes the named channels of the whole control attribute back to the values that
    were typed (the conversion `celkit bake fix-srgb` applies to a file); False without one."""
    attribute = control_attribute(mesh)
    if attribute is None:
        return False
    values = read(attribute)
    for letter in channels:
        k = CHANNELS.index(letter)
        values[:, k] = linear_to_srgb(values[:, k])
    write(attribute, values)
    mesh.update()
    return True


def exporter_version():
    """The installed glTF exporter's version tuple, or None when it is not loaded."""
    module = sys.modules.get("io_scene_gltf2")
    info = getattr(module, "bl_info", None) if module else None
    return tuple(info["version"]) if info else None


def corner_colours_misexported(mesh) -> bool:
    """True when the control attribute is face-corner data and the exporter is 3.4's, which
    writes face-corner colours to the wrong vertices (fixed in later exporters)."""
    attribute = control_attribute(mesh)
    version = exporter_version()
    return (
        attribute is not None
        and attribute.domain == "CORNER"
        and version is not None
        and version[:2] == (3, 4)
    )

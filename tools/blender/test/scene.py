"""The test mesh: two upright grid islands (in Blender's XZ plane, facing the front view)
meeting along x = 0 (a split edge: coincident vertices,
separate UV islands), controls painted with two seeded mistakes.

- sRGB: G was typed as 0.5 into Blender's colour picker, which stores the sRGB decode
  (0.214), so it exports as 0.214 (`COLOR_SRGB_SUSPECT` on G).
- seam: at one corner of the split edge (z = 0, where A is 0.75) the right island's copy
  has A = 0.5 (`CONTROL_SEAM` on A).

A tapers from 0.75 in the middle to 0.625 towards the ends, so the mesh is painted, not one
RGBA everywhere, and is 0 on the outer rim: an inverted hull draws no line along an open
border, so the technique paints none there (`OUTLINE_OPEN_BORDER` otherwise).
"""

import bpy

#: Quads per island side.
QUADS = 4
#: The split-edge row (z = 0) whose right copy carries the seam mistake.
SEAM_ROW = 2
#: A at the seam row, and what the right copy has instead.
A_AT_SEAM = 0.75
SEAM_A = 0.5


def _island(x0: float, u0: float, verts, faces, uvs):
    """A (QUADS+1)² grid over x in [x0, x0 + 1], z in [-1, 1] facing -Y (the front view);
    returns its first vertex index."""
    first = len(verts)
    n = QUADS + 1
    for j in range(n):
        for i in range(n):
            verts.append((x0 + i / QUADS, 0.0, -1.0 + 2.0 * j / QUADS))
    for j in range(QUADS):
        for i in range(QUADS):
            a = first + j * n + i
            face = (a, a + 1, a + n + 1, a + n)
            faces.append(face)
            uvs.append([(u0 + 0.45 * (verts[v][0] - x0), 0.5 + 0.45 * verts[v][2]) for v in face])
    return first


def build():
    """Creates, selects and activates the object "Seamed"; returns it and the indices of the
    split corner at SEAM_ROW (left copy, right copy)."""
    verts, faces, uvs = [], [], []
    left = _island(-1.0, 0.0, verts, faces, uvs)
    right = _island(0.0, 0.5, verts, faces, uvs)
    mesh = bpy.data.meshes.new("Seamed")
    mesh.from_pydata(verts, [], faces)
    mesh.update()
    layer = mesh.uv_layers.new(name="UVMap")
    for polygon, face_uvs in zip(mesh.polygons, uvs, strict=True):
        for loop_index, uv in zip(polygon.loop_indices, face_uvs, strict=True):
            layer.data[loop_index].uv = uv
    controls = mesh.color_attributes.new("Controls", "FLOAT_COLOR", "POINT")
    mesh.color_attributes.active_color = controls
    mesh.color_attributes.render_color_index = mesh.color_attributes.find("Controls")
    for vertex, value in zip(mesh.vertices, controls.data, strict=True):
        x, z = vertex.co.x, vertex.co.z
        rim = abs(abs(x) - 1.0) < 1e-6 or abs(abs(z) - 1.0) < 1e-6
        a = 0.0 if rim else A_AT_SEAM - 0.125 * abs(z)
        # Typed into the colour picker: RGB go through the sRGB decode, A does not.
        value.color_srgb = (1.0, 0.5, 0.0, a)
    n = QUADS + 1
    left_corner = left + SEAM_ROW * n + QUADS  # x = 0 on the left island
    right_corner = right + SEAM_ROW * n  # x = 0 on the right island
    color = list(controls.data[right_corner].color)
    color[3] = SEAM_A
    controls.data[right_corner].color = color

    obj = bpy.data.objects.new("Seamed", mesh)
    bpy.context.scene.collection.objects.link(obj)
    for other in bpy.context.view_layer.objects:
        other.select_set(False)
    obj.select_set(True)
    bpy.context.view_layer.objects.active = obj
    return obj, (left_corner, right_corner)

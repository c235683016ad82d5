"""From an exported vertex back to the Blender vertices it came from.

Blender's glTF exporter makes one glTF vertex per distinct face corner
(vertex, normal, UVs, colours), so a Blender vertex on a UV seam or a hard
edge becomes several glTF vertices, and two Blender vertices at one position
(a split edge) stay two. The exported vertex is found again by position
first (the exporter writes mesh-local positions, +Y up; world positions for
skinned meshes), then, among the corners of the vertices at that position,
by the corner whose normal, UVs and colour are closest to the exported ones.
"""

from typing import Dict, Set, Tuple

import numpy as np

from . import controls
from .glb import gltf_uv_to_blender, yup_to_zup

#: Position tolerance, as a fraction of the mesh's bounding-box diagonal.
POSITION_TOLERANCE = 1e-5


class MeshArrays:
    """One mesh's vertex positions, corner normals, UVs and control colours as arrays."""

    def __init__(self, obj):
        mesh = obj.data
        count = len(mesh.vertices)
        self.positions = _foreach(mesh.vertices, "co", count, 3)
        world = np.array(obj.matrix_world, dtype=np.float64)
        self.world_positions = self.positions @ world[:3, :3].T + world[:3, 3]
        self.loop_vertex = _foreach(mesh.loops, "vertex_index", len(mesh.loops), 1, np.int32)[:, 0]
        self.normals = _corner_normals(mesh)
        self.uvs = [_foreach(layer.data, "uv", len(mesh.loops), 2) for layer in mesh.uv_layers]
        attribute = controls.control_attribute(mesh)
        self.colors = None
        if attribute is not None:
            colors = controls.read(attribute)
            self.colors = colors[self.loop_vertex] if attribute.domain == "POINT" else colors
        extent = self.positions.max(axis=0) - self.positions.min(axis=0) if count else np.zeros(3)
        self.tolerance = POSITION_TOLERANCE * max(float(np.linalg.norm(extent)), 1e-3)

    def vertices_at(self, position: Tuple[float, float, float]) -> np.ndarray:
        """Blender vertex indices at a glTF position, mesh-local or (skinned export) world."""
        target = np.array(yup_to_zup(position), dtype=np.float64)
        for frame in (self.positions, self.world_positions):
            distance = np.linalg.norm(frame - target, axis=1)
            found = np.flatnonzero(distance <= self.tolerance)
            if found.size:
                return found
        return found

    def corner_distance(
        self, corners: np.ndarray, vertex: Dict[str, Tuple[float, ...]]
    ) -> np.ndarray:
        """How far each of `corners` is from the exported vertex in normal, UVs and colour."""
        distance = np.zeros(corners.size)
        normal = vertex.get("NORMAL")
        if normal is not None:
            distance += np.linalg.norm(self.normals[corners] - yup_to_zup(normal), axis=1)
        for k, uvs in enumerate(self.uvs):
            uv = vertex.get(f"TEXCOORD_{k}")
            if uv is not None:
                distance += np.linalg.norm(uvs[corners] - gltf_uv_to_blender(uv), axis=1)
        color = vertex.get("COLOR_0")
        if color is not None and self.colors is not None:
            rgba = (tuple(color) + (1.0,))[:4]
            distance += np.linalg.norm(self.colors[corners] - rgba, axis=1)
        return distance


def blender_vertices(
    arrays: MeshArrays, vertex: Dict[str, Tuple[float, ...]], every_copy: bool
) -> Set[int]:
    """The Blender vertices an exported vertex came from: every vertex at its position when
    `every_copy` (a place of a corner rule stands for all copies of the corner), otherwise
    the vertex of the closest matching corner (more than one only on an exact tie)."""
    at_position = arrays.vertices_at(vertex["POSITION"])
    if every_copy or at_position.size <= 1:
        return {int(v) for v in at_position}
    corners = np.flatnonzero(np.isin(arrays.loop_vertex, at_position))
    if corners.size == 0:
        return {int(v) for v in at_position}
    distance = arrays.corner_distance(corners, vertex)
    best = corners[distance <= distance.min() + 1e-6]
    return {int(v) for v in arrays.loop_vertex[best]}


def _foreach(collection, name: str, count: int, width: int, dtype=np.float32) -> np.ndarray:
    # foreach_get fills a buffer of the property's own type (float32, int32) without a copy.
    values = np.empty(count * width, dtype=dtype)
    collection.foreach_get(name, values)
    return values.reshape(count, width).astype(np.float64 if dtype == np.float32 else np.int64)


def _corner_normals(mesh) -> np.ndarray:
    """Face-corner normals as the exporter writes them (split normals)."""
    if hasattr(mesh, "corner_normals"):  # Blender 4.1+
        return _foreach(mesh.corner_normals, "vector", len(mesh.loops), 3)
    mesh.calc_normals_split()
    return _foreach(mesh.loops, "normal", len(mesh.loops), 3)

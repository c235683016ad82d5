"""Reading the vertex data of a GLB, as far as the add-on needs it.

The add-on maps a finding's vertex back to Blender by comparing the exported
vertex (position, normal, UV, colour) with Blender's loops, so it reads
single vertices of the file it exported itself: float attributes and the
normalized unsigned-integer colours Blender's exporter writes. No Blender
dependency.
"""

import json
import struct
from typing import Dict, List, Tuple

_GLB_MAGIC = 0x46546C67
_JSON_CHUNK = 0x4E4F534A
_BIN_CHUNK = 0x004E4942

_COMPONENTS = {"SCALAR": 1, "VEC2": 2, "VEC3": 3, "VEC4": 4}
# componentType: (struct code, byte size, divisor when normalized)
_COMPONENT_TYPES = {
    5120: ("b", 1, 127.0),
    5121: ("B", 1, 255.0),
    5122: ("h", 2, 32767.0),
    5123: ("H", 2, 65535.0),
    5125: ("I", 4, None),
    5126: ("f", 4, None),
}


class GlbError(ValueError):
    """The file is not a GLB this reader understands."""


class Glb:
    """A GLB file's JSON document and binary chunk."""

    def __init__(self, path: str):
        with open(path, "rb") as file:
            data = file.read()
        if len(data) < 20 or struct.unpack_from("<I", data, 0)[0] != _GLB_MAGIC:
            raise GlbError(f"{path}: not a GLB file")
        self.path = path
        self.document = None
        self.binary = b""
        offset = 12
        while offset + 8 <= len(data):
            length, kind = struct.unpack_from("<II", data, offset)
            chunk = data[offset + 8 : offset + 8 + length]
            if kind == _JSON_CHUNK:
                self.document = json.loads(chunk)
            elif kind == _BIN_CHUNK:
                self.binary = chunk
            offset += 8 + length
        if self.document is None:
            raise GlbError(f"{path}: GLB without a JSON chunk")

    def node_names_of_mesh(self, mesh: int) -> List[str]:
        """Names of the nodes that instance mesh `mesh` (the exporter names them after objects)."""
        return [
            node.get("name", "")
            for node in self.document.get("nodes", [])
            if node.get("mesh") == mesh
        ]

    def attributes(self, mesh: int, primitive: int) -> Dict[str, int]:
        """The attribute name → accessor index map of one primitive."""
        try:
            return self.document["meshes"][mesh]["primitives"][primitive]["attributes"]
        except (KeyError, IndexError) as error:
            raise GlbError(
                f"{self.path}: /meshes/{mesh}/primitives/{primitive} does not exist"
            ) from error

    def element(self, accessor_index: int, index: int) -> Tuple[float, ...]:
        """Element `index` of an accessor, normalized integers mapped to [0, 1] / [-1, 1]."""
        accessor = self.document["accessors"][accessor_index]
        if "sparse" in accessor or "bufferView" not in accessor:
            raise GlbError(f"{self.path}: accessor {accessor_index} is sparse or has no data")
        if not 0 <= index < accessor["count"]:
            raise GlbError(
                f"{self.path}: accessor {accessor_index} has no element {index}"
                f" (count {accessor['count']})"
            )
        code, size, divisor = _COMPONENT_TYPES[accessor["componentType"]]
        components = _COMPONENTS[accessor["type"]]
        view = self.document["bufferViews"][accessor["bufferView"]]
        if view.get("buffer", 0) != 0:
            raise GlbError(f"{self.path}: accessor {accessor_index} is outside the GLB")
        stride = view.get("byteStride") or size * components
        start = view.get("byteOffset", 0) + accessor.get("byteOffset", 0) + stride * index
        values = struct.unpack_from(f"<{components}{code}", self.binary, start)
        if accessor.get("normalized") and divisor:
            return tuple(max(v / divisor, -1.0) for v in values)
        return tuple(float(v) for v in values)

    def vertex(self, mesh: int, primitive: int, index: int) -> Dict[str, Tuple[float, ...]]:
        """Every attribute of one vertex of a primitive, by glTF attribute name."""
        return {
            name: self.element(accessor, index)
            for name, accessor in self.attributes(mesh, primitive).items()
        }

    def vertex_count(self, mesh: int, primitive: int) -> int:
        """How many vertices the primitive has."""
        position = self.attributes(mesh, primitive).get("POSITION")
        return 0 if position is None else self.document["accessors"][position]["count"]


def yup_to_zup(v: Tuple[float, float, float]) -> Tuple[float, float, float]:
    """A glTF (+Y up) vector in Blender's +Z-up frame: the inverse of the exporter's conversion."""
    return (v[0], -v[2], v[1])


def gltf_uv_to_blender(uv: Tuple[float, float]) -> Tuple[float, float]:
    """A glTF UV in Blender's convention (v grows upwards)."""
    return (uv[0], 1.0 - uv[1])

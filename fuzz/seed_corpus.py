#!/usr/bin/env python3
"""Writes the seed corpus of every fuzz target into fuzz/corpus/<target>/
from the bundled samples and the shared test assets (../shared/assets beside
the repository, or $CELKIT_ASSETS). Nothing it writes is committed: run it
again after a fresh checkout (`python3 fuzz/seed_corpus.py`).

Seeds are the real inputs each reader takes, small enough to mutate fast:
glTF documents with their external buffers folded into data URIs, GLB files,
the base64 payloads of those buffers, the meshopt streams of gltfpack output
(with the five control bytes the meshopt target reads), every image, the
line spec and curve file, the profiles, presets, a pack job file and the
Khronos validator's reports."""

import base64
import hashlib
import json
import os
import struct
import sys
from pathlib import Path

FUZZ = Path(__file__).resolve().parent
REPO = FUZZ.parent
ASSETS = Path(os.environ.get("CELKIT_ASSETS", REPO.parent / "shared" / "assets"))
OUT = FUZZ / "corpus"
MAX_SEED = 1 << 20  # bytes: larger files mutate too slowly to help


def put(target, data):
    if len(data) > MAX_SEED:
        return
    folder = OUT / target
    folder.mkdir(parents=True, exist_ok=True)
    (folder / hashlib.sha1(data).hexdigest()).write_bytes(data)


def files(*patterns):
    roots = [REPO / "samples", REPO / "crates", ASSETS]
    seen = []
    for root in roots:
        if not root.is_dir():
            continue
        for pattern in patterns:
            seen.extend(p for p in sorted(root.rglob(pattern)) if p.is_file() and "target" not in p.parts)
    return seen


def embedded(path):
    """The glTF at `path` with every external buffer as a data URI."""
    doc = json.loads(path.read_text(encoding="utf-8"))
    payloads = []
    buffers = doc.get("buffers", []) if isinstance(doc, dict) else []
    for buffer in buffers if isinstance(buffers, list) else []:
        if not isinstance(buffer, dict):
            continue
        uri = buffer.get("uri")
        if isinstance(uri, str) and not uri.startswith("data:"):
            bin_path = path.parent / uri.replace("%20", " ")
            if not bin_path.is_file() or bin_path.stat().st_size > MAX_SEED:
                return None, []
            data = bin_path.read_bytes()
            buffer["uri"] = "data:application/octet-stream;base64," + base64.b64encode(data).decode()
        if isinstance(buffer.get("uri"), str):
            payloads.append(buffer["uri"].split(",", 1)[-1].encode())
    return json.dumps(doc).encode(), payloads


def glb_parts(data):
    """The JSON document and BIN chunk of a GLB, or None."""
    if len(data) < 20 or data[:4] != b"glTF":
        return None
    json_len = struct.unpack_from("<I", data, 12)[0]
    doc = json.loads(data[20:20 + json_len])
    if not isinstance(doc, dict):
        return None
    at = 20 + json_len
    bin_chunk = b""
    if at + 8 <= len(data):
        bin_len = struct.unpack_from("<I", data, at)[0]
        bin_chunk = data[at + 8:at + 8 + bin_len]
    return doc, bin_chunk


def meshopt_seeds(doc, bin_chunk):
    modes = {"ATTRIBUTES": 0, "TRIANGLES": 1, "INDICES": 2}
    filters = {"NONE": 0, "OCTAHEDRAL": 1, "QUATERNION": 2, "EXPONENTIAL": 3}
    for view in doc.get("bufferViews", []):
        ext = view.get("extensions", {}).get("EXT_meshopt_compression")
        if not ext or ext.get("buffer", 0) != 0 or ext["count"] > 0xFFFF:
            continue
        start = ext.get("byteOffset", 0)
        stream = bin_chunk[start:start + ext["byteLength"]]
        stride = ext["byteStride"]
        stride_byte = stride // 4 - 1 if ext["mode"] == "ATTRIBUTES" else (stride - 2) // 2
        head = bytes([modes[ext["mode"]], filters.get(ext.get("filter", "NONE"), 0), stride_byte])
        put("meshopt", head + struct.pack("<H", ext["count"]) + stream)


def main():
    for path in files("*.gltf"):
        try:
            text, payloads = embedded(path)
        except Exception:  # the invalid corpus: seed it as it is
            put("gltf_json", path.read_bytes())
            continue
        if text:
            put("gltf_json", text)
        for payload in payloads:
            put("data_uri", payload)
    for path in files("*.glb"):
        data = path.read_bytes()
        put("glb", data)
        try:
            meshopt_seeds(*glb_parts(data))
        except Exception:  # not a GLB this script can take apart
            pass
    # A zero-filled attribute stream (64× compression) and a tiny index stream.
    put("meshopt", bytes([0, 0, 3, 0, 1]) + b"\xa0" + bytes(16 * 4) + bytes(32))
    picks = {".png": 0, ".tga": 1, ".jpg": 2, ".jpeg": 2, ".bmp": 3, ".webp": 4}
    for path in files("*.png", "*.jpg", "*.jpeg", "*.tga", "*.bmp", "*.webp"):
        put("image", bytes([picks[path.suffix.lower()]]) + path.read_bytes())
    for path in files("lines.json"):
        put("line_spec", path.read_bytes())
    for path in files("curves.json"):
        put("curves", path.read_bytes())
    for path in sorted((REPO / "crates/profile/profiles").glob("*.json")):
        put("profile", path.read_bytes())
    for path in sorted((REPO / "crates/texpack/presets").glob("*.json")):
        put("preset", path.read_bytes())
    put("pack_job", json.dumps({"packs": [
        {"preset": "ggxrd-ilm", "output": "ilm.png", "r": "spec.png", "g": "shadow.png",
         "b": "ease.png", "a": "lines.png:r"},
        {"preset": "orm", "output": "orm.png", "r": "ao.png", "g": "rough.png", "b": 0.0,
         "depth": 16, "resize": "nearest"}]}).encode())
    for path in files("*.report.json"):
        put("findings", path.read_bytes())
    for target in sorted(p.name for p in OUT.iterdir()):
        print(f"{target}: {len(list((OUT / target).iterdir()))} seeds")
    if not ASSETS.is_dir():
        print(f"note: {ASSETS} not found; seeds from the samples only", file=sys.stderr)


if __name__ == "__main__":
    main()

#!/usr/bin/env python3
"""Builds the installable add-on zip: `python3 tools/blender/build_zip.py [OUT.zip]`
(default `target/celkit_blender.zip`). Install it in Blender with Edit > Preferences >
Add-ons > Install…. The zip holds `celkit_blender/*.py` with fixed timestamps, so the
same sources give the same bytes."""

import os
import sys
import zipfile

HERE = os.path.dirname(os.path.abspath(__file__))
PACKAGE = "celkit_blender"
FIXED_TIME = (2024, 1, 1, 0, 0, 0)


def build(output: str) -> str:
    """Writes the zip to `output` (through a temporary file and a rename) and returns its path."""
    source = os.path.join(HERE, PACKAGE)
    names = sorted(n for n in os.listdir(source) if n.endswith(".py"))
    os.makedirs(os.path.dirname(os.path.abspath(output)), exist_ok=True)
    partial = output + ".partial"
    with zipfile.ZipFile(partial, "w", zipfile.ZIP_DEFLATED) as archive:
        for name in names:
            with open(os.path.join(source, name), "rb") as file:
                data = file.read()
            entry = zipfile.ZipInfo(f"{PACKAGE}/{name}", FIXED_TIME)
            entry.compress_type = zipfile.ZIP_DEFLATED
            entry.external_attr = 0o644 << 16
            archive.writestr(entry, data)
    os.replace(partial, output)
    return output


if __name__ == "__main__":
    root = os.path.dirname(os.path.dirname(HERE))
    out = sys.argv[1] if len(sys.argv) > 1 else os.path.join(root, "target", "celkit_blender.zip")
    print(build(out))

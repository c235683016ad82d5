"""The add-on tested in Blender, headless, the way an artist uses it:

    blender -b --factory-startup --python-exit-code 1 --python test_addon.py -- CELKIT [WORK_DIR]

Installs the add-on from the zip `build_zip.py` makes, builds a mesh with a seeded sRGB
mistake and a seam mistake, lints it through the add-on's operators, checks the findings
and the vertices they select, repairs both, and lints clean. Ends with
`blender: N passed, M failed`; exits 1 on the first failed check.
"""

import importlib.util
import json
import os
import shutil
import subprocess
import sys
import tempfile
import traceback

import bpy

HERE = os.path.dirname(os.path.abspath(__file__))
sys.path.insert(0, HERE)
import scene  # noqa: E402

# build_zip by path: tools/blender itself must not be on sys.path, or Blender would enable
# the add-on from the source folder instead of the installed zip.
_spec = importlib.util.spec_from_file_location(
    "build_zip", os.path.join(os.path.dirname(HERE), "build_zip.py")
)
build_zip = importlib.util.module_from_spec(_spec)
_spec.loader.exec_module(build_zip)

ADDON = "celkit_blender"
passed = []


def check(name):
    """Runs the decorated step at once, counting it as one check."""

    def run(step):
        try:
            step()
        except Exception:  # noqa: BLE001  every failure is reported the same way
            traceback.print_exc()
            print(f"FAILED: {name}")
            print(f"blender: {len(passed)} passed, 1 failed")
            sys.exit(1)
        passed.append(name)
        print(f"ok: {name}")
        return step

    return run


def expect(condition, message):
    if not condition:
        raise AssertionError(message)


args = sys.argv[sys.argv.index("--") + 1 :] if "--" in sys.argv else []
CELKIT = os.path.abspath(args[0])
WORK = args[1] if len(args) > 1 else tempfile.mkdtemp(prefix="celkit-blender-")
MISTAKES = os.path.join(WORK, "mistakes.glb")
results = None
seamed = None
corner = None


def serious(findings):
    return {f.code for f in findings if f.severity in ("error", "warning")}


def finding_index(code):
    for k, f in enumerate(results.findings):
        if f.code == code:
            return k
    raise AssertionError(f"no {code} finding in {[f.code for f in results.findings]}")


def selected_vertices(obj):
    """The selected vertices of an object in edit mode, which is left for object mode (the
    mesh data is only complete there)."""
    expect(obj.mode == "EDIT", f"{obj.name} is in {obj.mode} mode, not edit mode")
    bpy.ops.object.mode_set(mode="OBJECT")
    return {v.index for v in obj.data.vertices if v.select}


def glb():
    from celkit_blender.glb import Glb

    return Glb(results.export_path)


def brute_force_vertices(mesh, vertex):
    """The Blender vertices of an exported vertex, found independently of the add-on: the same
    position (Blender is +Z up) and a corner with the same UV (glTF's v runs down)."""
    x, y, z = vertex["POSITION"]
    u, v = vertex["TEXCOORD_0"]
    uv_layer = mesh.uv_layers[0].data
    found = set()
    for loop in mesh.loops:
        co = mesh.vertices[loop.vertex_index].co
        uv = uv_layer[loop.index].uv
        same_place = abs(co[0] - x) < 1e-6 and abs(co[1] + z) < 1e-6 and abs(co[2] - y) < 1e-6
        if same_place and abs(uv[0] - u) < 1e-6 and abs(uv[1] - (1 - v)) < 1e-6:
            found.add(loop.vertex_index)
    return found


@check("the add-on installs from its zip and enables")
def install():
    global results
    archive = build_zip.build(os.path.join(WORK, "celkit_blender.zip"))
    bpy.ops.wm.read_factory_settings(use_empty=True)
    bpy.ops.preferences.addon_install(filepath=archive, overwrite=True)
    bpy.ops.preferences.addon_enable(module=ADDON)
    expect(ADDON in bpy.context.preferences.addons, "not enabled")
    installed = sys.modules[ADDON].__file__
    expect(
        installed.startswith(os.environ.get("BLENDER_USER_SCRIPTS", WORK)),
        f"enabled from {installed}",
    )
    bpy.context.preferences.addons[ADDON].preferences.celkit_path = CELKIT
    results = bpy.context.window_manager.celkit
    for op in ("lint", "show_finding", "set_control", "repair_srgb", "export", "preview"):
        expect(hasattr(bpy.ops.celkit, op), f"operator celkit.{op} missing")


@check("a missing binary is an error naming the preference, not a crash")
def missing_binary():
    global seamed, corner
    seamed, corner = scene.build()
    prefs = bpy.context.preferences.addons[ADDON].preferences
    prefs.celkit_path = os.path.join(WORK, "no-such-celkit")
    try:
        outcome = bpy.ops.celkit.lint()
    except RuntimeError as error:  # operator errors surface as RuntimeError in background mode
        outcome = str(error)
    finally:
        prefs.celkit_path = CELKIT
    expect("preferences" in str(outcome) or outcome == {"CANCELLED"}, f"got {outcome}")
    expect(not results.checked, "a failed lint left results behind")


@check("the lint finds the seeded sRGB and seam mistakes and nothing else")
def lint_finds_both():
    expect(bpy.ops.celkit.lint() == {"FINISHED"}, "lint did not finish")
    found = serious(results.findings)
    expect(found == {"COLOR_SRGB_SUSPECT", "CONTROL_SEAM"}, f"findings {found}")
    srgb = results.findings[finding_index("COLOR_SRGB_SUSPECT")]
    expect(srgb.channels == "G", f"sRGB channels {srgb.channels!r}, want G")
    expect(srgb.count == len(seamed.data.vertices), f"sRGB on {srgb.count} vertices")
    seam = results.findings[finding_index("CONTROL_SEAM")]
    expect(seam.severity == "error" and seam.count == 2, f"seam {seam.severity} on {seam.count}")
    expect(json.loads(seam.objects_json) == ["Seamed"], seam.objects_json)
    expect(seam.hint, "the seam finding has no hint")
    shutil.copyfile(results.export_path, MISTAKES)


@check("every exported vertex maps back to its one Blender vertex (position and corner)")
def mapping_is_exact():
    from celkit_blender.mapping import MeshArrays, blender_vertices

    data = glb()
    arrays = MeshArrays(seamed)
    for i in range(data.vertex_count(0, 0)):
        vertex = data.vertex(0, 0, i)
        expected = brute_force_vertices(seamed.data, vertex)
        got = blender_vertices(arrays, vertex, every_copy=False)
        expect(
            len(expected) == 1 and got == expected, f"vertex {i}: add-on {got}, expected {expected}"
        )


@check("selecting the seam finding selects both copies of the seeded corner, in edit mode")
def select_seam():
    bpy.ops.celkit.show_finding(index=finding_index("CONTROL_SEAM"))
    got = selected_vertices(seamed)
    expect(got == set(corner), f"selected {sorted(got)}, want {sorted(corner)}")


@check("selecting the sRGB finding selects exactly the Blender vertices of its listed places")
def select_srgb():
    k = finding_index("COLOR_SRGB_SUSPECT")
    places = [index for index, _ in json.loads(results.findings[k].places_json)]
    bpy.ops.celkit.show_finding(index=k)
    got = selected_vertices(seamed)
    # Each place is a vertex of one island (UVs tell the coincident copies apart).
    data = glb()
    expected = set()
    for index in places:
        expected |= brute_force_vertices(seamed.data, data.vertex(0, 0, index))
    expect(len(places) == 8, f"{len(places)} places listed, the report keeps 8")
    expect(
        got == expected and len(got) == len(places),
        f"selected {sorted(got)}, want {sorted(expected)}",
    )


@check("repair sRGB-converted controls brings G back to the typed 0.5, nothing else changes")
def repair():
    from celkit_blender import controls

    before = controls.read(controls.control_attribute(seamed.data)).copy()
    expect(bpy.ops.celkit.repair_srgb() == {"FINISHED"}, "repair did not finish")
    after = controls.read(controls.control_attribute(seamed.data))
    expect(
        abs(after[:, 1] - 0.5).max() < 1e-4, f"G after repair {sorted(set(after[:, 1].round(4)))}"
    )
    unchanged = (before[:, [0, 2, 3]] == after[:, [0, 2, 3]]).all()
    expect(unchanged, "repair changed R, B or A")
    expect(results.stale, "results not marked stale after the repair")


@check(
    "setting A of the selected seam corner to the left copy's 0.75 writes it linear,"
    " on the right copy only"
)
def paint_seam():
    from celkit_blender import controls

    bpy.ops.celkit.show_finding(index=finding_index("CONTROL_SEAM"))
    bpy.ops.object.mode_set(mode="OBJECT")
    before = controls.read(controls.control_attribute(seamed.data)).copy()
    bpy.ops.object.mode_set(mode="EDIT")
    bpy.ops.celkit.set_control(channel="A", value=scene.A_AT_SEAM)
    expect(seamed.mode == "EDIT", "painting left edit mode")
    bpy.ops.object.mode_set(mode="OBJECT")
    after = controls.read(controls.control_attribute(seamed.data))
    changed = {int(i) for i in (before != after).any(axis=1).nonzero()[0]}
    expect(changed == {corner[1]}, f"changed vertices {sorted(changed)}, want {{{corner[1]}}}")
    expect(after[corner[1], 3] == scene.A_AT_SEAM, f"A = {after[corner[1], 3]}")


@check("after both repairs the lint is clean; typed values export exactly; _OUTLINE_NORMAL baked")
def lints_clean():
    bpy.ops.object.mode_set(mode="EDIT")  # lint from edit mode: the export still sees the paint
    expect(bpy.ops.celkit.lint() == {"FINISHED"}, "lint did not finish")
    expect(seamed.mode == "EDIT", f"the lint left edit mode for {seamed.mode}")
    bpy.ops.object.mode_set(mode="OBJECT")
    expect(not serious(results.findings), f"still {serious(results.findings)}")
    expect(not results.stale, "a fresh lint is still marked stale")
    data = glb()
    expect(
        "_OUTLINE_NORMAL" in data.attributes(0, 0), f"attributes {sorted(data.attributes(0, 0))}"
    )
    exported = [data.vertex(0, 0, i) for i in range(data.vertex_count(0, 0))]
    g = {v["COLOR_0"][1] for v in exported}
    expect(g == {0.5}, f"exported G values {g}")
    at_seam = [v for v in exported if brute_force_vertices(seamed.data, v) & set(corner)]
    a = [v["COLOR_0"][3] for v in at_seam]
    expect(len(at_seam) == 2 and a == [scene.A_AT_SEAM] * 2, f"A exported at the seam: {a}")


@check("the export button writes a baked glTF that celkit lints clean")
def export():
    path = os.path.join(WORK, "exported", "seamed.glb")
    os.makedirs(os.path.dirname(path), exist_ok=True)
    expect(bpy.ops.celkit.export(filepath=path) == {"FINISHED"}, "export did not finish")
    from celkit_blender.glb import Glb

    expect("_OUTLINE_NORMAL" in Glb(path).attributes(0, 0), "no _OUTLINE_NORMAL in the export")
    done = subprocess.run(
        [CELKIT, "lint", path, "--deny", "warnings"], capture_output=True, text=True
    )
    expect(done.returncode == 0, f"celkit lint exit {done.returncode}: {done.stdout}{done.stderr}")


@check("the preview renders the current state into the 'celkit preview' image")
def preview():
    options = bpy.context.scene.celkit
    options.preview_size = 96
    options.preview_debug = "vc-a"
    expect(bpy.ops.celkit.preview() == {"FINISHED"}, "preview did not finish")
    image = bpy.data.images.get("celkit preview")
    expect(
        image is not None and tuple(image.size) == (96, 96), f"image {image and tuple(image.size)}"
    )
    # A = 0.5 everywhere now: the vc-a view is one grey over the model, not the background.
    pixels = list(image.pixels)
    greys = {round(pixels[i], 2) for i in range(0, len(pixels), 4)}
    expect(len(greys) >= 2, f"a blank preview: {greys}")


@check("the lint report parses in both shapes: one object, or an array of reports")
def both_shapes():
    from celkit_blender import report

    exported = os.path.join(WORK, "exported", "seamed.glb")

    def lint(*paths):
        return subprocess.run(
            [CELKIT, "lint", "--format", "json", *paths], capture_output=True, text=True
        ).stdout

    mistakes, clean, both = lint(MISTAKES), lint(exported), lint(MISTAKES, exported)
    expect(isinstance(json.loads(both), list), "two inputs did not give an array")
    single = report.findings(mistakes)
    expect(
        serious(single) == {"COLOR_SRGB_SUSPECT", "CONTROL_SEAM"}, f"one input: {serious(single)}"
    )
    together = report.findings(both)
    expect(
        len(together) == len(single) + len(report.findings(clean)),
        "the array lost or added findings",
    )
    expect(
        {f.uri for f in together if f.code == "CONTROL_SEAM"} == {MISTAKES},
        "findings under the wrong uri",
    )
    one = json.loads(mistakes)
    as_array = json.dumps(one if isinstance(one, list) else [one])
    expect(
        [f.code for f in report.findings(as_array)] == [f.code for f in single],
        "[one report] differs from it",
    )
    try:
        report.findings('{"no": "issues"}')
    except report.ReportError:
        pass
    else:
        raise AssertionError("a JSON document without issues was accepted")
    expect(
        all(r["schemaVersion"] == report.SCHEMA_VERSION for r in json.loads(both)),
        "celkit's reports carry the schemaVersion the add-on reads",
    )
    newer = [dict(r, schemaVersion=report.SCHEMA_VERSION + 1) for r in json.loads(both)]
    try:
        report.findings(json.dumps(newer))
    except report.ReportError as error:
        expect("schemaVersion" in str(error), str(error))
    else:
        raise AssertionError("a report of a newer schemaVersion was accepted")


@check(
    "face-corner controls are flagged where the exporter misplaces them, and convert to per-vertex"
)
def corner_colours():
    from celkit_blender import controls

    mesh = seamed.data
    colors = mesh.color_attributes
    added = colors.new("CornerControls", "FLOAT_COLOR", "CORNER")
    colors.active_color = added
    colors.render_color_index = colors.find(added.name)
    misplaces = controls.exporter_version()[:2] == (3, 4)
    expect(
        controls.corner_colours_misexported(mesh) == misplaces,
        f"exporter {controls.exporter_version()}",
    )
    expect(bpy.ops.celkit.convert_corner_colours() == {"FINISHED"}, "convert did not finish")
    converted = controls.control_attribute(mesh)
    expect(
        converted.name == "CornerControls" and converted.domain == "POINT",
        f"{converted.name} {converted.domain}",
    )
    expect(not controls.corner_colours_misexported(mesh), "still flagged after the conversion")


print(f"blender: {len(passed)} passed, 0 failed")

"""What the add-on keeps: options on the scene (saved with the .blend), the last lint's
results on the window manager (runtime only: they point into a temporary export)."""

import json

import bpy

from . import report

_SEVERITY_ITEMS = [(name, name.title(), "") for name in report.SEVERITY_NAMES]

PREVIEW_VIEWS = [
    ("front", "Front", "Camera on +Z looking at the model's front"),
    ("three-quarter", "Three-quarter", "45° between front and side"),
    ("side", "Side", "From the side"),
    ("back", "Back", "From behind"),
]

PREVIEW_DEBUG = [
    ("NONE", "Shaded", "Toon shading with outlines, as the engine draws it"),
    ("findings", "Findings", "The lint's findings painted on the model"),
    ("vc-r", "R: shadow offset", "COLOR_0.R as grey"),
    ("vc-g", "G: outline distance", "COLOR_0.G as grey"),
    ("vc-b", "B: outline z-offset", "COLOR_0.B as grey"),
    ("vc-a", "A: outline thickness", "COLOR_0.A as grey"),
    ("outline-width", "Outline width", "Outline width in pixels"),
    ("outline-normals", "Outline normals", "_OUTLINE_NORMAL, or the normals the hull uses"),
]


class CelkitFinding(bpy.types.PropertyGroup):
    """One lint finding, as listed in the panel."""

    code: bpy.props.StringProperty()
    severity: bpy.props.EnumProperty(items=_SEVERITY_ITEMS)
    message: bpy.props.StringProperty()
    hint: bpy.props.StringProperty()
    pointer: bpy.props.StringProperty()
    count: bpy.props.IntProperty()
    total: bpy.props.IntProperty()
    kind: bpy.props.StringProperty()
    places_json: bpy.props.StringProperty(description="The finding's first places, as JSON")
    objects_json: bpy.props.StringProperty(
        description="The Blender objects of the finding's mesh, as JSON"
    )
    channels: bpy.props.StringProperty(description="Channel letters the finding names")

    def fill(self, finding: report.Finding, objects):
        """Copies a parsed finding and the names of the objects it is on."""
        self.code = finding.code
        self.severity = finding.severity
        self.message = finding.message
        self.hint = finding.hint
        self.pointer = finding.pointer
        self.count = finding.count
        self.total = finding.total
        self.kind = finding.kind
        self.places_json = json.dumps([[p.index, p.position] for p in finding.places])
        self.objects_json = json.dumps(list(objects))
        self.channels = "".join(finding.channels())

    def as_finding(self) -> report.Finding:
        """The parsed finding back (places, pointer) for mapping it onto the mesh."""
        places = [
            report.Place(i, tuple(p) if p else None)
            for i, p in json.loads(self.places_json or "[]")
        ]
        return report.Finding(
            uri="",
            code=self.code,
            severity=self.severity,
            message=self.message,
            pointer=self.pointer,
            hint=self.hint,
            kind=self.kind,
            count=self.count,
            total=self.total,
            places=places,
        )

    def objects(self):
        """The names of the Blender objects the finding is on."""
        return json.loads(self.objects_json or "[]")


class CelkitResults(bpy.types.PropertyGroup):
    """The last lint: its export, findings, and whether the meshes changed since."""

    findings: bpy.props.CollectionProperty(type=CelkitFinding)
    active: bpy.props.IntProperty(name="Finding", default=0)
    export_path: bpy.props.StringProperty(description="The file the findings were made on")
    checked: bpy.props.BoolProperty(description="A lint has run")
    stale: bpy.props.BoolProperty(description="The controls changed after the lint")

    def active_finding(self):
        """The finding highlighted in the list, or None."""
        if 0 <= self.active < len(self.findings):
            return self.findings[self.active]
        return None


class CelkitOptions(bpy.types.PropertyGroup):
    """The panel's settings, saved with the scene."""

    bake_outline_normals: bpy.props.BoolProperty(
        name="Bake outline normals",
        description=(
            "Write _OUTLINE_NORMAL with `celkit bake outline-normals` into every export "
            "(and so into what the lint checks)"
        ),
        default=True,
    )
    channel: bpy.props.EnumProperty(
        name="Channel",
        items=[
            ("R", "R", "Shadow offset"),
            ("G", "G", "Outline distance"),
            ("B", "B", "Outline z-offset"),
            ("A", "A", "Outline thickness"),
        ],
        default="A",
    )
    value: bpy.props.FloatProperty(
        name="Value",
        description="The control value, written as linear data: 0.5 exports as 0.5",
        min=0.0,
        max=1.0,
        default=0.5,
        precision=3,
    )
    preview_view: bpy.props.EnumProperty(name="View", items=PREVIEW_VIEWS, default="front")
    preview_debug: bpy.props.EnumProperty(name="Show", items=PREVIEW_DEBUG, default="NONE")
    preview_size: bpy.props.IntProperty(name="Size", min=64, max=4096, default=512)


CLASSES = (CelkitFinding, CelkitResults, CelkitOptions)


def register():
    """Adds the property groups to the window manager and scene."""
    for cls in CLASSES:
        bpy.utils.register_class(cls)
    bpy.types.WindowManager.celkit = bpy.props.PointerProperty(type=CelkitResults)
    bpy.types.Scene.celkit = bpy.props.PointerProperty(type=CelkitOptions)


def unregister():
    """Removes them again."""
    del bpy.types.Scene.celkit
    del bpy.types.WindowManager.celkit
    for cls in reversed(CLASSES):
        bpy.utils.unregister_class(cls)


def results(context) -> CelkitResults:
    """The last lint's results."""
    return context.window_manager.celkit


def options(context) -> CelkitOptions:
    """The scene's celkit settings."""
    return context.scene.celkit

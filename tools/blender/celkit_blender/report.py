"""Reading `celkit lint --format json` output into plain findings.

The JSON has the glTF-Validator report shape: one object per input
(`uri`, `issues.messages[]`), printed either as that object alone or as an
array of such objects (one per input, in input order). Both are accepted.
Each celkit report carries `schemaVersion`; one newer than
`SCHEMA_VERSION` may mean something else by its keys and is refused (a
report without it, such as the glTF-Validator's own, is read).
This module has no Blender dependency, so it can be used and tested outside
Blender.
"""

import json
import re
from dataclasses import dataclass, field
from typing import List, Optional, Tuple

#: The newest `schemaVersion` of celkit's JSON this module reads.
SCHEMA_VERSION = 1

#: The validator's numeric severities, most serious first.
SEVERITY_NAMES = ("error", "warning", "info", "hint")

#: Rules whose places stand for a corner with all its split copies: selecting
#: one of them selects every vertex at that position (CONVENTIONS.md §1, seams).
CORNER_RULES = frozenset({"CONTROL_SEAM", "HULL_CRACK", "OUTLINE_NORMAL_SPLIT"})

_PRIMITIVE_POINTER = re.compile(r"^/meshes/(\d+)/primitives/(\d+)(?:/|$)")


@dataclass
class Place:
    """One place of a finding: an exported vertex index and its position."""

    index: Optional[int]
    position: Optional[Tuple[float, float, float]]


@dataclass
class Finding:
    """One lint message, as the add-on shows it."""

    uri: str
    code: str
    severity: str
    message: str
    pointer: str = ""
    hint: str = ""
    kind: str = ""
    count: int = 0
    total: int = 0
    places: List[Place] = field(default_factory=list)
    values: object = None

    @property
    def primitive(self) -> Optional[Tuple[int, int]]:
        """`(mesh, primitive)` indices the pointer names, if it names one."""
        match = _PRIMITIVE_POINTER.match(self.pointer)
        if not match:
            return None
        return int(match.group(1)), int(match.group(2))

    @property
    def is_corner_rule(self) -> bool:
        """True when a place stands for every split copy of a corner."""
        return self.code in CORNER_RULES

    def channels(self) -> List[str]:
        """Channel letters the finding's values name (`values.channels`), in RGBA order."""
        named = self.values.get("channels") if isinstance(self.values, dict) else None
        if not isinstance(named, dict):
            return []
        return [c for c in "RGBA" if c in named]


class ReportError(ValueError):
    """The text is not a celkit / glTF-Validator JSON report."""


def parse_reports(text: str) -> List[dict]:
    """The reports in `text`: a single report object or an array of them."""
    try:
        document = json.loads(text)
    except json.JSONDecodeError as error:
        raise ReportError(f"celkit printed no JSON report ({error})") from error
    reports = document if isinstance(document, list) else [document]
    for report in reports:
        if not isinstance(report, dict) or not isinstance(report.get("issues"), dict):
            raise ReportError("a report without `issues`: not a celkit lint report")
        version = report.get("schemaVersion", SCHEMA_VERSION)
        if not isinstance(version, int) or isinstance(version, bool) or version > SCHEMA_VERSION:
            raise ReportError(
                f"a report of schemaVersion {version!r}: this add-on reads up to "
                f"{SCHEMA_VERSION}; update the add-on"
            )
    return reports


def _severity_name(value) -> str:
    if isinstance(value, int) and 0 <= value < len(SEVERITY_NAMES):
        return SEVERITY_NAMES[value]
    if isinstance(value, str) and value in SEVERITY_NAMES:
        return value
    return "info"


def _place(sample: dict) -> Place:
    position = sample.get("position")
    return Place(
        index=sample.get("index"),
        position=tuple(float(v) for v in position) if position else None,
    )


def _finding(uri: str, message: dict) -> Finding:
    location = message.get("location") or {}
    return Finding(
        uri=uri,
        code=str(message.get("code", "")),
        severity=_severity_name(message.get("severity")),
        message=str(message.get("message", "")),
        pointer=str(message.get("pointer") or ""),
        hint=str(message.get("hint") or ""),
        kind=str(location.get("kind", "")),
        count=int(location.get("count", 0)),
        total=int(location.get("total", 0)),
        places=[_place(s) for s in location.get("first", [])],
        values=message.get("values"),
    )


def findings(text: str) -> List[Finding]:
    """Every message of every report in `text`, most serious first, otherwise in report order."""
    found = []
    for report in parse_reports(text):
        uri = str(report.get("uri", ""))
        for message in report["issues"].get("messages", []):
            found.append(_finding(uri, message))
    found.sort(key=lambda f: SEVERITY_NAMES.index(f.severity))
    return found


def is_clean(found: List[Finding]) -> bool:
    """True when nothing is at warning level or worse (infos and hints are statistics)."""
    return not any(f.severity in ("error", "warning") for f in found)

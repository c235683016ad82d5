"""Running the `celkit` binary: where it is, and one call per command the add-on uses.

No Blender dependency: the binary path and profile are passed in.
"""

import os
import shutil
import subprocess
from typing import List, Optional


class CelkitError(RuntimeError):
    """celkit could not be found or could not run; the message says why, for the user."""


def find_binary(configured: str) -> str:
    """The binary to run: the path set in the preferences, else `celkit` on PATH."""
    if configured:
        path = os.path.abspath(os.path.expanduser(configured))
        if not os.path.isfile(path) or not os.access(path, os.X_OK):
            raise CelkitError(
                f"the celkit path in the add-on preferences is not an executable file: {path}"
            )
        return path
    found = shutil.which("celkit")
    if not found:
        raise CelkitError(
            "celkit is not on PATH: install it, or set its path in the add-on preferences"
        )
    return found


def run(binary: str, args: List[str], ok_codes=(0,)) -> subprocess.CompletedProcess:
    """Runs celkit with `args`; an exit code outside `ok_codes` raises with celkit's own message."""
    try:
        done = subprocess.run(
            [binary, *args], capture_output=True, text=True, stdin=subprocess.DEVNULL
        )
    except OSError as error:
        raise CelkitError(f"could not start {binary}: {error}") from error
    if done.returncode not in ok_codes:
        message = done.stderr.strip() or done.stdout.strip() or f"exit code {done.returncode}"
        raise CelkitError(f"celkit {args[0]} failed: {message}")
    return done


def _profile_args(profile: str) -> List[str]:
    return ["--profile", profile] if profile else []


def lint_json(binary: str, model: str, profile: str) -> str:
    """`celkit lint MODEL --format json`: the report (exit 1, error findings, is no failure)."""
    return run(binary, ["lint", model, "--format", "json", *_profile_args(profile)], (0, 1)).stdout


def bake_outline_normals(binary: str, model: str, profile: str) -> None:
    """`celkit bake outline-normals MODEL --overwrite`: `_OUTLINE_NORMAL` written in place."""
    run(binary, ["bake", "outline-normals", model, "--overwrite", *_profile_args(profile)])


def render(
    binary: str,
    model: str,
    output: str,
    profile: str,
    size: int,
    view: str,
    debug: Optional[str],
) -> None:
    """`celkit render MODEL -o OUTPUT.png`, in a debug view when given (`findings`: linted)."""
    args = ["render", model, "-o", output, "--size", f"{size}x{size}", "--view", view]
    if debug:
        args += ["--debug", debug]
        if debug == "findings":
            args.append("--lint")
    run(binary, [*args, *_profile_args(profile)])

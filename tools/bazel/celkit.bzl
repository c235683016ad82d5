"""Bazel rules for celkit: lint, bake, render and pack cel-shaded assets.

Each rule is one action with every input and output declared, so Bazel
caches it by the content of its inputs and can run it on a remote executor
(Buildbarn, BuildBuddy, BuildGrid, ...) and share its outputs through a
remote cache. celkit itself is a declared tool input (the `celkit`
attribute, `//tools/bazel:celkit` by default: a prebuilt binary checked in
or fetched by the studio, or a target that builds it), so an executor
receives the same binary the local machine would run.

A model's `srcs` are the files it refers to (its `.bin` buffers and
textures, with their paths relative to the model as the glTF names them):
inside Bazel's sandbox a model sees only what is declared.

    load("//tools/bazel:celkit.bzl", "celkit_bake", "celkit_lint", "celkit_pack", "celkit_render")

    celkit_lint(name = "hero_lint", model = "hero.gltf", srcs = glob(["hero.bin", "textures/*.png"]))
    celkit_bake(name = "hero_baked", model = "hero.gltf", srcs = glob(["hero.bin", "textures/*.png"]))
    celkit_render(name = "hero_preview", model = ":hero_baked", image_size = "512x512")
    celkit_pack(name = "hero_ilm", preset = "ggxrd-ilm", r = "maps/spec.png", g = "maps/shadow.png",
                b = "maps/ease.png", a = "maps/lines.png")
"""

CelkitModelInfo = provider(
    doc = "A model made by a celkit rule (a bake) and the files it refers to.",
    fields = {
        "model": "The model file (a .glb).",
        "files": "A depset of the files the model refers to (textures).",
    },
)

_TOOL = {
    "celkit": attr.label(
        default = Label("//tools/bazel:celkit"),
        allow_single_file = True,
        executable = True,
        cfg = "exec",
        doc = "The celkit executable.",
    ),
}

_MODEL = {
    "model": attr.label(
        mandatory = True,
        allow_single_file = [".gltf", ".glb"],
        doc = "The model: a .gltf/.glb file, or a celkit_bake target.",
    ),
    "srcs": attr.label_list(
        allow_files = True,
        doc = "The files the model refers to: buffers and textures.",
    ),
    "profile": attr.string(
        default = "ggxrd",
        doc = "A built-in profile (ggxrd, ggxrd-scaled, ggxrd-multiplicative); ignored with profile_file.",
    ),
    "profile_file": attr.label(
        allow_single_file = [".json"],
        doc = "A profile JSON file.",
    ),
}

def _model_inputs(ctx):
    """The model file, every file it refers to, and the profile flags."""
    model = ctx.file.model
    files = list(ctx.files.srcs)
    if CelkitModelInfo in ctx.attr.model:
        files += ctx.attr.model[CelkitModelInfo].files.to_list()
    flags = ["--profile", ctx.attr.profile]
    if ctx.file.profile_file:
        files.append(ctx.file.profile_file)
        flags = ["--profile", ctx.file.profile_file.path]
    return model, files, flags

# The sandbox links each input to where it really lives (the source tree,
# or the output base for a generated model), and celkit follows links
# before it checks a file against the asset root: the root is the deepest
# folder that really holds every declared file of the model. The files come
# first in the arguments, then `--`, then celkit's command line.
_ROOTED = """
root="$(dirname "$(readlink -f "$1")")"
while [ "$1" != -- ]; do
    real="$(readlink -f "$1")"
    while [ "${real#"$root"/}" = "$real" ] && [ "$root" != / ]; do root="$(dirname "$root")"; done
    shift
done
shift
"""

def _celkit(ctx, mnemonic, arguments, inputs, outputs, findings_fail = True, rooted = False):
    """Runs celkit with `arguments`: exit 1 (findings) passes unless
    `findings_fail`; with `rooted`, under the asset root of `inputs`.
    No celkit.toml is read (`--no-config`): one found above the execroot
    would be an input Bazel does not know of; the rules' attributes carry
    the settings instead."""
    run = '"$@" --root "$root"' if rooted else '"$@"'
    command = (_ROOTED if rooted else "") + (run if findings_fail else run + '; s=$?; [ "$s" -le 1 ]')
    files = [f.path for f in inputs] + ["--"] if rooted else []
    ctx.actions.run_shell(
        command = command,
        arguments = files + [ctx.executable.celkit.path] + arguments + ["--no-config"],
        inputs = inputs,
        outputs = outputs,
        tools = [ctx.executable.celkit],
        mnemonic = mnemonic,
        progress_message = "%s %s" % (mnemonic, ctx.label),
    )

def _lint_impl(ctx):
    model, files, flags = _model_inputs(ctx)
    out = ctx.actions.declare_file(ctx.label.name + "." + ctx.attr.format)
    _celkit(
        ctx,
        "CelkitLint",
        ["lint", model.path, "--format", ctx.attr.format, "-o", out.path] + flags,
        [model] + files,
        [out],
        findings_fail = ctx.attr.gate,
        rooted = True,
    )
    return [DefaultInfo(files = depset([out]))]

celkit_lint = rule(
    implementation = _lint_impl,
    doc = "`celkit lint`: the model's findings as <name>.json (or .sarif).",
    attrs = dict(_TOOL, **dict(_MODEL, **{
        "format": attr.string(default = "json", values = ["json", "sarif"]),
        "gate": attr.bool(
            default = True,
            doc = "Errors fail the build; False writes the report and goes on.",
        ),
    })),
)

def _bake_impl(ctx):
    model, files, flags = _model_inputs(ctx)

    # A .glb: Bazel names every output in advance, and a .gltf bake's .bin
    # is named by its content.
    out = ctx.actions.declare_file(ctx.label.name + ".glb")
    _celkit(
        ctx,
        "CelkitBake",
        ["bake", ctx.attr.bake, model.path, "-o", out.path] + (flags if ctx.attr.bake == "outline-normals" else []),
        [model] + files,
        [out],
        rooted = True,
    )
    return [
        DefaultInfo(files = depset([out])),
        CelkitModelInfo(model = out, files = depset(files)),
    ]

celkit_bake = rule(
    implementation = _bake_impl,
    doc = "`celkit bake`: the model with the fix written back, as <name>.glb.",
    attrs = dict(_TOOL, **dict(_MODEL, **{
        "bake": attr.string(default = "outline-normals", values = ["outline-normals", "fix-srgb"]),
    })),
)

def _render_impl(ctx):
    model, files, flags = _model_inputs(ctx)
    out = ctx.actions.declare_file(ctx.label.name + ".png")
    _celkit(
        ctx,
        "CelkitRender",
        ["render", model.path, "-o", out.path, "--size", ctx.attr.image_size, "--ssaa", str(ctx.attr.ssaa)] + flags + ctx.attr.flags,
        [model] + files,
        [out],
        rooted = True,
    )
    return [DefaultInfo(files = depset([out]))]

celkit_render = rule(
    implementation = _render_impl,
    doc = "`celkit render`: a preview of the model as <name>.png.",
    attrs = dict(_TOOL, **dict(_MODEL, **{
        "image_size": attr.string(default = "1024x1024", doc = "WIDTHxHEIGHT."),
        "ssaa": attr.int(default = 4, values = [1, 4, 16]),
        "flags": attr.string_list(doc = "More `celkit render` flags (--view side, --outline post, ...)."),
    })),
)

def _pack_impl(ctx):
    out = ctx.actions.declare_file(ctx.attr.out or ctx.label.name + ".png")
    arguments = ["pack", "-o", out.path]
    inputs = []
    if ctx.file.preset_file:
        arguments += ["--preset", ctx.file.preset_file.path]
        inputs.append(ctx.file.preset_file)
    else:
        arguments += ["--preset", ctx.attr.preset]
    for slot in ["r", "g", "b", "a"]:
        src = getattr(ctx.file, slot)
        if src:
            channel = ctx.attr.channels.get(slot)
            arguments += ["--" + slot, src.path + (":" + channel if channel else "")]
            inputs.append(src)
    for slot, value in ctx.attr.constants.items():
        arguments += ["--const", "%s=%s" % (slot, value)]
    _celkit(ctx, "CelkitPack", arguments, inputs, [out])
    return [DefaultInfo(files = depset([out]))]

celkit_pack = rule(
    implementation = _pack_impl,
    doc = "`celkit pack`: separate maps packed into one texture by a preset.",
    attrs = dict(_TOOL, **{
        "preset": attr.string(default = "ggxrd-ilm", doc = "A built-in preset; ignored with preset_file."),
        "preset_file": attr.label(allow_single_file = [".json"]),
        "r": attr.label(allow_single_file = True),
        "g": attr.label(allow_single_file = True),
        "b": attr.label(allow_single_file = True),
        "a": attr.label(allow_single_file = True),
        "channels": attr.string_dict(doc = "The source channel of a slot's file: {\"r\": \"g\"}."),
        "constants": attr.string_dict(doc = "A constant for a slot: {\"a\": \"1\"}."),
        "out": attr.string(doc = "The output's name (default <name>.png)."),
    }),
)

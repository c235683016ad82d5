#!/usr/bin/env bash
# Tests the Bazel rules (tools/bazel/celkit.bzl) offline in Debian's bazel-bootstrap, on a
# workspace made here: two copies of the sample character in packages `a` and `b`, each
# linted, baked and rendered from its bake, and an ilm texture packed in `a`. Checks the
# outputs, that a second build runs no action, and that a changed texture of `b` runs
# exactly b's lint, bake and render.
#
#   tools/bazel/test/run.sh            # uses target/debug/celkit (what `cargo test` builds)
#   CELKIT=path/to/celkit tools/bazel/test/run.sh
#
# Installs bazel-bootstrap with apt-get when bazel is missing. Where it cannot be installed
# the test says so loudly and exits 0; that is the only case that exits 0 without the test
# having passed. Bazel's output root is a temporary folder, removed at the end.
set -euo pipefail
here="$(cd "$(dirname "$0")" && pwd)"
root="$(cd "$here/../../.." && pwd)"
celkit="${CELKIT:-$root/target/debug/celkit}"

skip() {
    echo "=================================================================="
    echo "SKIPPED: the Bazel rules test did not run: $1"
    echo "Install Debian's bazel-bootstrap (apt-get install -y bazel-bootstrap)."
    echo "=================================================================="
    echo "bazel: 0 passed, 0 failed, 1 skipped"
    exit 0
}

if ! command -v bazel >/dev/null; then
    echo "bazel is not installed: installing Debian's bazel-bootstrap"
    if command -v apt-get >/dev/null && [ "$(id -u)" = 0 ]; then
        export DEBIAN_FRONTEND=noninteractive
        { apt-get update -qq && apt-get install -y -qq bazel-bootstrap >/dev/null; } ||
            skip "apt-get could not install bazel-bootstrap"
    else
        skip "bazel is missing and apt-get cannot run as root here"
    fi
    command -v bazel >/dev/null || skip "bazel is still not on PATH after the install"
fi
if [ ! -x "$celkit" ]; then
    echo "error: no celkit binary at $celkit: run cargo build (or cargo test), or set CELKIT" >&2
    exit 2
fi

work="$(mktemp -d)"
ws="$work/ws"
# Bazel runs in --batch mode (no server left behind); its output root holds read-only files.
cleanup() {
    chmod -R u+w "$work" 2>/dev/null || true
    rm -rf "$work"
}
trap cleanup EXIT

# The workspace: no external repository, celkit as a checked-in tool.
mkdir -p "$ws/tools/bazel"
: >"$ws/WORKSPACE"
# A celkit.toml celkit refuses (an unknown key): an action that read it would fail, so the build
# passing shows the actions read no config (they pass --no-config).
echo 'not_a_celkit_key = 1' >"$ws/celkit.toml"
cp "$root/tools/bazel/celkit.bzl" "$ws/tools/bazel/"
cp "$celkit" "$ws/tools/bazel/celkit"
echo 'exports_files(["celkit"])' >"$ws/tools/bazel/BUILD"
for pkg in a b; do
    mkdir -p "$ws/$pkg/textures"
    cp "$root/samples/character.gltf" "$root/samples/character.bin" "$ws/$pkg/"
    cp "$root"/samples/textures/{base,ilm,sss}.png "$ws/$pkg/textures/"
    cat >"$ws/$pkg/BUILD" <<'BUILD'
load("//tools/bazel:celkit.bzl", "celkit_bake", "celkit_lint", "celkit_render")

SRCS = ["character.bin"] + glob(["textures/*.png"])

celkit_lint(name = "lint", model = "character.gltf", srcs = SRCS)

celkit_bake(name = "baked", model = "character.gltf", srcs = SRCS)

celkit_render(name = "preview", model = ":baked", image_size = "64x64", ssaa = 1)
BUILD
done
mkdir -p "$ws/a/maps"
cp "$root"/samples/textures/ilm_{spec,shadow,ease,lines}.png "$ws/a/maps/"
cat >>"$ws/a/BUILD" <<'BUILD'

load("//tools/bazel:celkit.bzl", "celkit_pack")

celkit_pack(
    name = "ilm_packed",
    preset = "ggxrd-ilm",
    r = "maps/ilm_spec.png",
    g = "maps/ilm_shadow.png",
    b = "maps/ilm_ease.png",
    a = "maps/ilm_lines.png",
)
BUILD

cd "$ws"
failures=0
check() {
    if eval "$2"; then echo "ok: $1"; else echo "FAILED: $1"; failures=$((failures + 1)); fi
}
# One build; its spawns (the actions Bazel ran, not those it had cached) as mnemonics.
build() {
    bazel --batch --output_user_root="$work/bazel" build //... \
        --execution_log_json_file="$work/exec.json" --noshow_progress 2>"$work/build.log" ||
        { cat "$work/build.log" >&2; return 1; }
    python3 - "$work/exec.json" <<'PY'
import json, sys
text = open(sys.argv[1]).read()
# One JSON object after another.
decoder, at, ran = json.JSONDecoder(), 0, []
while True:
    while at < len(text) and text[at].isspace():
        at += 1
    if at >= len(text):
        break
    spawn, at = decoder.raw_decode(text, at)
    outputs = [o["path"] for o in spawn.get("actualOutputs", spawn.get("listedOutputs", []))]
    ran.append(spawn.get("mnemonic", "?") + " " + " ".join(sorted(str(o) for o in outputs)))
print("\n".join(sorted(ran)))
PY
}

echo "bazel: first build"
first="$(build)"
echo "$first"
bin="$ws/bazel-bin"
check "the first build runs 7 actions" '[ "$(echo "$first" | grep -c Celkit)" = 7 ]'
for out in a/lint.json a/baked.glb a/preview.png a/ilm_packed.png b/lint.json b/baked.glb b/preview.png; do
    check "$out is built" "[ -s '$bin/$out' ]"
done
"$celkit" pack --preset ggxrd-ilm --r a/maps/ilm_spec.png --g a/maps/ilm_shadow.png \
    --b a/maps/ilm_ease.png --a a/maps/ilm_lines.png -o "$work/ilm.png" --no-config 2>/dev/null
check "the packed ilm is what celkit pack writes" "cmp -s '$bin/a/ilm_packed.png' '$work/ilm.png'"
check "the lint report is JSON with no error" "python3 -c 'import json,sys; r=json.load(open(sys.argv[1])); sys.exit(r[0][\"issues\"][\"numErrors\"] != 0)' '$bin/a/lint.json'"
check "a's preview renders the bake with b's textures the same as b's" "cmp -s '$bin/a/preview.png' '$bin/b/preview.png'"

echo "bazel: second build, nothing changed"
second="$(build)"
check "a second build runs no action" '[ -z "$(echo "$second" | grep Celkit)" ]'

echo "bazel: b/textures/sss.png changed"
python3 - b/textures/sss.png <<'PY'
import sys, zlib, struct
# One more tEXt chunk before IEND: other bytes, the same pixels.
path = sys.argv[1]
data = open(path, "rb").read()
body = b"tEXt" + b"Comment\x00changed"
chunk = struct.pack(">I", len(body) - 4) + body + struct.pack(">I", zlib.crc32(body) & 0xFFFFFFFF)
open(path, "wb").write(data[:-12] + chunk + data[-12:])
PY
third="$(build)"
echo "$third"
check "the changed texture runs exactly b's lint, bake and render" \
    '[ "$(echo "$third" | grep Celkit | cut -d" " -f1 | tr "\n" " ")" = "CelkitBake CelkitLint CelkitRender " ] && ! echo "$third" | grep -q "/bin/a/"'

if [ "$failures" = 0 ]; then
    echo "bazel: 1 passed, 0 failed"
else
    echo "bazel: 0 passed, 1 failed ($failures check(s))"
    exit 1
fi

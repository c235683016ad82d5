#!/usr/bin/env bash
# Captures the README's picture of the panel, docs/blender-panel.png: Blender's real UI
# under Xvfb (Mesa software GL), the celkit tab of the sidebar, the seam finding selected.
#
#   apt-get install -y blender python3-numpy xvfb xdotool imagemagick
#   tools/blender/screenshot.sh [CELKIT]      # default target/debug/celkit
set -euo pipefail
here="$(cd "$(dirname "$0")" && pwd)"
root="$(cd "$here/../.." && pwd)"
celkit="$(realpath "${1:-$root/target/debug/celkit}")"
out="$root/docs/blender-panel.png"
display=":97"

work="$(mktemp -d)"
pids=()
cleanup() {
    for pid in "${pids[@]}"; do kill "$pid" 2>/dev/null || true; done
    rm -rf "$work"
}
trap cleanup EXIT

Xvfb "$display" -screen 0 1440x1000x24 >"$work/xvfb.log" 2>&1 &
pids+=("$!")
export DISPLAY="$display"
export BLENDER_USER_CONFIG="$work/config" BLENDER_USER_SCRIPTS="$work/scripts"
blender_zip="$(python3 "$here/build_zip.py" "$work/celkit_blender.zip")"
blender --factory-startup --python "$here/screenshot_scene.py" -- "$celkit" "$blender_zip" "$work/ready" \
    >"$work/blender.log" 2>&1 &
pids+=("$!")

for _ in $(seq 120); do
    [ -s "$work/ready" ] && break
    sleep 0.5
done
[ -s "$work/ready" ] || { cat "$work/blender.log"; echo "Blender did not get ready" >&2; exit 1; }
read -r x y width height <"$work/ready"
active_tab="srgb(48,48,48)" # the active tab's background in the default theme
echo "sidebar: $x $y $width $height"

# Click the celkit tab (the fourth on the sidebar's right edge, after Item, Tool and View)
# until it shows as the active tab: Blender drops input until its first frames are drawn,
# which takes seconds with software GL.
tab_x="$((x + width - 11))" tab_y="$((y + 166))"
for _ in $(seq 20); do
    sleep 1
    xdotool mousemove "$((tab_x - 1))" "$((tab_y - 1))"
    sleep 0.3
    xdotool mousemove "$tab_x" "$tab_y"
    sleep 0.3
    xdotool click 1
    sleep 0.5
    xdotool mousemove 5 500
    sleep 0.5
    import -window root "$work/full.png"
    shade="$(convert "$work/full.png" -format "%[pixel:p{$((tab_x + 5)),$tab_y}]" info:)"
    [ "$shade" = "$active_tab" ] && break
done
[ "$shade" = "$active_tab" ] || { echo "could not switch the sidebar to the celkit tab" >&2; exit 1; }
import -window root "$work/full.png"
# The viewport with its sidebar and the image editor, without the timeline; 64 colours keep
# the file small.
convert "$work/full.png" -crop 1220x905+220+0 +repage -colors 64 -strip "$out"
echo "wrote $out"

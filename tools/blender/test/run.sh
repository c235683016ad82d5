#!/usr/bin/env bash
# Tests the Blender add-on headless in Debian's Blender (3.4 in Debian 12).
#
#   tools/blender/test/run.sh            # uses target/debug/celkit (what `cargo test` builds)
#   CELKIT=path/to/celkit tools/blender/test/run.sh
#
# Installs Blender and numpy (which its glTF exporter needs) with apt-get when they are
# missing. Where Blender cannot be installed it says so loudly and exits 0; that is the
# only case that exits 0 without the test having passed.
set -euo pipefail
here="$(cd "$(dirname "$0")" && pwd)"
root="$(cd "$here/../../.." && pwd)"
celkit="${CELKIT:-$root/target/debug/celkit}"

skip() {
    echo "=================================================================="
    echo "SKIPPED: the Blender add-on test did not run: $1"
    echo "Install Blender 3.4+ with numpy (apt-get install -y blender python3-numpy)."
    echo "=================================================================="
    echo "blender: 0 passed, 0 failed, 1 skipped"
    exit 0
}

install_packages() {
    command -v apt-get >/dev/null || return 1
    [ "$(id -u)" = 0 ] || return 1
    export DEBIAN_FRONTEND=noninteractive
    apt-get update -qq && apt-get install -y -qq "$@" >/dev/null
}

if ! command -v blender >/dev/null; then
    echo "blender is not installed: installing Debian's blender and python3-numpy"
    install_packages blender python3-numpy || skip "apt-get could not install blender"
    command -v blender >/dev/null || skip "blender is still not on PATH after the install"
elif command -v dpkg >/dev/null && dpkg -s blender >/dev/null 2>&1 && ! dpkg -s python3-numpy >/dev/null 2>&1; then
    echo "Debian's blender without python3-numpy: installing it for the glTF exporter"
    install_packages python3-numpy || skip "apt-get could not install python3-numpy"
fi

if [ ! -x "$celkit" ]; then
    echo "error: no celkit binary at $celkit: run cargo build (or cargo test), or set CELKIT" >&2
    exit 2
fi

work="$(mktemp -d)"
trap 'rm -rf "$work"' EXIT
# Blender's user folders in the temporary folder: installing the add-on touches nothing of the user's.
export BLENDER_USER_CONFIG="$work/config" BLENDER_USER_SCRIPTS="$work/scripts"
export BLENDER_USER_DATAFILES="$work/datafiles"
set +e
blender -b --factory-startup --python-exit-code 1 \
    --python "$here/test_addon.py" -- "$celkit" "$work" 2>&1 |
    grep -v -e '^$' -e 'Draco mesh compression is not available' -e '| INFO: ' \
        -e '^Blender quit$' -e 'celkit_blender not disabled'
status="${PIPESTATUS[0]}"
set -e
exit "$status"

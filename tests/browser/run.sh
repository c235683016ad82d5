#!/usr/bin/env bash
# Opens the `celkit report` page of the seeded-mistake sample in headless
# Chromium and checks it as a person would see it (tests/browser/report_page.mjs).
#
#   tests/browser/run.sh                 # uses target/debug/celkit (what `cargo test` builds)
#   CELKIT=path/to/celkit tests/browser/run.sh
#   SCREENSHOTS=DIR tests/browser/run.sh # keeps the desktop and phone screenshots in DIR
#
# Installs Debian's chromium with apt-get and playwright-core (the driver, no
# browser download) with npm into target/browser-test when they are missing.
# Where either cannot be had it says so loudly and exits 0; that is the only
# case that exits 0 without the test having passed.
set -euo pipefail
here="$(cd "$(dirname "$0")" && pwd)"
root="$(cd "$here/../.." && pwd)"
celkit="${CELKIT:-$root/target/debug/celkit}"
driver="$root/target/browser-test"

skip() {
    echo "=================================================================="
    echo "SKIPPED: the report page was not opened in a browser: $1"
    echo "Install Debian's chromium (apt-get install -y chromium) and Node with npm."
    echo "=================================================================="
    echo "browser: 0 passed, 0 failed, 1 skipped"
    exit 0
}

if [ ! -x /usr/bin/chromium ] && [ -z "${CHROMIUM:-}" ]; then
    echo "chromium is not installed: installing Debian's chromium"
    command -v apt-get >/dev/null || skip "no apt-get to install chromium"
    [ "$(id -u)" = 0 ] || skip "not root: cannot install chromium"
    export DEBIAN_FRONTEND=noninteractive
    { apt-get update -qq && apt-get install -y -qq chromium >/dev/null; } ||
        skip "apt-get could not install chromium"
    [ -x /usr/bin/chromium ] || skip "chromium is still missing after the install"
fi
command -v node >/dev/null || skip "no node"
if [ ! -d "$driver/node_modules/playwright-core" ]; then
    echo "installing playwright-core into $driver"
    command -v npm >/dev/null || skip "no npm to install playwright-core"
    mkdir -p "$driver"
    npm install --prefix "$driver" --no-audit --no-fund --silent playwright-core@1 >/dev/null ||
        skip "npm could not install playwright-core"
fi
if [ ! -x "$celkit" ]; then
    echo "error: no celkit binary at $celkit: run cargo build (or cargo test), or set CELKIT" >&2
    exit 2
fi

work="$(mktemp -d)"
trap 'rm -rf "$work"' EXIT
shots="${SCREENSHOTS:-$work}"
mkdir -p "$shots"
set +e
"$celkit" report "$root/samples/character_mistakes.gltf" -o "$work/mistakes.html"
status=$?
set -e
# Exit 1: the sample has errors, as it should; anything else is a failure to run.
if [ "$status" != 1 ]; then
    echo "error: celkit report exited $status on the mistakes sample" >&2
    exit 1
fi
cp "$here/report_page.mjs" "$driver/report_page.mjs"
node "$driver/report_page.mjs" "$work/mistakes.html" "$root/samples/README.md" "$shots"

#!/usr/bin/env bash
# Installs Debian's ninja-build with apt-get when `ninja` is missing, for the
# `ninja::` integration tests (tests/ninja.rs). Where it cannot be installed
# it says so loudly and exits 0: the tests then skip loudly too (and fail
# under CI, which must have ninja).
set -euo pipefail
if command -v ninja >/dev/null; then
    echo "ninja $(ninja --version) is installed"
    exit 0
fi
echo "ninja is not installed: installing Debian's ninja-build"
if command -v apt-get >/dev/null && [ "$(id -u)" = 0 ]; then
    export DEBIAN_FRONTEND=noninteractive
    if apt-get update -qq && apt-get install -y -qq ninja-build >/dev/null; then
        echo "ninja $(ninja --version) installed"
        exit 0
    fi
fi
echo "=================================================================="
echo "WARNING: ninja could not be installed (apt-get install -y ninja-build):"
echo "the ninja tests will say SKIPPED, or fail under CI."
echo "=================================================================="

#!/usr/bin/env bash
# Installs the FMU's build tools (zig and cargo-zigbuild, pinned in fmu-build/requirements.txt)
# into a git-ignored, project-local venv: ${CARGO_TARGET_DIR:-target}/tools/venv/. Both come from
# PyPI as binary wheels (no compilation, ~10 s cold). fmu-build finds them there and links the
# FMU binaries against the glibc 2.17 baseline. Idempotent: a second run only checks the pins.
# Called by scripts/build-fmus.sh (the main job and scripts/test.sh) before fmu-build runs.
set -euo pipefail
cd "$(dirname "$0")/.."
venv="${CARGO_TARGET_DIR:-target}/tools/venv"
if ! command -v python3 >/dev/null 2>&1; then
    echo "scripts/build-tools.sh: python3 not found: apt-get install python3 python3-venv" >&2
    exit 1
fi
if [ ! -x "$venv/bin/python" ]; then
    mkdir -p "$(dirname "$venv")"
    python3 -m venv "$venv" || {
        echo "scripts/build-tools.sh: python3 -m venv failed: apt-get install python3-venv" >&2
        exit 1
    }
fi
"$venv/bin/python" -m pip install --quiet --disable-pip-version-check -r fmu-build/requirements.txt
echo "scripts/build-tools.sh: $("$venv/bin/cargo-zigbuild" --version), zig $("$venv/bin/python" -m ziglang version) in $venv"

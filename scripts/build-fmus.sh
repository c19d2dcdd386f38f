#!/usr/bin/env bash
# Builds the FMUs and the station .ssp (target/fmu/, target/systems/) the way the main job does:
# installs the pinned build tools (zig, cargo-zigbuild: binary wheels into target/tools/venv/,
# ~10 s the first time), builds fmu-build and paper_day with cargo zigbuild for the FMUs' own
# target (release, x86_64-unknown-linux-gnu.2.17, the same zig) into
# target/x86_64-unknown-linux-gnu/release/, so that every dependency they share with the FMU
# cdylibs is compiled once (docs/performance.md, "Main job time"), then runs fmu-build, which
# links the FMU binaries against the glibc 2.17 baseline and checks it. Extra arguments go to
# fmu-build. Called by scripts/paper-day.sh (the main job) and scripts/test.sh (every test).
set -euo pipefail
cd "$(dirname "$0")/.."
bash scripts/build-tools.sh
target="${CARGO_TARGET_DIR:-target}"
venv="$target/tools/venv"
# The same zig as fmu-build finds (an absolute path, as fmu-build has it from cargo metadata).
zig="$(cd "$venv" && pwd)/$(cd "$venv" && echo lib/python3*/site-packages/ziglang/zig)"
CARGO_ZIGBUILD_ZIG_PATH="$zig" "$venv/bin/cargo-zigbuild" zigbuild --release \
    --target x86_64-unknown-linux-gnu.2.17 -p fmu-build -p paper-day
"$target/x86_64-unknown-linux-gnu/release/fmu-build" "$@"

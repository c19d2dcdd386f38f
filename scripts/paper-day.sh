#!/usr/bin/env bash
# The main job: build the FMU, then run the paper's day through it (the `paper_day` binary of
# the workspace crate paper-day/): prints the SPEC §8 figure table, writes out/paper_day.csv and
# the Figs. 7-11 plots to out/. The cargo build below builds normal dependencies only (no
# dev-dependencies: no criterion, proptest, assert_cmd…).
set -euo pipefail
cd "$(dirname "$0")/.."
# zig + cargo-zigbuild, pinned binary wheels into target/tools/venv/ (~10 s the first time):
# the FMU binaries are linked against the glibc 2.17 baseline (fmu-build checks it).
bash scripts/build-tools.sh
target="${CARGO_TARGET_DIR:-target}"
venv="$target/tools/venv"
# fmu-build and paper_day are built the way fmu-build builds the FMU cdylibs (cargo zigbuild,
# release, --target x86_64-unknown-linux-gnu.2.17, the same zig), into the same directory
# target/x86_64-unknown-linux-gnu/release/: the dependencies they share with the FMUs are then
# compiled once for both builds, not once for the host and again for the FMU's target
# (docs/performance.md, "Main job time").
# The same zig as fmu-build finds (an absolute path, as fmu-build has it from cargo metadata).
zig="$(cd "$venv" && pwd)/$(cd "$venv" && echo lib/python3*/site-packages/ziglang/zig)"
CARGO_ZIGBUILD_ZIG_PATH="$zig" "$venv/bin/cargo-zigbuild" zigbuild --release \
    --target x86_64-unknown-linux-gnu.2.17 -p fmu-build -p paper-day
bin="$target/x86_64-unknown-linux-gnu/release"
"$bin/fmu-build"
"$bin/paper_day" "$target/fmu/OmegaCable.fmu" out

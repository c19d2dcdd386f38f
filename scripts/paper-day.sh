#!/usr/bin/env bash
# The main job: build the FMU, then run the paper's day through it (the `paper_day` binary of
# the workspace crate paper-day/): prints the SPEC §8 figure table, writes out/paper_day.csv and
# the Figs. 7-11 plots to out/. Both cargo commands build normal dependencies only (no
# dev-dependencies: no criterion, proptest, assert_cmd…).
set -euo pipefail
cd "$(dirname "$0")/.."
# zig + cargo-zigbuild, pinned binary wheels into target/tools/venv/ (~10 s the first time):
# the FMU binaries are linked against the glibc 2.17 baseline (fmu-build checks it).
bash scripts/build-tools.sh
cargo run --release -p fmu-build
cargo run --release -p paper-day -- "${CARGO_TARGET_DIR:-target}/fmu/OmegaCable.fmu" out

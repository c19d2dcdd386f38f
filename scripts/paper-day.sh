#!/usr/bin/env bash
# The main job: build the FMU, then run the paper's day through it (the `paper_day` binary of
# the workspace crate paper-day/): prints the SPEC §8 figure table, writes out/paper_day.csv and
# the Figs. 7-11 plots to out/. Both commands build normal dependencies only (no
# dev-dependencies: no criterion, proptest, assert_cmd…).
set -euo pipefail
cd "$(dirname "$0")/.."
cargo run --release -p fmu-build
cargo run --release -p paper-day -- "${CARGO_TARGET_DIR:-target}/fmu/OmegaCable.fmu" out

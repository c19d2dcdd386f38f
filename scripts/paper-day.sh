#!/usr/bin/env bash
# The main job: build the FMUs (scripts/build-fmus.sh: the pinned zig tools, fmu-build and
# paper_day compiled once for the FMUs' glibc-2.17 target, the FMUs and the .ssp), then run the
# paper's day through the FMU (the `paper_day` binary of the workspace crate paper-day/):
# prints the SPEC §8 figure table, writes out/paper_day.csv and the Figs. 7-11 plots to out/.
# Normal dependencies only (no dev-dependencies: no criterion, proptest, assert_cmd…).
set -euo pipefail
cd "$(dirname "$0")/.."
bash scripts/build-fmus.sh
target="${CARGO_TARGET_DIR:-target}"
"$target/x86_64-unknown-linux-gnu/release/paper_day" "$target/fmu/OmegaCable.fmu" out

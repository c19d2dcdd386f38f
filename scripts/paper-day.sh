#!/usr/bin/env bash
# The main job: build the FMU, then run the paper's day through it (examples/paper_day.rs):
# prints the SPEC §8 figure table, writes out/paper_day.csv and the Figs. 7-11 plots to out/.
set -euo pipefail
cd "$(dirname "$0")/.."
cargo run --release -p fmu-build
cargo run --release --example paper_day -- "${CARGO_TARGET_DIR:-target}/fmu/OmegaCable.fmu" out

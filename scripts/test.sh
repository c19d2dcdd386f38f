#!/usr/bin/env bash
# THE one test command: builds the FMU, runs every Rust test (incl. the libloading harness and
# the valgrind cycle test), builds the omega_cable wheel with maturin, the Python tests (fmpy,
# the package, Dask LocalCluster of 2 workers, the libcosim and Ecos engines) and the examples,
# and the FMI fuzz script if present.
# Prints "N passed, N failed" and exits non-zero on any failure. Missing tools fail with
# instructions (nothing is skipped).
set -uo pipefail
cd "$(dirname "$0")/.."
t_start=$(date +%s)
passed=0
failed=0
failures=()

step() {
    local name=$1
    shift
    local t0
    t0=$(date +%s)
    echo "=== [$name] $*"
    if "$@"; then
        passed=$((passed + 1))
        echo "=== [$name] PASS ($(($(date +%s) - t0)) s)"
    else
        failed=$((failed + 1))
        failures+=("$name")
        echo "=== [$name] FAIL ($(($(date +%s) - t0)) s)"
    fi
}

need() {
    if ! command -v "$1" >/dev/null 2>&1; then
        echo "scripts/test.sh: $1 not found: $2" >&2
        return 1
    fi
}

python_env() {
    need python3 "apt-get install python3 python3-venv" || return 1
    if [ ! -x .venv/bin/python ]; then
        python3 -m venv .venv || {
            echo "scripts/test.sh: python3 -m venv failed: apt-get install python3-venv" >&2
            return 1
        }
    fi
    .venv/bin/python -m pip install --quiet --disable-pip-version-check -r python/requirements.txt ||
        return 1
    # ecospy's wheel ships its `ecos` CLI and `proxyfmu` (out-of-process FMUs) without the
    # execute bit (docs/engines.md); libtbb.so.12 comes from the tbb wheel in .venv/lib.
    local ecos_bin
    ecos_bin=$(.venv/bin/python -c 'import importlib.util as u, pathlib as p; print(p.Path(u.find_spec("ecospy").origin).parent / "binaries")') ||
        return 1
    chmod +x "$ecos_bin/ecos" "$ecos_bin/proxyfmu"
}

# The omega_cable wheel (crates/omega-cable-py, PyO3 abi3) built by maturin from the pinned
# requirements and installed into .venv/ (release profile: the tests compare it with the CLI
# bit for bit and time nothing). Only crates.io is needed (cargo), no other download. Its own
# cargo target directory: omega-cable with the `cli` feature and the FMU's omega-cable without
# it write the same unhashed cdylib file, so in one target directory each build would
# invalidate the other and fmu-build would recompile the crate on every run.
# manylinux2014 like the FMUs: linked by zig (the pinned ziglang of scripts/build-tools.sh)
# against glibc 2.17 (maturin --zig --compatibility manylinux2014; python/tests/test_wheel.py
# checks the extension module with fmu-build's ELF reader). Package data: every FMU and SSP
# fmu-build wrote, copied into python/omega_cable/data/ (git-ignored). The sdist comes first and
# the wheel is built from it alone: unpacked outside the source tree, cargo offline (crates from
# the local registry cache), the dependencies' release builds reused from the same target dir.
python_wheel() {
    local target="${CARGO_TARGET_DIR:-target}"
    local wheels="$target/wheels"
    local data=crates/omega-cable-py/python/omega_cable/data
    local zig
    zig=$("$target/tools/venv/bin/python" -c \
        'import os, ziglang; print(os.path.join(os.path.dirname(ziglang.__file__), "zig"))') || {
        echo "scripts/test.sh: zig not found in $target/tools/venv: run bash scripts/build-tools.sh" >&2
        return 1
    }
    rm -rf "$data" && mkdir -p "$data/fmi2" "$data/fmi3" "$data/ssp" || return 1
    cp "$target"/fmu/*.fmu "$data/fmi2/" && cp "$target"/fmu/fmi3/*.fmu "$data/fmi3/" &&
        cp "$target"/systems/*.ssp "$data/ssp/" || {
        echo "scripts/test.sh: no FMUs/SSP in $target: run cargo run --release -p fmu-build" >&2
        return 1
    }
    rm -f "$wheels"/omega_cable-*.whl "$wheels"/omega_cable-*.tar.gz
    .venv/bin/maturin sdist --manifest-path crates/omega-cable-py/Cargo.toml --out "$wheels" \
        >/dev/null || return 1
    # outside the repository: maturin drops git-ignored files (all of target/) from a build
    local build here=$PWD abs_target
    abs_target=$(cd "$target" && pwd) || return 1
    build=$(mktemp -d) || return 1
    # touched: the sdist's fixed 2006 mtimes would let cargo reuse the crates compiled from the
    # source tree; the workspace crates are compiled again from the sdist's sources (≈ 2 min), the
    # crates.io dependencies are reused.
    tar -xzf "$wheels"/omega_cable-*.tar.gz -C "$build" && find "$build" -exec touch {} + &&
        (cd "$build"/omega_cable-* && CARGO_NET_OFFLINE=true CARGO_ZIGBUILD_ZIG_PATH="$zig" \
            CARGO_TARGET_DIR="$abs_target/python-wheel" \
            "$here/.venv/bin/maturin" build --release --quiet --zig --compatibility manylinux2014 \
            --interpreter "$here/.venv/bin/python" --out "$abs_target/wheels")
    local built=$?
    rm -rf "$build"
    [ "$built" -eq 0 ] || return 1
    .venv/bin/python -m pip install --quiet --disable-pip-version-check --force-reinstall --no-deps \
        "$wheels"/omega_cable-*.whl
}

rm -f "${CARGO_TARGET_DIR:-target}/valgrind-summary.txt" "${CARGO_TARGET_DIR:-target}/valgrind-summary-fmi3.txt"
step tools need valgrind "apt-get install valgrind"
# zig + cargo-zigbuild (pinned wheels, target/tools/venv/): fmu-build links the FMU binaries
# against the glibc 2.17 baseline with them.
step build-tools bash scripts/build-tools.sh
# The FMUs and the .ssp, built as the main job builds them (fmu-build and paper_day for the
# FMUs' own target, so no dependency is compiled a second time for the host).
step fmu-build bash scripts/build-fmus.sh
step cargo-test cargo test --workspace
step python-env python_env
step python-wheel python_wheel
step pytest .venv/bin/python -m pytest python/tests -q
step cosim_master cargo run --quiet --example cosim_master
# The main job, exactly as the README gives it (release: it also sweeps the 1° grid for the
# lightest feasible layout; the FMU built above is reused).
step paper-day.sh bash scripts/paper-day.sh
if [ -f scripts/fuzz.sh ]; then
    step fuzz bash scripts/fuzz.sh "${FUZZ_SECONDS:-30}"
else
    echo "=== [fuzz] scripts/fuzz.sh not provided (yet) by the FMI layer"
fi

echo
summary="${CARGO_TARGET_DIR:-target}/valgrind-summary.txt"
if [ -f "$summary" ]; then
    echo "scripts/test.sh: valgrind summary (tests/fmu_valgrind.rs, examples/cycles.rs):"
    cat "$summary"
fi
if [ -f "${summary%.txt}-fmi3.txt" ]; then
    echo "scripts/test.sh: valgrind summary of the FMI 3.0 archive (examples/cycles3.rs):"
    cat "${summary%.txt}-fmi3.txt"
fi
echo "scripts/test.sh: wall time $(($(date +%s) - t_start)) s"
if [ "$failed" -gt 0 ]; then
    echo "scripts/test.sh: failed steps: ${failures[*]}"
fi
echo "$passed passed, $failed failed"
[ "$failed" -eq 0 ]

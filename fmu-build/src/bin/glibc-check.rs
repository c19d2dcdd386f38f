//! `cargo run --release -p fmu-build --bin glibc-check -- <shared library>…`: the FMUs' glibc
//! baseline check on any x86_64 ELF file, e.g. the `omega_cable` wheel's extension module
//! (python/tests/test_wheel.py). The same reader and rule as `fmu-build` (`elf.rs`: the
//! `GLIBC_x.y` versions in `.gnu.version_r`, none above the 2.17 baseline, no `GLIBC_PRIVATE`).
//! Prints the highest version each file needs; exits 1 naming every version above the baseline.

use std::process::ExitCode;

#[allow(dead_code)] // only the baseline check is used here
#[path = "../elf.rs"]
mod elf;

fn main() -> ExitCode {
    let files: Vec<String> = std::env::args().skip(1).collect();
    if files.is_empty() {
        eprintln!("usage: glibc-check <shared library>...");
        return ExitCode::from(2);
    }
    let mut ok = true;
    for file in &files {
        let verdict = std::fs::read(file)
            .map_err(|e| format!("cannot read: {e}"))
            .and_then(|bytes| elf::version_needs(&bytes).map_err(|e| e.to_string()))
            .and_then(|needs| {
                elf::check_glibc_baseline(&needs, elf::GLIBC_BASELINE).map_err(|e| e.to_string())
            });
        match verdict {
            Ok(max) => println!(
                "glibc-check: {file}: highest GLIBC symbol version required: {} (baseline GLIBC_{})",
                max.map_or_else(|| "none".to_string(), |(_, name)| name),
                elf::GLIBC_BASELINE
            ),
            Err(e) => {
                ok = false;
                eprintln!("glibc-check: {file}: {e}");
            }
        }
    }
    if ok {
        ExitCode::SUCCESS
    } else {
        ExitCode::FAILURE
    }
}

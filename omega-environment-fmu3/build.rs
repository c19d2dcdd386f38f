//! Build script of the FMI 3.0 OmegaEnvironment cdylib (same link argument as `omega-cable-fmu`, for
//! `binaries/x86_64-linux/<modelIdentifier>.so` of `target/fmu/fmi3/OmegaEnvironment.fmu`).
//!
//! `-z nodelete` (DF_1_NODELETE): `dlclose` never unmaps the library. A Rust cdylib registers
//! thread-local destructors (std's TLS keys, e.g. the thread-info and output-capture slots) with
//! the C runtime; an importer that unloads the FMU with `dlclose` while a thread that called into
//! it is still alive would otherwise leave those destructors pointing into unmapped code, and the
//! thread crashes when it exits. With the flag, unloading is a no-op for the mapping (the
//! library's memory stays until the process exits; a reload gets the same mapping). Checked by
//! `python/tests/test_package_fmu.py` (readelf -d shows `FLAGS_1 ... NODELETE`; load, step, free
//! and dlclose cycles in threads that then exit).
fn main() {
    println!("cargo:rerun-if-changed=build.rs");
    if std::env::var("CARGO_CFG_TARGET_OS").as_deref() == Ok("linux") {
        println!("cargo:rustc-cdylib-link-arg=-Wl,-z,nodelete");
    }
}

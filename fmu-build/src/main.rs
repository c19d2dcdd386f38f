//! `cargo run --release -p fmu-build`: builds the FMU cdylibs and writes the FMI 2.0 archives
//! `target/fmu/{OmegaCable,OmegaEnvironment}.fmu`, their FMI 3.0 twins in `target/fmu/fmi3/`
//! and the station `target/systems/OmegaStation.ssp`.
//!
//! Steps (each one fails loudly, telling what to do):
//! 1. `cargo zigbuild --release --target x86_64-unknown-linux-gnu.2.17 --lib -p omega-cable-fmu
//!    -p omega-environment-fmu -p omega-cable-fmu3 -p omega-environment-fmu3
//!    --no-default-features` (xtask pattern; zig links against the glibc 2.17 baseline, see
//!    [`zigbuild`]; without the default `cli` feature the FMUs link only the physics and FMI
//!    dependencies) → `target/x86_64-unknown-linux-gnu/release/libomega_*_fmu{,3}.so`. The
//!    tools come from `scripts/build-tools.sh`.
//! 2. `modelDescription.xml` = [`omega_cable::fmi::model_description::render_of`]; it must equal
//!    the checked-in copy in `modelDescription/` byte for byte (run with
//!    `--update-model-description` to accept a change) and carry the binary's GUID and
//!    `modelIdentifier`.
//! 3. Binary checks ([`binary`]): exported dynamic symbols are exactly FMI 2 functions (all 25
//!    common + 9 co-simulation + 10 Model Exchange required: the XML declares both interfaces;
//!    nothing else, no test-only symbol), the binary was built without the cargo feature
//!    `test-hooks` (its marker text is absent), `NEEDED` only glibc/libgcc_s, `fmi2Instantiate`
//!    accepts the XML's GUID and rejects another, no `GLIBC_x.y` symbol version above the 2.17
//!    baseline needed (`.gnu.version_r` read by [`elf`]; the highest one is reported).
//! 4. `documentation/index.html` (model, conventions, variables generated from the XML),
//!    `documentation/licenses/license.txt` (every crate linked into the binary with its licence
//!    texts, deduplicated: [`licenses`]).
//! 5. ZIP (deflate, forward slashes, no prefix, no symlinks, no ZIP64), then re-read and lint it
//!    ([`archive`]).
//! 6. The SSP: `SystemStructure.ssd` derived from the two archives' `modelDescription.xml`, the
//!    reaction mode's `.ssv`, and both FMUs ([`ssp`]).
//!
//! Options: `--update-model-description` (write render() to the checked-in file first),
//! `--skip-build` (package the existing `target/x86_64-unknown-linux-gnu/release/libomega_*_fmu.so`).
//!
//! The FMI 3.0 archives `target/fmu/fmi3/{OmegaCable,OmegaEnvironment}.fmu` (cdylibs
//! `omega-cable-fmu3`, `omega-environment-fmu3`, XML checked against
//! `modelDescription/fmi3/<id>.xml`, exports exactly the 75 `fmi3*` functions) are packaged by
//! the [`fmi3`] module.
//!
//! Modules, one concern each: [`zigbuild`] (the tools and step 1), [`fmi2`] and [`fmi3`] (one
//! archive each: XML check, documentation, entries), [`binary`] (step 3; [`elf`] reads the
//! symbol versions), [`licenses`], [`archive`] (ZIP writer and lint), [`ssp`] (the station's
//! SSD and SSV, derived from the FMUs' own variable tables), [`paths`] (`cargo metadata`).

use std::process::ExitCode;

use quick_xml::escape::escape;

mod archive;
mod binary;
mod elf;
mod fmi2;
mod fmi3;
mod licenses;
mod paths;
mod ssp;
mod zigbuild;

type Error = Box<dyn std::error::Error>;

fn main() -> ExitCode {
    match run() {
        Ok(()) => ExitCode::SUCCESS,
        Err(err) => {
            eprintln!("fmu-build: error: {err}");
            ExitCode::FAILURE
        }
    }
}

fn run() -> Result<(), Error> {
    let args: Vec<String> = std::env::args().skip(1).collect();
    let update = args.iter().any(|a| a == "--update-model-description");
    let skip_build = args.iter().any(|a| a == "--skip-build");
    if let Some(bad) = args
        .iter()
        .find(|a| !matches!(a.as_str(), "--update-model-description" | "--skip-build"))
    {
        return Err(format!(
            "unknown argument {bad:?} (expected --update-model-description or --skip-build)"
        )
        .into());
    }
    let metadata = paths::cargo_metadata()?;
    let paths = paths::Paths::from_metadata(&metadata)?;
    if !skip_build {
        zigbuild::build_cdylibs(&paths.root, &paths.target)?;
    }
    let mut cdylibs = fmi2::cdylibs();
    cdylibs.extend(fmi3::cdylibs());
    let licenses = licenses::collect(&paths.root, &metadata, &cdylibs)?;
    for t in fmi2::fmu_targets() {
        fmi2::package(&paths, &t, update, &licenses[t.package])?;
    }
    fmi3::package_all(&paths.root, &paths.target, update, &licenses)?;
    ssp::write_station_ssp(&paths)?;
    Ok(())
}

/// XML-escaped text (attribute values and element content).
fn esc(s: &str) -> String {
    escape(s).into_owned()
}

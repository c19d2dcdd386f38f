//! Checks of a built FMU binary: its exported dynamic symbols (exactly the FMI 2 functions),
//! no test-hooks marker, `NEEDED` only glibc and libgcc_s, no `GLIBC_x.y` symbol version above
//! the 2.17 baseline ([`crate::elf`]), and `fmi2Instantiate` accepting the XML's GUID only.

use std::collections::BTreeSet;
use std::path::Path;
use std::process::Command;

use fmi_importer::functions::{COMMON_FUNCTIONS, CS_FUNCTIONS, ME_FUNCTIONS};
use omega_cable::fmi::abi::TEST_HOOKS_MARKER;

use crate::{Error, elf};

/// Shared libraries the FMU may depend on: glibc's own libraries and libgcc_s.
const ALLOWED_NEEDED: [&str; 7] = [
    "libc.so.6",
    "libm.so.6",
    "libgcc_s.so.1",
    "ld-linux-x86-64.so.2",
    "libpthread.so.0",
    "libdl.so.2",
    "librt.so.1",
];

/// What the binary checks found.
pub struct BinaryReport {
    pub exported: Vec<String>,
    pub me_stubs_missing: Vec<String>,
    pub needed: Vec<String>,
    pub max_glibc: String,
}

impl BinaryReport {
    pub fn summary(&self) -> String {
        format!(
            "fmu-build: binary exports {} dynamic symbols, all fmi2* ({} Model Exchange functions missing{})\n\
             fmu-build: NEEDED {}\nfmu-build: highest GLIBC symbol version required: {} (baseline GLIBC_{})\n",
            self.exported.len(),
            self.me_stubs_missing.len(),
            if self.me_stubs_missing.is_empty() {
                String::new()
            } else {
                format!(": {}", self.me_stubs_missing.join(", "))
            },
            self.needed.join(", "),
            self.max_glibc,
            elf::GLIBC_BASELINE
        )
    }
}

pub fn tool_output(tool: &str, args: &[&str], file: &Path) -> Result<String, Error> {
    let out = Command::new(tool)
        .args(args)
        .arg(file)
        .output()
        .map_err(|e| {
            format!("cannot run {tool} ({e}); install binutils: `apt-get install binutils`")
        })?;
    if !out.status.success() {
        return Err(format!(
            "{tool} {args:?} failed: {}",
            String::from_utf8_lossy(&out.stderr)
        )
        .into());
    }
    Ok(String::from_utf8_lossy(&out.stdout).into_owned())
}

/// The FMI 2.0 binary checks of one cdylib; `guid` is its XML's.
pub fn check_binary(so_path: &Path, guid: &str) -> Result<BinaryReport, Error> {
    // Exported symbols.
    let defined = tool_output("nm", &["-D", "--defined-only", "--format=posix"], so_path)?;
    let exported: Vec<String> = defined
        .lines()
        .filter_map(|l| l.split_whitespace().next())
        .map(|s| s.split('@').next().unwrap_or(s).to_string())
        .collect();
    check_exports(&exported)?;
    let set: BTreeSet<&str> = exported.iter().map(String::as_str).collect();
    let me_stubs_missing = ME_FUNCTIONS
        .iter()
        .filter(|f| !set.contains(**f))
        .map(|f| f.to_string())
        .collect();
    let bytes = std::fs::read(so_path)
        .map_err(|e| format!("binary: cannot read {}: {e}", so_path.display()))?;
    check_no_test_hooks(&bytes)?;

    let (needed, max_glibc) = dependencies_and_glibc(so_path)?;

    // The binary accepts the XML's GUID (and rejects another one): ties binary and XML (Z7).
    instantiate_smoke_test(so_path, guid)?;
    Ok(BinaryReport {
        exported,
        me_stubs_missing,
        needed,
        max_glibc,
    })
}

/// The binary's `NEEDED` libraries (only glibc's and libgcc_s allowed) and the highest
/// `GLIBC_x.y` version it needs (`.gnu.version_r`, [`elf`]), refused above the baseline.
pub fn dependencies_and_glibc(so_path: &Path) -> Result<(Vec<String>, String), Error> {
    // Dynamic dependencies.
    let dynamic = tool_output("readelf", &["-d", "-W"], so_path)?;
    let needed: Vec<String> = dynamic
        .lines()
        .filter(|l| l.contains("(NEEDED)"))
        .filter_map(|l| l.split('[').nth(1).and_then(|s| s.split(']').next()))
        .map(str::to_string)
        .collect();
    let extra: Vec<&String> = needed
        .iter()
        .filter(|n| !ALLOWED_NEEDED.contains(&n.as_str()))
        .collect();
    if !extra.is_empty() {
        return Err(format!(
            "binary: depends on {extra:?}; expected only glibc and libgcc_s ({ALLOWED_NEEDED:?})"
        )
        .into());
    }

    // Symbol versions needed from glibc (.gnu.version_r): none above the baseline.
    let bytes = std::fs::read(so_path)
        .map_err(|e| format!("binary: cannot read {}: {e}", so_path.display()))?;
    let needs = elf::version_needs(&bytes).map_err(|e| format!("binary: {e}"))?;
    let max_glibc = elf::check_glibc_baseline(&needs, elf::GLIBC_BASELINE)
        .map_err(|e| format!("binary {}: {e}", so_path.display()))?
        .map_or_else(|| "none".to_string(), |(_, name)| name);
    Ok((needed, max_glibc))
}

/// Words that mark Rust-only test code; no exported symbol may contain one.
const TEST_ONLY_WORDS: [&str; 3] = ["testing", "test_hook", "test-hook"];

/// The exported dynamic symbols must be exactly FMI 2 functions: all 25 common + 9
/// co-simulation + 10 Model Exchange ones (both interfaces are declared), nothing else (in
/// particular no test-only symbol).
fn check_exports(exported: &[String]) -> Result<(), Error> {
    let test_only: Vec<&String> = exported
        .iter()
        .filter(|s| {
            let lower = s.to_ascii_lowercase();
            TEST_ONLY_WORDS.iter().any(|w| lower.contains(w))
        })
        .collect();
    if !test_only.is_empty() {
        return Err(
            format!("binary: exports test-only symbols {test_only:?}; expected none").into(),
        );
    }
    let known: BTreeSet<&str> = fmi_importer::functions::all().collect();
    let unexpected: Vec<&String> = exported
        .iter()
        .filter(|s| !known.contains(s.as_str()))
        .collect();
    if !unexpected.is_empty() {
        return Err(format!(
            "binary: exports symbols that are not FMI 2.0 functions (expected only the {} names of fmi2Functions.h): {unexpected:?}",
            known.len()
        )
        .into());
    }
    let set: BTreeSet<&str> = exported.iter().map(String::as_str).collect();
    let missing: Vec<&str> = COMMON_FUNCTIONS
        .iter()
        .chain(CS_FUNCTIONS.iter())
        .chain(ME_FUNCTIONS.iter())
        .copied()
        .filter(|f| !set.contains(f))
        .collect();
    if !missing.is_empty() {
        return Err(format!(
            "binary: expected all 25 common + 9 co-simulation + 10 Model Exchange FMI 2 functions but {} are missing: {missing:?}",
            missing.len()
        )
        .into());
    }
    Ok(())
}

/// The binary must be built without the cargo feature `test-hooks` of omega-cable: its
/// marker text must not occur in the file.
pub fn check_no_test_hooks(binary: &[u8]) -> Result<(), Error> {
    let marker = TEST_HOOKS_MARKER.as_bytes();
    if binary.windows(marker.len()).any(|w| w == marker) {
        return Err(format!(
            "binary: built with the cargo feature test-hooks (contains {TEST_HOOKS_MARKER:?}); \
             expected a build without it: `cargo build --release --lib -p omega-cable --no-default-features`"
        )
        .into());
    }
    Ok(())
}

/// Load the built binary and call fmi2Instantiate (co-simulation) with the GUID of render()
/// (must succeed) and with a different GUID (must return NULL).
fn instantiate_smoke_test(so_path: &Path, guid: &str) -> Result<(), Error> {
    let binary = fmi_importer::Binary::load(so_path).map_err(|e| format!("binary: {e}"))?;
    let accepts = |g: &str| binary.instantiate("fmu-build", g, "file:///tmp", false, false);
    if let Err(e) = accepts(guid) {
        return Err(format!(
            "binary: fmi2Instantiate rejected the GUID {} of render(); were binary and XML built from the same sources? ({e})",
            guid
        )
        .into());
    }
    if accepts("{00000000-0000-0000-0000-000000000000}").is_ok() {
        return Err("binary: fmi2Instantiate accepted a wrong GUID; expected NULL".into());
    }
    Ok(())
}

#[cfg(test)]
mod tests {
    use super::*;

    fn names(list: &[&str]) -> Vec<String> {
        list.iter().map(|s| s.to_string()).collect()
    }

    #[test]
    fn exports_must_be_exactly_fmi2_functions() {
        let mut all: Vec<String> = fmi_importer::functions::all().map(str::to_string).collect();
        assert!(check_exports(&all).is_ok());
        let cs_only = names(&[&COMMON_FUNCTIONS[..], &CS_FUNCTIONS[..]].concat());
        assert!(
            check_exports(&cs_only).is_err(),
            "the XML declares Model Exchange: its functions are required"
        );
        all.push("fmi2Testing_force_state".into());
        let e = check_exports(&all).map_err(|e| e.to_string());
        assert!(e.as_ref().is_err_and(|m| m.contains("test-only")), "{e:?}");
        all.pop();
        all.push("fmi2ExtraFunction".into());
        assert!(
            check_exports(&all).is_err(),
            "an fmi2 name outside the standard"
        );
        let e = check_exports(&names(&COMMON_FUNCTIONS)).map_err(|e| e.to_string());
        assert!(e.is_err_and(|m| m.contains("9 are missing")));
    }

    #[test]
    fn a_binary_with_the_test_hooks_marker_is_refused() {
        let mut bytes = b"\x7fELF....".to_vec();
        assert!(check_no_test_hooks(&bytes).is_ok());
        bytes.extend_from_slice(TEST_HOOKS_MARKER.as_bytes());
        bytes.extend_from_slice(b"\0tail");
        let e = check_no_test_hooks(&bytes).map_err(|e| e.to_string());
        assert!(e.is_err_and(|m| m.contains("test-hooks")));
    }
}

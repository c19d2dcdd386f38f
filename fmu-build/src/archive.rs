//! The ZIP archives (FMUs and the SSP): written with deflate, forward slashes, no prefix, no
//! symlinks, no ZIP64, then re-read and linted against the FMI archive rules.

use std::collections::BTreeSet;
use std::io::Write;
use std::path::Path;

use zip::CompressionMethod;
use zip::write::SimpleFileOptions;

use crate::{Error, licenses};

/// One archive entry: (path in the archive, bytes, Unix mode).
pub type Entry = (String, Vec<u8>, u32);

pub fn write_zip(path: &Path, entries: &[Entry]) -> Result<(), Error> {
    let file = std::fs::File::create(path)?;
    let mut zip = zip::ZipWriter::new(file);
    for (name, bytes, mode) in entries {
        let options = SimpleFileOptions::default()
            .compression_method(CompressionMethod::Deflated)
            .unix_permissions(*mode)
            .large_file(false);
        zip.start_file(name.as_str(), options)?;
        zip.write_all(bytes)?;
    }
    zip.finish()?;
    Ok(())
}

/// Re-read the archive and check FMI 2.0.4 §2.3 rules (fmi2-rules Z1–Z4).
pub fn lint_zip(path: &Path, binary_entry: &str) -> Result<(), Error> {
    let mut archive = zip::ZipArchive::new(std::fs::File::open(path)?)?;
    let mut names = BTreeSet::new();
    for i in 0..archive.len() {
        let entry = archive.by_index(i)?;
        let name = entry.name()?.into_owned();
        let fail = |why: &str| -> Error { format!("archive entry {name:?}: {why}").into() };
        if name.starts_with('/') || name.starts_with("./") || name.starts_with('.') {
            return Err(fail("must not start with '/', './' or '.'"));
        }
        if name.contains('\\') {
            return Err(fail("backslash in name"));
        }
        if !matches!(
            entry.compression(),
            CompressionMethod::Deflated | CompressionMethod::Stored
        ) {
            return Err(fail("compression must be deflate or store"));
        }
        if entry.version_needed() > 20 {
            return Err(fail(&format!(
                "version needed to extract {} > 2.0 (ZIP64?)",
                entry.version_needed()
            )));
        }
        if entry.is_symlink() {
            return Err(fail("symlinks are forbidden"));
        }
        if entry.encrypted() {
            return Err(fail("encrypted"));
        }
        names.insert(name);
    }
    for required in [
        "modelDescription.xml".to_string(),
        binary_entry.to_string(),
        "documentation/index.html".to_string(),
        licenses::ENTRY.to_string(),
    ] {
        if !names.contains(&required) {
            return Err(format!("archive: missing {required}").into());
        }
    }
    // One licence file (FMI 3.0 §2.5.1.1: the entry point license.txt), not one per crate.
    if let Some(extra) = names
        .iter()
        .find(|n| n.starts_with("documentation/licenses/") && n.as_str() != licenses::ENTRY)
    {
        return Err(format!("archive: {extra} besides the one {}", licenses::ENTRY).into());
    }
    Ok(())
}

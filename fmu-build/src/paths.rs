//! Where things are: the workspace root and cargo's target directory, from `cargo metadata`
//! of the FMU build (linux64 platform, no default features), whose resolve graph
//! [`crate::licenses`] also reads.

use std::path::{Path, PathBuf};
use std::process::Command;

use crate::{Error, zigbuild};

/// The workspace root and the target directory.
pub struct Paths {
    pub root: PathBuf,
    pub target: PathBuf,
}

impl Paths {
    /// From the output of [`cargo_metadata`].
    pub fn from_metadata(metadata: &serde_json::Value) -> Result<Self, Error> {
        Ok(Paths {
            root: PathBuf::from(json_str(metadata, "workspace_root")?),
            target: PathBuf::from(json_str(metadata, "target_directory")?),
        })
    }
}

pub fn cargo_metadata() -> Result<serde_json::Value, Error> {
    let cargo = std::env::var("CARGO").unwrap_or_else(|_| "cargo".into());
    let manifest = Path::new(env!("CARGO_MANIFEST_DIR"))
        .join("..")
        .join("Cargo.toml");
    // Only the packages built for the FMU's platform (linux64).
    let out = Command::new(&cargo)
        .args([
            "metadata",
            "--format-version",
            "1",
            "--filter-platform",
            zigbuild::TARGET_TRIPLE,
            // The resolve graph of the FMU build (without the CLI feature).
            "--no-default-features",
        ])
        .arg("--manifest-path")
        .arg(&manifest)
        .output()
        .map_err(|e| format!("cannot run {cargo} metadata: {e}"))?;
    if !out.status.success() {
        return Err(format!(
            "cargo metadata failed: {}",
            String::from_utf8_lossy(&out.stderr)
        )
        .into());
    }
    Ok(serde_json::from_slice(&out.stdout)?)
}

fn json_str<'a>(v: &'a serde_json::Value, key: &str) -> Result<&'a str, Error> {
    v.get(key)
        .and_then(|x| x.as_str())
        .ok_or_else(|| format!("cargo metadata: missing string field {key:?}").into())
}

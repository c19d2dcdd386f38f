//! `documentation/licenses/license.txt`: the one licence file of each FMU (FMI 3.0 §2.5.1.1
//! "Directory Licenses": the directory "must contain either a license.spdx, license.txt or
//! license.html file as entry point"; FMI 2.0 has no rule, the same file serves both).
//!
//! Its content: every crate statically linked into the FMU's binary, i.e. the normal-dependency
//! closure of the FMU's cdylib crate for the FMU's target with the features cargo builds it
//! with (`cargo tree -p <cdylib> --target x86_64-unknown-linux-gnu -e normal,no-proc-macro`:
//! proc-macros and build scripts run in the compiler and are not linked), each with name,
//! version, licence expression, repository and authors from `cargo metadata`; then the licence
//! texts shipped in those packages (`LICENSE*`, `LICENCE*`, `COPYING*`, `NOTICE*` and the
//! declared `license-file`), one copy of each distinct text with the crates under it. One
//! deflated file instead of one file per crate and text: engines that unpack the whole archive
//! (libcosim, Ecos) no longer spend longer on the licences than on the run.

use std::collections::{BTreeMap, BTreeSet};
use std::fmt::Write as _;
use std::path::{Path, PathBuf};
use std::process::Command;

use crate::Error;

/// The archive entry of the licence file.
pub const ENTRY: &str = "documentation/licenses/license.txt";

/// The target the FMU binaries are built for (without zig's glibc suffix).
const TARGET: &str = crate::zigbuild::TARGET_TRIPLE;

/// One crate of a closure, with its metadata.
#[derive(Debug, Clone, PartialEq, Eq, PartialOrd, Ord)]
pub struct Crate {
    pub name: String,
    pub version: String,
    pub license: String,
    pub repository: String,
    pub authors: Vec<String>,
    /// (file name, text) of each licence file shipped in the package.
    pub texts: Vec<(String, String)>,
}

/// The crates linked into the cdylib `package` for the FMU's target: `(name, version)` pairs
/// from `cargo tree` (cargo's own resolution of that build: target-specific dependencies and
/// features as `cargo build -p <package> --target …` selects them, unlike `cargo metadata`'s
/// resolve, which unifies the features of the whole workspace, CLI included).
pub fn closure(root: &Path, package: &str) -> Result<BTreeSet<(String, String)>, Error> {
    let cargo = std::env::var("CARGO").unwrap_or_else(|_| "cargo".into());
    let out = Command::new(&cargo)
        .args(["tree", "-p", package, "--target", TARGET])
        .args([
            "-e",
            "normal,no-proc-macro",
            "--prefix",
            "none",
            "-f",
            "{p}",
        ])
        .arg("--manifest-path")
        .arg(root.join("Cargo.toml"))
        .output()
        .map_err(|e| format!("cannot run {cargo} tree: {e}"))?;
    if !out.status.success() {
        return Err(format!(
            "cargo tree -p {package} failed: {}",
            String::from_utf8_lossy(&out.stderr)
        )
        .into());
    }
    let mut set = BTreeSet::new();
    for line in String::from_utf8_lossy(&out.stdout).lines() {
        let mut words = line.split_whitespace();
        let (Some(name), Some(version)) = (words.next(), words.next()) else {
            continue;
        };
        let version = version
            .strip_prefix('v')
            .ok_or_else(|| format!("cargo tree: unexpected line {line:?}"))?;
        set.insert((name.to_string(), version.to_string()));
    }
    if !set.iter().any(|(n, _)| n == package) {
        return Err(format!("cargo tree -p {package}: the package itself is not listed").into());
    }
    Ok(set)
}

/// The metadata of each crate of `closure` (from `cargo metadata`'s `packages`).
pub fn crates(
    metadata: &serde_json::Value,
    closure: &BTreeSet<(String, String)>,
) -> Result<Vec<Crate>, Error> {
    let packages = metadata
        .get("packages")
        .and_then(|p| p.as_array())
        .ok_or("cargo metadata: no packages")?;
    let mut out = Vec::new();
    for (name, version) in closure {
        let p = packages
            .iter()
            .find(|p| {
                p.get("name").and_then(|x| x.as_str()) == Some(name.as_str())
                    && p.get("version").and_then(|x| x.as_str()) == Some(version.as_str())
            })
            .ok_or_else(|| format!("cargo metadata: no package {name} {version}"))?;
        let field = |k: &str| p.get(k).and_then(|x| x.as_str()).unwrap_or("").to_string();
        let license = p
            .get("license")
            .and_then(|x| x.as_str())
            .map(str::to_string)
            .unwrap_or_else(|| format!("see licence file {}", field("license_file")));
        let authors = p
            .get("authors")
            .and_then(|a| a.as_array())
            .into_iter()
            .flatten()
            .filter_map(|a| a.as_str().map(str::to_string))
            .collect();
        let manifest = PathBuf::from(field("manifest_path"));
        let dir = manifest.parent().map(Path::to_path_buf).unwrap_or_default();
        out.push(Crate {
            name: name.clone(),
            version: version.clone(),
            license,
            repository: field("repository"),
            authors,
            texts: license_texts(&dir, &field("license_file"))?,
        });
    }
    Ok(out)
}

/// The licence files in a package's directory (sorted by name), plus its `license-file`.
fn license_texts(dir: &Path, license_file: &str) -> Result<Vec<(String, String)>, Error> {
    let mut paths: Vec<PathBuf> = match std::fs::read_dir(dir) {
        Ok(read_dir) => read_dir.filter_map(|e| e.ok().map(|e| e.path())).collect(),
        Err(_) => Vec::new(),
    };
    paths.sort();
    let mut texts = Vec::new();
    for path in paths {
        let file_name = path
            .file_name()
            .map(|f| f.to_string_lossy().into_owned())
            .unwrap_or_default();
        let upper = file_name.to_uppercase();
        let is_license = ["LICENSE", "LICENCE", "COPYING", "NOTICE"]
            .iter()
            .any(|p| upper.starts_with(p));
        let declared = !license_file.is_empty() && dir.join(license_file) == path;
        if path.is_file() && (is_license || declared) {
            let bytes = std::fs::read(&path)?;
            texts.push((file_name, String::from_utf8_lossy(&bytes).into_owned()));
        }
    }
    Ok(texts)
}

/// Line endings unified and trailing whitespace removed: two copies of a licence differing only
/// in those are one text.
fn normalized(text: &str) -> String {
    let lines: Vec<&str> = text.lines().map(str::trim_end).collect();
    lines.join("\n").trim_matches('\n').to_string()
}

/// The file names a licence text is shipped under and the crates (`name version`) shipping it.
type Users = (BTreeSet<String>, BTreeSet<String>);

/// The text of `license.txt` for `binary` (the archive path of the shared library) built from
/// the cdylib `package`: the crate table, then each distinct licence text once.
pub fn render(package: &str, binary: &str, crates: &[Crate]) -> String {
    // distinct text → (file names, crates using it)
    let mut distinct: BTreeMap<String, Users> = BTreeMap::new();
    for c in crates {
        for (file, text) in &c.texts {
            let entry = distinct.entry(normalized(text)).or_default();
            entry.0.insert(file.clone());
            entry.1.insert(format!("{} {}", c.name, c.version));
        }
    }
    // number the texts by their first user, so the order follows the crate table
    let mut order: Vec<(&String, &Users)> = distinct.iter().collect();
    order.sort_by(|a, b| (a.1.1.first(), a.1.0.first()).cmp(&(b.1.1.first(), b.1.0.first())));
    let number: BTreeMap<&String, usize> = order
        .iter()
        .enumerate()
        .map(|(i, (text, _))| (*text, i + 1))
        .collect();
    let mut out = String::new();
    let _ = writeln!(
        out,
        "Licences of {binary}\n\n\
         The crates statically linked into {binary}: the normal dependencies of the crate \
         {package} built for {TARGET} (cargo tree -p {package} --target {TARGET} -e \
         normal,no-proc-macro; proc-macros and build scripts are not linked), with licence, \
         repository and authors from cargo metadata. Then each distinct licence text shipped in \
         these packages, once, with the crates it comes from.\n\n\
         {} crates, {} distinct licence texts.\n",
        crates.len(),
        order.len()
    );
    let _ = writeln!(out, "== Crates ==\n");
    for c in crates {
        let refs: BTreeSet<usize> = c
            .texts
            .iter()
            .filter_map(|(_, t)| number.get(&normalized(t)).copied())
            .collect();
        let refs = if refs.is_empty() {
            "none shipped in the package (the licence expression above applies)".to_string()
        } else {
            refs.iter()
                .map(|n| format!("[{n}]"))
                .collect::<Vec<_>>()
                .join(" ")
        };
        let _ = writeln!(out, "{} {}", c.name, c.version);
        let _ = writeln!(out, "  licence:    {}", c.license);
        if !c.repository.is_empty() {
            let _ = writeln!(out, "  repository: {}", c.repository);
        }
        if !c.authors.is_empty() {
            let _ = writeln!(out, "  authors:    {}", c.authors.join(", "));
        }
        let _ = writeln!(out, "  texts:      {refs}\n");
    }
    let _ = writeln!(out, "== Licence texts ==");
    for (i, (text, (files, users))) in order.iter().enumerate() {
        let files: Vec<&str> = files.iter().map(String::as_str).collect();
        let users: Vec<&str> = users.iter().map(String::as_str).collect();
        let _ = writeln!(
            out,
            "\n-------- [{}] {} -- used by: {}\n\n{text}",
            i + 1,
            files.join(", "),
            users.join(", ")
        );
    }
    out
}

/// The licence file of each FMU cdylib `package` (for the archive path `binary`), keyed by
/// package; prints what each one holds.
pub fn collect(
    root: &Path,
    metadata: &serde_json::Value,
    targets: &[(&str, String)],
) -> Result<BTreeMap<String, Vec<u8>>, Error> {
    let mut out = BTreeMap::new();
    for (package, binary) in targets {
        let list = crates(metadata, &closure(root, package)?)?;
        let text = render(package, binary, &list);
        println!(
            "fmu-build: {ENTRY} of {package}: {} linked crates, {} B",
            list.len(),
            text.len()
        );
        out.insert(package.to_string(), text.into_bytes());
    }
    Ok(out)
}

#[cfg(test)]
mod tests {
    use super::*;

    fn krate(name: &str, texts: &[(&str, &str)]) -> Crate {
        Crate {
            name: name.into(),
            version: "1.0.0".into(),
            license: "MIT OR Apache-2.0".into(),
            repository: format!("https://example.org/{name}"),
            authors: vec!["A. Author".into()],
            texts: texts
                .iter()
                .map(|(f, t)| (f.to_string(), t.to_string()))
                .collect(),
        }
    }

    #[test]
    fn each_distinct_text_appears_once_with_its_crates() {
        let apache = "Apache License\r\nVersion 2.0   \r\n";
        let list = [
            krate(
                "a",
                &[("LICENSE-APACHE", apache), ("LICENSE-MIT", "MIT (c) a")],
            ),
            krate("b", &[("LICENSE-APACHE", "Apache License\nVersion 2.0\n")]),
            krate("c", &[]),
        ];
        let text = render("x-fmu", "binaries/linux64/X.so", &list);
        assert_eq!(
            text.matches("Apache License\nVersion 2.0").count(),
            1,
            "{text}"
        );
        assert!(text.contains("-- used by: a 1.0.0, b 1.0.0\n"), "{text}");
        assert!(text.contains("MIT (c) a"));
        assert!(text.contains("3 crates, 2 distinct licence texts."));
        assert!(text.contains("c 1.0.0\n  licence:    MIT OR Apache-2.0\n"));
        assert!(text.contains("none shipped in the package"));
        assert!(text.contains("authors:    A. Author"));
    }

    /// The closure of the real FMU cdylib: the physics stack is in, the CLI's crates (clap,
    /// plotters) and proc-macros (serde_derive) are not, and every crate has its metadata.
    #[test]
    fn the_cable_fmu_links_the_physics_crates_only() {
        let root = Path::new(env!("CARGO_MANIFEST_DIR")).join("..");
        let set = closure(&root, "omega-cable-fmu").unwrap();
        let names: BTreeSet<&str> = set.iter().map(|(n, _)| n.as_str()).collect();
        for linked in [
            "omega-cable-fmu",
            "omega-cable",
            "nalgebra",
            "clarabel",
            "serde",
        ] {
            assert!(names.contains(linked), "{linked} missing from {names:?}");
        }
        for not_linked in ["clap", "plotters", "serde_derive", "zip", "fmu-build"] {
            assert!(!names.contains(not_linked), "{not_linked} in {names:?}");
        }
        let metadata = crate::paths::cargo_metadata().unwrap();
        let list = crates(&metadata, &set).unwrap();
        assert_eq!(list.len(), set.len());
        let nalgebra = list.iter().find(|c| c.name == "nalgebra").unwrap();
        assert!(nalgebra.license.contains("Apache-2.0"), "{nalgebra:?}");
        assert!(
            !nalgebra.texts.is_empty(),
            "nalgebra ships its licence text"
        );
    }
}

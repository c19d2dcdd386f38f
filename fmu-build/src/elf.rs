//! A small ELF64 little-endian reader: the symbol versions a shared library needs from each
//! of its dependencies (`.gnu.version_r`, `SHT_GNU_verneed`), and the glibc baseline check
//! built on it.
//!
//! The dynamic loader refuses to load a library whose `.gnu.version_r` names a version that the
//! system's libc does not define ("version `GLIBC_2.34' not found"), so the highest
//! `GLIBC_x.y` listed there is the oldest glibc the binary runs on. Reading the section directly
//! (instead of parsing `objdump -T` or `readelf --version-info` text) needs no tool and sees
//! exactly what the loader checks: every needed version, whether or not a symbol is bound to it.
//!
//! Layout (System V gABI + the GNU symbol versioning extension, `elf.h`):
//! `Elf64_Ehdr` → section headers (`e_shoff`, `e_shentsize`, `e_shnum`); the `SHT_GNU_verneed`
//! section holds a chain of `Elf64_Verneed` {vn_version u16, vn_cnt u16, vn_file u32,
//! vn_aux u32, vn_next u32}, each followed (at `vn_aux`) by a chain of `Elf64_Vernaux`
//! {vna_hash u32, vna_flags u16, vna_other u16, vna_name u32, vna_next u32}; names are offsets
//! into the string table named by the section's `sh_link`. Offsets are checked against the
//! file, so a truncated or malformed file is an error, never a panic.

use std::fmt;

/// The glibc baseline of the shipped FMU binaries: manylinux2014 (CentOS 7, RHEL 7).
pub const GLIBC_BASELINE: GlibcVersion = GlibcVersion {
    major: 2,
    minor: 17,
};

const SHT_GNU_VERNEED: u32 = 0x6fff_fffe;
const EHDR_SIZE: usize = 64;
const SHDR_SIZE: usize = 64;
const VERNEED_SIZE: usize = 16;
const VERNAUX_SIZE: usize = 16;
/// Upper bound on chain lengths: a cycle in a malformed file must not loop forever.
const MAX_ENTRIES: usize = 100_000;

/// One library named in `.gnu.version_r` with the versions required from it.
#[derive(Debug, Clone, PartialEq, Eq)]
pub struct VersionNeed {
    /// `vn_file`, e.g. `libc.so.6`.
    pub file: String,
    /// `vna_name` of each auxiliary entry, e.g. `GLIBC_2.2.5`.
    pub versions: Vec<String>,
}

/// A `GLIBC_x.y[.z]` version; compares numerically (2.17 < 2.2.5 is false: 2.2.5 < 2.17).
#[derive(Debug, Clone, Copy, PartialEq, Eq, PartialOrd, Ord)]
pub struct GlibcVersion {
    pub major: u32,
    pub minor: u32,
}

impl GlibcVersion {
    /// `GLIBC_2.2.5` → 2.2 (the patch level never matters for loading: glibc adds versions
    /// only at x.y releases), `GLIBC_2.34` → 2.34; `GLIBC_PRIVATE` and other names → `None`.
    pub fn parse(name: &str) -> Option<Self> {
        let rest = name.strip_prefix("GLIBC_")?;
        let mut parts = rest.split('.');
        let major = parts.next()?.parse().ok()?;
        let minor = parts.next()?.parse().ok()?;
        if parts.any(|p| p.parse::<u32>().is_err()) {
            return None;
        }
        Some(Self { major, minor })
    }
}

impl fmt::Display for GlibcVersion {
    fn fmt(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
        write!(f, "{}.{}", self.major, self.minor)
    }
}

/// What went wrong reading the file.
#[derive(Debug, Clone, PartialEq, Eq)]
pub struct ElfError(pub String);

impl fmt::Display for ElfError {
    fn fmt(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
        write!(f, "ELF: {}", self.0)
    }
}

impl std::error::Error for ElfError {}

fn err<T>(msg: impl Into<String>) -> Result<T, ElfError> {
    Err(ElfError(msg.into()))
}

fn bytes_at<'a>(data: &'a [u8], off: usize, len: usize, what: &str) -> Result<&'a [u8], ElfError> {
    off.checked_add(len)
        .and_then(|end| data.get(off..end))
        .map_or_else(
            || {
                err(format!(
                    "{what}: expected {len} bytes at offset {off} but the file has {}",
                    data.len()
                ))
            },
            Ok,
        )
}

fn u16_at(data: &[u8], off: usize, what: &str) -> Result<u16, ElfError> {
    let b = bytes_at(data, off, 2, what)?;
    Ok(u16::from_le_bytes([b[0], b[1]]))
}

fn u32_at(data: &[u8], off: usize, what: &str) -> Result<u32, ElfError> {
    let b = bytes_at(data, off, 4, what)?;
    Ok(u32::from_le_bytes([b[0], b[1], b[2], b[3]]))
}

fn u64_at(data: &[u8], off: usize, what: &str) -> Result<usize, ElfError> {
    let b = bytes_at(data, off, 8, what)?;
    let mut a = [0u8; 8];
    a.copy_from_slice(b);
    usize::try_from(u64::from_le_bytes(a)).or_else(|_| err(format!("{what}: offset too large")))
}

fn cstr_at(data: &[u8], off: usize, what: &str) -> Result<String, ElfError> {
    let tail = data.get(off..).map_or_else(
        || {
            err(format!(
                "{what}: string offset {off} outside the file ({} bytes)",
                data.len()
            ))
        },
        Ok,
    )?;
    let end = tail
        .iter()
        .position(|&b| b == 0)
        .map_or_else(|| err(format!("{what}: unterminated string")), Ok)?;
    Ok(String::from_utf8_lossy(&tail[..end]).into_owned())
}

struct Section {
    kind: u32,
    offset: usize,
    size: usize,
    link: usize,
}

fn sections(data: &[u8]) -> Result<Vec<Section>, ElfError> {
    let ident = bytes_at(data, 0, 16, "ELF header")?;
    if &ident[..4] != b"\x7fELF" {
        return err("expected the magic \\x7fELF but was another file type");
    }
    if ident[4] != 2 {
        return err(format!(
            "expected ELFCLASS64 (2) but was class {}",
            ident[4]
        ));
    }
    if ident[5] != 1 {
        return err(format!(
            "expected little-endian data (1) but was {}",
            ident[5]
        ));
    }
    bytes_at(data, 0, EHDR_SIZE, "ELF header")?;
    let shoff = u64_at(data, 0x28, "e_shoff")?;
    let shentsize = usize::from(u16_at(data, 0x3a, "e_shentsize")?);
    let shnum = usize::from(u16_at(data, 0x3c, "e_shnum")?);
    if shnum > 0 && shentsize < SHDR_SIZE {
        return err(format!(
            "expected e_shentsize >= {SHDR_SIZE} but was {shentsize}"
        ));
    }
    (0..shnum)
        .map(|i| {
            let base = shoff
                .checked_add(i * shentsize)
                .map_or_else(|| err("section header offset overflows"), Ok)?;
            Ok(Section {
                kind: u32_at(data, base + 4, "sh_type")?,
                offset: u64_at(data, base + 0x18, "sh_offset")?,
                size: u64_at(data, base + 0x20, "sh_size")?,
                link: usize::try_from(u32_at(data, base + 0x28, "sh_link")?)
                    .or_else(|_| err("sh_link too large"))?,
            })
        })
        .collect()
}

/// The libraries and versions a 64-bit little-endian ELF file needs (`.gnu.version_r`), in file
/// order; empty when the file has no such section (a static binary, or no versioned symbols).
pub fn version_needs(data: &[u8]) -> Result<Vec<VersionNeed>, ElfError> {
    let secs = sections(data)?;
    let mut needs = Vec::new();
    for sec in secs.iter().filter(|s| s.kind == SHT_GNU_VERNEED) {
        let strtab = secs.get(sec.link).map_or_else(
            || {
                err(format!(
                    ".gnu.version_r: sh_link {} names no section (the file has {})",
                    sec.link,
                    secs.len()
                ))
            },
            Ok,
        )?;
        let strings = bytes_at(data, strtab.offset, strtab.size, "version string table")?;
        let name = |off: u32, what: &str| {
            usize::try_from(off)
                .or_else(|_| err("string offset too large"))
                .and_then(|o| cstr_at(strings, o, what))
        };
        let body = bytes_at(data, sec.offset, sec.size, ".gnu.version_r")?;
        let mut at = 0usize;
        for _ in 0..MAX_ENTRIES {
            bytes_at(body, at, VERNEED_SIZE, "Elf64_Verneed")?;
            let version = u16_at(body, at, "vn_version")?;
            if version != 1 {
                return err(format!("expected vn_version 1 but was {version}"));
            }
            let cnt = u16_at(body, at + 2, "vn_cnt")?;
            let file = name(u32_at(body, at + 4, "vn_file")?, "vn_file")?;
            let aux = u32_at(body, at + 8, "vn_aux")? as usize;
            let next = u32_at(body, at + 12, "vn_next")? as usize;
            let mut versions = Vec::with_capacity(usize::from(cnt));
            let mut a = at
                .checked_add(aux)
                .map_or_else(|| err("vn_aux overflows"), Ok)?;
            for k in 0..cnt {
                bytes_at(body, a, VERNAUX_SIZE, "Elf64_Vernaux")?;
                versions.push(name(u32_at(body, a + 8, "vna_name")?, "vna_name")?);
                let vna_next = u32_at(body, a + 12, "vna_next")? as usize;
                if vna_next == 0 && k + 1 < cnt {
                    return err(format!(
                        "{file}: expected {cnt} Vernaux entries but the chain ends after {}",
                        k + 1
                    ));
                }
                a = a
                    .checked_add(vna_next)
                    .map_or_else(|| err("vna_next overflows"), Ok)?;
            }
            needs.push(VersionNeed { file, versions });
            if next == 0 {
                break;
            }
            at = at
                .checked_add(next)
                .map_or_else(|| err("vn_next overflows"), Ok)?;
        }
    }
    Ok(needs)
}

/// The highest `GLIBC_x.y` any dependency is asked for (glibc's libraries all use the `GLIBC_`
/// namespace: libc, libm, libpthread, libdl, librt, ld-linux), with the version's full name;
/// `None` when the file needs none.
pub fn max_glibc(needs: &[VersionNeed]) -> Option<(GlibcVersion, String)> {
    needs
        .iter()
        .flat_map(|n| n.versions.iter())
        .filter_map(|v| GlibcVersion::parse(v).map(|g| (g, v.clone())))
        .max()
}

/// The baseline check: every `GLIBC_*` version needed must be a numbered one not above
/// `baseline` (`GLIBC_PRIVATE` ties a binary to one exact glibc build, so it is refused too).
/// Returns the highest version needed (or `None`); the error names each offending version with
/// its library.
pub fn check_glibc_baseline(
    needs: &[VersionNeed],
    baseline: GlibcVersion,
) -> Result<Option<(GlibcVersion, String)>, ElfError> {
    let mut too_new = Vec::new();
    for n in needs {
        for v in &n.versions {
            if !v.starts_with("GLIBC_") {
                continue;
            }
            match GlibcVersion::parse(v) {
                Some(g) if g <= baseline => {}
                _ => too_new.push(format!("{v} ({})", n.file)),
            }
        }
    }
    if too_new.is_empty() {
        Ok(max_glibc(needs))
    } else {
        err(format!(
            "expected symbol versions up to GLIBC_{baseline} (the glibc baseline) but the binary \
             needs {}; build it against the baseline with `cargo zigbuild --target \
             x86_64-unknown-linux-gnu.{baseline}` (what `cargo run --release -p fmu-build` does)",
            too_new.join(", ")
        ))
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    /// A minimal ELF64 file: null section, string table, one `.gnu.version_r` with `needs`.
    pub(crate) fn synthetic_elf(needs: &[(&str, &[&str])]) -> Vec<u8> {
        let mut strtab = vec![0u8];
        let mut intern = |s: &str| -> u32 {
            let off = strtab.len() as u32;
            strtab.extend_from_slice(s.as_bytes());
            strtab.push(0);
            off
        };
        let mut verneed = Vec::new();
        for (i, (file, versions)) in needs.iter().enumerate() {
            let file_off = intern(file);
            let size = VERNEED_SIZE + VERNAUX_SIZE * versions.len();
            let next = if i + 1 < needs.len() { size as u32 } else { 0 };
            verneed.extend_from_slice(&1u16.to_le_bytes());
            verneed.extend_from_slice(&(versions.len() as u16).to_le_bytes());
            verneed.extend_from_slice(&file_off.to_le_bytes());
            verneed.extend_from_slice(&(VERNEED_SIZE as u32).to_le_bytes());
            verneed.extend_from_slice(&next.to_le_bytes());
            for (k, v) in versions.iter().enumerate() {
                let name = intern(v);
                let vna_next = if k + 1 < versions.len() {
                    VERNAUX_SIZE as u32
                } else {
                    0
                };
                verneed.extend_from_slice(&0u32.to_le_bytes()); // hash (unused here)
                verneed.extend_from_slice(&0u16.to_le_bytes());
                verneed.extend_from_slice(&(k as u16 + 2).to_le_bytes());
                verneed.extend_from_slice(&name.to_le_bytes());
                verneed.extend_from_slice(&vna_next.to_le_bytes());
            }
        }
        let strtab_off = EHDR_SIZE;
        let verneed_off = strtab_off + strtab.len();
        let shoff = verneed_off + verneed.len();
        let mut out = vec![0u8; EHDR_SIZE];
        out[..4].copy_from_slice(b"\x7fELF");
        out[4] = 2;
        out[5] = 1;
        out[6] = 1;
        out[0x28..0x30].copy_from_slice(&(shoff as u64).to_le_bytes());
        out[0x3a..0x3c].copy_from_slice(&(SHDR_SIZE as u16).to_le_bytes());
        out[0x3c..0x3e].copy_from_slice(&3u16.to_le_bytes());
        out.extend_from_slice(&strtab);
        out.extend_from_slice(&verneed);
        let shdr = |kind: u32, off: usize, size: usize, link: u32| {
            let mut h = vec![0u8; SHDR_SIZE];
            h[4..8].copy_from_slice(&kind.to_le_bytes());
            h[0x18..0x20].copy_from_slice(&(off as u64).to_le_bytes());
            h[0x20..0x28].copy_from_slice(&(size as u64).to_le_bytes());
            h[0x28..0x2c].copy_from_slice(&link.to_le_bytes());
            h
        };
        out.extend(shdr(0, 0, 0, 0));
        out.extend(shdr(3, strtab_off, strtab.len(), 0));
        out.extend(shdr(SHT_GNU_VERNEED, verneed_off, verneed.len(), 1));
        out
    }

    #[test]
    fn parses_glibc_version_names() {
        let v = |s| GlibcVersion::parse(s);
        assert_eq!(v("GLIBC_2.2.5"), Some(GlibcVersion { major: 2, minor: 2 }));
        assert_eq!(v("GLIBC_2.17"), Some(GLIBC_BASELINE));
        assert_eq!(
            v("GLIBC_2.34"),
            Some(GlibcVersion {
                major: 2,
                minor: 34
            })
        );
        assert!(
            v("GLIBC_2.2.5") < v("GLIBC_2.17"),
            "numeric, not text order"
        );
        assert_eq!(v("GLIBC_PRIVATE"), None);
        assert_eq!(v("GCC_3.0"), None);
        assert_eq!(v("GLIBC_2"), None);
    }

    #[test]
    fn reads_the_needed_versions_of_a_synthetic_file() {
        let elf = synthetic_elf(&[
            ("libgcc_s.so.1", &["GCC_3.0", "GCC_3.3"]),
            ("libc.so.6", &["GLIBC_2.2.5", "GLIBC_2.14", "GLIBC_2.3.4"]),
        ]);
        let needs = version_needs(&elf).map_err(|e| e.to_string());
        assert_eq!(
            needs,
            Ok(vec![
                VersionNeed {
                    file: "libgcc_s.so.1".into(),
                    versions: vec!["GCC_3.0".into(), "GCC_3.3".into()],
                },
                VersionNeed {
                    file: "libc.so.6".into(),
                    versions: vec![
                        "GLIBC_2.2.5".into(),
                        "GLIBC_2.14".into(),
                        "GLIBC_2.3.4".into()
                    ],
                },
            ])
        );
        let needs = needs.unwrap_or_default();
        let max = check_glibc_baseline(&needs, GLIBC_BASELINE).map_err(|e| e.to_string());
        assert_eq!(
            max,
            Ok(Some((
                GlibcVersion {
                    major: 2,
                    minor: 14
                },
                "GLIBC_2.14".to_string()
            )))
        );
    }

    #[test]
    fn the_baseline_check_rejects_glibc_2_34_and_private() {
        let elf = synthetic_elf(&[("libc.so.6", &["GLIBC_2.2.5", "GLIBC_2.34"])]);
        let needs = version_needs(&elf).unwrap_or_default();
        let e = check_glibc_baseline(&needs, GLIBC_BASELINE).map_err(|e| e.to_string());
        assert!(
            e.as_ref()
                .is_err_and(|m| m.contains("GLIBC_2.34 (libc.so.6)")
                    && m.contains("up to GLIBC_2.17")
                    && m.contains("zigbuild")),
            "{e:?}"
        );
        let elf = synthetic_elf(&[("libc.so.6", &["GLIBC_2.2.5", "GLIBC_PRIVATE"])]);
        let needs = version_needs(&elf).unwrap_or_default();
        let e = check_glibc_baseline(&needs, GLIBC_BASELINE).map_err(|e| e.to_string());
        assert!(e.is_err_and(|m| m.contains("GLIBC_PRIVATE")));
        // Exactly the baseline passes.
        let elf = synthetic_elf(&[("libm.so.6", &["GLIBC_2.17"])]);
        let needs = version_needs(&elf).unwrap_or_default();
        assert!(check_glibc_baseline(&needs, GLIBC_BASELINE).is_ok());
    }

    /// A real binary built normally on this machine: this test executable, linked against the
    /// host's glibc. On glibc ≥ 2.34 every dynamically linked program needs
    /// `__libc_start_main@GLIBC_2.34`, so the check must reject it; the reader must agree with
    /// the loader's view, i.e. find libc.so.6 among the needed files.
    #[test]
    fn the_baseline_check_rejects_a_host_linked_binary() {
        let exe = std::env::current_exe().unwrap_or_default();
        let data = std::fs::read(&exe).unwrap_or_default();
        let needs = version_needs(&data).map_err(|e| e.to_string());
        let needs = match needs {
            Ok(n) => n,
            Err(e) => panic!("reading {}: {e}", exe.display()),
        };
        assert!(
            needs.iter().any(|n| n.file == "libc.so.6"),
            "expected libc.so.6 among {needs:?}"
        );
        let host = max_glibc(&needs).map(|(g, _)| g);
        assert!(
            host >= Some(GlibcVersion {
                major: 2,
                minor: 34
            }),
            "this test needs a build host with glibc >= 2.34 (found a binary needing {host:?}); \
             run it on Debian 12 / Ubuntu 22.04 or newer"
        );
        let e = check_glibc_baseline(&needs, GLIBC_BASELINE).map_err(|e| e.to_string());
        assert!(e.as_ref().is_err_and(|m| m.contains("GLIBC_2.34")), "{e:?}");
    }

    #[test]
    fn malformed_files_are_errors_not_panics() {
        let good = synthetic_elf(&[("libc.so.6", &["GLIBC_2.17"])]);
        assert!(version_needs(b"not an elf file at all, just text....").is_err());
        assert!(version_needs(&good[..10]).is_err());
        // Inside the string table, inside the last section header (its sh_size), before it.
        for cut in [
            EHDR_SIZE + 3,
            good.len() - SHDR_SIZE + 0x21,
            good.len() - SHDR_SIZE,
        ] {
            assert!(version_needs(&good[..cut]).is_err(), "cut at {cut}");
        }
        // sh_link of .gnu.version_r naming no section.
        let mut bad_link = good.clone();
        let link_at = good.len() - SHDR_SIZE + 0x28;
        bad_link[link_at] = 9;
        assert!(version_needs(&bad_link).is_err_and(|e| e.0.contains("sh_link 9")));
        let mut class32 = good.clone();
        class32[4] = 1;
        assert!(version_needs(&class32).is_err());
        // No section headers at all: no needs.
        let mut none = good[..EHDR_SIZE].to_vec();
        none[0x3c] = 0;
        assert_eq!(version_needs(&none), Ok(vec![]));
    }
}

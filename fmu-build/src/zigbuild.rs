//! The baseline build: the FMU cdylibs are linked by zig against glibc 2.17
//! (`cargo zigbuild --target x86_64-unknown-linux-gnu.2.17`), so the shipped `.so` loads on
//! every x86_64 Linux with glibc ≥ 2.17 (manylinux2014: RHEL/CentOS 7 and newer, Ubuntu 14.04+,
//! Debian 8+), not only on the build machine's glibc.
//!
//! The tools are the pinned binary wheels `ziglang` and `cargo-zigbuild` from PyPI
//! (`fmu-build/requirements.txt`), installed by `scripts/build-tools.sh` into the git-ignored
//! `<target dir>/tools/venv/`. They are looked up there first, then on `PATH` (`zig`,
//! `cargo-zigbuild`); a missing tool is an error that says how to get it.
//!
//! Why wheels and not `cargo install cargo-zigbuild`: both tools come as binary wheels, so a
//! fresh machine gets them in ~15 s (venv + pip, offline mirror) with nothing compiled; `cargo
//! install --locked cargo-zigbuild@0.24.1` compiles it (1 min 40 s wall, 1 min 27 s CPU, measured
//! 2026-12-15 on the shared 2-core machine) and zig has no crates.io distribution anyway. The
//! baseline build itself adds ~1 min of CPU to a cold `scripts/paper-day.sh` (the FMU's
//! dependencies are compiled a second time, for the explicit target, and zig builds its glibc
//! 2.17 stubs once into its cache): measured cold 225 s CPU vs 169 s for the host-glibc build.
//! The shipped binary's cost per step is unchanged: callgrind counts 9 316 instructions per
//! `fmi2DoStep` inside `OmegaCable.so` for both builds and 734 vs 719 in libm (the 2.17 build
//! binds `exp`/`log`/`pow` to their GLIBC_2.2.5 versions, which add an errno wrapper): +0.15 %.
//! zig's own libunwind is linked statically (no `libgcc_s.so.1` needed); `catch_unwind` at the
//! FFI boundary works with it (checked on a cdylib built the same way).
//!
//! With an explicit `--target`, cargo puts the libraries in
//! `<target dir>/x86_64-unknown-linux-gnu/release/` (the `.2.17` suffix is cargo-zigbuild's: it
//! passes the plain triple to cargo and the glibc version to `zig cc`), apart from the host
//! build of fmu-build itself in `<target dir>/release/`.

use std::ffi::OsStr;
use std::path::{Path, PathBuf};
use std::process::Command;

use crate::elf::GLIBC_BASELINE;

/// The Rust target of the FMU binaries (`binaries/linux64/`).
pub const TARGET_TRIPLE: &str = "x86_64-unknown-linux-gnu";

/// How to install the tools, for the error messages.
pub const INSTALL_HINT: &str = "run `bash scripts/build-tools.sh` (installs the pinned ziglang and \
     cargo-zigbuild wheels of fmu-build/requirements.txt from PyPI into target/tools/venv/), or \
     put `zig` and `cargo-zigbuild` on PATH";

/// `x86_64-unknown-linux-gnu.2.17`: the target as cargo-zigbuild takes it.
pub fn zigbuild_target() -> String {
    format!("{TARGET_TRIPLE}.{GLIBC_BASELINE}")
}

/// Where cargo writes the FMU libraries of the baseline build.
pub fn release_dir(target_dir: &Path) -> PathBuf {
    target_dir.join(TARGET_TRIPLE).join("release")
}

/// The located tools.
#[derive(Debug)]
pub struct Tools {
    pub cargo_zigbuild: PathBuf,
    pub zig: PathBuf,
}

/// The project-local venv of `scripts/build-tools.sh`.
pub fn tools_venv(target_dir: &Path) -> PathBuf {
    target_dir.join("tools").join("venv")
}

/// `<venv>/lib/python3.*/site-packages/ziglang/zig` (the ziglang wheel's binary).
fn zig_in_venv(venv: &Path) -> Option<PathBuf> {
    let mut dirs: Vec<PathBuf> = std::fs::read_dir(venv.join("lib"))
        .ok()?
        .filter_map(|e| e.ok().map(|e| e.path()))
        .filter(|p| {
            p.file_name()
                .is_some_and(|n| n.to_string_lossy().starts_with("python"))
        })
        .collect();
    dirs.sort();
    dirs.into_iter()
        .map(|d| d.join("site-packages").join("ziglang").join("zig"))
        .find(|p| p.is_file())
}

fn on_path(name: &str, path_var: Option<&OsStr>) -> Option<PathBuf> {
    path_var.and_then(|paths| {
        std::env::split_paths(paths)
            .map(|d| d.join(name))
            .find(|p| p.is_file())
    })
}

/// Run `tool args` and return its first output line, or why it cannot run.
fn version_of(tool: &Path, args: &[&str]) -> Result<String, String> {
    let out = Command::new(tool)
        .args(args)
        .output()
        .map_err(|e| format!("cannot run {} ({e})", tool.display()))?;
    if !out.status.success() {
        return Err(format!(
            "{} {args:?} failed ({}): {}",
            tool.display(),
            out.status,
            String::from_utf8_lossy(&out.stderr).trim()
        ));
    }
    Ok(String::from_utf8_lossy(&out.stdout)
        .lines()
        .next()
        .unwrap_or("")
        .trim()
        .to_string())
}

/// Find zig and cargo-zigbuild: the tools venv first, then `PATH`; each must run.
pub fn find_tools(target_dir: &Path) -> Result<Tools, String> {
    find_tools_in(target_dir, std::env::var_os("PATH").as_deref())
}

fn find_tools_in(target_dir: &Path, path_var: Option<&OsStr>) -> Result<Tools, String> {
    let venv = tools_venv(target_dir);
    let cargo_zigbuild = Some(venv.join("bin").join("cargo-zigbuild"))
        .filter(|p| p.is_file())
        .or_else(|| on_path("cargo-zigbuild", path_var))
        .ok_or_else(|| {
            format!(
                "cargo-zigbuild not found (expected {} or on PATH); {INSTALL_HINT}",
                venv.join("bin").join("cargo-zigbuild").display()
            )
        })?;
    let zig = zig_in_venv(&venv)
        .or_else(|| on_path("zig", path_var))
        .ok_or_else(|| {
            format!(
                "zig not found (expected {} or on PATH); {INSTALL_HINT}",
                venv.join("lib/python3.*/site-packages/ziglang/zig")
                    .display()
            )
        })?;
    version_of(&cargo_zigbuild, &["--version"]).map_err(|e| format!("{e}; {INSTALL_HINT}"))?;
    version_of(&zig, &["version"]).map_err(|e| format!("{e}; {INSTALL_HINT}"))?;
    Ok(Tools {
        cargo_zigbuild,
        zig,
    })
}

impl Tools {
    /// `cargo-zigbuild zigbuild --release --target x86_64-unknown-linux-gnu.2.17 <args>`, with
    /// cargo-zigbuild told which zig to use (`CARGO_ZIGBUILD_ZIG_PATH`) and which cargo
    /// (the one running fmu-build, through `CARGO`).
    pub fn command(&self, cargo: &str, args: &[&str]) -> Command {
        let mut cmd = Command::new(&self.cargo_zigbuild);
        cmd.arg("zigbuild")
            .args(["--release", "--target", &zigbuild_target()])
            .args(args)
            .env("CARGO_ZIGBUILD_ZIG_PATH", &self.zig)
            .env("CARGO", cargo);
        cmd
    }

    /// One line for the log: the versions of both tools.
    pub fn describe(&self) -> String {
        let v = |p: &Path, a: &[&str]| version_of(p, a).unwrap_or_else(|e| e);
        format!(
            "{} ({}), zig {} ({})",
            v(&self.cargo_zigbuild, &["--version"]),
            self.cargo_zigbuild.display(),
            v(&self.zig, &["version"]),
            self.zig.display()
        )
    }
}

/// Step 1: build the FMU cdylibs against the glibc baseline, in one cargo invocation (the
/// omega-cable rlib is compiled once for all four).
pub fn build_cdylibs(root: &Path, target: &Path) -> Result<(), crate::Error> {
    let cargo = std::env::var("CARGO").unwrap_or_else(|_| "cargo".into());
    let tools = find_tools(target)?;
    println!("fmu-build: {}", tools.describe());
    let args = [
        "--lib",
        "-p",
        "omega-cable-fmu",
        "-p",
        "omega-environment-fmu",
        "-p",
        "omega-cable-fmu3",
        "-p",
        "omega-environment-fmu3",
        // The FMU links only the physics and FMI dependencies, not the CLI's.
        "--no-default-features",
    ];
    println!(
        "fmu-build: cargo zigbuild --release --target {} {}",
        zigbuild_target(),
        args.join(" ")
    );
    let status = tools
        .command(&cargo, &args)
        .current_dir(root)
        .status()
        .map_err(|e| {
            format!(
                "cannot run {} ({e}); {}",
                tools.cargo_zigbuild.display(),
                INSTALL_HINT
            )
        })?;
    if !status.success() {
        return Err(format!(
            "cargo zigbuild --release --target {} of the FMU crates failed ({status})",
            zigbuild_target()
        )
        .into());
    }
    Ok(())
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn the_target_carries_the_baseline() {
        assert_eq!(zigbuild_target(), "x86_64-unknown-linux-gnu.2.17");
        assert_eq!(
            release_dir(Path::new("/t")),
            Path::new("/t/x86_64-unknown-linux-gnu/release")
        );
    }

    #[test]
    fn missing_tools_name_the_install_script() {
        let empty = std::env::temp_dir().join(format!("fmu-build-no-tools-{}", std::process::id()));
        let e = find_tools_in(&empty, Some(OsStr::new("")));
        assert!(
            e.as_ref()
                .is_err_and(|m| m.starts_with("cargo-zigbuild not found")
                    && m.contains("scripts/build-tools.sh")),
            "{e:?}"
        );
        // cargo-zigbuild present (a stand-in file) but no zig.
        let bin = tools_venv(&empty).join("bin");
        assert!(std::fs::create_dir_all(&bin).is_ok());
        assert!(std::fs::write(bin.join("cargo-zigbuild"), "").is_ok());
        let e = find_tools_in(&empty, Some(OsStr::new("")));
        let _ = std::fs::remove_dir_all(&empty);
        assert!(
            e.as_ref().is_err_and(
                |m| m.starts_with("zig not found") && m.contains("scripts/build-tools.sh")
            ),
            "{e:?}"
        );
    }
}

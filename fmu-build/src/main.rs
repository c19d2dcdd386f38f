//! `cargo run --release -p fmu-build`: builds the cdylib and writes `target/fmu/OmegaCable.fmu`.
//!
//! Steps (each one fails loudly, telling what to do):
//! 1. `cargo zigbuild --release --target x86_64-unknown-linux-gnu.2.17 --lib -p omega-cable-fmu
//!    -p omega-environment-fmu --no-default-features` (xtask pattern; zig links against the
//!    glibc 2.17 baseline, see [`zigbuild`]; without the default `cli` feature the FMU links only
//!    the physics and FMI dependencies) →
//!    `target/x86_64-unknown-linux-gnu/release/libomega_cable_fmu.so` and
//!    `libomega_environment_fmu.so`. The tools come from `scripts/build-tools.sh`.
//! 2. `modelDescription.xml` = [`omega_cable::fmi::model_description::render`]; it must equal the
//!    checked-in `modelDescription/modelDescription.xml` byte for byte (run with
//!    `--update-model-description` to accept a change) and carry the binary's GUID and
//!    `modelIdentifier`.
//! 3. Binary checks: exported dynamic symbols are exactly FMI 2 functions (all 25 common + 9
//!    co-simulation + 10 Model Exchange required: the XML declares both interfaces; nothing
//!    else, no test-only symbol), the binary was built without the cargo feature `test-hooks` (its marker text is
//!    absent), `NEEDED` only glibc/libgcc_s,
//!    `fmi2Instantiate` accepts the XML's GUID and rejects another, no `GLIBC_x.y` symbol
//!    version above the 2.17 baseline needed (`.gnu.version_r` read by [`elf`]; the highest one
//!    is reported).
//! 4. `documentation/index.html` (model, conventions, variables generated from the XML),
//!    `documentation/licenses/license.txt` (every crate linked into the binary with its licence
//!    texts, deduplicated: [`licenses`]).
//! 5. ZIP (deflate, forward slashes, no prefix, no symlinks, no ZIP64), then re-read and lint it.
//!
//! Options: `--update-model-description` (write render() to the checked-in file first),
//! `--skip-build` (package the existing `target/x86_64-unknown-linux-gnu/release/libomega_*_fmu.so`).
//!
//! The FMI 3.0 archives `target/fmu/fmi3/{OmegaCable,OmegaEnvironment}.fmu` (cdylibs
//! `omega-cable-fmu3`, `omega-environment-fmu3`, XML checked against
//! `modelDescription/fmi3/<id>.xml`, exports exactly the 75 `fmi3*` functions) are packaged by
//! the `fmi3` module with the helpers of this file.
//!
//! Longer than 800 lines because it is the whole packaging pipeline of the FMI 2.0 FMUs and
//! the SSP (build, binary checks, XML check, archive and lint, documentation, SSD); the FMI 3.0
//! archive is the first step of the split into one module per archive.

use std::collections::{BTreeMap, BTreeSet};
use std::fmt::Write as _;
use std::io::Write;
use std::path::{Path, PathBuf};
use std::process::{Command, ExitCode};

mod fmi3;

use fmi_importer::ModelDescription;
use fmi_importer::functions::{COMMON_FUNCTIONS, CS_FUNCTIONS, ME_FUNCTIONS};
use omega_cable::fmi::abi::TEST_HOOKS_MARKER;
use omega_cable::fmi::cable::CableFmu;
use omega_cable::fmi::environment::EnvironmentFmu;
use omega_cable::fmi::model::FmuModel;
use omega_cable::fmi::model_description::{guid_of, render_of};
use quick_xml::escape::escape;
use zip::CompressionMethod;
use zip::write::SimpleFileOptions;

mod elf;
mod licenses;
mod zigbuild;

type Error = Box<dyn std::error::Error>;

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

const INDEX_TEMPLATE: &str = include_str!("../assets/index.html");

/// One FMU of the workspace: its cdylib crate and its model.
struct FmuTarget {
    /// `modelIdentifier`.
    id: &'static str,
    /// The cdylib crate (`-p`).
    package: &'static str,
    /// The cdylib's file name in `target/x86_64-unknown-linux-gnu/release/`.
    library: &'static str,
    /// The generated modelDescription.xml.
    xml: String,
    guid: &'static str,
    /// The checked-in copy, relative to the workspace root.
    checked_in: &'static str,
}

fn fmu_targets() -> [FmuTarget; 2] {
    [
        FmuTarget {
            id: CableFmu::MODEL_IDENTIFIER,
            package: "omega-cable-fmu",
            library: "libomega_cable_fmu.so",
            xml: render_of::<CableFmu>(),
            guid: guid_of::<CableFmu>(),
            checked_in: "modelDescription/modelDescription.xml",
        },
        FmuTarget {
            id: EnvironmentFmu::MODEL_IDENTIFIER,
            package: "omega-environment-fmu",
            library: "libomega_environment_fmu.so",
            xml: render_of::<EnvironmentFmu>(),
            guid: guid_of::<EnvironmentFmu>(),
            checked_in: "modelDescription/OmegaEnvironment.xml",
        },
    ]
}

struct Paths {
    root: PathBuf,
    target: PathBuf,
}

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
    let metadata = cargo_metadata()?;
    let paths = Paths {
        root: PathBuf::from(json_str(&metadata, "workspace_root")?),
        target: PathBuf::from(json_str(&metadata, "target_directory")?),
    };

    // 1. Build the cdylibs against the glibc baseline (one cargo invocation: the omega-cable
    //    rlib is compiled once for both).
    if !skip_build {
        let cargo = std::env::var("CARGO").unwrap_or_else(|_| "cargo".into());
        let tools = zigbuild::find_tools(&paths.target)?;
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
            zigbuild::zigbuild_target(),
            args.join(" ")
        );
        let status = tools
            .command(&cargo, &args)
            .current_dir(&paths.root)
            .status()
            .map_err(|e| {
                format!(
                    "cannot run {} ({e}); {}",
                    tools.cargo_zigbuild.display(),
                    zigbuild::INSTALL_HINT
                )
            })?;
        if !status.success() {
            return Err(format!(
                "cargo zigbuild --release --target {} of the FMU crates failed ({status})",
                zigbuild::zigbuild_target()
            )
            .into());
        }
    }
    let mut cdylibs: Vec<(&str, String)> = fmu_targets()
        .iter()
        .map(|t| (t.package, format!("binaries/linux64/{}.so", t.id)))
        .collect();
    cdylibs.extend(fmi3::cdylibs());
    let licenses = licenses::collect(&paths.root, &metadata, &cdylibs)?;
    for t in fmu_targets() {
        package(&paths, &t, update, &licenses[t.package])?;
    }
    fmi3::package_all(&paths.root, &paths.target, update, &licenses)?;
    write_station_ssp(&paths)?;
    Ok(())
}

fn cargo_metadata() -> Result<serde_json::Value, Error> {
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

/// Check and package one FMU: `target/fmu/<id>.fmu`.
fn package(paths: &Paths, t: &FmuTarget, update: bool, license_txt: &[u8]) -> Result<(), Error> {
    let so_path = zigbuild::release_dir(&paths.target).join(t.library);
    let binary = std::fs::read(&so_path).map_err(|e| {
        format!(
            "cannot read {} ({e}); build it with `cargo run --release -p fmu-build` (without \
             --skip-build), which runs `cargo zigbuild --release --target {} --lib -p {}`",
            so_path.display(),
            zigbuild::zigbuild_target(),
            t.package
        )
    })?;

    // 2. modelDescription.xml.
    let xml = t.xml.clone();
    let checked_in_path = paths.root.join(t.checked_in);
    if update {
        std::fs::create_dir_all(checked_in_path.parent().ok_or("no parent")?)?;
        std::fs::write(&checked_in_path, &xml)?;
        println!("fmu-build: updated {}", checked_in_path.display());
    }
    let md = check_model_description(&xml, &checked_in_path, &paths.target, t)?;

    // 3. Binary checks.
    let binary_report = check_binary(&so_path, t)?;

    // 4. Documentation and licenses.
    let index_html = documentation_index(&md, &binary_report, t.id);
    if let Some(at) = index_html.find("{{") {
        let rest: String = index_html[at..].chars().take(40).collect();
        return Err(format!(
            "documentation/index.html: expected every placeholder filled but found {rest:?}"
        )
        .into());
    }

    // 5. The archive.
    let fmu_dir = paths.target.join("fmu");
    std::fs::create_dir_all(&fmu_dir)?;
    let fmu_path = fmu_dir.join(format!("{}.fmu", t.id));
    let entries: Vec<(String, Vec<u8>, u32)> = vec![
        ("modelDescription.xml".into(), xml.into_bytes(), 0o644),
        (format!("binaries/linux64/{}.so", t.id), binary, 0o755),
        (
            "documentation/index.html".into(),
            index_html.into_bytes(),
            0o644,
        ),
        (licenses::ENTRY.into(), license_txt.to_vec(), 0o644),
    ];
    write_zip(&fmu_path, &entries)?;
    lint_zip(&fmu_path, &format!("binaries/linux64/{}.so", t.id))?;

    println!("fmu-build: wrote {}", fmu_path.display());
    for (name, bytes, _) in &entries {
        println!("  {:>10} B  {name}", bytes.len());
    }
    println!("fmu-build: GUID {}", md.root_attr("guid"));
    print!("{}", binary_report.summary());
    Ok(())
}

/// Compare render() with the checked-in file, parse it and check its key attributes.
fn check_model_description(
    xml: &str,
    checked_in_path: &Path,
    target: &Path,
    t: &FmuTarget,
) -> Result<ModelDescription, Error> {
    if xml.trim().is_empty() {
        return Err(
            "omega_cable::fmi::model_description::render() returned an empty string \
                    (the FMI layer has not generated the XML yet)"
                .into(),
        );
    }
    let checked_in = std::fs::read_to_string(checked_in_path).unwrap_or_default();
    if checked_in != xml {
        let generated = target
            .join("fmu")
            .join(format!("{}.modelDescription.generated.xml", t.id));
        std::fs::create_dir_all(generated.parent().ok_or("no parent")?)?;
        std::fs::write(&generated, xml)?;
        let first_diff = checked_in
            .lines()
            .zip(xml.lines())
            .position(|(a, b)| a != b)
            .map_or_else(
                || "lengths differ".to_string(),
                |i| format!("first difference at line {}", i + 1),
            );
        return Err(format!(
            "modelDescription: render() differs from the checked-in {} ({first_diff}); \
             the generated text is in {}. If the change is intended, run \
             `cargo run --release -p fmu-build -- --update-model-description` and commit the file",
            checked_in_path.display(),
            generated.display()
        )
        .into());
    }
    let md = ModelDescription::parse(xml)?;
    let expect = |what: &str, expected: &str, actual: &str| -> Result<(), Error> {
        if expected == actual {
            Ok(())
        } else {
            Err(
                format!("modelDescription: expected {what} = {expected:?} but was {actual:?}")
                    .into(),
            )
        }
    };
    expect("fmiVersion", "2.0", md.root_attr("fmiVersion"))?;
    expect("guid", t.guid, md.root_attr("guid"))?;
    expect(
        "variableNamingConvention",
        "structured",
        md.root_attr("variableNamingConvention"),
    )?;
    let cs = md
        .co_simulation
        .as_ref()
        .ok_or("modelDescription: no <CoSimulation> element")?;
    expect(
        "CoSimulation/@modelIdentifier",
        t.id,
        cs.get("modelIdentifier").map_or("", String::as_str),
    )?;
    let me = md
        .model_exchange
        .as_ref()
        .ok_or("modelDescription: no <ModelExchange> element")?;
    expect(
        "ModelExchange/@modelIdentifier (same binary as CoSimulation)",
        t.id,
        me.get("modelIdentifier").map_or("", String::as_str),
    )?;
    let mut seen = BTreeSet::new();
    for v in &md.variables {
        if !seen.insert((v.var_type, v.value_reference)) {
            return Err(format!(
                "modelDescription: value reference {} used twice for type {}",
                v.value_reference,
                v.var_type.as_str()
            )
            .into());
        }
    }
    println!(
        "fmu-build: modelDescription.xml matches {} ({} variables)",
        checked_in_path.display(),
        md.variables.len()
    );
    Ok(md)
}

/// What the binary checks found.
struct BinaryReport {
    exported: Vec<String>,
    me_stubs_missing: Vec<String>,
    needed: Vec<String>,
    max_glibc: String,
}

impl BinaryReport {
    fn summary(&self) -> String {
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

fn tool_output(tool: &str, args: &[&str], file: &Path) -> Result<String, Error> {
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

fn check_binary(so_path: &Path, t: &FmuTarget) -> Result<BinaryReport, Error> {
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
    instantiate_smoke_test(so_path, t.guid)?;
    Ok(BinaryReport {
        exported,
        me_stubs_missing,
        needed,
        max_glibc,
    })
}

/// The binary's `NEEDED` libraries (only glibc's and libgcc_s allowed) and the highest
/// `GLIBC_x.y` version it needs (`.gnu.version_r`, [`elf`]), refused above the baseline.
fn dependencies_and_glibc(so_path: &Path) -> Result<(Vec<String>, String), Error> {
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
fn check_no_test_hooks(binary: &[u8]) -> Result<(), Error> {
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

fn esc(s: &str) -> String {
    escape(s).into_owned()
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

/// `documentation/index.html`: the template with the variable table generated from the XML.
fn documentation_index(md: &ModelDescription, binary: &BinaryReport, id: &str) -> String {
    let mut vars = String::new();
    let _ = writeln!(
        vars,
        "<table>\n<tr><th>name</th><th>VR</th><th>type</th><th>causality</th><th>variability</th>\
         <th>start</th><th>unit</th><th>display unit</th><th>min</th><th>max</th><th>description</th></tr>"
    );
    for v in &md.variables {
        let _ = writeln!(
            vars,
            "<tr><td><code>{}</code></td><td>{}</td><td>{}</td><td>{}</td><td>{}</td><td>{}</td>\
             <td>{}</td><td>{}</td><td>{}</td><td>{}</td><td>{}</td></tr>",
            esc(&v.name),
            v.value_reference,
            v.var_type.as_str(),
            esc(&v.causality),
            esc(&v.variability),
            esc(&v.start),
            esc(&v.unit),
            esc(&v.display_unit),
            esc(&v.min),
            esc(&v.max),
            esc(&v.description)
        );
    }
    vars.push_str("</table>\n");
    let mut units =
        String::from("<table>\n<tr><th>unit</th><th>SI base</th><th>display units</th></tr>\n");
    for u in &md.units {
        let _ = writeln!(
            units,
            "<tr><td><code>{}</code></td><td>{}</td><td>{}</td></tr>",
            esc(&u.name),
            esc(&u.base_unit),
            esc(&u.display_units.join("; "))
        );
    }
    units.push_str("</table>\n");
    let cs: BTreeMap<String, String> = md.co_simulation.clone().unwrap_or_default();
    let caps = cs
        .iter()
        .map(|(k, v)| format!("<li><code>{}</code> = {}</li>", esc(k), esc(v)))
        .collect::<Vec<_>>()
        .join("\n");
    let experiment = md
        .default_experiment
        .iter()
        .map(|(k, v)| format!("{}={}", esc(k), esc(v)))
        .collect::<Vec<_>>()
        .join(", ");
    INDEX_TEMPLATE
        .replace("{{MODEL_NAME}}", &esc(md.root_attr("modelName")))
        .replace("{{DESCRIPTION}}", &esc(md.root_attr("description")))
        .replace("{{GUID}}", &esc(md.root_attr("guid")))
        .replace("{{VERSION}}", &esc(md.root_attr("version")))
        .replace("{{GENERATION_TOOL}}", &esc(md.root_attr("generationTool")))
        .replace("{{MODEL_IDENTIFIER}}", id)
        .replace("{{CAPABILITIES}}", &caps)
        .replace("{{DEFAULT_EXPERIMENT}}", &experiment)
        .replace("{{LOG_CATEGORIES}}", &esc(&md.log_categories.join(", ")))
        .replace("{{UNITS}}", &units)
        .replace("{{VARIABLES}}", &vars)
        .replace("{{NEEDED}}", &esc(&binary.needed.join(", ")))
        .replace("{{MAX_GLIBC}}", &esc(&binary.max_glibc))
        .replace("{{GLIBC_BASELINE}}", &elf::GLIBC_BASELINE.to_string())
}

fn write_zip(path: &Path, entries: &[(String, Vec<u8>, u32)]) -> Result<(), Error> {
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
fn lint_zip(path: &Path, binary_entry: &str) -> Result<(), Error> {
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

/// Connectors of a component in the SSD: (name, kind, SSP type element, unit).
type SsdConnector = (String, &'static str, &'static str, Option<&'static str>);

fn vec3(base: &str, kind: &'static str, unit: &'static str) -> Vec<SsdConnector> {
    (1..=3)
        .map(|k| (format!("{base}[{k}]"), kind, "Real", Some(unit)))
        .collect()
}

/// `SystemStructure.ssd` (SSP 1.0) of the station: OmegaEnvironment's W_ext outputs connected
/// name to name to OmegaCable's inputs, units declared, OMSimulator's fixed-step master
/// annotation (360 s), and the reaction mode as a parameter binding whose `source` is the
/// external SSV file [`station_ssv_path`] (written by [`station_ssv`] into the same archive).
/// That layout is the one OMSimulator 3.0 exports and reads without "Wrong/deprecated content"
/// (it warns about an inline `<ssv:ParameterSet>` in `<ssd:ParameterValues>`), and libcosim
/// (applies it by default) and Ecos (applies it when the set is named, e.g. `--parameterSet
/// reactionMode2`) read it relative to the archive root, as SSP 1.0 resolves a relative URI
/// against the SSD's (tests/test_engines.py checks both engines on a mode-1 archive).
pub fn station_ssd(reaction_mode: i32) -> String {
    let mut env: Vec<SsdConnector> = Vec::new();
    env.extend(vec3("externalForce", "output", "N"));
    env.extend(vec3("externalTorque", "output", "N.m"));
    env.push(("illuminatedFraction".into(), "output", "Real", None));
    env.push(("eclipse".into(), "output", "Boolean", None));
    env.extend(vec3("srp.assemblyForce", "output", "N"));
    env.push(("reactionMode".into(), "parameter", "Integer", None));
    let mut cable: Vec<SsdConnector> = Vec::new();
    cable.extend(vec3("externalForce", "input", "N"));
    cable.extend(vec3("externalTorque", "input", "N.m"));
    for j in 1..=8 {
        cable.push((format!("cable[{j}].tension"), "output", "Real", Some("N")));
    }
    for j in 1..=8 {
        cable.push((format!("cable[{j}].length"), "output", "Real", Some("m")));
        cable.push((
            format!("cable[{j}].lengthRate"),
            "output",
            "Real",
            Some("m/s"),
        ));
    }
    cable.push(("tensionFeasible".into(), "output", "Boolean", None));
    cable.push(("tensionResidual".into(), "output", "Real", Some("N")));
    let connectors = |list: &[SsdConnector]| -> String {
        let mut out = String::new();
        for (name, kind, ty, unit) in list {
            let unit = unit.map_or(String::new(), |u| format!(" unit=\"{u}\""));
            let _ = writeln!(
                out,
                "          <ssd:Connector name=\"{}\" kind=\"{kind}\"><ssc:{ty}{unit}/></ssd:Connector>",
                esc(name)
            );
        }
        out
    };
    let mut connections = String::new();
    for base in ["externalForce", "externalTorque"] {
        for k in 1..=3 {
            let _ = writeln!(
                connections,
                "      <ssd:Connection startElement=\"environment\" startConnector=\"{base}[{k}]\" endElement=\"cable\" endConnector=\"{base}[{k}]\"/>"
            );
        }
    }
    format!(
        r#"<?xml version="1.0" encoding="UTF-8"?>
<ssd:SystemStructureDescription xmlns:ssc="http://ssp-standard.org/SSP1/SystemStructureCommon" xmlns:ssd="http://ssp-standard.org/SSP1/SystemStructureDescription" xmlns:ssv="http://ssp-standard.org/SSP1/SystemStructureParameterValues" xmlns:oms="https://raw.githubusercontent.com/OpenModelica/OMSimulator/master/schema/oms.xsd" name="OmegaStation" version="1.0" generationTool="fmu-build {version}">
  <ssd:System name="root" description="OMEGA station: the environment's solar-radiation-pressure wrench on the cable mechanism (SPEC 10)">
    <ssd:Elements>
      <ssd:Component name="environment" type="application/x-fmu-sharedlibrary" source="resources/OmegaEnvironment.fmu">
        <ssd:Connectors>
{env_connectors}        </ssd:Connectors>
        <ssd:ParameterBindings>
          <ssd:ParameterBinding source="{ssv}"/>
        </ssd:ParameterBindings>
      </ssd:Component>
      <ssd:Component name="cable" type="application/x-fmu-sharedlibrary" source="resources/OmegaCable.fmu">
        <ssd:Connectors>
{cable_connectors}        </ssd:Connectors>
      </ssd:Component>
    </ssd:Elements>
    <ssd:Connections>
{connections}    </ssd:Connections>
    <ssd:Annotations>
      <ssc:Annotation type="org.openmodelica">
        <oms:Annotations>
          <oms:SimulationInformation>
            <oms:FixedStepMaster description="oms-ma" stepSize="360" absoluteTolerance="0.0001" relativeTolerance="0.0001"/>
          </oms:SimulationInformation>
        </oms:Annotations>
      </ssc:Annotation>
    </ssd:Annotations>
  </ssd:System>
  <ssd:Units>
    <ssc:Unit name="N"><ssc:BaseUnit kg="1" m="1" s="-2"/></ssc:Unit>
    <ssc:Unit name="N.m"><ssc:BaseUnit kg="1" m="2" s="-2"/></ssc:Unit>
    <ssc:Unit name="m"><ssc:BaseUnit m="1"/></ssc:Unit>
    <ssc:Unit name="m/s"><ssc:BaseUnit m="1" s="-1"/></ssc:Unit>
  </ssd:Units>
  <ssd:DefaultExperiment startTime="0" stopTime="86400"/>
</ssd:SystemStructureDescription>
"#,
        version = env!("CARGO_PKG_VERSION"),
        env_connectors = connectors(&env),
        cable_connectors = connectors(&cable),
        ssv = station_ssv_path(reaction_mode),
    )
}

/// Archive path of the station's parameter set for `reaction_mode` (relative to the SSD).
pub fn station_ssv_path(reaction_mode: i32) -> String {
    format!("resources/reactionMode{reaction_mode}.ssv")
}

/// The SSV file (SSP 1.0 `SystemStructureParameterValues`) the SSD binds to the environment:
/// one named set, `reactionMode<mode>`, holding `reactionMode`.
pub fn station_ssv(reaction_mode: i32) -> String {
    format!(
        r#"<?xml version="1.0" encoding="UTF-8"?>
<ssv:ParameterSet xmlns:ssv="http://ssp-standard.org/SSP1/SystemStructureParameterValues" version="1.0" name="reactionMode{reaction_mode}">
  <ssv:Parameters>
    <ssv:Parameter name="reactionMode"><ssv:Integer value="{reaction_mode}"/></ssv:Parameter>
  </ssv:Parameters>
</ssv:ParameterSet>
"#
    )
}

/// `target/systems/OmegaStation.ssp`: the SSD and the two FMUs just built (never a stale copy).
fn write_station_ssp(paths: &Paths) -> Result<(), Error> {
    let fmu_dir = paths.target.join("fmu");
    let mode = 2;
    let mut entries: Vec<(String, Vec<u8>, u32)> = vec![
        (
            "SystemStructure.ssd".into(),
            station_ssd(mode).into_bytes(),
            0o644,
        ),
        (
            station_ssv_path(mode),
            station_ssv(mode).into_bytes(),
            0o644,
        ),
    ];
    for id in [EnvironmentFmu::MODEL_IDENTIFIER, CableFmu::MODEL_IDENTIFIER] {
        let fmu = std::fs::read(fmu_dir.join(format!("{id}.fmu")))?;
        entries.push((format!("resources/{id}.fmu"), fmu, 0o644));
    }
    let dir = paths.target.join("systems");
    std::fs::create_dir_all(&dir)?;
    let path = dir.join("OmegaStation.ssp");
    write_zip(&path, &entries)?;
    println!(
        "fmu-build: wrote {} (SSP 1.0: environment -> cable, reaction mode {mode} in {})",
        path.display(),
        station_ssv_path(mode)
    );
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

    #[test]
    fn station_parameter_set_is_an_external_named_ssv() {
        for mode in [1, 2] {
            let ssd = station_ssd(mode);
            assert!(
                !ssd.contains("<ssd:ParameterValues"),
                "no inline set (OMSimulator: deprecated)"
            );
            let binding = format!(
                "<ssd:ParameterBinding source=\"{}\"/>",
                station_ssv_path(mode)
            );
            assert_eq!(ssd.matches(&binding).count(), 1, "{ssd}");
            let ssv = station_ssv(mode);
            assert!(ssv.contains(&format!("name=\"reactionMode{mode}\"")));
            assert!(ssv.contains(&format!(
                "<ssv:Parameter name=\"reactionMode\"><ssv:Integer value=\"{mode}\"/>"
            )));
        }
    }
}

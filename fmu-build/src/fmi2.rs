//! The FMI 2.0 archives `target/fmu/OmegaCable.fmu` and `target/fmu/OmegaEnvironment.fmu`:
//! `modelDescription.xml` (= [`omega_cable::fmi::model_description::render_of`], byte for byte
//! the checked-in copy, parsed back and its key attributes checked), the binary checks of
//! [`crate::binary`], `documentation/index.html` (variables and units from the XML),
//! `documentation/licenses/license.txt` ([`crate::licenses`]), then the ZIP, linted.

use std::collections::{BTreeMap, BTreeSet};
use std::fmt::Write as _;
use std::path::Path;

use fmi_importer::ModelDescription;
use omega_cable::fmi::cable::CableFmu;
use omega_cable::fmi::environment::EnvironmentFmu;
use omega_cable::fmi::model::FmuModel;
use omega_cable::fmi::model_description::{guid_of, render_of};

use crate::archive::{Entry, lint_zip, write_zip};
use crate::binary::{BinaryReport, check_binary};
use crate::paths::Paths;
use crate::{Error, elf, esc, licenses, zigbuild};

const INDEX_TEMPLATE: &str = include_str!("../assets/index.html");

/// One FMU of the workspace: its cdylib crate and its model.
pub struct FmuTarget {
    /// `modelIdentifier`.
    pub id: &'static str,
    /// The cdylib crate (`-p`).
    pub package: &'static str,
    /// The cdylib's file name in `target/x86_64-unknown-linux-gnu/release/`.
    pub library: &'static str,
    /// The generated modelDescription.xml.
    pub xml: String,
    pub guid: &'static str,
    /// The checked-in copy, relative to the workspace root.
    pub checked_in: &'static str,
}

pub fn fmu_targets() -> [FmuTarget; 2] {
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

/// (package, archive path of the binary) of each FMI 2.0 cdylib, for [`crate::licenses`].
pub fn cdylibs() -> Vec<(&'static str, String)> {
    fmu_targets()
        .iter()
        .map(|t| (t.package, format!("binaries/linux64/{}.so", t.id)))
        .collect()
}

/// Check and package one FMU: `target/fmu/<id>.fmu`.
pub fn package(
    paths: &Paths,
    t: &FmuTarget,
    update: bool,
    license_txt: &[u8],
) -> Result<(), Error> {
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
    let binary_report = check_binary(&so_path, t.guid)?;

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
    let entries: Vec<Entry> = vec![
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

//! The FMI 3.0 archives `target/fmu/fmi3/OmegaCable.fmu` and `…/OmegaEnvironment.fmu`:
//! 1. `modelDescription.xml` = [`omega_cable::fmi::fmi3::model_description::render_of`], equal
//!    byte for byte to the checked-in `modelDescription/fmi3/<id>.xml`, parsed back with
//!    the importer's FMI 3.0 reader (fmiVersion 3.0, token, modelIdentifier, unique VRs, as
//!    many values as FMI 2.0 scalars);
//! 2. the binary `libomega_cable_fmu3.so` / `libomega_environment_fmu3.so` (cdylibs
//!    `omega-cable-fmu3`, `omega-environment-fmu3`) exports exactly the 75
//!    `fmi3*` functions, contains no test-hooks marker, needs only glibc/libgcc_s, and
//!    `fmi3InstantiateCoSimulation` accepts the XML's token and refuses another;
//! 3. `documentation/index.html` (variables from the XML) and `documentation/licenses/license.txt`
//!    (the crates linked into this cdylib and their licence texts: [`crate::licenses`]);
//! 4. ZIP with `binaries/x86_64-linux/OmegaCable.so` (FMI 3.0 platform tuple), linted.

use std::collections::{BTreeMap, BTreeSet};
use std::fmt::Write as _;
use std::path::Path;

use fmi_importer::fmi3::{Binary3, ModelDescription3};
use fmi_importer::functions::FMI3_FUNCTIONS;
use omega_cable::fmi::cable::CableFmu;
use omega_cable::fmi::environment::EnvironmentFmu;
use omega_cable::fmi::fmi3::model_description::{render_of, token_of};
use omega_cable::fmi::model::FmuModel;
use omega_cable::fmi::model_description as fmi2;

use crate::archive::{Entry, lint_zip, write_zip};
use crate::binary::{check_no_test_hooks, dependencies_and_glibc, tool_output};
use crate::{Error, esc};

const PLATFORM: &str = "x86_64-linux";

/// One FMI 3.0 archive: its model's identifier, cdylib and generated XML. Built from the
/// concrete models only (no generic bound on the FMI layer's traits).
struct Fmi3Target {
    /// `modelIdentifier`.
    id: &'static str,
    /// The cdylib crate (`-p`).
    package: &'static str,
    /// `render_of` of the model.
    xml: String,
    /// `token_of` of the model.
    token: &'static str,
    /// The number of scalars of the model's FMI 2.0 XML (the FMI 3.0 values must match it).
    scalars: usize,
}

fn targets() -> Result<[Fmi3Target; 2], Error> {
    let scalars = |xml: &str| -> Result<usize, Error> {
        Ok(fmi_importer::ModelDescription::parse(xml)?.variables.len())
    };
    Ok([
        Fmi3Target {
            id: CableFmu::MODEL_IDENTIFIER,
            package: "omega-cable-fmu3",
            xml: render_of::<CableFmu>(),
            token: token_of::<CableFmu>(),
            scalars: scalars(&fmi2::render_of::<CableFmu>())?,
        },
        Fmi3Target {
            id: EnvironmentFmu::MODEL_IDENTIFIER,
            package: "omega-environment-fmu3",
            xml: render_of::<EnvironmentFmu>(),
            token: token_of::<EnvironmentFmu>(),
            scalars: scalars(&fmi2::render_of::<EnvironmentFmu>())?,
        },
    ])
}

/// Check and package both FMI 3.0 archives.
pub fn package_all(
    root: &Path,
    target: &Path,
    update: bool,
    licenses: &BTreeMap<String, Vec<u8>>,
) -> Result<(), Error> {
    for t in targets()? {
        let license_txt = licenses
            .get(t.package)
            .ok_or_else(|| format!("no licence file collected for {}", t.package))?;
        package(root, target, update, license_txt, t)?;
    }
    Ok(())
}

/// (package, archive path of the binary) of each FMI 3.0 cdylib, for [`crate::licenses`].
pub fn cdylibs() -> Vec<(&'static str, String)> {
    [
        ("omega-cable-fmu3", CableFmu::MODEL_IDENTIFIER),
        ("omega-environment-fmu3", EnvironmentFmu::MODEL_IDENTIFIER),
    ]
    .into_iter()
    .map(|(package, id)| (package, format!("binaries/{PLATFORM}/{id}.so")))
    .collect()
}

/// Check and package the FMI 3.0 archive of `t` from the cdylib `lib<crate name>.so`.
fn package(
    root: &Path,
    target: &Path,
    update: bool,
    license_txt: &[u8],
    t: Fmi3Target,
) -> Result<(), Error> {
    let id = t.id;
    let crate_name = t.package.replace('-', "_");
    let so_path = crate::zigbuild::release_dir(target).join(format!("lib{crate_name}.so"));
    let binary = std::fs::read(&so_path).map_err(|e| {
        format!(
            "cannot read {} ({e}); build it with `cargo build --release --lib -p {}`",
            so_path.display(),
            t.package
        )
    })?;
    let xml = t.xml;
    let checked_in = root.join(format!("modelDescription/fmi3/{id}.xml"));
    if update {
        std::fs::create_dir_all(checked_in.parent().ok_or("no parent")?)?;
        std::fs::write(&checked_in, &xml)?;
        println!("fmu-build: updated {}", checked_in.display());
    }
    if std::fs::read_to_string(&checked_in).unwrap_or_default() != xml {
        return Err(format!(
            "modelDescription (FMI 3.0): render_of::<{id}>() differs from the checked-in {}; \
             if intended run `OMEGA_UPDATE_MODEL_DESCRIPTION=1 cargo test --test fmi3_model_description` \
             (or `cargo run --release -p fmu-build -- --update-model-description`) and commit it",
            checked_in.display()
        )
        .into());
    }
    let md = ModelDescription3::parse(&xml)?;
    let expect = |what: &str, expected: &str, actual: Option<&str>| -> Result<(), Error> {
        match actual {
            Some(a) if a == expected => Ok(()),
            a => Err(format!(
                "modelDescription (FMI 3.0): expected {what} = {expected:?} but was {a:?}"
            )
            .into()),
        }
    };
    expect(
        "fmiVersion",
        "3.0",
        md.root.get("fmiVersion").map(String::as_str),
    )?;
    expect("instantiationToken", t.token, Some(md.token()))?;
    expect("CoSimulation/@modelIdentifier", id, md.model_identifier())?;
    let mut seen = BTreeSet::new();
    for v in &md.variables {
        if !seen.insert(v.value_reference) {
            return Err(format!(
                "modelDescription (FMI 3.0): value reference {} used twice",
                v.value_reference
            )
            .into());
        }
    }
    let values: usize = md.variables.iter().map(|v| v.len).sum();
    let scalars = t.scalars;
    if values != scalars {
        return Err(format!(
            "modelDescription (FMI 3.0): expected {scalars} values (the FMI 2.0 scalars) but the \
             importer reads {values}"
        )
        .into());
    }
    println!(
        "fmu-build: FMI 3.0 modelDescription.xml matches {} ({} variables, {} values)",
        checked_in.display(),
        md.variables.len(),
        md.variables.iter().map(|v| v.len).sum::<usize>()
    );

    // binary
    let defined = tool_output("nm", &["-D", "--defined-only", "--format=posix"], &so_path)?;
    let exported: BTreeSet<String> = defined
        .lines()
        .filter_map(|l| l.split_whitespace().next())
        .map(|s| s.split('@').next().unwrap_or(s).to_string())
        .collect();
    let expected: BTreeSet<String> = FMI3_FUNCTIONS.iter().map(|s| s.to_string()).collect();
    if exported != expected {
        let extra: Vec<&String> = exported.difference(&expected).collect();
        let missing: Vec<&String> = expected.difference(&exported).collect();
        return Err(format!(
            "FMI 3.0 binary: expected exactly the 75 fmi3* functions of fmi3Functions.h; \
             unexpected {extra:?}, missing {missing:?}"
        )
        .into());
    }
    check_no_test_hooks(&binary)?;
    let (needed, max_glibc) = dependencies_and_glibc(&so_path)?;
    {
        let b = Binary3::load(&so_path).map_err(|e| format!("FMI 3.0 binary: {e}"))?;
        if let Err(e) = b.instantiate("fmu-build", t.token, "/tmp/", false) {
            return Err(
                format!("FMI 3.0 binary: refused the XML's instantiationToken ({e})").into(),
            );
        }
        if b.instantiate(
            "fmu-build",
            "{00000000-0000-0000-0000-000000000000}",
            "/tmp/",
            false,
        )
        .is_ok()
        {
            return Err(
                "FMI 3.0 binary: accepted a wrong instantiationToken; expected NULL".into(),
            );
        }
        b.keep_loaded();
    }

    let index = documentation(&md, &needed, &max_glibc);
    let dir = target.join("fmu").join("fmi3");
    std::fs::create_dir_all(&dir)?;
    let fmu_path = dir.join(format!("{id}.fmu"));
    let binary_entry = format!("binaries/{PLATFORM}/{id}.so");
    let entries: Vec<Entry> = vec![
        ("modelDescription.xml".into(), xml.into_bytes(), 0o644),
        (binary_entry.clone(), binary, 0o755),
        ("documentation/index.html".into(), index.into_bytes(), 0o644),
        (crate::licenses::ENTRY.into(), license_txt.to_vec(), 0o644),
    ];
    write_zip(&fmu_path, &entries)?;
    lint_zip(&fmu_path, &binary_entry)?;
    println!(
        "fmu-build: wrote {} (FMI 3.0 co-simulation)",
        fmu_path.display()
    );
    println!("fmu-build: instantiationToken {}", md.token());
    println!(
        "fmu-build: FMI 3.0 binary exports the 75 fmi3* functions; NEEDED {}; highest GLIBC symbol version required: {max_glibc}",
        needed.join(", ")
    );
    Ok(())
}

fn documentation(md: &ModelDescription3, needed: &[String], max_glibc: &str) -> String {
    let mut rows = String::new();
    for v in &md.variables {
        let _ = writeln!(
            rows,
            "<tr><td><code>{}</code></td><td>{}</td><td>{}</td><td>{}</td><td>{}</td><td>{}</td><td>{}</td><td>{}</td><td>{}</td></tr>",
            esc(&v.name),
            v.value_reference,
            esc(&v.type_name),
            if v.array {
                v.len.to_string()
            } else {
                String::new()
            },
            esc(&v.causality),
            esc(&v.variability),
            esc(&v.start),
            esc(&v.unit),
            esc(&v.description)
        );
    }
    // The array sizes as the table declares them (per-cable quantities, vectors of 3, …).
    let mut by_len: BTreeMap<usize, Vec<&str>> = BTreeMap::new();
    for v in md.variables.iter().filter(|v| v.array) {
        by_len.entry(v.len).or_default().push(&v.name);
    }
    let arrays: String = by_len
        .iter()
        .rev()
        .map(|(len, names)| {
            let list: Vec<String> = names
                .iter()
                .map(|n| format!("<code>{}</code>", esc(n)))
                .collect();
            format!("Arrays of {len}: {}. ", list.join(", "))
        })
        .collect();
    format!(
        "<!DOCTYPE html>\n<html><head><meta charset=\"utf-8\"><title>{name} (FMI 3.0)</title></head><body>\n\
         <h1>{name} — FMI 3.0 co-simulation</h1>\n<p>{desc}</p>\n\
         <p>instantiationToken <code>{token}</code>, generated by {tool}. Binary \
         <code>binaries/{PLATFORM}/{id}.so</code>: NEEDED {needed}; highest GLIBC symbol version {glibc}.</p>\n\
         <p>{arrays}The same model and semantics as the FMI 2.0 archive <code>{id}.fmu</code> \
         (one scalar per array element there).</p>\n\
         <table>\n<tr><th>name</th><th>VR</th><th>type</th><th>dimension</th><th>causality</th><th>variability</th><th>start</th><th>unit</th><th>description</th></tr>\n{rows}</table>\n</body></html>\n",
        name = esc(md.root.get("modelName").map_or("", String::as_str)),
        desc = esc(md.root.get("description").map_or("", String::as_str)),
        token = esc(md.token()),
        tool = esc(md.root.get("generationTool").map_or("", String::as_str)),
        id = esc(md.model_identifier().unwrap_or("")),
        needed = esc(&needed.join(", ")),
        glibc = esc(max_glibc),
    )
}

//! An extracted `.fmu` archive ([`Fmu`]): model description + binary by `modelIdentifier`.

use std::path::{Path, PathBuf};

use crate::{Binary, Error, Instance, ModelDescription, Result, platform};

/// A loaded FMU: the extracted archive, its model description and the loaded binary.
pub struct Fmu {
    /// Where the archive was extracted (removed on drop).
    pub dir: tempfile::TempDir,
    /// The parsed `modelDescription.xml`.
    pub md: ModelDescription,
    /// The raw XML text.
    pub xml: String,
    /// The binary `binaries/<platform>/<modelIdentifier>.<ext>`.
    pub binary: Binary,
}

/// `$CARGO_TARGET_DIR/fmu/<model_identifier>.fmu` if that variable is set, else
/// `<this workspace>/target/fmu/<model_identifier>.fmu`: where `fmu-build` writes the FMUs of
/// this workspace.
pub fn packaged_fmu(model_identifier: &str) -> PathBuf {
    let target = std::env::var_os("CARGO_TARGET_DIR")
        .map(PathBuf::from)
        .unwrap_or_else(|| Path::new(env!("CARGO_MANIFEST_DIR")).join("../target"));
    target.join("fmu").join(format!("{model_identifier}.fmu"))
}

/// Unzip the ZIP archive at `path` (an FMU, an SSP) into a new temporary directory.
pub(crate) fn extract(path: &Path) -> Result<tempfile::TempDir> {
    let dir = tempfile::tempdir().map_err(|e| Error::new(format!("tempdir: {e}")))?;
    let file =
        std::fs::File::open(path).map_err(|e| Error::new(format!("{}: {e}", path.display())))?;
    let mut archive = zip::ZipArchive::new(file)
        .map_err(|e| Error::new(format!("{}: not a ZIP archive: {e}", path.display())))?;
    archive
        .extract(dir.path())
        .map_err(|e| Error::new(format!("cannot extract {}: {e}", path.display())))?;
    Ok(dir)
}

/// Unzip the FMU archive at `path` into a temporary directory and read its
/// `modelDescription.xml` (any FMI version).
pub(crate) fn unpack(path: &Path) -> Result<(tempfile::TempDir, String)> {
    if !path.exists() {
        return Err(Error::new(format!(
            "{} not found: run `cargo run --release -p fmu-build` first",
            path.display()
        )));
    }
    let dir = extract(path)?;
    let xml = std::fs::read_to_string(dir.path().join("modelDescription.xml"))
        .map_err(|e| Error::new(format!("{}: modelDescription.xml: {e}", path.display())))?;
    Ok((dir, xml))
}

/// The co-simulation binary of an unpacked FMU in `dir`: `binaries/<platform>/<id>.so`, `id`
/// the XML's `CoSimulation/@modelIdentifier` (both standards).
pub(crate) fn binary_path(
    dir: &Path,
    id: Option<&str>,
    platform: &str,
) -> Result<std::path::PathBuf> {
    let id = id.ok_or_else(|| {
        Error::new("modelDescription.xml: expected CoSimulation/@modelIdentifier but found none")
    })?;
    Ok(dir
        .join("binaries")
        .join(platform)
        .join(format!("{id}{}", std::env::consts::DLL_SUFFIX)))
}

impl Fmu {
    /// Unzip `path`, read its `modelDescription.xml` and load the co-simulation binary named by
    /// `CoSimulation/@modelIdentifier`.
    pub fn load(path: &Path) -> Result<Fmu> {
        let (dir, xml) = unpack(path)?;
        let md = ModelDescription::parse(&xml).map_err(|e| Error::new(e.to_string()))?;
        let so = binary_path(dir.path(), md.model_identifier(), platform())?;
        let binary = Binary::load(&so)?;
        Ok(Fmu {
            dir,
            md,
            xml,
            binary,
        })
    }

    /// The value reference of a variable by name.
    pub fn vr(&self, name: &str) -> Result<u32> {
        self.md.value_reference(name).ok_or_else(|| {
            Error::new(format!(
                "modelDescription.xml has no variable named {name:?}"
            ))
        })
    }

    /// The resource location URI of the extracted archive.
    pub fn resource_uri(&self) -> String {
        format!("file://{}/resources", self.dir.path().display())
    }

    /// Instantiate a co-simulation instance with `loggingOn = true`.
    pub fn instantiate(&self, name: &str) -> Result<Instance<'_>> {
        self.instantiate_with(name, true, false)
    }

    /// Instantiate with the XML's GUID, explicit `loggingOn` and stderr echo of the log.
    pub fn instantiate_with(
        &self,
        name: &str,
        logging_on: bool,
        echo: bool,
    ) -> Result<Instance<'_>> {
        let mut inst = self.binary.instantiate(
            name,
            self.md.guid(),
            &self.resource_uri(),
            logging_on,
            echo,
        )?;
        inst.md = Some(&self.md);
        Ok(inst)
    }

    /// Instantiate for Model Exchange (`loggingOn = true`); the FMU must declare
    /// `<ModelExchange>` with the modelIdentifier of the loaded binary.
    pub fn instantiate_model_exchange(&self, name: &str) -> Result<Instance<'_>> {
        let me = self.md.model_exchange_identifier().ok_or_else(|| {
            Error::new("modelDescription.xml declares no <ModelExchange>: not a Model Exchange FMU")
        })?;
        if Some(me) != self.md.model_identifier() {
            return Err(Error::new(format!(
                "ModelExchange/@modelIdentifier {me:?} differs from the loaded binary's {:?}",
                self.md.model_identifier()
            )));
        }
        let mut inst = self.binary.instantiate_as(
            crate::FmuType::ModelExchange,
            name,
            self.md.guid(),
            &self.resource_uri(),
            true,
            false,
        )?;
        inst.md = Some(&self.md);
        Ok(inst)
    }

    /// See [`Binary::keep_loaded`].
    pub fn keep_loaded(self) {
        self.binary.keep_loaded();
    }
}

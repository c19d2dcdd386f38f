//! A fixed-step FMI 2.0 co-simulation master **as strict as OMSimulator 3.0** ([`StrictMaster`]),
//! for FMUs alone and for SSP 1.0 systems ([`Ssd`]).
//!
//! OMSimulator cannot be installed where the tests run (its PyPI package downloads binaries),
//! so this master reproduces what it does with statuses and values, as observed on the station
//! (`shared/notes/ssp-rules.md`, "How real masters treat statuses and schedules"):
//! - any status other than `fmi2OK` from `fmi2DoStep` ends the run ("fmi2_doStep failed");
//!   `fmi2Discard` ends it too;
//! - every non-String variable is fetched after every step (OMSimulator records them all as
//!   signals), and any status other than `fmi2OK` from a get ends the run ("failed to fetch
//!   variable …"), as does a NaN or ±inf Real;
//! - a non-OK status from any set, from the initialization calls or from a parameter binding
//!   ends the run too;
//! - the system is initialized OMSimulator's way: every instance in initialization mode, the
//!   SSD's parameter bindings (inline or an external `.ssv`) applied, the connected outputs
//!   copied to the inputs, then `fmi2ExitInitializationMode`;
//! - each step: `fmi2DoStep` of every component in SSD order (Jacobi), then every signal
//!   fetched and the connections applied.
//!
//! A failure is an [`Error`] whose message starts with the time and the call, like
//! OMSimulator's log line.

use std::collections::HashMap;
use std::ffi::c_int;
use std::path::{Path, PathBuf};

use quick_xml::Reader;
use quick_xml::events::{BytesStart, Event};

use crate::{Error, Fmu, Instance, Result, Status, VariableType};

/// A start value of a parameter binding.
#[derive(Debug, Clone, Copy, PartialEq)]
pub enum StartValue {
    /// `ssv:Real`.
    Real(f64),
    /// `ssv:Integer` (and `ssv:Enumeration`'s integer).
    Integer(i32),
    /// `ssv:Boolean`.
    Boolean(bool),
}

/// One `ssd:Component` of the root system.
#[derive(Debug, Clone, PartialEq)]
pub struct SsdComponent {
    /// `name`.
    pub name: String,
    /// `source` (path of the FMU inside the `.ssp`).
    pub source: String,
    /// The parameter bindings, in document order (inline sets and external `.ssv` files).
    pub parameters: Vec<(String, StartValue)>,
}

/// One `ssd:Connection`: (startElement, startConnector) → (endElement, endConnector).
#[derive(Debug, Clone, PartialEq)]
pub struct SsdConnection {
    /// `startElement`.
    pub from_element: String,
    /// `startConnector`.
    pub from_connector: String,
    /// `endElement`.
    pub to_element: String,
    /// `endConnector`.
    pub to_connector: String,
}

/// What the master reads of `SystemStructure.ssd`.
#[derive(Debug, Clone, PartialEq, Default)]
pub struct Ssd {
    /// The components of the root system.
    pub components: Vec<SsdComponent>,
    /// The connections of the root system.
    pub connections: Vec<SsdConnection>,
    /// OMSimulator's `oms:FixedStepMaster/@stepSize`, if annotated.
    pub step_size: Option<f64>,
    /// `ssd:DefaultExperiment/@startTime`, `@stopTime`.
    pub start_time: Option<f64>,
    /// See `start_time`.
    pub stop_time: Option<f64>,
}

fn attr(e: &BytesStart<'_>, key: &str) -> Option<String> {
    e.attributes()
        .flatten()
        .find(|a| a.key.into_inner() == key)
        .and_then(|a| {
            a.normalized_value(quick_xml::XmlVersion::Implicit1_0)
                .ok()
                .map(|v| v.into_owned())
        })
}

fn number<T: std::str::FromStr>(what: &str, text: Option<String>) -> Result<T> {
    let text = text.ok_or_else(|| Error::new(format!("{what}: attribute missing")))?;
    text.trim()
        .parse()
        .map_err(|_| Error::new(format!("{what}: expected a number but was {text:?}")))
}

/// The `ssv:Parameter` elements of an SSV document (or of an inline `ssv:ParameterSet`).
fn ssv_parameters(xml: &str) -> Result<Vec<(String, StartValue)>> {
    let mut reader = Reader::from_str(xml);
    let mut out = Vec::new();
    let mut name: Option<String> = None;
    loop {
        match reader.read_event() {
            Ok(Event::Start(e) | Event::Empty(e)) => {
                let tag = e.name().into_inner().to_string();
                match tag.as_str() {
                    "ssv:Parameter" => name = attr(&e, "name"),
                    "ssv:Real" | "ssv:Integer" | "ssv:Enumeration" | "ssv:Boolean" => {
                        let n = name.clone().ok_or_else(|| {
                            Error::new("ssv: a value outside an ssv:Parameter".to_string())
                        })?;
                        let what = format!("ssv:Parameter {n:?}");
                        let value = match tag.as_str() {
                            "ssv:Real" => StartValue::Real(number(&what, attr(&e, "value"))?),
                            "ssv:Boolean" => StartValue::Boolean(
                                attr(&e, "value").is_some_and(|v| v == "true" || v == "1"),
                            ),
                            _ => StartValue::Integer(number(&what, attr(&e, "value"))?),
                        };
                        out.push((n, value));
                    }
                    _ => {}
                }
            }
            Ok(Event::Eof) => break,
            Err(e) => return Err(Error::new(format!("ssv: {e}"))),
            _ => {}
        }
    }
    Ok(out)
}

impl Ssd {
    /// Parse `SystemStructure.ssd`; external `.ssv` files of parameter bindings are read from
    /// `root` (the unpacked `.ssp`).
    pub fn parse(xml: &str, root: &Path) -> Result<Ssd> {
        let mut reader = Reader::from_str(xml);
        let mut ssd = Ssd::default();
        let mut depth_in_binding: Option<usize> = None;
        let mut binding_start = 0usize;
        let mut depth = 0usize;
        loop {
            let position = reader.buffer_position() as usize;
            match reader.read_event() {
                Ok(Event::Start(e)) => {
                    depth += 1;
                    Self::element(&mut ssd, &e, root)?;
                    if e.name().into_inner() == "ssd:ParameterBinding"
                        && attr(&e, "source").is_none()
                    {
                        depth_in_binding = Some(depth);
                        binding_start = position;
                    }
                }
                Ok(Event::Empty(e)) => Self::element(&mut ssd, &e, root)?,
                Ok(Event::End(e)) => {
                    if depth_in_binding == Some(depth)
                        && e.name().into_inner() == "ssd:ParameterBinding"
                    {
                        let end = reader.buffer_position() as usize;
                        let inline = ssv_parameters(&xml[binding_start..end])?;
                        if let Some(c) = ssd.components.last_mut() {
                            c.parameters.extend(inline);
                        }
                        depth_in_binding = None;
                    }
                    depth = depth.saturating_sub(1);
                }
                Ok(Event::Eof) => break,
                Err(e) => return Err(Error::new(format!("SystemStructure.ssd: {e}"))),
                _ => {}
            }
        }
        Ok(ssd)
    }

    fn element(ssd: &mut Ssd, e: &BytesStart<'_>, root: &Path) -> Result<()> {
        match e.name().into_inner() {
            "ssd:Component" => ssd.components.push(SsdComponent {
                name: attr(e, "name").unwrap_or_default(),
                source: attr(e, "source").unwrap_or_default(),
                parameters: Vec::new(),
            }),
            "ssd:ParameterBinding" => {
                if let Some(source) = attr(e, "source") {
                    let path = root.join(&source);
                    let text = std::fs::read_to_string(&path).map_err(|err| {
                        Error::new(format!("ParameterBinding source {source:?}: {err}"))
                    })?;
                    let parameters = ssv_parameters(&text)?;
                    if let Some(c) = ssd.components.last_mut() {
                        c.parameters.extend(parameters);
                    }
                }
            }
            "ssd:Connection" => ssd.connections.push(SsdConnection {
                from_element: attr(e, "startElement").unwrap_or_default(),
                from_connector: attr(e, "startConnector").unwrap_or_default(),
                to_element: attr(e, "endElement").unwrap_or_default(),
                to_connector: attr(e, "endConnector").unwrap_or_default(),
            }),
            "oms:FixedStepMaster" => {
                ssd.step_size = Some(number(
                    "oms:FixedStepMaster/@stepSize",
                    attr(e, "stepSize"),
                )?)
            }
            "ssd:DefaultExperiment" => {
                ssd.start_time = attr(e, "startTime").and_then(|v| v.parse().ok());
                ssd.stop_time = attr(e, "stopTime").and_then(|v| v.parse().ok());
            }
            _ => {}
        }
        Ok(())
    }
}

/// Every signal of one component after a step (or after initialization).
#[derive(Debug, Clone, PartialEq, Default)]
pub struct Signals {
    /// Real variables by name.
    pub reals: HashMap<String, f64>,
    /// Integer variables by name (Integer and Enumeration).
    pub integers: HashMap<String, i32>,
    /// Boolean variables by name.
    pub booleans: HashMap<String, bool>,
}

/// One row of a run: the time and every component's signals.
#[derive(Debug, Clone, PartialEq)]
pub struct Row {
    /// The communication point (s).
    pub time: f64,
    /// Signals by component name.
    pub signals: HashMap<String, Signals>,
}

impl Row {
    /// A Real signal `component.variable`.
    pub fn real(&self, component: &str, name: &str) -> Option<f64> {
        self.signals.get(component)?.reals.get(name).copied()
    }
    /// A Boolean signal `component.variable`.
    pub fn boolean(&self, component: &str, name: &str) -> Option<bool> {
        self.signals.get(component)?.booleans.get(name).copied()
    }
}

/// The variables of one type: names and value references.
#[derive(Debug, Default)]
struct Typed {
    names: Vec<String>,
    vrs: Vec<u32>,
}

struct Component<'a> {
    name: String,
    instance: Instance<'a>,
    reals: Typed,
    integers: Typed,
    booleans: Typed,
}

/// A component of [`StrictMaster::new`]: its name, its FMU and its start values.
pub type ComponentSpec<'s, 'a> = (&'s str, &'a Fmu, &'s [(String, StartValue)]);

/// An external input: (component, variable) set to a value before every step.
pub type Stimulus<'f> = dyn FnMut(f64) -> Vec<(String, String, f64)> + 'f;

/// The strict master over loaded FMUs (see the module docs). Build it with
/// [`StrictMaster::new`] from `(component name, FMU, start values)` and the connections, or
/// from an `.ssp` with [`SspSystem`].
pub struct StrictMaster<'a> {
    components: Vec<Component<'a>>,
    connections: Vec<(usize, u32, usize, u32)>,
}

fn ok(what: String, raw: c_int, instance: &Instance<'_>) -> Result<()> {
    match Status::from_raw(raw) {
        Some(Status::Ok) => Ok(()),
        _ => Err(crate::states::failure(
            &instance.sink,
            &what,
            raw,
            &format!("{raw} (not fmi2OK)"),
        )),
    }
}

impl<'a> StrictMaster<'a> {
    /// Instantiate every component (`loggingOn = true`), put it in initialization mode at
    /// `start`, apply its start values, apply the connections, leave initialization mode.
    pub fn new(
        components: &[ComponentSpec<'_, 'a>],
        connections: &[SsdConnection],
        start: f64,
    ) -> Result<StrictMaster<'a>> {
        let mut built = Vec::new();
        for (name, fmu, _) in components {
            let instance = fmu.instantiate(name)?;
            let mut typed: [Typed; 3] = Default::default();
            for v in &fmu.md.variables {
                let slot = match v.var_type {
                    VariableType::Real => 0,
                    VariableType::Integer | VariableType::Enumeration => 1,
                    VariableType::Boolean => 2,
                    VariableType::String => continue,
                };
                typed[slot].names.push(v.name.clone());
                typed[slot].vrs.push(v.value_reference);
            }
            let [reals, integers, booleans] = typed;
            built.push(Component {
                name: name.to_string(),
                instance,
                reals,
                integers,
                booleans,
            });
        }
        let mut master = StrictMaster {
            components: built,
            connections: Vec::new(),
        };
        for c in connections {
            let from = master.index(&c.from_element)?;
            let to = master.index(&c.to_element)?;
            let from_vr = master.components[from].instance.vr(&c.from_connector)?;
            let to_vr = master.components[to].instance.vr(&c.to_connector)?;
            master.connections.push((from, from_vr, to, to_vr));
        }
        for (component, (_, _, start_values)) in master.components.iter().zip(components) {
            let i = &component.instance;
            let f = i.f;
            let c = i.component;
            // SAFETY: a live component of this binary.
            ok(
                format!("t = {start}: fmi2SetupExperiment of {}", component.name),
                unsafe { (f.setup_experiment)(c, 0, 0.0, start, 0, 0.0) },
                i,
            )?;
            // SAFETY: as above.
            ok(
                format!(
                    "t = {start}: fmi2EnterInitializationMode of {}",
                    component.name
                ),
                unsafe { (f.enter_initialization_mode)(c) },
                i,
            )?;
            for (name, value) in start_values.iter() {
                let vr = [i.vr(name)?];
                let what = format!("t = {start}: setting parameter {}.{name}", component.name);
                // SAFETY: one element each.
                let raw = unsafe {
                    match *value {
                        StartValue::Real(x) => (f.set_real)(c, vr.as_ptr(), 1, &x),
                        StartValue::Integer(x) => (f.set_integer)(c, vr.as_ptr(), 1, &x),
                        StartValue::Boolean(x) => {
                            (f.set_boolean)(c, vr.as_ptr(), 1, &c_int::from(x))
                        }
                    }
                };
                ok(what, raw, i)?;
            }
        }
        master.apply_connections(start)?;
        for component in &master.components {
            let i = &component.instance;
            // SAFETY: a live component of this binary.
            ok(
                format!(
                    "t = {start}: fmi2ExitInitializationMode of {}",
                    component.name
                ),
                unsafe { (i.f.exit_initialization_mode)(i.component) },
                i,
            )?;
        }
        Ok(master)
    }

    fn index(&self, name: &str) -> Result<usize> {
        self.components
            .iter()
            .position(|c| c.name == name)
            .ok_or_else(|| Error::new(format!("connection names an unknown component {name:?}")))
    }

    fn apply_connections(&self, t: f64) -> Result<()> {
        for &(from, from_vr, to, to_vr) in &self.connections {
            let source = &self.components[from];
            let mut x = f64::NAN;
            // SAFETY: one element each.
            let raw = unsafe {
                (source.instance.f.get_real)(source.instance.component, &from_vr, 1, &mut x)
            };
            ok(
                format!(
                    "t = {t}: [updateSignals] failed to fetch a connected output of {}",
                    source.name
                ),
                raw,
                &source.instance,
            )?;
            let sink = &self.components[to];
            // SAFETY: one element each.
            let raw = unsafe { (sink.instance.f.set_real)(sink.instance.component, &to_vr, 1, &x) };
            ok(
                format!("t = {t}: setting an input of {}", sink.name),
                raw,
                &sink.instance,
            )?;
        }
        Ok(())
    }

    /// Fetch every signal of every component, as OMSimulator records them.
    fn fetch(&self, t: f64) -> Result<Row> {
        let mut signals = HashMap::new();
        for c in &self.components {
            let i = &c.instance;
            let mut s = Signals::default();
            for (name, &vr) in c.reals.names.iter().zip(&c.reals.vrs) {
                let mut x = f64::NAN;
                // SAFETY: one element each.
                let raw = unsafe { (i.f.get_real)(i.component, &vr, 1, &mut x) };
                let what = format!(
                    "t = {t}: [updateSignals] failed to fetch variable {name} of {}",
                    c.name
                );
                ok(what.clone(), raw, i)?;
                if !x.is_finite() {
                    return Err(Error::new(format!("{what}: fmi2GetReal gave {x}")));
                }
                s.reals.insert(name.clone(), x);
            }
            // Integer (and Enumeration) and Boolean signals: both are a C int per value
            for (typed, get, is_bool) in [
                (&c.integers, i.f.get_integer, false),
                (&c.booleans, i.f.get_boolean, true),
            ] {
                for (name, &vr) in typed.names.iter().zip(&typed.vrs) {
                    let mut x: c_int = 0;
                    // SAFETY: a live component of this binary; one element each.
                    let raw = unsafe { get(i.component, &vr, 1, &mut x) };
                    let what = format!(
                        "t = {t}: [updateSignals] failed to fetch variable {name} of {}",
                        c.name
                    );
                    ok(what, raw, i)?;
                    if is_bool {
                        s.booleans.insert(name.clone(), x != 0);
                    } else {
                        s.integers.insert(name.clone(), x);
                    }
                }
            }
            signals.insert(c.name.clone(), s);
        }
        Ok(Row { time: t, signals })
    }

    /// Run from `start` to `stop` with communication step `h`: the initial signals, then per
    /// step the stimulus' inputs set, `fmi2DoStep` of every component, every signal fetched,
    /// the connections applied. Returns every row, or the first failure.
    pub fn run(
        &mut self,
        start: f64,
        stop: f64,
        h: f64,
        stimulus: &mut Stimulus<'_>,
    ) -> Result<Vec<Row>> {
        let mut rows = vec![self.fetch(start)?];
        let steps = ((stop - start) / h).round() as u64;
        for k in 0..steps {
            let t = start + k as f64 * h;
            for (component, name, value) in stimulus(t) {
                let c = &self.components[self.index(&component)?];
                let vr = [c.instance.vr(&name)?];
                // SAFETY: one element each.
                let raw = unsafe {
                    (c.instance.f.set_real)(c.instance.component, vr.as_ptr(), 1, &value)
                };
                ok(
                    format!("t = {t}: setting input {component}.{name}"),
                    raw,
                    &c.instance,
                )?;
            }
            for c in &self.components {
                // SAFETY: a live component of this binary.
                let raw = unsafe { (c.instance.f.do_step)(c.instance.component, t, h, 1) };
                ok(
                    format!("t = {t}: [stepUntil] fmi2_doStep failed for FMU {}", c.name),
                    raw,
                    &c.instance,
                )?;
            }
            let t_end = start + (k + 1) as f64 * h;
            rows.push(self.fetch(t_end)?);
            self.apply_connections(t_end)?;
        }
        Ok(rows)
    }
}

/// An unpacked `.ssp`: its SSD and the paths of its FMUs.
pub struct SspSystem {
    /// Where the archive was extracted (removed on drop).
    pub dir: tempfile::TempDir,
    /// The parsed `SystemStructure.ssd`.
    pub ssd: Ssd,
}

impl SspSystem {
    /// Unzip `path` and parse its `SystemStructure.ssd`.
    pub fn open(path: &Path) -> Result<SspSystem> {
        if !path.exists() {
            return Err(Error::new(format!(
                "{} not found: run `cargo run --release -p fmu-build` first",
                path.display()
            )));
        }
        let dir = crate::fmu::extract(path)?;
        let xml = std::fs::read_to_string(dir.path().join("SystemStructure.ssd"))
            .map_err(|e| Error::new(format!("{}: SystemStructure.ssd: {e}", path.display())))?;
        let ssd = Ssd::parse(&xml, dir.path())?;
        Ok(SspSystem { dir, ssd })
    }

    /// The extracted FMU of each component, in SSD order.
    pub fn fmu_paths(&self) -> Vec<PathBuf> {
        self.ssd
            .components
            .iter()
            .map(|c| self.dir.path().join(&c.source))
            .collect()
    }
}

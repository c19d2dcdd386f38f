//! The `--config FILE` format, derived from the parameter table
//! ([`crate::model::parameters::PARAMETERS`]): one key per parameter, the unit in the key name,
//! values in that unit (angles in degrees).
//!
//! TOML (`.toml`) or JSON (`.json`), one flat table; every key optional (missing keys keep the
//! table's defaults); unknown keys are errors. `omega-cable config` prints a complete file with
//! the defaults; docs/variables.md lists every key (generated from the same table). Vectors (inertias)
//! are arrays, choices (`gravity`, `allocator`) strings, flags booleans. Values are
//! range-checked by [`Parameters::validate`]; every error names the config key (and the
//! command-line flag where there is one).

use std::path::Path;

use serde::ser::{Serialize, SerializeMap, Serializer};
use serde_json::Value as Json;

pub use crate::model::parameters::tidy;
use crate::model::parameters::{
    Exposure, ParameterInfo, ParameterKind, ParameterSpec, Value, by_config_key,
};
use crate::model::{PARAMETERS, ParameterError, Parameters, Vocabulary};

/// The config file's contents: the keys present, converted to SI values.
#[derive(Debug, Clone, Default)]
pub struct ConfigFile {
    entries: Vec<(&'static ParameterSpec, Vec<Value>)>,
}

/// Why a config file could not be used.
#[derive(Debug, thiserror::Error)]
pub enum ConfigError {
    #[error("--config {path}: cannot read the file: {source}")]
    Read {
        path: String,
        source: std::io::Error,
    },
    #[error("--config {path}: expected a .toml or .json file but the extension was {extension:?}")]
    Format { path: String, extension: String },
    #[error("--config {path}: key `{key}`: {message}")]
    Key {
        path: String,
        key: String,
        message: String,
    },
    #[error("--config {path}: {message}")]
    Syntax { path: String, message: String },
}

/// The flat table of a config file, whatever its syntax.
fn parse_table(
    text: &str,
    extension: &str,
    shown: &str,
) -> Result<serde_json::Map<String, Json>, ConfigError> {
    let syntax = |message: String| ConfigError::Syntax {
        path: shown.to_string(),
        message,
    };
    let value: Json = match extension {
        "toml" => toml::from_str(text).map_err(|e| syntax(e.to_string().trim().to_string()))?,
        "json" => serde_json::from_str(text).map_err(|e| syntax(e.to_string()))?,
        _ => {
            return Err(ConfigError::Format {
                path: shown.to_string(),
                extension: extension.to_string(),
            });
        }
    };
    match value {
        Json::Object(map) => Ok(map),
        other => Err(syntax(format!(
            "expected a table of keys but found {other}"
        ))),
    }
}

/// One component value of `spec` from JSON, in SI.
fn component(spec: &ParameterSpec, v: &Json) -> Result<Value, String> {
    match spec.kind {
        ParameterKind::Real { .. } => v
            .as_f64()
            .map(|x| Value::Real(spec.config_unit().map_or(x, |u| u.from_edge(x))))
            .ok_or_else(|| format!("expected a number but found {v}")),
        ParameterKind::Choice(choices) => {
            let labels: Vec<String> = choices.iter().map(|c| format!("\"{}\"", c.label)).collect();
            v.as_str()
                .and_then(|s| choices.iter().find(|c| c.label == s))
                .map(|c| Value::Integer(c.code))
                .ok_or_else(|| format!("expected one of {} but found {v}", labels.join(", ")))
        }
        ParameterKind::Flag => v
            .as_bool()
            .map(Value::Boolean)
            .ok_or_else(|| format!("expected true or false but found {v}")),
    }
}

impl ConfigFile {
    /// Read and parse a `.toml` or `.json` file; errors name the offending key.
    pub fn load(path: &Path) -> Result<Self, ConfigError> {
        let shown = path.display().to_string();
        let text = std::fs::read_to_string(path).map_err(|source| ConfigError::Read {
            path: shown.clone(),
            source,
        })?;
        let extension = path
            .extension()
            .and_then(|e| e.to_str())
            .unwrap_or("")
            .to_ascii_lowercase();
        let table = parse_table(&text, &extension, &shown)?;
        let key_error = |key: &str, message: String| ConfigError::Key {
            path: shown.clone(),
            key: key.to_string(),
            message,
        };
        let mut entries = Vec::new();
        for (key, value) in &table {
            let spec = by_config_key(key)
                .filter(|s| s.exposure == Exposure::Everywhere)
                .ok_or_else(|| {
                    key_error(
                        key,
                        "unknown field (see `omega-cable config` for every key)".into(),
                    )
                })?;
            let values = if spec.len() == 1 {
                vec![component(spec, value).map_err(|m| key_error(key, m))?]
            } else {
                let items = value
                    .as_array()
                    .filter(|a| a.len() == spec.len())
                    .ok_or_else(|| {
                        key_error(
                            key,
                            format!(
                                "expected an array of {} numbers but found {value}",
                                spec.len()
                            ),
                        )
                    })?;
                items
                    .iter()
                    .map(|v| component(spec, v).map_err(|m| key_error(key, m)))
                    .collect::<Result<Vec<_>, _>>()?
            };
            entries.push((spec, values));
        }
        Ok(Self { entries })
    }

    /// Overlay the keys present on `p`.
    pub fn apply(&self, p: &mut Parameters) {
        for (spec, values) in &self.entries {
            for (k, v) in values.iter().enumerate() {
                spec.set(p, k, *v);
            }
        }
    }

    /// Every key, with the values of `p` (the `omega-cable config` template).
    pub fn from_parameters(p: &Parameters) -> Self {
        let entries = PARAMETERS
            .iter()
            .filter(|s| s.exposure == Exposure::Everywhere)
            .map(|s| (s, (0..s.len()).map(|k| s.get(p, k)).collect()))
            .collect();
        Self { entries }
    }
}

/// JSON/TOML value of one component at the edge (display unit, label, bool).
fn edge_json(spec: &ParameterSpec, v: Value) -> Json {
    match (spec.kind, v) {
        (ParameterKind::Real { .. }, Value::Real(x)) => {
            let shown = match spec.config_unit() {
                // degrees: 60 rather than 59.99999999999999
                Some(u) if u.display.is_some() => tidy(u.to_edge(x)),
                _ => x,
            };
            serde_json::Number::from_f64(shown).map_or(Json::Null, Json::Number)
        }
        (ParameterKind::Choice(c), Value::Integer(code)) => c
            .iter()
            .find(|c| c.code == code)
            .map_or(Json::Null, |c| Json::String(c.label.to_string())),
        (_, Value::Boolean(b)) => Json::Bool(b),
        _ => Json::Null,
    }
}

impl Serialize for ConfigFile {
    fn serialize<S: Serializer>(&self, serializer: S) -> Result<S::Ok, S::Error> {
        let mut map = serializer.serialize_map(Some(self.entries.len()))?;
        for (spec, values) in &self.entries {
            let shown: Vec<Json> = values.iter().map(|v| edge_json(spec, *v)).collect();
            if spec.len() == 1 {
                map.serialize_entry(spec.config_key, &shown[0])?;
            } else {
                map.serialize_entry(spec.config_key, &shown)?;
            }
        }
        map.end()
    }
}

/// The command-line flag that sets a parameter, if any.
fn flag_of(spec: &ParameterInfo) -> Option<&'static str> {
    match spec.fmi_name {
        "phi" => Some("--phi"),
        "theta" => Some("--theta"),
        "latitude" => Some("--latitude"),
        "gravityModel" => Some("--gravity"),
        "allocator" => Some("--allocator"),
        _ => None,
    }
}

/// A readable message for a rejected parameter set, naming the config key(s) and flag.
pub fn describe_parameter_error(e: &ParameterError) -> String {
    let places: Vec<String> = e
        .parameters()
        .iter()
        .map(|s| match flag_of(s) {
            Some(flag) => format!("{flag} / config key `{}`", s.config_key),
            None => format!("config key `{}`", s.config_key),
        })
        .collect();
    let noun = if places.len() == 1 { "value" } else { "values" };
    format!(
        "invalid {noun} for {}: {}",
        places.join(", "),
        e.describe(Vocabulary::Config)
    )
}

//! The `--config FILE` format: every model parameter, angles in degrees, units in the key names.
//!
//! TOML (`.toml`) or JSON (`.json`), one flat table; every key optional (missing keys keep the
//! paper's defaults, SPEC §9); unknown keys are errors. `omega-cable config` prints a complete
//! file with the defaults. Keys (unit in the name):
//!
//! | key | meaning | default |
//! |---|---|---|
//! | `phi_deg`, `theta_deg`, `latitude_deg` | layout angles φ, θ, λ (°) | 50, 60, 60 |
//! | `concentrator_radius_m`, `antenna_radius_m` | R_1, R_B (m) | 1500, 500 |
//! | `concentrator_mass_kg`, `concentrator_inertia_kg_m2` | M_1, [I_xx, I_yy, I_zz] | 3.53e6, [1.68e13, 1.96e13, 1.68e13] |
//! | `pv_mass_kg`, `pv_inertia_kg_m2` | M_2, [I_xx, I_yy, I_zz] | 2.01e6, [8.61e6, 2.73e4, 8.61e6] |
//! | `pv_offset_m` | d2 (m) | 0 |
//! | `orbit_rate_rad_per_s` | ω_E (rad/s) | 2π/86400 |
//! | `obliquity_deg` | ε (°) | 23.4333… |
//! | `mu_m3_per_s2` | μ (m³/s²) | 3.986004418e14 |
//! | `gravity` | `"uniform"` or `"gradient"` | uniform |
//! | `allocator` | `"exact"` or `"clarabel"` | exact |
//! | `tension_target_n`, `tension_min_n`, `tension_max_n` | F*, F_min, F_max (N) | 200, 1, 1000 |
//! | `delta1_n`, `delta2_n` | δ1, δ2 of Eq. 32 (N) | 2, 2 |
//!
//! Values are range-checked by [`Parameters::validate`]; errors name the config key.

use std::path::Path;

use serde::{Deserialize, Serialize};

use crate::model::{AllocatorKind, GravityModel, ParameterError, Parameters, RigidBody};

/// The config file's contents (all keys optional).
#[derive(Debug, Clone, Default, PartialEq, Serialize, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct ConfigFile {
    #[serde(skip_serializing_if = "Option::is_none")]
    pub phi_deg: Option<f64>,
    #[serde(skip_serializing_if = "Option::is_none")]
    pub theta_deg: Option<f64>,
    #[serde(skip_serializing_if = "Option::is_none")]
    pub latitude_deg: Option<f64>,
    #[serde(skip_serializing_if = "Option::is_none")]
    pub concentrator_radius_m: Option<f64>,
    #[serde(skip_serializing_if = "Option::is_none")]
    pub antenna_radius_m: Option<f64>,
    #[serde(skip_serializing_if = "Option::is_none")]
    pub concentrator_mass_kg: Option<f64>,
    #[serde(skip_serializing_if = "Option::is_none")]
    pub concentrator_inertia_kg_m2: Option<[f64; 3]>,
    #[serde(skip_serializing_if = "Option::is_none")]
    pub pv_mass_kg: Option<f64>,
    #[serde(skip_serializing_if = "Option::is_none")]
    pub pv_inertia_kg_m2: Option<[f64; 3]>,
    #[serde(skip_serializing_if = "Option::is_none")]
    pub pv_offset_m: Option<f64>,
    #[serde(skip_serializing_if = "Option::is_none")]
    pub orbit_rate_rad_per_s: Option<f64>,
    #[serde(skip_serializing_if = "Option::is_none")]
    pub obliquity_deg: Option<f64>,
    #[serde(skip_serializing_if = "Option::is_none")]
    pub mu_m3_per_s2: Option<f64>,
    #[serde(skip_serializing_if = "Option::is_none")]
    pub gravity: Option<GravityModel>,
    #[serde(skip_serializing_if = "Option::is_none")]
    pub allocator: Option<AllocatorKind>,
    #[serde(skip_serializing_if = "Option::is_none")]
    pub tension_target_n: Option<f64>,
    #[serde(skip_serializing_if = "Option::is_none")]
    pub tension_min_n: Option<f64>,
    #[serde(skip_serializing_if = "Option::is_none")]
    pub tension_max_n: Option<f64>,
    #[serde(skip_serializing_if = "Option::is_none")]
    pub delta1_n: Option<f64>,
    #[serde(skip_serializing_if = "Option::is_none")]
    pub delta2_n: Option<f64>,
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
        let key_error = |key: String, message: String| {
            if key.is_empty() || key == "." {
                ConfigError::Syntax {
                    path: shown.clone(),
                    message,
                }
            } else {
                ConfigError::Key {
                    path: shown.clone(),
                    key,
                    message,
                }
            }
        };
        match extension.as_str() {
            "toml" => {
                let de = toml::Deserializer::parse(&text).map_err(|e| ConfigError::Syntax {
                    path: shown.clone(),
                    message: e.to_string(),
                })?;
                serde_path_to_error::deserialize(de).map_err(|e| {
                    let key = e.path().to_string();
                    let inner = e.inner();
                    let at = inner
                        .span()
                        .map(|s| {
                            let line = text[..s.start.min(text.len())].matches('\n').count() + 1;
                            format!(" (line {line})")
                        })
                        .unwrap_or_default();
                    key_error(key, format!("{}{at}", inner.message().trim()))
                })
            }
            "json" => {
                let mut de = serde_json::Deserializer::from_str(&text);
                serde_path_to_error::deserialize(&mut de).map_err(|e| {
                    let key = e.path().to_string();
                    key_error(key, e.inner().to_string())
                })
            }
            _ => Err(ConfigError::Format {
                path: shown,
                extension,
            }),
        }
    }

    /// Overlay the keys present on `p`.
    pub fn apply(&self, p: &mut Parameters) {
        let set = |dst: &mut f64, v: Option<f64>| {
            if let Some(v) = v {
                *dst = v;
            }
        };
        set(&mut p.phi, self.phi_deg.map(f64::to_radians));
        set(&mut p.theta, self.theta_deg.map(f64::to_radians));
        set(&mut p.latitude, self.latitude_deg.map(f64::to_radians));
        set(&mut p.concentrator_radius, self.concentrator_radius_m);
        set(&mut p.antenna_radius, self.antenna_radius_m);
        set(&mut p.concentrator.mass, self.concentrator_mass_kg);
        if let Some(i) = self.concentrator_inertia_kg_m2 {
            p.concentrator.inertia = i;
        }
        set(&mut p.pv.mass, self.pv_mass_kg);
        if let Some(i) = self.pv_inertia_kg_m2 {
            p.pv.inertia = i;
        }
        set(&mut p.pv_offset, self.pv_offset_m);
        set(&mut p.orbit_rate, self.orbit_rate_rad_per_s);
        set(&mut p.obliquity, self.obliquity_deg.map(f64::to_radians));
        set(&mut p.mu, self.mu_m3_per_s2);
        if let Some(g) = self.gravity {
            p.gravity = g;
        }
        if let Some(a) = self.allocator {
            p.allocator = a;
        }
        set(&mut p.tension_target, self.tension_target_n);
        set(&mut p.tension_min, self.tension_min_n);
        set(&mut p.tension_max, self.tension_max_n);
        set(&mut p.delta1, self.delta1_n);
        set(&mut p.delta2, self.delta2_n);
    }

    /// Every key, with the values of `p` (the `omega-cable config` template).
    pub fn from_parameters(p: &Parameters) -> Self {
        let RigidBody {
            mass: m1,
            inertia: i1,
        } = p.concentrator;
        let RigidBody {
            mass: m2,
            inertia: i2,
        } = p.pv;
        Self {
            phi_deg: Some(tidy(p.phi.to_degrees())),
            theta_deg: Some(tidy(p.theta.to_degrees())),
            latitude_deg: Some(tidy(p.latitude.to_degrees())),
            concentrator_radius_m: Some(p.concentrator_radius),
            antenna_radius_m: Some(p.antenna_radius),
            concentrator_mass_kg: Some(m1),
            concentrator_inertia_kg_m2: Some(i1),
            pv_mass_kg: Some(m2),
            pv_inertia_kg_m2: Some(i2),
            pv_offset_m: Some(p.pv_offset),
            orbit_rate_rad_per_s: Some(p.orbit_rate),
            obliquity_deg: Some(tidy(p.obliquity.to_degrees())),
            mu_m3_per_s2: Some(p.mu),
            gravity: Some(p.gravity),
            allocator: Some(p.allocator),
            tension_target_n: Some(p.tension_target),
            tension_min_n: Some(p.tension_min),
            tension_max_n: Some(p.tension_max),
            delta1_n: Some(p.delta1),
            delta2_n: Some(p.delta2),
        }
    }
}

/// The config key (and the CLI flag) of a [`Parameters`] field, plus whether it is an angle
/// shown in degrees.
pub fn key_of_field(field: &str) -> (&'static str, Option<&'static str>, bool) {
    match field {
        "phi" => ("phi_deg", Some("--phi"), true),
        "theta" => ("theta_deg", Some("--theta"), true),
        "latitude" => ("latitude_deg", Some("--latitude"), true),
        "obliquity" => ("obliquity_deg", None, true),
        "concentrator_radius" => ("concentrator_radius_m", None, false),
        "antenna_radius" => ("antenna_radius_m", None, false),
        "pv_offset" => ("pv_offset_m", None, false),
        "orbit_rate" => ("orbit_rate_rad_per_s", None, false),
        "mu" => ("mu_m3_per_s2", None, false),
        "tension_target" => ("tension_target_n", None, false),
        "tension_min" => ("tension_min_n", None, false),
        "tension_max" => ("tension_max_n", None, false),
        "delta1" => ("delta1_n", None, false),
        "delta2" => ("delta2_n", None, false),
        f if f.starts_with("concentrator.mass") || f == "concentrator_mass" => {
            ("concentrator_mass_kg", None, false)
        }
        f if f.starts_with("concentrator") => ("concentrator_inertia_kg_m2", None, false),
        f if f.starts_with("pv.mass") || f == "pv_mass" => ("pv_mass_kg", None, false),
        f if f.starts_with("pv") => ("pv_inertia_kg_m2", None, false),
        _ => ("?", None, false),
    }
}

/// A readable message for a rejected parameter set, naming the config key / CLI flag.
pub fn describe_parameter_error(e: &ParameterError) -> String {
    match e {
        ParameterError::NonFinite { name, .. } | ParameterError::OutOfRange { name, .. } => {
            let (key, flag, angle) = key_of_field(name);
            let value = match e {
                ParameterError::NonFinite { value, .. }
                | ParameterError::OutOfRange { value, .. } => *value,
                ParameterError::InconsistentTensionBounds { .. } => f64::NAN,
            };
            let shown = if angle {
                format!(" (= {}°)", tidy(value.to_degrees()))
            } else {
                String::new()
            };
            let place = match flag {
                Some(flag) => format!("{flag} / config key `{key}`"),
                None => format!("config key `{key}`"),
            };
            format!("invalid value for {place}: {e}{shown}")
        }
        ParameterError::InconsistentTensionBounds { .. } => format!(
            "invalid values for config keys `tension_min_n`, `tension_target_n`, `tension_max_n`: {e}"
        ),
    }
}

/// Round a degree value converted from radians to 12 decimals (60.0 rather than 59.999…).
pub(crate) fn tidy(deg: f64) -> f64 {
    format!("{deg:.12}").parse().unwrap_or(deg)
}

//! Units of every parameter, input and output: SI inside, display units only at the edges.
//!
//! One declaration per unit: its FMI name (the `UnitDefinitions` entry of
//! `modelDescription.xml`), its SI base-unit exponents, and the display units users expect
//! (degrees, hours) with their factor `display = factor · SI`. The CSV columns and config keys
//! of the command line use the same display units, named by [`DisplayUnit::suffix`].

/// Degrees per radian.
pub const DEG_PER_RAD: f64 = 180.0 / std::f64::consts::PI;

/// The FMI `BaseUnit` attribute of each exponent of [`Unit::base_exponents`].
pub const BASE_UNITS: [&str; 5] = ["kg", "m", "s", "K", "rad"];

/// An SI unit used by a model variable.
#[derive(Debug, Clone, Copy, PartialEq, Eq, Hash)]
pub enum Unit {
    /// Dimensionless (Integer, Boolean and pure numbers); no `unit` attribute is written.
    One,
    Second,
    Metre,
    MetrePerSecond,
    Kilogram,
    KilogramMetre2,
    Newton,
    NewtonMetre,
    Metre3PerSecond2,
    Radian,
    RadianPerSecond,
    RadianPerSecond2,
    /// Kelvin (cable temperature, SPEC §12).
    Kelvin,
    /// 1/K (thermal expansion coefficient).
    PerKelvin,
    /// Watt (winch power).
    Watt,
    /// Joule (winch energy).
    Joule,
    /// m² (areas; the environment FMU only, not in [`Unit::ALL`]).
    Metre2,
    /// N/m² (pressure; the environment FMU only, not in [`Unit::ALL`]).
    NewtonPerMetre2,
}

/// A display unit: `display value = factor · SI value`.
#[derive(Debug, Clone, Copy, PartialEq, Eq, Hash)]
pub enum DisplayUnit {
    /// Hours, of seconds.
    Hour,
    /// Metres per hour, of m/s.
    MetrePerHour,
    /// Degrees, of rad.
    Degree,
    /// Degrees per hour, of rad/s.
    DegreePerHour,
    /// Degrees per hour², of rad/s².
    DegreePerHour2,
}

impl Unit {
    /// Every unit, in `UnitDefinitions` order.
    pub const ALL: [Unit; 15] = [
        Unit::Second,
        Unit::Metre,
        Unit::MetrePerSecond,
        Unit::Kilogram,
        Unit::KilogramMetre2,
        Unit::Newton,
        Unit::NewtonMetre,
        Unit::Metre3PerSecond2,
        Unit::Radian,
        Unit::RadianPerSecond,
        Unit::RadianPerSecond2,
        Unit::Kelvin,
        Unit::PerKelvin,
        Unit::Watt,
        Unit::Joule,
    ];

    /// The FMI unit name (`None` for dimensionless quantities).
    pub const fn fmi_name(self) -> Option<&'static str> {
        Some(match self {
            Unit::One => return None,
            Unit::Second => "s",
            Unit::Metre => "m",
            Unit::MetrePerSecond => "m/s",
            Unit::Kilogram => "kg",
            Unit::KilogramMetre2 => "kg.m2",
            Unit::Newton => "N",
            Unit::NewtonMetre => "N.m",
            Unit::Metre3PerSecond2 => "m3/s2",
            Unit::Radian => "rad",
            Unit::RadianPerSecond => "rad/s",
            Unit::RadianPerSecond2 => "rad/s2",
            Unit::Kelvin => "K",
            Unit::PerKelvin => "1/K",
            Unit::Watt => "W",
            Unit::Joule => "J",
            Unit::Metre2 => "m2",
            Unit::NewtonPerMetre2 => "N/m2",
        })
    }

    /// Exponents of the SI base units, in the order of [`BASE_UNITS`] (kg, m, s, K, rad).
    pub const fn base_exponents(self) -> [i32; 5] {
        match self {
            Unit::One => [0, 0, 0, 0, 0],
            Unit::Second => [0, 0, 1, 0, 0],
            Unit::Metre => [0, 1, 0, 0, 0],
            Unit::MetrePerSecond => [0, 1, -1, 0, 0],
            Unit::Kilogram => [1, 0, 0, 0, 0],
            Unit::KilogramMetre2 => [1, 2, 0, 0, 0],
            Unit::Newton => [1, 1, -2, 0, 0],
            Unit::NewtonMetre => [1, 2, -2, 0, 0],
            Unit::Metre3PerSecond2 => [0, 3, -2, 0, 0],
            Unit::Radian => [0, 0, 0, 0, 1],
            Unit::RadianPerSecond => [0, 0, -1, 0, 1],
            Unit::RadianPerSecond2 => [0, 0, -2, 0, 1],
            Unit::Kelvin => [0, 0, 0, 1, 0],
            Unit::PerKelvin => [0, 0, 0, -1, 0],
            Unit::Watt => [1, 2, -3, 0, 0],
            Unit::Joule => [1, 2, -2, 0, 0],
            Unit::Metre2 => [0, 2, 0, 0, 0],
            Unit::NewtonPerMetre2 => [1, -1, -2, 0, 0],
        }
    }

    /// The display units declared for this unit in `UnitDefinitions`.
    pub const fn display_units(self) -> &'static [DisplayUnit] {
        match self {
            Unit::Second => &[DisplayUnit::Hour],
            Unit::MetrePerSecond => &[DisplayUnit::MetrePerHour],
            Unit::Radian => &[DisplayUnit::Degree],
            Unit::RadianPerSecond => &[DisplayUnit::DegreePerHour],
            Unit::RadianPerSecond2 => &[DisplayUnit::DegreePerHour2],
            _ => &[],
        }
    }

    /// Name suffix of a CSV column or config key in this unit (`m`, `N`, `kg_m2`, …; empty
    /// for dimensionless quantities).
    pub const fn suffix(self) -> &'static str {
        match self {
            Unit::One => "",
            Unit::Second => "s",
            Unit::Metre => "m",
            Unit::MetrePerSecond => "m_per_s",
            Unit::Kilogram => "kg",
            Unit::KilogramMetre2 => "kg_m2",
            Unit::Newton => "N",
            Unit::NewtonMetre => "Nm",
            Unit::Metre3PerSecond2 => "m3_per_s2",
            Unit::Radian => "rad",
            Unit::RadianPerSecond => "rad_per_s",
            Unit::RadianPerSecond2 => "rad_per_s2",
            Unit::Kelvin => "K",
            Unit::PerKelvin => "per_K",
            Unit::Watt => "W",
            Unit::Joule => "J",
            Unit::Metre2 => "m2",
            Unit::NewtonPerMetre2 => "N_per_m2",
        }
    }

    /// Human-readable symbol for documentation tables.
    pub const fn symbol(self) -> &'static str {
        match self {
            Unit::One => "–",
            Unit::Second => "s",
            Unit::Metre => "m",
            Unit::MetrePerSecond => "m/s",
            Unit::Kilogram => "kg",
            Unit::KilogramMetre2 => "kg·m²",
            Unit::Newton => "N",
            Unit::NewtonMetre => "N·m",
            Unit::Metre3PerSecond2 => "m³/s²",
            Unit::Radian => "rad",
            Unit::RadianPerSecond => "rad/s",
            Unit::RadianPerSecond2 => "rad/s²",
            Unit::Kelvin => "K",
            Unit::PerKelvin => "1/K",
            Unit::Watt => "W",
            Unit::Joule => "J",
            Unit::Metre2 => "m²",
            Unit::NewtonPerMetre2 => "N/m²",
        }
    }
}

impl DisplayUnit {
    /// The FMI display-unit name.
    pub const fn fmi_name(self) -> &'static str {
        match self {
            DisplayUnit::Hour => "h",
            DisplayUnit::MetrePerHour => "m/h",
            DisplayUnit::Degree => "deg",
            DisplayUnit::DegreePerHour => "deg/h",
            DisplayUnit::DegreePerHour2 => "deg/h2",
        }
    }

    /// `display value = factor · SI value`.
    pub const fn factor(self) -> f64 {
        match self {
            DisplayUnit::Hour => 1.0 / 3600.0,
            DisplayUnit::MetrePerHour => 3600.0,
            DisplayUnit::Degree => DEG_PER_RAD,
            DisplayUnit::DegreePerHour => DEG_PER_RAD * 3600.0,
            DisplayUnit::DegreePerHour2 => DEG_PER_RAD * 3600.0 * 3600.0,
        }
    }

    /// Name suffix of a CSV column or config key in this display unit.
    pub const fn suffix(self) -> &'static str {
        match self {
            DisplayUnit::Hour => "h",
            DisplayUnit::MetrePerHour => "m_per_h",
            DisplayUnit::Degree => "deg",
            DisplayUnit::DegreePerHour => "deg_per_h",
            DisplayUnit::DegreePerHour2 => "deg_per_h2",
        }
    }

    /// Human-readable symbol for documentation tables.
    pub const fn symbol(self) -> &'static str {
        match self {
            DisplayUnit::Hour => "h",
            DisplayUnit::MetrePerHour => "m/h",
            DisplayUnit::Degree => "°",
            DisplayUnit::DegreePerHour => "°/h",
            DisplayUnit::DegreePerHour2 => "°/h²",
        }
    }
}

/// The unit a quantity is shown in at the edges: its display unit if it has one, else SI.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct EdgeUnit {
    pub unit: Unit,
    pub display: Option<DisplayUnit>,
}

impl EdgeUnit {
    /// SI value → edge value.
    pub fn to_edge(self, si: f64) -> f64 {
        match self.display {
            Some(d) => si * d.factor(),
            None => si,
        }
    }
    /// Edge value → SI value.
    pub fn from_edge(self, shown: f64) -> f64 {
        match self.display {
            Some(d) => shown / d.factor(),
            None => shown,
        }
    }
    /// Suffix of a column or key name (`deg`, `m_per_h`, `N`, …).
    pub fn suffix(self) -> &'static str {
        match self.display {
            Some(d) => d.suffix(),
            None => self.unit.suffix(),
        }
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn display_units_belong_to_their_unit() {
        // every display unit is declared by exactly one SI unit with matching dimension
        for u in Unit::ALL {
            for d in u.display_units() {
                let owners = Unit::ALL
                    .iter()
                    .filter(|v| v.display_units().contains(d))
                    .count();
                assert_eq!(owners, 1, "{d:?}");
            }
        }
        assert!((DisplayUnit::Degree.factor() * std::f64::consts::PI - 180.0).abs() < 1e-12);
        assert_eq!(DisplayUnit::DegreePerHour.factor(), DEG_PER_RAD * 3600.0);
    }
}

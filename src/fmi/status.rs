//! The C enums of the FMI 2.0 API as Rust types: [`Status`] (`fmi2Status`, the one status type
//! of the FMI layer: returned by every exported function and passed to the logger),
//! [`StatusKind`] (`fmi2StatusKind`) and [`FmuType`] (`fmi2Type`).
//!
//! Enums received from the importer arrive as C `int` and are mapped with `from_raw`, so an
//! unknown value becomes an error instead of an invalid enum (fmi2-rules B3).

/// `fmi2Status`.
#[derive(Debug, Clone, Copy, PartialEq, Eq, PartialOrd, Ord)]
#[repr(C)]
pub enum Status {
    /// `fmi2OK`
    Ok = 0,
    /// `fmi2Warning`
    Warning = 1,
    /// `fmi2Discard`
    Discard = 2,
    /// `fmi2Error`
    Error = 3,
    /// `fmi2Fatal`
    Fatal = 4,
    /// `fmi2Pending`
    Pending = 5,
}

impl Status {
    /// The standard's name (`fmi2OK`, `fmi2Warning`, …).
    pub fn name(self) -> &'static str {
        match self {
            Status::Ok => "fmi2OK",
            Status::Warning => "fmi2Warning",
            Status::Discard => "fmi2Discard",
            Status::Error => "fmi2Error",
            Status::Fatal => "fmi2Fatal",
            Status::Pending => "fmi2Pending",
        }
    }
}

impl std::fmt::Display for Status {
    fn fmt(&self, f: &mut std::fmt::Formatter<'_>) -> std::fmt::Result {
        f.write_str(self.name())
    }
}

/// `fmi2StatusKind`.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
#[repr(C)]
pub enum StatusKind {
    /// `fmi2DoStepStatus`
    DoStepStatus = 0,
    /// `fmi2PendingStatus`
    PendingStatus = 1,
    /// `fmi2LastSuccessfulTime`
    LastSuccessfulTime = 2,
    /// `fmi2Terminated`
    Terminated = 3,
}

impl StatusKind {
    /// The kind for a C `int` (`None` for a value outside the enum).
    pub fn from_raw(raw: i32) -> Option<StatusKind> {
        Some(match raw {
            0 => StatusKind::DoStepStatus,
            1 => StatusKind::PendingStatus,
            2 => StatusKind::LastSuccessfulTime,
            3 => StatusKind::Terminated,
            _ => return None,
        })
    }

    /// The standard's name.
    pub fn name(self) -> &'static str {
        match self {
            StatusKind::DoStepStatus => "fmi2DoStepStatus",
            StatusKind::PendingStatus => "fmi2PendingStatus",
            StatusKind::LastSuccessfulTime => "fmi2LastSuccessfulTime",
            StatusKind::Terminated => "fmi2Terminated",
        }
    }
}

/// `fmi2Type`.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
#[repr(C)]
pub enum FmuType {
    /// `fmi2ModelExchange`
    ModelExchange = 0,
    /// `fmi2CoSimulation`
    CoSimulation = 1,
}

impl FmuType {
    /// The type for a C `int` (`None` for a value outside the enum).
    pub fn from_raw(raw: i32) -> Option<FmuType> {
        match raw {
            0 => Some(FmuType::ModelExchange),
            1 => Some(FmuType::CoSimulation),
            _ => None,
        }
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn enums_have_the_c_values_of_the_headers() {
        assert_eq!(Status::Ok as i32, 0);
        assert_eq!(Status::Pending as i32, 5);
        assert_eq!(
            std::mem::size_of::<Status>(),
            std::mem::size_of::<std::ffi::c_int>()
        );
        assert_eq!(
            StatusKind::from_raw(2),
            Some(StatusKind::LastSuccessfulTime)
        );
        assert_eq!(StatusKind::from_raw(4), None);
        assert_eq!(FmuType::from_raw(1), Some(FmuType::CoSimulation));
        assert_eq!(FmuType::from_raw(-1), None);
    }
}

//! The `omega-cable` command line: day runs and design sweeps.
//!
//! CONTRACT (skeleton): the CLI owner implements.

/// Entry point of the `omega-cable` binary.
pub fn main() -> std::process::ExitCode {
    std::process::ExitCode::FAILURE
}

//! `omega-cable`: see [`omega_cable::cli`].
fn main() -> std::process::ExitCode {
    omega_cable::cli::main()
}

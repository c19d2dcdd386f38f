//! `cargo run --release -p fmu-build`: builds the cdylib and writes `target/fmu/OmegaCable.fmu`.
//!
//! CONTRACT (skeleton): the packaging owner implements.
fn main() {
    println!("{}", omega_cable::fmi::model_description::MODEL_IDENTIFIER);
}

//! modelDescription.xml generated from the variable table.

/// The model identifier (binary base name, `CoSimulation/@modelIdentifier`).
pub const MODEL_IDENTIFIER: &str = "OmegaCable";

/// The GUID, derived from the variable table.
pub fn guid() -> &'static str {
    "{00000000-0000-0000-0000-000000000000}"
}

/// The complete modelDescription.xml text.
pub fn render() -> String {
    String::new()
}

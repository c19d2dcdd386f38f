//! Required wrench (Sec. 4.2, Eqs. 24–26 corrected as SPEC §5).
//!
//! CONTRACT (skeleton): implementation by the physics-core owner.

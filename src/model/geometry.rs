//! Cable attachment layout (Sec. 4.3, Fig. 6; SPEC §3).
//!
//! CONTRACT (skeleton): implementation by the physics-core owner.

//! Design sweeps (stub, filled next).

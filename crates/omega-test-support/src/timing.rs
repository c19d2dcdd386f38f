//! The benches' one timing loop, next to criterion's own figures.

use std::time::Instant;

/// Mean seconds per call of `f` over `n` calls.
pub fn per_call(n: u32, mut f: impl FnMut()) -> f64 {
    let t0 = Instant::now();
    for _ in 0..n {
        f();
    }
    t0.elapsed().as_secs_f64() / f64::from(n)
}

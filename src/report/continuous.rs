//! Text of the continuous-time worst cases of a day ([`crate::analysis::continuous`]), printed
//! by `omega-cable day`.

use crate::analysis::continuous::{ContinuousDay, SINGULAR_RATIO};

fn hours(t: f64) -> f64 {
    t / 3600.0
}

/// The summary lines: the continuous worst capacity and Sun-following margins next to the
/// sampled ones, the certified lower bound, and one line per singular instant with its lost
/// wrench direction.
pub fn continuous_summary(day: &ContinuousDay) -> String {
    let mut s = String::new();
    if let Some(c) = day.min_capacity() {
        s.push_str(&format!(
            "Between the steps (located to 1 ms): worst capacity margin {:.3e} N at t = {:.4} h (sampled minimum {:.4} N)",
            c.value,
            hours(c.time_s),
            day.sampled_min_capacity_n
        ));
        if let Some(srp) = day.min_directional(0) {
            let sampled = day.directional[0]
                .iter()
                .map(|m| m.sampled_value)
                .fold(f64::INFINITY, f64::min);
            s.push_str(&format!(
                "; largest Sun-following force carried at every instant {:.3e} N at t = {:.4} h (sampled {:.4} N)",
                srp.value,
                hours(srp.time_s),
                sampled
            ));
        }
        s.push_str(&format!(
            ".\n  Lipschitz bound: the capacity margin changes by at most {:.3} N/s, so no minimum the bracketing missed lies below {:.3} N on this grid.\n",
            day.lipschitz_n_per_s, day.capacity_lower_bound_n
        ));
    }
    if day.singular.is_empty() {
        s.push_str(&format!(
            "Singular instants (σ_min/σ_max of the scaled J_b < {SINGULAR_RATIO:e}): none.\n"
        ));
    } else {
        s.push_str(&format!(
            "Singular instants (σ_min/σ_max of the scaled J_b < {SINGULAR_RATIO:e}), lost wrench direction (F, T/R_1):\n"
        ));
        for i in &day.singular {
            let f = i.lost_force;
            let t = i.lost_torque_per_r1;
            s.push_str(&format!(
                "  t = {:.6} h ({:.3} s): σ_min/σ_max {:.2e}, F ({:+.4}, {:+.4}, {:+.4}), T/R_1 ({:+.4}, {:+.4}, {:+.4})\n",
                hours(i.time_s),
                i.time_s,
                i.ratio,
                f[0],
                f[1],
                f[2],
                t[0],
                t[1],
                t[2]
            ));
        }
    }
    s
}

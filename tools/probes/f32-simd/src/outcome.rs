//! What one run of the probe measured (the same fields for every engine), and the thread CPU clock.

use serde::{Deserialize, Serialize};

/// One run's measurements, f64 whatever the engine (pedimpact's metric definitions, `src/run/measure.rs`
/// and `src/dummy/measure.rs`).
#[derive(Clone, Debug, PartialEq, Serialize, Deserialize)]
pub struct Outcome {
    /// `rest`, `duration_limit` or `non-finite`.
    pub status: String,
    pub steps: u64,
    #[serde(deserialize_with = "crate::data::nan")]
    pub simulated_s: f64,
    /// This thread's CPU time for the run (world build included), s.
    #[serde(deserialize_with = "crate::data::nan")]
    pub cpu_s: f64,
    /// Horizontal centre-of-mass travel from the start to rest, m (NaN without rest).
    #[serde(deserialize_with = "crate::data::nan")]
    pub total_travel_m: f64,
    #[serde(deserialize_with = "crate::data::nan")]
    pub airborne_time_s: f64,
    #[serde(deserialize_with = "crate::data::nan")]
    pub airborne_distance_m: f64,
    /// Deepest pedestrian–ground penetration of any contact point over the run, m.
    #[serde(deserialize_with = "crate::data::nan")]
    pub max_penetration_ground_m: f64,
    /// Deepest penetration between two pedestrian bodies, m.
    #[serde(deserialize_with = "crate::data::nan")]
    pub max_penetration_self_m: f64,
    /// Largest joint anchor gap (less the girdle's allowed slide), m.
    #[serde(deserialize_with = "crate::data::nan")]
    pub max_joint_gap_m: f64,
    /// Largest angle any free joint axis stood beyond its limit at the end of a step, rad.
    #[serde(deserialize_with = "crate::data::nan")]
    pub max_joint_limit_excess_rad: f64,
    /// Steps that began past a limit whose row was off (pedimpact expects 0).
    pub limit_misses: u64,
}

impl Outcome {
    /// The same physics: every measured field equal (the CPU time aside).
    pub fn same_physics(&self, o: &Outcome) -> bool {
        let eq = |a: f64, b: f64| a == b || (a.is_nan() && b.is_nan());
        self.status == o.status
            && self.steps == o.steps
            && eq(self.total_travel_m, o.total_travel_m)
            && eq(self.airborne_time_s, o.airborne_time_s)
            && eq(self.airborne_distance_m, o.airborne_distance_m)
            && eq(self.max_penetration_ground_m, o.max_penetration_ground_m)
            && eq(
                self.max_joint_limit_excess_rad,
                o.max_joint_limit_excess_rad,
            )
            && eq(self.max_joint_gap_m, o.max_joint_gap_m)
    }
}

/// This thread's CPU time, s (`CLOCK_THREAD_CPUTIME_ID`: not the other developers' load, nor waiting).
pub fn thread_cpu_s() -> f64 {
    let mut t = libc::timespec {
        tv_sec: 0,
        tv_nsec: 0,
    };
    // SAFETY: a valid out-pointer to a timespec.
    unsafe { libc::clock_gettime(libc::CLOCK_THREAD_CPUTIME_ID, &mut t) };
    t.tv_sec as f64 + t.tv_nsec as f64 * 1e-9
}

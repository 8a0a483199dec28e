//! What the E7-landing probes (`multibody_probe`, `equal_accuracy`) measure, shared: the 17 launches of
//! `scenarios/paper/e3-e7-launch-angle-dummy.yaml` run once per variant (a variant being its compiled
//! models), alternating, with thread CPU, the solver-health figures and tests/ledger.rs's E3–E7 figures.
//! Included by each probe with `#[path = "support/landings.rs"] mod landings;` (not an example itself).

use pedimpact::core::clock::thread_cpu_s;
use pedimpact::dummy::measure::worst_joint_limit_excess;
use pedimpact::model::Model;
use pedimpact::report::closed_form;
use pedimpact::run::{self, NoObserver, RunOutcome};
use pedimpact::scenario::{self, RunSpec};
use std::path::PathBuf;

pub fn load(file: &str) -> Vec<RunSpec> {
    let root = PathBuf::from(env!("CARGO_MANIFEST_DIR"));
    scenario::load(&root.join(file)).expect("shipped scenario loads")
}

pub fn metric(o: &RunOutcome, name: &str) -> f64 {
    o.metrics
        .iter()
        .find(|m| m.name == name)
        .map_or(f64::NAN, |m| m.value)
}

/// What one variant measured over its runs.
#[derive(Default, Clone)]
pub struct Measured {
    pub cpu_s: Vec<f64>,
    pub sim_s: f64,
    pub pen_ground_m: f64,
    pub pen_self_m: f64,
    pub excess_rad: f64,
    pub excess_joint: String,
    pub gap_m: f64,
    /// Runs of the last pass that did not end at rest.
    pub not_at_rest: usize,
    /// Runs of the last pass whose `health_flag` was raised.
    pub unhealthy: usize,
    pub outcomes: Vec<RunOutcome>,
}

pub fn run_all(models: &[Model], m: &mut Measured) {
    let t = thread_cpu_s();
    let outcomes: Vec<RunOutcome> = models
        .iter()
        .map(|x| run::simulate(x, &mut NoObserver).expect("runs"))
        .collect();
    m.cpu_s.push(thread_cpu_s() - t);
    (m.sim_s, m.not_at_rest, m.unhealthy) = (0.0, 0, 0);
    for (o, x) in outcomes.iter().zip(models) {
        m.sim_s += o.steps as f64 * x.integrator.dt_s;
        m.pen_ground_m = m.pen_ground_m.max(metric(o, "max_penetration_ground_m"));
        m.pen_self_m = m.pen_self_m.max(metric(o, "max_penetration_self_m"));
        m.gap_m = m.gap_m.max(metric(o, "max_joint_gap_m"));
        m.not_at_rest += (o.status != pedimpact::core::trace::RunStatus::Rest) as usize;
        m.unhealthy += (metric(o, "health_flag") != 0.0) as usize;
        if let Some((j, v)) = worst_joint_limit_excess(&o.metrics) {
            if v > m.excess_rad {
                m.excess_rad = v;
                m.excess_joint = j.to_string();
            }
        }
    }
    m.outcomes = outcomes;
}

/// The variants' measurements, alternating over `reps` repetitions (which goes first rotates).
pub fn side_by_side(models: &[Vec<Model>], reps: usize) -> Vec<Measured> {
    let mut out = vec![Measured::default(); models.len()];
    for rep in 0..reps {
        for k in 0..models.len() {
            let v = (k + rep) % models.len();
            run_all(&models[v], &mut out[v]);
        }
    }
    out
}

pub fn pct(x: f64, reference: f64) -> f64 {
    100.0 * (x - reference) / reference
}

/// tests/ledger.rs's E3–E7 figures of the 17 launches, %: worst airborne time, worst airborne distance,
/// landing slope (E5), Searle slope (E6), worst total travel (E7).
pub fn e3_e7(models: &[Model], outcomes: &[RunOutcome]) -> [f64; 5] {
    let (v, mu) = (30.0 * 0.44704, 0.6);
    let (mut w3, mut w4, mut w7) = (0.0f64, 0.0f64, 0.0f64);
    let (mut dvz, mut dvx, mut sx, mut travel) = (vec![], vec![], vec![], vec![]);
    for (m, o) in models.iter().zip(outcomes) {
        let g = m.gravity_mps2;
        let th = m
            .parameters
            .iter()
            .find(|p| p.path == "launch.angle")
            .expect("swept angle")
            .value_si;
        w3 = w3.max(
            pct(
                metric(o, "airborne_time_s"),
                closed_form::airborne_time(v, th, g),
            )
            .abs(),
        );
        w4 = w4.max(
            pct(
                metric(o, "airborne_distance_m"),
                closed_form::range(v, th, g),
            )
            .abs(),
        );
        let t = metric(o, "total_travel_m");
        w7 = w7.max(pct(t, closed_form::eq48(v, th, mu, g)).abs());
        let z = metric(o, "landing_impulse_dvz_mps");
        if z < 15.0 * 0.44704 {
            dvz.push(z);
            dvx.push(metric(o, "landing_dvx_mps"));
        }
        if th < closed_form::boundary_angle(mu) {
            sx.push((th.cos() + mu * th.sin()).powi(2));
            travel.push(t);
        }
    }
    let slope =
        |x: &[f64], y: &[f64]| pedimpact::core::stats::fit_line(x, y).map_or(f64::NAN, |f| f.slope);
    let g = models[0].gravity_mps2;
    [
        w3,
        w4,
        pct(-slope(&dvz, &dvx), mu),
        pct(slope(&sx, &travel), v * v / (2.0 * g * mu)),
        w7,
    ]
}

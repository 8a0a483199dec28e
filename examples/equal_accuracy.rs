//! pedimpact's cheapest solver settings at the MuJoCo peer's accuracy (issue 27, docs/performance.md).
//!
//! `cargo run --release --example equal_accuracy [-- REPS]` runs the 17 E7 dummy landings
//! (`scenarios/paper/e3-e7-launch-angle-dummy.yaml`: 30 mph, 5°…85°, mu 0.6) at each of a list of solver
//! settings (step, substeps, PGS iterations, contact frequency), the settings alternating over REPS
//! repetitions (default 3), and prints per setting: thread CPU per 10 s simulated (median), the worst
//! ground and self penetration (mm), the worst joint-limit excess (degrees, which joint), the worst joint
//! gap (mm), and the worst E3, E4 and E7 error against their closed forms (%). The peer's bar
//! (`../shared/tools/mujoco-peer/README.md`) is ≤ 5 mm of penetration and ≤ 2° of joint-limit excess over
//! its landings; MuJoCo was timed at its cheapest setting that meets it, and this prints which of these
//! settings meet it, so that pedimpact can be timed the same way.

#[path = "support/landings.rs"]
mod landings;

use landings::{e3_e7, load, side_by_side};
use pedimpact::core::units::{Frequency, Time};
use pedimpact::model::{self, Model};
use pedimpact::report::ensemble::percentile;
use pedimpact::scenario::RunSpec;

/// One solver setting: step (s), substeps, PGS iterations per substep, contact frequency (Hz).
#[derive(Clone, Copy)]
struct Setting {
    dt_s: f64,
    substeps: u32,
    pgs: u32,
    contact_hz: f64,
    /// rapier's joint warm start (`IntegratorModel::warmstart_joints`).
    warmstart_joints: bool,
}

impl Setting {
    fn label(&self) -> String {
        format!(
            "{} ms, {} substeps, {} PGS, {} Hz{}",
            self.dt_s * 1e3,
            self.substeps,
            self.pgs,
            self.contact_hz,
            if self.warmstart_joints {
                ", joints warm-started"
            } else {
                ""
            }
        )
    }
}

/// The 17 landings compiled at one setting.
fn compile(runs: &[RunSpec], s: Setting) -> Vec<Model> {
    runs.iter()
        .map(|r| {
            let mut r = r.clone();
            let i = &mut r.scenario.integrator;
            (i.dt, i.substeps, i.pgs_iterations) = (Time(s.dt_s), s.substeps, Some(s.pgs));
            i.contact_frequency = Some(Frequency(s.contact_hz));
            let mut m = model::compile(&r);
            m.integrator.warmstart_joints = s.warmstart_joints;
            m
        })
        .collect()
}

fn main() {
    let reps: usize = std::env::args()
        .nth(1)
        .and_then(|s| s.parse().ok())
        .unwrap_or(3);
    let runs = load("scenarios/paper/e3-e7-launch-angle-dummy.yaml");
    let s = |dt_ms: f64, substeps, pgs, contact_hz, warmstart_joints| Setting {
        dt_s: dt_ms * 1e-3,
        substeps,
        pgs,
        contact_hz,
        warmstart_joints,
    };
    let settings = [
        s(1.0, 4, 4, 300.0, false), // as shipped
        s(1.0, 4, 4, 300.0, true),
        s(1.0, 4, 2, 300.0, false),
        s(1.0, 4, 1, 300.0, false),
        s(1.0, 2, 4, 300.0, false),
        s(2.0, 8, 2, 300.0, false),
        s(2.0, 8, 1, 300.0, false),
        s(2.0, 6, 1, 300.0, false),
        s(2.5, 10, 1, 300.0, false),
        s(3.0, 12, 1, 300.0, false),
    ];
    let models: Vec<Vec<Model>> = settings.iter().map(|&st| compile(&runs, st)).collect();
    let measured = side_by_side(&models, reps);
    let per10 = |k: usize| 10.0 * percentile(&measured[k].cpu_s, 50.0) / measured[k].sim_s;
    println!("| setting | CPU s per 10 s simulated (median of {reps}) | vs shipped | ground penetration (mm) | self (mm) | joint-limit excess (°) | joint gap (mm) | health flags | E3 worst (%) | E4 worst (%) | E7 worst (%) | within 5 mm and 2° |");
    println!("|---|---|---|---|---|---|---|---|---|---|---|---|");
    for (k, (st, p)) in settings.iter().zip(&measured).enumerate() {
        let [e3, e4, _, _, e7] = e3_e7(&models[k], &p.outcomes);
        let ok = p.pen_ground_m <= 5e-3 && p.pen_self_m <= 5e-3 && p.excess_rad.to_degrees() <= 2.0;
        println!(
            "| {} | {:.3} | {:.3} | {:.2} | {:.2} | {:.2} {} | {:.2} | {} | {e3:.3} | {e4:.3} | {e7:.3} | {} |",
            st.label(),
            per10(k),
            per10(k) / per10(0),
            p.pen_ground_m * 1e3,
            p.pen_self_m * 1e3,
            p.excess_rad.to_degrees(),
            p.excess_joint,
            p.gap_m * 1e3,
            p.unhealthy,
            if ok { "yes" } else { "no" }
        );
    }
}

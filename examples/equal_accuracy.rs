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

use pedimpact::core::clock::thread_cpu_s;
use pedimpact::core::units::{Frequency, Time};
use pedimpact::dummy::measure::worst_joint_limit_excess;
use pedimpact::model;
use pedimpact::report::closed_form;
use pedimpact::run::{self, NoObserver, RunOutcome};
use pedimpact::scenario::{self, RunSpec};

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

/// What one pass over the 17 landings measured.
#[derive(Default, Clone)]
struct Pass {
    cpu_s: f64,
    sim_s: f64,
    pen_ground_m: f64,
    pen_self_m: f64,
    gap_m: f64,
    excess_rad: f64,
    excess_joint: String,
    e3_pct: f64,
    e4_pct: f64,
    e7_pct: f64,
    unhealthy: usize,
}

fn metric(o: &RunOutcome, name: &str) -> f64 {
    o.metrics
        .iter()
        .find(|m| m.name == name)
        .map_or(f64::NAN, |m| m.value)
}

fn pct(x: f64, reference: f64) -> f64 {
    100.0 * (x - reference) / reference
}

fn pass(runs: &[RunSpec], s: Setting) -> Pass {
    let models: Vec<_> = runs
        .iter()
        .map(|r| {
            let mut r = r.clone();
            let i = &mut r.scenario.integrator;
            (i.dt, i.substeps, i.pgs_iterations) = (Time(s.dt_s), s.substeps, Some(s.pgs));
            i.contact_frequency = Some(Frequency(s.contact_hz));
            let mut m = model::compile(&r);
            m.integrator.warmstart_joints = s.warmstart_joints;
            m
        })
        .collect();
    let t = thread_cpu_s();
    let outcomes: Vec<RunOutcome> = models
        .iter()
        .map(|m| run::simulate(m, &mut NoObserver).expect("runs"))
        .collect();
    let mut p = Pass {
        cpu_s: thread_cpu_s() - t,
        ..Pass::default()
    };
    for ((o, m), r) in outcomes.iter().zip(&models).zip(runs) {
        p.sim_s += o.steps as f64 * m.integrator.dt_s;
        p.pen_ground_m = p.pen_ground_m.max(metric(o, "max_penetration_ground_m"));
        p.pen_self_m = p.pen_self_m.max(metric(o, "max_penetration_self_m"));
        p.gap_m = p.gap_m.max(metric(o, "max_joint_gap_m"));
        if metric(o, "health_flag") != 0.0 {
            p.unhealthy += 1;
        }
        if let Some((j, v)) = worst_joint_limit_excess(&o.metrics) {
            if v > p.excess_rad {
                p.excess_rad = v;
                p.excess_joint = j.to_string();
            }
        }
        let launch = r.scenario.launch.as_ref().expect("E7 launches");
        let (v, th, mu, g) = (launch.speed.0, launch.angle.0, 0.6, m.gravity_mps2);
        let e3 = pct(
            metric(o, "airborne_time_s"),
            closed_form::airborne_time(v, th, g),
        );
        let e4 = pct(
            metric(o, "airborne_distance_m"),
            closed_form::range(v, th, g),
        );
        let e7 = pct(metric(o, "total_travel_m"), closed_form::eq48(v, th, mu, g));
        p.e3_pct = p.e3_pct.max(e3.abs());
        p.e4_pct = p.e4_pct.max(e4.abs());
        p.e7_pct = p.e7_pct.max(e7.abs());
    }
    p
}

fn median(mut v: Vec<f64>) -> f64 {
    v.sort_by(f64::total_cmp);
    v[v.len() / 2]
}

fn main() {
    let reps: usize = std::env::args()
        .nth(1)
        .and_then(|s| s.parse().ok())
        .unwrap_or(3);
    let file = std::path::Path::new(env!("CARGO_MANIFEST_DIR"))
        .join("scenarios/paper/e3-e7-launch-angle-dummy.yaml");
    let runs = scenario::load(&file).expect("the shipped E7 file loads");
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
    let mut cpu: Vec<Vec<f64>> = vec![vec![]; settings.len()];
    let mut last: Vec<Pass> = vec![Pass::default(); settings.len()];
    for rep in 0..reps {
        for k in 0..settings.len() {
            // Rotate which setting goes first, so that no setting always runs on a warm or cold cache.
            let i = (k + rep) % settings.len();
            let p = pass(&runs, settings[i]);
            cpu[i].push(p.cpu_s / p.sim_s * 10.0);
            last[i] = p;
        }
    }
    println!("| setting | CPU s per 10 s simulated (median of {reps}) | vs shipped | ground penetration (mm) | self (mm) | joint-limit excess (°) | joint gap (mm) | health flags | E3 worst (%) | E4 worst (%) | E7 worst (%) | within 5 mm and 2° |");
    println!("|---|---|---|---|---|---|---|---|---|---|---|---|");
    let shipped = median(cpu[0].clone());
    for (i, st) in settings.iter().enumerate() {
        let p = &last[i];
        let c = median(cpu[i].clone());
        let ok = p.pen_ground_m <= 5e-3 && p.pen_self_m <= 5e-3 && p.excess_rad.to_degrees() <= 2.0;
        println!(
            "| {} | {c:.3} | {:.3} | {:.2} | {:.2} | {:.2} {} | {:.2} | {} | {:.3} | {:.3} | {:.3} | {} |",
            st.label(),
            c / shipped,
            p.pen_ground_m * 1e3,
            p.pen_self_m * 1e3,
            p.excess_rad.to_degrees(),
            p.excess_joint,
            p.gap_m * 1e3,
            p.unhealthy,
            p.e3_pct,
            p.e4_pct,
            p.e7_pct,
            if ok { "yes" } else { "no" }
        );
    }
}

//! Speed at equal accuracy (`cargo bench --bench speed`; issue 27, docs/performance.md): CPU per simulated
//! second of each workload with `integrator.phases: fixed` (A, every step at the scenario's settings, as
//! shipped) and `adaptive` (B, the impact's settings only while the vehicle touches or nears the
//! pedestrian: `src/run/phases.rs`), side by side in one run, as the ratio B/A, with the accuracy figures that
//! bound the speed: the worst penetration per contact pair (pedestrian–ground, –vehicle, self) and the
//! worst joint-limit excess (which joint).
//!
//! Workloads (from the shipped scenarios, no logs, one thread):
//! - an E9 member per scenario: `e9-s{1..4}__speed=30mph__m00` and `…40mph__m00`;
//! - a side-on sedan strike: the first member of `scenarios/validation/side-on-sedan-40kmh.yaml`;
//! - the E7 dummy landings: the 17 launches of `scenarios/paper/e3-e7-launch-angle-dummy.yaml` (no vehicle:
//!   `adaptive` leaves them unchanged, so B/A is the noise of the measurement);
//! - a small estimate: the worked example `scenarios/cases/crown-victoria-table4-throw.yaml` at
//!   `SPEED_BENCH_SAMPLES` samples (default 50, the least `estimate` takes; 400 is the case), one
//!   worker thread, once per variant (`SPEED_BENCH_SAMPLES=0` skips it).
//!
//! CPU time is the thread's (`CLOCK_THREAD_CPUTIME_ID`; the estimate: the process's), taken with the
//! variants alternating over `SPEED_BENCH_REPS` repetitions (default 3) (which goes first rotates), median per variant. The
//! machine is shared, so absolute CPU figures carry its load (cache contention); the ratios, measured side
//! by side, much less. Instruction counts (callgrind, load-independent) are in docs/performance.md.

use pedimpact::core::clock::thread_cpu_s;
use pedimpact::dummy::measure::worst_joint_limit_excess;
use pedimpact::estimate::{self, EstimateOptions};
use pedimpact::model::{self, Model};
use pedimpact::run::{self, NoObserver};
use pedimpact::scenario::{self, Phases, RunSpec};
use std::path::{Path, PathBuf};

/// Repetitions per variant (`SPEED_BENCH_REPS`, default 3).
fn reps() -> usize {
    std::env::var("SPEED_BENCH_REPS")
        .ok()
        .and_then(|s| s.parse().ok())
        .unwrap_or(3)
}

/// CPU time of this process (all threads), s (Linux /proc; 10 ms ticks).
fn process_cpu_s() -> f64 {
    let stat = std::fs::read_to_string("/proc/self/stat").unwrap_or_default();
    let after = stat.rsplit(')').next().unwrap_or("");
    let f: Vec<&str> = after.split_whitespace().collect();
    let ticks = |i: usize| f.get(i).and_then(|x| x.parse::<f64>().ok()).unwrap_or(0.0);
    (ticks(11) + ticks(12)) / 100.0
}

fn median(mut v: Vec<f64>) -> f64 {
    v.sort_by(f64::total_cmp);
    v[v.len() / 2]
}

fn root() -> PathBuf {
    PathBuf::from(env!("CARGO_MANIFEST_DIR"))
}

fn load(file: &str) -> Vec<RunSpec> {
    scenario::load(&root().join(file)).expect("shipped scenario loads")
}

fn with_phases(r: &RunSpec, p: Phases) -> Model {
    let mut r = r.clone();
    r.scenario.integrator.phases = p;
    model::compile(&r)
}

/// What one variant of a workload measured: CPU, simulated time, accuracy.
#[derive(Default, Clone)]
struct Measured {
    cpu_s: f64,
    sim_s: f64,
    pen_ground_m: f64,
    pen_vehicle_m: f64,
    pen_self_m: f64,
    /// Worst joint-limit excess, rad, and its joint.
    excess_rad: f64,
    excess_joint: String,
    free_steps: f64,
    steps: f64,
    throw_m: Vec<f64>,
}

fn metric(o: &run::RunOutcome, name: &str) -> Option<f64> {
    o.metrics.iter().find(|m| m.name == name).map(|m| m.value)
}

fn run_all(models: &[Model]) -> Measured {
    let mut m = Measured::default();
    let t = thread_cpu_s();
    let outcomes: Vec<run::RunOutcome> = models
        .iter()
        .map(|x| run::simulate(x, &mut NoObserver).expect("runs"))
        .collect();
    m.cpu_s = thread_cpu_s() - t;
    for (o, x) in outcomes.iter().zip(models) {
        m.sim_s += o.steps as f64 * x.integrator.dt_s;
        m.steps += o.steps as f64;
        let g = |n: &str| metric(o, n).unwrap_or(0.0);
        m.pen_ground_m = m.pen_ground_m.max(g("max_penetration_ground_m"));
        m.pen_vehicle_m = m.pen_vehicle_m.max(g("max_penetration_vehicle_m"));
        m.pen_self_m = m.pen_self_m.max(g("max_penetration_self_m"));
        m.free_steps += g("solver_free_steps");
        if let Some((j, v)) = worst_joint_limit_excess(&o.metrics) {
            if v > m.excess_rad {
                m.excess_rad = v;
                m.excess_joint = j.to_string();
            }
        }
        m.throw_m.push(
            metric(o, "throw_distance_m")
                .or(metric(o, "total_travel_m"))
                .unwrap_or(f64::NAN),
        );
    }
    m
}

/// Runs A and B alternately; returns the median CPU of each and the last accuracy figures.
fn side_by_side(a: &[Model], b: &[Model]) -> (Measured, Measured) {
    let (mut ca, mut cb) = (Vec::new(), Vec::new());
    let (mut la, mut lb) = (Measured::default(), Measured::default());
    for rep in 0..reps() {
        for first in [rep % 2 == 0, rep % 2 != 0] {
            if first {
                la = run_all(a);
                ca.push(la.cpu_s);
            } else {
                lb = run_all(b);
                cb.push(lb.cpu_s);
            }
        }
    }
    la.cpu_s = median(ca);
    lb.cpu_s = median(cb);
    (la, lb)
}

fn deg(rad: f64) -> f64 {
    rad.to_degrees()
}

fn row(name: &str, a: &Measured, b: &Measured) {
    let per = |m: &Measured| m.cpu_s / m.sim_s;
    let throw = if a.throw_m.len() == 1 {
        format!("{:.3} / {:.3} m", a.throw_m[0], b.throw_m[0])
    } else {
        String::from("-")
    };
    println!(
        "| {name} | {:.2} | {:.3} | {:.3} | **{:.2}** | {:.0} % | {:.2} / {:.2} | {:.2} / {:.2} | {:.2} / {:.2} | {:.2}° {} / {:.2}° {} | {throw} |",
        a.sim_s,
        per(a),
        per(b),
        per(b) / per(a),
        100.0 * b.free_steps / b.steps,
        1e3 * a.pen_ground_m,
        1e3 * b.pen_ground_m,
        1e3 * a.pen_vehicle_m,
        1e3 * b.pen_vehicle_m,
        1e3 * a.pen_self_m,
        1e3 * b.pen_self_m,
        deg(a.excess_rad),
        a.excess_joint,
        deg(b.excess_rad),
        b.excess_joint,
    );
}

fn estimate_case(dir: &Path, phases: &str, samples: u32) -> (f64, f64) {
    let text =
        std::fs::read_to_string(root().join("scenarios/cases/crown-victoria-table4-throw.yaml"))
            .expect("the worked example");
    let text = text.replacen(
        "  duration: 20 s",
        &format!("  duration: 20 s\n  phases: {phases}"),
        1,
    );
    assert!(
        text.contains("phases:"),
        "the case has an integrator duration line"
    );
    let case = dir.join(format!("case-{phases}.yaml"));
    std::fs::write(&case, text).unwrap();
    let c = process_cpu_s();
    let e = estimate::estimate(
        &case,
        &EstimateOptions {
            out_dir: dir.join(format!("out-{phases}")),
            jobs: 1,
            logs: false,
            resume: false,
            samples: Some(samples),
            progress: false,
        },
    )
    .expect("the worked example runs");
    let median = e
        .cases
        .first()
        .and_then(|c| c.outcome.as_ref().ok())
        .map_or(f64::NAN, |p| p.reported.median / 0.44704);
    (process_cpu_s() - c, median)
}

fn main() {
    println!("| workload | simulated s | A fixed: CPU s per simulated s | B adaptive | B/A | B: steps at free settings | penetration ground, mm A / B | vehicle | self | joint-limit excess A / B | throw A / B |");
    println!("|---|---|---|---|---|---|---|---|---|---|---|");
    let e9: Vec<RunSpec> = (1..=4)
        .flat_map(|n| load(&format!("scenarios/paper/e9-scenario-{n}.yaml")))
        .collect();
    let (mut all_a, mut all_b) = (Vec::new(), Vec::new());
    for mph in [30, 40] {
        for n in 1..=4 {
            let id = format!("e9-s{n}__speed={mph}mph__m00");
            let r = e9.iter().find(|r| r.run_id == id).expect("E9 member");
            let (a, b) = (
                with_phases(r, Phases::Fixed),
                with_phases(r, Phases::Adaptive),
            );
            all_a.push(a.clone());
            all_b.push(b.clone());
            let (ma, mb) = side_by_side(&[a], &[b]);
            row(&id, &ma, &mb);
        }
    }
    let (ma, mb) = side_by_side(&all_a, &all_b);
    row("the 8 E9 members together", &ma, &mb);

    let side = load("scenarios/validation/side-on-sedan-40kmh.yaml");
    let (ma, mb) = side_by_side(
        &[with_phases(&side[0], Phases::Fixed)],
        &[with_phases(&side[0], Phases::Adaptive)],
    );
    row(&format!("side-on sedan ({})", side[0].run_id), &ma, &mb);

    let e7 = load("scenarios/paper/e3-e7-launch-angle-dummy.yaml");
    let a: Vec<Model> = e7.iter().map(|r| with_phases(r, Phases::Fixed)).collect();
    let b: Vec<Model> = e7
        .iter()
        .map(|r| with_phases(r, Phases::Adaptive))
        .collect();
    let (ma, mb) = side_by_side(&a, &b);
    row(
        &format!("E7 dummy landings ({} launches, no vehicle)", e7.len()),
        &ma,
        &mb,
    );
    println!(
        "E7 dummy landings: {:.3} s CPU per 10 s simulated (fixed)",
        10.0 * ma.cpu_s / ma.sim_s
    );

    let samples: u32 = std::env::var("SPEED_BENCH_SAMPLES")
        .ok()
        .and_then(|s| s.parse().ok())
        .unwrap_or(50);
    if samples == 0 {
        return;
    }
    let dir = tempfile::tempdir().unwrap();
    let (mut ca, mut cb) = (Vec::new(), Vec::new());
    let (mut va, mut vb) = (f64::NAN, f64::NAN);
    for rep in 0..1 {
        for first in [rep % 2 == 0, rep % 2 != 0] {
            let sub = dir.path().join(format!("r{rep}"));
            std::fs::create_dir_all(&sub).unwrap();
            if first {
                let (c, v) = estimate_case(&sub, "fixed", samples);
                ca.push(c);
                va = v;
            } else {
                let (c, v) = estimate_case(&sub, "adaptive", samples);
                cb.push(c);
                vb = v;
            }
        }
    }
    let (ca, cb) = (median(ca), median(cb));
    println!(
        "estimate, crown-victoria-table4-throw at {samples} samples, 1 thread: A fixed {ca:.1} s CPU, B adaptive {cb:.1} s CPU, B/A {:.2}; median estimate A {va:.2} mph, B {vb:.2} mph",
        cb / ca
    );
}

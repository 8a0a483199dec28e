//! Benchmark of the articulated dummy (`cargo bench --bench dummy`): single-threaded steps per second of a
//! dummy world, bare (`World::step_physics` only) and inside the full run loop (contacts, measurements,
//! solver health, no log), and the wall time of one complete E7 dummy run (30° launch at 30 mph, launch to
//! rest) from the shipped scenario. Plain `std::time::Instant`, best and median of several repetitions.
//!
//! Every case runs twice, as the reference (every joint-limit row at every step) and as shipped (limit rows
//! only near the limits, `DummyModel::dynamic_limits`), repetitions alternating so both see the same machine
//! load; the last column is the ratio of the medians (shipped / reference).

use pedimpact::{model, run, scenario, world};
use std::path::Path;
use std::time::Instant;

const REPS: usize = 5;

fn scenario_model(file: &str, run_filter: &str) -> model::Model {
    let path = Path::new(env!("CARGO_MANIFEST_DIR"))
        .join("scenarios/paper")
        .join(file);
    let runs = scenario::load(&path).expect("shipped scenario loads");
    let r = runs
        .iter()
        .find(|r| r.run_id.contains(run_filter))
        .expect("run in scenario");
    model::compile(r)
}

/// The reference and the shipped variant of a model.
fn variants(m: &model::Model) -> [model::Model; 2] {
    let mut reference = m.clone();
    if let model::PedestrianModel::Dummy(d) = &mut reference.pedestrian {
        d.dynamic_limits = false;
    }
    let mut shipped = m.clone();
    if let model::PedestrianModel::Dummy(d) = &mut shipped.pedestrian {
        d.dynamic_limits = true;
    }
    [reference, shipped]
}

fn stats(mut xs: Vec<f64>) -> (f64, f64) {
    xs.sort_by(|a, b| a.partial_cmp(b).unwrap());
    (xs[xs.len() - 1], xs[xs.len() / 2])
}

/// Runs `f` on both variants, alternating (and alternating which goes first), REPS times each; returns the
/// samples per variant.
fn alternate<T>(m: &model::Model, mut f: impl FnMut(&model::Model) -> T) -> [Vec<T>; 2] {
    let vs = variants(m);
    let mut out = [Vec::new(), Vec::new()];
    for rep in 0..REPS {
        for k in [rep % 2, 1 - rep % 2] {
            out[k].push(f(&vs[k]));
        }
    }
    out
}

fn row(case: &str, steps: u64, samples: [Vec<f64>; 2]) {
    let [(rb, rm), (sb, sm)] = samples.map(stats);
    println!(
        "{case:<56} {steps:>6} {rb:>9.0} {rm:>9.0} {sb:>9.0} {sm:>9.0} {:>7.3}",
        sm / rm
    );
}

fn main() {
    println!(
        "pedimpact dummy benchmark: 1 thread, release, {REPS} repetitions per variant, alternating"
    );
    println!(
        "{:<56} {:>6} {:>19} {:>19} {:>7}",
        "", "", "reference steps/s", "shipped steps/s", "ratio"
    );
    println!(
        "{:<56} {:>6} {:>9} {:>9} {:>9} {:>9} {:>7}",
        "case", "steps", "best", "median", "best", "median", "med"
    );
    let bare = |steps: usize| {
        move |m: &model::Model| {
            let mut w = world::build(m);
            let t = Instant::now();
            for _ in 0..steps {
                w.step_physics();
            }
            steps as f64 / t.elapsed().as_secs_f64()
        }
    };
    let slide = scenario_model("e2-deceleration-dummy.yaml", "");
    row(
        "lying dummy sliding at 30 mph (E2 settings), bare step",
        2000,
        alternate(&slide, bare(2000)),
    );
    let standing_text = "pedestrian: {model: dummy, support: none}\nintegrator: {substeps: 4, pgs_iterations: 4, contact_frequency: 300, contact_damping_ratio: 1}\n";
    let standing = model::compile(
        &scenario::load_str(Path::new("standing.yaml"), standing_text).expect("scenario")[0],
    );
    row(
        "standing dummy released, collapsing (E2 settings), bare",
        2000,
        alternate(&standing, bare(2000)),
    );
    let e7 = scenario_model("e3-e7-launch-angle-dummy.yaml", "angle=30deg");
    let mut walls = Vec::new();
    for (name, m) in [("E2", &slide), ("E7", &e7)] {
        let mut steps = 0;
        let samples = alternate(m, |m| {
            let t = Instant::now();
            let o = run::simulate(m, &mut run::NoObserver).expect("run");
            let el = t.elapsed().as_secs_f64();
            steps = o.steps;
            (o.steps as f64 / el, -el)
        });
        let [r0, r1] = samples
            .clone()
            .map(|v| v.iter().map(|x| x.0).collect::<Vec<_>>());
        let [w0, w1] = samples.map(|v| v.iter().map(|x| x.1).collect::<Vec<_>>());
        row(
            &format!("{name} dummy run, full run loop to rest"),
            steps,
            [r0, r1],
        );
        walls.push((name, steps, [w0, w1]));
    }
    println!();
    println!(
        "{:<56} {:>6} {:>19} {:>19} {:>7}",
        "wall time of one complete run", "", "reference s", "shipped s", "ratio"
    );
    for (name, steps, w) in walls {
        let [(rb, rm), (sb, sm)] = w.map(stats);
        println!(
            "{:<56} {steps:>6} {:>9.3} {:>9.3} {:>9.3} {:>9.3} {:>7.3}",
            format!("{name} dummy run (launch to rest)"),
            -rb,
            -rm,
            -sb,
            -sm,
            sm / rm
        );
    }
}

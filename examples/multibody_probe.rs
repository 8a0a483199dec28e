//! rapier's reduced-coordinate multibody joints for the dummy against its impulse joints (issue 27, item 3;
//! docs/performance.md, "Multibody (reduced-coordinate) joints for the dummy: measured").
//!
//! `cargo run --release --example multibody_probe [-- VARIANT…]` runs the E7 dummy landings (the 17
//! launches of `scenarios/paper/e3-e7-launch-angle-dummy.yaml`, its integrator settings, no log, one
//! thread) with each VARIANT (default: all), alternating over `MULTIBODY_PROBE_REPS` repetitions (default 3;
//! which goes first rotates), and prints per variant the median thread CPU per 10 s simulated, the worst
//! ground and self penetration, the worst joint-limit excess (the relative rotation's 2·atan2(q_i, q_w), as
//! the impulse limits read it) and its joint, the worst joint gap, the runs that did not end at rest, and
//! the E3, E4, E5, E6, E7 figures of tests/ledger.rs, then each variant's total travel launch by launch
//! against `impulse`. Variants (`src/dummy/compile.rs`, `JointSolver`):
//! - `impulse`: as shipped (impulse joints, ForceBased motors, limit rows near the limits);
//! - `mb-springs`: one multibody, springs and dampers in the generalized dynamics (only limits and contacts
//!   are constraints: MuJoCo's approach), limit rows near the limits;
//! - `mb-springs-all-limits`: the same with every limit row at every step;
//! - `mb-motors`: one multibody with the impulse model's ForceBased motors as constraint rows.
//!
//! `… -- once VARIANT [N]` runs the 17 launches (or the first N) once with one variant and prints its CPU
//! (for `valgrind --tool=callgrind`); `… -- readings` compares, over the 17 launches of `mb-springs`, the
//! multibody's own joint coordinates (what its limit rows act on) with the rotation reading, and the joint
//! gaps, every step.

#[path = "support/landings.rs"]
mod landings;

use landings::{e3_e7, load, metric, pct, run_all, side_by_side, Measured};
use pedimpact::dummy::JointSolver;
use pedimpact::model::{self, Model, PedestrianModel};
use pedimpact::report::ensemble::percentile;
use pedimpact::scenario::RunSpec;

const VARIANTS: [&str; 4] = [
    "impulse",
    "mb-springs",
    "mb-springs-all-limits",
    "mb-motors",
];

/// The runs compiled with a variant's joints.
fn compile(runs: &[RunSpec], variant: &str) -> Vec<Model> {
    runs.iter()
        .map(|r| {
            let mut m = model::compile(r);
            let PedestrianModel::Dummy(d) = &mut m.pedestrian else {
                panic!("{}: not a dummy run", r.run_id)
            };
            (d.joint_solver, d.dynamic_limits) = match variant {
                "impulse" => (JointSolver::Impulse, true),
                "mb-springs" => (
                    JointSolver::Multibody {
                        implicit_springs: true,
                    },
                    true,
                ),
                "mb-springs-all-limits" => (
                    JointSolver::Multibody {
                        implicit_springs: true,
                    },
                    false,
                ),
                "mb-motors" => (
                    JointSolver::Multibody {
                        implicit_springs: false,
                    },
                    true,
                ),
                _ => panic!("unknown variant {variant}: one of {VARIANTS:?}"),
            };
            m
        })
        .collect()
}

fn print_table(names: &[&str], ms: &[Measured], models: &[Vec<Model>]) {
    println!("| variant | simulated s | CPU s per 10 s simulated (median) | vs impulse | ground penetration, mm | self, mm | joint-limit excess | joint gap, mm | not at rest | E3 / E4 / E5 / E6 / E7, % |");
    println!("|---|---|---|---|---|---|---|---|---|---|");
    let per10 = |m: &Measured| 10.0 * percentile(&m.cpu_s, 50.0) / m.sim_s;
    for (k, (n, m)) in names.iter().zip(ms).enumerate() {
        let f = e3_e7(&models[k], &m.outcomes);
        let e = format!(
            "{:.3} / {:.3} / {:.3} / {:.3} / {:.3}",
            f[0], f[1], f[2], f[3], f[4]
        );
        println!(
            "| {n} | {:.2} | {:.3} (runs: {}) | {:.2} | {:.2} | {:.2} | {:.2}° {} | {:.4} | {} | {e} |",
            m.sim_s,
            per10(m),
            m.cpu_s
                .iter()
                .map(|c| format!("{:.2}", 10.0 * c / m.sim_s))
                .collect::<Vec<_>>()
                .join(", "),
            per10(m) / per10(&ms[0]),
            1e3 * m.pen_ground_m,
            1e3 * m.pen_self_m,
            m.excess_rad.to_degrees(),
            m.excess_joint,
            1e3 * m.gap_m,
            m.not_at_rest,
        );
    }
    for (n, m) in names.iter().zip(ms).skip(1) {
        let d: Vec<f64> = m
            .outcomes
            .iter()
            .zip(&ms[0].outcomes)
            .map(|(b, a)| pct(metric(b, "total_travel_m"), metric(a, "total_travel_m")))
            .collect();
        let worst = d.iter().map(|x| x.abs()).fold(0.0, f64::max);
        let list: Vec<String> = d.iter().map(|x| format!("{x:+.2}")).collect();
        println!(
            "{n}: travel vs impulse, % per launch: {} (worst |Δ| {worst:.2} %)",
            list.join(" ")
        );
    }
}

/// `readings`: the multibody's joint coordinates against the rotation reading, every step of the 17
/// launches (mb-springs).
fn readings(runs: &[RunSpec]) {
    let (mut worst_diff, mut worst_coord_excess) =
        ((0.0f64, String::new()), (0.0f64, String::new()));
    let mut worst_gap = (0.0f64, String::new());
    for m in compile(runs, "mb-springs") {
        let mut s = pedimpact::run_state::build(&m);
        let steps = (m.integrator.duration_s / m.integrator.dt_s) as usize;
        let d = s.dummy.clone().expect("dummy");
        let mbj = d.multibody.as_ref().expect("multibody");
        for _ in 0..steps.min(6000) {
            s.step_physics();
            for (k, r) in mbj.joints.iter().enumerate() {
                let (mb, id) = s.physics.multibody_joints.get(r.handle).expect("joint");
                let data = &mb.link(id).expect("link").joint().data;
                let gap = pedimpact::dummy::pose::gap_between(&s.physics, r.parent, r.child, data);
                if gap > worst_gap.0 {
                    worst_gap = (gap, format!("{} ({})", d.limits[k].name, m.run_id));
                }
            }
            for (k, l) in d.limits.iter().enumerate() {
                let (c, a) = (mbj.coords_rad(&s.physics, k), mbj.angles_rad(&s.physics, k));
                for i in 0..l.dofs {
                    let diff = (c[i] - a[i]).abs();
                    if diff > worst_diff.0 {
                        worst_diff = (diff, format!("{} axis {i} ({})", l.name, m.run_id));
                    }
                    let ex = (l.limits_rad[i][0] - c[i]).max(c[i] - l.limits_rad[i][1]);
                    if ex > worst_coord_excess.0 {
                        worst_coord_excess = (ex, format!("{} axis {i} ({})", l.name, m.run_id));
                    }
                }
            }
        }
    }
    println!(
        "mb-springs, 17 launches, every step (up to 6 s each): worst |coordinate − rotation reading| {:.2}° at {}; worst excess by the coordinates (what the limit rows hold) {:.2}° at {}",
        worst_diff.0.to_degrees(),
        worst_diff.1,
        worst_coord_excess.0.to_degrees(),
        worst_coord_excess.1
    );
    println!(
        "worst joint gap {:.4} mm at {}",
        1e3 * worst_gap.0,
        worst_gap.1
    );
}

fn main() {
    let args: Vec<String> = std::env::args().skip(1).collect();
    let reps: usize = std::env::var("MULTIBODY_PROBE_REPS")
        .ok()
        .and_then(|s| s.parse().ok())
        .unwrap_or(3);
    let e7 = load("scenarios/paper/e3-e7-launch-angle-dummy.yaml");
    match args.first().map(String::as_str) {
        Some("once") => {
            let v = args.get(1).map_or("impulse", String::as_str);
            let n = args.get(2).and_then(|s| s.parse().ok()).unwrap_or(e7.len());
            let mut m = Measured::default();
            run_all(&compile(&e7[..n], v), &mut m);
            println!(
                "{v}: {:.3} s CPU for {:.2} s simulated",
                m.cpu_s[0], m.sim_s
            );
        }
        Some("readings") => readings(&e7),
        _ => {
            let names: Vec<&str> = if args.is_empty() {
                VARIANTS.to_vec()
            } else {
                args.iter().map(String::as_str).collect()
            };
            let models: Vec<Vec<Model>> = names.iter().map(|v| compile(&e7, v)).collect();
            print_table(&names, &side_by_side(&models, reps), &models);
        }
    }
}

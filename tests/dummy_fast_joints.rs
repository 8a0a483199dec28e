//! The dummy's joint-limit speed-up is exact: a run with limit rows only near the limits
//! (`DummyModel::dynamic_limits`, the default) is bit-identical, step by step and in every metric, to the
//! reference run that gives rapier every limit row at every step. Covers lying, standing, launched and
//! vehicle-impact runs.

use crate::common;

use pedimpact::trace::{BodyState, Event, Metric, RunHeader, RunObserver, RunStatus, StepRecord};
use pedimpact::{model, run, scenario};
use std::path::Path;

/// Every step's body states and contact impulses as raw bits.
#[derive(Default)]
struct Bits(Vec<u64>, Vec<String>);

fn push_state(out: &mut Vec<u64>, s: &BodyState) {
    let p = &s.pose;
    for x in p
        .translation_m
        .iter()
        .chain(&p.rotation_xyzw)
        .chain(&s.linvel_mps)
        .chain(&s.angvel_radps)
    {
        out.push(x.to_bits());
    }
}

impl RunObserver for Bits {
    fn begin(&mut self, _: &RunHeader, s: &[BodyState]) -> std::io::Result<()> {
        s.iter().for_each(|s| push_state(&mut self.0, s));
        Ok(())
    }
    fn step(&mut self, r: &StepRecord<'_>) -> std::io::Result<()> {
        r.bodies.iter().for_each(|s| push_state(&mut self.0, s));
        for c in r.contacts {
            self.0.push(c.normal_impulse_ns.to_bits());
            self.0.push(c.separation_m.to_bits());
        }
        Ok(())
    }
    fn event(&mut self, e: &Event) -> std::io::Result<()> {
        self.1.push(format!("{e:?}"));
        Ok(())
    }
    fn end(&mut self, s: &RunStatus, m: &[Metric]) -> std::io::Result<()> {
        self.1.push(format!("{s:?}"));
        for m in m {
            self.1.push(format!("{} {:x}", m.name, m.value.to_bits()));
        }
        Ok(())
    }
}

fn run_bits(m: &model::Model, dynamic_limits: bool) -> (Bits, u64) {
    let mut m = m.clone();
    if let model::PedestrianModel::Dummy(d) = &mut m.pedestrian {
        d.dynamic_limits = dynamic_limits;
    }
    let mut b = Bits::default();
    let o = run::simulate(&m, &mut b).expect("run");
    (b, o.steps)
}

fn shipped(file: &str, filter: &str) -> model::Model {
    let path = Path::new(env!("CARGO_MANIFEST_DIR"))
        .join("scenarios/paper")
        .join(file);
    let runs = scenario::load(&path).expect("scenario");
    model::compile(
        runs.iter()
            .find(|r| r.run_id.contains(filter))
            .expect("run"),
    )
}

fn inline(text: &str) -> model::Model {
    model::compile(&scenario::load_str(Path::new("inline.yaml"), text).expect("scenario")[0])
}

/// Mean number of limit rows rapier gets per step over the first `steps` steps (of 27 with every row), and
/// the share of steps that change the set (each change makes rapier rebuild its joint assembly).
fn mean_limit_rows(m: &model::Model, steps: usize) -> (f64, f64) {
    let mut w = pedimpact::run_state::build(m);
    let mut sum = 0u64;
    let mut changes = 0u64;
    let mut prev: Vec<u8> = Vec::new();
    for _ in 0..steps {
        w.step_physics();
        let d = w.dummy.as_ref().unwrap();
        sum += d
            .limits
            .iter()
            .map(|l| l.enabled.count_ones() as u64)
            .sum::<u64>();
        let now: Vec<u8> = d.limits.iter().map(|l| l.enabled).collect();
        changes += (!prev.is_empty() && now != prev) as u64;
        prev = now;
    }
    let misses = w.dummy.as_ref().unwrap().limit_misses;
    assert_eq!(misses, 0, "steps that began past a dropped limit");
    (sum as f64 / steps as f64, changes as f64 / steps as f64)
}

fn check(name: &str, m: &model::Model) {
    // The limit-miss sentinel must stay at zero.
    let (rows, changes) = mean_limit_rows(m, 2000);
    eprintln!(
        "{name}: mean limit rows {rows:.1} of 27 over 2000 steps, set changed in {:.1} % of steps",
        100.0 * changes
    );
    let (a, steps_a) = run_bits(m, false);
    let (b, steps_b) = run_bits(m, true);
    eprintln!("{name}: {steps_a} steps");
    assert_eq!(steps_a, steps_b, "{name}: step count");
    assert_eq!(a.1, b.1, "{name}: events, status or metrics differ");
    if let Some(i) = a.0.iter().zip(&b.0).position(|(x, y)| x != y) {
        panic!("{name}: state word {i} differs");
    }
    assert_eq!(a.0.len(), b.0.len(), "{name}: record length");
}

#[test]
fn dynamic_limits_are_bit_identical_to_all_limit_rows() {
    const SOLVER: &str = "integrator: {substeps: 4, pgs_iterations: 4, contact_frequency: 300, contact_damping_ratio: 1, duration: 4 s}\n";
    check("E2 slide", &shipped("e2-deceleration-dummy.yaml", ""));
    check(
        "E7 30 deg",
        &shipped("e3-e7-launch-angle-dummy.yaml", "angle=30deg"),
    );
    check(
        "standing collapse",
        &inline(&format!(
            "pedestrian: {{model: dummy, support: none}}\n{SOLVER}"
        )),
    );
    for (pose, angle) in [("standing", "-60 deg"), ("lying_front", "-20 deg")] {
        check(
            &format!("40 mph {pose} {angle}"),
            &inline(&format!(
                "pedestrian: {{model: dummy, pose: {pose}, support: none, position: {{z: 0.3 m}}}}\nlaunch: {{speed: 40 mph, angle: {angle}}}\n{SOLVER}"
            )),
        );
    }
    check(
        "stiff joints 200, damping 5",
        &inline(&format!(
            "pedestrian: {{model: dummy, joint_stiffness: 200, joint_damping: 5, support: none, position: {{z: 2 m}}}}\nlaunch: {{speed: 8 m/s, angle: 45 deg}}\n{SOLVER}"
        )),
    );
    for n in 1..=4 {
        let path = Path::new(env!("CARGO_MANIFEST_DIR"))
            .join(format!("scenarios/paper/e9-scenario-{n}.yaml"));
        let runs = scenario::load(&path).expect("scenario");
        for r in runs.iter().filter(|r| {
            ["20", "30", "40"]
                .iter()
                .any(|v| r.run_id.ends_with(&format!("speed={v}mph__m00")))
        }) {
            check(&r.run_id, &model::compile(r));
        }
    }
}

#[test]
fn dummy_runs_give_the_same_bytes_for_one_and_two_threads() {
    same_bytes_for_one_and_two_threads("scenarios/paper/e8-launch-speed-dummy.yaml", 5 + 2);
}

/// Vehicle strikes (controller, pitch suspension, impact measurements, ensembles) too: the front-shape
/// example's 18 runs.
#[test]
fn vehicle_strikes_give_the_same_bytes_for_one_and_two_threads() {
    same_bytes_for_one_and_two_threads("scenarios/examples/front-shapes-strike-adult.yaml", 18 + 2);
}

fn same_bytes_for_one_and_two_threads(file: &str, files_written: usize) {
    let dir = tempfile::tempdir().unwrap();
    let scenario = Path::new(env!("CARGO_MANIFEST_DIR")).join(file);
    let out = |name: &str, jobs: &str| {
        let o = dir.path().join(name);
        let st = std::process::Command::new(env!("CARGO_BIN_EXE_pedimpact"))
            .args(["run", scenario.to_str().unwrap(), "-o", o.to_str().unwrap()])
            .args(["--jobs", jobs])
            .output()
            .expect("pedimpact runs");
        assert!(
            st.status.success(),
            "{}",
            String::from_utf8_lossy(&st.stderr)
        );
        o
    };
    let (a, b) = (out("a", "1"), out("b", "2"));
    common::assert_same_files(&a, &b, files_written, "--jobs 1 and --jobs 2");
}

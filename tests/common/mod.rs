//! Helpers shared by the integration tests: run a shipped scenario through the library and read its
//! summary rows; compare two batch folders byte for byte.
#![allow(dead_code)]

pub mod calibration;

use pedimpact::batch::{self, BatchOptions, RunResult};
use std::collections::BTreeMap;
use std::path::Path;
use std::sync::{Arc, Mutex, OnceLock};

use pedimpact::report::closed_form;
pub use pedimpact::units::{MPH, STANDARD_GRAVITY_MPS2 as G};

/// Runs every run of `scenarios/paper/<file>` (no logs) and asserts each came to rest.
pub fn run_scenario(file: &str) -> Vec<RunResult> {
    all_at_rest(shipped(&format!("scenarios/paper/{file}")))
}

/// The results, after asserting that every run came to rest.
fn all_at_rest(results: Vec<RunResult>) -> Vec<RunResult> {
    for r in &results {
        assert_eq!(
            r.status, "rest",
            "{} ended {} {}",
            r.run_id, r.status, r.detail
        );
    }
    results
}

/// The runs of the shipped scenario file `rel` (relative to the repository, e.g.
/// `scenarios/validation/side-on-sedan-40kmh.yaml`), run without logs, in the file's order: run once per
/// test binary and shared by every test that reads the file unchanged. A run's results do not depend on
/// the runs it is batched with or on the thread that runs it (the batch's determinism), so the tests read
/// the same numbers as if each ran the file itself.
pub fn shipped(rel: &str) -> Vec<RunResult> {
    type Cell = Arc<OnceLock<Vec<RunResult>>>;
    static RUNS: Mutex<BTreeMap<String, Cell>> = Mutex::new(BTreeMap::new());
    let cell = RUNS
        .lock()
        .unwrap_or_else(|e| e.into_inner())
        .entry(rel.to_string())
        .or_default()
        .clone();
    cell.get_or_init(|| run_file(rel, |_| {})).clone()
}

/// Every run of the shipped file `rel` (relative to the repository), with `change` applied to each
/// expanded run first, run without logs into a temporary batch folder.
fn run_file(rel: &str, change: impl Fn(&mut pedimpact::scenario::RunSpec)) -> Vec<RunResult> {
    let path = Path::new(env!("CARGO_MANIFEST_DIR")).join(rel);
    let mut runs = batch::expand(&[path]).expect("shipped scenario loads");
    runs.iter_mut().for_each(change);
    let dir = tempfile::tempdir().unwrap();
    let opts = BatchOptions::summary_only(dir.path());
    batch::run_all(&runs, &opts).expect("batch runs")
}

/// As [`run_scenario`], with `change` applied to every expanded run first (e.g. other solver settings).
pub fn run_scenario_with(
    file: &str,
    change: impl Fn(&mut pedimpact::scenario::RunSpec),
) -> Vec<RunResult> {
    all_at_rest(run_file(&format!("scenarios/paper/{file}"), change))
}

/// The median: the middle value of the sorted values, or the mean of the middle two (NaN for none). Sorted
/// by `total_cmp`, so ±∞ (a member whose event never came, say) take their place at the ends.
pub fn median(mut x: Vec<f64>) -> f64 {
    x.sort_by(f64::total_cmp);
    let n = x.len();
    match n {
        0 => f64::NAN,
        _ if n % 2 == 1 => x[n / 2],
        _ => 0.5 * (x[n / 2 - 1] + x[n / 2]),
    }
}

pub fn metric(r: &RunResult, name: &str) -> f64 {
    r.metrics
        .iter()
        .find(|m| m.name == name)
        .unwrap_or_else(|| panic!("{}: no metric {name}", r.run_id))
        .value
}

pub fn param(r: &RunResult, path: &str) -> f64 {
    r.parameters
        .iter()
        .find(|p| p.path == path)
        .unwrap_or_else(|| panic!("{}: no parameter {path}", r.run_id))
        .value_si
}

/// Least-squares slope and intercept of y against x (the report's fit, itself tested against a direct
/// computation in tests/report_paper.rs).
pub fn fit(x: &[f64], y: &[f64]) -> (f64, f64) {
    let f = pedimpact::core::stats::fit_line(x, y).expect("at least two distinct x values");
    (f.slope, f.intercept)
}

pub fn pct(sim: f64, theory: f64) -> f64 {
    100.0 * (sim - theory) / theory
}

/// E8: the worst |%| by which Searle's speed from each run's total travel (20° launch, mu 0.6, launch
/// height 0: v = √(2 mu g D) / (cosθ + mu sinθ)) differs from its launch speed; prints every speed.
pub fn e8_worst_searle_pct(results: &[RunResult], label: &str) -> f64 {
    let (mu, th): (f64, f64) = (0.6, 20f64.to_radians());
    let mut worst: f64 = 0.0;
    for r in results {
        let v = param(r, "launch.speed");
        let d = metric(r, "total_travel_m");
        let v_searle = closed_form::searle_speed(d, th, mu, G);
        let e = pct(v_searle, v);
        eprintln!(
            "E8 {label} {:.0} mph: Searle {:.4} mph ({e:+.4} %)",
            v / MPH,
            v_searle / MPH
        );
        worst = worst.max(e.abs());
    }
    worst
}

/// Asserts that folders `a` and `b` hold the same `count` file names with identical bytes (`what`: the two
/// ways they were made, for the message). Returns the names, sorted. Hidden entries (the batch state
/// folder `.pedimpact/`: journal, lock) are not outputs and are skipped.
pub fn assert_same_files(a: &Path, b: &Path, count: usize, what: &str) -> Vec<std::ffi::OsString> {
    let mut names: Vec<_> = std::fs::read_dir(a)
        .unwrap()
        .map(|e| e.unwrap().file_name())
        .filter(|n| !n.to_string_lossy().starts_with('.'))
        .collect();
    names.sort();
    assert_eq!(names.len(), count, "expected {count} files: {names:?}");
    for n in &names {
        let (x, y) = (
            std::fs::read(a.join(n)).unwrap(),
            std::fs::read(b.join(n)).unwrap(),
        );
        assert!(x == y, "{n:?} differs between {what}");
    }
    names
}

/// The closed forms of a launch from ground height at speed `v` (m/s) and angle `theta` (rad) onto ground
/// of friction `mu` (SPEC §2): airborne time 2v·sinθ/g (E3), airborne distance 2v²·sinθ·cosθ/g (E4) and
/// total travel, eq. 48 (E7): Searle's v²(cosθ + mu·sinθ)²/(2g·mu) below θ̃ = atan(1/mu), the airborne
/// distance above (the landing then stops the horizontal motion).
pub struct LaunchClosedForm {
    pub airborne_time_s: f64,
    pub airborne_distance_m: f64,
    pub total_travel_m: f64,
    /// θ < θ̃: the landing leaves v_x ≥ 0 and the travel is Searle's (the E6 fit's range).
    pub below_boundary: bool,
}

pub fn launch_closed_form(v: f64, theta: f64, mu: f64) -> LaunchClosedForm {
    LaunchClosedForm {
        airborne_time_s: closed_form::airborne_time(v, theta, G),
        airborne_distance_m: closed_form::range(v, theta, G),
        total_travel_m: closed_form::eq48(v, theta, mu, G),
        below_boundary: theta < closed_form::boundary_angle(mu),
    }
}

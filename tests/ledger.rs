//! The fidelity ledger: every validated figure of pedimpact, regenerated from the shipped scenarios and
//! held against `validation/ledger.yaml` (its header says what each field means and how to update it).
//!
//! - `ledger_ci` (in `cargo test`, so in CI): the fast subset, `set: ci` — E1–E8 on the puck and the
//!   dummy, E9 on the subset `tests/e9_plausibility.rs` runs (every 5th mph, members 0–4: 140 runs), the
//!   side-on validation files. It also plants a 2 % longer throw in every run's throw metrics and checks
//!   that the ledger then fails (the check bites).
//! - `ledger_full` (ignored; `tools/ledger` runs it): `set: full` — E9's full sweeps (1240 runs) and the
//!   estimate's calibration coverage.
//!
//! Each figure comes with its band, measured here: twice the bootstrap standard deviation of the figure
//! (members resampled with replacement within each ensemble, or the runs of a deterministic experiment
//! resampled within each of its groups; [`BOOTSTRAP_RESAMPLES`] resamples, fixed seed), never below
//! [`RESOLUTION`] of its value. A figure passes when it lies within the ledger's band of the ledger's value.
//! Every run writes what it measured to `target/ledger/<set>.yaml` in the ledger's own format, so that a
//! change that moves a figure for a reason can copy the new value and band into the ledger, with the
//! commit and a one-line reason.

use crate::common;
use common::{launch_closed_form, median, pct, G, MPH};
use pedimpact::batch::{self, BatchOptions, RunResult};
use pedimpact::report::batch::BatchRun;
use pedimpact::report::closed_form;
use pedimpact::report::ensemble::{point_id, spearman};
use pedimpact::report::experiments::Group;
use pedimpact::report::throw::{self, Bracket};
use rand::{Rng, SeedableRng};
use serde::{Deserialize, Serialize};
use std::collections::BTreeMap;
use std::path::{Path, PathBuf};

/// The bootstrap's seed (fixed, so a band is reproducible).
const BOOTSTRAP_SEED: u64 = 20261221;
/// Bootstrap resamples per figure set.
const BOOTSTRAP_RESAMPLES: usize = 200;
/// The smallest band, relative to the figure (a deterministic single run has no scatter of its own: the
/// same scenario gives the same bits, so any change of the model shows).
const RESOLUTION: f64 = 1e-6;
/// The throw change the bite check plants.
const PLANTED_THROW_FACTOR: f64 = 1.02;

/// Which checks a figure belongs to.
#[derive(Clone, Copy, Debug, PartialEq, Eq, Serialize, Deserialize)]
#[serde(rename_all = "snake_case")]
enum Set {
    Ci,
    Full,
}

/// One entry of `validation/ledger.yaml`.
#[derive(Clone, Debug, Serialize, Deserialize)]
#[serde(deny_unknown_fields)]
struct Entry {
    id: String,
    set: Set,
    value: f64,
    band: f64,
    unit: String,
    /// The commit whose model gave `value` (the measurement's base).
    commit: String,
    /// Why the figure has this value: one line.
    reason: String,
}

#[derive(Debug, Serialize, Deserialize)]
#[serde(deny_unknown_fields)]
struct LedgerFile {
    figures: Vec<Entry>,
}

/// A figure as regenerated: its value and its measured band.
#[derive(Clone, Debug)]
struct Figure {
    id: String,
    value: f64,
    band: f64,
    unit: &'static str,
}

fn root() -> PathBuf {
    PathBuf::from(env!("CARGO_MANIFEST_DIR"))
}

fn read_ledger() -> LedgerFile {
    let path = root().join("validation/ledger.yaml");
    let text = std::fs::read_to_string(&path).unwrap_or_else(|e| panic!("{}: {e}", path.display()));
    serde_yaml::from_str(&text).unwrap_or_else(|e| panic!("{}: {e}", path.display()))
}

// ---------------------------------------------------------------------------------------------------------
// Running the shipped scenarios

/// The runs of the shipped files (paths relative to the repository) that `keep` selects, run without logs
/// into a temporary batch folder; returns the batch's results and the report's reading of its summary.
fn run_files(files: &[&str], keep: impl Fn(&str) -> bool) -> (Vec<RunResult>, Vec<BatchRun>) {
    run_files_with(files, keep, |_| {})
}

/// Every run of the shipped files, unchanged, in the files' order: the runs other tests of this binary
/// read too ([`common::shipped`]), run once for all of them.
fn shipped_files(files: &[&str]) -> Vec<RunResult> {
    files.iter().flat_map(|f| common::shipped(f)).collect()
}

/// As [`run_files`], with `change` applied to every selected run first.
fn run_files_with(
    files: &[&str],
    keep: impl Fn(&str) -> bool,
    change: impl Fn(&mut pedimpact::scenario::RunSpec),
) -> (Vec<RunResult>, Vec<BatchRun>) {
    let paths: Vec<PathBuf> = files.iter().map(|f| root().join(f)).collect();
    let mut runs = batch::expand(&paths).expect("shipped scenarios load");
    runs.retain(|r| keep(&r.run_id));
    runs.iter_mut().for_each(change);
    let dir = tempfile::tempdir().unwrap();
    let opts = BatchOptions::summary_only(dir.path());
    let results = batch::run_all(&runs, &opts).expect("batch runs");
    let (_, batch_runs) = pedimpact::report::batch::load(dir.path()).expect("summary reads");
    (results, batch_runs)
}

fn metric(r: &RunResult, name: &str) -> f64 {
    common::metric(r, name)
}

/// A metric that a run may lack (a contact that never came): NaN then.
fn metric_or_nan(r: &RunResult, name: &str) -> f64 {
    r.metrics
        .iter()
        .find(|m| m.name == name)
        .map_or(f64::NAN, |m| m.value)
}

fn param(r: &RunResult, path: &str) -> f64 {
    common::param(r, path)
}

/// Every throw metric of the run times `factor` (the planted change).
fn plant_result(r: &RunResult, factor: f64) -> RunResult {
    let mut r = r.clone();
    for m in &mut r.metrics {
        if is_throw_metric(&m.name) {
            m.value *= factor;
        }
    }
    r
}

fn plant_batch_run(r: &BatchRun, factor: f64) -> BatchRun {
    let mut r = r.clone();
    for (k, v) in r.metrics.iter_mut() {
        if is_throw_metric(k) {
            *v *= factor;
        }
    }
    r
}

/// The metrics that measure the throw: the centre of mass's travel to rest.
fn is_throw_metric(name: &str) -> bool {
    matches!(
        name,
        "throw_distance_m" | "total_travel_m" | "throw_along_m" | "throw_from_separation_m"
    )
}

// ---------------------------------------------------------------------------------------------------------
// Bootstrap bands

/// The figures `stat` computes from `groups`, each with its band: twice the bootstrap standard deviation
/// over [`BOOTSTRAP_RESAMPLES`] resamples (each group resampled with replacement, to its own size), at
/// least [`RESOLUTION`] of the value. Non-finite resampled values are left out; a figure whose value is
/// not finite gets band 0 (it must stay exactly that: ±∞ for "never").
fn with_bands<T: Clone>(
    groups: &[Vec<T>],
    stat: impl Fn(&[Vec<T>]) -> Vec<(String, f64, &'static str)>,
) -> Vec<Figure> {
    let nominal = stat(groups);
    let mut rng = rand_chacha::ChaCha8Rng::seed_from_u64(BOOTSTRAP_SEED);
    let mut samples: Vec<Vec<f64>> = vec![Vec::new(); nominal.len()];
    for _ in 0..BOOTSTRAP_RESAMPLES {
        let resampled: Vec<Vec<T>> = groups
            .iter()
            .map(|g| {
                (0..g.len())
                    .map(|_| g[rng.random_range(0..g.len())].clone())
                    .collect()
            })
            .collect();
        for (k, (_, v, _)) in stat(&resampled).into_iter().enumerate() {
            if v.is_finite() {
                samples[k].push(v);
            }
        }
    }
    nominal
        .into_iter()
        .zip(samples)
        .map(|((id, value, unit), s)| {
            let band = if !value.is_finite() {
                0.0
            } else {
                let n = s.len() as f64;
                let mean = s.iter().sum::<f64>() / n.max(1.0);
                let sd =
                    (s.iter().map(|x| (x - mean).powi(2)).sum::<f64>() / (n - 1.0).max(1.0)).sqrt();
                (2.0 * sd).max(RESOLUTION * value.abs()).max(1e-12)
            };
            Figure {
                id,
                value,
                band,
                unit,
            }
        })
        .collect()
}

/// The figures `stat` computes from `groups`, band NaN (a run per point: measured by replicates).
fn unbanded<T>(
    groups: &[Vec<T>],
    stat: impl Fn(&[Vec<T>]) -> Vec<(String, f64, &'static str)>,
) -> Vec<Figure> {
    stat(groups)
        .into_iter()
        .map(|(id, value, unit)| Figure {
            id,
            value,
            band: f64::NAN,
            unit,
        })
        .collect()
}

/// Groups `items` by `key`, in first-seen order.
fn group_by<T: Clone, K: PartialEq>(items: &[T], key: impl Fn(&T) -> K) -> Vec<Vec<T>> {
    let mut keys: Vec<K> = Vec::new();
    let mut out: Vec<Vec<T>> = Vec::new();
    for it in items {
        let k = key(it);
        match keys.iter().position(|x| *x == k) {
            Some(i) => out[i].push(it.clone()),
            None => {
                keys.push(k);
                out.push(vec![it.clone()]);
            }
        }
    }
    out
}

// ---------------------------------------------------------------------------------------------------------
// E1–E8 (the definitions of tests/puck_closed_form.rs and tests/dummy_closed_form.rs)

/// E1: the worst |fitted slope − mu| over the ten frictions, %.
fn e1(results: &[RunResult], body: &str) -> Vec<Figure> {
    let groups = group_by(results, |r| {
        (param(r, "contact.pedestrian_ground.friction") * 1e6).round() as i64
    });
    unbanded(&groups, |gs| {
        let worst = gs
            .iter()
            .map(|set| {
                let mu = param(&set[0], "contact.pedestrian_ground.friction");
                let x: Vec<f64> = set
                    .iter()
                    .map(|r| 2.0 * G * metric(r, "total_travel_m"))
                    .collect();
                let y: Vec<f64> = set
                    .iter()
                    .map(|r| param(r, "launch.speed").powi(2))
                    .collect();
                match pedimpact::core::stats::fit_line(&x, &y) {
                    Some(f) => pct(f.slope, mu).abs(),
                    None => f64::NAN,
                }
            })
            .fold(0.0, f64::max);
        vec![(format!("e1.{body}.worst_slope_error"), worst, "%")]
    })
}

/// E2: the deceleration's error against mu·g, %.
fn e2(results: &[RunResult], body: &str) -> Vec<Figure> {
    unbanded(&[results.to_vec()], |gs| {
        let r = &gs[0][0];
        vec![(
            format!("e2.{body}.deceleration_error"),
            pct(metric(r, "slide_decel_mps2"), 0.6 * G),
            "%",
        )]
    })
}

/// E3–E7 at 30 mph, mu 0.6: worst airborne time (E3), airborne distance (E4) and total travel (E7)
/// errors, and the E5 (Δv_x against Δv_z) and E6 (Searle) slope errors, %. E5 on the dummy uses the
/// ground's impulse over the landing in its linear region (Δv_z < 15 mph), as tests/dummy_closed_form.rs.
fn e3_e7(results: &[RunResult], body: &str) -> Vec<Figure> {
    let dummy = body == "dummy";
    unbanded(&[results.to_vec()], |gs| {
        let (v, mu) = (30.0 * MPH, 0.6);
        let (mut w3, mut w4, mut w7) = (0.0f64, 0.0f64, 0.0f64);
        let (mut dvz, mut dvx, mut sx, mut travel) = (vec![], vec![], vec![], vec![]);
        for r in &gs[0] {
            let th = param(r, "launch.angle");
            let cf = launch_closed_form(v, th, mu);
            w3 = w3.max(pct(metric(r, "airborne_time_s"), cf.airborne_time_s).abs());
            w4 = w4.max(pct(metric(r, "airborne_distance_m"), cf.airborne_distance_m).abs());
            w7 = w7.max(pct(metric(r, "total_travel_m"), cf.total_travel_m).abs());
            let x = metric(r, "landing_dvx_mps");
            if dummy {
                let z = metric(r, "landing_impulse_dvz_mps");
                if z < 15.0 * MPH {
                    dvz.push(z);
                    dvx.push(x);
                }
            } else if cf.below_boundary {
                dvz.push(metric(r, "landing_dvz_mps"));
                dvx.push(x);
            }
            if cf.below_boundary {
                sx.push((th.cos() + mu * th.sin()).powi(2));
                travel.push(metric(r, "total_travel_m"));
            }
        }
        let slope = |x: &[f64], y: &[f64]| {
            pedimpact::core::stats::fit_line(x, y).map_or(f64::NAN, |f| f.slope)
        };
        let e5 = pct(-slope(&dvz, &dvx), mu);
        let e6 = pct(slope(&sx, &travel), v * v / (2.0 * G * mu));
        vec![
            (format!("e3.{body}.worst_airborne_time_error"), w3, "%"),
            (format!("e4.{body}.worst_airborne_distance_error"), w4, "%"),
            (format!("e5.{body}.landing_slope_error"), e5, "%"),
            (format!("e6.{body}.searle_slope_error"), e6, "%"),
            (format!("e7.{body}.worst_total_travel_error"), w7, "%"),
        ]
    })
}

/// E8: the worst error of Searle's speed from the total travel (20°, mu 0.6) against the launch speed, %.
fn e8(results: &[RunResult], body: &str) -> Vec<Figure> {
    unbanded(&[results.to_vec()], |gs| {
        let (mu, th): (f64, f64) = (0.6, 20f64.to_radians());
        let worst = gs[0]
            .iter()
            .map(|r| {
                let v = param(r, "launch.speed");
                pct(
                    closed_form::searle_speed(metric(r, "total_travel_m"), th, mu, G),
                    v,
                )
                .abs()
            })
            .fold(0.0, f64::max);
        vec![(format!("e8.{body}.worst_searle_speed_error"), worst, "%")]
    })
}

/// The replicates of E1–E8's band: the dummy turned by these angles about the vertical (deg), the puck
/// (which is rotation-locked and round) moved sideways by these distances (mm): the scale of E9's
/// ensemble perturbation (±2 mm), at which a tumbling body's outcome is chaotic.
const E1_E8_REPLICATES: [f64; 4] = [-0.2, -0.1, 0.1, 0.2];

/// E1–E8's bands: twice the standard deviation of each figure over the nominal runs and the
/// [`E1_E8_REPLICATES`], at least [`RESOLUTION`] of the value.
fn e1_e8_replicate_bands(nominal: &[Figure]) -> Vec<Figure> {
    use pedimpact::scenario::Pedestrian;
    let mut values: Vec<Vec<f64>> = nominal.iter().map(|f| vec![f.value]).collect();
    for rep in E1_E8_REPLICATES {
        let (results, _) = run_files_with(
            &E1_E8_FILES,
            |_| true,
            |r| match &mut r.scenario.pedestrian {
                Pedestrian::Dummy(d) => d.orientation.0 += rep.to_radians(),
                Pedestrian::Puck(p) => p.position.y.0 += rep * 1e-3,
            },
        );
        for (k, f) in e1_e8(&results, 1.0).into_iter().enumerate() {
            assert_eq!(f.id, nominal[k].id);
            values[k].push(f.value);
        }
    }
    nominal
        .iter()
        .zip(values)
        .map(|(f, v)| {
            let n = v.len() as f64;
            let mean = v.iter().sum::<f64>() / n;
            let sd = (v.iter().map(|x| (x - mean).powi(2)).sum::<f64>() / (n - 1.0)).sqrt();
            Figure {
                band: (2.0 * sd).max(RESOLUTION * f.value.abs()).max(1e-12),
                ..f.clone()
            }
        })
        .collect()
}

/// Every E1–E8 figure, puck and dummy, from one batch of the eight files; `factor` plants a throw change.
/// The bands are left NaN: these experiments run once per point, so their scatter is measured by
/// [`e1_e8_replicate_bands`], not by resampling.
fn e1_e8(all: &[RunResult], factor: f64) -> Vec<Figure> {
    let all: Vec<RunResult> = all.iter().map(|r| plant_result(r, factor)).collect();
    let of = |prefix: &str| -> Vec<RunResult> {
        all.iter()
            .filter(|r| r.run_id.starts_with(prefix))
            .cloned()
            .collect()
    };
    let mut out = Vec::new();
    for body in ["puck", "dummy"] {
        out.extend(e1(&of(&format!("e1-slide-{body}")), body));
        out.extend(e2(&of(&format!("e2-decel-{body}")), body));
        out.extend(e3_e7(&of(&format!("e3-e7-launch-{body}")), body));
        out.extend(e8(&of(&format!("e8-speed-{body}")), body));
    }
    out
}

const E1_E8_FILES: [&str; 8] = [
    "scenarios/paper/e1-slide-to-stop-puck.yaml",
    "scenarios/paper/e1-slide-to-stop-dummy.yaml",
    "scenarios/paper/e2-deceleration-puck.yaml",
    "scenarios/paper/e2-deceleration-dummy.yaml",
    "scenarios/paper/e3-e7-launch-angle-puck.yaml",
    "scenarios/paper/e3-e7-launch-angle-dummy.yaml",
    "scenarios/paper/e8-launch-speed-puck.yaml",
    "scenarios/paper/e8-launch-speed-dummy.yaml",
];

// ---------------------------------------------------------------------------------------------------------
// E9 (the report's own fits: src/report/throw.rs)

const E9_FILES: [&str; 4] = [
    "scenarios/paper/e9-scenario-1.yaml",
    "scenarios/paper/e9-scenario-2.yaml",
    "scenarios/paper/e9-scenario-3.yaml",
    "scenarios/paper/e9-scenario-4.yaml",
];

/// The CI subset of E9: every 5th mph of the sweep and members 0–4 (`tests/e9_plausibility.rs`'s runs).
fn e9_ci_subset(run_id: &str) -> bool {
    let mph = run_id
        .split("speed=")
        .nth(1)
        .and_then(|s| s.split("mph").next())
        .and_then(|s| s.parse::<u32>().ok());
    let member = run_id
        .rsplit("__m")
        .next()
        .and_then(|s| s.parse::<u32>().ok());
    matches!((mph, member), (Some(v), Some(m)) if v % 5 == 0 && m < 5)
}

/// Per E9 scenario: the report's fit v = a·√D + b (mph, ft) on the ensemble medians, its R², Spearman's ρ
/// of speed against the median throw, the median throw at 20, 30 and 40 mph (m), the members below
/// Searle's v_min (the report's plain bracket: the throw from the impact, h = 0) and below it from the
/// launch point and height (tests/e9_plausibility.rs's bound), and the worst solver-health figure of any
/// member (mm).
fn e9(runs: &[BatchRun], set: Set, factor: f64) -> Vec<Figure> {
    let runs: Vec<BatchRun> = runs.iter().map(|r| plant_batch_run(r, factor)).collect();
    let tag = match set {
        Set::Ci => "ci",
        Set::Full => "full",
    };
    let mut out = Vec::new();
    for (k, scenario) in ["s1", "s2", "s3", "s4"].iter().enumerate() {
        let mine: Vec<BatchRun> = runs
            .iter()
            .filter(|r| r.run_id.starts_with(&format!("e9-s{}__", k + 1)))
            .cloned()
            .collect();
        assert!(!mine.is_empty(), "E9 {scenario}: no runs");
        let groups = group_by(&mine, |r| point_id(&r.run_id).to_string());
        out.extend(with_bands(&groups, |gs| {
            let refs: Vec<&BatchRun> = gs.iter().flatten().collect();
            let g = Group {
                tag: format!("e9-{scenario}"),
                scenario: refs[0].scenario.clone(),
                model: "dummy".into(),
                units: pedimpact::present::Units::Imperial,
                runs: refs.clone(),
            };
            let sets = throw::throw_sets(&g);
            let s = &sets[0];
            let f = s.fit(&throw::Units::default());
            let (a, b, r2) = f.map_or((f64::NAN, f64::NAN, f64::NAN), |f| {
                (f.slope, f.intercept, f.r2)
            });
            let (v, d): (Vec<f64>, Vec<f64>) = s.points.iter().map(|p| (p.1, p.0)).unzip();
            let rho = spearman(&v, &d).unwrap_or(f64::NAN);
            let at = |mph: f64| {
                s.points
                    .iter()
                    .find(|p| (p.1 / MPH - mph).abs() < 0.2)
                    .map_or(f64::NAN, |p| p.0)
            };
            let below = s
                .runs
                .iter()
                .filter(|(d, v)| Bracket::of(*d, *v, s.mu, s.g) == Bracket::BelowMin)
                .count() as f64;
            // From the launch point and height (tests/e9_plausibility.rs's bound): a member that left
            // the vehicle from where and how high it left; one still on it at rest from h = 0.
            let below_from_launch = refs
                .iter()
                .filter(|r| {
                    let (Some(d), Some(v)) =
                        (r.metric("throw_distance_m"), r.input("vehicle.speed"))
                    else {
                        return false;
                    };
                    let on_vehicle = r.metric("outcome_class") == Some(2.0);
                    let (sd, h) = match (
                        r.metric("throw_from_separation_m"),
                        r.metric("separation_com_z_m"),
                    ) {
                        (Some(sd), Some(h)) if !on_vehicle => (sd, h),
                        _ => (d, 0.0),
                    };
                    v < closed_form::searle_min_speed_from_height(sd, h, s.mu, s.g)
                })
                .count() as f64;
            let health = refs
                .iter()
                .map(|r| throw::worst_health_m(r))
                .fold(0.0, f64::max);
            let id = |n: &str| format!("e9.{scenario}.{tag}.{n}");
            vec![
                (id("fit_a"), a, "mph/√ft"),
                (id("fit_b"), b, "mph"),
                (id("fit_r2"), r2, "1"),
                (id("spearman"), rho, "1"),
                (id("median_throw_20mph"), at(20.0), "m"),
                (id("median_throw_30mph"), at(30.0), "m"),
                (id("median_throw_40mph"), at(40.0), "m"),
                (id("members_below_searle_min"), below, "runs"),
                (
                    id("members_below_searle_min_from_launch"),
                    below_from_launch,
                    "runs",
                ),
                (id("worst_health"), 1e3 * health, "mm"),
            ]
        }));
    }
    out
}

// ---------------------------------------------------------------------------------------------------------
// Side-on validation (tests/side_on_validation.rs's medians)

const SIDE_ON_FILES: [&str; 6] = [
    "scenarios/validation/side-on-sedan-40kmh.yaml",
    "scenarios/validation/side-on-sedan-40kmh-lateral-knees.yaml",
    "scenarios/validation/side-on-sedan-40kmh-literature-joints.yaml",
    "scenarios/validation/side-on-suv-40kmh.yaml",
    // The gait ensembles (tests/head_strike_distribution.rs): lead leg, stride and arms sampled.
    "scenarios/validation/side-on-sedan-40kmh-gait-ensemble.yaml",
    "scenarios/validation/side-on-sedan-40kmh-gait-ensemble-zones.yaml",
];

/// The gait ensembles' propped share (tests/head_strike_distribution.rs): a member is propped when its
/// head's speed relative to the vehicle at contact is below this fraction of the impact speed, or its head
/// never touches the vehicle.
const PROP_SPEED_RATIO: f64 = 0.2;

/// How long before the head contact the part touched the vehicle, s; −∞ if not by then.
fn lead_s(head_s: f64, part_s: f64) -> f64 {
    if part_s <= head_s {
        head_s - part_s
    } else {
        f64::NEG_INFINITY
    }
}

/// Per side-on file: the medians of the head contact time after the first contact (s), the head WAD (m),
/// the head's speed relative to the vehicle over the impact speed, and the elbow's and shoulder's lead on
/// the head contact (s), over the members whose head touched the vehicle; and how many did not.
fn side_on(results: &[RunResult], factor: f64) -> Vec<Figure> {
    let results: Vec<RunResult> = results.iter().map(|r| plant_result(r, factor)).collect();
    let mut out = Vec::new();
    for file in SIDE_ON_FILES {
        // Each file's scenario name is its file stem (the run ids' prefix).
        let scenario_name = Path::new(file)
            .file_stem()
            .unwrap()
            .to_string_lossy()
            .to_string();
        let name = scenario_name.trim_start_matches("side-on-").to_string();
        let mine: Vec<RunResult> = results
            .iter()
            .filter(|r| r.run_id.split("__").next() == Some(scenario_name.as_str()))
            .cloned()
            .collect();
        assert!(
            !mine.is_empty(),
            "{file}: no runs (scenario name {scenario_name})"
        );
        out.extend(with_bands(&[mine], |gs| {
            let (mut t, mut wad, mut speed, mut elbow, mut shoulder, mut missing) =
                (vec![], vec![], vec![], vec![], vec![], 0.0);
            let mut propped = 0.0;
            for r in &gs[0] {
                let head = metric(r, "head_vehicle_contact_time_s");
                let dt = head - metric(r, "impact_time_s");
                if !dt.is_finite() {
                    missing += 1.0;
                    propped += 1.0;
                    continue;
                }
                if metric(r, "head_vehicle_relative_speed_mps")
                    / metric(r, "vehicle_impact_speed_mps")
                    < PROP_SPEED_RATIO
                {
                    propped += 1.0;
                }
                t.push(dt);
                wad.push(metric(r, "head_wad_m"));
                speed.push(
                    metric(r, "head_vehicle_relative_speed_mps")
                        / metric(r, "vehicle_impact_speed_mps"),
                );
                elbow.push(lead_s(
                    head,
                    metric_or_nan(r, "elbow_vehicle_contact_time_s"),
                ));
                shoulder.push(lead_s(
                    head,
                    metric_or_nan(r, "shoulder_vehicle_contact_time_s"),
                ));
            }
            let id = |n: &str| format!("side_on.{name}.{n}");
            let mut f = vec![
                (id("head_contact_time"), median(t), "s"),
                (id("head_wad"), median(wad), "m"),
                (id("head_speed_ratio"), median(speed), "1"),
                (id("elbow_lead"), median(elbow), "s"),
                (id("shoulder_lead"), median(shoulder), "s"),
                (id("members_without_head_contact"), missing, "runs"),
            ];
            if name.contains("gait-ensemble") {
                f.push((id("propped_share"), propped / gs[0].len() as f64, "1"));
            }
            f
        }));
    }
    out
}

// ---------------------------------------------------------------------------------------------------------
// The check

/// A comparison's failures: one line per figure outside its band, missing from the ledger, or in the
/// ledger but not regenerated.
fn compare(ledger: &LedgerFile, set: Set, figures: &[Figure]) -> Vec<String> {
    compare_part(ledger, set, "", figures)
}

/// [`compare`] over the ledger's entries whose id starts with `prefix`.
fn compare_part(ledger: &LedgerFile, set: Set, prefix: &str, figures: &[Figure]) -> Vec<String> {
    let entries: BTreeMap<&str, &Entry> = ledger
        .figures
        .iter()
        .filter(|e| e.set == set && e.id.starts_with(prefix))
        .map(|e| (e.id.as_str(), e))
        .collect();
    let mut fails = Vec::new();
    for f in figures {
        match entries.get(f.id.as_str()) {
            None => fails.push(format!(
                "{}: {} {} is not in the ledger (add it, with its band {} and a reason)",
                f.id, f.value, f.unit, f.band
            )),
            Some(e) => {
                let ok = if e.value.is_finite() {
                    (f.value - e.value).abs() <= e.band
                } else {
                    f.value == e.value
                };
                if !ok {
                    fails.push(format!(
                        "{}: now {:.6} {}, ledger {:.6} ± {:.6} (set at {}: {})",
                        f.id, f.value, f.unit, e.value, e.band, e.commit, e.reason
                    ));
                }
            }
        }
    }
    for id in entries.keys() {
        if !figures.iter().any(|f| f.id == *id) {
            fails.push(format!("{id}: in the ledger but no longer measured"));
        }
    }
    fails
}

/// Writes the regenerated figures as ledger entries to `target/ledger/<set>.yaml` (commit "HEAD", reason
/// left for the developer), and prints them.
fn write_measured(set: Set, prefix: &str, figures: &[Figure]) {
    let ledger = read_ledger();
    let entries: Vec<Entry> = figures
        .iter()
        .map(|f| {
            let old = ledger.figures.iter().find(|e| e.id == f.id && e.set == set);
            let same = old.is_some_and(|e| {
                if e.value.is_finite() {
                    (f.value - e.value).abs() <= e.band
                } else {
                    f.value == e.value
                }
            });
            match old {
                Some(e) if same => e.clone(),
                _ => Entry {
                    id: f.id.clone(),
                    set,
                    value: f.value,
                    band: f.band,
                    unit: f.unit.to_string(),
                    commit: "HEAD".into(),
                    reason: "REASON: say why this figure moved".into(),
                },
            }
        })
        .collect();
    for f in figures {
        println!(
            "{:<55} {:>14.6} ± {:<12.6} {}",
            f.id, f.value, f.band, f.unit
        );
    }
    let dir = std::env::var_os("CARGO_TARGET_DIR")
        .map(PathBuf::from)
        .map(|d| if d.is_relative() { root().join(d) } else { d })
        .unwrap_or_else(|| root().join("target"))
        .join("ledger");
    std::fs::create_dir_all(&dir).unwrap();
    let name = format!(
        "{}{}.yaml",
        match set {
            Set::Ci => "ci",
            Set::Full => "full",
        },
        if prefix.is_empty() {
            String::new()
        } else {
            format!("-{}", prefix.trim_end_matches('.'))
        }
    );
    let text = serde_yaml::to_string(&LedgerFile { figures: entries }).unwrap();
    std::fs::write(dir.join(&name), text).unwrap();
    println!("measured figures written to {}", dir.join(&name).display());
}

fn assert_ledger(set: Set, figures: &[Figure]) {
    assert_ledger_part(set, "", figures)
}

/// [`assert_ledger`] for the entries whose id starts with `prefix`; the measured figures go to
/// `target/ledger/<set>-<prefix>.yaml`.
fn assert_ledger_part(set: Set, prefix: &str, figures: &[Figure]) {
    write_measured(set, prefix, figures);
    let fails = compare_part(&read_ledger(), set, prefix, figures);
    assert!(
        fails.is_empty(),
        "{} figure(s) moved beyond their band; if the move is meant, copy the new entries from \
         target/ledger/ into validation/ledger.yaml with the commit and a one-line reason:\n{}",
        fails.len(),
        fails.join("\n")
    );
}

/// The CI subset, then the same figures with a 2 % longer throw planted in every run: the ledger must
/// refuse them.
#[test]
fn ledger_ci() {
    let e18 = shipped_files(&E1_E8_FILES);
    let (_, e9_runs) = run_files(&E9_FILES, e9_ci_subset);
    assert_eq!(e9_runs.len(), 140, "the CI subset is 140 E9 runs");
    let side = shipped_files(&SIDE_ON_FILES);
    let figures = |factor: f64| {
        let mut f = e1_e8(&e18, factor);
        f.extend(e9(&e9_runs, Set::Ci, factor));
        f.extend(side_on(&side, factor));
        f
    };
    let planted = compare(&read_ledger(), Set::Ci, &figures(PLANTED_THROW_FACTOR));
    println!(
        "planted {:+.0} % throw: {} figure(s) fail:\n{}",
        100.0 * (PLANTED_THROW_FACTOR - 1.0),
        planted.len(),
        planted.join("\n")
    );
    assert!(
        planted.iter().any(|l| l.starts_with("e9."))
            && planted.iter().any(|l| l.starts_with("e7.")),
        "a planted 2 % throw change must fail the ledger in E7 and E9: {planted:?}"
    );
    assert_ledger(Set::Ci, &figures(1.0));
}

/// The CI set's figures with every band measured (E1–E8 from replicates; E9 and side-on by bootstrap),
/// written to target/ledger/ci.yaml: what a ledger update copies. `tools/ledger --bands` runs it.
#[test]
#[ignore = "measures bands: four replicates of E1-E8 on top of the CI set; run with tools/ledger --bands"]
fn ledger_ci_bands() {
    let (e18, _) = run_files(&E1_E8_FILES, |_| true);
    let (_, e9_runs) = run_files(&E9_FILES, e9_ci_subset);
    let (side, _) = run_files(&SIDE_ON_FILES, |_| true);
    let mut f = e1_e8_replicate_bands(&e1_e8(&e18, 1.0));
    f.extend(e9(&e9_runs, Set::Ci, 1.0));
    f.extend(side_on(&side, 1.0));
    write_measured(Set::Ci, "", &f);
}

/// The estimate's calibration coverage: the puck case of tests/estimate_calibration.rs (launch speed from
/// the total travel, 40 truths drawn from the prior), the share of truths inside the 68, 90 and 95 %
/// intervals. Band: twice the binomial standard deviation of a coverage at the nominal level over that
/// many truths, √(p(1 − p)/n) — the scatter of the coverage itself.
fn calibration_figures() -> Vec<Figure> {
    use common::calibration::{calibrate, coverage, Measured, LEVELS, PUCK};
    let dir = tempfile::tempdir().unwrap();
    let travel = Measured {
        key: "total_travel",
        metric: "total_travel_m",
        unit: "m",
        sd: 0.3,
    };
    let c = calibrate(PUCK, 40, &[vec![&travel]], dir.path(), "0");
    let n = c.truths.len() as f64;
    coverage(&c.truths, &c.results[0])
        .into_iter()
        .zip(LEVELS)
        .map(|(v, p)| Figure {
            id: format!("estimate.puck.coverage_{:.0}", 100.0 * p),
            value: v,
            band: 2.0 * (p * (1.0 - p) / n).sqrt(),
            unit: "1",
        })
        .collect()
}

/// The full set's E9 figures: E9's full sweeps (1240 runs, about 15 minutes on 2 cores). `tools/ledger`
/// runs it.
#[test]
#[ignore = "the full E9 sweeps take about 15 minutes: run with tools/ledger"]
fn ledger_full() {
    let (_, e9_runs) = run_files(&E9_FILES, |_| true);
    assert_eq!(e9_runs.len(), 1240);
    assert_ledger_part(Set::Full, "e9.", &e9(&e9_runs, Set::Full, 1.0));
}

/// The full set's estimate figures: the calibration coverage (about a minute). `tools/ledger` runs it.
#[test]
#[ignore = "the estimate's calibration: run with tools/ledger"]
fn ledger_full_estimate() {
    assert_ledger_part(Set::Full, "estimate.", &calibration_figures());
}

/// The ledger file itself: every entry has a positive band, a commit and a reason, and no id twice.
#[test]
fn ledger_entries_are_complete() {
    let l = read_ledger();
    let mut seen = std::collections::BTreeSet::new();
    for e in &l.figures {
        assert!(seen.insert((e.id.clone(), e.set as u8)), "{}: twice", e.id);
        assert!(
            e.band >= 0.0 && e.band.is_finite(),
            "{}: band {}",
            e.id,
            e.band
        );
        assert!(
            !e.commit.is_empty() && e.commit != "HEAD",
            "{}: commit",
            e.id
        );
        assert!(
            !e.reason.trim().is_empty() && !e.reason.starts_with("REASON"),
            "{}: reason",
            e.id
        );
        assert!(!e.reason.contains('\n'), "{}: the reason is one line", e.id);
    }
}

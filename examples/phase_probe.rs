//! Phase-adaptive solving against the throw's own chaos (issue 27, docs/performance.md).
//!
//! `cargo run --release --example phase_probe -- OUT_PREFIX [all] [VARIANT…]` runs E9's CI subset (every
//! 5th mph, members 0–4 of the four scenario files: 140 runs; `all`: the full 1240) once per variant: the
//! shipped settings with `integrator.phases: fixed`; `adaptive`; the chaos control (`chaos`: fixed, the
//! bumper 2 mm further back: `vehicle.gap` + 2 mm, as in docs/estimate.md); and `carry=V`, adaptive with
//! a carry phase under a closing-speed bound of V m/s (`IntegratorModel::carry_closing_mps`). Without
//! VARIANTs: fixed, adaptive and chaos. Writes OUT_PREFIX-<variant>.csv, per run: the run id, the status,
//! throw distance (m), head WAD (m), worst penetration vehicle / ground / self (m), separation time (s),
//! end time (s) and the steps at each phase's settings. Then, when OUT_PREFIX-fixed.csv exists, prints for
//! every variant on disk the member-by-member statistics of its throw change against the fixed run, its
//! share of steps per phase, and the worst penetrations.

use pedimpact::batch;
use pedimpact::model::{self, Model};
use pedimpact::run;
use pedimpact::scenario::{Phases, RunSpec};
use rayon::prelude::*;
use std::collections::BTreeMap;
use std::path::{Path, PathBuf};

const FILES: [&str; 4] = [
    "scenarios/paper/e9-scenario-1.yaml",
    "scenarios/paper/e9-scenario-2.yaml",
    "scenarios/paper/e9-scenario-3.yaml",
    "scenarios/paper/e9-scenario-4.yaml",
];

/// The CI subset (tests/ledger.rs's `e9_ci_subset`).
fn ci_subset(run_id: &str) -> bool {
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

/// One run's status and metrics.
struct RunResult {
    status: String,
    metrics: Vec<pedimpact::core::trace::Metric>,
}

/// The runs with `change` applied to each scenario and `tune` to each compiled model (what a batch does:
/// compile, then simulate without a log), in parallel.
fn run(
    runs: &[RunSpec],
    change: impl Fn(&mut RunSpec) + Sync,
    tune: impl Fn(&mut Model) + Sync,
) -> BTreeMap<String, RunResult> {
    runs.par_iter()
        .map(|spec| {
            let mut spec = spec.clone();
            change(&mut spec);
            let mut m = model::compile(&spec);
            tune(&mut m);
            let r = match run::simulate(&m, &mut run::NoObserver) {
                Ok(o) => RunResult {
                    status: format!("{:?}", o.status),
                    metrics: o.metrics,
                },
                Err(e) => RunResult {
                    status: format!("error: {e}"),
                    metrics: vec![],
                },
            };
            (spec.run_id.clone(), r)
        })
        .collect()
}

fn m(r: &RunResult, name: &str) -> f64 {
    r.metrics
        .iter()
        .find(|m| m.name == name)
        .map_or(f64::NAN, |m| m.value)
}

const COLUMNS: [&str; 10] = [
    "throw_distance_m",
    "head_wad_m",
    "max_penetration_vehicle_m",
    "max_penetration_ground_m",
    "max_penetration_self_m",
    "separation_time_s",
    "end_time_s",
    "solver_impact_steps",
    "solver_free_steps",
    "solver_carry_steps",
];

fn stats(name: &str, d: &[f64]) {
    let n = d.len() as f64;
    let mean = d.iter().sum::<f64>() / n;
    let sd = (d.iter().map(|x| (x - mean).powi(2)).sum::<f64>() / (n - 1.0)).sqrt();
    let mean_abs = d.iter().map(|x| x.abs()).sum::<f64>() / n;
    let max_abs = d.iter().map(|x| x.abs()).fold(0.0, f64::max);
    let mut a: Vec<f64> = d.iter().map(|x| x.abs()).collect();
    a.sort_by(f64::total_cmp);
    let med = a[a.len() / 2];
    println!(
        "{name}: n {} throw change vs fixed: mean {:+.2} %, sd {:.2} %, mean |Δ| {:.2} %, median |Δ| {:.2} %, max |Δ| {:.2} %",
        d.len(),
        100.0 * mean,
        100.0 * sd,
        100.0 * mean_abs,
        100.0 * med,
        100.0 * max_abs
    );
}

/// One variant's CSV: run id, status, then [`COLUMNS`].
fn write_csv(path: &Path, results: &BTreeMap<String, RunResult>) {
    let mut csv = String::from("run_id,status");
    for c in COLUMNS {
        csv += &format!(",{c}");
    }
    csv += "\n";
    for (id, r) in results {
        csv += &format!("{id},{}", r.status.replace(',', ";"));
        for c in COLUMNS {
            csv += &format!(",{}", m(r, c));
        }
        csv += "\n";
    }
    std::fs::write(path, csv).expect("write the csv");
}

/// A variant's CSV as run id → column → value.
fn read_csv(path: &Path) -> Option<BTreeMap<String, BTreeMap<String, f64>>> {
    let text = std::fs::read_to_string(path).ok()?;
    let mut lines = text.lines();
    let header: Vec<&str> = lines.next()?.split(',').collect();
    Some(
        lines
            .map(|l| {
                let f: Vec<&str> = l.split(',').collect();
                let cols = header[2..]
                    .iter()
                    .zip(&f[2..])
                    .map(|(h, v)| (h.to_string(), v.parse().unwrap_or(f64::NAN)))
                    .collect();
                (f[0].to_string(), cols)
            })
            .collect(),
    )
}

fn main() {
    let args: Vec<String> = std::env::args().collect();
    let usage = "usage: phase_probe OUT_PREFIX [all] [fixed] [adaptive] [chaos] [carry=V…]";
    let prefix = args.get(1).expect(usage).clone();
    let all = args.iter().any(|a| a == "all");
    let is_variant = |a: &str| ["fixed", "adaptive", "chaos"].contains(&a) || carry_of(a).is_some();
    let mut variants: Vec<&str> = args[2..]
        .iter()
        .map(String::as_str)
        .filter(|a| is_variant(a))
        .collect();
    if variants.is_empty() {
        variants = vec!["fixed", "adaptive", "chaos"];
    }
    let root = PathBuf::from(env!("CARGO_MANIFEST_DIR"));
    let paths: Vec<PathBuf> = FILES.iter().map(|f| root.join(f)).collect();
    let mut runs = batch::expand(&paths).expect("shipped scenarios load");
    runs.retain(|r| all || ci_subset(&r.run_id));
    let csv = |v: &str| PathBuf::from(format!("{prefix}-{v}.csv"));
    let shipped = |_: &mut Model| {};
    for v in &variants {
        let results = match (*v, carry_of(v)) {
            ("fixed", _) => run(
                &runs,
                |r| r.scenario.integrator.phases = Phases::Fixed,
                shipped,
            ),
            ("adaptive", _) => run(
                &runs,
                |r| r.scenario.integrator.phases = Phases::Adaptive,
                shipped,
            ),
            (_, Some(bound)) => run(
                &runs,
                |r| r.scenario.integrator.phases = Phases::Adaptive,
                |m| m.integrator.carry_closing_mps = Some(bound),
            ),
            _ => run(
                &runs,
                |r| {
                    r.scenario.integrator.phases = Phases::Fixed;
                    let v = r.scenario.vehicle.as_mut().expect("E9 has a vehicle");
                    v.gap.0 += 0.002;
                },
                shipped,
            ),
        };
        write_csv(&csv(v), &results);
    }
    let Some(f) = read_csv(&csv("fixed")) else {
        return;
    };
    // Every variant on disk with this prefix (the ones just run and earlier ones) against the fixed run.
    let mut names = vec!["chaos".to_string(), "adaptive".to_string()];
    let dir = Path::new(&prefix)
        .parent()
        .filter(|d| !d.as_os_str().is_empty())
        .unwrap_or(Path::new("."));
    let stem = Path::new(&prefix)
        .file_name()
        .unwrap()
        .to_string_lossy()
        .to_string();
    let mut carries: Vec<String> = std::fs::read_dir(dir)
        .into_iter()
        .flatten()
        .flatten()
        .filter_map(|e| {
            let n = e.file_name().to_string_lossy().to_string();
            let v = n
                .strip_prefix(&format!("{stem}-"))?
                .strip_suffix(".csv")?
                .to_string();
            carry_of(&v).map(|_| v)
        })
        .collect();
    carries.sort();
    names.extend(carries);
    for name in &names {
        let Some(v) = read_csv(&csv(name)) else {
            continue;
        };
        let mut d = Vec::new();
        let mut steps = [0.0; 3];
        for (id, fr) in &f {
            let Some(vr) = v.get(id) else { continue };
            d.push(vr["throw_distance_m"] / fr["throw_distance_m"] - 1.0);
            for (k, c) in [
                "solver_impact_steps",
                "solver_free_steps",
                "solver_carry_steps",
            ]
            .iter()
            .enumerate()
            {
                if vr[*c].is_finite() {
                    steps[k] += vr[*c];
                }
            }
        }
        stats(name, &d);
        let total: f64 = steps.iter().sum();
        if total > 0.0 {
            println!(
                "{name}: steps at the impact / free / carry settings: {:.1} / {:.1} / {:.1} %",
                100.0 * steps[0] / total,
                100.0 * steps[1] / total,
                100.0 * steps[2] / total
            );
        }
    }
    for name in std::iter::once("fixed".to_string()).chain(names) {
        let Some(v) = read_csv(&csv(&name)) else {
            continue;
        };
        let worst = |col: &str| v.values().map(|r| r[col]).fold(0.0, f64::max);
        let over = |col: &str, lim: f64| v.values().filter(|r| r[col] > lim).count();
        println!(
            "{name}: worst penetration vehicle {:.2} mm, ground {:.2} mm ({} runs > 5 mm), self {:.2} mm ({} runs > 5 mm)",
            1e3 * worst("max_penetration_vehicle_m"),
            1e3 * worst("max_penetration_ground_m"),
            over("max_penetration_ground_m", 0.005),
            1e3 * worst("max_penetration_self_m"),
            over("max_penetration_self_m", 0.005),
        );
    }
}

/// The bound of a `carry=V` variant (V in m/s).
fn carry_of(variant: &str) -> Option<f64> {
    variant.strip_prefix("carry=")?.parse().ok()
}

//! Runs many scenarios: finds the scenario files, expands them, runs every run in parallel (one run per
//! rayon task; a run itself is single-threaded, so results do not depend on the thread count), writes one
//! MCAP log per run and the batch summary (`summary.csv`, `summary.json`). A failed or unstable run is
//! reported and recorded; the others go on.

use crate::log::{LogOptions, McapLog};
use crate::model;
use crate::run::{self, RunOutcome};
use crate::scenario::{self, RunSpec, ScenarioError};
use crate::trace::{Metric, Parameter, RunStatus};
use rayon::prelude::*;
use std::path::{Path, PathBuf};

/// Scenario files named on the command line: files as given, directories searched recursively for
/// `*.yaml` / `*.yml`, in sorted order.
pub fn scenario_files(inputs: &[PathBuf]) -> Result<Vec<PathBuf>, ScenarioError> {
    let mut out = Vec::new();
    for p in inputs {
        if p.is_dir() {
            let mut found = Vec::new();
            walk(p, &mut found).map_err(|source| ScenarioError::Io {
                file: p.clone(),
                source,
            })?;
            found.sort();
            out.extend(found);
        } else {
            out.push(p.clone());
        }
    }
    Ok(out)
}

fn walk(dir: &Path, out: &mut Vec<PathBuf>) -> std::io::Result<()> {
    for e in std::fs::read_dir(dir)? {
        let p = e?.path();
        if p.is_dir() {
            walk(&p, out)?;
        } else if matches!(p.extension().and_then(|e| e.to_str()), Some("yaml" | "yml")) {
            out.push(p);
        }
    }
    Ok(())
}

/// Loads and expands every file; the first bad file stops everything (nothing has run yet).
/// Run ids must be unique across the batch.
pub fn expand(files: &[PathBuf]) -> Result<Vec<RunSpec>, ScenarioError> {
    let mut runs: Vec<RunSpec> = Vec::new();
    let mut seen = std::collections::HashMap::new();
    for f in files {
        for r in scenario::load(f)? {
            if let Some(other) = seen.insert(r.run_id.clone(), f.clone()) {
                return Err(ScenarioError::Unlocated {
                    file: f.clone(),
                    message: format!(
                        "run id `{}` is also produced by {}; give one of the scenarios another `name`",
                        r.run_id,
                        other.display()
                    ),
                });
            }
            runs.push(r);
        }
    }
    Ok(runs)
}

/// The result of one run of a batch, as it goes into the summary.
#[derive(Clone, Debug)]
pub struct RunResult {
    pub run_id: String,
    pub scenario: String,
    pub experiment: Option<String>,
    pub parameters: Vec<Parameter>,
    /// `rest`, `duration_limit`, `unstable` or `failed`.
    pub status: String,
    /// Why a run is unstable or failed; empty otherwise.
    pub detail: String,
    pub metrics: Vec<Metric>,
    pub log: Option<PathBuf>,
}

impl RunResult {
    pub fn ok(&self) -> bool {
        self.status == "rest" || self.status == "duration_limit"
    }
}

/// Options of a batch.
#[derive(Clone, Debug)]
pub struct BatchOptions {
    pub out_dir: PathBuf,
    /// Worker threads; 0 = one per core.
    pub jobs: usize,
    /// Write an MCAP log per run.
    pub logs: bool,
    /// Show a progress bar (only drawn on a terminal).
    pub progress: bool,
}

/// Runs every run, writes the summary, returns the results in run order.
pub fn run_all(runs: &[RunSpec], opts: &BatchOptions) -> std::io::Result<Vec<RunResult>> {
    std::fs::create_dir_all(&opts.out_dir)?;
    let pool = rayon::ThreadPoolBuilder::new()
        .num_threads(opts.jobs)
        .build()
        .map_err(|e| std::io::Error::other(e.to_string()))?;
    let bar = if opts.progress {
        indicatif::ProgressBar::new(runs.len() as u64)
    } else {
        indicatif::ProgressBar::hidden()
    };
    bar.set_style(
        indicatif::ProgressStyle::with_template(
            "{spinner} [{elapsed_precise}] {bar:40} {pos}/{len} runs ({eta} left) {msg}",
        )
        .unwrap_or_else(|_| indicatif::ProgressStyle::default_bar()),
    );
    let results: Vec<RunResult> = pool.install(|| {
        runs.par_iter()
            .map(|r| {
                let res = run_one(r, opts);
                if !res.ok() {
                    bar.println(format!(
                        "run {}: {}: {}",
                        res.run_id, res.status, res.detail
                    ));
                }
                bar.inc(1);
                res
            })
            .collect()
    });
    bar.finish_and_clear();
    write_summary(&opts.out_dir, &results)?;
    Ok(results)
}

/// Compiles, simulates and logs one run.
pub fn run_one(spec: &RunSpec, opts: &BatchOptions) -> RunResult {
    let model = model::compile(spec);
    let mut result = RunResult {
        run_id: spec.run_id.clone(),
        scenario: spec.scenario_path.display().to_string(),
        experiment: model.experiment.clone(),
        parameters: model.parameters.clone(),
        status: String::new(),
        detail: String::new(),
        metrics: vec![],
        log: None,
    };
    let outcome: Result<RunOutcome, String> = if opts.logs {
        let path = opts.out_dir.join(format!("{}.mcap", spec.run_id));
        let log_options = LogOptions {
            pose_every_n_steps: model.record.pose_every_n_steps,
            contacts: model.record.contacts,
        };
        match McapLog::create(&path, log_options) {
            Ok(mut log) => {
                let o = run::simulate(&model, &mut log).map_err(|e| e.to_string());
                if o.is_ok() {
                    result.log = Some(path);
                }
                o
            }
            Err(e) => Err(format!("cannot create {}: {e}", path.display())),
        }
    } else {
        run::simulate(&model, &mut run::NoObserver).map_err(|e| e.to_string())
    };
    match outcome {
        Ok(o) => {
            let (status, detail) = match &o.status {
                RunStatus::Rest => ("rest", String::new()),
                RunStatus::DurationLimit => ("duration_limit", String::new()),
                RunStatus::Unstable(why) => ("unstable", why.clone()),
            };
            result.status = status.into();
            result.detail = detail;
            result.metrics = o.metrics;
        }
        Err(e) => {
            result.status = "failed".into();
            result.detail = e;
        }
    }
    result
}

/// Column name of a parameter: its path with its SI unit (`launch.angle_rad`, `contact.…friction`).
pub fn parameter_column(p: &Parameter) -> String {
    match p.unit.as_str() {
        "1" | "" => p.path.clone(),
        u => format!(
            "{}_{}",
            p.path,
            u.replace("/s^2", "ps2")
                .replace("/s", "ps")
                .replace('/', "p")
                .replace('*', "")
        ),
    }
}

/// Writes `summary.csv` and `summary.json` (one row per run; parameters in SI, or the name for a named value
/// such as a preset; metric names carry units),
/// each under a temporary name, then renamed.
pub fn write_summary(dir: &Path, results: &[RunResult]) -> std::io::Result<()> {
    let mut param_cols: Vec<String> = Vec::new();
    let mut metric_cols: Vec<String> = Vec::new();
    for r in results {
        for p in &r.parameters {
            let c = parameter_column(p);
            if !param_cols.contains(&c) {
                param_cols.push(c);
            }
        }
        for m in &r.metrics {
            if !metric_cols.contains(&m.name) {
                metric_cols.push(m.name.clone());
            }
        }
    }
    let csv_tmp = dir.join("summary.csv.partial");
    {
        let mut w = csv::Writer::from_path(&csv_tmp).map_err(std::io::Error::other)?;
        let mut header = vec![
            "run_id".to_string(),
            "scenario".into(),
            "experiment".into(),
            "status".into(),
            "detail".into(),
        ];
        header.extend(param_cols.iter().cloned());
        header.extend(metric_cols.iter().cloned());
        w.write_record(&header).map_err(std::io::Error::other)?;
        for r in results {
            let mut row = vec![
                r.run_id.clone(),
                r.scenario.clone(),
                r.experiment.clone().unwrap_or_default(),
                r.status.clone(),
                r.detail.clone(),
            ];
            for c in &param_cols {
                row.push(
                    r.parameters
                        .iter()
                        .find(|p| &parameter_column(p) == c)
                        .map(|p| {
                            if p.is_text() {
                                p.value_text.clone()
                            } else {
                                fmt_f64(p.value_si)
                            }
                        })
                        .unwrap_or_default(),
                );
            }
            for c in &metric_cols {
                row.push(
                    r.metrics
                        .iter()
                        .find(|m| &m.name == c)
                        .map(|m| fmt_f64(m.value))
                        .unwrap_or_default(),
                );
            }
            w.write_record(&row).map_err(std::io::Error::other)?;
        }
        w.flush()?;
    }
    std::fs::rename(&csv_tmp, dir.join("summary.csv"))?;

    let rows: Vec<serde_json::Value> = results
        .iter()
        .map(|r| {
            let mut o = serde_json::Map::new();
            o.insert("run_id".into(), r.run_id.clone().into());
            o.insert("scenario".into(), r.scenario.clone().into());
            o.insert("experiment".into(), r.experiment.clone().into());
            o.insert("status".into(), r.status.clone().into());
            o.insert("detail".into(), r.detail.clone().into());
            let params: serde_json::Map<String, serde_json::Value> = r
                .parameters
                .iter()
                .map(|p| {
                    let v = if p.is_text() {
                        p.value_text.clone().into()
                    } else {
                        json_f64(p.value_si)
                    };
                    (parameter_column(p), v)
                })
                .collect();
            o.insert("parameters".into(), params.into());
            let metrics: serde_json::Map<String, serde_json::Value> = r
                .metrics
                .iter()
                .map(|m| (m.name.clone(), json_f64(m.value)))
                .collect();
            o.insert("metrics".into(), metrics.into());
            o.insert(
                "log".into(),
                r.log
                    .as_ref()
                    .and_then(|p| p.file_name())
                    .map(|f| f.to_string_lossy().into_owned())
                    .into(),
            );
            serde_json::Value::Object(o)
        })
        .collect();
    let doc = serde_json::json!({ "tool_version": run::TOOL_VERSION, "runs": rows });
    let json_tmp = dir.join("summary.json.partial");
    std::fs::write(
        &json_tmp,
        serde_json::to_string_pretty(&doc).map_err(std::io::Error::other)? + "\n",
    )?;
    std::fs::rename(&json_tmp, dir.join("summary.json"))?;
    Ok(())
}

/// Shortest representation that round-trips exactly.
fn fmt_f64(x: f64) -> String {
    format!("{x:?}")
}

fn json_f64(x: f64) -> serde_json::Value {
    serde_json::Number::from_f64(x)
        .map(serde_json::Value::Number)
        .unwrap_or(serde_json::Value::Null)
}

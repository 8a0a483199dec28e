//! `pedimpact check`: validate scenario files and print the expanded runs with their parameters, and each
//! file's solver settings once.

use super::outcome::{emit, Outcome};
use crate::batch::{self, Limits};
use crate::scenario;
use std::path::PathBuf;

// Long because: one printed line per kind of fact `check` reports, in the order the output gives them.
pub(super) fn check(
    inputs: &[PathBuf],
    limits: &Limits,
    units: Option<crate::present::Units>,
) -> Outcome {
    let files = match batch::scenario_files(inputs) {
        Ok(f) => f,
        Err(e) => return Outcome::BadInput(e.to_string()),
    };
    // Case files (`pedimpact estimate`) are checked as cases; the rest as scenarios.
    let (cases, scenarios): (Vec<PathBuf>, Vec<PathBuf>) = files
        .into_iter()
        .partition(|f| crate::estimate::is_case_file(f));
    for c in &cases {
        match crate::estimate::case::load(c) {
            Ok(f) => {
                emit(&format!(
                    "{}\tcase: estimate {} over {} forward runs, {} nuisance(s), {} case(s): ok\n",
                    c.display(),
                    f.unknown.path,
                    f.samples,
                    f.nuisances.len(),
                    f.cases.len()
                ));
            }
            Err(e) => return Outcome::BadInput(e.to_string()),
        }
    }
    if scenarios.is_empty() && !cases.is_empty() {
        return Outcome::Success;
    }
    if scenarios.is_empty() {
        return Outcome::BadInput("no scenario files (*.yaml, *.yml) found in the inputs".into());
    }
    // Counted first (before any expansion), then expanded and checked one run at a time: a batch of 10^6
    // runs is checked in the memory of one, and a long check says how far it is.
    let total = match batch::limits::check_run_count(&scenarios, limits) {
        Ok(n) => n,
        Err(e) => return Outcome::BadInput(e.to_string()),
    };
    const SAY_FROM: u128 = 10_000;
    const SAY_EVERY: std::time::Duration = std::time::Duration::from_secs(5);
    if total >= SAY_FROM {
        crate::diag::note!(
            "check: expanding and checking {total} runs; progress every {} s",
            SAY_EVERY.as_secs()
        );
    }
    let mut ids: std::collections::HashMap<String, usize> = std::collections::HashMap::new();
    let mut said = std::collections::BTreeSet::new();
    let mut count: u128 = 0;
    let mut last_said = std::time::Instant::now();
    let mut closed = false;
    for (fi, f) in scenarios.iter().enumerate() {
        // Numbers written without a unit first (their message names the unit; the field's
        // plausible-range warning is then not repeated).
        for w in scenario::bare_number_warnings(f) {
            if said.insert((fi, w.field.clone())) {
                crate::diag::note!("warning: {}: {}", f.display(), w.message);
            }
        }
        // The solver settings this file's runs resolved to (said after its runs).
        let mut solver = FileSolver {
            file: Some(f.clone()),
            ..FileSolver::default()
        };
        let mut each = |r: scenario::RunSpec| -> Result<(), scenario::ScenarioError> {
            if let Some(other) = ids.insert(r.run_id.clone(), fi) {
                return Err(scenario::ScenarioError::Unlocated {
                    file: f.clone(),
                    message: format!(
                        "run id `{}` is also produced by {}; give one of the scenarios another `name`",
                        r.run_id,
                        scenarios[other].display()
                    ),
                });
            }
            batch::limits::check_run(&r, limits)?;
            for w in scenario::warnings(&r.scenario) {
                if said.insert((fi, w.field.clone())) {
                    crate::diag::note!("warning: {}: {}", r.scenario_path.display(), w.message);
                }
            }
            let m = crate::model::compile(&r);
            solver.add(&m);
            let u = crate::present::Units::resolve(units, &r.scenario_path.to_string_lossy());
            let subject = match &m.pedestrian {
                crate::model::PedestrianModel::Dummy(d) => {
                    Some(format!("pedestrian.subject = {}", d.subject.name()))
                }
                crate::model::PedestrianModel::Puck(_) => None,
            };
            let params: Vec<String> = subject
                .into_iter()
                .chain(
                    m.parameters
                        .iter()
                        .map(|p| format!("{} = {}", p.path, crate::present::parameter(p, u))),
                )
                .collect();
            let line = format!(
                "{}\t{}\t{}\n",
                r.run_id,
                r.scenario_path.display(),
                params.join(", ")
            );
            count += 1;
            if total >= SAY_FROM && last_said.elapsed() >= SAY_EVERY {
                crate::diag::note!("check: {count} of {total} runs checked");
                last_said = std::time::Instant::now();
            }
            if !emit(&line) {
                closed = true;
                // Stops the expansion: nobody reads the rest.
                return Err(scenario::ScenarioError::Unlocated {
                    file: f.clone(),
                    message: "standard output closed".into(),
                });
            }
            Ok(())
        };
        if let Err(e) = scenario::load_each(f, limits.max_runs, &mut each) {
            if closed {
                return Outcome::Success;
            }
            return Outcome::BadInput(e.to_string());
        }
        if !solver.emit() {
            return Outcome::Success;
        }
    }
    emit(&format!(
        "{} run(s) in {} file(s): ok\n",
        count,
        scenarios.len()
    ));
    Outcome::Success
}

/// The solver settings of one file's runs for `check`: each distinct setting once, with the range of the
/// prediction distance (it follows a vehicle's speed), and which fields came from the vehicle defaults.
#[derive(Default)]
pub(super) struct FileSolver {
    file: Option<PathBuf>,
    settings: Vec<String>,
    prediction_m: Option<(f64, f64)>,
    vehicle: bool,
}

impl FileSolver {
    fn add(&mut self, m: &crate::model::Model) {
        let s = crate::present::integrator_settings(&m.integrator, m.vehicle.is_some());
        if !self.settings.contains(&s) && self.settings.len() < 4 {
            self.settings.push(s);
        }
        if let Some(d) = m.integrator.prediction_distance_m {
            let (a, b) = self.prediction_m.unwrap_or((d, d));
            self.prediction_m = Some((a.min(d), b.max(d)));
        }
        self.vehicle |= m.vehicle.is_some();
    }

    /// Prints the file's line; false once stdout is closed.
    fn emit(&self) -> bool {
        let Some(file) = &self.file else {
            return true;
        };
        let from_defaults = if self.vehicle {
            let set = scenario::integrator_fields_set(file);
            let d: Vec<&str> = scenario::defaults::VEHICLE_DEFAULTED_FIELDS
                .iter()
                .copied()
                .filter(|f| !set.iter().any(|s| s == f))
                .collect();
            if d.is_empty() {
                String::new()
            } else {
                format!(
                    " (vehicle defaults, those of the E9 validation: {})",
                    d.join(", ")
                )
            }
        } else {
            String::new()
        };
        emit(&format!(
            "{}\tintegrator: {}, {}{from_defaults}\n",
            file.display(),
            self.settings.join(" | "),
            crate::present::prediction_distance(self.prediction_m)
        ))
    }
}

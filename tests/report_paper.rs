//! `pedimpact report` on batches of the shipped puck scenarios: the fitted slopes in the report's CSVs equal
//! a direct least-squares computation on the batch's summary.csv; plots are written as PNG and SVG; and
//! `--measured` on a synthetic data set with known residuals reproduces them. Runs the real binary.

use std::path::{Path, PathBuf};
use std::process::Command;

use crate::common;
use pedimpact::report::closed_form;
use pedimpact::units::{FT, MPH, STANDARD_GRAVITY_MPS2 as G};

fn bin() -> Command {
    Command::new(env!("CARGO_BIN_EXE_pedimpact"))
}

fn scenario(name: &str) -> PathBuf {
    Path::new(env!("CARGO_MANIFEST_DIR"))
        .join("scenarios/paper")
        .join(name)
}

/// Runs the shipped paper scenarios into `dir` and reads every log back.
fn run_batch(dir: &Path, scenarios: &[&str]) {
    let files: Vec<PathBuf> = scenarios.iter().map(|s| scenario(s)).collect();
    run_files(dir, &files);
}

/// Runs the scenario files into `dir` and reads every log back.
fn run_files(dir: &Path, files: &[PathBuf]) {
    let out = bin()
        .arg("run")
        .args(files)
        .arg("-o")
        .arg(dir)
        .output()
        .unwrap();
    assert!(
        out.status.success(),
        "run failed: {}",
        String::from_utf8_lossy(&out.stderr)
    );
    for e in std::fs::read_dir(dir).unwrap() {
        let p = e.unwrap().path();
        if p.extension().is_some_and(|x| x == "mcap") {
            pedimpact::log::read_log(&p).unwrap_or_else(|e| panic!("{e}"));
        }
    }
}

/// Writes `text` as `dir/name`, runs it into `dir/batch` and reports on it (both must succeed); returns the
/// batch folder.
fn batch_and_report(dir: &Path, name: &str, text: &str) -> PathBuf {
    let file = dir.join(name);
    std::fs::write(&file, text).unwrap();
    let batch = dir.join("batch");
    run_files(&batch, &[file]);
    let out = bin().arg("report").arg(&batch).output().unwrap();
    assert!(
        out.status.success(),
        "{}",
        String::from_utf8_lossy(&out.stderr)
    );
    batch
}

/// A CSV as header + rows of strings.
fn read_csv(path: &Path) -> (Vec<String>, Vec<Vec<String>>) {
    let mut r = csv::Reader::from_path(path).unwrap_or_else(|e| panic!("{}: {e}", path.display()));
    let h = r.headers().unwrap().iter().map(str::to_string).collect();
    let rows = r
        .records()
        .map(|x| x.unwrap().iter().map(str::to_string).collect())
        .collect();
    (h, rows)
}

fn col(h: &[String], name: &str) -> usize {
    h.iter()
        .position(|c| c == name)
        .unwrap_or_else(|| panic!("no column {name} in {h:?}"))
}

/// Direct least squares (normal equations), independent of the report's code.
fn lsq(x: &[f64], y: &[f64]) -> (f64, f64) {
    let n = x.len() as f64;
    let (sx, sy) = (x.iter().sum::<f64>(), y.iter().sum::<f64>());
    let sxx: f64 = x.iter().map(|a| a * a).sum();
    let sxy: f64 = x.iter().zip(y).map(|(a, b)| a * b).sum();
    let b = (n * sxy - sx * sy) / (n * sxx - sx * sx);
    (b, (sy - b * sx) / n)
}

fn close(a: f64, b: f64, rel: f64) -> bool {
    (a - b).abs() <= rel * a.abs().max(b.abs()).max(1e-12)
}

#[test]
fn fitted_slopes_equal_direct_least_squares_on_the_summary() {
    let dir = tempfile::tempdir().unwrap();
    run_batch(
        dir.path(),
        &[
            "e1-slide-to-stop-puck.yaml",
            "e2-deceleration-puck.yaml",
            "e3-e7-launch-angle-puck.yaml",
            "e8-launch-speed-puck.yaml",
        ],
    );
    let out = bin().arg("report").arg(dir.path()).output().unwrap();
    let stdout = String::from_utf8_lossy(&out.stdout);
    assert!(
        out.status.success(),
        "report failed: {}",
        String::from_utf8_lossy(&out.stderr)
    );
    assert!(
        stdout.contains("Table 1") && stdout.contains("Table 2"),
        "{stdout}"
    );
    let rep = dir.path().join("report");

    let (h, rows) = read_csv(&dir.path().join("summary.csv"));
    let num = |r: &Vec<String>, c: &str| -> f64 { r[col(&h, c)].parse().unwrap() };
    let exp = col(&h, "experiment");

    // E1: per mu, v0² against 2gΔx.
    let (fh, fits) = read_csv(&rep.join("e1-slide-puck_e1_fits.csv"));
    assert_eq!(fits.len(), 10, "one fit per mu");
    for f in &fits {
        let mu: f64 = f[col(&fh, "mu")].parse().unwrap();
        let runs: Vec<&Vec<String>> = rows
            .iter()
            .filter(|r| {
                r[exp] == "E1" && (num(r, "contact.pedestrian_ground.friction") - mu).abs() < 1e-12
            })
            .collect();
        assert_eq!(runs.len(), 5);
        let x: Vec<f64> = runs
            .iter()
            .map(|r| 2.0 * G * num(r, "total_travel_m"))
            .collect();
        let y: Vec<f64> = runs
            .iter()
            .map(|r| num(r, "launch.speed_mps").powi(2))
            .collect();
        let (b, a) = lsq(&x, &y);
        let slope: f64 = f[col(&fh, "fitted slope")].parse().unwrap();
        let icpt: f64 = f[col(&fh, "intercept (m²/s²)")].parse().unwrap();
        assert!(
            close(slope, b, 1e-9),
            "mu {mu}: report {slope} vs direct {b}"
        );
        assert!((icpt - a).abs() < 1e-6, "mu {mu}: intercept {icpt} vs {a}");
        assert!((slope - mu).abs() < 1e-3 * mu, "mu {mu}: slope {slope}");
    }

    // E3, E4, E6: slopes against sinθ, sinθcosθ, (cosθ + mu sinθ)² (θ below the boundary angle).
    let (sh, slopes) = read_csv(&rep.join("e3-e7-launch-puck_e3_e6_slopes.csv"));
    let launch: Vec<&Vec<String>> = rows.iter().filter(|r| r[exp] == "E3-E7").collect();
    assert_eq!(launch.len(), 17);
    let th = |r: &Vec<String>| num(r, "launch.angle_rad");
    let slope_of = |prefix: &str| -> f64 {
        let row = slopes
            .iter()
            .find(|r| r[0].starts_with(prefix))
            .unwrap_or_else(|| panic!("no {prefix} row"));
        row[col(&sh, "fitted slope")].parse().unwrap()
    };
    let (b3, _) = lsq(
        &launch.iter().map(|r| th(r).sin()).collect::<Vec<_>>(),
        &launch
            .iter()
            .map(|r| num(r, "airborne_time_s"))
            .collect::<Vec<_>>(),
    );
    assert!(
        close(slope_of("E3"), b3, 1e-9),
        "E3 {} vs {b3}",
        slope_of("E3")
    );
    let (b4, _) = lsq(
        &launch
            .iter()
            .map(|r| th(r).sin() * th(r).cos())
            .collect::<Vec<_>>(),
        &launch
            .iter()
            .map(|r| num(r, "airborne_distance_m"))
            .collect::<Vec<_>>(),
    );
    // The puck scenarios are written in mph: the report speaks feet (E4, E6 and E7 alike).
    assert!(close(slope_of("E4"), b4 / FT, 1e-9));
    let mu = 0.6;
    let below: Vec<&&Vec<String>> = launch
        .iter()
        .filter(|r| th(r) < closed_form::boundary_angle(mu))
        .collect();
    let (b6, _) = lsq(
        &below
            .iter()
            .map(|r| (th(r).cos() + mu * th(r).sin()).powi(2))
            .collect::<Vec<_>>(),
        &below
            .iter()
            .map(|r| num(r, "total_travel_m"))
            .collect::<Vec<_>>(),
    );
    assert!(close(slope_of("E6"), b6 / FT, 1e-9));
    assert!(slopes
        .iter()
        .any(|r| r[0].starts_with("E6") && r[0].ends_with("(ft)")));
    let v: f64 = 30.0 * MPH;
    assert!(close(b6, v * v / (2.0 * G * mu), 1e-3));

    // E7, Table 1: simulated − eq. 48, in ft.
    let (th1, t1) = read_csv(&rep.join("e3-e7-launch-puck_table1.csv"));
    let r45 = t1
        .iter()
        .find(|r| r[0] == "45.0" || r[0].parse::<f64>().is_ok_and(|d| (d - 45.0).abs() < 1e-9))
        .expect("45° row");
    let run45 = launch
        .iter()
        .find(|r| (th(r).to_degrees() - 45.0).abs() < 1e-9)
        .unwrap();
    let th45 = th(run45);
    let analytic = closed_form::searle_travel(v, th45, mu, G);
    let diff: f64 = r45[col(&th1, "Difference (ft)")].parse().unwrap();
    assert!((diff - (num(run45, "total_travel_m") - analytic) / FT).abs() < 1e-9);
    for stat in ["Average", "Standard Deviation", "Minimum", "Maximum"] {
        assert!(t1.iter().any(|r| r[0] == stat), "Table 1 lacks {stat}");
    }

    // Plots: PNG and SVG of every figure.
    for fig in [
        "e1-slide-puck_fig1_v2_vs_2gdx",
        "e2-decel-puck_fig4_speed_vs_time",
        "e3-e7-launch-puck_fig5_airborne_time",
        "e3-e7-launch-puck_fig7_landing_dv",
        "e3-e7-launch-puck_fig9_travel_vs_angle",
        "e8-speed-puck_fig10_speed_vs_travel",
    ] {
        let png = std::fs::read(rep.join(format!("{fig}.png")))
            .unwrap_or_else(|e| panic!("{fig}.png: {e}"));
        assert!(
            png.starts_with(b"\x89PNG") && png.len() > 10_000,
            "{fig}.png"
        );
        let svg = std::fs::read_to_string(rep.join(format!("{fig}.svg"))).unwrap();
        assert!(
            svg.contains("<svg") && svg.contains("<text"),
            "{fig}.svg has no text"
        );
    }
    assert!(rep.join("report.md").is_file());

    // `--units si`: the same fits and Table 1 in metres, E6 and E7 alike; the figures say so.
    let si = dir.path().join("report-si");
    let out = bin()
        .args(["report", "-q", "--units", "si", "--out"])
        .arg(&si)
        .arg(dir.path())
        .output()
        .unwrap();
    assert!(
        out.status.success(),
        "{}",
        String::from_utf8_lossy(&out.stderr)
    );
    let (sh, slopes) = read_csv(&si.join("e3-e7-launch-puck_e3_e6_slopes.csv"));
    let e6 = slopes.iter().find(|r| r[0].starts_with("E6")).unwrap();
    assert!(e6[0].ends_with("(m)"), "{e6:?}");
    let s6: f64 = e6[col(&sh, "fitted slope")].parse().unwrap();
    assert!(close(s6, b6, 1e-9), "E6 SI slope {s6} vs {b6}");
    let (th1, t1) = read_csv(&si.join("e3-e7-launch-puck_table1.csv"));
    let r45 = t1.iter().find(|r| r[0] == "45.0").expect("45° row");
    let diff: f64 = r45[col(&th1, "Difference (m)")].parse().unwrap();
    assert!((diff - (num(run45, "total_travel_m") - analytic)).abs() < 1e-9);
    let md = std::fs::read_to_string(si.join("report.md")).unwrap();
    assert!(md.contains("Units: SI (m, m/s) (`--units`)"), "{md}");
    // Every figure states the body, the speed and the friction.
    assert!(
        md.contains(
            "E7 total travel vs launch angle — e3-e7-launch-puck (puck; v 13.4 m/s, mu 0.6)"
        ),
        "{md}"
    );
}

#[test]
fn measured_residuals_are_reproduced() {
    let dir = tempfile::tempdir().unwrap();
    run_batch(dir.path(), &["e8-launch-speed-puck.yaml"]);
    // The simulated fit, computed directly: v (mph) = a·√D (ft) + b.
    let (h, rows) = read_csv(&dir.path().join("summary.csv"));
    let x: Vec<f64> = rows
        .iter()
        .map(|r| (r[col(&h, "total_travel_m")].parse::<f64>().unwrap() / FT).sqrt())
        .collect();
    let y: Vec<f64> = rows
        .iter()
        .map(|r| r[col(&h, "launch.speed_mps")].parse::<f64>().unwrap() / MPH)
        .collect();
    let (a, b) = lsq(&x, &y);
    // Synthetic tests with known residuals.
    let tests = [
        ("T1", 40.0, 1.5),
        ("T2", 75.5, -2.25),
        ("T3", 120.0, 0.4),
        ("T4", 9.0, -0.75),
    ];
    let mut csv_text = String::from("test,throw (ft),speed (mph)\n");
    for (name, d, r) in tests {
        csv_text += &format!("{name},{d},{:.12}\n", a * f64::sqrt(d) + b + r);
    }
    let measured = dir.path().join("measured.csv");
    std::fs::write(&measured, csv_text).unwrap();
    let out = bin()
        .arg("report")
        .arg(dir.path())
        .arg("--measured")
        .arg(&measured)
        .output()
        .unwrap();
    let stdout = String::from_utf8_lossy(&out.stdout);
    assert!(
        out.status.success(),
        "{}",
        String::from_utf8_lossy(&out.stderr)
    );
    assert!(
        stdout.contains("T2") && stdout.contains("residual"),
        "{stdout}"
    );
    let (rh, res) = read_csv(
        &dir.path()
            .join("report/measured_e8-speed-puck_residuals.csv"),
    );
    for (name, d, r) in tests {
        let row = res.iter().find(|x| x[0] == name).unwrap();
        let got: f64 = row[col(&rh, "residual (mph)")].parse().unwrap();
        let obs = a * f64::sqrt(d) + b + r;
        let pct: f64 = row[col(&rh, "residual (%)")].parse().unwrap();
        assert!(
            (got - r).abs() < 1e-9,
            "{name}: residual {got}, expected {r}"
        );
        assert!((pct - 100.0 * r / obs).abs() < 1e-8, "{name}: {pct}%");
        let fitted: f64 = row[col(&rh, "fitted (mph)")].parse().unwrap();
        assert!((fitted - (a * f64::sqrt(d) + b)).abs() < 1e-9);
    }
    let avg = res.iter().find(|x| x[0] == "Average").unwrap();
    let mean = tests.iter().map(|t| t.2).sum::<f64>() / 4.0;
    assert!((avg[col(&rh, "residual (mph)")].parse::<f64>().unwrap() - mean).abs() < 1e-9);
    let min = res.iter().find(|x| x[0] == "Minimum").unwrap();
    assert!((min[col(&rh, "residual (mph)")].parse::<f64>().unwrap() + 2.25).abs() < 1e-9);
    let sd = res.iter().find(|x| x[0] == "Standard Deviation").unwrap();
    let var = tests.iter().map(|t| (t.2 - mean).powi(2)).sum::<f64>() / 3.0;
    assert!((sd[col(&rh, "residual (mph)")].parse::<f64>().unwrap() - var.sqrt()).abs() < 1e-9);
    assert!(dir
        .path()
        .join("report/measured_fig16_speed_vs_sqrt_throw.png")
        .is_file());
    assert!(dir
        .path()
        .join("report/measured_fig17_residuals.svg")
        .is_file());
}

#[test]
fn measured_file_errors_are_clear() {
    let dir = tempfile::tempdir().unwrap();
    run_batch(dir.path(), &["e2-deceleration-puck.yaml"]);
    let bad = dir.path().join("bad.csv");
    std::fs::write(&bad, "test,throw,speed (mph)\nT1,40,30\n").unwrap();
    let out = bin()
        .arg("report")
        .arg(dir.path())
        .arg("--measured")
        .arg(&bad)
        .output()
        .unwrap();
    let err = String::from_utf8_lossy(&out.stderr);
    assert_eq!(out.status.code(), Some(2), "{err}");
    assert!(
        err.contains("has no unit") && !err.contains("panicked"),
        "{err}"
    );
    std::fs::write(&bad, "throw (furlong),speed (mph)\n40,30\n").unwrap();
    let out = bin()
        .arg("report")
        .arg(dir.path())
        .arg("--measured")
        .arg(&bad)
        .output()
        .unwrap();
    assert_eq!(out.status.code(), Some(2));
    assert!(String::from_utf8_lossy(&out.stderr).contains("furlong"));
}

#[test]
fn report_of_a_folder_without_summary_exits_2() {
    let dir = tempfile::tempdir().unwrap();
    let out = bin().arg("report").arg(dir.path()).output().unwrap();
    let err = String::from_utf8_lossy(&out.stderr);
    assert_eq!(out.status.code(), Some(2), "{err}");
    assert!(
        err.contains("summary.json") && !err.contains("panicked"),
        "{err}"
    );
}

/// A `--no-logs` batch keeps only its scenario's path as given; reported from a directory where that path
/// does not resolve, the report must say so (its inputs and perturbed fields would be unknown), not group
/// the runs wrongly.
#[test]
fn report_of_a_no_logs_batch_whose_scenario_cannot_be_reread_exits_2() {
    let work = tempfile::tempdir().unwrap();
    std::fs::copy(
        scenario("e2-deceleration-puck.yaml"),
        work.path().join("e2.yaml"),
    )
    .unwrap();
    let run = bin()
        .current_dir(work.path())
        .args(["run", "--no-logs", "e2.yaml", "-o", "out"])
        .output()
        .unwrap();
    assert!(
        run.status.success(),
        "{}",
        String::from_utf8_lossy(&run.stderr)
    );
    let here = bin()
        .current_dir(work.path())
        .args(["report", "out"])
        .output()
        .unwrap();
    assert!(
        here.status.success(),
        "{}",
        String::from_utf8_lossy(&here.stderr)
    );

    let elsewhere = tempfile::tempdir().unwrap();
    let out = bin()
        .current_dir(elsewhere.path())
        .arg("report")
        .arg(work.path().join("out"))
        .output()
        .unwrap();
    let err = String::from_utf8_lossy(&out.stderr);
    assert_eq!(out.status.code(), Some(2), "{err}");
    assert!(
        err.contains("e2.yaml") && err.contains("cannot be reread") && err.contains("--no-logs"),
        "{err}"
    );
}

/// A sweep over a named field (`vehicle.preset`) on the shipped front-shape example: the summary, the log
/// and `inspect` carry the preset's name, and the report makes one throw set per preset, whose Spearman
/// correlation and Searle counts are that preset's alone (checked against the summary directly).
#[test]
fn a_preset_sweep_gives_one_throw_set_per_preset() {
    let dir = tempfile::tempdir().unwrap();
    let example = Path::new(env!("CARGO_MANIFEST_DIR"))
        .join("scenarios/examples/front-shapes-strike-adult.yaml");
    run_files(dir.path(), &[example]);
    let presets = ["generic-sedan", "generic-suv", "generic-van"];

    let (h, rows) = read_csv(&dir.path().join("summary.csv"));
    assert_eq!(rows.len(), 18);
    let pc = col(&h, "vehicle.preset");
    for p in presets {
        assert_eq!(rows.iter().filter(|r| r[pc] == p).count(), 6, "{p}");
    }
    let json: serde_json::Value =
        serde_json::from_str(&std::fs::read_to_string(dir.path().join("summary.json")).unwrap())
            .unwrap();
    assert_eq!(
        json["runs"][0]["parameters"]["vehicle.preset"],
        serde_json::Value::from("generic-sedan")
    );
    let log = dir
        .path()
        .join("front-shapes__preset=generic-suv__speed=30kmph__m00.mcap");
    let info = pedimpact::log::read_run_info(&log).unwrap();
    let p = info
        .identity
        .parameters
        .iter()
        .find(|p| p.path == "vehicle.preset")
        .unwrap();
    assert_eq!(
        (p.value_text.as_str(), p.value_si.is_nan()),
        ("generic-suv", true)
    );
    let shown = bin().arg("inspect").arg(&log).output().unwrap();
    let shown = String::from_utf8_lossy(&shown.stdout);
    assert!(
        shown
            .lines()
            .any(|l| l.contains("vehicle.preset") && l.trim_end().ends_with("generic-suv")),
        "{shown}"
    );

    let out = bin().arg("report").arg(dir.path()).output().unwrap();
    assert!(
        out.status.success(),
        "report failed: {}",
        String::from_utf8_lossy(&out.stderr)
    );
    let (fh, fits) = read_csv(&dir.path().join("report/front-shapes_e9_fits.csv"));
    assert_eq!(fits.len(), 3, "one fit per preset: {fits:?}");
    let num = |r: &Vec<String>, c: &str| -> f64 { r[col(&h, c)].parse().unwrap() };
    let (mu, g) = (0.6, G);
    for p in presets {
        let f = fits
            .iter()
            .find(|f| f[col(&fh, "scenario")].contains(&format!("[vehicle.preset={p}]")))
            .unwrap_or_else(|| panic!("no throw set for {p}: {fits:?}"));
        assert_eq!(f[col(&fh, "points")].parse::<f64>().unwrap(), 2.0, "{p}");
        // Searle's bracket of each of this preset's runs, from the summary.
        let mut want = [0.0; 3];
        let mut median = |speed: f64| -> f64 {
            let mut d: Vec<f64> = rows
                .iter()
                .filter(|r| r[pc] == p && (num(r, "vehicle.speed_mps") - speed).abs() < 1e-9)
                .map(|r| {
                    let (d, v) = (num(r, "throw_distance_m"), num(r, "vehicle.speed_mps"));
                    let (lo, hi) = (
                        (2.0 * mu * g * d / (1.0 + mu * mu)).sqrt(),
                        (2.0 * mu * g * d).sqrt(),
                    );
                    want[if v < lo {
                        0
                    } else if v <= hi {
                        1
                    } else {
                        2
                    }] += 1.0;
                    d
                })
                .collect();
            assert_eq!(d.len(), 3);
            d.sort_by(f64::total_cmp);
            d[1]
        };
        let (d30, d40) = (median(30.0 / 3.6), median(40.0 / 3.6));
        let got = ["runs below v_min", "runs inside", "runs above v_max"]
            .map(|c| f[col(&fh, c)].parse::<f64>().unwrap());
        assert_eq!(got, want, "{p}: Searle counts");
        let rho: f64 = f[col(&fh, "Spearman (speed, median D)")].parse().unwrap();
        assert_eq!(rho, if d40 > d30 { 1.0 } else { -1.0 }, "{p}: {d30} {d40}");
    }

    // summary.csv names the coded metrics beside their numbers (issue 12).
    let (oc, on) = (col(&h, "outcome_class"), col(&h, "outcome_class_name"));
    let (bc, bn) = (
        col(&h, "first_vehicle_contact_body"),
        col(&h, "first_vehicle_contact_body_name"),
    );
    assert_eq!(
        (on, bn),
        (oc + 1, bc + 1),
        "name columns follow their numbers"
    );
    for r in &rows {
        let want = pedimpact::core::results::Outcome::from_code(r[oc].parse().unwrap())
            .unwrap()
            .name();
        assert_eq!(r[on], want, "{}", r[0]);
        // Body k of a dummy run: the ground is 0, then the segments in their order.
        let k = r[bc].parse::<f64>().unwrap() as usize;
        assert_eq!(
            r[bn],
            pedimpact::dummy::anthropometry::SEGMENT_NAMES[k - 1],
            "{}",
            r[0]
        );
    }
    // Every figure states the body, the speed and the friction; members are coloured per preset.
    let md = std::fs::read_to_string(dir.path().join("report/report.md")).unwrap();
    assert!(
        md.contains("E9 impact speed vs √throw — front-shapes (dummy; v 30–40 km/h, mu 0.6)"),
        "{md}"
    );
}

/// A one-speed E9 batch has no fit, so its report draws no (empty) residual chart and says why.
#[test]
fn a_one_speed_e9_batch_gets_no_empty_residual_chart() {
    let dir = tempfile::tempdir().unwrap();
    let text = std::fs::read_to_string(
        Path::new(env!("CARGO_MANIFEST_DIR"))
            .join("scenarios/examples/front-shapes-strike-adult.yaml"),
    )
    .unwrap()
    .replace(
        "vehicle.preset: [generic-sedan, generic-suv, generic-van]",
        "vehicle.preset: [generic-sedan]",
    )
    .replace(
        "vehicle.speed: [30 km/h, 40 km/h]",
        "vehicle.speed: [30 km/h]",
    )
    .replace("members: 3", "members: 2");
    assert!(text.contains("vehicle.speed: [30 km/h]") && text.contains("members: 2"));
    let batch = batch_and_report(dir.path(), "one-speed.yaml", &text);
    let rep = batch.join("report");
    assert!(rep
        .join("front-shapes_fig16_speed_vs_sqrt_throw.png")
        .is_file());
    assert!(!rep.join("front-shapes_e9_residuals.png").exists());
    let md = std::fs::read_to_string(rep.join("report.md")).unwrap();
    assert!(
        md.contains("No residual figure for front-shapes (dummy)"),
        "{md}"
    );
    assert!(!md.contains("e9_residuals.png"), "{md}");
    // The ensembles table gives the median in metres once: beside the feet in imperial, alone in SI
    // (issue 25: in SI it had "D median (m)" twice).
    let medians = |csv: &Path| -> Vec<String> {
        let (h, _) = read_csv(csv);
        h.into_iter()
            .filter(|c| c.starts_with("D median"))
            .collect()
    };
    assert_eq!(
        medians(&rep.join("front-shapes_e9_ensembles.csv")),
        ["D median (m)"]
    );
    let imperial = dir.path().join("imperial");
    let o = bin()
        .arg("report")
        .arg(&batch)
        .args(["--units", "imperial", "-q", "-o"])
        .arg(&imperial)
        .output()
        .unwrap();
    assert!(o.status.success(), "{}", String::from_utf8_lossy(&o.stderr));
    assert_eq!(
        medians(&imperial.join("front-shapes_e9_ensembles.csv")),
        ["D median (ft)", "D median (m)"]
    );
}

/// The head-strike section of an E9-type ensemble (`src/report/head.rs`): on a short side-on validation
/// batch its CSV gives, per ensemble, the members with a head contact and the median, smallest and
/// largest head contact time after the first contact, head WAD and head speed relative to the vehicle,
/// and how many members' elbow and shoulder touched the car before the head (and the elbow's median lead),
/// and the head–vehicle HIC15's median and largest,
/// equal to those computed directly from the batch's summary.csv; its paths figure is written as PNG and
/// SVG; and a member that did not come to rest gets no "NaN" throw in the storyboard line.
#[test]
fn head_strikes_are_the_summary_s_and_their_paths_are_drawn() {
    let dir = tempfile::tempdir().unwrap();
    let text = std::fs::read_to_string(
        Path::new(env!("CARGO_MANIFEST_DIR")).join("scenarios/validation/side-on-sedan-40kmh.yaml"),
    )
    .unwrap()
    .replace("  members: 20", "  members: 3")
    .replace("duration: 1.5 s", "duration: 0.3 s");
    assert!(text.contains("members: 3") && text.contains("duration: 0.3 s"));
    let batch = batch_and_report(dir.path(), "side-on.yaml", &text);
    let rep = batch.join("report");
    let (h, rows) = read_csv(&rep.join("side-on-sedan-40kmh_head_strikes.csv"));
    assert_eq!(rows.len(), 1, "one ensemble");
    let (sh, srows) = read_csv(&batch.join("summary.csv"));
    // A metric no member has is not a column of summary.csv (the shoulder's, in 0.3 s): NaN.
    let get = |r: &Vec<String>, name: &str| {
        sh.iter()
            .position(|c| c == name)
            .and_then(|i| r[i].parse::<f64>().ok())
            .unwrap_or(f64::NAN)
    };
    let mut time = vec![];
    let mut wad = vec![];
    let mut speed = vec![];
    let mut hic15 = vec![];
    // How long before the head the elbow and the shoulder touched the vehicle, for the members whose did.
    let (mut elbow, mut shoulder) = (vec![], vec![]);
    for r in &srows {
        let t = get(r, "head_vehicle_contact_time_s") - get(r, "impact_time_s");
        if t.is_finite() {
            time.push(t);
            wad.push(get(r, "head_wad_m"));
            speed.push(get(r, "head_vehicle_relative_speed_mps"));
            hic15.push(get(r, "head_vehicle_hic15"));
            let head = get(r, "head_vehicle_contact_time_s");
            for (part, leads) in [("elbow", &mut elbow), ("shoulder", &mut shoulder)] {
                let d = head - get(r, &format!("{part}_vehicle_contact_time_s"));
                if d >= 0.0 {
                    leads.push(d);
                }
            }
        }
    }
    assert!(!time.is_empty(), "some head strikes the car within 0.3 s");
    let cell = |name: &str| rows[0][col(&h, name)].parse::<f64>().unwrap();
    assert_eq!(cell("n"), 3.0);
    assert_eq!(cell("with head contact"), time.len() as f64);
    use common::median;
    let min = |x: &[f64]| x.iter().cloned().fold(f64::INFINITY, f64::min);
    let max = |x: &[f64]| x.iter().cloned().fold(f64::NEG_INFINITY, f64::max);
    let checks = [
        (
            "head contact after first contact, median (s)",
            median(time.clone()),
        ),
        ("min (s)", min(&time)),
        ("max (s)", max(&time)),
        ("head WAD, median (m)", median(wad.clone())),
        // A km/h file: its speeds in km/h.
        (
            "head speed rel. vehicle, median (km/h)",
            median(speed.clone()) * 3.6,
        ),
        ("head–vehicle HIC15, median", median(hic15.clone())),
        ("head–vehicle HIC15, max", max(&hic15)),
    ];
    for (name, want) in checks {
        let got = cell(name);
        assert!(
            close(got, want, 1e-12),
            "{name}: report {got}, summary {want}"
        );
    }
    // The contact sequence: the counts, and the elbow's median lead (the CSV's 3 decimals).
    assert!(
        !elbow.is_empty(),
        "the struck elbow touches the car before the head"
    );
    assert_eq!(
        cell("elbow on the vehicle before the head"),
        elbow.len() as f64
    );
    assert_eq!(
        cell("shoulder on the vehicle before the head"),
        shoulder.len() as f64
    );
    let got = cell("elbow's lead on the head, median (s)");
    assert!(
        (got - median(elbow.clone())).abs() <= 5e-4,
        "elbow's lead: report {got}, summary {}",
        median(elbow)
    );
    for ext in ["png", "svg"] {
        assert!(rep
            .join(format!("side-on-sedan-40kmh_head_pelvis_paths.{ext}"))
            .is_file());
    }
    let md = std::fs::read_to_string(rep.join("report.md")).unwrap();
    assert!(md.contains("## Head strikes — side-on-sedan-40kmh"), "{md}");
    assert!(!md.contains("NaN"), "{md}");
}

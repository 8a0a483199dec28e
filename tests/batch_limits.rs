//! Limits before work, with the real binary: huge sweeps and ensembles, tiny steps, huge substeps and
//! durations, too many threads and over-long names are refused with exit 2 and a message giving the
//! count — quickly and without memory growth (the peak resident size of every child is checked; this file
//! holds only these tests so that no other child counts); the limits can be raised by flags.

use crate::batch_util;

use batch_util::*;

const BASE: &str =
    "pedestrian: {model: puck, mass: 75 kg}\nlaunch: {speed: 30 mph, angle: 20 deg}\n";

fn refused(tmp: &std::path::Path, cmd: &str, yaml: &str, extra: &[&str], expect: &[&str]) {
    let f = write(tmp, "s.yaml", yaml);
    let mut args = vec![cmd, f.to_str().unwrap()];
    let out = tmp.join("out");
    if cmd == "run" {
        args.extend(["--out", out.to_str().unwrap()]);
    }
    args.extend_from_slice(extra);
    let o = pedimpact(&args);
    let err = stderr(&o);
    assert_eq!(o.status.code(), Some(2), "{yaml}\n{err}");
    for e in expect {
        assert!(err.contains(e), "expected `{e}` in: {err}");
    }
    assert!(!out.exists(), "a refused run wrote {}", out.display());
}

/// Peak resident set of the largest child so far, MiB.
fn children_peak_mib() -> f64 {
    let mut u: libc::rusage = unsafe { std::mem::zeroed() };
    unsafe { libc::getrusage(libc::RUSAGE_CHILDREN, &mut u) };
    u.ru_maxrss as f64 / 1024.0
}

#[test]
fn limits_refuse_before_work_without_memory_growth() {
    let tmp = tempfile::tempdir().unwrap();
    let t = tmp.path();
    let axes = "sweep:\n  launch.angle: {from: 0 deg, to: 9999 deg, step: 1 deg}\n  launch.speed: {from: 0 m/s, to: 9999 m/s, step: 1 m/s}\n  contact.pedestrian_ground.friction: {from: 0, to: 9999, step: 1}\n";
    for cmd in ["check", "run"] {
        refused(
            t,
            cmd,
            &format!("name: big\n{BASE}{axes}"),
            &[],
            &["1000000000000 runs", "--max-runs"],
        );
        refused(
            t,
            cmd,
            &format!("name: ens\n{BASE}perturb:\n  members: 1000000000\n  fields:\n    launch.speed: {{distribution: normal, sd: 1 m/s}}\n"),
            &[],
            &["1000000000 runs", "at most 1000000"],
        );
        refused(
            t,
            cmd,
            &format!("name: tiny\n{BASE}integrator: {{dt: 1e-6 s}}\n"),
            &[],
            &["solver steps", "integrator.dt", "--max-steps"],
        );
        refused(
            t,
            cmd,
            &format!("name: sub\n{BASE}integrator: {{substeps: 1000, duration: 3600 s}}\n"),
            &[],
            &["3600000000 ", "substeps"],
        );
        refused(
            t,
            cmd,
            &format!("name: long\n{BASE}integrator: {{duration: 3600 s, dt: 1e-5 s}}\n"),
            &[],
            &["solver steps", "integrator.duration"],
        );
        let name = "n".repeat(245);
        refused(
            t,
            cmd,
            &format!("name: {name}\n{BASE}"),
            &[],
            &["name:", "255 bytes", "shorten `name` by at least 3 bytes"],
        );
    }
    refused(
        t,
        "run",
        &format!("name: j\n{BASE}"),
        &["--jobs", "100000"],
        &["--jobs 100000", "at most 256"],
    );
    let peak = children_peak_mib();
    eprintln!("largest child peak resident set: {peak:.1} MiB");
    assert!(peak < 200.0, "a refused batch grew to {peak:.1} MiB");
}

#[test]
fn limits_are_overridable_and_apply_to_the_whole_batch() {
    let tmp = tempfile::tempdir().unwrap();
    let f = write(tmp.path(), "s.yaml", SWEEP);
    let s = f.to_str().unwrap();
    let o = pedimpact(&["check", s, "--max-runs", "10"]);
    assert_eq!(o.status.code(), Some(2));
    assert!(
        stderr(&o).contains("the batch has 11 runs"),
        "{}",
        stderr(&o)
    );
    ok(&["check", s, "--max-runs", "11"]);
    // Two files of 11 runs each: the count is of the batch.
    let g = write(
        tmp.path(),
        "t.yaml",
        &SWEEP.replace("name: sweep", "name: other"),
    );
    let o = pedimpact(&["check", s, g.to_str().unwrap(), "--max-runs", "20"]);
    assert!(
        stderr(&o).contains("the batch has 22 runs"),
        "{}",
        stderr(&o)
    );
    // 3000 steps × 4 substeps per run at most (3 s of duration).
    let short = write(
        tmp.path(),
        "u.yaml",
        &SWEEP.replace("substeps: 4}", "substeps: 4, duration: 3 s}"),
    );
    let o = pedimpact(&["check", short.to_str().unwrap(), "--max-steps", "11999"]);
    assert!(
        stderr(&o).contains("= 12000 solver steps"),
        "{}",
        stderr(&o)
    );
    ok(&["check", short.to_str().unwrap(), "--max-steps", "12000"]);
}

#[test]
fn run_prints_the_runs_and_an_estimated_time_before_starting() {
    let tmp = tempfile::tempdir().unwrap();
    let f = write(tmp.path(), "s.yaml", SWEEP);
    let o = ok(&[
        "run",
        f.to_str().unwrap(),
        "--out",
        tmp.path().join("o").to_str().unwrap(),
        "--jobs",
        "2",
    ]);
    let err = stderr(&o);
    let first = err.lines().next().unwrap();
    assert!(
        first.starts_with(
            "11 run(s) to do, on 2 thread(s): at most 330000 steps; estimated at most "
        ) && first.contains("steps/s per thread (calibrated on `sweep__angle=10deg`)"),
        "{err}"
    );
}

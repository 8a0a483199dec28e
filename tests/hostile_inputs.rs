//! Hostile inputs: the regression case of every probe of issue 13 (the minimal files are in
//! `tests/data/hostile/`, README there), run through the real binary, and structure-aware property tests
//! of the scenario loader and the log reader with a bounded number of cases (`tools/fuzz` runs the same
//! generators for a given time).

use crate::fuzz_gen;

use proptest::prelude::*;
use std::path::{Path, PathBuf};
use std::process::{Command, Output, Stdio};
use std::time::{Duration, Instant};

fn data(name: &str) -> PathBuf {
    Path::new(env!("CARGO_MANIFEST_DIR"))
        .join("tests/data/hostile")
        .join(name)
}

fn pedimpact(args: &[&std::ffi::OsStr]) -> Output {
    Command::new(env!("CARGO_BIN_EXE_pedimpact"))
        .args(args)
        .stdin(Stdio::null())
        .output()
        .unwrap()
}

fn check_file(path: &Path) -> (i32, String, String) {
    let out = pedimpact(&["check".as_ref(), path.as_os_str()]);
    (
        out.status.code().unwrap_or(-1),
        String::from_utf8_lossy(&out.stdout).into_owned(),
        String::from_utf8_lossy(&out.stderr).into_owned(),
    )
}

fn check_text(dir: &Path, name: &str, text: &str) -> (i32, String, String) {
    let f = dir.join(name);
    std::fs::write(&f, text).unwrap();
    check_file(&f)
}

fn no_rust_terms(msg: &str) {
    for t in [
        "f64", "u32", "u64", "struct ", "enum ", "Peek", "i64", "usize",
    ] {
        assert!(!msg.contains(t), "a message in Rust terms ({t}): {msg}");
    }
}

#[test]
fn negative_perturb_limit_is_refused_not_a_panic() {
    let (code, _, err) = check_file(&data("A_panic_perturb_negative_limit.yaml"));
    assert_eq!(code, 2, "{err}");
    assert!(!err.contains("panicked"), "{err}");
    assert!(err.contains(".limit: expected a bound ≥ 0"), "{err}");
    assert!(
        err.contains("A_panic_perturb_negative_limit.yaml:"),
        "{err}"
    );
}

#[test]
fn utf8_bom_is_accepted() {
    let (code, out, err) = check_file(&data("A_utf8_bom_rejected.yaml"));
    assert_eq!(code, 0, "{err}");
    assert!(out.contains("1 run(s) in 1 file(s): ok"), "{out}");
}

#[test]
fn deep_nesting_is_refused_in_linear_time() {
    let t = Instant::now();
    let (code, _, err) = check_file(&data("A_quadratic_nesting_40k.yaml"));
    let took = t.elapsed();
    assert_eq!(code, 2, "{err}");
    assert!(err.contains("nest more than 32 levels"), "{err}");
    // The 40k-level file took 27.5 s before; refusing it reads the file once.
    assert!(took < Duration::from_secs(5), "{took:?}");
}

#[test]
fn huge_experiment_range_is_refused() {
    let (code, _, err) = check_file(&data("A_report_oom_experiment_range.yaml"));
    assert_eq!(code, 2, "{err}");
    assert!(
        err.contains("experiment: expected an experiment id E1…E10"),
        "{err}"
    );
}

#[test]
fn unbounded_expansions_are_refused_before_expanding() {
    for (file, count) in [
        ("A_unbounded_cartesian_1e12.yaml", "1000000000000 runs"),
        ("A_unbounded_perturb_1e9.yaml", "1000000000 runs"),
    ] {
        let t = Instant::now();
        let (code, _, err) = check_file(&data(file));
        assert_eq!(code, 2, "{file}: {err}");
        assert!(
            err.contains(count) && err.contains("at most 1000000"),
            "{err}"
        );
        assert!(
            t.elapsed() < Duration::from_secs(5),
            "{file}: {:?}",
            t.elapsed()
        );
    }
}

#[test]
fn sweep_numbers_with_exponents_infinity_and_steps_that_miss() {
    let dir = tempfile::tempdir().unwrap();
    let base = "pedestrian: {model: puck}\nlaunch: {speed: 30 mph}\nsweep:\n  launch.angle: ";
    let (code, out, err) = check_text(
        dir.path(),
        "exp.yaml",
        &format!("{base}{{from: 1e1 deg, to: 3e1 deg, step: 1e1 deg}}\n"),
    );
    assert_eq!(code, 0, "{err}");
    assert!(
        out.contains("exp__angle=10deg") && out.contains("exp__angle=30deg"),
        "{out}"
    );
    let (code, _, err) = check_text(
        dir.path(),
        "inf.yaml",
        &format!("{base}{{from: 0, to: .inf, step: 1}}\n"),
    );
    assert_eq!(code, 2, "{err}");
    assert!(err.contains("`to` must be a finite number"), "{err}");
    let (code, _, err) = check_text(
        dir.path(),
        "miss.yaml",
        &format!("{base}{{from: 0 deg, to: 50 deg, step: 20 deg}}\n"),
    );
    assert_eq!(code, 2, "{err}");
    assert!(
        err.contains("does not land on `to` = 50 deg")
            && err.contains("the values would be 0 deg, 20 deg, 40 deg"),
        "{err}"
    );
}

#[test]
fn type_errors_speak_the_users_terms() {
    let dir = tempfile::tempdir().unwrap();
    for (name, text, expect) in [
        (
            "plain-number.yaml",
            "pedestrian: {model: puck}\ncontact:\n  pedestrian_ground: {friction: 1.45 m}\n",
            "a plain number (this field has no unit)",
        ),
        (
            "not-a-mapping.yaml",
            "just a string\n",
            "a scenario: a mapping with at least `pedestrian",
        ),
        (
            "launch-not-a-mapping.yaml",
            "pedestrian: {model: puck}\nlaunch: fast\n",
            "a mapping of `field: value` pairs",
        ),
        (
            "whole-number.yaml",
            "pedestrian: {model: puck}\nintegrator: {substeps: -3}\n",
            "a whole number ≥ 0",
        ),
    ] {
        let (code, _, err) = check_text(dir.path(), name, text);
        assert_eq!(code, 2, "{name}: {err}");
        assert!(err.contains(expect), "{name}: {err}");
        no_rust_terms(&err);
    }
}

#[test]
fn crafted_log_is_an_error_not_an_abort() {
    let log = data("D_inspect_alloc_abort_1byte.mcap");
    let out = pedimpact(&["inspect".as_ref(), log.as_os_str()]);
    let err = String::from_utf8_lossy(&out.stderr);
    assert_eq!(out.status.code(), Some(2), "{err}");
    assert!(
        err.contains("corrupt MCAP") && err.contains("D_inspect_alloc_abort_1byte.mcap"),
        "{err}"
    );
    let out = pedimpact(&["diff".as_ref(), log.as_os_str(), log.as_os_str()]);
    assert_eq!(
        out.status.code(),
        Some(2),
        "{}",
        String::from_utf8_lossy(&out.stderr)
    );
}

#[test]
fn devices_and_fifos_are_refused_without_reading() {
    let dir = tempfile::tempdir().unwrap();
    let fifo = dir.path().join("fifo.mcap");
    assert!(Command::new("mkfifo")
        .arg(&fifo)
        .status()
        .unwrap()
        .success());
    for args in [
        vec!["inspect".into(), "/dev/zero".into()],
        vec!["inspect".into(), fifo.clone().into_os_string()],
        vec!["check".into(), "/dev/zero".into()],
        vec![
            "diff".into(),
            "/dev/zero".into(),
            data("D_inspect_alloc_abort_1byte.mcap").into_os_string(),
        ],
    ] {
        let t = Instant::now();
        let a: Vec<&std::ffi::OsStr> = args
            .iter()
            .map(|s: &std::ffi::OsString| s.as_os_str())
            .collect();
        let out = pedimpact(&a);
        let err = String::from_utf8_lossy(&out.stderr);
        assert_eq!(out.status.code(), Some(2), "{args:?}: {err}");
        assert!(err.contains("not a regular file"), "{args:?}: {err}");
        assert!(!err.contains("panicked"), "{args:?}: {err}");
        assert!(t.elapsed() < Duration::from_secs(5));
    }
}

proptest! {
    #![proptest_config(ProptestConfig { cases: 192, failure_persistence: None, ..ProptestConfig::default() })]

    /// Mutated shipped scenarios load or fail with a message in user terms; never a panic.
    #[test]
    fn mutated_scenarios_never_panic(index in 0usize..1000, seed in any::<u64>()) {
        let seeds = fuzz_gen::scenario_seeds();
        let (_, text) = &seeds[index % seeds.len()];
        let case = fuzz_gen::mutate_scenario(text, seed);
        let t = Instant::now();
        let r = fuzz_gen::check_scenario(&case);
        prop_assert!(r.is_ok(), "{:?}\n--- case ---\n{}", r, case);
        prop_assert!(t.elapsed() < Duration::from_secs(10), "took {:?}", t.elapsed());
    }
}

proptest! {
    #![proptest_config(ProptestConfig { cases: 96, failure_persistence: None, ..ProptestConfig::default() })]

    /// Mutated real logs (CRCs zeroed half the time) give an error naming the file; never a panic or abort.
    #[test]
    fn mutated_logs_never_panic(seed in any::<u64>()) {
        static LOG: std::sync::OnceLock<(tempfile::TempDir, Vec<u8>)> = std::sync::OnceLock::new();
        let (dir, log) = LOG.get_or_init(|| {
            let d = tempfile::tempdir().unwrap();
            let bytes = std::fs::read(fuzz_gen::real_log(d.path())).unwrap();
            (d, bytes)
        });
        let f = dir.path().join(format!("case-{seed}.mcap"));
        std::fs::write(&f, fuzz_gen::mutate_log(log, seed)).unwrap();
        let r = fuzz_gen::check_log(&f);
        std::fs::remove_file(&f).unwrap();
        prop_assert!(r.is_ok(), "{:?}", r);
    }
}

#[test]
fn nonsense_speeds_gravity_and_budgets_are_refused() {
    let dir = tempfile::tempdir().unwrap();
    let (code, _, err) = check_file(&data("A_silent_ok_1e308mph.yaml"));
    assert_eq!(code, 2, "{err}");
    assert!(
        err.contains("launch.speed: expected a speed in 0 … 150 m/s at the step dt = 0.001 s"),
        "{err}"
    );
    for (name, text, field) in [
        ("v.yaml", "pedestrian: {model: puck}\nlaunch: {speed: 1e9 mph}\n", "launch.speed"),
        ("g.yaml", "pedestrian: {model: puck}\nintegrator: {gravity: 1e12 g}\n", "integrator.gravity"),
        (
            "car.yaml",
            "pedestrian: {model: dummy}\nvehicle: {preset: generic-sedan, speed: 400 mph}\n",
            "vehicle.speed",
        ),
        ("mu.yaml", "pedestrian: {model: puck}\ncontact:\n  pedestrian_ground: {friction: -0.1}\n", "contact.pedestrian_ground.friction"),
        ("e.yaml", "pedestrian: {model: puck}\ncontact:\n  pedestrian_ground: {friction: 0.5, restitution: 1.5}\n", "contact.pedestrian_ground.restitution"),
        ("pgs.yaml", "pedestrian: {model: puck}\nintegrator: {pgs_iterations: 0}\n", "pgs_iterations"),
    ] {
        let (code, _, err) = check_text(dir.path(), name, text);
        assert_eq!(code, 2, "{name}: {err}");
        assert!(err.contains(field) && err.contains(&format!("{name}:")), "{name}: {err}");
        no_rust_terms(&err);
    }
    // The step, substep and duration values that made `run` never end are outside their physical ranges
    // (the step-count budget of issue 14 bounds what remains inside them).
    for (file, field) in [
        (
            "A_hang_dt_1e-12.yaml",
            "integrator.dt: expected a value in 1e-6 s … 0.01 s",
        ),
        (
            "A_hang_substeps_1e9.yaml",
            "integrator.substeps: expected a value in 1 … 1000",
        ),
        (
            "A_hang_duration_1e9.yaml",
            "integrator.duration: expected a value in 1e-6 s … 3600 s",
        ),
    ] {
        let (code, _, err) = check_file(&data(file));
        assert_eq!(code, 2, "{file}: {err}");
        assert!(err.contains(field), "{file}: {err}");
    }
}

#[test]
fn implausible_values_warn_naming_the_field_and_go_on() {
    let dir = tempfile::tempdir().unwrap();
    let (code, out, err) = check_text(
        dir.path(),
        "fast.yaml",
        "pedestrian: {model: puck}\nlaunch: {speed: 250 mph}\n",
    );
    assert_eq!(code, 0, "{err}");
    assert!(out.contains("1 run(s) in 1 file(s): ok"), "{out}");
    assert!(
        err.contains("warning: ")
            && err.contains("fast.yaml: launch.speed = 250.0 mph is above 100 mph"),
        "{err}"
    );
    let (code, _, err) = check_text(
        dir.path(),
        "child.yaml",
        "pedestrian: {model: dummy, height: 1.2 m, mass: 25 kg}\n",
    );
    assert_eq!(code, 0, "{err}");
    assert!(
        err.contains(
            "child.yaml: pedestrian.height = 1.2 m is outside the plausible 1.5 m … 2.1 m"
        ),
        "{err}"
    );
    assert!(err.contains("an adult scaled down, not a child"), "{err}");
    let (_, _, err) = check_text(
        dir.path(),
        "ok.yaml",
        "pedestrian: {model: puck}\nlaunch: {speed: 30 mph}\n",
    );
    assert!(!err.contains("warning"), "a plausible file warns: {err}");
}

#[test]
fn a_run_sinking_into_the_ground_is_unstable_not_rest() {
    // Allowed values, but a drop from 100 m under 10 g at a 10 ms step reaches the ground at 140 m/s, 1.4 m
    // per step: the puck is driven 0.44 m into the ground at its first contact.
    let dir = tempfile::tempdir().unwrap();
    let f = dir.path().join("sink.yaml");
    std::fs::write(
        &f,
        "pedestrian: {model: puck, position: {z: 100 m}}\nintegrator: {gravity: 10 g, dt: 10 ms, duration: 10 s}\n",
    )
    .unwrap();
    let runs = pedimpact::batch::expand(&[f]).unwrap();
    let opts = pedimpact::batch::BatchOptions {
        out_dir: dir.path().to_owned(),
        jobs: 1,
        logs: false,
        progress: false,
    };
    let r = pedimpact::batch::run_all(&runs, &opts).unwrap();
    assert_eq!(r[0].status, "unstable", "{} {}", r[0].status, r[0].detail);
    assert!(
        r[0].detail.contains("interpenetrate by") && r[0].detail.contains("0.1 m bound"),
        "{}",
        r[0].detail
    );
}

#[test]
fn broken_pipe_is_quiet() {
    use std::io::Read;
    let scenarios = Path::new(env!("CARGO_MANIFEST_DIR")).join("scenarios");
    // `check scenarios/ | head -c 10`: the reader closes after 10 bytes of about 200 KB of output.
    let mut child = Command::new(env!("CARGO_BIN_EXE_pedimpact"))
        .arg("check")
        .arg(&scenarios)
        .stdout(Stdio::piped())
        .stderr(Stdio::piped())
        .spawn()
        .unwrap();
    let mut stdout = child.stdout.take().unwrap();
    let mut first = [0u8; 10];
    stdout.read_exact(&mut first).unwrap();
    drop(stdout);
    let out = child.wait_with_output().unwrap();
    let err = String::from_utf8_lossy(&out.stderr);
    assert!(
        matches!(out.status.code(), Some(0) | Some(141)) || out.status.code().is_none(),
        "{:?} {err}",
        out.status
    );
    assert!(
        !err.contains("panicked") && !err.contains("Broken pipe"),
        "{err}"
    );
}

/// A pipe whose reader is already closed: every write to it fails with EPIPE (what `| head -c1` does once
/// `head` has its byte, without the race).
fn broken_pipe() -> Stdio {
    use std::os::fd::FromRawFd;
    let mut fds = [0i32; 2];
    // SAFETY: a valid two-int array for pipe(2); both ends are owned below (the reader is closed at once).
    assert_eq!(unsafe { libc::pipe(fds.as_mut_ptr()) }, 0);
    drop(unsafe { std::os::fd::OwnedFd::from_raw_fd(fds[0]) });
    Stdio::from(unsafe { std::os::fd::OwnedFd::from_raw_fd(fds[1]) })
}

/// `pedimpact ARGS` with stderr a broken pipe (`check bad.yaml 2>&1 | head -c1`). Returns the exit status
/// and stdout.
fn with_broken_stderr(args: &[&std::ffi::OsStr]) -> (Option<i32>, String) {
    let out = Command::new(env!("CARGO_BIN_EXE_pedimpact"))
        .args(args)
        .stdin(Stdio::null())
        .stdout(Stdio::piped())
        .stderr(broken_pipe())
        .output()
        .unwrap();
    (
        out.status.code(),
        String::from_utf8_lossy(&out.stdout).into_owned(),
    )
}

/// `pedimpact ARGS` with stdout a broken pipe (`diff A B | head`). Returns the exit status and stderr.
fn with_broken_stdout(args: &[&std::ffi::OsStr]) -> (Option<i32>, String) {
    let out = Command::new(env!("CARGO_BIN_EXE_pedimpact"))
        .args(args)
        .stdin(Stdio::null())
        .stdout(broken_pipe())
        .stderr(Stdio::piped())
        .output()
        .unwrap();
    (
        out.status.code(),
        String::from_utf8_lossy(&out.stderr).into_owned(),
    )
}

#[test]
fn broken_pipe_on_stderr_keeps_the_exit_status() {
    let dir = tempfile::tempdir().unwrap();
    let bad = dir.path().join("bad.yaml");
    std::fs::write(&bad, "pedestrian: {model: puck}\nintegrator: {dt: -1 s}\n").unwrap();
    // Before: `eprintln!` panicked on the broken pipe, exit 101 (the panic message was lost too).
    let (code, _) = with_broken_stderr(&["check".as_ref(), bad.as_os_str()]);
    assert_eq!(code, Some(2), "a bad file with stderr gone still exits 2");
    // A warning (on stderr) and the ok line (on stdout).
    let warn = dir.path().join("warn.yaml");
    std::fs::write(
        &warn,
        "pedestrian: {model: puck}\nlaunch: {speed: 250 mph}\n",
    )
    .unwrap();
    let (code, out) = with_broken_stderr(&["check".as_ref(), warn.as_os_str()]);
    assert_eq!(code, Some(0));
    assert!(out.contains("1 run(s) in 1 file(s): ok"), "{out}");
    // A real run: its plan and closing lines go to stderr; the run is done and its log written.
    let run = dir.path().join("short.yaml");
    std::fs::write(
        &run,
        "name: short\npedestrian: {model: puck}\nlaunch: {speed: 5 m/s, angle: 30 deg}\nintegrator: {duration: 0.2 s}\n",
    )
    .unwrap();
    let outdir = dir.path().join("out");
    let (code, _) = with_broken_stderr(&[
        "run".as_ref(),
        run.as_os_str(),
        "-o".as_ref(),
        outdir.as_os_str(),
        "--jobs".as_ref(),
        "1".as_ref(),
    ]);
    assert_eq!(code, Some(0));
    assert!(outdir.join("short.mcap").is_file());
    assert!(outdir.join("summary.json").is_file());
}

#[test]
fn broken_pipe_on_stdout_of_diff_and_report_is_quiet() {
    let dir = tempfile::tempdir().unwrap();
    let f = dir.path().join("two.yaml");
    std::fs::write(
        &f,
        "name: two\nexperiment: E8\npedestrian: {model: puck}\nlaunch: {speed: 5 m/s, angle: 30 deg}\nintegrator: {duration: 0.3 s}\nsweep:\n  launch.speed: [5 m/s, 6 m/s]\n",
    )
    .unwrap();
    let out = dir.path().join("out");
    let o = pedimpact(&[
        "run".as_ref(),
        f.as_os_str(),
        "-o".as_ref(),
        out.as_os_str(),
        "--jobs".as_ref(),
        "1".as_ref(),
    ]);
    assert_eq!(
        o.status.code(),
        Some(0),
        "{}",
        String::from_utf8_lossy(&o.stderr)
    );
    let a = out.join("two__speed=5mps.mcap");
    let b = out.join("two__speed=6mps.mcap");
    assert!(a.is_file() && b.is_file());
    // `diff A B | head`: the logs differ (exit 1 when written out); a closed reader changes nothing else.
    for (args, normal) in [
        (vec!["diff".as_ref(), a.as_os_str(), b.as_os_str()], 1),
        (vec!["report".as_ref(), out.as_os_str()], 0),
        (vec!["inspect".as_ref(), a.as_os_str()], 0),
    ] {
        let (code, err) = with_broken_stdout(&args);
        assert!(
            code == Some(normal) || code == Some(0) || code == Some(141),
            "{args:?}: {code:?} {err}"
        );
        assert!(
            !err.contains("panicked") && !err.contains("Broken pipe"),
            "{args:?}: {err}"
        );
    }
}

/// A puck file whose sweep (3 values) and ensemble (`members`) make 3 × members runs.
fn ensemble_text(members: u32) -> String {
    format!(
        "pedestrian: {{model: puck}}\nlaunch: {{speed: 10 mph, angle: 20 deg}}\nperturb:\n  members: {members}\n  fields:\n    launch.speed: {{distribution: uniform, half_width: 0.5 mph}}\nsweep:\n  launch.angle: [10 deg, 20 deg, 30 deg]\n"
    )
}

#[test]
fn the_loaders_run_bound_is_max_runs() {
    use pedimpact::batch::limits::DEFAULT_MAX_RUNS;
    let path = Path::new("big.yaml");
    // The default is the batch's --max-runs default (one limit): one run more is refused before expanding.
    let over = DEFAULT_MAX_RUNS / 3 + 1;
    let e = pedimpact::scenario::load_str(path, &ensemble_text(over as u32))
        .unwrap_err()
        .to_string();
    assert!(
        e.contains(&format!("expand to {} runs", 3 * over))
            && e.contains(&format!("at most {DEFAULT_MAX_RUNS} runs"))
            && e.contains("--max-runs"),
        "{e}"
    );
    // Given another bound, the loader follows it (both ways).
    let text = ensemble_text(500);
    let e = pedimpact::scenario::load_str_limited(path, &text, 1000)
        .unwrap_err()
        .to_string();
    assert!(e.contains("expand to 1500 runs; at most 1000 runs"), "{e}");
    assert_eq!(
        pedimpact::scenario::load_str_limited(path, &text, 1500)
            .unwrap()
            .len(),
        1500
    );
    // And so does the batch's expansion with its limits.
    let dir = tempfile::tempdir().unwrap();
    let f = dir.path().join("e.yaml");
    std::fs::write(&f, &text).unwrap();
    let mut limits = pedimpact::batch::limits::Limits::default();
    limits.max_runs = 1499;
    assert!(pedimpact::batch::limits::expand_limited(&[f.clone()], &limits).is_err());
    limits.max_runs = 1500;
    assert_eq!(
        pedimpact::batch::limits::expand_limited(&[f], &limits)
            .unwrap()
            .len(),
        1500
    );
}

/// The runs of a sweep or an ensemble are read from the expanded document (not printed and re-parsed):
/// every run of every shipped scenario is what its own text loads to.
#[test]
fn expanded_runs_are_what_their_own_text_loads_to() {
    let root = Path::new(env!("CARGO_MANIFEST_DIR"));
    let mut checked = 0;
    for dir in ["scenarios/paper", "scenarios/examples"] {
        for e in std::fs::read_dir(root.join(dir)).unwrap() {
            let p = e.unwrap().path();
            let runs = pedimpact::scenario::load(&p).unwrap();
            for r in runs.iter().take(40) {
                let mut doc = serde_json::to_value(&r.scenario).unwrap();
                let m = doc.as_object_mut().unwrap();
                m.remove("sweep");
                m.remove("perturb");
                let text = serde_yaml::to_string(&doc).unwrap();
                let again = pedimpact::scenario::load_str(&p, &text).unwrap();
                assert_eq!(again.len(), 1);
                let mut want = serde_json::to_value(&again[0].scenario).unwrap();
                want.as_object_mut().unwrap().remove("perturb");
                let mut got = serde_json::to_value(&r.scenario).unwrap();
                got.as_object_mut().unwrap().remove("perturb");
                assert_eq!(got, want, "{}: run {}", p.display(), r.run_id);
                checked += 1;
            }
        }
    }
    assert!(checked > 100, "{checked}");
}

#[test]
fn vehicle_profile_fields_have_physical_ranges() {
    let dir = tempfile::tempdir().unwrap();
    let with = |fields: &str| {
        format!("pedestrian: {{model: puck}}\nvehicle: {{preset: generic-sedan, speed: 30 mph, {fields}}}\n")
    };
    // Hard: values no road vehicle has (each passes the shape checks of the profile).
    for (fields, field, range) in [
        (
            "front: {roof_height: 6 m, windshield_angle: 90 deg, rear_window_angle: 90 deg}",
            "vehicle.front.roof_height",
            "0.1 m … 5 m",
        ),
        (
            "suspension: {pitch_frequency: 1000 Hz}",
            "vehicle.suspension.pitch_frequency",
            "0.05 Hz … 50 Hz",
        ),
        (
            "body: {pitch_inertia: 1e9 kg*m^2}",
            "vehicle.body.pitch_inertia",
            "1 kg*m^2 … 1e7 kg*m^2",
        ),
        (
            "body: {com_height: 20 m}",
            "vehicle.body.com_height",
            "0.05 m … 5 m",
        ),
        (
            "front: {edge_radius: 0.0001 m}",
            "vehicle.front.edge_radius",
            "0.001 m … 0.5 m",
        ),
    ] {
        let (code, _, err) = check_text(dir.path(), "hard.yaml", &with(fields));
        assert_eq!(code, 2, "{fields}: {err}");
        assert!(
            err.contains(&format!("{field}: expected a value in {range}")),
            "{fields}: {err}"
        );
        assert!(!err.contains("panicked"), "{err}");
    }
    // Soft: unusual but buildable; a warning names the field and the run goes on.
    for (fields, field) in [
        (
            "front: {hood_angle: 25 deg, windshield_angle: 40 deg}",
            "vehicle.front.hood_angle",
        ),
        (
            "suspension: {ride_height: 0.05 m}",
            "vehicle.suspension.ride_height",
        ),
        (
            "body: {roll_inertia: 5000 kg*m^2}",
            "vehicle.body.roll_inertia",
        ),
    ] {
        let (code, out, err) = check_text(dir.path(), "soft.yaml", &with(fields));
        assert_eq!(code, 0, "{fields}: {err}");
        assert!(out.contains("ok"), "{out}");
        assert!(
            err.contains(&format!("warning: ")) && err.contains(&format!("soft.yaml: {field} = ")),
            "{fields}: {err}"
        );
    }
    // Every preset is inside every plausible range (no warning for the shipped vehicles).
    for preset in [
        "crown-victoria-2005",
        "generic-sedan",
        "generic-suv",
        "generic-van",
    ] {
        let runs = pedimpact::scenario::load_str(
            Path::new("p.yaml"),
            &format!("pedestrian: {{model: puck}}\nvehicle: {{preset: {preset}, speed: 30 mph}}\n"),
        )
        .unwrap();
        let w = pedimpact::scenario::warnings(&runs[0].scenario);
        assert!(w.is_empty(), "{preset}: {w:?}");
    }
}

#[test]
fn devices_as_measured_file_summary_or_its_scenario_are_refused() {
    let dir = tempfile::tempdir().unwrap();
    let f = dir.path().join("nolog.yaml");
    std::fs::write(
        &f,
        "name: nolog\nexperiment: E8\npedestrian: {model: puck}\nlaunch: {speed: 5 m/s, angle: 30 deg}\nintegrator: {duration: 0.3 s}\nsweep:\n  launch.speed: [5 m/s, 6 m/s]\n",
    )
    .unwrap();
    let out = dir.path().join("out");
    let o = pedimpact(&[
        "run".as_ref(),
        f.as_os_str(),
        "-o".as_ref(),
        out.as_os_str(),
        "--no-logs".as_ref(),
        "--jobs".as_ref(),
        "1".as_ref(),
    ]);
    assert_eq!(
        o.status.code(),
        Some(0),
        "{}",
        String::from_utf8_lossy(&o.stderr)
    );
    // `report --measured /dev/zero`: refused before a byte is read (it took 2 GB before).
    let t = Instant::now();
    let o = pedimpact(&[
        "report".as_ref(),
        out.as_os_str(),
        "--measured".as_ref(),
        "/dev/zero".as_ref(),
    ]);
    let err = String::from_utf8_lossy(&o.stderr);
    assert_eq!(o.status.code(), Some(2), "{err}");
    assert!(
        err.contains("/dev/zero") && err.contains("not a regular file"),
        "{err}"
    );
    assert!(t.elapsed() < Duration::from_secs(10));
    // The scenario path inside summary.json is /dev/zero (a batch run with --no-logs is re-read from its
    // scenario files): the report goes on without it, it does not read the device.
    let summary = out.join("summary.json");
    let text = std::fs::read_to_string(&summary).unwrap();
    let planted = text.replace(&f.display().to_string(), "/dev/zero");
    assert_ne!(planted, text, "summary.json names its scenario file");
    std::fs::write(&summary, planted).unwrap();
    let t = Instant::now();
    let o = pedimpact(&["report".as_ref(), out.as_os_str()]);
    let err = String::from_utf8_lossy(&o.stderr);
    assert!(
        matches!(o.status.code(), Some(0..=2)),
        "{:?} {err}",
        o.status
    );
    assert!(!err.contains("panicked"), "{err}");
    assert!(t.elapsed() < Duration::from_secs(20), "{:?}", t.elapsed());
    // summary.json itself a link to /dev/zero: refused as not a regular file.
    std::fs::remove_file(&summary).unwrap();
    std::os::unix::fs::symlink("/dev/zero", &summary).unwrap();
    let o = pedimpact(&["report".as_ref(), out.as_os_str()]);
    let err = String::from_utf8_lossy(&o.stderr);
    assert_eq!(o.status.code(), Some(2), "{err}");
    assert!(err.contains("not a regular file"), "{err}");
}

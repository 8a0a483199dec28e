//! Hostile inputs, turn 3 (issue 24): the regression case of every finding N1–N17 and of the minor list,
//! each run through the real binary on its reproducer from `tests/data/hostile/turn3/` (README there; the
//! shell reproducers are run as written, `PED=… E8=… sh SCRIPT` in an empty temporary folder, and what
//! they leave is checked). Every test here failed on c69f579. Also the batch-folder property test (item
//! 5): mutations of `.pedimpact/` and of the logs between an interruption and `--resume`, a bounded number
//! of cases (`tools/fuzz batch MINUTES` runs the same generator for a given time).

use crate::fuzz_gen;

use proptest::prelude::*;
use std::path::{Path, PathBuf};
use std::process::{Command, Output, Stdio};
use std::time::{Duration, Instant};

fn data(name: &str) -> PathBuf {
    Path::new(env!("CARGO_MANIFEST_DIR"))
        .join("tests/data/hostile/turn3")
        .join(name)
}

fn e8() -> PathBuf {
    Path::new(env!("CARGO_MANIFEST_DIR")).join("scenarios/paper/e8-launch-speed-puck.yaml")
}

const BIN: &str = env!("CARGO_BIN_EXE_pedimpact");

/// The E8 log every script names.
const L30: &str = "e8-speed-puck__speed=30mph.mcap";

fn ped(dir: &Path, args: &[&str]) -> Output {
    Command::new(BIN)
        .args(args)
        .current_dir(dir)
        .stdin(Stdio::null())
        .output()
        .unwrap()
}

fn text(b: &[u8]) -> String {
    String::from_utf8_lossy(b).into_owned()
}

/// Runs a reproducer script in `dir` as its README says; returns (stdout, stderr).
fn script(dir: &Path, name: &str) -> (String, String) {
    let o = Command::new("sh")
        .arg(data(name))
        .current_dir(dir)
        .env("PED", BIN)
        .env("E8", e8())
        .stdin(Stdio::null())
        .output()
        .unwrap();
    (text(&o.stdout), text(&o.stderr))
}

/// `rc=N` values a script printed, in order.
fn rcs(out: &str) -> Vec<i32> {
    out.lines()
        .filter_map(|l| l.strip_prefix("rc=").and_then(|n| n.trim().parse().ok()))
        .collect()
}

/// The E8 batch (5 puck runs) in `dir/o`.
fn e8_batch(dir: &Path, extra: &[&str]) -> PathBuf {
    let e8 = e8();
    let mut args = vec!["run", e8.to_str().unwrap(), "--out", "o", "-j2", "-q"];
    args.extend_from_slice(extra);
    let o = ped(dir, &args);
    assert_eq!(o.status.code(), Some(0), "{}", text(&o.stderr));
    dir.join("o")
}

fn inspect_ok(log: &Path) -> bool {
    Command::new(BIN)
        .arg("inspect")
        .arg(log)
        .stdout(Stdio::null())
        .stderr(Stdio::null())
        .status()
        .unwrap()
        .success()
}

// ---- data loss and escapes ----

#[test]
fn n9_render_never_overwrites_its_log_and_the_gif_is_a_gif() {
    let d = tempfile::tempdir().unwrap();
    let (out, _) = script(d.path(), "N9_render_gif_overwrites_log.sh");
    // The render is refused (2); the log still reads (0).
    assert_eq!(rcs(&out), vec![2, 0], "{out}");
    let log = d.path().join("o").join(L30);
    assert!(inspect_ok(&log));
    let summary = std::fs::read(d.path().join("o/summary.json")).unwrap();
    for (args, expect) in [
        (vec!["--gif", "o/summary.json"], "ending in .gif"),
        (vec!["--gif", "s.png"], "ending in .gif"),
    ] {
        let mut a = vec![
            "render",
            "o/e8-speed-puck__speed=30mph.mcap",
            "--out",
            "s.png",
        ];
        a.extend(args);
        let o = ped(d.path(), &a);
        assert_eq!(o.status.code(), Some(2), "{a:?}");
        assert!(text(&o.stderr).contains(expect), "{}", text(&o.stderr));
    }
    let o = ped(
        d.path(),
        &["render", &format!("o/{L30}"), "--out", &format!("o/{L30}")],
    );
    assert_eq!(o.status.code(), Some(2));
    assert!(text(&o.stderr).contains("is the log being drawn"));
    assert!(inspect_ok(&log));
    assert_eq!(
        std::fs::read(d.path().join("o/summary.json")).unwrap(),
        summary
    );
}

#[test]
fn n12_resume_without_logs_never_deletes_the_logs() {
    let d = tempfile::tempdir().unwrap();
    let (_, err) = script(d.path(), "N12_resume_nologs_deletes_logs.sh");
    assert!(
        err.contains("holds a batch written with logs") && err.contains("would delete them"),
        "{err}"
    );
    let o = d.path().join("o");
    let logs: Vec<_> = std::fs::read_dir(&o)
        .unwrap()
        .flatten()
        .filter(|e| e.path().extension().is_some_and(|x| x == "mcap"))
        .collect();
    assert_eq!(logs.len(), 5, "the 5 logs are still there");
    for l in logs {
        assert!(inspect_ok(&l.path()));
    }
    // The refusal is a bad-input exit, before anything is touched.
    let e8 = e8();
    let r = ped(
        d.path(),
        &[
            "run",
            e8.to_str().unwrap(),
            "--out",
            "o",
            "--resume",
            "--no-logs",
            "-q",
        ],
    );
    assert_eq!(r.status.code(), Some(2));
}

#[test]
fn n17_clean_deletes_only_what_the_batch_wrote() {
    let d = tempfile::tempdir().unwrap();
    let (_, err) = script(d.path(), "N17_clean_deletes_foreign_files.sh");
    let o = d.path().join("o");
    assert!(o.join("my-own-log.mcap").is_file(), "{err}");
    assert_eq!(
        std::fs::read_to_string(o.join("report/my-notes.md")).unwrap(),
        "mine\n"
    );
    assert!(
        err.contains("--clean left 2 file(s) no batch wrote"),
        "{err}"
    );
    assert!(o.join(L30).is_file() && o.join("summary.json").is_file());
    // A report's own files are listed, and --clean removes exactly those.
    let r = ped(d.path(), &["report", "o", "-q"]);
    assert_eq!(r.status.code(), Some(0), "{}", text(&r.stderr));
    assert!(o.join("report/report.md").is_file());
    let e8 = e8();
    let r = ped(
        d.path(),
        &["run", e8.to_str().unwrap(), "--out", "o", "-q", "--clean"],
    );
    assert_eq!(r.status.code(), Some(0), "{}", text(&r.stderr));
    let mut left: Vec<String> = std::fs::read_dir(o.join("report"))
        .unwrap()
        .flatten()
        .map(|e| e.file_name().to_string_lossy().into_owned())
        .collect();
    left.sort();
    assert_eq!(left, vec!["my-notes.md"]);
    assert!(o.join("my-own-log.mcap").is_file());
}

#[test]
fn n11_a_failed_write_to_stdout_exits_74() {
    let d = tempfile::tempdir().unwrap();
    let (out, err) = script(d.path(), "N11_stdout_enospc_exit0.sh");
    assert_eq!(rcs(&out), vec![74, 74, 74], "{out}\n{err}");
    assert!(err.contains("No space left on device"), "{err}");
}

#[test]
fn n2_report_never_writes_through_a_link() {
    let d = tempfile::tempdir().unwrap();
    let (_, err) = script(d.path(), "N2_report_follows_planted_links.sh");
    assert_eq!(
        std::fs::read_to_string(d.path().join("victim.txt")).unwrap(),
        "VICTIM\n",
        "{err}"
    );
    let report = d.path().join("o/report");
    let md = std::fs::symlink_metadata(report.join("report.md")).unwrap();
    assert!(md.is_file(), "the planted link is replaced by the report");
    // A planted link at every other name the report writes.
    std::fs::write(d.path().join("victim2.txt"), "VICTIM2\n").unwrap();
    for name in [
        "e8-speed-puck_table2.csv",
        "e8-speed-puck_fig10_speed_vs_travel.png",
        "e8-speed-puck_fig10_speed_vs_travel.svg",
    ] {
        let p = report.join(name);
        let _ = std::fs::remove_file(&p);
        std::os::unix::fs::symlink("../../victim2.txt", &p).unwrap();
    }
    let r = ped(d.path(), &["report", "o", "-q"]);
    assert_eq!(r.status.code(), Some(0), "{}", text(&r.stderr));
    assert_eq!(
        std::fs::read_to_string(d.path().join("victim2.txt")).unwrap(),
        "VICTIM2\n"
    );
    // `o/report` itself a link to a folder elsewhere: refused, nothing written there.
    std::fs::remove_dir_all(&report).unwrap();
    std::fs::create_dir(d.path().join("elsewhere")).unwrap();
    std::os::unix::fs::symlink("../elsewhere", &report).unwrap();
    let r = ped(d.path(), &["report", "o", "-q"]);
    assert_eq!(r.status.code(), Some(2));
    assert!(
        text(&r.stderr).contains("is a symbolic link"),
        "{}",
        text(&r.stderr)
    );
    assert_eq!(
        std::fs::read_dir(d.path().join("elsewhere"))
            .unwrap()
            .count(),
        0
    );
}

#[test]
fn n4_resume_and_merge_never_keep_a_log_whose_crc_fails() {
    let d = tempfile::tempdir().unwrap();
    let (out, err) = script(d.path(), "N4_resume_keeps_crc_corrupt_log.sh");
    assert!(
        err.contains("(4 kept from before)"),
        "the flipped run is rerun: {err}"
    );
    assert_eq!(rcs(&out), vec![0], "the log reads after the resume: {out}");
    // merge: a byte flipped in a log of one shard is refused.
    let e8 = e8();
    for k in ["1/2", "2/2"] {
        let dir = format!("s{}", &k[..1]);
        let r = ped(
            d.path(),
            &[
                "run",
                e8.to_str().unwrap(),
                "--out",
                &dir,
                "-q",
                "--shard",
                k,
            ],
        );
        assert_eq!(r.status.code(), Some(0), "{}", text(&r.stderr));
    }
    let victim = d.path().join("s1/e8-speed-puck__speed=10mph.mcap");
    let mut b = std::fs::read(&victim).unwrap();
    let mid = b.len() / 2;
    b[mid] ^= 0x40;
    std::fs::write(&victim, b).unwrap();
    let r = ped(d.path(), &["merge", "s1", "s2", "--out", "m"]);
    assert_eq!(r.status.code(), Some(2), "{}", text(&r.stderr));
    assert!(text(&r.stderr).contains("CRC"), "{}", text(&r.stderr));
    assert!(!d.path().join("m/e8-speed-puck__speed=10mph.mcap").exists());
}

#[test]
fn n5_a_kept_run_is_what_its_log_holds_not_what_the_journal_says() {
    let d = tempfile::tempdir().unwrap();
    let (out, err) = script(d.path(), "N5_resume_trusts_journal_metrics.sh");
    assert!(
        err.contains("(4 kept from before)"),
        "the edited run is rerun: {err}"
    );
    assert!(
        out.contains("\"total_travel_m\": 2.2256"),
        "the log's value: {out}"
    );
    let summary = std::fs::read_to_string(d.path().join("o/summary.json")).unwrap();
    assert!(!summary.contains("999.0"), "the edited value is gone");
    assert!(
        out.contains("10.0,7.30"),
        "the 10 mph row is the log's: {out}"
    );
    // A second line for a run in the journal: the run is rerun, not taken twice.
    let j = d.path().join("o/.pedimpact/journal.jsonl");
    let t = std::fs::read_to_string(&j).unwrap();
    let first = t.lines().next().unwrap().to_string();
    std::fs::write(&j, format!("{t}{first}\n")).unwrap();
    let e8 = e8();
    let r = ped(
        d.path(),
        &["run", e8.to_str().unwrap(), "--out", "o", "--resume"],
    );
    assert_eq!(r.status.code(), Some(0));
    assert!(
        text(&r.stderr).contains("(4 kept from before)"),
        "{}",
        text(&r.stderr)
    );
    // merge checks the journal against the logs too: an edited metric in a shard is refused.
    for k in ["1/2", "2/2"] {
        let dir = format!("s{}", &k[..1]);
        let r = ped(
            d.path(),
            &[
                "run",
                e8.to_str().unwrap(),
                "--out",
                &dir,
                "-q",
                "--shard",
                k,
            ],
        );
        assert_eq!(r.status.code(), Some(0));
    }
    let j = d.path().join("s1/.pedimpact/journal.jsonl");
    let t = std::fs::read_to_string(&j).unwrap();
    let edited = regex_free_replace_metric(&t, "total_travel_m", "999.0");
    assert_ne!(edited, t);
    std::fs::write(&j, edited).unwrap();
    let r = ped(d.path(), &["merge", "s1", "s2", "--out", "m"]);
    assert_eq!(r.status.code(), Some(2), "{}", text(&r.stderr));
    assert!(
        text(&r.stderr).contains("metrics are not the log's"),
        "{}",
        text(&r.stderr)
    );
}

/// The journal text with the first value of metric `name` replaced.
fn regex_free_replace_metric(t: &str, name: &str, value: &str) -> String {
    let key = format!("{{\"name\":\"{name}\",\"value\":\"");
    let Some(i) = t.find(&key) else {
        return t.to_string();
    };
    let start = i + key.len();
    let end = start + t[start..].find('"').unwrap();
    format!("{}{value}{}", &t[..start], &t[end..])
}

#[test]
fn n6_a_fifo_journal_is_refused_without_blocking() {
    let d = tempfile::tempdir().unwrap();
    let t = Instant::now();
    let (out, err) = script(d.path(), "N6_fifo_journal_hang.sh");
    assert_eq!(rcs(&out), vec![2, 2], "{out}\n{err}");
    assert!(err.contains("not a regular file (a named pipe)"), "{err}");
    assert!(t.elapsed() < Duration::from_secs(15), "{:?}", t.elapsed());
}

#[test]
fn n7_a_journal_linked_to_dev_zero_is_refused_before_reading() {
    // The script's steps (it measures with /usr/bin/time, which a clean machine may not have).
    let script = std::fs::read_to_string(data("N7_journal_symlink_devzero.sh")).unwrap();
    assert!(script.contains("ln -s /dev/zero o/.pedimpact/journal.jsonl"));
    let d = tempfile::tempdir().unwrap();
    std::fs::create_dir_all(d.path().join("o/.pedimpact")).unwrap();
    std::os::unix::fs::symlink("/dev/zero", d.path().join("o/.pedimpact/journal.jsonl")).unwrap();
    let t = Instant::now();
    let e8 = e8();
    let r = ped(
        d.path(),
        &["run", e8.to_str().unwrap(), "--out", "o", "-j2", "-q"],
    );
    assert_eq!(r.status.code(), Some(2));
    assert!(
        text(&r.stderr).contains("is a symbolic link"),
        "{}",
        text(&r.stderr)
    );
    assert!(t.elapsed() < Duration::from_secs(5));
    // A regular journal larger than the bound of a line: refused by line, not read whole.
    std::fs::remove_file(d.path().join("o/.pedimpact/journal.jsonl")).unwrap();
    let f = std::fs::File::create(d.path().join("o/.pedimpact/journal.jsonl")).unwrap();
    f.set_len(64 << 20).unwrap();
    let r = ped(
        d.path(),
        &[
            "run",
            e8.to_str().unwrap(),
            "--out",
            "o",
            "-j2",
            "-q",
            "--resume",
        ],
    );
    assert_eq!(r.status.code(), Some(2));
    assert!(
        text(&r.stderr).contains("longer than"),
        "{}",
        text(&r.stderr)
    );
}

// ---- caps and hangs ----

#[test]
fn n10_estimate_applies_the_step_cap_at_the_priors_worst_corner() {
    let d = tempfile::tempdir().unwrap();
    let case = data("N10_estimate_bypasses_step_limit.yaml");
    let t = Instant::now();
    let r = ped(d.path(), &["check", case.to_str().unwrap()]);
    assert_eq!(r.status.code(), Some(2), "{}", text(&r.stdout));
    let err = text(&r.stderr);
    assert!(
        err.contains("N10_estimate_bypasses_step_limit.yaml:8:")
            && err.contains("worst corner (integrator.dt = 0.000001 s)")
            && err.contains("3.000e8 solver steps"),
        "{err}"
    );
    let r = ped(
        d.path(),
        &["estimate", case.to_str().unwrap(), "--out", "e"],
    );
    assert_eq!(r.status.code(), Some(2));
    assert!(text(&r.stderr).contains("worst corner"));
    assert!(
        !d.path().join("e/runs").exists(),
        "refused before any forward run"
    );
    assert!(t.elapsed() < Duration::from_secs(10));
}

#[test]
fn n1_check_of_a_million_runs_holds_one_at_a_time_and_says_how_far_it_is() {
    // Under a 2 GB address-space limit (c69f579 expanded all 10^6 runs first and aborted at 3.8 GB), the
    // first 20 000 runs are printed, and the plan is said on stderr first; then the check is stopped.
    use std::io::{BufRead, BufReader};
    let file = data("N1_check_1e6_members_abort.yaml");
    let mut child = Command::new("sh")
        .arg("-c")
        .arg("ulimit -v 2000000; exec \"$0\" check \"$1\"")
        .arg(BIN)
        .arg(&file)
        .stdin(Stdio::null())
        .stdout(Stdio::piped())
        .stderr(Stdio::piped())
        .spawn()
        .unwrap();
    let stdout = child.stdout.take().unwrap();
    let mut lines = 0;
    for l in BufReader::new(stdout).lines() {
        let l = l.unwrap();
        assert!(l.starts_with("b__m"), "{l}");
        lines += 1;
        if lines == 20_000 {
            break;
        }
    }
    let _ = child.kill();
    let out = child.wait_with_output().unwrap();
    assert_eq!(lines, 20_000, "{}", text(&out.stderr));
    assert!(
        text(&out.stderr).starts_with("check: expanding and checking 1000000 runs"),
        "{}",
        text(&out.stderr)
    );
}

#[test]
fn n8_render_caps_the_panels_before_drawing() {
    let d = tempfile::tempdir().unwrap();
    let t = Instant::now();
    let (out, _) = script(d.path(), "N8_render_many_panels_panic.sh");
    // Each render is refused at once (`grep` finds the error line: its status is 0).
    assert!(
        !out.contains("panicked") && !out.contains("memory"),
        "{out}"
    );
    assert_eq!(out.matches("at most 64 panels").count(), 4, "{out}");
    assert!(t.elapsed() < Duration::from_secs(20), "{:?}", t.elapsed());
    let times = vec!["0.1"; 64].join(",");
    let r = ped(
        d.path(),
        &[
            "render",
            &format!("o/{L30}"),
            "--out",
            "ok.png",
            "--times",
            &times,
        ],
    );
    assert_eq!(r.status.code(), Some(0), "{}", text(&r.stderr));
}

// ---- wrong results after tampering, edge cases ----

#[test]
fn n3_diff_of_a_no_logs_batch_and_the_same_batch_with_logs_is_within() {
    let d = tempfile::tempdir().unwrap();
    let (out, _) = script(d.path(), "N3_diff_nologs_vs_logs.sh");
    assert!(out.contains("within tolerances: 5 run(s)"), "{out}");
    assert!(out.contains("5 run(s) by their summary rows only"), "{out}");
    assert_eq!(rcs(&out), vec![0], "{out}");
    assert!(
        out.trim_end().ends_with('0'),
        "no `\"within\": false` in the JSON: {out}"
    );
}

#[test]
fn n13_diff_refuses_negative_and_nan_tolerances() {
    let d = tempfile::tempdir().unwrap();
    let (out, err) = script(d.path(), "N13_diff_negative_nan_tolerance.sh");
    assert_eq!(rcs(&out), vec![2, 2], "{out}");
    assert!(
        err.contains("--pos-tol: expected a finite tolerance ≥ 0 (m), found -1"),
        "{err}"
    );
    assert!(err.contains("found NaN"), "{err}");
    for flag in [
        "--rot-tol=-0.1",
        "--time-tol=inf",
        "--metric-abs-tol=-1",
        "--metric-rel-tol=NaN",
    ] {
        let r = ped(d.path(), &["diff", &format!("o/{L30}"), "copy.mcap", flag]);
        assert_eq!(r.status.code(), Some(2), "{flag}");
    }
}

#[test]
fn n14_n15_duplicate_evidence_keys_and_nan_values_are_refused() {
    let d = tempfile::tempdir().unwrap();
    for (file, expect) in [
        (
            "N14_duplicate_evidence_key.yaml",
            "N14_duplicate_evidence_key.yaml:13:3: evidence: duplicate entry with key \"total_travel\"",
        ),
        (
            "N15_evidence_value_NaN_string.yaml",
            "N15_evidence_value_NaN_string.yaml:12:1: evidence.total_travel.value: expected a finite measured value, found NaN",
        ),
    ] {
        let r = ped(d.path(), &["check", data(file).to_str().unwrap()]);
        assert_eq!(r.status.code(), Some(2), "{file}");
        assert!(text(&r.stderr).contains(expect), "{}", text(&r.stderr));
    }
    // The base case they vary is fine.
    let r = ped(
        d.path(),
        &["check", data("puck_case_base.yaml").to_str().unwrap()],
    );
    assert_eq!(r.status.code(), Some(0), "{}", text(&r.stderr));
}

#[test]
fn n16_a_huge_evidence_sd_is_uninformative_not_impossible() {
    let d = tempfile::tempdir().unwrap();
    let r = ped(
        d.path(),
        &[
            "estimate",
            data("N16_evidence_sd_1e160.yaml").to_str().unwrap(),
            "--out",
            "e",
            "-j2",
        ],
    );
    let err = text(&r.stderr);
    assert_eq!(r.status.code(), Some(0), "{err}");
    assert!(!err.contains("zero everywhere"), "{err}");
    // The evidence says nothing: the posterior is the prior, all 50 runs weigh alike.
    let md = text(&r.stdout);
    assert!(md.contains("Effective samples 50 of 50 runs used"), "{md}");
    assert!(md.contains("1.000e160 m (1 sd)"), "{md}");
}

// ---- the minor list ----

#[test]
fn the_batch_temp_folder_is_private() {
    // Polled while a batch runs: `.pedimpact/tmp-*` is mode 0700.
    let d = tempfile::tempdir().unwrap();
    let e8 = e8();
    let mut child = Command::new(BIN)
        .args(["run", e8.to_str().unwrap(), "--out", "o", "-j1", "-q"])
        .current_dir(d.path())
        .stdin(Stdio::null())
        .stdout(Stdio::null())
        .stderr(Stdio::null())
        .spawn()
        .unwrap();
    let state = d.path().join("o/.pedimpact");
    let mut mode = None;
    let t = Instant::now();
    while mode.is_none() && t.elapsed() < Duration::from_secs(20) {
        if let Ok(rd) = std::fs::read_dir(&state) {
            for e in rd.flatten() {
                if e.file_name().to_string_lossy().starts_with("tmp-") {
                    use std::os::unix::fs::PermissionsExt;
                    if let Ok(m) = e.metadata() {
                        mode = Some(m.permissions().mode() & 0o777);
                    }
                }
            }
        }
        if child.try_wait().unwrap().is_some() {
            break;
        }
    }
    let _ = child.wait();
    assert_eq!(mode, Some(0o700));
}

#[test]
fn the_journal_is_in_batch_order_whatever_finishes_first() {
    // The first run (50 mph) takes longer than the second (10 mph); with two threads the second finishes
    // first, and the journal still lists them in batch order.
    let d = tempfile::tempdir().unwrap();
    let s = std::fs::read_to_string(e8()).unwrap();
    assert!(s.contains("launch.speed"));
    let f = d.path().join("two.yaml");
    std::fs::write(
        &f,
        "name: two\npedestrian: {model: puck}\nlaunch: {speed: 30 mph, angle: 20 deg}\ncontact:\n  pedestrian_ground: {friction: 0.6, restitution: 0}\nintegrator: {dt: 1 ms, substeps: 10}\nsweep:\n  launch.speed: [50 mph, 10 mph, 40 mph, 20 mph]\n",
    )
    .unwrap();
    let mut journals = Vec::new();
    for run in ["a", "b"] {
        let r = ped(d.path(), &["run", "two.yaml", "--out", run, "-j2", "-q"]);
        assert_eq!(r.status.code(), Some(0));
        let j =
            std::fs::read_to_string(d.path().join(run).join(".pedimpact/journal.jsonl")).unwrap();
        let ids: Vec<String> = j
            .lines()
            .map(|l| {
                l.split("\"run_id\":\"")
                    .nth(1)
                    .unwrap()
                    .split('"')
                    .next()
                    .unwrap()
                    .to_string()
            })
            .collect();
        assert_eq!(
            ids,
            [
                "two__speed=50mph",
                "two__speed=10mph",
                "two__speed=40mph",
                "two__speed=20mph"
            ],
        );
        journals.push(j);
    }
    assert_eq!(journals[0], journals[1]);
}

#[test]
fn hints_name_only_flags_the_command_has() {
    let d = tempfile::tempdir().unwrap();
    let e8 = e8();
    // merge into a folder that holds a batch: merge has --clean, no --resume.
    for k in ["1/2", "2/2"] {
        let dir = format!("s{}", &k[..1]);
        ped(
            d.path(),
            &[
                "run",
                e8.to_str().unwrap(),
                "--out",
                &dir,
                "-q",
                "--shard",
                k,
            ],
        );
    }
    e8_batch(d.path(), &[]);
    let r = ped(d.path(), &["merge", "s1", "s2", "--out", "o"]);
    let err = text(&r.stderr);
    assert_eq!(r.status.code(), Some(2), "{err}");
    assert!(
        err.contains("--clean") && !err.contains("--resume"),
        "{err}"
    );
    // estimate into a folder with forward runs: estimate has --resume, no --clean.
    let case = data("puck_case_base.yaml");
    let r = ped(
        d.path(),
        &["estimate", case.to_str().unwrap(), "--out", "e", "-j2"],
    );
    assert_eq!(r.status.code(), Some(0), "{}", text(&r.stderr));
    let r = ped(
        d.path(),
        &["estimate", case.to_str().unwrap(), "--out", "e", "-j2"],
    );
    let err = text(&r.stderr);
    assert_eq!(r.status.code(), Some(2), "{err}");
    assert!(
        err.contains("--resume") && !err.contains("--clean"),
        "{err}"
    );
}

/// Sends `sig` to a child once its batch has started (its state folder holds a journal), and returns its
/// output.
fn stopped_by(mut cmd: Command, dir: &Path, sig: i32) -> Output {
    let child = cmd
        .current_dir(dir)
        .stdin(Stdio::null())
        .stdout(Stdio::piped())
        .stderr(Stdio::piped())
        .spawn()
        .unwrap();
    let t = Instant::now();
    let journal_exists = || walk_has(dir, "journal.jsonl");
    while !journal_exists() && t.elapsed() < Duration::from_secs(30) {
        std::thread::sleep(Duration::from_millis(20));
    }
    std::thread::sleep(Duration::from_millis(300));
    // SAFETY: kill(2) on the pid of our own child.
    unsafe { libc::kill(child.id() as i32, sig) };
    child.wait_with_output().unwrap()
}

fn walk_has(dir: &Path, name: &str) -> bool {
    std::fs::read_dir(dir).is_ok_and(|rd| {
        rd.flatten()
            .any(|e| e.file_name() == name || (e.path().is_dir() && walk_has(&e.path(), name)))
    })
}

/// A batch of a few seconds: the puck sliding on low friction for a long time.
const SLOW: &str = "name: slow\npedestrian: {model: puck}\nlaunch: {speed: 30 mph, angle: 20 deg}\ncontact:\n  pedestrian_ground: {friction: 0.05, restitution: 0}\nintegrator: {dt: 0.1 ms, substeps: 10, duration: 30 s}\nsweep:\n  launch.angle: [10 deg, 12 deg, 14 deg, 16 deg, 18 deg, 20 deg]\n";

#[test]
fn sighup_stops_a_batch_like_sigterm() {
    let d = tempfile::tempdir().unwrap();
    std::fs::write(d.path().join("slow.yaml"), SLOW).unwrap();
    let mut c = Command::new(BIN);
    c.args(["run", "slow.yaml", "--out", "o", "-j1"]);
    let o = stopped_by(c, d.path(), libc::SIGHUP);
    let err = text(&o.stderr);
    assert_eq!(o.status.code(), Some(129), "{err}");
    assert!(
        err.contains("stopped by SIGHUP") && err.contains("--resume"),
        "{err}"
    );
    assert!(d.path().join("o/summary.json").is_file());
}

#[test]
fn estimate_stopped_by_a_signal_says_so() {
    let d = tempfile::tempdir().unwrap();
    let case = std::fs::read_to_string(data("puck_case_base.yaml"))
        .unwrap()
        .replace("dt: 1 ms", "dt: 0.1 ms");
    std::fs::write(d.path().join("case.yaml"), case).unwrap();
    let mut c = Command::new(BIN);
    c.args(["estimate", "case.yaml", "--out", "e", "-j1"]);
    let o = stopped_by(c, d.path(), libc::SIGINT);
    let err = text(&o.stderr);
    assert_eq!(o.status.code(), Some(130), "{err}");
    assert!(
        err.contains("estimate stopped by SIGINT") && err.contains("--resume"),
        "{err}"
    );
}

#[test]
fn escape_sequences_in_names_are_printed_escaped() {
    let d = tempfile::tempdir().unwrap();
    let o = e8_batch(d.path(), &[]);
    let evil = d.path().join("\u{1b}]0;owned\u{7}\u{1b}[2J.mcap");
    std::fs::copy(o.join(L30), &evil).unwrap();
    let r = Command::new(BIN)
        .arg("inspect")
        .arg(&evil)
        .output()
        .unwrap();
    assert_eq!(r.status.code(), Some(0));
    let missing = d.path().join("gone\u{1b}[31m.mcap");
    let r2 = Command::new(BIN)
        .arg("inspect")
        .arg(&missing)
        .output()
        .unwrap();
    assert_eq!(r2.status.code(), Some(2));
    for b in [&r.stdout, &r.stderr, &r2.stdout, &r2.stderr] {
        assert!(!b.contains(&0x1b) && !b.contains(&0x07), "{}", text(b));
    }
    assert!(
        text(&r2.stderr).contains("gone\\x1b[31m.mcap"),
        "{}",
        text(&r2.stderr)
    );
}

#[test]
fn report_refuses_duplicate_run_ids() {
    let d = tempfile::tempdir().unwrap();
    let o = e8_batch(d.path(), &["--no-logs"]);
    let p = o.join("summary.json");
    let mut doc: serde_json::Value = serde_json::from_slice(&std::fs::read(&p).unwrap()).unwrap();
    let runs = doc["runs"].as_array_mut().unwrap();
    let first = runs[0].clone();
    runs.push(first);
    std::fs::write(&p, serde_json::to_vec(&doc).unwrap()).unwrap();
    let r = ped(d.path(), &["report", "o", "-q"]);
    assert_eq!(r.status.code(), Some(2));
    assert!(
        text(&r.stderr).contains("run id `e8-speed-puck__speed=10mph` is listed twice"),
        "{}",
        text(&r.stderr)
    );
}

// ---- item 5: the batch folder between an interruption and its --resume ----

proptest! {
    #![proptest_config(ProptestConfig { cases: 48, failure_persistence: None, ..ProptestConfig::default() })]

    /// A mutated batch folder resumes to the uninterrupted batch or is refused with a message; nothing
    /// outside it is written and no file the batch did not write is deleted.
    #[test]
    fn mutated_batch_folders_resume_or_are_refused(seed in any::<u64>()) {
        static T: std::sync::OnceLock<fuzz_gen::BatchTemplate> = std::sync::OnceLock::new();
        let t = T.get_or_init(fuzz_gen::batch_template);
        let dir = tempfile::tempdir().unwrap();
        let case = fuzz_gen::batch_case(t, &dir.path().join("case"), seed);
        let started = Instant::now();
        let r = fuzz_gen::check_batch(t, &case);
        prop_assert!(r.is_ok(), "seed {seed}: {}: {:?}", case.label, r);
        prop_assert!(started.elapsed() < Duration::from_secs(30), "took {:?}", started.elapsed());
    }
}

/// The case `tools/fuzz batch` found: a journal line whose metric is written `5.551115123125783E-17`
/// (the same number as the log's `5.551115123125783e-17`) was kept as written, so the resumed journal was
/// not byte for byte the uninterrupted one. A kept line is now the exact text of the log's values.
#[test]
fn batch_fuzz_case_with_a_reformatted_metric_resumes_byte_for_byte() {
    let t = fuzz_gen::batch_template();
    let dir = tempfile::tempdir().unwrap();
    let case = fuzz_gen::batch_case(&t, &dir.path().join("case"), 11400714819323202655);
    assert_eq!(fuzz_gen::check_batch(&t, &case), Ok(()), "{}", case.label);
}

//! Interrupted batches with the real binary: SIGKILL at random points then `--resume` gives the bytes of
//! an uninterrupted batch; SIGINT / SIGTERM leave a valid summary of what finished, exit 130 / 143 and
//! say how to resume; a changed scenario reruns only the runs it changed.

use crate::batch_util;

use batch_util::*;
use rand::{Rng, SeedableRng};
use std::time::{Duration, Instant};

fn wait_for_journal(dir: &std::path::Path, child: &mut std::process::Child, lines: usize) {
    let t = Instant::now();
    while journal_lines(dir) < lines {
        if let Some(s) = child.try_wait().unwrap() {
            panic!("the batch ended ({s}) before {lines} run(s) were recorded");
        }
        assert!(t.elapsed() < Duration::from_secs(120), "no progress");
        std::thread::sleep(Duration::from_millis(5));
    }
}

#[test]
fn kill_9_at_random_points_then_resume_gives_identical_bytes() {
    let tmp = tempfile::tempdir().unwrap();
    let sc = write(tmp.path(), "sweep.yaml", SWEEP);
    let sc = sc.to_str().unwrap();
    let reference = tmp.path().join("reference");
    ok(&[
        "run",
        sc,
        "--out",
        reference.to_str().unwrap(),
        "--jobs",
        "2",
    ]);
    assert_eq!(
        assert_valid_summary(&reference, Some(SWEEP_RUNS)),
        SWEEP_RUNS
    );

    let out = tmp.path().join("killed");
    let o = out.to_str().unwrap();
    let mut rng = rand_chacha::ChaCha8Rng::seed_from_u64(14);
    let mut kills = 0;
    let mut first = true;
    for _ in 0..6 {
        let mut args = vec!["run", sc, "--out", o, "--jobs", "2"];
        if !first {
            args.push("--resume");
        }
        first = false;
        let mut child = bin()
            .args(&args)
            .stderr(std::process::Stdio::null())
            .spawn()
            .unwrap();
        // Anywhere from before the first record to well into the batch: wait for a random number of new
        // records (0, 1 or 2; the machine's speed does not matter), then a random 0-20 ms more.
        let target = (journal_lines(&out) + rng.random_range(0..3)).min(SWEEP_RUNS - 1);
        let t = Instant::now();
        while journal_lines(&out) < target && child.try_wait().unwrap().is_none() {
            assert!(t.elapsed() < Duration::from_secs(120), "no progress");
            std::thread::sleep(Duration::from_millis(2));
        }
        let delay = Duration::from_millis(rng.random_range(0..20));
        std::thread::sleep(delay);
        match child.try_wait().unwrap() {
            Some(s) => {
                assert!(s.success(), "{s}");
                break;
            }
            None => {
                child.kill().unwrap(); // SIGKILL
                child.wait().unwrap();
                kills += 1;
                eprintln!(
                    "killed {delay:?} after record {target}: {} run(s) recorded",
                    journal_lines(&out)
                );
                // Whatever summary the killed batch left lists only finished runs with readable logs.
                if out.join("summary.json").exists() {
                    let doc = pedimpact::summary::read_json(&out.join("summary.json")).unwrap();
                    assert!(doc.runs.len() <= journal_lines(&out));
                    for r in &doc.runs {
                        pedimpact::log::read_run_info(&out.join(r.log.as_ref().unwrap())).unwrap();
                    }
                }
            }
        }
    }
    assert!(
        kills >= 2,
        "the batch finished before it could be killed twice"
    );
    let fin = ok(&["run", sc, "--out", o, "--jobs", "1", "--resume"]);
    eprintln!("{}", stderr(&fin));
    assert_eq!(
        assert_same_batch(&reference, &out, "killed + resumed vs uninterrupted"),
        SWEEP_RUNS + 2
    );
}

fn signal_test(sig: i32, code: i32) {
    let tmp = tempfile::tempdir().unwrap();
    let sc = write(tmp.path(), "sweep.yaml", SWEEP);
    let sc = sc.to_str().unwrap();
    let out = tmp.path().join("out");
    let o = out.to_str().unwrap();
    let mut child = bin()
        .args(["run", sc, "--out", o, "--jobs", "1"])
        .stderr(std::process::Stdio::piped())
        .spawn()
        .unwrap();
    wait_for_journal(&out, &mut child, 2);
    unsafe {
        libc::kill(child.id() as i32, sig);
    }
    let res = child.wait_with_output().unwrap();
    let err = stderr(&res);
    assert_eq!(res.status.code(), Some(code), "{err}");
    let last = err.lines().last().unwrap_or("");
    assert!(
        last.contains("--resume") && last.contains("stopped by"),
        "{err}"
    );
    let n = assert_valid_summary(&out, None);
    assert!((2..SWEEP_RUNS).contains(&n), "{n} runs in the summary");
    assert_eq!(journal_lines(&out), n);
    // The runs in the summary are the first runs of the batch (jobs 1), each row as a full batch has it.
    let full = tmp.path().join("full");
    ok(&["run", sc, "--out", full.to_str().unwrap()]);
    let a = pedimpact::summary::read_json(&out.join("summary.json")).unwrap();
    let b = pedimpact::summary::read_json(&full.join("summary.json")).unwrap();
    assert_eq!(a.runs[..], b.runs[..n]);
    let r = ok(&["run", sc, "--out", o, "--resume"]);
    assert!(
        stderr(&r).contains(&format!("({n} kept from before)")),
        "{}",
        stderr(&r)
    );
    assert_same_batch(&full, &out, "stopped + resumed vs uninterrupted");
}

#[test]
fn sigint_leaves_a_valid_summary_and_exits_130() {
    signal_test(libc::SIGINT, 130);
}

#[test]
fn sigterm_leaves_a_valid_summary_and_exits_143() {
    signal_test(libc::SIGTERM, 143);
}

#[test]
fn resume_reruns_only_runs_whose_scenario_changed() {
    let tmp = tempfile::tempdir().unwrap();
    let sc = write(tmp.path(), "sweep.yaml", SWEEP);
    let out = tmp.path().join("out");
    let (s, o) = (sc.to_str().unwrap(), out.to_str().unwrap());
    ok(&["run", s, "--out", o]);
    // Same run ids, another friction: every resolved scenario hash changes, so every run reruns.
    std::fs::write(&sc, SWEEP.replace("friction: 0.6", "friction: 0.5")).unwrap();
    let r = ok(&["run", s, "--out", o, "--resume"]);
    assert!(!stderr(&r).contains("kept from before"), "{}", stderr(&r));
    let fresh = tmp.path().join("fresh");
    ok(&["run", s, "--out", fresh.to_str().unwrap()]);
    assert_same_batch(&fresh, &out, "resumed after a change vs fresh");
    // A log replaced behind the journal's back does not verify and is rerun.
    let doc = pedimpact::summary::read_json(&out.join("summary.json")).unwrap();
    let victim = out.join(doc.runs[3].log.as_ref().unwrap());
    std::fs::write(&victim, b"not a log").unwrap();
    let r = ok(&["run", s, "--out", o, "--resume"]);
    assert!(
        stderr(&r).contains(&format!("({} kept from before)", SWEEP_RUNS - 1)),
        "{}",
        stderr(&r)
    );
    assert_same_batch(&fresh, &out, "resumed after a damaged log vs fresh");
}

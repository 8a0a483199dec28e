//! Calibration of `pedimpact estimate`: synthetic truths are drawn from the prior (runs whose inputs are
//! then hidden), their simulated evidence plus measurement noise becomes one case each, and the truth must
//! fall inside the 68 / 90 / 95 % intervals as often as those levels say, within the binomial tolerance
//! for the number of truths (the exact central 99 % acceptance range of Binomial(n, p)). The discrepancy
//! term is 0 here: the truths come from the model itself, so this tests the inference, not the model.
//!
//! CI runs the cheap puck case (launch speed from total travel, launch angle and ground friction
//! uncertain). The full dummy calibration (the generic-sedan worked example's prior, throw distance and
//! head WAD) is `#[ignore]`d: `cargo test --release --test suite estimate_calibration:: -- --ignored --nocapture`.

use crate::common;
use common::calibration::{bin, calibrate, check_coverage, Measured, PUCK};
use std::path::Path;
use std::process::Command;

#[test]
fn puck_calibration_two_quantities_refusal_and_determinism() {
    let dir = tempfile::tempdir().unwrap();
    let travel = Measured {
        key: "total_travel",
        metric: "total_travel_m",
        unit: "m",
        sd: 0.3,
    };
    let air = Measured {
        key: "airborne_time",
        metric: "airborne_time_s",
        unit: "s",
        sd: 0.02,
    };
    let sets = vec![vec![&travel], vec![&travel, &air]];
    let c = calibrate(PUCK, 40, &sets, dir.path(), "2");
    assert_eq!(c.refused, 0, "no puck truth is refused");
    let mph = ("mph", 0.44704);
    let one = check_coverage("puck, total travel", &c.truths, &c.results[0], mph);
    let two = check_coverage(
        "puck, total travel + airborne time",
        &c.truths,
        &c.results[1],
        mph,
    );
    println!(
        "mean 90 % width: one quantity {:.3} mph, two {:.3} mph",
        one / 0.44704,
        two / 0.44704
    );
    assert!(
        two < 0.9 * one,
        "a second evidence quantity narrows the interval: {two} vs {one}"
    );

    // Same design, one thread, then interrupted and resumed: the same bytes.
    let j1 = dir.path().join("j1");
    let o = Command::new(bin())
        .args([
            "estimate",
            c.case_path.to_str().unwrap(),
            "--out",
            j1.to_str().unwrap(),
            "--jobs",
            "1",
        ])
        .output()
        .unwrap();
    assert_eq!(o.status.code(), Some(0));
    let a = std::fs::read(c.out.join("estimate.json")).unwrap();
    assert!(!a.is_empty());
    assert_eq!(
        a,
        std::fs::read(j1.join("estimate.json")).unwrap(),
        "--jobs 1 and 2 give the same estimate"
    );
    // An interruption: the batch engine's journal cut after 120 lines, mid-record.
    let journal = j1.join("runs/.pedimpact/journal.jsonl");
    let text = std::fs::read_to_string(&journal).unwrap();
    let cut: String = text
        .lines()
        .take(120)
        .map(|l| format!("{l}\n"))
        .collect::<String>()
        + "{\"run_id\": \"cut by an interr";
    std::fs::write(&journal, cut).unwrap();
    let o = Command::new(bin())
        .args([
            "estimate",
            c.case_path.to_str().unwrap(),
            "--out",
            j1.to_str().unwrap(),
            "--jobs",
            "2",
            "--resume",
        ])
        .output()
        .unwrap();
    assert_eq!(o.status.code(), Some(0));
    let err = String::from_utf8_lossy(&o.stderr);
    assert!(
        err.contains("of 300 forward runs already done") && !err.contains("300 of 300"),
        "{err}"
    );
    assert_eq!(
        a,
        std::fs::read(j1.join("estimate.json")).unwrap(),
        "a resumed estimate gives the same bytes"
    );
    for f in [
        "estimate.md",
        "estimate.png",
        "estimate.svg",
        "runs/summary.csv",
    ] {
        assert!(j1.join(f).exists(), "{f}");
    }

    // Scale-out: the forward runs in 3 shards (a cluster's job array), then one estimate that merges
    // them and infers: the same bytes as one machine's estimate. With a shard missing it refuses.
    let j3 = dir.path().join("j3");
    let est = |extra: &[&str]| {
        let mut args = vec![
            "estimate",
            c.case_path.to_str().unwrap(),
            "--out",
            j3.to_str().unwrap(),
            "--jobs",
            "1",
        ];
        args.extend_from_slice(extra);
        Command::new(bin()).args(&args).output().unwrap()
    };
    for k in ["1/3", "3/3"] {
        let o = est(&["--shard", k]);
        assert_eq!(
            o.status.code(),
            Some(0),
            "{}",
            String::from_utf8_lossy(&o.stderr)
        );
        assert!(String::from_utf8_lossy(&o.stderr).contains("merges them and infers"));
    }
    assert!(!j3.join("estimate.json").exists(), "a shard infers nothing");
    let o = est(&[]);
    assert_eq!(o.status.code(), Some(2), "a shard is missing");
    let err = String::from_utf8_lossy(&o.stderr);
    assert!(
        err.contains("shards") && err.contains("do not make one complete batch"),
        "{err}"
    );
    assert!(!j3.join("estimate.json").exists());
    let o = est(&["--shard", "2/3"]);
    assert_eq!(o.status.code(), Some(0));
    let o = est(&[]);
    assert_eq!(
        o.status.code(),
        Some(0),
        "{}",
        String::from_utf8_lossy(&o.stderr)
    );
    let err = String::from_utf8_lossy(&o.stderr);
    assert!(
        err.contains("merged 3 shard(s)") && err.contains("300 of 300 forward runs already done"),
        "{err}"
    );
    assert_eq!(
        a,
        std::fs::read(j3.join("estimate.json")).unwrap(),
        "an estimate from 3 shards gives the same bytes as one from one machine"
    );
    assert_eq!(
        std::fs::read(c.out.join("runs/summary.csv")).unwrap(),
        std::fs::read(j3.join("runs/summary.csv")).unwrap()
    );

    // Evidence no prior sample can produce: refused with a clear message, exit 1; the other case stands.
    let refused = dir.path().join("refused.yaml");
    std::fs::write(
        &refused,
        format!("{PUCK}cases:\n  - name: plausible\n    total_travel: {{value: 20 m, sd: 0.3 m}}\n  - name: too far\n    total_travel: {{value: 2000 ft, sd: 1 ft}}\n"),
    )
    .unwrap();
    let r = dir.path().join("r");
    let o = Command::new(bin())
        .args([
            "estimate",
            refused.to_str().unwrap(),
            "--out",
            r.to_str().unwrap(),
            "--jobs",
            "2",
        ])
        .output()
        .unwrap();
    assert_eq!(o.status.code(), Some(1));
    let err = String::from_utf8_lossy(&o.stderr);
    assert!(
        err.contains("case `too far` refused") && err.contains("outside what the prior produces"),
        "{err}"
    );
    let json: serde_json::Value =
        serde_json::from_str(&std::fs::read_to_string(r.join("estimate.json")).unwrap()).unwrap();
    assert_eq!(json["cases"][0]["status"], "estimated");
    assert_eq!(json["cases"][1]["status"], "refused");
    assert!(json["cases"][1]["median"].is_null());
}

#[test]
fn bad_case_files_exit_2_with_the_line() {
    let dir = tempfile::tempdir().unwrap();
    let f = dir.path().join("bad.yaml");
    std::fs::write(
        &f,
        format!(
            "{}evidence:\n  total_travel: {{value: 20 mph, sd: 0.3 m}}\n",
            PUCK
        ),
    )
    .unwrap();
    let o = Command::new(bin())
        .args([
            "estimate",
            f.to_str().unwrap(),
            "--out",
            dir.path().join("o").to_str().unwrap(),
        ])
        .output()
        .unwrap();
    assert_eq!(o.status.code(), Some(2));
    let err = String::from_utf8_lossy(&o.stderr);
    assert!(
        err.contains("bad.yaml:") && err.contains("total_travel.sd"),
        "{err}"
    );
    assert!(
        !dir.path().join("o").exists(),
        "nothing is written for bad input"
    );
    // `run` on a case file points to `estimate`.
    let o = Command::new(bin())
        .args([
            "run",
            f.to_str().unwrap(),
            "--out",
            dir.path().join("o").to_str().unwrap(),
        ])
        .output()
        .unwrap();
    assert_eq!(o.status.code(), Some(2));
    assert!(String::from_utf8_lossy(&o.stderr).contains("pedimpact estimate"));
}

/// The full dummy calibration on the generic-sedan worked example's prior: 400 forward dummy + vehicle
/// runs and 50 truths; throw distance alone, and throw with head WAD.
#[test]
#[ignore]
fn dummy_calibration_generic_sedan() {
    let root = Path::new(env!("CARGO_MANIFEST_DIR"));
    let text =
        std::fs::read_to_string(root.join("scenarios/cases/generic-sedan-throw-and-head-wad.yaml"))
            .unwrap();
    let base: String = text
        .split("\ncases:")
        .next()
        .unwrap()
        .lines()
        .filter(|l| !l.starts_with("discrepancy:"))
        .map(|l| format!("{l}\n"))
        .collect();
    let dir = tempfile::tempdir().unwrap();
    let throw = Measured {
        key: "throw_distance",
        metric: "throw_distance_m",
        unit: "m",
        sd: 0.3,
    };
    let wad = Measured {
        key: "head_wad",
        metric: "head_wad_m",
        unit: "m",
        sd: 0.05,
    };
    let sets = vec![vec![&throw], vec![&throw, &wad]];
    let c = calibrate(&base, 50, &sets, dir.path(), "2");
    assert!(c.refused * 10 <= 50, "{} of 50 truths refused", c.refused);
    let kmh = ("km/h", 1.0 / 3.6);
    let one = check_coverage("dummy (sedan), throw", &c.truths, &c.results[0], kmh);
    let two = check_coverage(
        "dummy (sedan), throw + head WAD",
        &c.truths,
        &c.results[1],
        kmh,
    );
    println!(
        "mean 90 % width: one quantity {:.2} km/h, two {:.2} km/h",
        one * 3.6,
        two * 3.6
    );
    assert!(two < one);
}

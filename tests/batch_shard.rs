//! Scale-out with the real binary: `run --shard K/N` for every K, then `merge`, gives the folder a single
//! run writes, byte for byte; `merge` refuses shards that are missing, given twice, incomplete, of another
//! batch, or not shards at all.

use crate::batch_util;

use batch_util::*;
use std::path::PathBuf;

fn shards(tmp: &std::path::Path, sc: &str, n: usize, tag: &str) -> Vec<PathBuf> {
    (1..=n)
        .map(|k| {
            let d = tmp.join(format!("{tag}{k}"));
            let shard = format!("{k}/{n}");
            ok(&[
                "run",
                sc,
                "--out",
                d.to_str().unwrap(),
                "--shard",
                &shard,
                "--jobs",
                "1",
            ]);
            d
        })
        .collect()
}

fn merge(dirs: &[PathBuf], out: &std::path::Path) -> std::process::Output {
    let mut args = vec!["merge".to_string()];
    args.extend(dirs.iter().map(|d| d.display().to_string()));
    args.extend(["--out".into(), out.display().to_string()]);
    let a: Vec<&str> = args.iter().map(String::as_str).collect();
    pedimpact(&a)
}

#[test]
fn shards_merged_equal_a_local_run() {
    let tmp = tempfile::tempdir().unwrap();
    let sc = write(tmp.path(), "sweep.yaml", SWEEP);
    let s = sc.to_str().unwrap();
    let local = tmp.path().join("local");
    ok(&["run", s, "--out", local.to_str().unwrap(), "--jobs", "2"]);
    for n in [1, 3, 4] {
        let dirs = shards(tmp.path(), s, n, &format!("n{n}-"));
        let sizes: Vec<usize> = dirs.iter().map(|d| assert_valid_summary(d, None)).collect();
        assert_eq!(sizes.iter().sum::<usize>(), SWEEP_RUNS, "{sizes:?}");
        let out = tmp.path().join(format!("merged{n}"));
        let mut rev = dirs.clone();
        rev.reverse(); // the order on the command line does not matter
        let m = merge(&rev, &out);
        assert!(m.status.success(), "{}", stderr(&m));
        assert_eq!(
            assert_same_batch(&local, &out, &format!("{n} shards merged vs local")),
            SWEEP_RUNS + 2
        );
    }
}

#[test]
fn merge_refuses_what_is_not_one_complete_batch() {
    let tmp = tempfile::tempdir().unwrap();
    let sc = write(tmp.path(), "sweep.yaml", SWEEP);
    let s = sc.to_str().unwrap();
    let dirs = shards(tmp.path(), s, 3, "s");
    let refuse = |dirs: &[PathBuf], expect: &str| {
        let out = tmp.path().join("out");
        let m = merge(dirs, &out);
        let err = stderr(&m);
        assert_eq!(m.status.code(), Some(2), "{err}");
        assert!(err.contains(expect), "expected `{expect}` in {err}");
        assert!(!out.join("summary.json").exists());
    };
    refuse(&dirs[..2], "shard(s) 3/3 missing");
    refuse(
        &[dirs[0].clone(), dirs[1].clone(), dirs[1].clone()],
        "shard 2/3 given twice",
    );
    refuse(
        &[dirs[0].clone(), dirs[1].clone(), tmp.path().to_owned()],
        "not a batch folder",
    );
    // A shard of another batch (another friction: other resolved scenarios).
    let other = write(
        tmp.path(),
        "other.yaml",
        &SWEEP.replace("friction: 0.6", "friction: 0.5"),
    );
    let d3 = tmp.path().join("other3");
    ok(&[
        "run",
        other.to_str().unwrap(),
        "--out",
        d3.to_str().unwrap(),
        "--shard",
        "3/3",
    ]);
    refuse(&[dirs[0].clone(), dirs[1].clone(), d3], "different batches");
    // An incomplete shard: its last record removed (as if killed before it was written).
    let j = dirs[2].join(".pedimpact/journal.jsonl");
    let text = std::fs::read_to_string(&j).unwrap();
    let keep: Vec<&str> = text.lines().collect();
    std::fs::write(&j, keep[..keep.len() - 1].join("\n") + "\n").unwrap();
    refuse(&dirs, "is incomplete (2 of 3 runs recorded)");
    // Finished with --resume, it merges.
    ok(&[
        "run",
        s,
        "--out",
        dirs[2].to_str().unwrap(),
        "--shard",
        "3/3",
        "--resume",
    ]);
    let out = tmp.path().join("out");
    let m = merge(&dirs, &out);
    assert!(m.status.success(), "{}", stderr(&m));
    // Into a folder that holds a batch: refused.
    let m = merge(&dirs, &out);
    assert_eq!(m.status.code(), Some(2), "{}", stderr(&m));
}

#[test]
fn bad_shard_flags_are_bad_input() {
    let tmp = tempfile::tempdir().unwrap();
    let sc = write(tmp.path(), "sweep.yaml", SWEEP);
    for bad in ["0/4", "5/4", "1/0", "x/4", "3"] {
        let o = pedimpact(&[
            "run",
            sc.to_str().unwrap(),
            "--out",
            tmp.path().join("o").to_str().unwrap(),
            "--shard",
            bad,
        ]);
        assert_eq!(o.status.code(), Some(2), "{bad}");
        assert!(stderr(&o).contains("expected K/N"), "{}", stderr(&o));
    }
}

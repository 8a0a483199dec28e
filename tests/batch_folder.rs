//! The batch folder with the real binary: planted symbolic links cannot make a batch write outside
//! `--out`; a second writer is refused naming the first; an unwritable folder fails before the first run
//! (exit 74); a full disk stops the batch with exit 74 and a valid summary of what finished; a folder
//! holding another batch is refused unless `--clean`; failure reasons reach stderr without a terminal.

use crate::batch_util;

use batch_util::*;
use std::path::Path;
use std::time::{Duration, Instant};

#[test]
fn planted_symlinks_cannot_write_outside_out() {
    let tmp = tempfile::tempdir().unwrap();
    let sc = write(tmp.path(), "sweep.yaml", SWEEP);
    let s = sc.to_str().unwrap();
    let victim = write(tmp.path(), "victim", "precious\n");
    let out = tmp.path().join("out");
    std::fs::create_dir(&out).unwrap();
    let names = [
        "summary.csv.partial",
        "summary.json.partial",
        "summary.csv",
        "summary.json",
        "sweep__angle=10deg.mcap.partial",
        "sweep__angle=15deg.mcap",
    ];
    for n in names {
        std::os::unix::fs::symlink("../victim", out.join(n)).unwrap();
    }
    // A folder holding these is refused as it is…
    let o = pedimpact(&["run", s, "--out", out.to_str().unwrap()]);
    assert_eq!(o.status.code(), Some(2), "{}", stderr(&o));
    assert!(stderr(&o).contains("--clean"), "{}", stderr(&o));
    // …and with --clean the links are removed (not followed) and the batch written beside them.
    ok(&["run", s, "--out", out.to_str().unwrap(), "--clean"]);
    assert_eq!(std::fs::read_to_string(&victim).unwrap(), "precious\n");
    for n in files(&out) {
        let m = std::fs::symlink_metadata(out.join(&n)).unwrap();
        assert!(m.is_file(), "{n} is not a regular file");
    }
    assert_valid_summary(&out, Some(SWEEP_RUNS));
    // Links planted where the batch keeps its state: refused, nothing written through them.
    let out2 = tmp.path().join("out2");
    std::fs::create_dir(&out2).unwrap();
    let elsewhere = tmp.path().join("elsewhere");
    std::fs::create_dir(&elsewhere).unwrap();
    std::os::unix::fs::symlink(&elsewhere, out2.join(".pedimpact")).unwrap();
    let o = pedimpact(&["run", s, "--out", out2.to_str().unwrap()]);
    assert_eq!(o.status.code(), Some(2), "{}", stderr(&o));
    assert!(stderr(&o).contains("symbolic link"), "{}", stderr(&o));
    assert_eq!(std::fs::read_dir(&elsewhere).unwrap().count(), 0);
    std::fs::remove_file(out2.join(".pedimpact")).unwrap();
    std::fs::create_dir(out2.join(".pedimpact")).unwrap();
    std::os::unix::fs::symlink("../../victim", out2.join(".pedimpact/lock")).unwrap();
    let o = pedimpact(&["run", s, "--out", out2.to_str().unwrap()]);
    assert_eq!(o.status.code(), Some(2), "{}", stderr(&o));
    assert_eq!(std::fs::read_to_string(&victim).unwrap(), "precious\n");
}

#[test]
fn a_second_writer_is_refused_and_the_first_is_unharmed() {
    let tmp = tempfile::tempdir().unwrap();
    let sc = write(tmp.path(), "sweep.yaml", SWEEP);
    let s = sc.to_str().unwrap();
    let out = tmp.path().join("out");
    let o = out.to_str().unwrap();
    let mut first = bin()
        .args(["run", s, "--out", o, "--jobs", "1"])
        .stderr(std::process::Stdio::null())
        .spawn()
        .unwrap();
    let t = Instant::now();
    while !out.join(".pedimpact/journal.jsonl").exists() {
        assert!(t.elapsed() < Duration::from_secs(60));
        std::thread::sleep(Duration::from_millis(5));
    }
    for extra in [&[][..], &["--resume"][..], &["--clean"][..]] {
        let mut args = vec!["run", s, "--out", o];
        args.extend_from_slice(extra);
        let second = pedimpact(&args);
        let err = stderr(&second);
        assert_eq!(second.status.code(), Some(2), "{extra:?}: {err}");
        assert!(
            err.contains("another pedimpact is writing")
                && err.contains(&format!("pid {}", first.id())),
            "{err}"
        );
    }
    assert!(first.wait().unwrap().success());
    let reference = tmp.path().join("reference");
    ok(&["run", s, "--out", reference.to_str().unwrap()]);
    assert_same_batch(&reference, &out, "first writer vs a lone run");
}

/// Mounts a tmpfs (root only); None where this cannot be done.
fn tmpfs(dir: &Path, opts: &str) -> Option<()> {
    std::fs::create_dir_all(dir).unwrap();
    let st = std::process::Command::new("mount")
        .args(["-t", "tmpfs", "-o", opts, "tmpfs", dir.to_str().unwrap()])
        .status()
        .ok()?;
    st.success().then_some(())
}

struct Unmount<'a>(&'a Path);
impl Drop for Unmount<'_> {
    fn drop(&mut self) {
        let _ = std::process::Command::new("umount").arg(self.0).status();
    }
}

#[test]
fn unwritable_folder_fails_before_the_first_run() {
    let tmp = tempfile::tempdir().unwrap();
    let sc = write(tmp.path(), "sweep.yaml", SWEEP);
    let s = sc.to_str().unwrap();
    // A folder below a regular file cannot be created.
    let f = write(tmp.path(), "file", "x");
    let o = pedimpact(&["run", s, "--out", f.join("out").to_str().unwrap()]);
    assert_eq!(o.status.code(), Some(74), "{}", stderr(&o));
    assert!(
        stderr(&o).contains("file/out") && !stderr(&o).contains("run(s) to do"),
        "{}",
        stderr(&o)
    );
    // A read-only file system (root can write anywhere else, so permission bits prove nothing here).
    let ro = tmp.path().join("ro");
    if tmpfs(&ro, "ro,size=1m").is_none() {
        eprintln!("SKIPPED the read-only mount half: mounting a tmpfs needs root");
        return;
    }
    let _u = Unmount(&ro);
    let o = pedimpact(&["run", s, "--out", ro.to_str().unwrap()]);
    let err = stderr(&o);
    assert_eq!(o.status.code(), Some(74), "{err}");
    assert!(
        err.contains("Read-only file system") && !err.contains("run(s) to do"),
        "{err}"
    );
}

#[test]
fn a_full_disk_stops_with_exit_74_and_a_valid_summary() {
    let tmp = tempfile::tempdir().unwrap();
    // Poses every step: about 1 MB of log per run, so a 4 MB disk fills after a few runs.
    let sc = write(
        tmp.path(),
        "sweep.yaml",
        &SWEEP.replace("integrator:", "record: {pose_every: 1}\nintegrator:"),
    );
    let disk = tmp.path().join("disk");
    if tmpfs(&disk, "size=4m").is_none() {
        eprintln!("SKIPPED: mounting a tmpfs needs root");
        return;
    }
    let _u = Unmount(&disk);
    let o = pedimpact(&[
        "run",
        sc.to_str().unwrap(),
        "--out",
        disk.to_str().unwrap(),
        "--jobs",
        "1",
    ]);
    let err = stderr(&o);
    assert_eq!(o.status.code(), Some(74), "{err}");
    assert!(
        err.contains("No space left on device") && err.contains(".mcap"),
        "{err}"
    );
    assert!(err.contains("--resume"), "{err}");
    let n = assert_valid_summary(&disk, None);
    assert!(n >= 1 && n < SWEEP_RUNS, "{n} runs in the summary");
}

#[test]
fn a_folder_holding_another_batch_is_refused_unless_clean() {
    let tmp = tempfile::tempdir().unwrap();
    let a = write(tmp.path(), "a.yaml", SWEEP);
    let b = write(
        tmp.path(),
        "b.yaml",
        &SWEEP
            .replace("name: sweep", "name: other")
            .replace("to: 60 deg", "to: 20 deg"),
    );
    let out = tmp.path().join("out");
    let o = out.to_str().unwrap();
    ok(&["run", a.to_str().unwrap(), "--out", o]);
    let r = pedimpact(&["run", b.to_str().unwrap(), "--out", o]);
    assert_eq!(r.status.code(), Some(2), "{}", stderr(&r));
    let r = pedimpact(&["run", b.to_str().unwrap(), "--out", o, "--resume"]);
    assert_eq!(r.status.code(), Some(2));
    assert!(
        stderr(&r).contains("not in this batch") && stderr(&r).contains("--clean"),
        "{}",
        stderr(&r)
    );
    std::fs::create_dir(out.join("report")).unwrap();
    ok(&["run", b.to_str().unwrap(), "--out", o, "--clean"]);
    assert_eq!(assert_valid_summary(&out, Some(3)), 3);
    assert!(files(&out).iter().all(|f| !f.starts_with("sweep")) && !out.join("report").exists());
}

#[test]
fn failure_reasons_reach_stderr_without_a_terminal() {
    // A puck dropped from 100 m under 10 g at a 10 ms step is driven 0.44 m into the ground at its first
    // contact (values inside their physical ranges; issue 13): the run is reported unstable with its
    // reason, the other run goes on, exit 1.
    let tmp = tempfile::tempdir().unwrap();
    let sc = write(
        tmp.path(),
        "bad.yaml",
        "name: bad\npedestrian: {model: puck, mass: 75 kg, position: {x: 0 m, y: 0 m, z: 0 m}}\nlaunch: {speed: 10 m/s, angle: 20 deg}\nintegrator: {dt: 10 ms, gravity: 10 g, duration: 10 s}\nsweep:\n  pedestrian.position.z: [100 m, 0 m]\n",
    );
    let o = pedimpact(&[
        "run",
        sc.to_str().unwrap(),
        "--out",
        tmp.path().join("out").to_str().unwrap(),
    ]);
    let err = stderr(&o);
    assert_eq!(o.status.code(), Some(1), "{err}");
    assert!(err.contains("run bad__z=100m: unstable: "), "{err}");
    assert!(err.contains("1 ok, 1 failed or unstable"), "{err}");
}

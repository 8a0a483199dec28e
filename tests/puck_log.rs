//! Logs of real puck runs, written by the real binary and read back: the logged impulses close the books
//! (m·Δv − m·g·Δt over the landing), the solver used exactly the scenario's coefficients, and the same
//! input gives byte-identical logs whatever the thread count.

use crate::common;

use pedimpact::log::read_log;
use std::path::Path;
use std::process::Command;

fn pedimpact(args: &[&str]) -> std::process::Output {
    let out = Command::new(env!("CARGO_BIN_EXE_pedimpact"))
        .args(args)
        .output()
        .unwrap();
    assert!(
        out.status.success(),
        "pedimpact {args:?}: {}",
        String::from_utf8_lossy(&out.stderr)
    );
    out
}

const LANDING: &str = "name: landing\npedestrian: {model: puck, mass: 75 kg}\nlaunch: {speed: 30 mph, angle: ANGLE}\ncontact:\n  pedestrian_ground: {friction: 0.6, restitution: 0}\nintegrator: {dt: 1 ms, substeps: 10}\n";

#[test]
fn landing_impulses_close_the_books() {
    for angle in ["10 deg", "30 deg", "50 deg"] {
        let dir = tempfile::tempdir().unwrap();
        let f = dir.path().join("landing.yaml");
        std::fs::write(&f, LANDING.replace("ANGLE", angle)).unwrap();
        let out = dir.path().join("out");
        pedimpact(&["run", f.to_str().unwrap(), "-o", out.to_str().unwrap()]);
        let log = read_log(&out.join("landing.mcap")).unwrap();
        let puck = log
            .run
            .bodies
            .iter()
            .position(|b| b.name == "puck")
            .unwrap() as u32;
        let m = log.run.bodies[puck as usize].mass_kg;
        let g = 9.80665;
        let first = log
            .contacts
            .iter()
            .find(|c| c.contacts.iter().any(|p| p.normal_impulse_ns > 0.0))
            .unwrap()
            .step;
        let end_ns = log
            .events
            .iter()
            .find(|e| e.event.kind == "landing_end")
            .unwrap()
            .time_ns;
        let sample = |step: u64| log.samples.iter().find(|s| s.step == step).unwrap();
        let a = sample(first - 1);
        // Close the window a few steps after the landing episode so every impulse of the impact is inside.
        let b_step = log
            .samples
            .iter()
            .find(|s| s.time_ns >= end_ns)
            .unwrap()
            .step
            + 3;
        let b = sample(b_step);
        let mut j = [0.0f64; 3];
        for c in log
            .contacts
            .iter()
            .filter(|c| c.step > a.step && c.step <= b.step)
        {
            for p in &c.contacts {
                assert_eq!(p.friction, 0.6, "effective friction in the solver");
                assert_eq!(p.restitution, 0.0, "effective restitution in the solver");
                let sign = if p.body2 == puck {
                    1.0
                } else if p.body1 == puck {
                    -1.0
                } else {
                    continue;
                };
                for i in 0..3 {
                    j[i] += sign
                        * (p.normal_impulse_ns * p.normal_world[i] + p.tangent_impulse_world_ns[i]);
                }
            }
        }
        let dt = (b.time_ns - a.time_ns) as f64 * 1e-9;
        let (va, vb) = (
            a.bodies[puck as usize].linvel_mps,
            b.bodies[puck as usize].linvel_mps,
        );
        let expect_x = m * (vb[0] - va[0]);
        let expect_z = m * (vb[2] - va[2]) + m * g * dt;
        let ex = 100.0 * (j[0] - expect_x) / expect_x;
        let ez = 100.0 * (j[2] - expect_z) / expect_z;
        eprintln!("{angle}: tangent ΣJ {:.4} vs m·Δv {:.4} N·s ({ex:+.5} %); normal ΣJ {:.4} vs m·Δv − m·g·Δt {:.4} N·s ({ez:+.5} %)", j[0], expect_x, j[2], expect_z);
        assert!(
            ex.abs() < 0.5 && ez.abs() < 0.5,
            "{angle}: books do not close: {ex:.4} %, {ez:.4} %"
        );
        assert!(
            j[1].abs() < 1e-9 * j[2].abs().max(1.0) + 1e-9,
            "no lateral impulse"
        );
    }
}

#[test]
fn same_input_same_bytes_for_one_and_two_threads() {
    let dir = tempfile::tempdir().unwrap();
    let scenario =
        Path::new(env!("CARGO_MANIFEST_DIR")).join("scenarios/paper/e8-launch-speed-puck.yaml");
    let (a, b) = (dir.path().join("a"), dir.path().join("b"));
    pedimpact(&[
        "run",
        scenario.to_str().unwrap(),
        "-o",
        a.to_str().unwrap(),
        "--jobs",
        "1",
    ]);
    pedimpact(&[
        "run",
        scenario.to_str().unwrap(),
        "-o",
        b.to_str().unwrap(),
        "--jobs",
        "2",
    ]);
    let names = common::assert_same_files(&a, &b, 5 + 2, "--jobs 1 and --jobs 2");
    // And every log reads back whole.
    for n in names
        .iter()
        .filter(|n| n.to_string_lossy().ends_with(".mcap"))
    {
        let log = read_log(&a.join(n)).unwrap();
        assert_eq!(log.status, pedimpact::trace::RunStatus::Rest);
        for t in [
            "/tf",
            "/scene",
            "/body_state",
            "/contacts",
            "/events",
            "/metrics",
            "/run",
        ] {
            assert!(
                log.topics.iter().any(|s| s.topic == t && s.count > 0),
                "{n:?} lacks {t}"
            );
        }
    }
}

//! What people read: `check`, `inspect` and `diff` text in the user's units with sensible precision,
//! named values and coded metrics as names, only the metrics that apply to the run's bodies, the `diff`
//! headline, and `render`'s storyboard of a real vehicle strike. Runs the real binary on shipped scenarios.

use std::path::{Path, PathBuf};
use std::process::{Command, Output};

fn bin() -> Command {
    Command::new(env!("CARGO_BIN_EXE_pedimpact"))
}

fn root() -> PathBuf {
    Path::new(env!("CARGO_MANIFEST_DIR")).to_owned()
}

fn out(args: &[&str]) -> (Output, String) {
    let o = bin().args(args).output().unwrap();
    let text = String::from_utf8_lossy(&o.stdout).to_string();
    (o, text)
}

fn shipped(rel: &str) -> String {
    root().join(rel).display().to_string()
}

/// The shipped front-shapes example cut to its first run (no sweep, no ensemble), with `edit` applied,
/// written as `<dir>/strike.yaml`.
fn strike(dir: &Path, edit: impl Fn(String) -> String) -> PathBuf {
    let text =
        std::fs::read_to_string(root().join("scenarios/examples/front-shapes-strike-adult.yaml"))
            .unwrap();
    let cut = text.find("\nsweep:").map(|i| i + 1).unwrap();
    std::fs::create_dir_all(dir).unwrap();
    let p = dir.join("strike.yaml");
    std::fs::write(&p, edit(text[..cut].to_string())).unwrap();
    p
}

fn run(scenario: &Path, out_dir: &Path) {
    let o = bin()
        .arg("run")
        .arg(scenario)
        .arg("-o")
        .arg(out_dir)
        .arg("-q")
        .output()
        .unwrap();
    assert!(o.status.success(), "{}", String::from_utf8_lossy(&o.stderr));
    assert!(
        o.stderr.is_empty(),
        "-q prints nothing: {}",
        String::from_utf8_lossy(&o.stderr)
    );
}

#[test]
fn check_prints_names_degrees_and_four_digits_in_the_scenarios_units() {
    let (o, text) = out(&[
        "check",
        &shipped("scenarios/examples/front-shapes-strike-adult.yaml"),
    ]);
    assert!(o.status.success());
    let first = text.lines().next().unwrap();
    assert!(
        first.contains("vehicle.preset = generic-sedan")
            && first.contains("vehicle.speed = 30 km/h"),
        "{first}"
    );
    assert!(!text.contains("NaN"), "{text}");
    let (_, text) = out(&[
        "check",
        &shipped("scenarios/paper/e3-e7-launch-angle-puck.yaml"),
    ]);
    assert!(text.contains("launch.angle = 45 deg"), "{text}");
    // E9 is written in mph and ft: its runs print in them unless --units says otherwise.
    let (_, text) = out(&["check", &shipped("scenarios/paper/e9-scenario-1.yaml")]);
    let first = text.lines().next().unwrap();
    assert!(first.contains("vehicle.speed = 14.98 mph"), "{first}");
    let (_, text) = out(&[
        "check",
        "--units",
        "si",
        &shipped("scenarios/paper/e9-scenario-1.yaml"),
    ]);
    let first = text.lines().next().unwrap();
    assert!(first.contains("vehicle.speed = 6.698 m/s"), "{first}");
}

#[test]
fn inspect_diff_and_render_of_a_vehicle_strike() {
    let dir = tempfile::tempdir().unwrap();
    let (a, b) = (dir.path().join("a"), dir.path().join("b"));
    run(&strike(&a, |s| s), &a.join("out"));
    run(
        &strike(&b, |s| {
            s.replace(
                "pedestrian_vehicle: {friction: 0.3",
                "pedestrian_vehicle: {friction: 0.2",
            )
        }),
        &b.join("out"),
    );
    let log = a.join("out/front-shapes.mcap");
    let contents = pedimpact::log::read_log(&log).unwrap();
    // The support's release names what touched the dummy by its name (issue 25: it said "body 16").
    let release = contents
        .events
        .iter()
        .find(|e| e.event.kind == "support_released")
        .expect("a support_released event");
    assert_eq!(
        release.event.detail,
        "first contact with the vehicle: gravity on for every segment"
    );

    // inspect: names for coded metrics, no launch metrics or standing-foot event, no float noise.
    let (o, text) = out(&["inspect", &log.display().to_string()]);
    assert!(o.status.success());
    let line = |name: &str| {
        text.lines()
            .find(|l| l.trim_start().starts_with(&format!("{name} ")))
            .unwrap_or_else(|| panic!("no {name} in {text}"))
            .to_string()
    };
    let outcome =
        pedimpact::core::results::Outcome::from_code(contents.metric("outcome_class").unwrap())
            .unwrap();
    assert!(
        line("outcome_class").ends_with(outcome.name()),
        "{}",
        line("outcome_class")
    );
    let first = contents.run.bodies
        [contents.metric("first_vehicle_contact_body").unwrap() as usize]
        .name
        .clone();
    assert!(line("first_vehicle_contact_body").ends_with(&first));
    for gone in ["airborne_time_s", "slide_distance_m", "touchdown_vx_mps"] {
        assert!(contents.metric(gone).is_some(), "{gone} is still recorded");
        assert!(
            !text.contains(gone),
            "{gone} shown for a vehicle run: {text}"
        );
    }
    assert!(
        !text.lines().any(|l| l.contains(" first_ground_contact ")),
        "{text}"
    );
    let throw = contents.metric("throw_distance_m").unwrap();
    assert!(line("throw_distance_m").ends_with(&format!("{} m", pedimpact::present::number(throw))));
    let (_, imperial) = out(&["inspect", "--units", "imperial", &log.display().to_string()]);
    assert!(
        imperial.contains(&format!(
            "{} ft",
            pedimpact::present::number(throw / 0.3048)
        )),
        "{imperial}"
    );
    // No number prints with more than four significant digits (the longest mantissa is 4 digits + sign;
    // leading zeros, as in 0.005884, are not significant).
    for l in text
        .lines()
        .filter(|l| l.starts_with("  ") && !l.contains('`'))
    {
        for w in l.split_whitespace() {
            let significant = w.trim_start_matches(['-', '0', '.']);
            let digits = significant.chars().filter(|c| c.is_ascii_digit()).count();
            if w.parse::<f64>().is_ok() && !w.contains('e') {
                assert!(digits <= 6, "{l}");
            }
        }
    }

    // diff: the headline names the input that differs and the throw; --quiet prints nothing.
    let (o, text) = out(&[
        "diff",
        &a.join("out").display().to_string(),
        &b.join("out").display().to_string(),
    ]);
    assert_eq!(o.status.code(), Some(1), "{text}");
    assert!(
        text.contains("/contact/pedestrian_vehicle/friction: 0.3 → 0.2"),
        "{text}"
    );
    assert!(
        text.contains("largest metric changes") && text.contains("throw_distance_m"),
        "{text}"
    );
    assert!(text.lines().count() <= 25, "headline only: {text}");
    let (_, all) = out(&[
        "diff",
        "--all",
        &a.join("out").display().to_string(),
        &b.join("out").display().to_string(),
    ]);
    assert!(all.lines().count() > text.lines().count() + 20, "{all}");
    let (o, quiet) = out(&[
        "diff",
        "-q",
        &a.join("out").display().to_string(),
        &b.join("out").display().to_string(),
    ]);
    assert_eq!((o.status.code(), quiet.as_str()), (Some(1), ""));

    // render: a PNG storyboard with the default panels (impact first, rest last) and an SVG.
    let png = dir.path().join("board.png");
    let (o, text) = out(&[
        "render",
        &log.display().to_string(),
        "--out",
        &png.display().to_string(),
    ]);
    assert!(o.status.success(), "{}", String::from_utf8_lossy(&o.stderr));
    assert!(
        text.contains("(impact)") && text.contains("(rest)"),
        "{text}"
    );
    let bytes = std::fs::read(&png).unwrap();
    assert_eq!(&bytes[..8], b"\x89PNG\r\n\x1a\n");
    let svg = dir.path().join("board.svg");
    let (o, _) = out(&[
        "render",
        &log.display().to_string(),
        "-o",
        &svg.display().to_string(),
        "--times",
        "0,50 ms",
        "--view",
        "top",
    ]);
    assert!(o.status.success());
    assert!(std::fs::read_to_string(&svg).unwrap().contains("<svg"));
    // Bad arguments: exit 2, nothing written.
    let bad = dir.path().join("bad.png");
    let (o, _) = out(&[
        "render",
        &log.display().to_string(),
        "-o",
        &bad.display().to_string(),
        "--times",
        "-1",
    ]);
    assert_eq!(o.status.code(), Some(2));
    assert!(!bad.exists());
}

#[test]
fn check_shows_the_solver_settings_each_file_resolves_to() {
    let dir = tempfile::tempdir().unwrap();
    let f = dir.path().join("strike.yaml");
    std::fs::write(
        &f,
        "pedestrian: {model: dummy}\nvehicle: {preset: generic-sedan, speed: 40 km/h, braking: 0.7 g}\nintegrator: {duration: 5 s}\n",
    )
    .unwrap();
    let (o, text) = out(&["check", f.to_str().unwrap()]);
    assert!(o.status.success());
    let line = text
        .lines()
        .find(|l| l.contains("\tintegrator: "))
        .expect("a settings line");
    for want in [
        "dt 1 ms",
        "substeps 4",
        "PGS iterations 8",
        "contacts 4000 Hz at damping ratio 1",
        "prediction 40 mm",
        "duration 5 s",
        "solver phases adaptive",
        "vehicle defaults, those of the E9 validation: pgs_iterations, contact_frequency, contact_damping_ratio, prediction_distance",
    ] {
        assert!(line.contains(want), "{want}: {line}");
    }
    // A shipped E9 file states every one: no defaults named.
    let (_, text) = out(&["check", &shipped("scenarios/paper/e9-scenario-1.yaml")]);
    let line = text.lines().find(|l| l.contains("\tintegrator: ")).unwrap();
    assert!(
        line.contains("PGS iterations 8") && !line.contains("vehicle defaults"),
        "{line}"
    );
    // Without a vehicle the solver phases do nothing, and the line does not name them.
    let (_, text) = out(&[
        "check",
        &shipped("scenarios/paper/e8-launch-speed-puck.yaml"),
    ]);
    let line = text.lines().find(|l| l.contains("\tintegrator: ")).unwrap();
    assert!(!line.contains("solver phases"), "{line}");
}

/// A puck run's storyboard states the ground's friction and no vehicle's (issue 25: "vehicle mu 0.5"
/// from the pair's default, with no vehicle in the run), and the plan line counts steps as an integer
/// (it printed `6.000e4`).
#[test]
fn a_puck_storyboard_names_no_vehicle_and_the_plan_counts_steps() {
    let dir = tempfile::tempdir().unwrap();
    let out_dir = dir.path().join("out");
    let o = bin()
        .arg("run")
        .arg(shipped("scenarios/examples/puck-throw-imperial.yaml"))
        .arg("-o")
        .arg(&out_dir)
        .output()
        .unwrap();
    assert!(o.status.success(), "{}", String::from_utf8_lossy(&o.stderr));
    let err = String::from_utf8_lossy(&o.stderr);
    // 20 s at dt 1 ms: 20 000 fixed steps.
    assert!(err.contains("at most 20000 steps;"), "{err}");

    let svg = dir.path().join("board.svg");
    let log = out_dir.join("puck-throw-imperial.mcap");
    let (o, _) = out(&[
        "render",
        &log.display().to_string(),
        "-o",
        &svg.display().to_string(),
    ]);
    assert!(o.status.success(), "{}", String::from_utf8_lossy(&o.stderr));
    let text = std::fs::read_to_string(&svg).unwrap();
    assert!(
        text.contains("ground mu 0.45"),
        "the title states the ground's friction"
    );
    assert!(!text.contains("vehicle mu"), "no vehicle in a puck run");
    // An imperial file's storyboard speaks feet and pounds throughout: the title, each panel's position
    // and the scale bar (issue 25: "x in m" beside "lb").
    let labels: Vec<&str> = text.lines().map(str::trim).collect();
    assert!(text.contains(" lb") && labels.contains(&"3 ft"), "{text}");
    let positions: Vec<&&str> = labels.iter().filter(|l| l.starts_with("x = ")).collect();
    assert!(
        !positions.is_empty() && positions.iter().all(|l| l.ends_with(" ft")),
        "{positions:?}"
    );
    assert!(!labels.contains(&"1 m") && !text.contains(" m/s"), "{text}");
}

//! Validation as distributions (issue 26, item 3; docs/head-strike.md): the side-on sedan strike at 40 km/h
//! with what the cadaver tests did not fix sampled as an ensemble — the lead leg, the step phase
//! (`pose.stride`) and each arm's placement within normal gait (shoulder and elbow flexion) —
//! `scenarios/validation/side-on-sedan-40kmh-gait-ensemble.yaml` (rigid front) and `…-zones.yaml` (the
//! compliant front zones on), 40 members each, against Paas, Östh & Davidsson 2015's five PMHS at 40 km/h
//! (small sedan-like front) and the other published sedan PMHS tests (tests/side_on_validation.rs gives
//! the sources).
//!
//! Definitions (from the run's metrics, `src/run/impact.rs`):
//! - a member is *propped* when its head's speed relative to the vehicle at its first vehicle contact is
//!   below [`PROP_SPEED_RATIO`] of the vehicle's impact speed, or its head never touches the vehicle in
//!   the run: its trunk came to rest on the struck arm (Paas 2015's propped subject arrived at < 1 m/s,
//!   < 0.09 of 11.1 m/s; the others at 0.78–1.31).
//! - the published share of propped subjects is 1 of 5; its Clopper–Pearson 95 % interval is
//!   0.005–0.716 ([`clopper_pearson`]). The model's share must lie inside it.
//! - the continuous figures (head speed over the impact speed of the members not propped; head contact time
//!   after the first contact, head WAD, and the elbow's and the shoulder's lead on the head, over the
//!   members whose head touched the vehicle) hold when the model's median lies within the published
//!   tests' min–max; the interquartile range is printed beside it.
//!
//! `distributions_meet_what_holds` asserts the comparisons of [`HOLDS`]; `distributions_meet_the_misses`
//! (ignored) asserts the others, with the measured numbers in its reason, and passes when the model reaches
//! them. Never tuned: the sampling ranges come from gait data, not from these figures.
//! 80 runs of 1.5 s: about 30 s of CPU (2026-12-22).

use crate::common;
use common::median;
use pedimpact::batch::RunResult;
use pedimpact::report::ensemble::percentile;
use std::path::Path;

const FILES: [&str; 2] = [
    "side-on-sedan-40kmh-gait-ensemble.yaml",
    "side-on-sedan-40kmh-gait-ensemble-zones.yaml",
];

/// Below this head speed relative to the vehicle, over the impact speed, a member is propped.
const PROP_SPEED_RATIO: f64 = 0.2;
/// Paas 2015: 1 of 5 subjects propped.
const PUBLISHED_PROPPED: (u64, u64) = (1, 5);

/// The comparisons that hold, per file: `distributions_meet_what_holds` asserts them.
/// Measured 2026-12-22 (docs/head-strike.md): rigid front — propped 3 of 40 (0.075), WAD 2.152 m, elbow
/// lead 0.056 s hold; head speed 0.580 of the impact speed (not propped), head contact 0.169 s, shoulder
/// lead −∞ (the shoulder touched before the head in fewer than half) miss. Zones on — propped 1 of 40
/// (0.025), WAD 1.967 m, elbow lead 0.054 s, shoulder lead 0.007 s hold; head speed 0.578, head contact
/// 0.152 s miss.
const HOLDS: [(&str, &[&str]); 2] = [
    (
        "side-on-sedan-40kmh-gait-ensemble.yaml",
        &["propped share", "head WAD, m", "elbow lead on the head, s"],
    ),
    (
        "side-on-sedan-40kmh-gait-ensemble-zones.yaml",
        &[
            "propped share",
            "head WAD, m",
            "elbow lead on the head, s",
            "shoulder lead on the head, s",
        ],
    ),
];

/// The published ranges (min–max of the tests; tests/side_on_validation.rs gives the sources).
const HEAD_SPEED: (f64, f64) = (0.78, 1.31);
const HEAD_TIME_S: (f64, f64) = (0.120, 0.148);
const HEAD_WAD_M: (f64, f64) = (1.70, 2.25);
const ELBOW_LEAD_S: (f64, f64) = (0.037, 0.058);
const SHOULDER_LEAD_S: (f64, f64) = (0.006, 0.023);

fn metric(r: &RunResult, name: &str) -> f64 {
    r.metrics
        .iter()
        .find(|m| m.name == name)
        .map_or(f64::NAN, |m| m.value)
}

/// P(X ≤ k) for X ~ Binomial(n, p).
fn binomial_cdf(k: u64, n: u64, p: f64) -> f64 {
    let mut term = (1.0 - p).powi(n as i32);
    let mut sum = term;
    for i in 0..k {
        term *= (n - i) as f64 / (i + 1) as f64 * p / (1.0 - p);
        sum += term;
    }
    sum
}

/// The Clopper–Pearson (exact) 95 % interval of a binomial share `k` of `n`, by bisection on the CDF.
fn clopper_pearson(k: u64, n: u64) -> (f64, f64) {
    let solve = |f: &dyn Fn(f64) -> f64| {
        // f is increasing in p on (0, 1); find f(p) = 0.
        let (mut lo, mut hi) = (0.0f64, 1.0f64);
        for _ in 0..200 {
            let mid = 0.5 * (lo + hi);
            if f(mid) > 0.0 {
                hi = mid;
            } else {
                lo = mid;
            }
        }
        0.5 * (lo + hi)
    };
    let lower = if k == 0 {
        0.0
    } else {
        // P(X ≥ k) = 0.025
        solve(&|p| (1.0 - binomial_cdf(k - 1, n, p)) - 0.025)
    };
    let upper = if k == n {
        1.0
    } else {
        // P(X ≤ k) = 0.025 (decreasing in p)
        solve(&|p| 0.025 - binomial_cdf(k, n, p))
    };
    (lower, upper)
}

/// One comparison of the model's distribution with a published figure.
#[derive(Debug)]
struct Comparison {
    quantity: &'static str,
    /// The model's figure (a share or a median) and its interquartile range (NaN for a share).
    ours: f64,
    q1: f64,
    q3: f64,
    /// The published interval.
    lo: f64,
    hi: f64,
    holds: bool,
}

fn compare(quantity: &'static str, x: &[f64], (lo, hi): (f64, f64)) -> Comparison {
    let finite: Vec<f64> = x.to_vec();
    let ours = median(finite.clone());
    Comparison {
        quantity,
        ours,
        q1: percentile(&finite, 25.0),
        q3: percentile(&finite, 75.0),
        lo,
        hi,
        holds: (lo..=hi).contains(&ours),
    }
}

/// Whether a member is propped (module doc).
fn is_propped(r: &RunResult) -> bool {
    let head_s = metric(r, "head_vehicle_contact_time_s");
    !head_s.is_finite()
        || metric(r, "head_vehicle_relative_speed_mps") / metric(r, "vehicle_impact_speed_mps")
            < PROP_SPEED_RATIO
}

/// How long before the head the part whose first vehicle contact is at `part_s` touched the vehicle, s;
/// −∞ if it had not by then.
fn lead_s(head_s: f64, part_s: f64) -> f64 {
    if part_s <= head_s {
        head_s - part_s
    } else {
        f64::NEG_INFINITY
    }
}

/// Runs `file` (scenarios/validation/) and compares its distribution with the published figures.
fn comparisons(file: &str) -> Vec<Comparison> {
    let results = common::shipped(&format!("scenarios/validation/{file}"));
    let n = results.len();
    let (mut propped, mut speed, mut time, mut wad, mut elbow, mut shoulder) =
        (0u64, vec![], vec![], vec![], vec![], vec![]);
    let mut worst_health_m = 0.0f64;
    for r in &results {
        worst_health_m = [
            "max_joint_gap_m",
            "max_penetration_ground_m",
            "max_penetration_vehicle_m",
            "max_penetration_self_m",
        ]
        .iter()
        .map(|m| metric(r, m))
        .fold(worst_health_m, f64::max);
        let head_s = metric(r, "head_vehicle_contact_time_s");
        if !head_s.is_finite() {
            propped += 1;
            continue;
        }
        let ratio =
            metric(r, "head_vehicle_relative_speed_mps") / metric(r, "vehicle_impact_speed_mps");
        if ratio < PROP_SPEED_RATIO {
            propped += 1;
        } else {
            speed.push(ratio);
        }
        time.push(head_s - metric(r, "impact_time_s"));
        wad.push(metric(r, "head_wad_m"));
        elbow.push(lead_s(head_s, metric(r, "elbow_vehicle_contact_time_s")));
        shoulder.push(lead_s(head_s, metric(r, "shoulder_vehicle_contact_time_s")));
    }
    assert!(
        worst_health_m <= 0.010,
        "{file}: worst penetration or joint gap {:.1} mm > 10 mm",
        1e3 * worst_health_m
    );
    let (lo, hi) = clopper_pearson(PUBLISHED_PROPPED.0, PUBLISHED_PROPPED.1);
    let share = propped as f64 / n as f64;
    let (mlo, mhi) = clopper_pearson(propped, n as u64);
    println!(
        "{file}: {n} members; propped {propped} ({share:.3}, the model's own 95 % interval {mlo:.3}-{mhi:.3}); \
         published 1 of 5, Clopper-Pearson 95 % {lo:.3}-{hi:.3}; worst health {:.1} mm",
        1e3 * worst_health_m
    );
    let c = vec![
        Comparison {
            quantity: "propped share",
            ours: share,
            q1: f64::NAN,
            q3: f64::NAN,
            lo,
            hi,
            holds: (lo..=hi).contains(&share),
        },
        compare("head speed / impact speed, not propped", &speed, HEAD_SPEED),
        compare(
            "head contact time after the first contact, s",
            &time,
            HEAD_TIME_S,
        ),
        compare("head WAD, m", &wad, HEAD_WAD_M),
        compare("elbow lead on the head, s", &elbow, ELBOW_LEAD_S),
        compare("shoulder lead on the head, s", &shoulder, SHOULDER_LEAD_S),
    ];
    let led = |x: &[f64]| x.iter().filter(|v| v.is_finite()).count();
    println!(
        "{file}: elbow before the head in {} of {}, shoulder in {}; propped with the right leg forward {}, \
         with the left {}",
        led(&elbow),
        elbow.len(),
        led(&shoulder),
        results
            .iter()
            .filter(|r| r.run_id.contains("lead_leg=right") && is_propped(r))
            .count(),
        results
            .iter()
            .filter(|r| r.run_id.contains("lead_leg=left") && is_propped(r))
            .count()
    );
    for x in &c {
        println!(
            "{file}: {}: ours {:.3} (IQR {:.3}-{:.3}), published {:.3}-{:.3} [{}]",
            x.quantity,
            x.ours,
            x.q1,
            x.q3,
            x.lo,
            x.hi,
            if x.holds { "within" } else { "OUTSIDE" }
        );
    }
    c
}

fn holds_of(file: &str) -> &'static [&'static str] {
    HOLDS.iter().find(|(f, _)| *f == file).expect("listed").1
}

#[test]
fn clopper_pearson_of_one_in_five() {
    let (lo, hi) = clopper_pearson(1, 5);
    assert!(
        (lo - 0.00505).abs() < 5e-5 && (hi - 0.71642).abs() < 5e-5,
        "{lo} {hi}"
    );
    let (lo, hi) = clopper_pearson(0, 20);
    assert!(lo == 0.0 && (hi - 0.16843).abs() < 5e-5, "{lo} {hi}");
}

#[test]
fn distributions_meet_what_holds() {
    let mut fails = Vec::new();
    for file in FILES {
        for c in comparisons(file) {
            if holds_of(file).contains(&c.quantity) && !c.holds {
                fails.push(format!(
                    "{file}: {} {:.3} outside {:.3}-{:.3}",
                    c.quantity, c.ours, c.lo, c.hi
                ));
            }
        }
    }
    assert!(fails.is_empty(), "{}", fails.join("\n"));
}

#[test]
#[ignore = "misses (2026-12-22): head speed/impact speed of the members not propped 0.580 (rigid) and 0.578 (zones) vs 0.78-1.31; head contact 0.169 s and 0.152 s vs 0.120-0.148 s; rigid shoulder lead median -inf (before the head in under half) vs 0.006-0.023 s"]
fn distributions_meet_the_misses() {
    let mut fails = Vec::new();
    for file in FILES {
        for c in comparisons(file) {
            if !holds_of(file).contains(&c.quantity) && !c.holds {
                fails.push(format!(
                    "{file}: {} {:.3} outside {:.3}-{:.3}",
                    c.quantity, c.ours, c.lo, c.hi
                ));
            }
        }
    }
    assert!(fails.is_empty(), "{}", fails.join("\n"));
}

/// The step-phase knob the ensembles sample (`pedestrian.pose.stride`): each thigh turns by the stride
/// from the vertical, each foot stays as flat as standing's (the ankle turns by the same angle) with both
/// soles on the ground, the default is 15° exactly, and a stride outside 0–20° or with another base than
/// walking is refused, naming the field.
#[test]
fn stride_turns_the_thighs_and_keeps_both_soles_flat() {
    use pedimpact::dummy::pose::segment_lowest_z;
    use pedimpact::{model, scenario};
    let dummy = |pose: &str| {
        let text = format!("pedestrian: {{model: dummy, pose: {pose}}}\n");
        let m = model::compile(&scenario::load_str(Path::new("t.yaml"), &text).expect("loads")[0]);
        let model::PedestrianModel::Dummy(d) = m.pedestrian else {
            panic!("a dummy")
        };
        d
    };
    let tilt_deg = |q: rapier3d_f64::math::Rotation| {
        let z = q * rapier3d_f64::math::Vector::new(0.0, 0.0, 1.0);
        z.z.clamp(-1.0, 1.0).acos().to_degrees()
    };
    let standing = dummy("standing");
    for stride in [5.0, 12.5, 20.0] {
        let d = dummy(&format!("{{base: walking, stride: {stride} deg}}"));
        for (s, p) in d.body.segments.iter().zip(&d.initial_poses) {
            if s.name.starts_with("thigh") {
                assert!(
                    (tilt_deg(p.rotation) - stride).abs() < 1e-6,
                    "{}: {} deg",
                    s.name,
                    tilt_deg(p.rotation)
                );
            }
            if s.name.starts_with("foot") {
                let k = standing.body.segment(&s.name).unwrap();
                let flat = standing.initial_poses[k].rotation;
                assert!(
                    p.rotation.angle_between(flat) < 1e-6,
                    "{}: turned {} rad from standing's",
                    s.name,
                    p.rotation.angle_between(flat)
                );
                assert!(
                    segment_lowest_z(s, p).abs() < 1e-6,
                    "{}: sole {} m off the ground",
                    s.name,
                    segment_lowest_z(s, p)
                );
            }
        }
    }
    let default = dummy("walking");
    let fifteen = dummy("{base: walking, stride: 15 deg}");
    for (a, b) in default.initial_poses.iter().zip(&fifteen.initial_poses) {
        assert!(
            (a.translation - b.translation).length() < 1e-12
                && a.rotation.angle_between(b.rotation) < 1e-9,
            "the default stride is 15 deg"
        );
    }
    for (pose, want) in [
        ("{base: standing, stride: 10 deg}", "pedestrian.pose.stride"),
        ("{base: walking, stride: 25 deg}", "pedestrian.pose.stride"),
    ] {
        let text = format!("pedestrian: {{model: dummy, pose: {pose}}}\n");
        let e = scenario::load_str(Path::new("t.yaml"), &text)
            .expect_err("refused")
            .to_string();
        assert!(e.contains(want), "{pose}: {e}");
    }
}

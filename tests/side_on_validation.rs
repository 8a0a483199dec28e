//! Side-on strikes at 40 km/h in the cadaver-test configuration (issue 15): the files of
//! `scenarios/validation/` (generic sedan and SUV fronts, the default adult in `pose: walking` with the
//! struck-side leg rearward; the sedan with `knees: lateral_bending`; and the sedan with both literature
//! joint options, `joint_moments: passive` and `knees: lateral_bending`), 20 members each, run through the
//! library.
//!
//! What is checked, and why (docs/validation-kinematics.md, docs/side-on-cause.md):
//! - every member's head strikes the vehicle, and the median head contact comes before 0.3 s after the
//!   first contact: the failure this issue measured was a body that inverted over the car with the head
//!   reaching it 0.9–1.1 s after the first contact, or never (sedan, 2 of 10 members; SUV, every member);
//! - solver health as E9: no member over 10 mm of penetration or joint gap;
//! - the sedan's medians against the published full-scale PMHS tests with sedan fronts at 40 km/h, side-on,
//!   mid-gait ([`SEDAN_PMHS`]): head contact time, head wrap-around distance, head speed relative to the
//!   vehicle at contact, and how long before the head the elbow and the shoulder touched the car (the
//!   contact sequence), each within the range of the published tests (the sources' own scatter) — except
//!   the [`OPEN_GAPS`], which must stay outside until the model reaches them (then they leave the list);
//! - the SUV's median head contact comes earlier than the sedan's (real-world reconstructions: SUV/MPV
//!   head strikes earlier than sedans, p < 0.05). No SUV PMHS figure was retrieved, so none is asserted.
//! Every published-range comparison is printed; the test fails when the misses are not exactly the open gaps.
//! 80 runs of 1.5 s: 10 s of wall time on 2 cores here (2026-12-20).
use crate::common;
use common::median;
use pedimpact::batch::RunResult;

fn metric(r: &RunResult, name: &str) -> f64 {
    r.metrics
        .iter()
        .find(|m| m.name == name)
        .map(|m| m.value)
        .unwrap_or(f64::NAN)
}

/// A published range for one of a configuration's medians: the span of the cited tests' values (their own
/// scatter), in the unit of the quantity.
struct PublishedRange {
    quantity: &'static str,
    lo: f64,
    hi: f64,
    /// The tests and their values, as read (docs/validation-kinematics.md gives the references).
    source: &'static str,
}

/// Full-scale PMHS tests with sedan fronts at 40 km/h, struck side-on in mid-gait (docs/validation-kinematics.md,
/// "Published figures"). Read from two literature summaries that quote the papers' full texts, not from the
/// papers themselves (the stored corpus holds neither paper).
const SEDAN_PMHS: [PublishedRange; 5] = [
    PublishedRange {
        quantity: "head contact time after the first contact, s",
        lo: 0.120,
        hi: 0.148,
        source: "Forman et al. 2015 (generic sedan buck, 3 PMHS): 135-141 ms; Paas et al. 2012 (small \
                 sedan, 3 PMHS at 40 km/h): 120, 142, 148 ms",
    },
    PublishedRange {
        quantity: "head WAD, m",
        lo: 1.70,
        hi: 2.25,
        source: "Forman et al. 2015: 2.175-2.200 m; Paas et al. 2012: 2.00 m; Paas, Osth & Davidsson 2015 \
                 (small hatchback, 5 PMHS, 1.54-1.79 m): 2.00, 1.70, 2.25, 2.02, 1.92 m",
    },
    PublishedRange {
        quantity: "head speed relative to the vehicle at contact / impact speed",
        lo: 0.78,
        hi: 1.31,
        source: "Paas, Osth & Davidsson 2015: 11.0, 8.7, 14.5, 11.8 m/s at 40 km/h (0.78-1.31) in the 4 \
                 subjects whose head struck (the fifth, <1 m/s, was propped by its upper arm)",
    },
    PublishedRange {
        quantity: "elbow contact before the head contact, s",
        lo: 0.037,
        hi: 0.058,
        source: "Paas, Osth & Davidsson 2015: 37-58 ms (5 PMHS); Paas et al. 2012 at 40 km/h: 120-74, \
                 142-104, 148-111 = 46, 38, 37 ms",
    },
    PublishedRange {
        quantity: "shoulder contact before the head contact, s",
        lo: 0.006,
        hi: 0.023,
        source: "Paas et al. 2012 at 40 km/h: 120-114, 142-134, 148-129 = 6, 8, 19 ms; Paas, Osth & \
                 Davidsson 2015: at most 23 ms",
    },
];

/// The published ranges this dummy does not meet yet (issue 15, open; docs/side-on-cause.md, "Session 4",
/// measures why: the struck-side arm, swung forward in the walking stance, ends up across the hood under the
/// face and the head lands on it, and the hinge knees keep the wrap slow; "Session 6": the trunk rests on
/// the elbow and the shoulder has not reached the car when the head does). Strict: the test fails when one
/// of them comes within its range (remove it here) and when any other misses.
const OPEN_GAPS: &[&str] = &[
    "head contact time after the first contact, s",
    "head speed relative to the vehicle at contact / impact speed",
    "elbow contact before the head contact, s",
    "shoulder contact before the head contact, s",
];

/// The same for `side-on-sedan-40kmh-lateral-knees.yaml` (the sedan file with `knees: lateral_bending`):
/// the head contact time and the elbow's lead come inside their ranges, the head speed and the shoulder's
/// lead do not.
const OPEN_GAPS_LATERAL_KNEES: &[&str] = &[
    "head speed relative to the vehicle at contact / impact speed",
    "shoulder contact before the head contact, s",
];

/// The same for `side-on-sedan-40kmh-literature-joints.yaml` (the sedan file with `joint_moments: passive`
/// and `knees: lateral_bending`): as the lateral-knees file.
const OPEN_GAPS_LITERATURE_JOINTS: &[&str] = &[
    "head speed relative to the vehicle at contact / impact speed",
    "shoulder contact before the head contact, s",
];

/// Head contact time after the first contact (s), head WAD (m), head speed relative to the vehicle over
/// the vehicle's impact speed, and how long before the head the elbow and the shoulder touched the vehicle
/// (s; −∞ for a member whose elbow or shoulder had not touched it when the head did), of every member with
/// a head contact; and the number without one.
struct HeadStrikes {
    time_s: Vec<f64>,
    wad_m: Vec<f64>,
    relative_speed_ratio: Vec<f64>,
    elbow_lead_s: Vec<f64>,
    shoulder_lead_s: Vec<f64>,
    missing: usize,
}

/// How long before the head contact (time `head_s`, s) the part whose first vehicle contact time is
/// `part_s` touched the vehicle, s; −∞ if it had not touched it by then (NaN: never).
fn lead_s(head_s: f64, part_s: f64) -> f64 {
    if part_s <= head_s {
        head_s - part_s
    } else {
        f64::NEG_INFINITY
    }
}

fn head_strikes(results: &[RunResult]) -> HeadStrikes {
    let mut h = HeadStrikes {
        time_s: vec![],
        wad_m: vec![],
        relative_speed_ratio: vec![],
        elbow_lead_s: vec![],
        shoulder_lead_s: vec![],
        missing: 0,
    };
    for r in results {
        let t = metric(r, "head_vehicle_contact_time_s") - metric(r, "impact_time_s");
        if !t.is_finite() {
            h.missing += 1;
            continue;
        }
        h.time_s.push(t);
        h.wad_m.push(metric(r, "head_wad_m"));
        h.relative_speed_ratio.push(
            metric(r, "head_vehicle_relative_speed_mps") / metric(r, "vehicle_impact_speed_mps"),
        );
        let head_s = metric(r, "head_vehicle_contact_time_s");
        h.elbow_lead_s
            .push(lead_s(head_s, metric(r, "elbow_vehicle_contact_time_s")));
        h.shoulder_lead_s
            .push(lead_s(head_s, metric(r, "shoulder_vehicle_contact_time_s")));
    }
    h
}

/// One configuration's run: its head strikes and its worst penetration or joint gap, m.
struct Configuration {
    members: usize,
    head: HeadStrikes,
    worst_health_m: f64,
}

fn run(file: &str) -> Configuration {
    let results = common::shipped(&format!("scenarios/validation/{file}"));
    assert!(results.len() >= 5, "{file}: ensembles of at least 5");
    let worst_health_m = results
        .iter()
        .map(|r| {
            [
                "max_joint_gap_m",
                "max_penetration_ground_m",
                "max_penetration_vehicle_m",
                "max_penetration_self_m",
            ]
            .iter()
            .map(|m| metric(r, m))
            .fold(0.0, f64::max)
        })
        .fold(0.0, f64::max);
    Configuration {
        members: results.len(),
        head: head_strikes(&results),
        worst_health_m,
    }
}

fn range_text(x: &[f64], digits: usize) -> String {
    let lo = x.iter().cloned().fold(f64::INFINITY, f64::min);
    let hi = x.iter().cloned().fold(f64::NEG_INFINITY, f64::max);
    format!(
        "{:.*} (range {:.*}-{:.*})",
        digits,
        median(x.to_vec()),
        digits,
        lo,
        digits,
        hi
    )
}

/// Runs `file` and prints its figures; checks that every member's head strikes the vehicle, that the
/// median head contact comes before 0.3 s and that the solver health is E9's. Returns the medians in
/// [`SEDAN_PMHS`] order: head contact time after the first contact (s), head WAD (m), head speed relative
/// to the vehicle over the impact speed, elbow and shoulder contact before the head contact (s).
fn checked_medians(file: &str) -> [f64; 5] {
    let c = run(file);
    let h = &c.head;
    println!(
        "{file}: {} members, {} without a head contact; median head contact {} s after the first \
         contact, head WAD {} m, head speed relative to the vehicle {} of its impact speed; worst \
         penetration or joint gap {:.1} mm",
        c.members,
        h.missing,
        range_text(&h.time_s, 3),
        range_text(&h.wad_m, 3),
        range_text(&h.relative_speed_ratio, 2),
        1000.0 * c.worst_health_m
    );
    let led = |x: &[f64]| x.iter().filter(|v| v.is_finite()).count();
    println!(
        "{file}: elbow before the head in {} of {} members (median lead {:.3} s), shoulder before the \
         head in {} (median lead {:.3} s)",
        led(&h.elbow_lead_s),
        h.time_s.len(),
        median(h.elbow_lead_s.clone()),
        led(&h.shoulder_lead_s),
        median(h.shoulder_lead_s.clone())
    );
    assert_eq!(
        h.missing, 0,
        "{file}: every member's head strikes the vehicle"
    );
    let t = median(h.time_s.clone());
    assert!(
        t < 0.3,
        "{file}: median head contact {t:.3} s after the first contact (the inverted body of issue 15 \
         reached the car at 0.9-1.1 s)"
    );
    assert!(
        c.worst_health_m <= 0.010,
        "{file}: worst penetration or joint gap {:.1} mm > 10 mm",
        1000.0 * c.worst_health_m
    );
    [
        t,
        median(h.wad_m.clone()),
        median(h.relative_speed_ratio.clone()),
        median(h.elbow_lead_s.clone()),
        median(h.shoulder_lead_s.clone()),
    ]
}

/// The [`SEDAN_PMHS`] quantities that `medians` (as [`checked_medians`] returns them) fall outside,
/// printing each comparison under `label`.
fn sedan_misses(label: &str, medians: [f64; 5]) -> Vec<&'static str> {
    let mut misses = Vec::new();
    for (p, ours) in SEDAN_PMHS.iter().zip(medians) {
        let verdict = if (p.lo..=p.hi).contains(&ours) {
            "within"
        } else {
            misses.push(p.quantity);
            "OUTSIDE"
        };
        println!(
            "{label} {}: ours {ours:.3}, published {:.3}-{:.3} [{verdict}] ({})",
            p.quantity, p.lo, p.hi, p.source
        );
    }
    misses
}

#[test]
fn side_on_strikes_at_40_kmh_put_the_head_on_the_vehicle_during_the_wrap() {
    let sedan = checked_medians("side-on-sedan-40kmh.yaml");
    let suv = checked_medians("side-on-suv-40kmh.yaml");
    let mut misses = sedan_misses("sedan", sedan);
    if suv[0] >= sedan[0] {
        misses.push("SUV head contact earlier than the sedan's (Li et al. 2021)");
    }
    println!(
        "SUV median head contact {:.3} s vs sedan {:.3} s (Li et al. 2021: SUV/MPV earlier than sedans)",
        suv[0], sedan[0]
    );
    assert_eq!(
        misses,
        OPEN_GAPS,
        "medians outside the published PMHS ranges (printed above; docs/validation-kinematics.md) differ from \
         the open gaps of issue 15"
    );
}

/// The sedan file with the knees' lateral bending (`knees: lateral_bending`), against the same published
/// sedan PMHS ranges, with the same head-strike and health checks.
#[test]
fn side_on_sedan_with_lateral_knees_strikes_the_head_within_the_cadaver_time_range() {
    assert_sedan_file(
        "side-on-sedan-40kmh-lateral-knees.yaml",
        "sedan, lateral knees,",
        OPEN_GAPS_LATERAL_KNEES,
    );
}

/// Runs a sedan file ([`checked_medians`]) and checks that its misses of [`SEDAN_PMHS`] are exactly `gaps`.
fn assert_sedan_file(file: &str, label: &str, gaps: &[&str]) {
    let misses = sedan_misses(label, checked_medians(file));
    assert_eq!(misses, gaps, "{file}: misses differ from its open gaps");
}

/// The sedan file with both literature joint options (`joint_moments: passive`, Anderson & Pandy's passive
/// moments at the lumbar joint, hips, knees and ankles; `knees: lateral_bending`), against the same
/// published sedan PMHS ranges, with the same head-strike and health checks.
#[test]
fn side_on_sedan_with_the_literature_joints_strikes_the_head_within_the_cadaver_time_range() {
    assert_sedan_file(
        "side-on-sedan-40kmh-literature-joints.yaml",
        "sedan, literature joints,",
        OPEN_GAPS_LITERATURE_JOINTS,
    );
}

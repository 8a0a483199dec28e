//! E9's physical plausibility, on the shipped `scenarios/paper/e9-scenario-{1,2,3,4}.yaml` (Table 4's
//! Scenarios 1–4: Crown Victoria strikes the standing dummy, 15–45 mph, 10-member ensembles).
//!
//! Coarser than the shipped sweep: the full 1240 runs take about 13 min on the 2-core VM (1.28 s of CPU a
//! member, measured 2026-12-16; over the ~4 min a test may take), so this test loads the shipped files through the library and keeps every 5th mph
//! (15, 20, …, 45) and the first 5 members of each ensemble (`__m00`…`__m04`): 4 × 7 × 5 = 140 runs,
//! exactly the same runs (same perturbation draws) as in the full sweep. Checks:
//! - the median throw grows with impact speed in every scenario: Spearman ρ ≥ 0.95 over the sweep;
//! - no impact speed lies below Searle's minimum (mu 0.511, SPEC §2's general formula) for the distance from
//!   where the dummy left the vehicle to rest, from the height it left at;
//! - struck from the rear (S1, S3) at ≥ 25 mph, the head's first vehicle contact is on the hood or
//!   windshield in ≥ 90 % of each ensemble's members;
//! - no member's solver health (joint gap, any penetration) exceeds 10 mm;
//! - impulse books over the impact (first contact step → last contact step): the dummy's change of momentum
//!   equals the logged contact impulses on it from the vehicle and the ground plus gravity's (−M g per step
//!   after the support releases; none while held) within 1 %; the vehicle's x momentum change equals minus
//!   the dummy's contact impulse on it plus the braking impulse (−m a dt per step, or −m v in the step that
//!   would cross zero speed: the controller's rule), up to the step before the vehicle stops (after which
//!   its x axis is locked and the lock's impulse is not logged), within 1 %;
//! - the vehicle's stopping distance after separation equals v_sep² / (2 · 0.73 g) within 1 % (members that
//!   leave the vehicle at ≥ 0.5 m/s; a dummy that stays on the stopped vehicle has no such distance).
//! Each property is its own test over the same runs (computed once); failures list every offending member.

use crate::common;
use common::median;
use pedimpact::report::ensemble::{point_id, spearman};
use pedimpact::trace::{
    BodyRole, BodyState, Event, Metric, RunHeader, RunObserver, RunStatus, StepRecord,
};
use pedimpact::{model, run, scenario};
use rayon::prelude::*;
use std::collections::BTreeMap;
use std::path::Path;
use std::sync::OnceLock;

use pedimpact::units::{MPH, STANDARD_GRAVITY_MPS2 as G};
const MU: f64 = 0.511;
const BRAKING: f64 = 0.73 * G;

/// What the books need of every step.
#[derive(Default)]
struct Books {
    vehicle: usize,
    ground: usize,
    /// Dummy segments (pedestrian bodies with mass) and their masses.
    segments: Vec<(usize, f64)>,
    /// Momentum of the dummy and vehicle x velocity at t = 0.
    p0: [f64; 3],
    v0: f64,
    /// Per step: time, dummy momentum, vehicle v_x, external contact impulse on the dummy (vehicle + ground),
    /// contact impulse on the vehicle along x from the dummy, any vehicle–dummy normal impulse.
    steps: Vec<(f64, [f64; 3], f64, [f64; 3], f64, bool)>,
    release_s: Option<f64>,
}

impl Books {
    fn momentum(&self, b: &[BodyState]) -> [f64; 3] {
        let mut p = [0.0; 3];
        for &(i, m) in &self.segments {
            for k in 0..3 {
                p[k] += m * b[i].linvel_mps[k];
            }
        }
        p
    }
}

impl RunObserver for Books {
    fn begin(&mut self, h: &RunHeader, initial: &[BodyState]) -> std::io::Result<()> {
        self.vehicle = h
            .bodies
            .iter()
            .position(|b| b.role == BodyRole::Vehicle)
            .expect("a vehicle");
        self.ground = h
            .bodies
            .iter()
            .position(|b| b.role == BodyRole::Ground)
            .expect("a ground");
        self.segments = (0..h.bodies.len())
            .filter(|&i| h.bodies[i].role == BodyRole::Pedestrian && h.bodies[i].mass_kg > 0.0)
            .map(|i| (i, h.bodies[i].mass_kg))
            .collect();
        self.p0 = self.momentum(initial);
        self.v0 = initial[self.vehicle].linvel_mps[0];
        Ok(())
    }
    fn step(&mut self, r: &StepRecord<'_>) -> std::io::Result<()> {
        let is_seg = |b: u32| self.segments.iter().any(|s| s.0 == b as usize);
        let (mut j_ped, mut j_veh_x, mut touch) = ([0.0; 3], 0.0, false);
        for c in r.contacts {
            // rapier's convention: body2 receives +(n·jn + jt), body1 the opposite.
            let on2: Vec<f64> = (0..3)
                .map(|k| c.normal_impulse_ns * c.normal_world[k] + c.tangent_impulse_world_ns[k])
                .collect();
            let (s1, s2) = (is_seg(c.body1), is_seg(c.body2));
            if s1 == s2 {
                continue; // self-contact (internal) or no dummy
            }
            let (other, sign_on_ped) = if s2 {
                (c.body1 as usize, 1.0)
            } else {
                (c.body2 as usize, -1.0)
            };
            if other != self.vehicle && other != self.ground {
                continue;
            }
            for k in 0..3 {
                j_ped[k] += sign_on_ped * on2[k];
            }
            if other == self.vehicle {
                j_veh_x -= sign_on_ped * on2[0];
                touch |= c.normal_impulse_ns > 0.0;
            }
        }
        let p = self.momentum(r.bodies);
        self.steps.push((
            r.time_nanos as f64 * 1e-9,
            p,
            r.bodies[self.vehicle].linvel_mps[0],
            j_ped,
            j_veh_x,
            touch,
        ));
        Ok(())
    }
    fn event(&mut self, e: &Event) -> std::io::Result<()> {
        if e.kind == "support_released" {
            self.release_s = Some(e.time_s);
        }
        Ok(())
    }
    fn end(&mut self, _: &RunStatus, _: &[Metric]) -> std::io::Result<()> {
        Ok(())
    }
}

/// One member's results.
struct Member {
    scenario: usize,
    run_id: String,
    speed_mps: f64,
    status: RunStatus,
    metrics: BTreeMap<String, f64>,
    /// Relative errors of the dummy's and the vehicle's books, and the window (steps).
    dummy_books: f64,
    vehicle_books: f64,
    window: (usize, usize),
    /// The run's events (kind, time s) in the order the log received them.
    events: Vec<(String, f64)>,
}

impl Member {
    fn m(&self, k: &str) -> Option<f64> {
        self.metrics.get(k).copied()
    }
}

fn books(model: &model::Model, b: &Books, stop_time_s: Option<f64>) -> (f64, f64, (usize, usize)) {
    let dt = model.integrator.dt_s;
    let k = b.steps.iter().position(|s| s.5).expect("an impact");
    let s = b.steps.iter().rposition(|s| s.5).unwrap();
    let (p_before, v_before) = if k == 0 {
        (b.p0, b.v0)
    } else {
        (b.steps[k - 1].1, b.steps[k - 1].2)
    };
    let m_dummy: f64 = b.segments.iter().map(|x| x.1).sum();
    // Dummy: Δp = Σ J_contact + gravity on the steps after the release.
    let mut pred = [0.0; 3];
    for st in &b.steps[k..=s] {
        for i in 0..3 {
            pred[i] += st.3[i];
        }
        if b.release_s.is_some_and(|t| st.0 > t + 1e-12) {
            pred[2] -= m_dummy * model.gravity_mps2 * dt;
        }
    }
    let dp: Vec<f64> = (0..3).map(|i| b.steps[s].1[i] - p_before[i]).collect();
    let err: f64 = (0..3)
        .map(|i| (dp[i] - pred[i]).powi(2))
        .sum::<f64>()
        .sqrt();
    let norm: f64 = dp.iter().map(|x| x * x).sum::<f64>().sqrt();
    let dummy = err / norm;
    // Vehicle: up to the step before it stops (then its x axis is locked and the lock's impulse is not logged).
    let v = model.vehicle.as_ref().unwrap();
    let stop = stop_time_s
        .and_then(|t| b.steps.iter().position(|st| (st.0 - t).abs() < 0.5 * dt))
        .unwrap_or(b.steps.len());
    let e = s.min(stop.saturating_sub(1));
    let j_contact: f64 = b.steps[k..=e].iter().map(|x| x.4).sum();
    // Braking acts from the end of the first-contact step (steps k+1..=e): −m·a·dt, or −m·v/dt·dt in a step
    // that would otherwise cross zero speed (the controller's rule, from the speed before the step).
    let j_brake: f64 = (k + 1..=e)
        .map(|i| {
            let v_prev = b.steps[i - 1].2;
            if v_prev > 0.0 {
                -(v.mass_kg * v.braking_mps2 * dt).min(v.mass_kg * v_prev)
            } else {
                0.0
            }
        })
        .sum();
    let lhs = v.mass_kg * (b.steps[e].2 - v_before);
    let vehicle = (lhs - (j_contact + j_brake)) / lhs.abs();
    (dummy, vehicle, (k + 1, s + 1))
}

fn members() -> &'static Vec<Member> {
    static M: OnceLock<Vec<Member>> = OnceLock::new();
    M.get_or_init(|| {
        let root = Path::new(env!("CARGO_MANIFEST_DIR"));
        let mut specs = Vec::new();
        for n in 1..=4 {
            let path = root.join(format!("scenarios/paper/e9-scenario-{n}.yaml"));
            let runs = scenario::load(&path).expect("shipped E9 scenario loads");
            assert_eq!(runs.len(), 310, "31 speeds × 10 members");
            for r in runs {
                let keep_speed = (15..=45)
                    .step_by(5)
                    .any(|v| r.run_id.contains(&format!("speed={v}mph__")));
                let member: usize = r.run_id.rsplit_once("__m").unwrap().1.parse().unwrap();
                if keep_speed && member < 5 {
                    specs.push((n, r));
                }
            }
        }
        assert_eq!(specs.len(), 140);
        let t = std::time::Instant::now();
        let out: Vec<Member> = specs
            .par_iter()
            .map(|(n, spec)| {
                let model = model::compile(spec);
                let mut b = Books::default();
                let o = run::simulate(&model, &mut b).expect("run");
                let stop = o
                    .metrics
                    .iter()
                    .find(|m| m.name == "vehicle_stop_time_s")
                    .map(|m| m.value);
                let (dummy_books, vehicle_books, window) = books(&model, &b, stop);
                Member {
                    scenario: *n,
                    run_id: spec.run_id.clone(),
                    speed_mps: model.vehicle.as_ref().unwrap().speed_mps,
                    status: o.status,
                    metrics: o
                        .metrics
                        .iter()
                        .map(|m| (m.name.clone(), m.value))
                        .collect(),
                    dummy_books,
                    vehicle_books,
                    window,
                    events: o
                        .events
                        .iter()
                        .map(|e| (e.kind.clone(), e.time_s))
                        .collect(),
                }
            })
            .collect();
        eprintln!("140 E9 runs in {:.1} s", t.elapsed().as_secs_f64());
        out
    })
}

/// Ensembles of one scenario: point id → members, by speed.
fn ensembles(n: usize) -> Vec<(String, Vec<&'static Member>)> {
    let mut e: BTreeMap<String, Vec<&Member>> = BTreeMap::new();
    for m in members().iter().filter(|m| m.scenario == n) {
        e.entry(point_id(&m.run_id).to_string())
            .or_default()
            .push(m);
    }
    let mut v: Vec<_> = e.into_iter().collect();
    v.sort_by(|a, b| a.1[0].speed_mps.total_cmp(&b.1[0].speed_mps));
    v
}

/// The log's `/events` must not go back in time (Foxglove and the MCAP checker read it in log-time order),
/// although the first vehicle contact is dated inside its step and the rest event to the start of its hold,
/// 0.1 s before the step that finds it.
#[test]
fn events_are_written_in_time_order() {
    let bad: Vec<String> = members()
        .iter()
        .filter(|m| m.events.windows(2).any(|w| w[1].1 < w[0].1))
        .map(|m| format!("{}: {:?}", m.run_id, m.events))
        .collect();
    assert!(bad.is_empty(), "{} members: {bad:#?}", bad.len());
    assert!(members()
        .iter()
        .all(|m| m.events.iter().any(|e| e.0 == "rest")));
}

#[test]
fn every_member_comes_to_rest() {
    let bad: Vec<String> = members()
        .iter()
        .filter(|m| m.status != RunStatus::Rest)
        .map(|m| format!("{} {:?}", m.run_id, m.status))
        .collect();
    assert!(bad.is_empty(), "not at rest: {bad:?}");
}

#[test]
fn median_throw_grows_with_speed() {
    let mut fails = vec![];
    for n in 1..=4 {
        let (mut xs, mut ys) = (vec![], vec![]);
        for (_, ms) in ensembles(n) {
            xs.push(median(ms.iter().map(|m| m.speed_mps).collect()));
            ys.push(median(
                ms.iter().filter_map(|m| m.m("throw_distance_m")).collect(),
            ));
        }
        let rho = spearman(&xs, &ys).unwrap();
        let line: Vec<String> = xs
            .iter()
            .zip(&ys)
            .map(|(v, d)| format!("{:.0} mph {d:.2} m", v / MPH))
            .collect();
        eprintln!("S{n}: median throw {}; Spearman {rho:.4}", line.join(", "));
        if rho < 0.95 {
            fails.push(format!(
                "S{n}: Spearman {rho:.4} < 0.95 ({})",
                line.join(", ")
            ));
        }
    }
    assert!(fails.is_empty(), "{fails:#?}");
}

/// Searle's minimum launch speed for a launch-to-rest distance `s` from launch height `h` (SPEC §2: the
/// general v = √(2 mu g (s − mu h)) / (cosθ + mu sinθ), minimised over θ), m/s.
fn searle_v_min(s: f64, h: f64) -> f64 {
    pedimpact::report::closed_form::searle_min_speed_from_height(s, h, MU, G)
}

/// Searle's minimum is a lower bound for a pedestrian launched by the impact: launched at no more than the
/// impact speed, it cannot travel farther than s from its launch point at height h. So a member that left
/// the vehicle is checked from where and how high it left (`throw_from_separation_m`,
/// `separation_com_z_m`); one still on the vehicle at rest against its whole throw from h = 0. The plain
/// bracket of the report and the paper (s = the throw from the impact position, h = 0) is printed, not
/// asserted: a dummy that rides the hood travels there at the hood's friction less its slope (measured
/// on a 16 mph side strike: its speed fell from the car's 7.15 m/s to 4.07 m/s in the 0.87 s it rode the
/// hood, 3.5 m/s² or 0.36 g, against the ground's 0.511 g), and every dummy leaves the vehicle from
/// its hood or above, so that bracket is not a bound for them. Full sweep before the shoulder girdle: 12 of
/// 1240 members below the plain bracket (10 carried and dropped at 15–16 mph, a 43 mph throw and a 44 mph
/// vault, leaving at COM heights of 1.18–1.41 m), one below the bound from the launch point and height.
/// Full sweep with the girdle (2026-12-16): 25 below the plain bracket and **11 below the bound from the
/// launch point**, all rear strikes thrown at 32–43 mph (S1, S3), by 1–8 % of the speed; none of them is
/// among this test's 140 members (README "Status", docs/side-on-cause.md).
#[test]
fn no_speed_below_searle_minimum() {
    let mut fails = vec![];
    let mut plain = vec![];
    // A member that did not come to rest has no throw; `every_member_comes_to_rest` reports it.
    for m in members() {
        let Some(d) = m.m("throw_distance_m") else {
            continue;
        };
        if m.speed_mps < searle_v_min(d, 0.0) {
            plain.push(format!("{} ({})", m.run_id, outcome(m)));
        }
        let (s, h) = match (m.m("throw_from_separation_m"), m.m("separation_com_z_m")) {
            (Some(s), Some(h)) if outcome(m) != "stays_on_vehicle" => (s, h),
            _ => (d, 0.0),
        };
        let v_min = searle_v_min(s, h);
        if m.speed_mps < v_min {
            fails.push(format!(
                "{}: {:.2} mph < Searle v_min {:.2} mph for s = {s:.2} m from h = {h:.2} m (throw {d:.2} m, {})",
                m.run_id,
                m.speed_mps / MPH,
                v_min / MPH,
                outcome(m)
            ));
        }
    }
    eprintln!(
        "{} of {} members below Searle's minimum from their launch point and height; {} below the plain \
         bracket (s = throw from the impact, h = 0): {plain:?}",
        fails.len(),
        members().len(),
        plain.len()
    );
    assert!(fails.is_empty(), "{fails:#?}");
}

fn outcome(m: &Member) -> &'static str {
    m.m("outcome_class")
        .and_then(pedimpact::core::results::Outcome::from_code)
        .map(|o| o.name())
        .unwrap_or("?")
}

#[test]
fn rear_strike_head_hits_hood_or_windshield() {
    let mut fails = vec![];
    for n in [1, 3] {
        for (id, ms) in ensembles(n) {
            if ms[0].speed_mps < 25.0 * MPH - 0.1 {
                continue;
            }
            let hits = ms
                .iter()
                .filter(|m| {
                    m.m("head_vehicle_contact_region")
                        .is_some_and(|c| c == 2.0 || c == 3.0)
                })
                .count();
            let frac = hits as f64 / ms.len() as f64;
            eprintln!("{id}: head on hood/windshield in {hits}/{}", ms.len());
            if frac < 0.9 {
                fails.push(format!("{id}: {hits}/{}", ms.len()));
            }
        }
    }
    assert!(fails.is_empty(), "{fails:#?}");
}

/// Shipped settings: 4000 Hz contacts, 8 PGS, speculative contacts from 40 mm, no contact recycling. The full
/// 1240-member sweep has none over 10 mm (worst 6.97 mm, segment–segment); at 30 mm it had 7 (worst 11.2 mm,
/// a shank driven into the other by the bumper in a 42 mph side strike), with contact recycling on and
/// 1000 Hz contacts 69 (worst 17.1 mm), and at
/// the dummy scenarios' 300 Hz / 4 PGS 202 (worst 38.8 mm). The target stays 10 mm for every member.
#[test]
fn solver_health_within_10_mm() {
    let keys = [
        "max_joint_gap_m",
        "max_penetration_ground_m",
        "max_penetration_vehicle_m",
        "max_penetration_self_m",
    ];
    let mut fails = vec![];
    let mut worst = (0.0, String::new());
    for m in members() {
        for k in keys {
            let v = m.m(k).unwrap_or(0.0);
            if v > worst.0 {
                worst = (v, format!("{} {k}", m.run_id));
            }
            if v > 0.010 {
                fails.push(format!("{} {k} = {:.1} mm", m.run_id, v * 1e3));
            }
        }
    }
    eprintln!(
        "worst solver health {:.2} mm ({}); {} of {} members over 10 mm",
        worst.0 * 1e3,
        worst.1,
        fails.len(),
        members().len()
    );
    assert!(fails.is_empty(), "{fails:#?}");
}

#[test]
fn impulse_books_close() {
    let mut fails = vec![];
    let (mut wd, mut wv) = (0.0f64, 0.0f64);
    for m in members() {
        wd = wd.max(m.dummy_books.abs());
        wv = wv.max(m.vehicle_books.abs());
        if m.dummy_books.abs() > 0.01 || m.vehicle_books.abs() > 0.01 {
            fails.push(format!(
                "{} steps {}..{}: dummy {:+.4} %, vehicle {:+.4} %",
                m.run_id,
                m.window.0,
                m.window.1,
                100.0 * m.dummy_books,
                100.0 * m.vehicle_books
            ));
        }
    }
    eprintln!(
        "impulse books: worst dummy {:.5} %, worst vehicle {:.5} %",
        100.0 * wd,
        100.0 * wv
    );
    assert!(fails.is_empty(), "{fails:#?}");
}

#[test]
fn stopping_distance_after_separation() {
    let mut fails = vec![];
    let mut worst = 0.0f64;
    let mut checked = 0;
    for m in members() {
        let (Some(v), Some(d)) = (
            m.m("vehicle_speed_at_separation_mps"),
            m.m("vehicle_stopping_distance_after_separation_m"),
        ) else {
            continue;
        };
        if v < 0.5 {
            continue;
        }
        checked += 1;
        let cf = v * v / (2.0 * BRAKING);
        let e = (d - cf) / cf;
        worst = worst.max(e.abs());
        if e.abs() > 0.01 {
            fails.push(format!(
                "{}: {d:.4} m vs {cf:.4} m ({:+.3} %)",
                m.run_id,
                100.0 * e
            ));
        }
    }
    eprintln!(
        "stopping distance after separation: {checked} members checked, worst {:.4} %",
        100.0 * worst
    );
    assert!(checked > 0 && fails.is_empty(), "{fails:#?}");
}

//! Phase-adaptive solving (`integrator.phases: adaptive`, `src/run/phases.rs`):
//! - up to its first switch an adaptive run is bit for bit the fixed run (the impact is solved as shipped);
//! - no step solved at the free settings has a vehicle–pedestrian contact;
//! - the switches are `solver_phase` events and the step counts add up to the run's steps.

use pedimpact::scenario::{Phases, RunSpec};
use pedimpact::trace::{
    BodyRole, BodyState, Event, Metric, RunHeader, RunObserver, RunStatus, StepRecord,
};
use pedimpact::{model, run, scenario};
use std::path::Path;

/// Every step: its time, its body states as bits, and whether a vehicle–pedestrian contact was in it.
#[derive(Default)]
struct Steps {
    vehicle: u32,
    pedestrian: Vec<u32>,
    time_ns: Vec<u64>,
    bits: Vec<Vec<u64>>,
    vehicle_contact: Vec<bool>,
}

fn bits(s: &[BodyState]) -> Vec<u64> {
    s.iter()
        .flat_map(|s| {
            let p = &s.pose;
            p.translation_m
                .iter()
                .chain(&p.rotation_xyzw)
                .chain(&s.linvel_mps)
                .chain(&s.angvel_radps)
                .map(|x| x.to_bits())
                .collect::<Vec<_>>()
        })
        .collect()
}

impl RunObserver for Steps {
    fn begin(&mut self, h: &RunHeader, _: &[BodyState]) -> std::io::Result<()> {
        for (i, b) in h.bodies.iter().enumerate() {
            match b.role {
                BodyRole::Vehicle => self.vehicle = i as u32,
                BodyRole::Pedestrian => self.pedestrian.push(i as u32),
                BodyRole::Ground => {}
            }
        }
        Ok(())
    }
    fn step(&mut self, r: &StepRecord<'_>) -> std::io::Result<()> {
        self.time_ns.push(r.time_nanos);
        self.bits.push(bits(r.bodies));
        self.vehicle_contact.push(r.contacts.iter().any(|c| {
            c.other(self.vehicle)
                .is_some_and(|b| self.pedestrian.contains(&b))
        }));
        Ok(())
    }
    fn event(&mut self, _: &Event) -> std::io::Result<()> {
        Ok(())
    }
    fn end(&mut self, _: &RunStatus, _: &[Metric]) -> std::io::Result<()> {
        Ok(())
    }
}

fn member(id: &str) -> RunSpec {
    let path = Path::new(env!("CARGO_MANIFEST_DIR")).join("scenarios/paper/e9-scenario-1.yaml");
    scenario::load(&path)
        .expect("shipped scenario loads")
        .into_iter()
        .find(|r| r.run_id == id)
        .expect("member")
}

fn simulate(r: &RunSpec, phases: Phases) -> (run::RunOutcome, Steps) {
    let mut r = r.clone();
    r.scenario.integrator.phases = phases;
    let mut s = Steps::default();
    let o = run::simulate(&model::compile(&r), &mut s).expect("runs");
    (o, s)
}

fn metric(o: &run::RunOutcome, name: &str) -> f64 {
    o.metrics
        .iter()
        .find(|m| m.name == name)
        .unwrap_or_else(|| panic!("metric {name}"))
        .value
}

/// The switches: (time, to the free settings?).
fn switches(o: &run::RunOutcome) -> Vec<(f64, bool)> {
    o.events
        .iter()
        .filter(|e| e.kind == "solver_phase")
        .map(|e| (e.time_s, e.detail.starts_with("free settings")))
        .collect()
}

/// Whether each step ran at the free settings (a switch at t acts from the step after t).
fn free_steps(o: &run::RunOutcome, s: &Steps) -> Vec<bool> {
    let sw = switches(o);
    s.time_ns
        .iter()
        .map(|&t| {
            let t = t as f64 * 1e-9;
            sw.iter()
                .rev()
                .find(|(at, _)| *at < t - 1e-9)
                .is_some_and(|(_, free)| *free)
        })
        .collect()
}

#[test]
fn adaptive_is_the_fixed_run_until_its_first_switch_and_never_solves_a_vehicle_contact_free() {
    let r = member("e9-s1__speed=30mph__m00");
    let (fo, fs) = simulate(&r, Phases::Fixed);
    let (ao, a) = simulate(&r, Phases::Adaptive);
    assert!(switches(&fo).is_empty(), "fixed runs never switch");
    let sw = switches(&ao);
    assert!(
        !sw.is_empty() && sw[0].1,
        "the run switches to the free settings: {sw:?}"
    );
    let first_ns = (sw[0].0 * 1e9).round() as u64;
    let same = fs.time_ns.iter().take_while(|&&t| t <= first_ns).count();
    assert!(
        same > 100,
        "the switch comes after the impact ({same} steps)"
    );
    assert_eq!(
        fs.bits[..same],
        a.bits[..same],
        "bit for bit up to the first switch"
    );
    assert_ne!(
        fs.bits[same], a.bits[same],
        "the free settings act from the next step"
    );
    let free = free_steps(&ao, &a);
    let n_free = free.iter().filter(|f| **f).count() as f64;
    assert_eq!(metric(&ao, "solver_free_steps"), n_free);
    assert_eq!(metric(&ao, "solver_impact_steps") + n_free, ao.steps as f64);
    for (k, f) in free.iter().enumerate() {
        assert!(
            !(f & a.vehicle_contact[k]),
            "a vehicle contact at free settings, step {}",
            k + 1
        );
    }
}

/// The way back: a car braking at 0.1 g (gentler than the ground's 0.511 g) catches up with the puck it
/// threw ahead (restitution 0.5 against the car: the puck leaves at about 1.5 times the car's speed), again
/// and again. Every return to the impact settings comes before the contact it is for, and every step at the
/// free settings is free of vehicle contacts.
#[test]
fn a_second_approach_brings_the_impact_settings_back_before_the_second_contact() {
    let text = "name: way-back\nseed: 0\n\
        pedestrian: {model: puck, mass: 49 lb, radius: 0.15 m, thickness: 5.83 ft, rotation: locked,\n\
          position: {x: 0 m, y: 0 m, z: 0 m}}\n\
        vehicle: {preset: crown-victoria-2005, speed: 30 mph, braking: 0.1 g, gap: 0.1 m}\n\
        contact:\n  pedestrian_ground: {friction: 0.511, restitution: 0}\n  \
          pedestrian_vehicle: {friction: 0.5, restitution: 0.5}\n\
        integrator: {dt: 1 ms, substeps: 4, duration: 4 s, phases: adaptive}\n";
    let r = scenario::load_str(Path::new("way-back.yaml"), text)
        .expect("scenario")
        .remove(0);
    let (o, s) = simulate(&r, Phases::Adaptive);
    let sw = switches(&o);
    assert!(
        sw.len() >= 3 && sw[0].1 && !sw[1].1 && sw[2].1,
        "free, back to impact, free again: {sw:?}"
    );
    let free = free_steps(&o, &s);
    for (k, f) in free.iter().enumerate() {
        assert!(
            !(f & s.vehicle_contact[k]),
            "a vehicle contact at free settings, step {}",
            k + 1
        );
    }
    // The second approach ends in contact: some step between the return and the next switch to free
    // touches the vehicle, and the steps before the return (since the first switch) do not.
    let step_of = |t: f64| {
        s.time_ns
            .iter()
            .position(|&n| n as f64 * 1e-9 > t + 1e-9)
            .unwrap()
    };
    let (back, again) = (step_of(sw[1].0), step_of(sw[2].0));
    assert!(
        s.vehicle_contact[back..=again].iter().any(|c| *c),
        "the car reaches the puck again after {:.3} s",
        sw[1].0
    );
    assert!(
        !s.vehicle_contact[step_of(sw[0].0)..back].iter().any(|c| *c),
        "no contact during the free stretch"
    );
    assert!(
        sw[1].0 > 1.0,
        "the return is a second approach, not the first impact's tail: {sw:?}"
    );
}

/// The carry phase (a probe, off by default: `IntegratorModel::carry_closing_mps`, measured and not
/// adopted in docs/performance.md): set, a rear strike enters it while the dummy lies on the car, its
/// switches are `solver_phase` events and the three step counts add up to the run's steps; unset, the run
/// has no carry steps and no such metric.
#[test]
fn the_carry_probe_counts_its_steps_and_is_off_by_default() {
    let r = member("e9-s1__speed=30mph__m00");
    let mut m = model::compile(&r);
    assert_eq!(m.integrator.carry_closing_mps, None, "off by default");
    let shipped = run::simulate(&m, &mut run::NoObserver).expect("runs");
    assert!(shipped
        .metrics
        .iter()
        .all(|x| x.name != "solver_carry_steps"));
    m.integrator.carry_closing_mps = Some(4.0);
    let o = run::simulate(&m, &mut run::NoObserver).expect("runs");
    let carry = metric(&o, "solver_carry_steps");
    let entries = o
        .events
        .iter()
        .filter(|e| e.kind == "solver_phase" && e.detail.starts_with("carry settings"))
        .count();
    assert!(
        carry > 0.0 && entries > 0,
        "{carry} carry steps, {entries} entries"
    );
    assert_eq!(
        metric(&o, "solver_impact_steps") + metric(&o, "solver_free_steps") + carry,
        o.steps as f64
    );
}

//! Phase-adaptive solving (`integrator.phases: adaptive`, the default): which solver settings each step of a vehicle
//! run is solved at. The scenario's `integrator` block gives the impact's settings; the free phase (the
//! pedestrian in flight, sliding, tumbling, at rest, away from the vehicle) runs at the dummy-only
//! experiments' validated iteration count and prediction distance ([`FREE_PGS_ITERATIONS`],
//! [`FREE_PREDICTION_DISTANCE_M`]: E1–E8 meet their closed forms there), never above the impact's. The
//! step `dt`, the substeps (the integrator's flight-time bias is −dt/substeps) and the contact softness
//! stay the scenario's. E1–E8's 300 Hz contacts were measured and not taken: on E9's CI subset they let
//! the 22 kg test dummy's light segments sink up to 26.5 mm into the ground and 14.3 mm into each other
//! as it fell off the car (20 and 9 of 140 members over 5 mm, against none and 6 at 4000 Hz), and a
//! contact's stiffness costs nothing per iteration (the same constraint rows, other coefficients).
//!
//! When (decided after every step, for the next one; the body states after a step are the next step's start):
//! - A run starts at the impact's settings and keeps them until the vehicle has touched the pedestrian.
//! - It enters (or stays in) the impact phase when any vehicle–pedestrian contact point exists (speculative
//!   ones included), or when some pedestrian body `i` is within `d + K·v_i·dt` of the vehicle:
//!   `d` the impact's prediction distance, [`K_STEPS`] = 2 steps, and `v_i` a bound on the closing speed
//!   of any point of body `i` and any point of the vehicle:
//!   `|v_i − v_vehicle| + |ω_i|·r_i + |ω_vehicle|·r_vehicle` (centre-of-mass velocities and angular
//!   speeds; `r` the diagonal of the body's world AABB, which bounds every point's distance to its centre
//!   of mass). The distance is the gap between the world AABBs of body `i`'s colliders and the vehicle's
//!   (a lower bound of the true distance). rapier creates a contact below `d` and a contact only carries
//!   an impulse once the bodies close by its distance within a step, so a pair first gets an impulse at
//!   least one step after it came within `d + v·dt`; two steps leave one step for the speed to grow.
//! - It leaves the impact phase when no vehicle–pedestrian contact point exists and every body is beyond
//!   `2·d + K·v_i·dt` (a hysteresis of `d`, so that a body hovering at the margin does not switch every step).
//! - A second approach (the car catching up with a pedestrian that landed in its path, a run-over) brings
//!   the impact settings back by the same test.
//!
//! - The carry phase, a probe (off unless `IntegratorModel::carry_closing_mps` is set; measured and not
//!   adopted, docs/performance.md "The carry on the hood"): in the impact phase, or on entering it from
//!   the free phase, a run whose bodies within the exit margin all have a closing-speed bound `v_i` at or
//!   below the bound runs at the free settings; it goes back to the impact's when one exceeds
//!   [`CARRY_HYSTERESIS`] times the bound, and to the free phase by the free phase's test.
//!
//! Every switch is an event `solver_phase` (time: the end of the step after which it takes effect; body:
//! the pedestrian body nearest the vehicle; detail: the settings and the gap).

use crate::core::trace::{BodyState, Event};
use crate::core::world::{StepView, World};
use crate::model::Model;

/// Steps of closing travel (at the closing-speed bound) in the impact phase's margin.
pub const K_STEPS: f64 = 2.0;

pub use crate::run_state::{SolverSettings, FREE_PGS_ITERATIONS, FREE_PREDICTION_DISTANCE_M};

/// Which settings a step runs at.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum SolverPhase {
    /// The scenario's `integrator` block.
    Impact,
    /// The free phase's settings while the vehicle is in contact or near but every near body closes on it
    /// slowly (only with `IntegratorModel::carry_closing_mps`; see [`CARRY_HYSTERESIS`]).
    Carry,
    /// The free phase's ([`SolverSettings::free`]).
    Free,
}

/// The carry phase is left for the impact's settings when a near body's closing-speed bound exceeds this
/// multiple of the bound it was entered under (so that a body hovering at the bound does not switch
/// every step).
pub const CARRY_HYSTERESIS: f64 = 1.5;

/// A switch of the solver's phase after a step: the next step's settings, to apply to the world's
/// integration parameters before it, and the `solver_phase` event.
pub struct PhaseChange {
    pub settings: SolverSettings,
    pub event: Event,
}

/// The phase switch of one adaptive vehicle run.
pub struct PhaseSwitch {
    impact: SolverSettings,
    free: SolverSettings,
    pub phase: SolverPhase,
    vehicle: u32,
    dt_s: f64,
    /// The carry phase's closing-speed bound, m/s (None: no carry phase).
    carry_closing_mps: Option<f64>,
    /// Steps run in each phase so far (impact, free, carry).
    pub steps: [u64; 3],
}

/// The nearest pedestrian body to the vehicle and how each body stands against the margins.
struct Proximity {
    /// Some body within the entry margin.
    within_entry: bool,
    /// Every body beyond the exit margin.
    beyond_exit: bool,
    nearest_body: u32,
    nearest_gap_m: f64,
    /// The largest closing-speed bound of a body within the exit margin, m/s (0 when none is), and that
    /// body.
    near_closing_mps: f64,
    fastest_near_body: u32,
}

impl PhaseSwitch {
    /// The switch for `model`'s run, if it has a vehicle and `integrator.phases` is adaptive.
    pub fn new(model: &Model, world: &World) -> Option<Self> {
        if model.integrator.phases != crate::scenario::Phases::Adaptive {
            return None;
        }
        let vehicle = world.vehicle?;
        let impact = SolverSettings::impact(model);
        Some(PhaseSwitch {
            impact,
            free: SolverSettings::free(&impact),
            phase: SolverPhase::Impact,
            vehicle,
            dt_s: model.integrator.dt_s,
            carry_closing_mps: model.integrator.carry_closing_mps,
            steps: [0, 0, 0],
        })
    }

    /// After a step (`view.states`: its end, `view.contacts`: its contact points, `impacted`: the vehicle
    /// has touched the pedestrian): picks the next step's phase and returns the switch (its settings, which
    /// the caller applies to the world before the next step, and its event), if it switches.
    pub fn after_step(&mut self, view: &StepView, impacted: bool) -> Option<PhaseChange> {
        let StepView {
            time_s,
            world,
            states,
            contacts,
            ..
        } = *view;
        self.steps[match self.phase {
            SolverPhase::Impact => 0,
            SolverPhase::Free => 1,
            SolverPhase::Carry => 2,
        }] += 1;
        if !impacted {
            return None;
        }
        let touching = contacts.iter().any(|c| {
            c.other(self.vehicle)
                .is_some_and(|b| world.pedestrian.contains(&b))
        });
        let p = self.proximity(world, states);
        let next = self.next_phase(touching, &p);
        if next == self.phase {
            return None;
        }
        let from = std::mem::replace(&mut self.phase, next);
        let (settings, why) = self.why(from, next, touching, &p);
        let name = match next {
            SolverPhase::Impact => "impact",
            SolverPhase::Carry => "carry",
            SolverPhase::Free => "free",
        };
        let event = Event {
            kind: "solver_phase".into(),
            time_s,
            body: p.nearest_body,
            position_world_m: states[p.nearest_body as usize].pose.translation_m,
            detail: format!(
                "{name} settings from the next step ({}): {why}",
                settings.describe()
            ),
        };
        Some(PhaseChange { settings, event })
    }

    /// The next step's phase after this step (`touching`: a vehicle–pedestrian contact point exists).
    fn next_phase(&self, touching: bool, p: &Proximity) -> SolverPhase {
        let slow = |factor: f64| {
            self.carry_closing_mps
                .is_some_and(|v| p.near_closing_mps <= factor * v)
        };
        match self.phase {
            SolverPhase::Impact | SolverPhase::Carry if !touching && p.beyond_exit => {
                SolverPhase::Free
            }
            SolverPhase::Impact if slow(1.0) => SolverPhase::Carry,
            SolverPhase::Carry if !slow(CARRY_HYSTERESIS) => SolverPhase::Impact,
            SolverPhase::Free if touching || p.within_entry => {
                if slow(1.0) {
                    SolverPhase::Carry
                } else {
                    SolverPhase::Impact
                }
            }
            keep => keep,
        }
    }

    /// The settings of a switch `from` → `next` and why it happens, for its event.
    fn why(
        &self,
        from: SolverPhase,
        next: SolverPhase,
        touching: bool,
        p: &Proximity,
    ) -> (SolverSettings, String) {
        match next {
            SolverPhase::Impact if from == SolverPhase::Carry => (
                self.impact,
                format!(
                    "body {} closes on the vehicle at up to {:.2} m/s",
                    p.fastest_near_body, p.near_closing_mps
                ),
            ),
            SolverPhase::Carry => (
                self.free,
                format!(
                    "in contact or near, every near body closing at {:.2} m/s or less (body {})",
                    p.near_closing_mps, p.fastest_near_body
                ),
            ),
            SolverPhase::Impact => (
                self.impact,
                if touching {
                    "a vehicle–pedestrian contact".to_string()
                } else {
                    format!(
                        "the vehicle {:.1} mm from body {}",
                        p.nearest_gap_m * 1e3,
                        p.nearest_body
                    )
                },
            ),
            SolverPhase::Free => (
                self.free,
                format!(
                    "no contact, every body beyond its margin (nearest: body {}, {:.1} mm)",
                    p.nearest_body,
                    p.nearest_gap_m * 1e3
                ),
            ),
        }
    }

    /// `solver_impact_steps`, `solver_free_steps` (and `solver_carry_steps` when the carry probe is set):
    /// the steps run at each phase's settings.
    pub fn metrics(&self) -> Vec<crate::core::trace::Metric> {
        use crate::core::trace::PutMetric;
        let mut m = Vec::new();
        m.put("solver_impact_steps", self.steps[0] as f64);
        m.put("solver_free_steps", self.steps[1] as f64);
        if self.carry_closing_mps.is_some() {
            m.put("solver_carry_steps", self.steps[2] as f64);
        }
        m
    }

    fn proximity(&self, world: &World, states: &[BodyState]) -> Proximity {
        let veh = body_aabb(world, self.vehicle);
        let vs = &states[self.vehicle as usize];
        let veh_spin = norm(vs.angvel_radps) * diagonal(&veh);
        let d = self.impact.prediction_distance_m;
        let mut p = Proximity {
            within_entry: false,
            beyond_exit: true,
            nearest_body: world.pedestrian[0],
            nearest_gap_m: f64::INFINITY,
            near_closing_mps: 0.0,
            fastest_near_body: world.pedestrian[0],
        };
        for &b in &world.pedestrian {
            let a = body_aabb(world, b);
            let s = &states[b as usize];
            let rel = [0, 1, 2].map(|k| s.linvel_mps[k] - vs.linvel_mps[k]);
            let closing = norm(rel) + norm(s.angvel_radps) * diagonal(&a) + veh_spin;
            let gap = aabb_gap(&a, &veh);
            let travel = K_STEPS * closing * self.dt_s;
            if gap <= d + travel {
                p.within_entry = true;
            }
            if gap <= 2.0 * d + travel {
                p.beyond_exit = false;
                if closing > p.near_closing_mps {
                    p.near_closing_mps = closing;
                    p.fastest_near_body = b;
                }
            }
            if gap < p.nearest_gap_m {
                p.nearest_gap_m = gap;
                p.nearest_body = b;
            }
        }
        p
    }
}

/// World AABB of a body's colliders, (mins, maxs), m.
fn body_aabb(world: &World, body: u32) -> ([f64; 3], [f64; 3]) {
    let rb = &world.physics.bodies[world.handles[body as usize]];
    let mut lo = [f64::INFINITY; 3];
    let mut hi = [f64::NEG_INFINITY; 3];
    for c in rb.colliders() {
        let a = world.physics.colliders[*c].compute_aabb();
        let (mn, mx) = (
            [a.mins.x, a.mins.y, a.mins.z],
            [a.maxs.x, a.maxs.y, a.maxs.z],
        );
        for k in 0..3 {
            lo[k] = lo[k].min(mn[k]);
            hi[k] = hi[k].max(mx[k]);
        }
    }
    (lo, hi)
}

fn diagonal(a: &([f64; 3], [f64; 3])) -> f64 {
    norm([0, 1, 2].map(|k| a.1[k] - a.0[k]))
}

/// The distance between two AABBs (0 when they overlap), m.
fn aabb_gap(a: &([f64; 3], [f64; 3]), b: &([f64; 3], [f64; 3])) -> f64 {
    norm([0, 1, 2].map(|k| (a.0[k] - b.1[k]).max(b.0[k] - a.1[k]).max(0.0)))
}

fn norm(v: [f64; 3]) -> f64 {
    (v[0] * v[0] + v[1] * v[1] + v[2] * v[2]).sqrt()
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::core::surface::ContactSoftness;

    #[test]
    fn aabb_gap_is_the_separation_and_zero_on_overlap() {
        let a = ([0.0, 0.0, 0.0], [1.0, 1.0, 1.0]);
        assert_eq!(aabb_gap(&a, &([4.0, 0.5, 0.5], [5.0, 2.0, 2.0])), 3.0);
        assert_eq!(aabb_gap(&a, &([4.0, 5.0, 0.5], [5.0, 6.0, 2.0])), 5.0);
        assert_eq!(aabb_gap(&a, &([0.5, 0.5, 0.5], [2.0, 2.0, 2.0])), 0.0);
    }

    #[test]
    fn free_settings_are_never_stiffer_than_the_impact() {
        let impact = SolverSettings {
            substeps: 4,
            pgs_iterations: 8,
            contact_softness: Some(ContactSoftness {
                natural_frequency_hz: 4000.0,
                damping_ratio: 1.0,
            }),
            prediction_distance_m: 0.04,
        };
        let f = SolverSettings::free(&impact);
        assert_eq!(
            (f.substeps, f.pgs_iterations, f.prediction_distance_m),
            (4, 4, 0.02)
        );
        assert_eq!(f.contact_softness, impact.contact_softness);
        let cheap = SolverSettings {
            pgs_iterations: 1,
            contact_softness: None,
            prediction_distance_m: 0.01,
            ..impact
        };
        assert_eq!(SolverSettings::free(&cheap), cheap);
    }
}

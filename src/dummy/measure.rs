//! Per-run measurements the articulated model needs beyond the whole-body ones of `measure.rs`:
//! solver health (any run) and the head and pelvis trajectories (dummy runs).
//!
//! Solver health: the largest distance between the two anchors of any impulse joint (or of the probe's
//! multibody joints, `multibody.rs`), and the largest
//! penetration depth (−separation of a solver contact point, from the narrow phase at the start of each step)
//! of a pedestrian body into the ground, into any other body ("vehicle": neither ground nor pedestrian), and
//! into another pedestrian body (self). `health_flag` is 1 when any of them exceeds
//! [`HEALTH_LIMIT_M`] (10 mm), else 0.
//!
//! Joint-limit excess (dummy runs): per joint, the largest angle by which any of its free angular axes
//! stood beyond its limit at the end of a step over the run (rapier's limit reading 2·atan2(q_i, q_w) of
//! the joint's relative rotation, the reading its limit rows act on), rad; 0 when it never left its range.
//! The soft, velocity-level limit rows let a joint overshoot for a step or two under a hard impact; this
//! is their accuracy, the counterpart of the contacts' penetration (MuJoCo's constraint violation).

use super::build::{joint_angles_rad, joint_gap, DummyWorld};
use super::multibody::MultibodyJoints;
use crate::core::trace::{BodyState, Metric, PutMetric};
use crate::core::world::{StepView, GROUND};

/// The solver-health threshold, m.
pub const HEALTH_LIMIT_M: f64 = 0.010;

#[derive(Clone, Debug, Default)]
pub struct SolverHealth {
    pub max_joint_gap_m: f64,
    pub max_penetration_ground_m: f64,
    pub max_penetration_vehicle_m: f64,
    pub max_penetration_self_m: f64,
    /// Per dummy joint: its limits and the largest excess beyond them so far.
    pub joint_limit_excess: Vec<JointLimitExcess>,
    /// The dummy's multibody joints, if it has them instead of impulse joints (probe only).
    multibody: Option<MultibodyJoints>,
}

/// One dummy joint's limits and its largest excess beyond them.
#[derive(Clone, Debug)]
pub struct JointLimitExcess {
    pub name: &'static str,
    /// The impulse joint; None: joint `index` of the dummy's multibody.
    handle: Option<rapier3d_f64::prelude::ImpulseJointHandle>,
    index: usize,
    dofs: usize,
    limits_rad: [[f64; 2]; 3],
    /// The largest angle beyond a limit so far, rad (≥ 0).
    pub max_rad: f64,
}

impl SolverHealth {
    /// The health of a run; with a dummy, its joints' limit excess is measured too.
    pub fn new(dummy: Option<&DummyWorld>) -> Self {
        let joint_limit_excess = dummy.map_or(Vec::new(), |d| {
            d.limits
                .iter()
                .enumerate()
                .map(|(index, l)| JointLimitExcess {
                    name: l.name,
                    handle: d.joints.get(index).copied(),
                    index,
                    dofs: l.dofs,
                    limits_rad: l.limits_rad,
                    max_rad: 0.0,
                })
                .collect()
        });
        SolverHealth {
            joint_limit_excess,
            multibody: dummy.and_then(|d| d.multibody.clone()),
            ..Default::default()
        }
    }

    pub fn step(&mut self, view: &StepView) {
        let StepView {
            world, contacts, ..
        } = *view;
        for (_, j) in world.physics.impulse_joints.iter() {
            self.max_joint_gap_m = self.max_joint_gap_m.max(joint_gap(&world.physics, j));
        }
        if let Some(m) = &self.multibody {
            self.max_joint_gap_m = self.max_joint_gap_m.max(m.max_gap_m(&world.physics));
        }
        for e in &mut self.joint_limit_excess {
            let a = match (e.handle, &self.multibody) {
                (Some(h), _) => match world.physics.impulse_joints.get(h) {
                    Some(j) => joint_angles_rad(&world.physics, j),
                    None => continue,
                },
                (None, Some(m)) => m.angles_rad(&world.physics, e.index),
                (None, None) => continue,
            };
            for (ai, lim) in a.iter().zip(&e.limits_rad).take(e.dofs) {
                e.max_rad = e.max_rad.max(lim[0] - ai).max(ai - lim[1]);
            }
        }
        let ped = |b: u32| world.pedestrian.contains(&b);
        for c in contacts {
            let depth = -c.separation_m;
            if depth <= 0.0 {
                continue;
            }
            let (p1, p2) = (ped(c.body1), ped(c.body2));
            let slot = match (p1, p2) {
                (true, true) => &mut self.max_penetration_self_m,
                (true, false) | (false, true) => {
                    if c.other(GROUND).is_some() {
                        &mut self.max_penetration_ground_m
                    } else {
                        &mut self.max_penetration_vehicle_m
                    }
                }
                (false, false) => continue,
            };
            *slot = slot.max(depth);
        }
    }

    pub fn exceeded(&self) -> bool {
        [
            self.max_joint_gap_m,
            self.max_penetration_ground_m,
            self.max_penetration_vehicle_m,
            self.max_penetration_self_m,
        ]
        .iter()
        .any(|x| *x > HEALTH_LIMIT_M)
    }

    pub fn metrics(&self, out: &mut Vec<Metric>) {
        let mut put = |name: &str, value: f64| out.put(name, value);
        put("max_joint_gap_m", self.max_joint_gap_m);
        put("max_penetration_ground_m", self.max_penetration_ground_m);
        put("max_penetration_vehicle_m", self.max_penetration_vehicle_m);
        put("max_penetration_self_m", self.max_penetration_self_m);
        put("health_flag", if self.exceeded() { 1.0 } else { 0.0 });
        if !self.joint_limit_excess.is_empty() {
            let worst = self
                .joint_limit_excess
                .iter()
                .map(|e| e.max_rad)
                .fold(0.0, f64::max);
            put("max_joint_limit_excess_rad", worst);
            for e in &self.joint_limit_excess {
                put(&format!("joint_limit_excess_{}_rad", e.name), e.max_rad);
            }
        }
    }
}

/// The joint that stood furthest beyond a limit and by how much, rad, read back from a run's
/// `joint_limit_excess_{joint}_rad` metrics (None: no dummy joints).
pub fn worst_joint_limit_excess(metrics: &[Metric]) -> Option<(&str, f64)> {
    metrics
        .iter()
        .filter_map(|m| {
            let joint = m
                .name
                .strip_prefix("joint_limit_excess_")?
                .strip_suffix("_rad")?;
            Some((joint, m.value))
        })
        .fold(None, |w: Option<(&str, f64)>, (j, v)| match w {
            Some((_, wv)) if wv >= v => w,
            _ => Some((j, v)),
        })
}

/// One tracked body: its highest point, top speed, first ground contact and last position.
#[derive(Clone, Debug)]
struct Track {
    name: &'static str,
    body: u32,
    max_z_m: f64,
    max_speed_mps: f64,
    first_ground_contact_s: Option<f64>,
    start_m: [f64; 3],
    last_m: [f64; 3],
}

/// Head and pelvis trajectories of a dummy run.
#[derive(Clone, Debug)]
pub struct Landmarks {
    tracks: Vec<Track>,
}

impl Landmarks {
    /// None when the pedestrian is not the dummy.
    pub fn new(dummy: Option<&DummyWorld>, states: &[BodyState]) -> Option<Landmarks> {
        let d = dummy?;
        let track = |name, body: u32| {
            let p = states[body as usize].pose.translation_m;
            Track {
                name,
                body,
                max_z_m: p[2],
                max_speed_mps: 0.0,
                first_ground_contact_s: None,
                start_m: p,
                last_m: p,
            }
        };
        Some(Landmarks {
            tracks: vec![track("head", d.head), track("pelvis", d.pelvis)],
        })
    }

    pub fn step(&mut self, view: &StepView) {
        let StepView {
            time_s,
            states,
            contacts,
            ..
        } = *view;
        for t in &mut self.tracks {
            let s = &states[t.body as usize];
            let p = s.pose.translation_m;
            let v = s.linvel_mps;
            t.max_z_m = t.max_z_m.max(p[2]);
            t.max_speed_mps = t
                .max_speed_mps
                .max((v[0] * v[0] + v[1] * v[1] + v[2] * v[2]).sqrt());
            t.last_m = p;
            if t.first_ground_contact_s.is_none()
                && contacts
                    .iter()
                    .any(|c| c.normal_impulse_ns > 0.0 && c.other(GROUND) == Some(t.body))
            {
                t.first_ground_contact_s = Some(time_s);
            }
        }
    }

    pub fn metrics(&self, out: &mut Vec<Metric>) {
        for t in &self.tracks {
            let mut put = |what: &str, value: f64| out.put(format!("{}_{what}", t.name), value);
            put("max_z_m", t.max_z_m);
            put("max_speed_mps", t.max_speed_mps);
            if let Some(ts) = t.first_ground_contact_s {
                put("first_ground_contact_time_s", ts);
            }
            put(
                "travel_m",
                ((t.last_m[0] - t.start_m[0]).powi(2) + (t.last_m[1] - t.start_m[1]).powi(2))
                    .sqrt(),
            );
            put("rest_x_m", t.last_m[0]);
            put("rest_y_m", t.last_m[1]);
            put("rest_z_m", t.last_m[2]);
        }
    }
}

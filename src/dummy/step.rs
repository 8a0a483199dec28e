//! The dummy's per-step work on a run's rapier world: the passive joint moments, the joint-limit rows given
//! to rapier only near the limits, the support released at the first contact, and the whole-body
//! centre-of-mass frame.

use super::build::{
    joint_angles_rad, joint_frames, joint_gap, DummyWorld, JointLimitState, ANG_AXES,
    LIMIT_MARGIN_RAD, LIMIT_REACH_STEPS,
};
use super::passive::PassiveMoment;
use crate::core::trace::{BodyInfo, ContactPoint, Event};
use crate::core::world::GROUND;
use rapier3d_f64::math::{Pose, Vector};
use rapier3d_f64::prelude::*;

impl JointLimitState {
    /// The limit rows this joint's free axes need this step (bit i: axis i), at angles `a` (the reading its
    /// limit rows act on, rad), the relative angular velocity `w` of its two segments (rad/s) and the step
    /// `dt` (s): an axis within [`LIMIT_MARGIN_RAD`] + [`LIMIT_REACH_STEPS`] · |w| · dt of a limit or past
    /// it; and whether an axis stood past its limit without its row (a miss).
    fn wanted_rows(&self, a: [f64; 3], w: Vector, dt: f64) -> (u8, bool) {
        let reach = LIMIT_MARGIN_RAD + LIMIT_REACH_STEPS * w.length() * dt;
        let mut want = 0u8;
        let mut missed = false;
        for (i, (ai, lim)) in a.iter().zip(&self.limits_rad).enumerate().take(self.dofs) {
            if self.enabled & (1 << i) == 0 && !(*ai >= lim[0] && *ai <= lim[1]) {
                missed = true;
            }
            // Written so that a NaN angle keeps the row.
            if !(*ai > lim[0] + reach && *ai < lim[1] - reach) {
                want |= 1 << i;
            }
        }
        (want, missed)
    }
}

impl DummyWorld {
    /// Call before every `physics.step()`. Gives rapier the limit row of a free axis only while the axis is
    /// near its limit: rapier's angular limit row is unilateral and engages only at a substep whose start
    /// angle is at or past the limit (impulse bounds [0, 0] otherwise, and a limit row never enters the
    /// orthogonalisation of the other rows), so a row whose axis cannot reach the limit during the step
    /// contributes exactly nothing and dropping it leaves the step unchanged. "Cannot reach": the axis is more
    /// than [`LIMIT_MARGIN_RAD`] + [`LIMIT_REACH_STEPS`] · |ω₂ − ω₁| · dt inside its range (the joint's
    /// whole relative angular speed, not only the axis' share). A pure function of the state: deterministic.
    /// tests/dummy_fast_joints.rs checks runs bit for bit against giving rapier every limit row.
    pub fn before_step(&mut self, physics: &mut PhysicsWorld) {
        self.apply_passive_moments(physics);
        if !self.dynamic_limits {
            return;
        }
        if self.multibody.is_some() {
            return self.multibody_before_step(physics);
        }
        let dt = physics.integration_parameters.dt;
        for (h, st) in self.joints.iter().zip(self.limits.iter_mut()) {
            let Some(j) = physics.impulse_joints.get(*h) else {
                continue;
            };
            let (b1, b2) = (&physics.bodies[j.body1()], &physics.bodies[j.body2()]);
            let a = joint_angles_rad(physics, j);
            let (want, missed) = st.wanted_rows(a, b2.angvel() - b1.angvel(), dt);
            self.limit_misses += missed as u64;
            if want == st.enabled {
                continue;
            }
            // Any mutable access makes rapier rebuild its joint assembly at the next step: only on a change.
            let j = physics.impulse_joints.get_mut(*h, false).expect("joint");
            for (i, axis) in ANG_AXES.iter().enumerate().take(st.dofs) {
                if want & (1 << i) != 0 {
                    j.data.set_limits(*axis, st.limits_rad[i]);
                } else {
                    j.data.limit_axes.remove((*axis).into());
                }
            }
            st.enabled = want;
        }
    }

    /// [`DummyWorld::before_step`]'s near-limit rows for the multibody joints: the same rule on rapier's
    /// multibody coordinates (the reading its limit rows act on; they too engage only at a substep that
    /// starts past the limit).
    fn multibody_before_step(&mut self, physics: &mut PhysicsWorld) {
        let Some(mbj) = &self.multibody else {
            return;
        };
        let dt = physics.integration_parameters.dt;
        for (k, st) in self.limits.iter_mut().enumerate() {
            let r = mbj.joints[k];
            let a = mbj.coords_rad(physics, k);
            let w = physics.bodies[r.child].angvel() - physics.bodies[r.parent].angvel();
            let (want, missed) = st.wanted_rows(a, w, dt);
            self.limit_misses += missed as u64;
            if want == st.enabled {
                continue;
            }
            let (mb, id) = physics.multibody_joints.get_mut(r.handle).expect("joint");
            let data = &mut mb.link_mut(id).expect("link").joint.data;
            for (i, axis) in ANG_AXES.iter().enumerate().take(st.dofs) {
                if want & (1 << i) != 0 {
                    data.set_limits(*axis, st.limits_rad[i]);
                } else {
                    data.limit_axes.remove((*axis).into());
                }
            }
            st.enabled = want;
        }
    }

    /// Sets this step's passive joint moments ([`DummyWorld::passive`]): for every axis that has one, the
    /// moment M(θ) at the axis' current angle θ (rapier's limit reading, as the limits use it) acts on the
    /// child segment about the axis (frame 1's, in world), and its reaction on the parent. Each step replaces
    /// the previous step's passive torque (added as the difference, so any other torque on the segments
    /// stays); held constant over the step's substeps; the hard limits stay. A pure function of the state:
    /// deterministic. Nothing is done when no joint has a passive moment, so the default dummy's steps are
    /// unchanged.
    fn apply_passive_moments(&mut self, physics: &mut PhysicsWorld) {
        let active = |p: &[Option<PassiveMoment>; 3]| p.iter().any(Option::is_some);
        for ((h, p), applied) in self
            .joints
            .iter()
            .zip(&self.passive)
            .zip(self.passive_torque_nm.iter_mut())
        {
            if !active(p) {
                continue;
            }
            let Some(j) = physics.impulse_joints.get(*h) else {
                continue;
            };
            let (h1, h2) = (j.body1(), j.body2());
            let (f1, f2) = joint_frames(physics, j);
            let a = super::pose::limit_angles(f1.inverse() * f2);
            let mut t = Vector::ZERO;
            for (i, (m, unit)) in p.iter().zip([Vector::X, Vector::Y, Vector::Z]).enumerate() {
                if let Some(m) = m {
                    t += f1 * unit * m.moment_nm(a[i]);
                }
            }
            let delta = t - *applied;
            *applied = t;
            physics.bodies[h2].add_torque(delta, true);
            physics.bodies[h1].add_torque(-delta, true);
        }
    }

    /// Whole-body centre of mass position and velocity, world frame.
    pub fn com(&self, physics: &PhysicsWorld, handles: &[RigidBodyHandle]) -> (Vector, Vector) {
        let (mut p, mut vel) = (Vector::ZERO, Vector::ZERO);
        for (k, &b) in self.segments.iter().enumerate() {
            let rb = &physics.bodies[handles[b as usize]];
            p += rb.center_of_mass() * self.masses_kg[k];
            vel += rb.linvel() * self.masses_kg[k];
        }
        (p / self.total_mass_kg, vel / self.total_mass_kg)
    }

    /// Moves the `pedestrian_com` frame to the current whole-body centre of mass (call after every step).
    pub fn update_com_frame(&self, physics: &mut PhysicsWorld, handles: &[RigidBodyHandle]) {
        let (p, vel) = self.com(physics, handles);
        let rb = &mut physics.bodies[handles[self.com_frame as usize]];
        rb.set_position(Pose::from_translation(p), false);
        rb.set_linvel(vel, false);
    }

    /// Releases the support at the first contact impulse between a segment and a body that is neither a
    /// segment of the dummy nor the ground (index 0). Returns the release event, whose detail names that
    /// body by its name in `bodies` (the run's bodies in index order: `the vehicle`).
    pub fn release_on_contact(
        &mut self,
        physics: &mut PhysicsWorld,
        handles: &[RigidBodyHandle],
        bodies: &[BodyInfo],
        contacts: &[ContactPoint],
        time_s: f64,
    ) -> Option<Event> {
        if !self.supported {
            return None;
        }
        let is_seg = |b: u32| self.segments.contains(&b);
        let hit = contacts.iter().find(|c| {
            c.normal_impulse_ns > 0.0
                && ((is_seg(c.body1) && !is_seg(c.body2) && c.body2 != GROUND)
                    || (is_seg(c.body2) && !is_seg(c.body1) && c.body1 != GROUND))
        })?;
        self.supported = false;
        for &b in &self.segments {
            physics.bodies[handles[b as usize]].set_gravity_scale(1.0, true);
        }
        let (seg, other) = if is_seg(hit.body1) {
            (hit.body1, hit.body2)
        } else {
            (hit.body2, hit.body1)
        };
        Some(Event {
            kind: "support_released".into(),
            time_s,
            body: seg,
            position_world_m: hit.point_world_m,
            detail: format!(
                "first contact with {}: gravity on for every segment",
                bodies
                    .get(other as usize)
                    .map_or_else(|| format!("body {other}"), |b| format!("the {}", b.name))
            ),
        })
    }

    /// The largest distance between the two anchors of any of the dummy's joints, m.
    pub fn max_joint_gap_m(&self, physics: &PhysicsWorld) -> f64 {
        let multibody = self
            .multibody
            .as_ref()
            .map_or(0.0, |m| m.max_gap_m(physics));
        self.joints
            .iter()
            .filter_map(|h| physics.impulse_joints.get(*h))
            .map(|j| joint_gap(physics, j))
            .fold(multibody, f64::max)
    }
}

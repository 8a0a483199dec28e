//! Probe only (issue 27: `examples/multibody_probe.rs`, docs/performance.md): the dummy's 13 joints as one
//! rapier reduced-coordinate multibody ([`super::compile::JointSolver::Multibody`]) instead of impulse
//! joints. The pelvis is the root, free-floating (6 generalized coordinates); every other segment is a link
//! whose joint has only its free axes as coordinates, so the locked axes cost no constraint rows and no
//! anchor can leave its joint except along the shoulder girdle's slide, past its limits. Owns the multibody's insertion (the same joint frames, limits and
//! springs as the impulse joints, the same initial pose and velocity) and the reading of its joints (its
//! near-limit rows are `step.rs`'s).
//!
//! What rapier's multibody joints (0.36.1, `dynamics/joint/multibody_joint/`) do differently:
//! - a 3-dof (spherical) joint's coordinates are the integral of the relative angular velocity on frame 1's
//!   axes (`MultibodyJoint::integrate`), and its limit rows act on those, not on the relative rotation's
//!   2·atan2(q_i, q_w) that the impulse limits read; the two agree for a rotation about one axis and drift
//!   apart along a path that turns about several (the integral is not a coordinate of the rotation);
//! - a joint with exactly 2 free angular axes is not implemented (`todo!()`): the knees' lateral bending
//!   ([`super::compile::KneeLateral`]) cannot be built;
//! - contacts with a link are solved as generic (multibody) contact constraints, not rapier's SIMD path.
//!
//! Not supported here: the published passive moments (`joint_moments: passive`; E1–E8 do not use them).

use super::compile::DummyModel;
use super::pose::{frames_between, gap_between};
use rapier3d_f64::math::{Rotation, Vector};
use rapier3d_f64::prelude::*;

/// One of the dummy's multibody joints: its handle and its two segments' bodies.
#[derive(Clone, Copy, Debug)]
pub struct MultibodyJointRef {
    pub handle: MultibodyJointHandle,
    pub parent: RigidBodyHandle,
    pub child: RigidBodyHandle,
}

/// The dummy's multibody joints, in the order of `DummyModel::joints`.
#[derive(Clone, Debug)]
pub struct MultibodyJoints {
    pub joints: Vec<MultibodyJointRef>,
}

/// The spatial index (0–2 linear, 3–5 angular) of each free axis of `data`, in rapier's dof order.
fn free_axes(data: &GenericJoint) -> Vec<usize> {
    (0..6)
        .filter(|i| data.locked_axes.bits() & (1 << i) == 0)
        .collect()
}

/// Inserts the joints (parent body, child body, the impulse joint's description) as one multibody rooted at
/// the first joint's parent, in the pose the bodies already have, every segment moving at `velocity_mps`.
/// `implicit_springs`: each axis' ForceBased position motor becomes rapier's implicit joint spring (same
/// stiffness, toward the initial coordinate) and joint damping (same damper); otherwise the motors stay,
/// aimed at the initial coordinate. rapier's default joint damping (0.1 on every angular dof) is removed in
/// both: the impulse joints have none.
// Long because: the joints' insertion, then the one pass over the links that sets coordinates, springs and dampers.
pub fn insert(
    physics: &mut PhysicsWorld,
    model: &DummyModel,
    joints: Vec<(RigidBodyHandle, RigidBodyHandle, GenericJoint)>,
    implicit_springs: bool,
    velocity_mps: Vector,
) -> MultibodyJoints {
    assert!(
        model.knee_lateral.is_none(),
        "multibody joints: rapier has no multibody joint with 2 free angular axes (the knees' lateral bending)"
    );
    assert!(
        model
            .joints
            .iter()
            .all(|j| j.passive.iter().all(Option::is_none)),
        "multibody joints: the passive joint moments are not supported by the probe"
    );
    // The initial coordinate of each free axis: the relative rotation's rotation vector on frame 1's axes
    // (the anchors coincide initially, so the linear ones are 0).
    let mut refs = Vec::new();
    let mut setup = Vec::new();
    for (h1, h2, mut data) in joints {
        let (f1, f2) = frames_between(physics, h1, h2, &data);
        let rel: Rotation = f1.inverse() * f2;
        let rv = rel.to_scaled_axis();
        let coords: Vec<(usize, f64)> = free_axes(&data)
            .into_iter()
            .map(|i| (i, if i < 3 { 0.0 } else { rv[i - 3] }))
            .collect();
        let motors = data.motors;
        let motor_axes = data.motor_axes;
        for &(i, c) in &coords {
            data.motors[i].target_pos = c;
        }
        if implicit_springs {
            data.motor_axes = JointAxesMask::empty();
        }
        let handle = physics
            .multibody_joints
            .insert(h1, h2, data, true)
            .expect("the dummy's joints form a tree");
        refs.push(MultibodyJointRef {
            handle,
            parent: h1,
            child: h2,
        });
        setup.push((handle, coords, motors, motor_axes));
    }
    let (mb, _) = physics
        .multibody_joints
        .get_mut(refs[0].handle)
        .expect("the dummy's multibody");
    let mut disp = vec![0.0; mb.ndofs()];
    let mut damping = vec![0.0; mb.ndofs()];
    for (handle, coords, motors, motor_axes) in &setup {
        let id = physics.multibody_joints.get(*handle).expect("joint").1;
        let (mb, _) = physics.multibody_joints.get_mut(*handle).expect("joint");
        let link = mb.link_mut(id).expect("link");
        let base = link.assembly_id();
        for (dof, &(i, c)) in coords.iter().enumerate() {
            disp[base + dof] = c;
            if implicit_springs && motor_axes.bits() & (1 << i) != 0 {
                let m = &motors[i];
                if m.stiffness > 0.0 {
                    link.joint.set_spring(i, m.stiffness, c);
                }
                damping[base + dof] = m.damping;
            }
        }
    }
    let (mb, _) = physics
        .multibody_joints
        .get_mut(refs[0].handle)
        .expect("the dummy's multibody");
    mb.damping_mut().copy_from_slice(&damping);
    mb.apply_displacements(&disp);
    let mut vel = mb.generalized_velocity_mut();
    vel.fill(0.0);
    for k in 0..3 {
        vel[k] = velocity_mps[k];
    }
    let before: Vec<Vector> = refs
        .iter()
        .map(|r| physics.bodies[r.child].translation())
        .collect();
    mb.forward_kinematics(&physics.bodies, true);
    mb.update_rigid_bodies(&mut physics.bodies, true);
    for (r, b) in refs.iter().zip(before) {
        let moved = (physics.bodies[r.child].translation() - b).length();
        assert!(
            moved < 1e-9,
            "multibody joints: a segment moved {moved} m when its coordinates were set"
        );
    }
    MultibodyJoints { joints: refs }
}

impl MultibodyJoints {
    /// rapier's coordinates of joint `k`'s free angular axes (AngX, then AngY, AngZ), rad: what its limit
    /// rows act on.
    pub fn coords_rad(&self, physics: &PhysicsWorld, k: usize) -> [f64; 3] {
        let (mb, id) = physics
            .multibody_joints
            .get(self.joints[k].handle)
            .expect("joint");
        let c = mb.link(id).expect("link").joint().coords();
        [c[3], c[4], c[5]]
    }

    /// The limit reading (2·atan2(q_i, q_w), rad) of joint `k`'s relative rotation, as the impulse joints'
    /// limits and the measurements read it.
    pub fn angles_rad(&self, physics: &PhysicsWorld, k: usize) -> [f64; 3] {
        let r = &self.joints[k];
        let (mb, id) = physics.multibody_joints.get(r.handle).expect("joint");
        let data = &mb.link(id).expect("link").joint().data;
        let (f1, f2) = frames_between(physics, r.parent, r.child, data);
        super::pose::limit_angles(f1.inverse() * f2)
    }

    /// The largest distance between the two anchors of any of the joints, m, beyond their free linear
    /// travel ([`gap_between`]): nonzero only where the shoulder girdle's slide passes its limits.
    pub fn max_gap_m(&self, physics: &PhysicsWorld) -> f64 {
        self.joints
            .iter()
            .map(|r| {
                let (mb, id) = physics.multibody_joints.get(r.handle).expect("joint");
                let data = &mb.link(id).expect("link").joint().data;
                gap_between(physics, r.parent, r.child, data)
            })
            .fold(0.0, f64::max)
    }
}

//! Inserts a compiled dummy into a rapier world: one dynamic body per segment (origin at its centre of mass,
//! mass and principal inertia given explicitly, colliders massless), capsules for the surface, one impulse
//! joint per anatomical joint (spherical or revolute, with limits and a ForceBased spring-damper toward the
//! initial pose on every free axis; contacts between the two jointed segments disabled, every other pair
//! collides), and a collider-less kinematic body `pedestrian_com` that carries the whole-body centre of
//! mass as its own frame on `/tf`. Also the support: gravity off on the segments until released.

use super::anthropometry::ZeroShape;
use super::compile::{DummyModel, JointSolver, SEGMENT_SOFT_CCD_M};
use super::joints::{JointKind, Side, JOINTS};
use super::passive::PassiveMoment;
use crate::core::trace::{BodyInfo, BodyRole, Pose as TracePose, ShapeGeometry, ShapeInfo};
use crate::core::world::{pedestrian_material, World};
use rapier3d_f64::math::{Pose, Rotation, Vector};
use rapier3d_f64::prelude::*;

/// Name of the whole-body centre-of-mass frame.
pub const COM_FRAME: &str = "pedestrian_com";

/// The dummy's part of a run's world.
#[derive(Clone, Debug)]
pub struct DummyWorld {
    /// Body indices (into `World::bodies`) of the segments, in segment order.
    pub segments: Vec<u32>,
    pub masses_kg: Vec<f64>,
    pub total_mass_kg: f64,
    pub joints: Vec<ImpulseJointHandle>,
    pub head: u32,
    pub pelvis: u32,
    /// Body index of the `pedestrian_com` frame.
    pub com_frame: u32,
    /// Still held (gravity off on every segment).
    pub supported: bool,
    /// Per joint (order of `joints`): the limits of its free angular axes and which of them rapier has
    /// this step (see [`DummyWorld::before_step`]).
    pub limits: Vec<JointLimitState>,
    /// Limit rows only near the limits ([`DummyModel::dynamic_limits`]).
    pub dynamic_limits: bool,
    /// Steps that began with an axis past its limit while rapier did not have its limit row (the margin
    /// was too small for the step before; the row is back from this step on). Expected 0.
    pub limit_misses: u64,
    /// Per joint (order of `joints`): the passive moment of each angular axis, applied as a torque pair
    /// before every step ([`DummyWorld::before_step`]); all `None` unless `joint_moments: passive`.
    pub passive: Vec<[Option<PassiveMoment>; 3]>,
    /// Per joint: the passive torque now applied to its child segment (world frame, N·m; the parent
    /// carries its reaction), so the next step can replace it without touching other torques.
    pub passive_torque_nm: Vec<Vector>,
    /// The joints as one reduced-coordinate multibody instead ([`JointSolver::Multibody`], probe only;
    /// `joints` is then empty).
    pub multibody: Option<super::multibody::MultibodyJoints>,
}

/// The limits of one joint's free angular axes and which of them are given to rapier.
#[derive(Clone, Debug)]
pub struct JointLimitState {
    /// The joint's name (`JOINTS`).
    pub name: &'static str,
    /// Free angular axes (AngX, then AngY, AngZ for a spherical joint).
    pub dofs: usize,
    pub limits_rad: [[f64; 2]; 3],
    /// Bit i: rapier has the limit of free axis i.
    pub enabled: u8,
}

/// A limit row is given to rapier while the axis is within this angle of its limit (or past it), plus
/// [`LIMIT_REACH_STEPS`] steps of travel at the joint's current relative angular speed, rad (5°).
pub const LIMIT_MARGIN_RAD: f64 = 5.0 * std::f64::consts::PI / 180.0;
/// Steps of travel at the current relative angular speed added to [`LIMIT_MARGIN_RAD`].
pub const LIMIT_REACH_STEPS: f64 = 3.0;

pub(super) const ANG_AXES: [JointAxis; 3] = [JointAxis::AngX, JointAxis::AngY, JointAxis::AngZ];

fn v(a: [f64; 3]) -> Vector {
    Vector::new(a[0], a[1], a[2])
}

fn trace_pose(t: Vector, r: Rotation) -> TracePose {
    TracePose {
        translation_m: [t.x, t.y, t.z],
        rotation_xyzw: [r.x, r.y, r.z, r.w],
    }
}

const SEGMENT_COLOR: [f32; 4] = [0.95, 0.75, 0.2, 1.0];
const HEAD_COLOR: [f32; 4] = [0.95, 0.45, 0.15, 1.0];

/// Inserts the dummy with every segment moving at `velocity_mps` (world frame), each body registered with
/// [`World::add_body`]; every collider gets [`pedestrian_material`].
// Long because: one pass over the segments (body, colliders, shapes for the log), then the joints between them.
pub fn insert(world: &mut World, model: &DummyModel, velocity_mps: [f64; 3]) -> DummyWorld {
    let body = &model.body;
    let mut segments = Vec::new();
    let mut seg_handles = Vec::new();
    let gravity_scale = if model.support_until_contact {
        0.0
    } else {
        1.0
    };
    for (s, p) in body.segments.iter().zip(&model.initial_poses) {
        let rb = RigidBodyBuilder::dynamic()
            .pose(Pose::from_parts(p.translation, p.rotation))
            .linvel(v(velocity_mps))
            .gravity_scale(gravity_scale)
            .can_sleep(false)
            .soft_ccd_prediction(SEGMENT_SOFT_CCD_M);
        let h = world.physics.insert_body(rb);
        let com = v(s.com_m);
        let mut shapes = Vec::new();
        for (k, sh) in s.shapes.iter().enumerate() {
            let (collider, geometry, pose_wrt_body) = match *sh {
                ZeroShape::Capsule { a, b, radius } => {
                    let (a, b) = (v(a) - com, v(b) - com);
                    let axis = b - a;
                    let rot = if axis.length() > 1e-12 {
                        Rotation::from_rotation_arc(Vector::Z, axis.normalize())
                    } else {
                        Rotation::IDENTITY
                    };
                    (
                        ColliderBuilder::capsule_from_endpoints(a, b, radius),
                        ShapeGeometry::Capsule {
                            half_height_m: 0.5 * axis.length(),
                            radius_m: radius,
                        },
                        trace_pose(0.5 * (a + b), rot),
                    )
                }
                ZeroShape::Ball { center, radius } => {
                    let c = v(center) - com;
                    (
                        ColliderBuilder::ball(radius).translation(c),
                        ShapeGeometry::Ball { radius_m: radius },
                        trace_pose(c, Rotation::IDENTITY),
                    )
                }
            };
            // The first collider carries the segment's mass properties (its frame is the body frame for a
            // capsule; a ball is offset, so its centre of mass is given relative to the ball).
            let offset = match *sh {
                ZeroShape::Ball { center, .. } => v(center) - com,
                ZeroShape::Capsule { .. } => Vector::ZERO,
            };
            let collider = if k == 0 {
                collider.mass_properties(MassProperties::new(
                    -offset,
                    s.mass_kg,
                    v(s.inertia_kg_m2),
                ))
            } else {
                collider.density(0.0)
            };
            world
                .physics
                .insert_collider(pedestrian_material(collider), Some(h));
            shapes.push(ShapeInfo {
                geometry,
                pose_wrt_body,
                color_rgba: if s.name == "head" {
                    HEAD_COLOR
                } else {
                    SEGMENT_COLOR
                },
            });
        }
        seg_handles.push(h);
        segments.push(world.add_body(
            h,
            BodyInfo {
                name: s.name.to_string(),
                role: BodyRole::Pedestrian,
                mass_kg: s.mass_kg,
                shapes,
            },
        ));
    }

    let mut joints = Vec::new();
    let mut multibody_joints = Vec::new();
    let mut limits = Vec::new();
    for jm in &model.joints {
        let def = &JOINTS[jm.index];
        let (p, c) = (&body.segments[jm.parent], &body.segments[jm.child]);
        let centre = v(body
            .joint_centres
            .iter()
            .find(|(n, _)| *n == def.name)
            .expect("joint centre")
            .1);
        let fr = def.frame_rotation_xyzw();
        let rj = Rotation::from_xyzw(fr[0], fr[1], fr[2], fr[3]);
        let girdle = model
            .shoulder_girdle
            .filter(|_| def.name.starts_with("shoulder_"));
        let mut locked = match def.kind {
            JointKind::Spherical => JointAxesMask::LOCKED_SPHERICAL_AXES,
            JointKind::Revolute => JointAxesMask::LOCKED_REVOLUTE_AXES,
        };
        let knee_lateral = model.knee_lateral.filter(|_| def.name.starts_with("knee_"));
        if knee_lateral.is_some() {
            locked = locked.difference(JointAxesMask::ANG_Y);
        }
        if let Some(g) = girdle {
            locked = locked.difference(JointAxesMask::LIN_Z);
            if g.medial_m > 0.0 {
                locked = locked.difference(JointAxesMask::LIN_X);
            }
        }
        let mut b = GenericJointBuilder::new(locked)
            .local_frame1(Pose::from_parts(centre - v(p.com_m), rj))
            .local_frame2(Pose::from_parts(centre - v(c.com_m), rj))
            .contacts_enabled(false);
        if let Some(g) = girdle {
            // Frame 1 is the upper torso's, turned about z only: its LinZ is the trunk's long axis.
            b = girdle_slide(
                b,
                JointAxis::LinZ,
                g.range_m,
                g.stiffness_n_per_m,
                g.damping_ns_per_m,
            );
            if g.medial_m > 0.0 {
                // Frame 1's X is the trunk's −y (the flexion axis of a `Forward` joint): medial for the
                // left shoulder, lateral for the right.
                let range = if def.side == Side::Right {
                    [-g.medial_m, 0.0]
                } else {
                    [0.0, g.medial_m]
                };
                let k = g.medial_stiffness_n_per_m;
                b = girdle_slide(b, JointAxis::LinX, range, k, g.damping_ns_per_m);
            }
        }
        let axes = ANG_AXES;
        let d = jm.damping_nms_per_rad;
        for (i, axis) in axes.iter().enumerate().take(def.dofs()) {
            let (k, d) = jm.axis_spring(i);
            b = b.limits(*axis, jm.limits_rad[i]);
            // A motor with zero gains would be a rigid velocity lock in rapier: no motor at all for k = c = 0.
            if k > 0.0 || d > 0.0 {
                b = b.motor_model(*axis, MotorModel::ForceBased).motor_position(
                    *axis,
                    jm.spring_target_rad[i],
                    k,
                    d,
                );
            }
        }
        if let Some(kl) = knee_lateral {
            // Always limited (not one of the dynamically limited axes: `JointLimitState` covers flexion only).
            b = b
                .limits(JointAxis::AngY, [-kl.range_rad, kl.range_rad])
                .motor_model(JointAxis::AngY, MotorModel::ForceBased)
                .motor_position(JointAxis::AngY, 0.0, kl.stiffness_nm_per_rad, d);
        }
        limits.push(JointLimitState {
            name: def.name,
            dofs: def.dofs(),
            limits_rad: jm.limits_rad,
            enabled: (1u8 << def.dofs()) - 1,
        });
        let (h1, h2) = (seg_handles[jm.parent], seg_handles[jm.child]);
        match model.joint_solver {
            JointSolver::Impulse => {
                joints.push(world.physics.impulse_joints.insert(h1, h2, b.build(), true))
            }
            JointSolver::Multibody { .. } => multibody_joints.push((h1, h2, b.build())),
        }
    }
    let multibody = match model.joint_solver {
        JointSolver::Impulse => None,
        JointSolver::Multibody { implicit_springs } => Some(super::multibody::insert(
            &mut world.physics,
            model,
            multibody_joints,
            implicit_springs,
            v(velocity_mps),
        )),
    };

    // The whole-body centre of mass as a frame of its own: a kinematic body with no collider.
    let c = super::pose::com(body, &model.initial_poses);
    let h = world.physics.insert_body(
        RigidBodyBuilder::kinematic_position_based()
            .translation(c)
            .linvel(v(velocity_mps)),
    );
    let com_frame = world.add_body(
        h,
        BodyInfo {
            name: COM_FRAME.into(),
            role: BodyRole::Pedestrian,
            mass_kg: 0.0,
            shapes: vec![],
        },
    );

    let idx = |name: &str| segments[body.segment(name).expect("segment")];
    DummyWorld {
        head: idx("head"),
        pelvis: idx("pelvis"),
        masses_kg: body.segments.iter().map(|s| s.mass_kg).collect(),
        total_mass_kg: body.mass_kg,
        segments,
        joints,
        com_frame,
        supported: model.support_until_contact,
        limits,
        dynamic_limits: model.dynamic_limits,
        limit_misses: 0,
        passive: model.joints.iter().map(|j| j.passive).collect(),
        passive_torque_nm: vec![Vector::ZERO; model.joints.len()],
        multibody,
    }
}

/// One free linear axis of the shoulder girdle: its limits (m) and, unless both are zero, a spring (N/m)
/// and damper (N·s/m) toward 0 (a motor with zero gains would be a rigid velocity lock in rapier).
fn girdle_slide(
    b: GenericJointBuilder,
    axis: JointAxis,
    range_m: [f64; 2],
    stiffness_n_per_m: f64,
    damping_ns_per_m: f64,
) -> GenericJointBuilder {
    let b = b.limits(axis, range_m);
    if stiffness_n_per_m > 0.0 || damping_ns_per_m > 0.0 {
        b.motor_model(axis, MotorModel::ForceBased).motor_position(
            axis,
            0.0,
            stiffness_n_per_m,
            damping_ns_per_m,
        )
    } else {
        b
    }
}

/// Distance between a joint's two world anchors, m, less the travel its free linear axis allows (the
/// shoulder girdle's slides along frame 1's z and x within their limits are motion, not a gap).
pub fn joint_gap(physics: &PhysicsWorld, j: &ImpulseJoint) -> f64 {
    super::pose::gap_between(physics, j.body1(), j.body2(), &j.data)
}

/// The world orientations of a joint's two frames (on body 1 and on body 2).
pub fn joint_frames(physics: &PhysicsWorld, j: &ImpulseJoint) -> (Rotation, Rotation) {
    super::pose::frames_between(physics, j.body1(), j.body2(), &j.data)
}

/// rapier's limit reading (2·atan2(q_i, q_w), rad) of a joint's current relative rotation, per axis.
pub fn joint_angles_rad(physics: &PhysicsWorld, j: &ImpulseJoint) -> [f64; 3] {
    let (f1, f2) = joint_frames(physics, j);
    super::pose::limit_angles(f1.inverse() * f2)
}

//! The probe's scene, compiled twice from this one source: by `f64_engine.rs` on rapier3d-f64 (what
//! pedimpact uses) and by `f32_engine.rs` on rapier3d (f32), each under the alias `r` with its own `Real`.
//! It rebuilds a pedimpact run's world from the dumped model (`crate::data`) the way pedimpact does
//! (`src/run_state.rs`, `src/dummy/build.rs`, `src/puck/build.rs`: the same bodies, colliders, materials,
//! joints, insertion order and integration parameters), steps it with pedimpact's per-step joint-limit
//! update (`DummyWorld::before_step`, dynamic limits), and measures it as pedimpact does
//! (`src/run/measure.rs`: touchdown refined in the step, rest; `src/dummy/measure.rs`: penetration, joint gap,
//! joint-limit excess). The state is read out to f64 for the measurements, as pedimpact's `BodyState` is;
//! only the world (and the joint readings taken from it) is in `Real`.
//! Not modelled (the scenes here do not use them): passive joint moments, the support, the vehicle.

use super::{r, Real};
use crate::data::{self, Body, Run, Settings};
use crate::outcome::Outcome;
use r::math::{Pose, Rotation, Vector};
use r::prelude::*;

/// Whether this build's rapier is the f32 one, and its SIMD lanes.
pub const PRECISION_BITS: usize = std::mem::size_of::<Real>() * 8;
pub const SIMD_WIDTH: usize = r::parry::math::SIMD_WIDTH;

/// pedimpact's `LIMIT_MARGIN_RAD` and `LIMIT_REACH_STEPS` (`src/dummy/build.rs`).
const LIMIT_MARGIN_RAD: f64 = 5.0 * std::f64::consts::PI / 180.0;
const LIMIT_REACH_STEPS: f64 = 3.0;
/// pedimpact's `REST_WINDOW_STEPS` (`src/run/measure.rs`).
const REST_WINDOW_STEPS: usize = 10;
const ANG_AXES: [JointAxis; 3] = [JointAxis::AngX, JointAxis::AngY, JointAxis::AngZ];

fn v(a: [f64; 3]) -> Vector {
    Vector::new(a[0] as Real, a[1] as Real, a[2] as Real)
}

fn f(x: Vector) -> [f64; 3] {
    [x.x as f64, x.y as f64, x.z as f64]
}

/// pedimpact's `pedestrian_material` (`src/core/world.rs`).
fn pedestrian_material(c: ColliderBuilder) -> ColliderBuilder {
    c.friction(1.0)
        .friction_combine_rule(CoefficientCombineRule::Multiply)
        .restitution(0.0)
        .restitution_combine_rule(CoefficientCombineRule::Max)
        .active_hooks(ActiveHooks::empty())
}

/// One joint's limits and which limit rows rapier has (pedimpact's `JointLimitState`).
struct LimitState {
    handle: ImpulseJointHandle,
    dofs: usize,
    limits_rad: [[f64; 2]; 3],
    enabled: u8,
}

/// A run's world.
struct World {
    physics: PhysicsWorld,
    ground: RigidBodyHandle,
    /// The pedestrian's bodies (the puck, or the segments in order).
    ped: Vec<RigidBodyHandle>,
    masses: Vec<f64>,
    total_mass: f64,
    joints: Vec<LimitState>,
    dynamic_limits: bool,
    limit_misses: u64,
    /// The dummy's `pedestrian_com` kinematic frame.
    com_frame: Option<RigidBodyHandle>,
}

fn build(run: &Run, offset_x_m: f64) -> World {
    let s: &Settings = &run.settings;
    let mut physics = PhysicsWorld::new();
    physics.gravity = Vector::new(0.0, 0.0, -(s.gravity_mps2 as Real));
    let p = &mut physics.integration_parameters;
    p.dt = s.dt_s as Real;
    p.num_internal_stabilization_iterations = s.stabilization_iterations;
    p.num_solver_iterations = s.substeps;
    p.num_internal_pgs_iterations = s.pgs_iterations;
    p.normalized_prediction_distance = s.prediction_distance_m as Real;
    if let Some([hz, zeta]) = s.contact_softness {
        let soft = SpringCoefficients {
            natural_frequency: hz as Real,
            damping_ratio: zeta as Real,
        };
        p.contact_softness = soft;
        p.static_contact_softness = soft;
    }
    p.contact_recycling = s.contact_recycling;
    p.friction_model = if s.coulomb_friction {
        r::dynamics::FrictionModel::Coulomb
    } else {
        r::dynamics::FrictionModel::Simplified
    };
    let ground = physics.insert_body(RigidBodyBuilder::fixed());
    physics.insert_collider(
        ColliderBuilder::halfspace(nalgebra::Unit::new_unchecked(Vector::Z))
            .friction(s.ground_friction as Real)
            .friction_combine_rule(CoefficientCombineRule::Multiply)
            .restitution(s.ground_restitution as Real)
            .restitution_combine_rule(CoefficientCombineRule::Max),
        Some(ground),
    );
    let shift = [offset_x_m, 0.0, 0.0];
    let at = |a: [f64; 3]| [a[0] + shift[0], a[1] + shift[1], a[2] + shift[2]];
    let mut w = World {
        physics,
        ground,
        ped: Vec::new(),
        masses: Vec::new(),
        total_mass: 0.0,
        joints: Vec::new(),
        dynamic_limits: false,
        limit_misses: 0,
        com_frame: None,
    };
    match &run.body {
        Body::Puck(puck) => {
            let mut rb = RigidBodyBuilder::dynamic()
                .translation(v(at(puck.center_world_m)))
                .linvel(v(run.velocity_mps))
                .can_sleep(false);
            if puck.rotation_locked {
                rb = rb.lock_rotations();
            }
            let h = w.physics.insert_body(rb);
            let collider = pedestrian_material(ColliderBuilder::cylinder(
                (0.5 * puck.thickness_m) as Real,
                puck.radius_m as Real,
            ))
            .rotation(Vector::new(std::f64::consts::FRAC_PI_2 as Real, 0.0, 0.0))
            .mass(puck.mass_kg as Real);
            w.physics.insert_collider(collider, Some(h));
            w.ped.push(h);
            w.masses.push(puck.mass_kg);
            w.total_mass = puck.mass_kg;
        }
        Body::Dummy(d) => insert_dummy(&mut w, d, run.velocity_mps, at),
    }
    w
}

/// pedimpact's `dummy::build::insert`, on this engine.
// Long because: it follows pedimpact's build step by step (segments, then joints, then the frame).
fn insert_dummy(
    w: &mut World,
    d: &data::Dummy,
    velocity_mps: [f64; 3],
    at: impl Fn([f64; 3]) -> [f64; 3],
) {
    assert!(
        !d.support_until_contact,
        "the probe's scenes are not supported"
    );
    for s in &d.segments {
        let q = s.rotation_xyzw;
        let rb = RigidBodyBuilder::dynamic()
            .pose(Pose::from_parts(
                v(at(s.translation_m)),
                Rotation::from_xyzw(q[0] as Real, q[1] as Real, q[2] as Real, q[3] as Real),
            ))
            .linvel(v(velocity_mps))
            .gravity_scale(1.0)
            .can_sleep(false)
            .soft_ccd_prediction(d.soft_ccd_m as Real);
        let h = w.physics.insert_body(rb);
        let com = v(s.com_m);
        for (k, sh) in s.shapes.iter().enumerate() {
            let (collider, offset) = match *sh {
                data::Shape::Capsule { a, b, radius } => {
                    let (a, b) = (v(a) - com, v(b) - com);
                    (
                        ColliderBuilder::capsule_from_endpoints(a, b, radius as Real),
                        Vector::ZERO,
                    )
                }
                data::Shape::Ball { center, radius } => {
                    let c = v(center) - com;
                    (ColliderBuilder::ball(radius as Real).translation(c), c)
                }
            };
            let collider = if k == 0 {
                collider.mass_properties(MassProperties::new(
                    -offset,
                    s.mass_kg as Real,
                    v(s.inertia_kg_m2),
                ))
            } else {
                collider.density(0.0)
            };
            w.physics
                .insert_collider(pedestrian_material(collider), Some(h));
        }
        w.ped.push(h);
        w.masses.push(s.mass_kg);
    }
    w.total_mass = d.total_mass_kg;
    for jm in &d.joints {
        let (p, c) = (&d.segments[jm.parent], &d.segments[jm.child]);
        let centre = v(jm.centre_m);
        let fr = jm.frame_rotation_xyzw;
        let rj = Rotation::from_xyzw(fr[0] as Real, fr[1] as Real, fr[2] as Real, fr[3] as Real);
        let mut locked = if jm.spherical {
            JointAxesMask::LOCKED_SPHERICAL_AXES
        } else {
            JointAxesMask::LOCKED_REVOLUTE_AXES
        };
        if jm.knee_lateral.is_some() {
            locked = locked.difference(JointAxesMask::ANG_Y);
        }
        if let Some(g) = &jm.girdle {
            locked = locked.difference(JointAxesMask::LIN_Z);
            if g.medial_m > 0.0 {
                locked = locked.difference(JointAxesMask::LIN_X);
            }
        }
        let mut b = GenericJointBuilder::new(locked)
            .local_frame1(Pose::from_parts(centre - v(p.com_m), rj))
            .local_frame2(Pose::from_parts(centre - v(c.com_m), rj))
            .contacts_enabled(false);
        if let Some(g) = &jm.girdle {
            b = girdle_slide(
                b,
                JointAxis::LinZ,
                g.range_m,
                g.stiffness_n_per_m,
                g.damping_ns_per_m,
            );
            if g.medial_m > 0.0 {
                let range = if jm.right_side {
                    [-g.medial_m, 0.0]
                } else {
                    [0.0, g.medial_m]
                };
                b = girdle_slide(
                    b,
                    JointAxis::LinX,
                    range,
                    g.medial_stiffness_n_per_m,
                    g.damping_ns_per_m,
                );
            }
        }
        for (i, axis) in ANG_AXES.iter().enumerate().take(jm.dofs) {
            let [k, c] = jm.springs[i];
            let l = jm.limits_rad[i];
            b = b.limits(*axis, [l[0] as Real, l[1] as Real]);
            if k > 0.0 || c > 0.0 {
                b = b.motor_model(*axis, MotorModel::ForceBased).motor_position(
                    *axis,
                    jm.spring_target_rad[i] as Real,
                    k as Real,
                    c as Real,
                );
            }
        }
        if let Some([range, k]) = jm.knee_lateral {
            b = b
                .limits(JointAxis::AngY, [-range as Real, range as Real])
                .motor_model(JointAxis::AngY, MotorModel::ForceBased)
                .motor_position(
                    JointAxis::AngY,
                    0.0,
                    k as Real,
                    jm.damping_nms_per_rad as Real,
                );
        }
        let handle =
            w.physics
                .impulse_joints
                .insert(w.ped[jm.parent], w.ped[jm.child], b.build(), true);
        w.joints.push(LimitState {
            handle,
            dofs: jm.dofs,
            limits_rad: jm.limits_rad,
            enabled: (1u8 << jm.dofs) - 1,
        });
    }
    w.dynamic_limits = d.dynamic_limits;
    let h = w.physics.insert_body(
        RigidBodyBuilder::kinematic_position_based()
            .translation(v(at(d.com_m)))
            .linvel(v(velocity_mps)),
    );
    w.com_frame = Some(h);
}

fn girdle_slide(
    b: GenericJointBuilder,
    axis: JointAxis,
    range_m: [f64; 2],
    k: f64,
    c: f64,
) -> GenericJointBuilder {
    let b = b.limits(axis, [range_m[0] as Real, range_m[1] as Real]);
    if k > 0.0 || c > 0.0 {
        b.motor_model(axis, MotorModel::ForceBased)
            .motor_position(axis, 0.0, k as Real, c as Real)
    } else {
        b
    }
}

/// rapier's limit reading 2·atan2(q_i, q_w) of a joint's relative rotation (pedimpact's `joint_angles_rad`).
fn joint_angles_rad(physics: &PhysicsWorld, j: &ImpulseJoint) -> [f64; 3] {
    let (b1, b2) = (&physics.bodies[j.body1()], &physics.bodies[j.body2()]);
    let f1 = b1.position().rotation * j.data.local_frame1.rotation;
    let f2 = b2.position().rotation * j.data.local_frame2.rotation;
    let q = f1.inverse() * f2;
    let q = if q.w < 0.0 { -q } else { q };
    [q.x, q.y, q.z].map(|c| (2.0 * c.atan2(q.w)) as f64)
}

/// pedimpact's `joint_gap`: anchor distance less the girdle's allowed slide, m.
fn joint_gap(physics: &PhysicsWorld, j: &ImpulseJoint) -> f64 {
    let (b1, b2) = (&physics.bodies[j.body1()], &physics.bodies[j.body2()]);
    let a1 = b1
        .position()
        .transform_point(j.data.local_frame1.translation);
    let a2 = b2
        .position()
        .transform_point(j.data.local_frame2.translation);
    let mut d = a2 - a1;
    for (mask, axis, unit) in [
        (JointAxesMask::LIN_Z, JointAxis::LinZ, Vector::Z),
        (JointAxesMask::LIN_X, JointAxis::LinX, Vector::X),
    ] {
        if j.data.locked_axes.contains(mask) {
            continue;
        }
        let u = (b1.position().rotation * j.data.local_frame1.rotation) * unit;
        let along = d.dot(u);
        let allowed = match j.data.limits(axis) {
            Some(l) => along.clamp(l.min, l.max),
            None => along,
        };
        d -= u * allowed;
    }
    d.length() as f64
}

impl World {
    /// pedimpact's `DummyWorld::before_step` (no passive moments): limit rows only near the limits.
    fn before_step(&mut self) {
        if !self.dynamic_limits {
            return;
        }
        let dt = self.physics.integration_parameters.dt as f64;
        for st in &mut self.joints {
            let Some(j) = self.physics.impulse_joints.get(st.handle) else {
                continue;
            };
            let (b1, b2) = (
                &self.physics.bodies[j.body1()],
                &self.physics.bodies[j.body2()],
            );
            let a = joint_angles_rad(&self.physics, j);
            let reach = LIMIT_MARGIN_RAD
                + LIMIT_REACH_STEPS * (b2.angvel() - b1.angvel()).length() as f64 * dt;
            let mut want = 0u8;
            let mut missed = false;
            for (i, (ai, lim)) in a.iter().zip(&st.limits_rad).enumerate().take(st.dofs) {
                if st.enabled & (1 << i) == 0 && !(*ai >= lim[0] && *ai <= lim[1]) {
                    missed = true;
                }
                if !(*ai > lim[0] + reach && *ai < lim[1] - reach) {
                    want |= 1 << i;
                }
            }
            self.limit_misses += missed as u64;
            if want == st.enabled {
                continue;
            }
            let j = self
                .physics
                .impulse_joints
                .get_mut(st.handle, false)
                .expect("joint");
            for (i, axis) in ANG_AXES.iter().enumerate().take(st.dofs) {
                if want & (1 << i) != 0 {
                    let l = st.limits_rad[i];
                    j.data.set_limits(*axis, [l[0] as Real, l[1] as Real]);
                } else {
                    j.data.limit_axes.remove((*axis).into());
                }
            }
            st.enabled = want;
        }
    }

    /// pedimpact's `update_com_frame`.
    fn update_com_frame(&mut self) {
        let Some(h) = self.com_frame else { return };
        let (mut p, mut vel) = (Vector::ZERO, Vector::ZERO);
        for (k, &b) in self.ped.iter().enumerate() {
            let rb = &self.physics.bodies[b];
            p += rb.center_of_mass() * self.masses[k] as Real;
            vel += rb.linvel() * self.masses[k] as Real;
        }
        let m = self.total_mass as Real;
        let rb = &mut self.physics.bodies[h];
        rb.set_position(Pose::from_translation(p / m), false);
        rb.set_linvel(vel / m, false);
    }

    /// The lowest point of a body's colliders, m (pedimpact's `World::lowest_z`).
    fn lowest_z(&self, h: RigidBodyHandle) -> f64 {
        self.physics.bodies[h]
            .colliders()
            .iter()
            .map(|c| self.physics.colliders[*c].compute_aabb().mins.z as f64)
            .fold(f64::INFINITY, f64::min)
    }

    /// This step's pedestrian–ground contacts: the first pedestrian body (in the narrow phase's order)
    /// with a normal impulse, whether any has one, and the deepest penetration (m) of any point into the
    /// ground; also the deepest pedestrian self-penetration.
    fn ground_contacts(&self) -> (Option<usize>, f64, f64) {
        let p = &self.physics;
        let (mut first, mut depth, mut self_depth) = (None, 0.0f64, 0.0f64);
        for pair in p.narrow_phase.contact_pairs() {
            let (Some(c1), Some(c2)) = (
                p.colliders.get(pair.collider1),
                p.colliders.get(pair.collider2),
            ) else {
                continue;
            };
            let (Some(h1), Some(h2)) = (c1.parent(), c2.parent()) else {
                continue;
            };
            let (k1, k2) = (
                self.ped.iter().position(|h| *h == h1),
                self.ped.iter().position(|h| *h == h2),
            );
            let ped_body = match (k1, k2) {
                (Some(k), None) if h2 == self.ground => Some(k),
                (None, Some(k)) if h1 == self.ground => Some(k),
                _ => None,
            };
            let is_self = k1.is_some() && k2.is_some();
            for m in pair.solver_manifolds() {
                let mut solved = [false; 64];
                for sc in m.data.solver_contacts.iter() {
                    let id = (sc.contact_id[0] & !r::geometry::NEW_CONTACT_BIT) as usize;
                    if id < solved.len() {
                        solved[id] = true;
                    }
                }
                for (k, pt) in m.points.iter().enumerate() {
                    let jn = if solved.get(k).copied().unwrap_or(false) {
                        pt.data.impulse
                    } else {
                        0.0
                    };
                    let d = -(pt.dist as f64);
                    if let Some(b) = ped_body {
                        depth = depth.max(d);
                        if jn > 0.0 && first.is_none() {
                            first = Some(b);
                        }
                    } else if is_self {
                        self_depth = self_depth.max(d);
                    }
                }
            }
        }
        (first, depth, self_depth)
    }
}

/// Runs one of pedimpact's runs on this engine, the pedestrian shifted by `offset_x_m` along x (a plane
/// ground: the same physics, further from the origin). Returns the measurements and this thread's CPU
/// time for the whole run (world build included).
// Long because: pedimpact's run loop and its measurements (`src/run/measure.rs`) in one pass.
pub fn simulate(run: &Run, offset_x_m: f64) -> Outcome {
    let t0 = crate::outcome::thread_cpu_s();
    let s = &run.settings;
    let mut w = build(run, offset_x_m);
    let (dt, g) = (s.dt_s, s.gravity_mps2);
    let n = w.ped.len();
    let states = |w: &World| -> Vec<([f64; 3], [f64; 3])> {
        w.ped
            .iter()
            .map(|h| {
                let rb = &w.physics.bodies[*h];
                (f(rb.translation()), f(rb.linvel()))
            })
            .collect()
    };
    // pedimpact's measurements divide by the sum of the segment masses (`Measurements::new`), its
    // `pedestrian_com` frame by the body's mass (`DummyWorld::total_mass_kg`): they may differ by an ulp.
    let (masses, total_mass): (Vec<f64>, f64) = (w.masses.clone(), w.masses.iter().sum());
    let com_of = |st: &[([f64; 3], [f64; 3])]| {
        let (mut p, mut vel) = ([0.0; 3], [0.0; 3]);
        for (k, (x, u)) in st.iter().enumerate() {
            for i in 0..3 {
                p[i] += masses[k] * x[i];
                vel[i] += masses[k] * u[i];
            }
        }
        (p.map(|x| x / total_mass), vel.map(|x| x / total_mass))
    };
    let st0 = states(&w);
    let (start_com, v0) = com_of(&st0);
    let (mut prev_com, mut prev_vel, mut prev_time, mut last_com) = (start_com, v0, 0.0, start_com);
    let mut prev_lowest: Vec<f64> = w.ped.iter().map(|h| w.lowest_z(*h)).collect();
    let mut flight = true;
    let mut touchdown: Option<(f64, [f64; 3])> = None;
    let mut window: std::collections::VecDeque<Vec<[f64; 3]>> = Default::default();
    let mut rest_since: Option<f64> = None;
    let (mut at_rest, mut finite) = (false, true);
    let (mut pen, mut self_pen, mut gap, mut excess) = (0.0f64, 0.0f64, 0.0f64, 0.0f64);
    let max_steps = (s.duration_s / dt).ceil() as u64;
    let mut steps = 0;
    for step in 1..=max_steps {
        steps = step;
        w.before_step();
        w.physics.step();
        w.update_com_frame();
        let time_s = step as f64 * dt;
        let st = states(&w);
        if st
            .iter()
            .any(|(x, u)| x.iter().chain(u).any(|c| !c.is_finite()))
        {
            finite = false;
            break;
        }
        let (first, depth, sdepth) = w.ground_contacts();
        pen = pen.max(depth);
        self_pen = self_pen.max(sdepth);
        for (_, j) in w.physics.impulse_joints.iter() {
            gap = gap.max(joint_gap(&w.physics, j));
        }
        for l in &w.joints {
            if let Some(j) = w.physics.impulse_joints.get(l.handle) {
                let a = joint_angles_rad(&w.physics, j);
                for (ai, lim) in a.iter().zip(&l.limits_rad).take(l.dofs) {
                    excess = excess.max(lim[0] - ai).max(ai - lim[1]);
                }
            }
        }
        let (com, vel) = com_of(&st);
        if flight {
            if let Some(k) = first {
                let started_on_ground = prev_time == 0.0 && prev_lowest[k] <= 1e-6;
                let tau = if started_on_ground {
                    0.0
                } else {
                    let (z, vz) = (prev_lowest[k], prev_vel[2]);
                    let disc = vz * vz + 2.0 * g * z.max(0.0);
                    ((vz + disc.sqrt()) / g).clamp(0.0, dt)
                };
                touchdown = Some((
                    prev_time + tau,
                    [
                        prev_com[0] + prev_vel[0] * tau,
                        prev_com[1] + prev_vel[1] * tau,
                        prev_com[2] + prev_vel[2] * tau - 0.5 * g * tau * tau,
                    ],
                ));
                flight = false;
            }
        }
        let span = REST_WINDOW_STEPS as f64 * dt;
        let full = window.len() == REST_WINDOW_STEPS;
        let still = (0..n).all(|k| {
            let (p, u) = st[k];
            let now = (u[0] * u[0] + u[1] * u[1] + u[2] * u[2]).sqrt() < s.rest_speed_mps;
            now || (full && {
                let old = window.front().expect("full window")[k];
                let d = [0, 1, 2].map(|i| p[i] - old[i]);
                (d[0] * d[0] + d[1] * d[1] + d[2] * d[2]).sqrt() < s.rest_speed_mps * span
            })
        });
        if full {
            window.pop_front();
        }
        window.push_back(st.iter().map(|(p, _)| *p).collect());
        if still {
            let since = *rest_since.get_or_insert(time_s);
            if time_s - since >= s.rest_hold_s - 1e-12 && !flight {
                at_rest = true;
            }
        } else {
            rest_since = None;
        }
        for (k, h) in w.ped.iter().enumerate() {
            prev_lowest[k] = w.lowest_z(*h);
        }
        prev_com = com;
        prev_vel = vel;
        prev_time = time_s;
        last_com = com;
        if at_rest {
            break;
        }
    }
    let cpu_s = crate::outcome::thread_cpu_s() - t0;
    let hd = |a: [f64; 3], b: [f64; 3]| ((a[0] - b[0]).powi(2) + (a[1] - b[1]).powi(2)).sqrt();
    Outcome {
        status: if !finite {
            "non-finite".into()
        } else if at_rest {
            "rest".into()
        } else {
            "duration_limit".into()
        },
        steps,
        simulated_s: steps as f64 * dt,
        cpu_s,
        total_travel_m: if at_rest {
            hd(last_com, start_com)
        } else {
            f64::NAN
        },
        airborne_time_s: touchdown.map_or(f64::NAN, |t| t.0),
        airborne_distance_m: touchdown.map_or(f64::NAN, |t| hd(t.1, start_com)),
        max_penetration_ground_m: pen,
        max_penetration_self_m: self_pen,
        max_joint_gap_m: gap,
        max_joint_limit_excess_rad: excess,
        limit_misses: w.limit_misses,
    }
}

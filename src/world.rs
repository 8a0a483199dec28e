//! Builds the rapier world of one run from its compiled [`Model`]: the ground, the pedestrian's bodies and
//! colliders, materials set so the solver's effective coefficients equal the model's, and the integration
//! parameters. Also describes each body (name, role, mass, shapes) for the log.
//!
//! Materials: every collider uses the `Multiply` friction rule and the `Max` restitution rule. Pedestrian
//! colliders carry friction 1 and restitution 0, the other surface carries the pair's coefficients, so
//! pedestrian–X contacts get exactly X's pair values (and pedestrian self-contacts friction 1, restitution 0).

use crate::model::{Model, PedestrianModel};
use crate::scenario::FrictionModel;
use crate::trace::{BodyInfo, BodyRole, BodyState, Pose, ShapeGeometry, ShapeInfo};
use rapier3d_f64::prelude::*;

/// The mutable state of one run: the rapier world and the map from rapier handles to our body indices.
pub struct World {
    pub physics: PhysicsWorld,
    /// One entry per body, in the order of [`World::bodies`]; the ground is index 0.
    pub handles: Vec<RigidBodyHandle>,
    pub bodies: Vec<BodyInfo>,
    /// Indices of the pedestrian's bodies (the puck, or every dummy segment).
    pub pedestrian: Vec<u32>,
    pub ground_collider: ColliderHandle,
    /// Index of the vehicle's body, if the run has one (see `vehicle::insert`).
    pub vehicle: Option<u32>,
    /// The dummy's joints, landmarks and support, if the pedestrian is the dummy (see `dummy::build`).
    pub dummy: Option<crate::dummy::DummyWorld>,
}

pub const GROUND: u32 = 0;

impl World {
    /// One physics step: the dummy's per-step joint update ([`crate::dummy::DummyWorld::before_step`]),
    /// then `physics.step()`. Everything that steps a world with a dummy goes through here.
    pub fn step_physics(&mut self) {
        if let Some(d) = self.dummy.as_mut() {
            d.before_step(&mut self.physics);
        }
        self.physics.step();
    }
}

/// Default speculative-contact distance of a vehicle run, in steps of the vehicle's travel (at least rapier's
/// 0.02 m). rapier predicts contacts at most one step of relative travel ahead (soft CCD), and with no margin
/// a first contact can be solved one step late: at 41–43 mph and 1 ms the car then entered a thigh by
/// 18.4 mm. A struck leg's far end swings faster than the car, so two steps: 40 mm at 45 mph (at 1.5 steps,
/// 30 mm, the bumper still drove a shank 10–11 mm into the other in 7 of 1240 E9 members at 42 mph; at
/// 40 mm none, worst 1.1 mm). `integrator.prediction_distance` overrides it.
pub const PREDICTION_STEPS_OF_TRAVEL: f64 = 2.0;

/// Builds the world at t = 0.
pub fn build(model: &Model) -> World {
    let mut physics = PhysicsWorld::new();
    physics.gravity = Vector::new(0.0, 0.0, -model.gravity_mps2);
    let p = &mut physics.integration_parameters;
    let i = &model.integrator;
    p.dt = i.dt_s;
    p.num_solver_iterations = i.substeps as usize;
    p.num_internal_pgs_iterations = i.pgs_iterations as usize;
    p.num_internal_stabilization_iterations = i.stabilization_iterations as usize;
    // The length unit is 1 m, so the normalised distance is the distance in metres.
    p.normalized_prediction_distance = i.prediction_distance_m.unwrap_or_else(|| {
        let vehicle_mps = model.vehicle.as_ref().map_or(0.0, |v| v.speed_mps);
        p.normalized_prediction_distance
            .max(PREDICTION_STEPS_OF_TRAVEL * vehicle_mps * i.dt_s)
    });
    p.contact_recycling = i.contact_recycling;
    p.friction_model = match i.friction_model {
        FrictionModel::Coulomb => rapier3d_f64::dynamics::FrictionModel::Coulomb,
        FrictionModel::Simplified => rapier3d_f64::dynamics::FrictionModel::Simplified,
    };
    if let Some((hz, zeta)) = i.contact_softness {
        let soft = SpringCoefficients {
            natural_frequency: hz,
            damping_ratio: zeta,
        };
        p.contact_softness = soft;
        p.static_contact_softness = soft;
    }

    let mut handles = Vec::new();
    let mut bodies = Vec::new();

    // Ground: a halfspace (a huge cuboid breaks cylinder contacts in f32/f64 GJK; see the rapier notes).
    let ground_body = physics.insert_body(RigidBodyBuilder::fixed());
    let ground_collider = physics.insert_collider(
        ColliderBuilder::halfspace(nalgebra::Unit::new_unchecked(Vector::Z))
            .friction(model.pedestrian_ground.friction)
            .friction_combine_rule(CoefficientCombineRule::Multiply)
            .restitution(model.pedestrian_ground.restitution)
            .restitution_combine_rule(CoefficientCombineRule::Max),
        Some(ground_body),
    );
    handles.push(ground_body);
    bodies.push(BodyInfo {
        name: "ground".into(),
        role: BodyRole::Ground,
        mass_kg: 0.0,
        shapes: vec![ShapeInfo {
            geometry: ShapeGeometry::GroundPlane { half_size_m: 100.0 },
            pose_wrt_body: Pose::IDENTITY,
            color_rgba: [0.55, 0.55, 0.5, 1.0],
        }],
    });

    let mut pedestrian = Vec::new();
    let mut dummy = None;
    match &model.pedestrian {
        PedestrianModel::Puck(puck) => {
            let v = model.pedestrian_velocity_mps;
            let c = puck.center_world_m;
            let mut rb = RigidBodyBuilder::dynamic()
                .translation(Vector::new(c[0], c[1], c[2]))
                .linvel(Vector::new(v[0], v[1], v[2]))
                .can_sleep(false);
            if puck.rotation_locked {
                rb = rb.lock_rotations();
            }
            let h = physics.insert_body(rb);
            // rapier's cylinder axis is y; turn it to the body's z so the puck stands on its face.
            let collider = pedestrian_material(ColliderBuilder::cylinder(
                0.5 * puck.thickness_m,
                puck.radius_m,
            ))
            .rotation(Vector::new(std::f64::consts::FRAC_PI_2, 0.0, 0.0))
            .mass(puck.mass_kg);
            physics.insert_collider(collider, Some(h));
            pedestrian.push(handles.len() as u32);
            handles.push(h);
            bodies.push(BodyInfo {
                name: "puck".into(),
                role: BodyRole::Pedestrian,
                mass_kg: puck.mass_kg,
                shapes: vec![ShapeInfo {
                    geometry: ShapeGeometry::Cylinder {
                        half_height_m: 0.5 * puck.thickness_m,
                        radius_m: puck.radius_m,
                    },
                    pose_wrt_body: Pose::IDENTITY,
                    color_rgba: [0.9, 0.45, 0.1, 1.0],
                }],
            });
        }
        PedestrianModel::Dummy(d) => {
            let w = crate::dummy::build::insert(
                &mut physics,
                d,
                model.pedestrian_velocity_mps,
                &mut handles,
                &mut bodies,
                pedestrian_material,
            );
            pedestrian = w.segments.clone();
            dummy = Some(w);
        }
    }
    // The vehicle, placed relative to the pedestrian as built (its rearmost point and centre of mass).
    let mut vehicle = None;
    if let Some(v) = &model.vehicle {
        let ped: Vec<RigidBodyHandle> = pedestrian.iter().map(|&i| handles[i as usize]).collect();
        let at = crate::vehicle::placement(&physics, v, &ped);
        let (h, info) = crate::vehicle::insert(
            &mut physics,
            v,
            at,
            ground_collider,
            model.pedestrian_vehicle,
        );
        vehicle = Some(handles.len() as u32);
        handles.push(h);
        bodies.push(info);
    }
    World {
        physics,
        handles,
        bodies,
        pedestrian,
        ground_collider,
        vehicle,
        dummy,
    }
}

/// The material every pedestrian collider carries (see the module doc).
/// The material of every pedestrian collider (see the module doc): friction 1 (`Multiply`), restitution 0
/// (`Max`), so a contact takes the other surface's pair coefficients.
pub fn pedestrian_material(c: ColliderBuilder) -> ColliderBuilder {
    c.friction(1.0)
        .friction_combine_rule(CoefficientCombineRule::Multiply)
        .restitution(0.0)
        .restitution_combine_rule(CoefficientCombineRule::Max)
        .active_hooks(ActiveHooks::empty())
}

impl World {
    /// The state of every body, in [`World::bodies`] order.
    pub fn states(&self, out: &mut Vec<BodyState>) {
        out.clear();
        for h in &self.handles {
            let rb = &self.physics.bodies[*h];
            let t = rb.translation();
            let r = rb.rotation();
            let v = rb.linvel();
            let w = rb.angvel();
            out.push(BodyState {
                pose: Pose {
                    translation_m: [t.x, t.y, t.z],
                    rotation_xyzw: [r.x, r.y, r.z, r.w],
                },
                linvel_mps: [v.x, v.y, v.z],
                angvel_radps: [w.x, w.y, w.z],
            });
        }
    }

    /// The lowest point of a body's colliders above the ground plane, m (from their world AABBs).
    pub fn lowest_z(&self, body: u32) -> f64 {
        let rb = &self.physics.bodies[self.handles[body as usize]];
        rb.colliders()
            .iter()
            .map(|c| self.physics.colliders[*c].compute_aabb().mins.z)
            .fold(f64::INFINITY, f64::min)
    }
}

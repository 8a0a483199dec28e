//! The state of one run ([`RunState`]) and [`build`], which makes it: the rapier world of the run, built
//! from its compiled [`Model`], with the ground, the pedestrian's bodies and
//! colliders, materials set so the solver's effective coefficients equal the model's, and the integration
//! parameters. Also describes each body (name, role, mass, shapes) for the log.
//!
//! Materials: every collider uses the `Multiply` friction rule and the `Max` restitution rule. Pedestrian
//! colliders carry friction 1 and restitution 0, the other surface carries the pair's coefficients, so
//! pedestrian–X contacts get exactly X's pair values (and pedestrian self-contacts friction 1, restitution 0).

use crate::core::surface::ContactSoftness;
use crate::core::trace::{BodyInfo, BodyRole, Pose, ShapeGeometry, ShapeInfo};
use crate::core::world::World;
use crate::dummy::DummyWorld;
use crate::model::{Model, PedestrianModel};
use crate::scenario::FrictionModel;
use crate::vehicle::VehicleRun;
use rapier3d_f64::prelude::*;

/// The mutable state of one run's world and bodies (MuJoCo's mjData; the run stage's own measurements are
/// `run::data::RunData`, beside it): the rapier world with its body index, and each body kind's per-run
/// state: the dummy's (joints, landmarks, support) if the pedestrian is the dummy, the vehicle's (its
/// controller, measurements and compliant zones) if the run has one. Reads of the world go through
/// `Deref` ([`World`]'s fields and methods).
pub struct RunState {
    pub world: World,
    pub dummy: Option<DummyWorld>,
    /// Named apart from [`World::vehicle`] (the vehicle's body index), which `Deref` also reaches.
    pub vehicle_run: Option<VehicleRun>,
    /// The compliant front zones' contact hook (`vehicle.front.zones` on only).
    pub zone_hooks: Option<crate::vehicle::zones::ZoneHooks>,
}

impl std::ops::Deref for RunState {
    type Target = World;
    fn deref(&self) -> &World {
        &self.world
    }
}

impl std::ops::DerefMut for RunState {
    fn deref_mut(&mut self) -> &mut World {
        &mut self.world
    }
}

impl RunState {
    /// One physics step: the dummy's per-step joint update ([`DummyWorld::before_step`]), then
    /// `physics.step()`. Everything that steps a world with a dummy goes through here.
    pub fn step_physics(&mut self) {
        if let Some(d) = self.dummy.as_mut() {
            d.before_step(&mut self.world.physics);
        }
        match &self.zone_hooks {
            Some(h) => self.world.physics.step_with_events(h, &()),
            None => self.world.physics.step(),
        }
    }
}

/// Builds the world at t = 0.
// Long because: adds each body kind's bodies and joints in the run's order.
pub fn build(model: &Model) -> RunState {
    let mut physics = PhysicsWorld::new();
    physics.gravity = Vector::new(0.0, 0.0, -model.gravity_mps2);
    let p = &mut physics.integration_parameters;
    let i = &model.integrator;
    p.dt = i.dt_s;
    p.num_internal_stabilization_iterations = i.stabilization_iterations as usize;
    // Substeps, PGS iterations, contact softness and the prediction distance (the run starts at the
    // impact's settings; `src/run/phases.rs` may change them between steps).
    SolverSettings::impact(model).apply(p);
    p.contact_recycling = i.contact_recycling;
    p.warmstart_joints = i.warmstart_joints;
    p.friction_model = match i.friction_model {
        FrictionModel::Coulomb => rapier3d_f64::dynamics::FrictionModel::Coulomb,
        FrictionModel::Simplified => rapier3d_f64::dynamics::FrictionModel::Simplified,
    };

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
    let mut world = World {
        physics,
        handles: vec![ground_body],
        bodies: vec![BodyInfo {
            name: "ground".into(),
            role: BodyRole::Ground,
            mass_kg: 0.0,
            shapes: vec![ShapeInfo {
                geometry: ShapeGeometry::GroundPlane { half_size_m: 100.0 },
                pose_wrt_body: Pose::IDENTITY,
                color_rgba: [0.55, 0.55, 0.5, 1.0],
            }],
        }],
        pedestrian: Vec::new(),
        ground_collider,
        vehicle: None,
    };

    let mut dummy = None;
    match &model.pedestrian {
        PedestrianModel::Puck(puck) => {
            let b = crate::puck::build::insert(&mut world, puck, model.pedestrian_velocity_mps);
            world.pedestrian.push(b);
        }
        PedestrianModel::Dummy(d) => {
            let w = crate::dummy::build::insert(&mut world, d, model.pedestrian_velocity_mps);
            world.pedestrian = w.segments.clone();
            dummy = Some(w);
        }
    }
    let mut zone_hooks = None;
    // The vehicle, placed relative to the pedestrian as built (its rearmost point and centre of mass).
    if let Some(v) = &model.vehicle {
        let ped: Vec<RigidBodyHandle> = world
            .pedestrian
            .iter()
            .map(|&i| world.handles[i as usize])
            .collect();
        let at = crate::vehicle::placement(&world.physics, v, &ped);
        let (h, info) = crate::vehicle::insert(
            &mut world.physics,
            v,
            at,
            ground_collider,
            model.pedestrian_vehicle,
        );
        world.vehicle = Some(world.add_body(h, info));
        zone_hooks = v
            .zones
            .clone()
            .map(|model| crate::vehicle::zones::ZoneHooks { model, vehicle: h });
    }
    let head = dummy.as_ref().map(|d: &DummyWorld| d.head);
    let vehicle_run = VehicleRun::new(model.vehicle.as_ref(), &world, head, i.dt_s);
    RunState {
        world,
        dummy,
        vehicle_run,
        zone_hooks,
    }
}

// ---------------------------------------------------------------------------------------------------------
// The solver settings of a phase (`src/run/phases.rs` switches between them; the world starts at the
// impact's).

/// PGS iterations per substep of the free phase (E1–E8's, `scenarios/paper/e3-e7-launch-angle-dummy.yaml`).
pub const FREE_PGS_ITERATIONS: u32 = 4;
/// Speculative-contact distance of the free phase, m (rapier's default, E1–E8's).
pub const FREE_PREDICTION_DISTANCE_M: f64 = 0.02;

/// The solver settings that change between phases.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct SolverSettings {
    /// rapier's `num_solver_iterations`.
    pub substeps: u32,
    /// rapier's `num_internal_pgs_iterations`.
    pub pgs_iterations: u32,
    /// Every contact's softness (dynamic and static); None: rapier's defaults.
    pub contact_softness: Option<ContactSoftness>,
    /// Speculative-contact distance, m (rapier's `normalized_prediction_distance`, length unit 1 m).
    pub prediction_distance_m: f64,
}

impl SolverSettings {
    /// The scenario's `integrator` block (the impact's settings, and every step's with `phases: fixed`).
    pub fn impact(model: &Model) -> Self {
        let i = &model.integrator;
        let rapier_default = IntegrationParameters::default().normalized_prediction_distance;
        SolverSettings {
            substeps: i.substeps,
            pgs_iterations: i.pgs_iterations,
            contact_softness: i.contact_softness,
            // None (no vehicle, none set): rapier's default (the vehicle default is resolved in
            // `scenario::defaults`).
            prediction_distance_m: i.prediction_distance_m.unwrap_or(rapier_default),
        }
    }

    /// The free phase's settings: E1–E8's PGS iterations and prediction distance where smaller than the
    /// impact's; the impact's substeps and contact softness.
    pub fn free(impact: &Self) -> Self {
        SolverSettings {
            substeps: impact.substeps,
            pgs_iterations: impact.pgs_iterations.min(FREE_PGS_ITERATIONS),
            contact_softness: impact.contact_softness,
            prediction_distance_m: impact.prediction_distance_m.min(FREE_PREDICTION_DISTANCE_M),
        }
    }

    /// Sets them on rapier's parameters (they may change between steps).
    pub fn apply(&self, p: &mut IntegrationParameters) {
        p.num_solver_iterations = self.substeps as usize;
        p.num_internal_pgs_iterations = self.pgs_iterations as usize;
        p.normalized_prediction_distance = self.prediction_distance_m;
        if let Some(c) = self.contact_softness {
            let soft = SpringCoefficients {
                natural_frequency: c.natural_frequency_hz,
                damping_ratio: c.damping_ratio,
            };
            p.contact_softness = soft;
            p.static_contact_softness = soft;
        } else {
            let d = IntegrationParameters::default();
            p.contact_softness = d.contact_softness;
            p.static_contact_softness = d.static_contact_softness;
        }
    }

    pub fn describe(&self) -> String {
        let hz = self
            .contact_softness
            .map_or("rapier's default".to_string(), |c| {
                format!("{} Hz", c.natural_frequency_hz)
            });
        format!(
            "{} substeps, {} PGS, contacts {hz}, prediction {:.1} mm",
            self.substeps,
            self.pgs_iterations,
            self.prediction_distance_m * 1e3
        )
    }
}

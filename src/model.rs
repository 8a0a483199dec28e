//! The compiled model of one run: every quantity in SI, angles in radians, presets resolved, defaults
//! filled. Immutable once built; the world stage builds a rapier world from it and nothing downstream
//! sees the scenario's strings or units. (MuJoCo's mjModel, for one run.)

use crate::scenario::{self, FrictionModel, Pedestrian, Rotation, RunSpec};
use crate::trace::Parameter;

/// A compiled run.
#[derive(Clone, Debug)]
pub struct Model {
    pub run_id: String,
    pub scenario_path: String,
    /// The resolved scenario as JSON (SI numbers), stored in the log.
    pub resolved_scenario_json: String,
    pub parameters: Vec<Parameter>,
    pub seed: u64,
    /// Experiment id (`E1` … `E10`) the scenario declares, if any.
    pub experiment: Option<String>,
    /// Gravitational acceleration magnitude, m/s², acting along −z.
    pub gravity_mps2: f64,
    pub pedestrian: PedestrianModel,
    /// Initial velocity of the pedestrian's centre of mass, world frame, m/s.
    pub pedestrian_velocity_mps: [f64; 3],
    /// Pedestrian–ground contact coefficients (effective in the solver).
    pub pedestrian_ground: SurfacePair,
    /// Pedestrian–vehicle contact coefficients (effective in the solver, on every vehicle surface).
    pub pedestrian_vehicle: SurfacePair,
    /// The striking vehicle, if any (presets resolved, SI).
    pub vehicle: Option<crate::vehicle::VehicleModel>,
    pub integrator: IntegratorModel,
    pub record: RecordModel,
}

#[derive(Clone, Debug)]
pub enum PedestrianModel {
    Puck(PuckModel),
    /// The articulated dummy (segments, joints, initial poses; see `src/dummy/`).
    Dummy(crate::dummy::DummyModel),
}

/// A cylinder standing on its flat face, axis along world z at t = 0.
#[derive(Clone, Debug)]
pub struct PuckModel {
    pub mass_kg: f64,
    pub radius_m: f64,
    pub thickness_m: f64,
    pub rotation_locked: bool,
    /// Centre of the cylinder (its centre of mass) at t = 0, world frame, m.
    pub center_world_m: [f64; 3],
}

#[derive(Clone, Copy, Debug, PartialEq)]
pub struct SurfacePair {
    pub friction: f64,
    pub restitution: f64,
}

#[derive(Clone, Copy, Debug)]
pub struct IntegratorModel {
    pub dt_s: f64,
    pub substeps: u32,
    pub pgs_iterations: u32,
    pub stabilization_iterations: u32,
    pub friction_model: FrictionModel,
    pub duration_s: f64,
    pub rest_speed_mps: f64,
    pub rest_hold_s: f64,
    /// Soft-contact natural frequency (Hz) and damping ratio for every contact; None: rapier's defaults.
    pub contact_softness: Option<(f64, f64)>,
    /// Speculative-contact distance, m; None: rapier's default (0.02 m).
    pub prediction_distance_m: Option<f64>,
    /// rapier's contact recycling (stale contact points while a pair moves less than 0.05 m).
    pub contact_recycling: bool,
}

#[derive(Clone, Copy, Debug)]
pub struct RecordModel {
    pub pose_every_n_steps: u32,
    pub contacts: bool,
}

/// Compiles one expanded run. Cannot fail: the scenario stage has already validated ranges.
pub fn compile(run: &RunSpec) -> Model {
    let s = &run.scenario;
    let resolved_scenario_json = serde_json::to_string(s).expect("scenario serialises");
    let resolved: serde_json::Value =
        serde_json::from_str(&resolved_scenario_json).expect("valid json");
    let parameters = run
        .sweep_values
        .iter()
        .map(|(path, _)| {
            let mut v = &resolved;
            for part in path.split('.') {
                v = &v[part];
            }
            match v.as_f64() {
                Some(x) => Parameter::number(path.clone(), x, scenario::field_unit(s, path)),
                // A named value (a preset, pose, sex, friction model) or a flag.
                None => Parameter::text(
                    path.clone(),
                    v.as_str()
                        .map(str::to_string)
                        .unwrap_or_else(|| v.to_string()),
                ),
            }
        })
        .collect();
    let pedestrian = match &s.pedestrian {
        Pedestrian::Puck(p) => PedestrianModel::Puck(PuckModel {
            mass_kg: p.mass.si(),
            radius_m: p.radius.si(),
            thickness_m: p.thickness.si(),
            rotation_locked: p.rotation == Rotation::Locked,
            center_world_m: [
                p.position.x.si(),
                p.position.y.si(),
                p.position.z.si() + 0.5 * p.thickness.si(),
            ],
        }),
        Pedestrian::Dummy(d) => PedestrianModel::Dummy(crate::dummy::DummyModel::compile(d)),
    };
    let pedestrian_velocity_mps = match &s.launch {
        Some(l) => {
            let (v, th, psi) = (l.speed.si(), l.angle.si(), l.heading.si());
            [
                v * th.cos() * psi.cos(),
                v * th.cos() * psi.sin(),
                v * th.sin(),
            ]
        }
        None => [0.0; 3],
    };
    let i = &s.integrator;
    Model {
        run_id: run.run_id.clone(),
        scenario_path: run.scenario_path.display().to_string(),
        resolved_scenario_json,
        parameters,
        seed: s.seed,
        experiment: s.experiment.clone(),
        gravity_mps2: i.gravity.si(),
        pedestrian,
        pedestrian_velocity_mps,
        pedestrian_ground: SurfacePair {
            friction: s.contact.pedestrian_ground.friction,
            restitution: s.contact.pedestrian_ground.restitution,
        },
        pedestrian_vehicle: SurfacePair {
            friction: s.contact.pedestrian_vehicle.friction,
            restitution: s.contact.pedestrian_vehicle.restitution,
        },
        vehicle: s.vehicle.as_ref().map(crate::vehicle::compile),
        integrator: IntegratorModel {
            dt_s: i.dt.si(),
            substeps: i.substeps,
            pgs_iterations: i.pgs_iterations,
            stabilization_iterations: i.stabilization_iterations,
            friction_model: i.friction_model,
            duration_s: i.duration.si(),
            rest_speed_mps: i.rest_speed.si(),
            rest_hold_s: i.rest_hold.si(),
            contact_softness: match (i.contact_frequency, i.contact_damping_ratio) {
                (None, None) => None,
                (f, z) => Some((f.map(|f| f.si()).unwrap_or(30.0), z.unwrap_or(10.0))),
            },
            prediction_distance_m: i.prediction_distance.map(|d| d.si()),
            contact_recycling: i.contact_recycling,
        },
        record: RecordModel {
            pose_every_n_steps: s.record.pose_every,
            contacts: s.record.contacts,
        },
    }
}

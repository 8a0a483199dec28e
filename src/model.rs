//! The compiled model of one run: every quantity in SI, angles in radians, presets resolved, defaults
//! filled. Immutable once built; the world stage builds a rapier world from it and nothing downstream
//! sees the scenario's strings or units. (MuJoCo's mjModel, for one run.)

use crate::core::surface::{ContactSoftness, SurfacePair};
use crate::core::trace::Parameter;
use crate::puck::PuckModel;
use crate::scenario::{self, FrictionModel, Pedestrian, RunSpec};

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

/// The compiled pedestrian, by body kind.
#[derive(Clone, Debug)]
pub enum PedestrianModel {
    /// The puck (`src/puck/`).
    Puck(PuckModel),
    /// The articulated dummy (segments, joints, initial poses; see `src/dummy/`).
    Dummy(crate::dummy::DummyModel),
}

#[derive(Clone, Copy, Debug)]
/// How the run is stepped and when it stops (the scenario's `integrator:` block in SI).
pub struct IntegratorModel {
    /// Fixed time step, s.
    pub dt_s: f64,
    /// Solver substeps per step (rapier's `num_solver_iterations`).
    pub substeps: u32,
    /// PGS iterations per substep (rapier's `num_internal_pgs_iterations`).
    pub pgs_iterations: u32,
    /// Stabilisation iterations per substep (rapier's `num_internal_stabilization_iterations`).
    pub stabilization_iterations: u32,
    /// rapier's friction model.
    pub friction_model: FrictionModel,
    /// Simulated time after which a run that has not come to rest stops (`duration_limit`), s.
    pub duration_s: f64,
    /// Rest: every pedestrian body slower than this, m/s …
    pub rest_speed_mps: f64,
    /// … for this long, s.
    pub rest_hold_s: f64,
    /// The soft constraint of every contact; None: rapier's defaults.
    pub contact_softness: Option<ContactSoftness>,
    /// Speculative-contact distance, m; None: rapier's default (0.02 m). With a vehicle always set (the
    /// file's, or `scenario::defaults::vehicle_prediction_distance_m`).
    pub prediction_distance_m: Option<f64>,
    /// rapier's contact recycling (stale contact points while a pair moves less than 0.05 m).
    pub contact_recycling: bool,
    /// Fixed or phase-adaptive solver settings (`src/run/phases.rs`).
    pub phases: scenario::Phases,
    /// rapier's joint warm start (`warmstart_joints`: each substep starts the joints from the previous
    /// step's impulses). Off, as rapier's default; not a scenario field: `examples/equal_accuracy.rs` sets
    /// it to measure what it buys (docs/performance.md).
    pub warmstart_joints: bool,
    /// The carry phase's closing-speed bound, m/s (`src/run/phases.rs`): with `Some(v)`, a run in contact
    /// with the vehicle whose near bodies all close on it slower than `v` runs at the free phase's
    /// settings. None (the default): no carry phase. Not a scenario field: `examples/phase_probe.rs` sets
    /// it to measure what it buys (docs/performance.md).
    pub carry_closing_mps: Option<f64>,
}

/// What the log records (the scenario's `record:` block).
#[derive(Clone, Copy, Debug)]
pub struct RecordModel {
    /// Poses are recorded every n-th step (contacts at every step).
    pub pose_every_n_steps: u32,
    /// Contact impulses are recorded.
    pub contacts: bool,
}

/// Compiles one expanded run. Cannot fail: the scenario stage has already validated ranges.
// Long because: one compiled field per section of the scenario.
pub fn compile(run: &RunSpec) -> Model {
    let s = &run.scenario;
    let resolved_scenario_json = serde_json::to_string(s).expect("scenario serialises");
    let resolved: serde_json::Value =
        serde_json::from_str(&resolved_scenario_json).expect("valid json");
    let parameters = run
        .sweep_values
        .iter()
        .map(|(path, written)| {
            let mut v = &resolved;
            for part in path.split('.') {
                v = &v[part];
            }
            match v.as_f64() {
                Some(x) => Parameter::number(path.clone(), x, scenario::field_unit(s, path)),
                // A field the resolved scenario leaves out at its default (`pose.lead_leg: right`, a
                // `false` flag): the value as the sweep wrote it.
                None if v.is_null() => Parameter::text(path.clone(), written.clone()),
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
        Pedestrian::Puck(p) => PedestrianModel::Puck(PuckModel::compile(p)),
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
        pedestrian_ground: s.contact.pedestrian_ground,
        pedestrian_vehicle: s.contact.pedestrian_vehicle,
        vehicle: s.vehicle.as_ref().map(crate::vehicle::compile),
        integrator: IntegratorModel {
            dt_s: i.dt.si(),
            substeps: i.substeps,
            pgs_iterations: i.pgs_iterations.unwrap_or(1),
            stabilization_iterations: i.stabilization_iterations,
            friction_model: i.friction_model,
            duration_s: i.duration.si(),
            rest_speed_mps: i.rest_speed.si(),
            rest_hold_s: i.rest_hold.si(),
            contact_softness: match (i.contact_frequency, i.contact_damping_ratio) {
                (None, None) => None,
                (f, z) => Some(ContactSoftness {
                    natural_frequency_hz: f.map(|f| f.si()).unwrap_or(30.0),
                    damping_ratio: z.unwrap_or(10.0),
                }),
            },
            prediction_distance_m: i.prediction_distance.map(|d| d.si()).or_else(|| {
                s.vehicle.as_ref().map(|v| {
                    crate::scenario::defaults::vehicle_prediction_distance_m(
                        v.speed.si(),
                        i.dt.si(),
                    )
                })
            }),
            contact_recycling: i.contact_recycling,
            phases: i.phases,
            warmstart_joints: false,
            carry_closing_mps: None,
        },
        record: RecordModel {
            pose_every_n_steps: s.record.pose_every,
            contacts: s.record.contacts,
        },
    }
}

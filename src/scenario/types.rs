//! The scenario file's types: the single source of truth for the format (every field's doc comment gives
//! its unit and default). The body kinds' own blocks live with each kind (`puck::spec`, `dummy::spec`,
//! `vehicle::spec`).

use super::defaults;
use crate::core::surface::SurfacePair;
use crate::core::units::{Acceleration, Angle, Length, Speed, Time};
use crate::puck::PuckSpec;
use serde::{Deserialize, Serialize};
use serde_yaml::{Mapping, Value};
use std::path::PathBuf;

/// rapier's friction models (see `../shared/notes/rapier-0.36-findings.md`).
#[derive(Clone, Copy, Debug, PartialEq, Eq, Serialize, Deserialize, Default)]
#[serde(rename_all = "snake_case")]
pub enum FrictionModel {
    /// Coupled circular cone per contact point; reports per-point tangent impulses (default).
    #[default]
    Coulomb,
    /// One isotropic constraint per manifold plus a twist constraint; per-point tangent impulses are not reported.
    Simplified,
}

/// How the solver settings follow a vehicle run's phases (`integrator.phases`; `src/run/phases.rs`).
#[derive(Clone, Copy, Debug, PartialEq, Eq, Serialize, Deserialize, Default)]
#[serde(rename_all = "snake_case")]
pub enum Phases {
    /// Every step at the `integrator` block's settings.
    Fixed,
    /// The block's settings while the vehicle touches or nears the pedestrian (and before its first
    /// contact), the dummy-only experiments' validated iterations and prediction (4 PGS, 20 mm, never
    /// above the block's; the block's contact softness and substeps) otherwise. No effect without a
    /// vehicle. On E9's CI subset it moved the throws by 0.9 % on average against the 6.8 % of a 2 mm
    /// shift of the bumper, every ledger figure within its band, for 0.87× the instructions
    /// (docs/performance.md). The default.
    #[default]
    Adaptive,
}

/// The whole file. Unknown fields are errors.
#[derive(Clone, Debug, Serialize, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct ScenarioFile<P> {
    /// Name of the scenario, used as the prefix of run ids. Default: the file stem.
    #[serde(default)]
    pub name: Option<String>,
    /// Free text: what the scenario shows (experiment id, expected closed form).
    #[serde(default)]
    pub description: Option<String>,
    /// Seed of every random choice of the run (perturbations). Default 0.
    #[serde(default)]
    pub seed: u64,
    /// The experiment this scenario reproduces (`E1` … `E10`), used by `report` to pick its analysis.
    #[serde(default)]
    pub experiment: Option<String>,
    pub pedestrian: P,
    /// Free-flight initial conditions of the pedestrian (no vehicle): launch speed, angle and heading.
    #[serde(default)]
    pub launch: Option<Launch>,
    /// The vehicle that strikes the pedestrian (preset, overrides, speed, braking, placement); none for
    /// free-flight runs. See [`crate::vehicle::VehicleSpec`].
    #[serde(default, skip_serializing_if = "Option::is_none")]
    pub vehicle: Option<crate::vehicle::VehicleSpec>,
    #[serde(default)]
    pub contact: Contact,
    #[serde(default)]
    pub integrator: Integrator,
    #[serde(default)]
    pub record: Record,
    /// Parameter sweep: `dotted.field.path: [v1, v2, …]` or `{from, to, step}` (units as in the field; the
    /// bounds are inclusive). Several entries expand as a cartesian product, first entry outermost.
    #[serde(default)]
    pub sweep: Option<Mapping>,
    /// Ensembles: seeded random variation of fields, `members` copies of every run (see [`Perturb`]).
    #[serde(default)]
    pub perturb: Option<Perturb>,
}

/// Seeded, reproducible random variation of any numeric fields: every run (after the sweep) becomes
/// `members` runs `<run id>__m00` … with each listed field moved by an independent draw. The draws
/// depend only on the scenario's `seed`, the run id and the member index.
#[derive(Clone, Debug, Serialize, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct Perturb {
    /// Members per run, ≥ 1. Default 10.
    #[serde(default = "defaults::members")]
    pub members: u32,
    /// Dotted field path → its variation, added to the field's value. Fields are drawn in sorted order.
    pub fields: std::collections::BTreeMap<String, Variation>,
}

/// One field's variation. Amounts are quantities in the field's own dimension (`2 mm`, `0.05 mph`).
#[derive(Clone, Debug, Serialize, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct Variation {
    pub distribution: Distribution,
    /// `uniform`: draws are uniform in ± this around the value.
    #[serde(default)]
    pub half_width: Option<Value>,
    /// `normal`: standard deviation of the draw.
    #[serde(default)]
    pub sd: Option<Value>,
    /// `normal`: draws are clamped to ± this around the value. Default 3 sd.
    #[serde(default)]
    pub limit: Option<Value>,
}

#[derive(Clone, Copy, Debug, PartialEq, Eq, Serialize, Deserialize)]
#[serde(rename_all = "snake_case")]
pub enum Distribution {
    Uniform,
    Normal,
}

/// The articulated dummy's block (`model: dummy`): its types, defaults and checks live with the model in
/// `src/dummy/spec.rs`.
pub use crate::dummy::spec::DummySpec;
/// Free-flight initial velocity of the pedestrian at t = 0.
#[derive(Clone, Copy, Debug, Serialize, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct Launch {
    /// Speed of the centre of mass.
    pub speed: Speed,
    /// Elevation above the ground plane: 0 slides along the ground, 90 deg is straight up. Default 0.
    #[serde(default)]
    pub angle: Angle,
    /// Direction in the ground plane, from +x towards +y (left). Default 0.
    #[serde(default)]
    pub heading: Angle,
}

/// Friction and restitution of each pair of surfaces. The coefficients are the effective ones in the
/// contact (rapier's combine rules are set so that the solver uses exactly these numbers).
#[derive(Clone, Copy, Debug, Serialize, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct Contact {
    /// Pedestrian against the ground. Default: friction 0.6, restitution 0.
    #[serde(default = "defaults::pedestrian_ground")]
    pub pedestrian_ground: SurfacePair,
    /// Pedestrian against the vehicle (every vehicle surface). Default: friction 0.5, restitution 0 (E9).
    #[serde(default = "defaults::pedestrian_vehicle")]
    pub pedestrian_vehicle: SurfacePair,
}

impl Default for Contact {
    fn default() -> Self {
        Contact {
            pedestrian_ground: defaults::pedestrian_ground(),
            pedestrian_vehicle: defaults::pedestrian_vehicle(),
        }
    }
}

/// How the run is stepped and when it stops.
#[derive(Clone, Copy, Debug, Serialize, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct Integrator {
    /// Fixed step. Default 1 ms.
    #[serde(default = "defaults::dt")]
    pub dt: Time,
    /// Solver substeps per step (rapier's `num_solver_iterations`). Default 4. The integrator's bias on
    /// flight time is −dt/substeps (semi-implicit Euler), so precision work raises this.
    #[serde(default = "defaults::substeps")]
    pub substeps: u32,
    /// PGS iterations per substep (rapier's `num_internal_pgs_iterations`). Default 1; with a vehicle 8
    /// ([`defaults::VEHICLE_INTEGRATOR`]). Always set once the scenario is validated.
    #[serde(default)]
    pub pgs_iterations: Option<u32>,
    /// Stabilisation iterations per substep (rapier's `num_internal_stabilization_iterations`). Default 1;
    /// 4 removes the spurious rebound of free flat-faced bodies.
    #[serde(default = "defaults::one")]
    pub stabilization_iterations: u32,
    /// `coulomb` (default) or `simplified`.
    #[serde(default)]
    pub friction_model: FrictionModel,
    /// The run stops after this much simulated time if it has not come to rest. Default 30 s.
    #[serde(default = "defaults::duration")]
    pub duration: Time,
    /// Rest: every pedestrian body slower than this (at the step, or on average over the last 10 steps)… Default 0.01 m/s.
    #[serde(default = "defaults::rest_speed")]
    pub rest_speed: Speed,
    /// …for this long. Default 0.1 s.
    #[serde(default = "defaults::rest_hold")]
    pub rest_hold: Time,
    /// Gravity (downwards, along −z). Default 1 g = 9.80665 m/s².
    #[serde(default = "defaults::gravity")]
    pub gravity: Acceleration,
    /// Natural frequency of every contact's soft constraint (rapier's `contact_softness` and
    /// `static_contact_softness`), Hz. Default: rapier's, 30 Hz between dynamic bodies and 60 Hz against
    /// fixed ones; with a vehicle 4000 Hz ([`defaults::VEHICLE_INTEGRATOR`]). Stiffer contacts (the dummy
    /// scenarios use 300 Hz) keep light segments from sinking into the ground, the vehicle and each other
    /// (see `impact-probe.md`).
    #[serde(default)]
    pub contact_frequency: Option<crate::core::units::Frequency>,
    /// Damping ratio of those soft constraints (dimensionless). Default: rapier's, 10 (heavily overdamped);
    /// with a vehicle 1 ([`defaults::VEHICLE_INTEGRATOR`]).
    #[serde(default)]
    pub contact_damping_ratio: Option<f64>,
    /// Distance below which contacts are generated ahead of touching (speculative contacts; rapier's
    /// `normalized_prediction_distance` with a length unit of 1 m), m. Default rapier's 0.02 m; with a
    /// vehicle 40 mm, or 2 steps of its travel if more ([`defaults::vehicle_prediction_distance_m`],
    /// resolved per run in `model`, as it depends on the run's speed). It must stay clear of
    /// the relative travel per step, or a first contact can be solved a step late: a car at 41–43 mph moves
    /// 18.3–19.2 mm per 1 ms step and then entered a thigh by 18.4 mm.
    #[serde(default)]
    pub prediction_distance: Option<Length>,
    /// rapier's contact recycling: a pair whose relative pose moved less than 0.05 m (and whose bodies
    /// turned less than about 11°) since its last full narrow-phase update keeps its old contact points.
    /// Default false. On capsules the true closest points move as the bodies roll and slide, and a car's
    /// front moves 13–20 mm per step, so recycled points are stale: on the 69 E9 members whose
    /// penetration exceeded 10 mm with it on, turning it off left 1 (mean worst penetration 12.3 → 2.7 mm)
    /// at no measurable cost.
    #[serde(default)]
    pub contact_recycling: bool,
    /// `adaptive` (default): this block's settings while the vehicle touches or nears the pedestrian,
    /// E1–E8's validated iterations otherwise (`src/run/phases.rs`); `fixed`: this block's settings at
    /// every step.
    #[serde(default)]
    pub phases: Phases,
}

impl Default for Integrator {
    fn default() -> Self {
        serde_yaml::from_str("{}").expect("integrator defaults")
    }
}

/// What the log records.
#[derive(Clone, Copy, Debug, Serialize, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct Record {
    /// Record poses every n-th step (contacts are always recorded at every step). Default 1.
    #[serde(default = "defaults::one")]
    pub pose_every: u32,
    /// Record contact impulses. Default true.
    #[serde(default = "defaults::yes")]
    pub contacts: bool,
}

impl Default for Record {
    fn default() -> Self {
        Record {
            pose_every: 1,
            contacts: true,
        }
    }
}
/// The pedestrian of one run, by model.
#[derive(Clone, Debug, Serialize)]
#[serde(untagged)]
pub enum Pedestrian {
    Puck(PuckSpec),
    Dummy(DummySpec),
}

/// One fully typed scenario (sweep applied, no `sweep` left).
pub type Scenario = ScenarioFile<Pedestrian>;

/// One run to simulate: the typed scenario, its id and the values that distinguish it in its batch.
#[derive(Clone, Debug)]
pub struct RunSpec {
    /// `<scenario name>` or `<scenario name>__<field>=<value>__…`, stable across versions; safe as a file stem.
    pub run_id: String,
    pub scenario_path: PathBuf,
    pub scenario: Scenario,
    /// The swept values of this run, as written in the sweep (`launch.angle` = `45 deg`).
    pub sweep_values: Vec<(String, String)>,
}

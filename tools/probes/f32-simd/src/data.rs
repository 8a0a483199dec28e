//! The probe's input, written by `src/bin/dump.rs` from pedimpact and read by the probe (`src/main.rs`): each
//! shipped scenario's runs as pedimpact compiles them (the body, the launch, the solver settings, SI), the
//! closed forms pedimpact's tests compare them with (`pedimpact::report::closed_form`), and pedimpact's own
//! result and CPU time for each run. Plain f64 numbers: each engine casts them to its own precision.

use serde::{Deserialize, Deserializer, Serialize};

/// Reads a number that JSON wrote as `null` because it was NaN (a metric the run did not report).
pub fn nan<'de, D: Deserializer<'de>>(d: D) -> Result<f64, D::Error> {
    Ok(Option::<f64>::deserialize(d)?.unwrap_or(f64::NAN))
}

/// Everything the probe runs.
#[derive(Clone, Debug, Serialize, Deserialize)]
pub struct Input {
    /// `git describe` of the pedimpact tree the dump was made from.
    pub pedimpact_version: String,
    pub experiments: Vec<Experiment>,
}

/// One shipped scenario file, expanded into its runs.
#[derive(Clone, Debug, Serialize, Deserialize)]
pub struct Experiment {
    /// File name under `scenarios/paper/`.
    pub file: String,
    pub runs: Vec<Run>,
    /// pedimpact's own thread CPU time for the whole sweep (every run, no log), s: the median of
    /// `pedimpact_repeats` sweeps in the dump's process.
    pub pedimpact_cpu_s: f64,
    pub pedimpact_repeats: usize,
}

/// One run of a sweep.
#[derive(Clone, Debug, Serialize, Deserialize)]
pub struct Run {
    pub run_id: String,
    /// The swept parameters (dotted path, SI value).
    pub parameters: Vec<(String, f64)>,
    pub settings: Settings,
    pub body: Body,
    /// Initial velocity of every pedestrian body, world frame, m/s.
    pub velocity_mps: [f64; 3],
    /// The launch's closed forms (SPEC §2, E3/E4/E7), for a launch speed and angle.
    pub closed_form: ClosedForm,
    /// pedimpact's own metrics of this run (its `simulate`, no log).
    pub pedimpact: Reference,
}

/// The integrator block and the ground, SI.
#[derive(Clone, Debug, Serialize, Deserialize)]
pub struct Settings {
    pub gravity_mps2: f64,
    pub dt_s: f64,
    /// rapier's `num_solver_iterations`.
    pub substeps: usize,
    /// rapier's `num_internal_pgs_iterations`.
    pub pgs_iterations: usize,
    /// rapier's `num_internal_stabilization_iterations`.
    pub stabilization_iterations: usize,
    /// Coulomb friction model (else rapier's simplified one).
    pub coulomb_friction: bool,
    /// Contact softness (natural frequency Hz, damping ratio) of every contact; None: rapier's defaults.
    pub contact_softness: Option<[f64; 2]>,
    /// rapier's `normalized_prediction_distance`, m (length unit 1 m).
    pub prediction_distance_m: f64,
    pub contact_recycling: bool,
    pub duration_s: f64,
    pub rest_speed_mps: f64,
    pub rest_hold_s: f64,
    pub ground_friction: f64,
    pub ground_restitution: f64,
}

/// The pedestrian.
#[derive(Clone, Debug, Serialize, Deserialize)]
pub enum Body {
    Puck(Puck),
    Dummy(Dummy),
}

/// pedimpact's puck: a cylinder standing on its face.
#[derive(Clone, Debug, Serialize, Deserialize)]
pub struct Puck {
    pub mass_kg: f64,
    pub radius_m: f64,
    pub thickness_m: f64,
    pub rotation_locked: bool,
    pub center_world_m: [f64; 3],
}

/// pedimpact's compiled dummy (`DummyModel` and what `dummy::build::insert` reads from it).
#[derive(Clone, Debug, Serialize, Deserialize)]
pub struct Dummy {
    pub segments: Vec<Segment>,
    pub joints: Vec<Joint>,
    pub total_mass_kg: f64,
    /// Whole-body centre of mass of the initial poses, m.
    pub com_m: [f64; 3],
    /// Gravity off until a first contact with a body other than the ground (false for the landings).
    pub support_until_contact: bool,
    /// Limit rows only near the limits (`DummyModel::dynamic_limits`).
    pub dynamic_limits: bool,
    /// Soft-CCD prediction distance of every segment, m.
    pub soft_ccd_m: f64,
}

#[derive(Clone, Debug, Serialize, Deserialize)]
pub struct Segment {
    pub name: String,
    pub mass_kg: f64,
    /// Principal moments about the zero-pose axes, kg·m².
    pub inertia_kg_m2: [f64; 3],
    /// Centre of mass, zero-pose frame, m.
    pub com_m: [f64; 3],
    pub shapes: Vec<Shape>,
    /// Initial world pose of the segment's centre-of-mass frame.
    pub translation_m: [f64; 3],
    pub rotation_xyzw: [f64; 4],
}

/// A segment's collider, zero-pose frame, m.
#[derive(Clone, Debug, Serialize, Deserialize)]
pub enum Shape {
    Capsule {
        a: [f64; 3],
        b: [f64; 3],
        radius: f64,
    },
    Ball {
        center: [f64; 3],
        radius: f64,
    },
}

#[derive(Clone, Debug, Serialize, Deserialize)]
pub struct Joint {
    pub name: String,
    pub parent: usize,
    pub child: usize,
    /// Spherical (3 free angular axes) or revolute (1).
    pub spherical: bool,
    pub dofs: usize,
    pub right_side: bool,
    /// The joint frame's rotation relative to the zero-pose axes.
    pub frame_rotation_xyzw: [f64; 4],
    /// Joint centre, zero-pose frame, m.
    pub centre_m: [f64; 3],
    pub limits_rad: [[f64; 2]; 3],
    /// (stiffness N·m/rad, damping N·m·s/rad) of each free angular axis (`JointModel::axis_spring`).
    pub springs: [[f64; 2]; 3],
    /// The springs' targets (rapier's motor reading), rad.
    pub spring_target_rad: [f64; 3],
    /// The shoulder girdle's slide on this joint, if any.
    pub girdle: Option<Girdle>,
    /// Knee lateral bending (range rad, stiffness N·m/rad), if any.
    pub knee_lateral: Option<[f64; 2]>,
    /// The joint's own damper, N·m·s/rad (the knee lateral axis uses it).
    pub damping_nms_per_rad: f64,
}

/// `ShoulderGirdle`, SI.
#[derive(Clone, Debug, Serialize, Deserialize)]
pub struct Girdle {
    pub range_m: [f64; 2],
    pub stiffness_n_per_m: f64,
    pub damping_ns_per_m: f64,
    pub medial_m: f64,
    pub medial_stiffness_n_per_m: f64,
}

/// Closed forms of a launch at speed v and angle θ on friction mu (pedimpact's `report::closed_form`).
#[derive(Clone, Debug, Serialize, Deserialize)]
pub struct ClosedForm {
    pub speed_mps: f64,
    pub angle_rad: f64,
    pub mu: f64,
    /// E3: 2 v sinθ / g, s.
    pub airborne_time_s: f64,
    /// E4: 2 v² sinθ cosθ / g, m.
    pub airborne_distance_m: f64,
    /// E7 (eq. 48; E1 at θ = 0: v²/(2 mu g)), m.
    pub total_travel_m: f64,
    /// θ below atan(1/mu) (Searle's region, E5/E6).
    pub below_boundary: bool,
}

/// pedimpact's own metrics of a run (NaN when it did not report one).
#[derive(Clone, Debug, Serialize, Deserialize)]
pub struct Reference {
    pub status: String,
    pub steps: u64,
    #[serde(deserialize_with = "nan")]
    pub total_travel_m: f64,
    #[serde(deserialize_with = "nan")]
    pub airborne_time_s: f64,
    #[serde(deserialize_with = "nan")]
    pub airborne_distance_m: f64,
    #[serde(deserialize_with = "nan")]
    pub max_penetration_ground_m: f64,
    #[serde(deserialize_with = "nan")]
    pub max_joint_limit_excess_rad: f64,
    #[serde(deserialize_with = "nan")]
    pub max_joint_gap_m: f64,
}

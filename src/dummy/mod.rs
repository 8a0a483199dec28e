//! The articulated pedestrian dummy, split by stage like every body kind: the tables — de Leva
//! anthropometry scaled to height and mass ([`anthropometry`]), the joints and their ranges of motion
//! ([`joints`]), the published passive joint moments ([`passive`]) — then [`spec`] (its scenario block) → [`pose`] (base poses, forward kinematics) →
//! [`compile`] (the SI model: joints, initial poses, support, shoulder girdle) → [`multibody`] (probe only:
//! the joints as one reduced-coordinate multibody) → [`build`] (its bodies,
//! colliders and joints in a rapier world) → [`step`] (the per-step joint-limit update, the support's
//! release, the centre-of-mass frame) → [`measure`]
//! (solver health and landmarks while stepping). Each stage imports only `core` and the stages before it.

pub mod anthropometry;
pub mod build;
pub mod compile;
pub mod joints;
pub mod measure;
pub mod multibody;
pub mod passive;
pub mod pose;
pub mod spec;
pub mod step;

pub use anthropometry::{Body, Sex};
pub use build::DummyWorld;
pub use compile::{
    DummyModel, JointModel, JointSolver, KneeLateral, ShoulderGirdle, KNEE_LATERAL_FAILURE_DEG,
    KNEE_LATERAL_FAILURE_MOMENT_NM, SEGMENT_SOFT_CCD_M, SHOULDER_GIRDLE_DAMPING_NS_PER_M,
    STANDING_ARM_ABDUCTION_RAD,
};
pub use passive::PassiveMoment;
pub use spec::DummySpec;

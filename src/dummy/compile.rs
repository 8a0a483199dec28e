//! The dummy's compiled model: the spec in SI, the joints' springs, limits and initial angles, the initial
//! segment poses (the base pose, the scenario's joint angles, placed on the ground), the support and the
//! shoulder girdle.

use super::anthropometry::{self, Body};
use super::joints::{self, JOINTS};
use super::passive::{PassiveMoment, PASSIVE_DAMPING_NMS_PER_RAD};
use super::pose::{self, SegmentPose};
use super::spec::{self, DummySpec};
use rapier3d_f64::math::{Rotation, Vector};

/// The standing pose's shoulder abduction, so the hanging arms clear the trunk (rad).
pub const STANDING_ARM_ABDUCTION_RAD: f64 = 8.0 * std::f64::consts::PI / 180.0;

/// Soft-CCD prediction distance of every segment, m (see `impact-probe.md`: the single biggest guard
/// against segments tunnelling into the vehicle; ≥ v·dt at 1 ms up to 100 m/s).
pub const SEGMENT_SOFT_CCD_M: f64 = 0.1;

/// The shoulder girdle's give along the trunk's long axis: each shoulder joint may slide along the upper
/// torso's z axis (elevation +) within `range_m`, with a spring-damper toward the initial position. Stands
/// for the clavicle and scapula, which elevate under an axial load on the arm instead of passing it rigidly
/// into the trunk. `None`: the shoulder is a ball joint on the rigid trunk.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct ShoulderGirdle {
    /// Depression (−) and elevation (+) limits of the shoulder joint centre along the trunk axis, m.
    pub range_m: [f64; 2],
    /// Spring toward the initial position, N/m.
    pub stiffness_n_per_m: f64,
    /// Damper, N·s/m.
    pub damping_ns_per_m: f64,
    /// Medial give: how far the shoulder joint centre may be pushed toward the midline along the upper
    /// torso's lateral axis, m (0: none). Stands for the clavicle's and scapula's medial travel and the
    /// compression of the shoulder under a lateral load on the arm (see [`ShoulderGirdle::of_stature`]).
    pub medial_m: f64,
    /// Spring of the medial give toward the initial position, N/m.
    pub medial_stiffness_n_per_m: f64,
}

impl ShoulderGirdle {
    /// The default girdle of a dummy of stature `height_m`: the clavicle's elevation and depression at the
    /// sternoclavicular joint ([`anthropometry::geometry::CLAVICLE_ELEVATION_DEG`], `…_DEPRESSION_DEG`)
    /// times its length, no spring (a cadaver's, or a relaxed pedestrian's, girdle has no tone: the
    /// ligaments act at the ends of the range, here the limits) and a light damper. Measured, side-on
    /// 40 km/h sedan strike of the standing default adult (docs/side-on-cause.md): with this girdle the
    /// head strikes the car at 0.23 s after the first contact (median of 10) instead of 1.08 s; with a
    /// 2 kN/m spring on it, at 1.02 s again.
    pub fn of_stature(height_m: f64) -> ShoulderGirdle {
        use anthropometry::geometry::{
            CLAVICLE_DEPRESSION_DEG, CLAVICLE_ELEVATION_DEG, CLAVICLE_LENGTH,
        };
        let l = CLAVICLE_LENGTH * height_m;
        ShoulderGirdle {
            range_m: [
                -l * CLAVICLE_DEPRESSION_DEG.to_radians().sin(),
                l * CLAVICLE_ELEVATION_DEG.to_radians().sin(),
            ],
            stiffness_n_per_m: 0.0,
            damping_ns_per_m: SHOULDER_GIRDLE_DAMPING_NS_PER_M,
            medial_m: 0.0,
            medial_stiffness_n_per_m: 0.0,
        }
    }
}

/// Lateral bending (valgus and varus) of both knees: an abduction axis beside the flexion hinge, with the
/// isolated knee's structural stiffness toward straight and a stop at the ligaments' failure angle. Stands
/// for the knee of validated pedestrian models, which bends sideways under a lateral bumper load instead
/// of passing it rigidly from the shank into the thigh. `None` (the default): the knee is a pure hinge.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct KneeLateral {
    /// Valgus and varus stop, rad (symmetric).
    pub range_rad: f64,
    /// Spring toward the straight (initial) alignment, N·m/rad.
    pub stiffness_nm_per_rad: f64,
}

impl KneeLateral {
    /// From published tests of isolated PMHS knees under lateral loading: ligament failure near 16° of
    /// lateral bending ([`KNEE_LATERAL_FAILURE_DEG`]) at a failure moment of 134 N·m
    /// ([`KNEE_LATERAL_FAILURE_MOMENT_NM`]); the stiffness is the secant, moment over angle.
    pub fn literature() -> KneeLateral {
        let range_rad = KNEE_LATERAL_FAILURE_DEG.to_radians();
        KneeLateral {
            range_rad,
            stiffness_nm_per_rad: KNEE_LATERAL_FAILURE_MOMENT_NM / range_rad,
        }
    }
}

/// Knee lateral bending at ligament failure, degrees: "close to 16°" (with 15 mm of shear), the lower limb
/// model LLMS in pure lateral bending and shearing tests (abstract indexed at wbldb.lievers.net/01813.html).
pub const KNEE_LATERAL_FAILURE_DEG: f64 = 16.0;
/// Knee lateral bending moment at failure, N·m: 134 N·m (SD 7) in three isolated PMHS knee joints (Funk et
/// al., "Experiments for establishing pedestrian-impact lower limb injury criteria", SAE 2003-01-0895,
/// abstract; earlier studies it reviews: 284–351 N·m).
pub const KNEE_LATERAL_FAILURE_MOMENT_NM: f64 = 134.0;

/// The shoulder girdle's damper, N·s/m: light (a 3.3 kg arm sliding at 1 m/s feels 5 N).
pub const SHOULDER_GIRDLE_DAMPING_NS_PER_M: f64 = 5.0;

/// One compiled joint.
#[derive(Clone, Debug)]
pub struct JointModel {
    /// Index into [`JOINTS`].
    pub index: usize,
    pub parent: usize,
    pub child: usize,
    /// Spring of each free axis toward the initial pose, N·m/rad.
    pub stiffness_nm_per_rad: f64,
    /// Damper of each free axis, N·m·s/rad.
    pub damping_nms_per_rad: f64,
    /// Initial angles on rapier's axes (X flexion, Y abduction, Z rotation; right side mirrored), rad: the
    /// rotation vector of the initial relative rotation.
    pub initial_axes_rad: [f64; 3],
    /// The springs' targets: rapier's motor reading (2·asin q_i) of the initial relative rotation, rad.
    pub spring_target_rad: [f64; 3],
    /// Limits on rapier's axes, rad.
    pub limits_rad: [[f64; 2]; 3],
    /// Per axis (X, Y, Z): the published passive moment that replaces the spring on that axis
    /// (`pedestrian.joint_moments: passive`), whose damper is then [`PASSIVE_DAMPING_NMS_PER_RAD`]; `None`:
    /// the spring and damper above.
    pub passive: [Option<PassiveMoment>; 3],
}

impl JointModel {
    /// Spring and damper of free axis `i`, N·m/rad and N·m·s/rad: none and the source's damper on an axis
    /// with a passive moment, the joint's own otherwise.
    pub fn axis_spring(&self, i: usize) -> (f64, f64) {
        match self.passive[i] {
            Some(_) => (0.0, PASSIVE_DAMPING_NMS_PER_RAD),
            None => (self.stiffness_nm_per_rad, self.damping_nms_per_rad),
        }
    }
}

/// The compiled dummy of one run, SI.
#[derive(Clone, Debug)]
pub struct DummyModel {
    /// What the body stands for (`pedestrian.subject`).
    pub subject: spec::Subject,
    pub body: Body,
    pub joints: Vec<JointModel>,
    /// Initial world pose of every segment's centre-of-mass frame (segment order of [`Body::segments`]).
    pub initial_poses: Vec<SegmentPose>,
    /// Gravity off until the first contact with a body that is neither the dummy nor the ground.
    pub support_until_contact: bool,
    /// Give rapier a joint's limit row only while the axis is within reach of its limit (see
    /// [`build::DummyWorld::before_step`]); `false` keeps every limit row at every step (the reference for
    /// the equivalence test and the benchmark). Default `true`.
    pub dynamic_limits: bool,
    /// The shoulder girdle's give ([`ShoulderGirdle`]) of a `human` subject; `None` for a ball joint on a
    /// rigid trunk (`subject: test_dummy`).
    pub shoulder_girdle: Option<ShoulderGirdle>,
    /// The knees' lateral bending ([`KneeLateral`], from `pedestrian.knees: lateral_bending`); `None` (the
    /// default, `hinge`) for a pure hinge. Not on by default: with it, 2 of E9's 140 test members fall below
    /// Searle's minimum (docs/side-on-cause.md, "Session 4").
    pub knee_lateral: Option<KneeLateral>,
    /// How rapier solves the joints: impulse joints (the default, and the only choice a scenario has) or,
    /// for the measurement probe `examples/multibody_probe.rs` only, reduced-coordinate multibody joints
    /// ([`JointSolver::Multibody`], `src/dummy/multibody.rs`; docs/performance.md).
    pub joint_solver: JointSolver,
}

/// The joint formulation rapier solves ([`DummyModel::joint_solver`]).
#[derive(Clone, Copy, Debug, Default, PartialEq, Eq)]
pub enum JointSolver {
    /// One impulse joint per anatomical joint: the locked axes are constraint rows (the default).
    #[default]
    Impulse,
    /// Probe only: one multibody (free-floating root: the pelvis) with reduced-coordinate joints, so the
    /// locked axes are no constraints at all. `implicit_springs`: the springs and dampers go into the
    /// generalized dynamics (rapier's implicit joint springs and joint damping, MuJoCo's approach: only the
    /// limits and the contacts are constraints); `false`: ForceBased position motors, constraint rows as
    /// with impulse joints.
    Multibody { implicit_springs: bool },
}

impl DummyModel {
    /// Compiles a validated spec.
    // Long because: the pose's joint angles are resolved in order (base pose, groups, exact names), then compiled with the body.
    pub fn compile(spec: &DummySpec) -> DummyModel {
        let body = Body::new(spec.sex, spec.height.si(), spec.mass.si());
        // Joint angles: the base pose's, then the scenario's per-joint angles.
        let mut anatomical = vec![[0.0f64; 3]; JOINTS.len()];
        for name in ["shoulder_left", "shoulder_right"] {
            anatomical[joints::joint(name).expect("shoulder")][1] = STANDING_ARM_ABDUCTION_RAD;
        }
        if spec.pose.base == spec::BasePose::Walking {
            let stride_rad = spec
                .pose
                .stride
                .map_or(pose::WALKING_HIP_FLEXION_DEG.to_radians(), |a| a.si());
            for (name, a) in
                pose::walking_angles(spec.pose.lead_leg, STANDING_ARM_ABDUCTION_RAD, stride_rad)
            {
                anatomical[joints::joint(name).expect("walking joint")] = a;
            }
        }
        // Group keys first, exact names last, so an exact name wins.
        let mut keys: Vec<(&String, &spec::JointAngles)> = spec.pose.joints.iter().collect();
        keys.sort_by_key(|(k, _)| joints::joint(k).is_some());
        for (k, a) in keys {
            for j in joints::joints_matching(k) {
                anatomical[j] = [a.flexion.si(), a.abduction.si(), a.rotation.si()];
            }
        }
        let mut axes: Vec<[f64; 3]> = JOINTS
            .iter()
            .zip(&anatomical)
            .map(|(d, a)| d.to_axes(*a))
            .collect();
        let root =
            Rotation::from_rotation_z(spec.orientation.si()) * pose::base_rotation(spec.pose.base);
        if !spec.pose.base.upright() {
            // Joints the scenario sets keep its angles; the others lay the body on the ground.
            let keep: Vec<bool> = (0..JOINTS.len())
                .map(|j| {
                    spec.pose
                        .joints
                        .keys()
                        .any(|k| joints::joints_matching(k).contains(&j))
                })
                .collect();
            pose::rest_on_ground(&body, &mut axes, root, &keep);
        }

        let mut stiff = vec![(spec.joint_stiffness.si(), spec.joint_damping.si()); JOINTS.len()];
        let mut over: Vec<(&String, &spec::JointOverride)> = spec.joints.iter().collect();
        over.sort_by_key(|(k, _)| joints::joint(k).is_some());
        for (k, o) in over {
            for j in joints::joints_matching(k) {
                if let Some(s) = o.stiffness {
                    stiff[j].0 = s.si();
                }
                if let Some(c) = o.damping {
                    stiff[j].1 = c.si();
                }
            }
        }
        let joints: Vec<JointModel> = JOINTS
            .iter()
            .enumerate()
            .map(|(i, d)| JointModel {
                index: i,
                parent: body.segment(d.parent).expect("parent"),
                child: body.segment(d.child).expect("child"),
                stiffness_nm_per_rad: stiff[i].0,
                damping_nms_per_rad: stiff[i].1,
                initial_axes_rad: axes[i],
                spring_target_rad: pose::motor_angles(pose::joint_relative_rotation(axes[i])),
                limits_rad: d.limits_rad(),
                passive: std::array::from_fn(|axis| match spec.joint_moments {
                    spec::JointMoments::Passive if axis < d.dofs() => {
                        PassiveMoment::anderson_pandy(d.name, axis)
                    }
                    _ => None,
                }),
            })
            .collect();

        let mut poses = pose::forward_kinematics(&body, &axes, root);
        let c = pose::com(&body, &poses);
        let lift = spec.position.z.si() - pose::lowest_z(&body, &poses);
        let shift = Vector::new(spec.position.x.si() - c.x, spec.position.y.si() - c.y, lift);
        for p in &mut poses {
            p.translation += shift;
        }
        let support_until_contact = match spec.support {
            Some(s) => s == spec::Support::UntilContact,
            None => spec.pose.base.upright(),
        };
        DummyModel {
            subject: spec.subject,
            body,
            joints,
            initial_poses: poses,
            support_until_contact,
            dynamic_limits: true,
            shoulder_girdle: match spec.subject {
                spec::Subject::Human => Some(ShoulderGirdle::of_stature(spec.height.si())),
                spec::Subject::TestDummy => None,
            },
            knee_lateral: match spec.knees {
                spec::Knees::Hinge => None,
                spec::Knees::LateralBending => Some(KneeLateral::literature()),
            },
            joint_solver: JointSolver::Impulse,
        }
    }
}

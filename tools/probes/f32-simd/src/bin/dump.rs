//! Writes the probe's input (`src/data.rs`) from pedimpact itself: the shipped scenarios' runs as pedimpact
//! compiles them (its dummy: segments, capsules, masses, inertias, joint frames, limits, springs, initial
//! poses; its puck; the integrator block), their closed forms (`pedimpact::report::closed_form`), and each
//! run's result and the sweep's thread CPU time from pedimpact's own `simulate` (no log).
//!
//! Usage: `dump OUT.json [REPEATS]` (run from anywhere; the scenarios are found from this crate's path).

#[path = "../data.rs"]
mod data;

use data::*;
use pedimpact::core::clock::thread_cpu_s;
use pedimpact::dummy::anthropometry::ZeroShape;
use pedimpact::dummy::joints::{JointKind, Side, JOINTS};
use pedimpact::model::PedestrianModel;
use pedimpact::report::closed_form;
use pedimpact::report::ensemble::percentile;
use pedimpact::run_state::SolverSettings;
use pedimpact::scenario::FrictionModel;
use pedimpact::trace::RunStatus;
use std::path::PathBuf;

/// The scenarios the probe runs, under `scenarios/paper/`.
const FILES: [&str; 5] = [
    "e3-e7-launch-angle-dummy.yaml",
    "e8-launch-speed-dummy.yaml",
    "e1-slide-to-stop-puck.yaml",
    "e3-e7-launch-angle-puck.yaml",
    "e8-launch-speed-puck.yaml",
];

fn param(m: &pedimpact::Model, path: &str) -> Option<f64> {
    m.parameters
        .iter()
        .find(|p| p.path == path)
        .map(|p| p.value_si)
}

fn body_of(m: &pedimpact::Model) -> Body {
    match &m.pedestrian {
        PedestrianModel::Puck(p) => Body::Puck(Puck {
            mass_kg: p.mass_kg,
            radius_m: p.radius_m,
            thickness_m: p.thickness_m,
            rotation_locked: p.rotation_locked,
            center_world_m: p.center_world_m,
        }),
        PedestrianModel::Dummy(d) => {
            assert_eq!(
                d.joint_solver,
                pedimpact::dummy::compile::JointSolver::Impulse,
                "the probe builds the shipped impulse joints"
            );
            assert!(
                d.joints
                    .iter()
                    .all(|j| j.passive.iter().all(Option::is_none)),
                "the probe models the default spring joints, not `joint_moments: passive`"
            );
            let body = &d.body;
            let segments = body
                .segments
                .iter()
                .zip(&d.initial_poses)
                .map(|(s, p)| Segment {
                    name: s.name.to_string(),
                    mass_kg: s.mass_kg,
                    inertia_kg_m2: s.inertia_kg_m2,
                    com_m: s.com_m,
                    shapes: s
                        .shapes
                        .iter()
                        .map(|sh| match *sh {
                            ZeroShape::Capsule { a, b, radius } => Shape::Capsule { a, b, radius },
                            ZeroShape::Ball { center, radius } => Shape::Ball { center, radius },
                        })
                        .collect(),
                    translation_m: p.translation.to_array(),
                    rotation_xyzw: [p.rotation.x, p.rotation.y, p.rotation.z, p.rotation.w],
                })
                .collect();
            let joints = d
                .joints
                .iter()
                .map(|jm| {
                    let def = &JOINTS[jm.index];
                    let centre = body
                        .joint_centres
                        .iter()
                        .find(|(n, _)| *n == def.name)
                        .expect("joint centre")
                        .1;
                    let girdle = d
                        .shoulder_girdle
                        .filter(|_| def.name.starts_with("shoulder_"))
                        .map(|g| Girdle {
                            range_m: g.range_m,
                            stiffness_n_per_m: g.stiffness_n_per_m,
                            damping_ns_per_m: g.damping_ns_per_m,
                            medial_m: g.medial_m,
                            medial_stiffness_n_per_m: g.medial_stiffness_n_per_m,
                        });
                    Joint {
                        name: def.name.to_string(),
                        parent: jm.parent,
                        child: jm.child,
                        spherical: def.kind == JointKind::Spherical,
                        dofs: def.dofs(),
                        right_side: def.side == Side::Right,
                        frame_rotation_xyzw: def.frame_rotation_xyzw(),
                        centre_m: centre,
                        limits_rad: jm.limits_rad,
                        springs: std::array::from_fn(|i| {
                            let (k, c) = jm.axis_spring(i);
                            [k, c]
                        }),
                        spring_target_rad: jm.spring_target_rad,
                        girdle,
                        knee_lateral: d
                            .knee_lateral
                            .filter(|_| def.name.starts_with("knee_"))
                            .map(|k| [k.range_rad, k.stiffness_nm_per_rad]),
                        damping_nms_per_rad: jm.damping_nms_per_rad,
                    }
                })
                .collect();
            Body::Dummy(Dummy {
                segments,
                joints,
                total_mass_kg: body.mass_kg,
                com_m: pedimpact::dummy::pose::com(body, &d.initial_poses).to_array(),
                support_until_contact: d.support_until_contact,
                dynamic_limits: d.dynamic_limits,
                soft_ccd_m: pedimpact::dummy::SEGMENT_SOFT_CCD_M,
            })
        }
    }
}

fn settings_of(m: &pedimpact::Model) -> Settings {
    let i = &m.integrator;
    let s = SolverSettings::impact(m);
    Settings {
        gravity_mps2: m.gravity_mps2,
        dt_s: i.dt_s,
        substeps: s.substeps as usize,
        pgs_iterations: s.pgs_iterations as usize,
        stabilization_iterations: i.stabilization_iterations as usize,
        coulomb_friction: matches!(i.friction_model, FrictionModel::Coulomb),
        contact_softness: s
            .contact_softness
            .map(|c| [c.natural_frequency_hz, c.damping_ratio]),
        prediction_distance_m: s.prediction_distance_m,
        contact_recycling: i.contact_recycling,
        duration_s: i.duration_s,
        rest_speed_mps: i.rest_speed_mps,
        rest_hold_s: i.rest_hold_s,
        ground_friction: m.pedestrian_ground.friction,
        ground_restitution: m.pedestrian_ground.restitution,
    }
}

fn reference(o: &pedimpact::RunOutcome) -> Reference {
    let get = |name: &str| {
        o.metrics
            .iter()
            .find(|x| x.name == name)
            .map_or(f64::NAN, |x| x.value)
    };
    Reference {
        status: match &o.status {
            RunStatus::Rest => "rest".into(),
            RunStatus::DurationLimit => "duration_limit".into(),
            RunStatus::Unstable(w) => format!("unstable: {w}"),
        },
        steps: o.steps,
        total_travel_m: get("total_travel_m"),
        airborne_time_s: get("airborne_time_s"),
        airborne_distance_m: get("airborne_distance_m"),
        max_penetration_ground_m: get("max_penetration_ground_m"),
        max_joint_limit_excess_rad: get("max_joint_limit_excess_rad"),
        max_joint_gap_m: get("max_joint_gap_m"),
    }
}

fn main() {
    let args: Vec<String> = std::env::args().collect();
    let out = args.get(1).expect("usage: dump OUT.json [REPEATS]");
    let repeats: usize = args
        .get(2)
        .map_or(3, |r| r.parse().expect("REPEATS: a count"));
    let root = PathBuf::from(env!("CARGO_MANIFEST_DIR")).join("../../..");
    let mut experiments = Vec::new();
    for file in FILES {
        let path = root.join("scenarios/paper").join(file);
        let specs = pedimpact::batch::expand(&[path]).expect("shipped scenario loads");
        let models: Vec<pedimpact::Model> = specs.iter().map(pedimpact::compile).collect();
        let mut cpu = Vec::new();
        let mut outcomes = Vec::new();
        for _ in 0..repeats {
            let t0 = thread_cpu_s();
            outcomes = models
                .iter()
                .map(|m| pedimpact::simulate(m, &mut pedimpact::NoObserver).expect("run"))
                .collect();
            cpu.push(thread_cpu_s() - t0);
        }
        let runs = models
            .iter()
            .zip(&outcomes)
            .map(|(m, o)| {
                let v = m.pedestrian_velocity_mps;
                let speed = (v[0] * v[0] + v[1] * v[1] + v[2] * v[2]).sqrt();
                let angle = param(m, "launch.angle").unwrap_or(v[2].atan2(v[0].hypot(v[1])));
                let mu = m.pedestrian_ground.friction;
                let g = m.gravity_mps2;
                Run {
                    run_id: m.run_id.clone(),
                    parameters: m
                        .parameters
                        .iter()
                        .map(|p| (p.path.clone(), p.value_si))
                        .collect(),
                    settings: settings_of(m),
                    body: body_of(m),
                    velocity_mps: v,
                    closed_form: ClosedForm {
                        speed_mps: speed,
                        angle_rad: angle,
                        mu,
                        airborne_time_s: closed_form::airborne_time(speed, angle, g),
                        airborne_distance_m: closed_form::range(speed, angle, g),
                        total_travel_m: closed_form::eq48(speed, angle, mu, g),
                        below_boundary: angle < closed_form::boundary_angle(mu),
                    },
                    pedimpact: reference(o),
                }
            })
            .collect();
        eprintln!(
            "{file}: pedimpact {:.3} s CPU per sweep (median of {repeats})",
            percentile(&cpu, 50.0)
        );
        experiments.push(Experiment {
            file: file.to_string(),
            runs,
            pedimpact_cpu_s: percentile(&cpu, 50.0),
            pedimpact_repeats: repeats,
        });
    }
    let version = std::process::Command::new("git")
        .args(["describe", "--always", "--dirty"])
        .current_dir(&root)
        .output()
        .map(|o| String::from_utf8_lossy(&o.stdout).trim().to_string())
        .unwrap_or_default();
    let input = Input {
        pedimpact_version: version,
        experiments,
    };
    std::fs::write(out, serde_json::to_string_pretty(&input).expect("json")).expect("write input");
}

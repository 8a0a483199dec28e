//! The puck against closed-form mechanics: experiments E1–E8 of SPEC §2, run from the shipped scenario
//! files in `scenarios/paper/`, each compared with its closed form at the target of the core issue
//! (each tighter than Virtual CRASH's published agreement).

use crate::common;
use common::*;
use pedimpact::batch::RunResult;

#[test]
fn e1_slide_to_stop_slope_equals_mu() {
    let results = run_scenario("e1-slide-to-stop-puck.yaml");
    assert_eq!(results.len(), 50);
    let mut worst: f64 = 0.0;
    for k in 1..=10 {
        let mu = k as f64 / 10.0;
        let set: Vec<&RunResult> = results
            .iter()
            .filter(|r| (param(r, "contact.pedestrian_ground.friction") - mu).abs() < 1e-9)
            .collect();
        assert_eq!(set.len(), 5);
        let x: Vec<f64> = set
            .iter()
            .map(|r| 2.0 * G * metric(r, "total_travel_m"))
            .collect();
        let y: Vec<f64> = set
            .iter()
            .map(|r| param(r, "launch.speed").powi(2))
            .collect();
        let (slope, _) = fit(&x, &y);
        let e = pct(slope, mu);
        eprintln!("E1 mu {mu:.1}: fitted slope {slope:.6} ({e:+.4} %)");
        worst = worst.max(e.abs());
    }
    eprintln!("E1 worst |slope − mu| = {worst:.4} %");
    assert!(
        worst < 0.1,
        "E1: worst slope error {worst:.4} % (target 0.1 %)"
    );
}

#[test]
fn e2_deceleration_equals_mu_g() {
    let r = &run_scenario("e2-deceleration-puck.yaml")[0];
    let a = metric(r, "slide_decel_mps2");
    let e = pct(a, 0.6 * G);
    eprintln!("E2 deceleration {a:.6} m/s² vs {:.6} ({e:+.4} %)", 0.6 * G);
    assert!(e.abs() < 0.1, "E2: {e:.4} % (target 0.1 %)");
}

#[test]
fn e3_to_e7_launches() {
    let results = run_scenario("e3-e7-launch-angle-puck.yaml");
    assert_eq!(results.len(), 17);
    let v = 30.0 * MPH;
    let mu: f64 = 0.6;
    let (mut w3, mut w4, mut w7) = (0.0f64, 0.0f64, 0.0f64);
    let (mut dvz, mut dvx, mut searle_x, mut travel) = (vec![], vec![], vec![], vec![]);
    for r in &results {
        let th = param(r, "launch.angle");
        let cf = launch_closed_form(v, th, mu);
        let (e3, e4, e7) = (
            pct(metric(r, "airborne_time_s"), cf.airborne_time_s),
            pct(metric(r, "airborne_distance_m"), cf.airborne_distance_m),
            pct(metric(r, "total_travel_m"), cf.total_travel_m),
        );
        eprintln!(
            "θ {:4.1}°: t_a {e3:+.4} %, D_a {e4:+.4} %, D_total {e7:+.4} %",
            th.to_degrees()
        );
        w3 = w3.max(e3.abs());
        w4 = w4.max(e4.abs());
        w7 = w7.max(e7.abs());
        if cf.below_boundary {
            dvz.push(metric(r, "landing_dvz_mps"));
            dvx.push(metric(r, "landing_dvx_mps"));
            searle_x.push((th.cos() + mu * th.sin()).powi(2));
            travel.push(metric(r, "total_travel_m"));
        }
    }
    let (s5, _) = fit(&dvz, &dvx);
    let e5 = pct(-s5, mu);
    let (s6, _) = fit(&searle_x, &travel);
    let e6 = pct(s6, v * v / (2.0 * G * mu));
    eprintln!("E3 worst {w3:.4} %, E4 worst {w4:.4} %, E5 slope {s5:.6} ({e5:+.4} %), E6 slope {s6:.5} ({e6:+.4} %), E7 worst {w7:.4} %");
    assert!(
        w3 < 0.05,
        "E3 airborne time: worst {w3:.4} % (target 0.05 %)"
    );
    assert!(
        w4 < 0.1,
        "E4 airborne distance: worst {w4:.4} % (target 0.1 %)"
    );
    assert!(
        e5.abs() < 0.4,
        "E5 slope of Δv_x vs Δv_z: {e5:.4} % (target 0.4 %)"
    );
    assert!(e6.abs() < 0.05, "E6 slope: {e6:.4} % (target 0.05 %)");
    assert!(w7 < 0.2, "E7 total travel: worst {w7:.4} % (target 0.2 %)");
}

#[test]
fn e8_searle_speed_from_travel() {
    let results = run_scenario("e8-launch-speed-puck.yaml");
    assert_eq!(results.len(), 5);
    let worst = e8_worst_searle_pct(&results, "puck");
    assert!(worst < 0.5, "E8: worst {worst:.4} % (target 0.5 %)");
}

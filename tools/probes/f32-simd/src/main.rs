//! The rapier3d (f32) and SIMD-width probe of issue 27, item 3: pedimpact's E7 dummy landings and its puck's
//! closed-form experiments (E1, E3–E7), rebuilt from pedimpact's compiled models (`data.rs`, written by
//! `src/bin/dump.rs`) and stepped by the same scene code (`scene.rs`) on rapier3d-f64 and on rapier3d (f32),
//! alternately in one process, with this thread's CPU time per run.
//!
//! `f32-simd-probe run INPUT.json OUT.jsonl BUILD REPS all|timing`: appends one record per (pass, engine) to
//! OUT.jsonl: with `all`, an accuracy pass of every experiment (and the landings shifted 50 m and 100 m along
//! x); then REPS timing sweeps of the landings, the engines' order alternating. BUILD labels the build (its
//! RUSTFLAGS).
//! `f32-simd-probe summarize INPUT.json OUT.jsonl`: the tables of README.md from every record.
//! `f32-simd-probe one INPUT.json f64|f32 INDEX`: one landing, for callgrind.

mod data;
mod f32_engine;
mod f64_engine;
mod outcome;

use data::{Experiment, Input, Run};
use outcome::Outcome;
use serde::{Deserialize, Serialize};
use std::io::Write;

/// The landings (E7, dummy), timed and shifted.
const LANDINGS: &str = "e3-e7-launch-angle-dummy.yaml";
const SLIDES: &str = "e1-slide-to-stop-puck.yaml";
const PUCK_LAUNCHES: &str = "e3-e7-launch-angle-puck.yaml";
const SPEEDS_DUMMY: &str = "e8-launch-speed-dummy.yaml";
const SPEEDS_PUCK: &str = "e8-launch-speed-puck.yaml";
/// How far the shifted landings start from the origin, m (an E9 throw ends 10–50 m away; E1's slides
/// reach 90 m).
const OFFSETS_M: [f64; 2] = [50.0, 100.0];

type Simulate = fn(&Run, f64) -> Outcome;

struct Engine {
    name: String,
    simulate: Simulate,
}

fn engines() -> [Engine; 2] {
    [
        Engine {
            name: format!(
                "f{} x{}",
                f64_engine::scene::PRECISION_BITS,
                f64_engine::scene::SIMD_WIDTH
            ),
            simulate: f64_engine::scene::simulate,
        },
        Engine {
            name: format!(
                "f{} x{}",
                f32_engine::scene::PRECISION_BITS,
                f32_engine::scene::SIMD_WIDTH
            ),
            simulate: f32_engine::scene::simulate,
        },
    ]
}

/// One pass of one engine over one experiment.
#[derive(Clone, Debug, Serialize, Deserialize)]
struct Record {
    /// `accuracy` or `timing`.
    kind: String,
    /// The build's label (its RUSTFLAGS).
    build: String,
    /// `f64 x4`, `f32 x4`, `f32 x8`.
    engine: String,
    experiment: String,
    offset_x_m: f64,
    rep: usize,
    outcomes: Vec<Outcome>,
}

impl Record {
    fn variant(&self) -> String {
        format!("{} ({})", self.engine, self.build)
    }
    fn cpu_per_10s(&self) -> f64 {
        let cpu: f64 = self.outcomes.iter().map(|o| o.cpu_s).sum();
        let sim: f64 = self.outcomes.iter().map(|o| o.simulated_s).sum();
        10.0 * cpu / sim
    }
}

fn experiment<'a>(input: &'a Input, file: &str) -> &'a Experiment {
    input
        .experiments
        .iter()
        .find(|e| e.file == file)
        .unwrap_or_else(|| panic!("input has no {file}"))
}

fn run(args: &[String]) {
    let [input, out, build, reps, mode] = args else {
        panic!("usage: f32-simd-probe run INPUT.json OUT.jsonl BUILD REPS all|timing")
    };
    let accuracy = match mode.as_str() {
        "all" => true,
        "timing" => false,
        _ => panic!("mode: all or timing"),
    };
    let input: Input =
        serde_json::from_str(&std::fs::read_to_string(input).expect("read input")).expect("input");
    let reps: usize = reps.parse().expect("REPS: a count");
    let mut out = std::fs::OpenOptions::new()
        .create(true)
        .append(true)
        .open(out)
        .expect("open OUT.jsonl");
    let mut write = |r: &Record| {
        writeln!(out, "{}", serde_json::to_string(r).expect("json")).expect("write record");
    };
    let engines = engines();
    let pass = |e: &Engine, x: &Experiment, offset: f64| -> Vec<Outcome> {
        x.runs.iter().map(|r| (e.simulate)(r, offset)).collect()
    };
    for x in input.experiments.iter().filter(|_| accuracy) {
        let offsets: &[f64] = if x.file == LANDINGS {
            &[0.0, OFFSETS_M[0], OFFSETS_M[1]]
        } else {
            &[0.0]
        };
        for &offset in offsets {
            for e in &engines {
                let outcomes = pass(e, x, offset);
                eprintln!("{build} {} {} +{offset} m: done", e.name, x.file);
                write(&Record {
                    kind: "accuracy".into(),
                    build: build.clone(),
                    engine: e.name.clone(),
                    experiment: x.file.clone(),
                    offset_x_m: offset,
                    rep: 0,
                    outcomes,
                });
            }
        }
    }
    let landings = experiment(&input, LANDINGS);
    for rep in 0..reps {
        let order: Vec<&Engine> = if rep % 2 == 0 {
            engines.iter().collect()
        } else {
            engines.iter().rev().collect()
        };
        for e in order {
            let r = Record {
                kind: "timing".into(),
                build: build.clone(),
                engine: e.name.clone(),
                experiment: LANDINGS.into(),
                offset_x_m: 0.0,
                rep,
                outcomes: pass(e, landings, 0.0),
            };
            eprintln!(
                "{build} {} rep {rep}: {:.3} s CPU per 10 s",
                e.name,
                r.cpu_per_10s()
            );
            write(&r);
        }
    }
}

fn median(mut x: Vec<f64>) -> f64 {
    x.sort_by(f64::total_cmp);
    let n = x.len();
    match n {
        0 => f64::NAN,
        _ if n % 2 == 1 => x[n / 2],
        _ => 0.5 * (x[n / 2 - 1] + x[n / 2]),
    }
}

/// Least-squares slope of y on x (with an intercept), as pedimpact's `core::stats::fit_line`.
fn slope(x: &[f64], y: &[f64]) -> f64 {
    let n = x.len() as f64;
    let (mx, my) = (x.iter().sum::<f64>() / n, y.iter().sum::<f64>() / n);
    let sxy: f64 = x.iter().zip(y).map(|(a, b)| (a - mx) * (b - my)).sum();
    let sxx: f64 = x.iter().map(|a| (a - mx) * (a - mx)).sum();
    sxy / sxx
}

fn pct(sim: f64, theory: f64) -> f64 {
    100.0 * (sim - theory) / theory
}

/// The largest |value|; NaN if any is NaN (a run without the metric).
fn worst(x: impl Iterator<Item = f64>) -> f64 {
    let v: Vec<f64> = x.collect();
    if v.iter().any(|a| a.is_nan()) {
        f64::NAN
    } else {
        v.iter().fold(0.0, |a: f64, b| a.max(b.abs()))
    }
}

fn param(r: &Run, path: &str) -> f64 {
    r.parameters
        .iter()
        .find(|(p, _)| p == path)
        .map_or(f64::NAN, |p| p.1)
}

/// E1 at one friction: the fitted slope of v0² against 2 g Δx against mu, %.
fn pct_slope(runs: &[Run], o: &[Outcome], mu: f64) -> f64 {
    let x: Vec<f64> = runs
        .iter()
        .zip(o)
        .map(|(r, o)| 2.0 * r.settings.gravity_mps2 * o.total_travel_m)
        .collect();
    let y: Vec<f64> = runs
        .iter()
        .map(|r| r.closed_form.speed_mps.powi(2))
        .collect();
    pct(slope(&x, &y), mu)
}

/// E1: the worst |fitted slope of v0² against 2 g Δx − mu| over the ten frictions, %.
fn e1_worst(runs: &[Run], o: &[Outcome]) -> f64 {
    let mut w: f64 = 0.0;
    for k in 1..=10 {
        let mu = k as f64 / 10.0;
        let (mut x, mut y) = (vec![], vec![]);
        for (r, o) in runs.iter().zip(o) {
            if (param(r, "contact.pedestrian_ground.friction") - mu).abs() < 1e-9 {
                x.push(2.0 * r.settings.gravity_mps2 * o.total_travel_m);
                y.push(r.closed_form.speed_mps.powi(2));
            }
        }
        w = w.max(pct(slope(&x, &y), mu).abs());
    }
    w
}

/// E3, E4, E6 (slope %), E7 worst |%| of a launch sweep.
fn launch_errors(runs: &[Run], o: &[Outcome]) -> [f64; 4] {
    let e3 = worst(
        runs.iter()
            .zip(o)
            .map(|(r, o)| pct(o.airborne_time_s, r.closed_form.airborne_time_s)),
    );
    let e4 = worst(
        runs.iter()
            .zip(o)
            .map(|(r, o)| pct(o.airborne_distance_m, r.closed_form.airborne_distance_m)),
    );
    let e7 = worst(
        runs.iter()
            .zip(o)
            .map(|(r, o)| pct(o.total_travel_m, r.closed_form.total_travel_m)),
    );
    let (mut x, mut y) = (vec![], vec![]);
    let mut k6 = f64::NAN;
    for (r, o) in runs.iter().zip(o) {
        let c = &r.closed_form;
        if c.below_boundary {
            x.push((c.angle_rad.cos() + c.mu * c.angle_rad.sin()).powi(2));
            y.push(o.total_travel_m);
            k6 = c.speed_mps.powi(2) / (2.0 * r.settings.gravity_mps2 * c.mu);
        }
    }
    [e3, e4, pct(slope(&x, &y), k6), e7]
}

/// E8: the worst |Searle's speed from the total travel (eq. 33) − the launch speed|, % (pedimpact's
/// `closed_form::searle_speed`).
fn e8_worst(runs: &[Run], o: &[Outcome]) -> f64 {
    worst(runs.iter().zip(o).map(|(r, o)| {
        let c = &r.closed_form;
        let g = r.settings.gravity_mps2;
        let v = (2.0 * g * c.mu * o.total_travel_m).sqrt()
            / (c.angle_rad.cos() + c.mu * c.angle_rad.sin());
        pct(v, c.speed_mps)
    }))
}

/// pedimpact's own results as outcomes (CPU not per run).
fn reference(x: &Experiment) -> Vec<Outcome> {
    x.runs
        .iter()
        .map(|r| {
            let p = &r.pedimpact;
            Outcome {
                status: p.status.clone(),
                steps: p.steps,
                simulated_s: p.steps as f64 * r.settings.dt_s,
                cpu_s: f64::NAN,
                total_travel_m: p.total_travel_m,
                airborne_time_s: p.airborne_time_s,
                airborne_distance_m: p.airborne_distance_m,
                max_penetration_ground_m: p.max_penetration_ground_m,
                max_penetration_self_m: f64::NAN,
                max_joint_gap_m: p.max_joint_gap_m,
                max_joint_limit_excess_rad: p.max_joint_limit_excess_rad,
                limit_misses: 0,
            }
        })
        .collect()
}

/// Every metric pedimpact reports for the run (the puck has no joints) equal, and the same step count.
fn same_as_pedimpact(p: &Outcome, o: &Outcome) -> bool {
    let eq = |a: f64, b: f64| a.is_nan() || a == b;
    p.status == o.status
        && p.steps == o.steps
        && eq(p.total_travel_m, o.total_travel_m)
        && eq(p.airborne_time_s, o.airborne_time_s)
        && eq(p.airborne_distance_m, o.airborne_distance_m)
        && eq(p.max_penetration_ground_m, o.max_penetration_ground_m)
        && eq(p.max_joint_limit_excess_rad, o.max_joint_limit_excess_rad)
        && eq(p.max_joint_gap_m, o.max_joint_gap_m)
}

// Long because: one table after another, each from the same records.
fn summarize(args: &[String]) {
    let [input, records] = args else {
        panic!("usage: f32-simd-probe summarize INPUT.json OUT.jsonl")
    };
    let input: Input =
        serde_json::from_str(&std::fs::read_to_string(input).expect("read input")).expect("input");
    let records: Vec<Record> = std::fs::read_to_string(records)
        .expect("read records")
        .lines()
        .map(|l| serde_json::from_str(l).expect("record"))
        .collect();
    let mut variants: Vec<String> = vec![];
    for r in &records {
        if !variants.contains(&r.variant()) {
            variants.push(r.variant());
        }
    }
    let acc = |v: &str, file: &str, offset: f64| -> Option<&Vec<Outcome>> {
        records
            .iter()
            .find(|r| {
                r.kind == "accuracy"
                    && r.variant() == v
                    && r.experiment == file
                    && r.offset_x_m == offset
            })
            .map(|r| &r.outcomes)
    };
    // The f64 engine of the same build: the other precision's baseline.
    let f64_of = |v: &str| -> String {
        let build = &records
            .iter()
            .find(|r| r.variant() == v)
            .expect("variant")
            .build;
        records
            .iter()
            .find(|r| r.build == *build && r.engine.starts_with("f64"))
            .expect("an f64 engine in every build")
            .variant()
    };
    let land = experiment(&input, LANDINGS);
    let land_ref = reference(land);
    let sim_ref: f64 = land_ref.iter().map(|o| o.simulated_s).sum();
    println!(
        "pedimpact {} (the dump); every number below measured in this session.\n",
        input.pedimpact_version
    );
    println!("## E7 dummy landings: 17 launches at 30 mph, 5°…85° (dt 1 ms, 4 substeps, 4 PGS, contacts 300 Hz, ζ 1)\n");
    println!("| variant | CPU per 10 s simulated (median, min–max, n) | vs f64 x4 (x86-64) | worst ground penetration (mm) | worst joint-limit excess (deg) | worst joint gap (mm) | E3 / E4 / E7 worst (%) | E6 slope (%) | max \\|throw − f64 same build\\| (mm) | mean throw − f64 same build (mm) | timing sweeps = accuracy pass |");
    println!("|---|---|---|---|---|---|---|---|---|---|---|");
    let base = variants.first().cloned().expect("records");
    let cpu = |v: &str| -> Vec<f64> {
        records
            .iter()
            .filter(|r| r.kind == "timing" && r.variant() == v)
            .map(Record::cpu_per_10s)
            .collect()
    };
    let base_cpu = median(cpu(&base));
    {
        let o = &land_ref;
        let [e3, e4, e6, e7] = launch_errors(&land.runs, o);
        println!(
            "| pedimpact itself (dump process, x86-64) | {:.3} (median of {}) | {:.2} | {:.3} | {:.3} | {:.3} | {:.3} / {:.3} / {:.3} | {:+.3} | — | — | — |",
            10.0 * land.pedimpact_cpu_s / sim_ref,
            land.pedimpact_repeats,
            10.0 * land.pedimpact_cpu_s / sim_ref / base_cpu,
            1e3 * worst(o.iter().map(|o| o.max_penetration_ground_m)),
            worst(o.iter().map(|o| o.max_joint_limit_excess_rad)).to_degrees(),
            1e3 * worst(o.iter().map(|o| o.max_joint_gap_m)),
            e3, e4, e7, e6
        );
    }
    for v in &variants {
        let c = cpu(v);
        let Some(o) = acc(v, LANDINGS, 0.0) else {
            continue;
        };
        let o64 = acc(&f64_of(v), LANDINGS, 0.0).expect("f64 pass");
        let [e3, e4, e6, e7] = launch_errors(&land.runs, o);
        let det = records
            .iter()
            .filter(|r| r.kind == "timing" && r.variant() == *v)
            .all(|r| r.outcomes.iter().zip(o).all(|(a, b)| a.same_physics(b)));
        let lo = c.iter().cloned().fold(f64::INFINITY, f64::min);
        let hi = c.iter().cloned().fold(0.0, f64::max);
        println!(
            "| {v} | {:.3} ({lo:.3}–{hi:.3}, {}) | {:.2} | {:.3} | {:.3} | {:.3} | {:.3} / {:.3} / {:.3} | {:+.3} | {:.1} | {:+.1} | {} |",
            median(c.clone()),
            c.len(),
            median(c.clone()) / base_cpu,
            1e3 * worst(o.iter().map(|o| o.max_penetration_ground_m)),
            worst(o.iter().map(|o| o.max_joint_limit_excess_rad)).to_degrees(),
            1e3 * worst(o.iter().map(|o| o.max_joint_gap_m)),
            e3, e4, e7, e6,
            1e3 * worst(o.iter().zip(o64).map(|(a, b)| a.total_travel_m - b.total_travel_m)),
            1e3 * o.iter().zip(o64).map(|(a, b)| a.total_travel_m - b.total_travel_m).sum::<f64>() / o.len() as f64,
            if det { "yes" } else { "NO" }
        );
    }
    // The replica check: the probe's f64 engine against pedimpact's own runs.
    for v in variants.iter().filter(|v| v.starts_with("f64")) {
        for (file, name) in [
            (LANDINGS, "landings"),
            (SPEEDS_DUMMY, "E8 dummy launches"),
            (SLIDES, "E1 puck slides"),
            (PUCK_LAUNCHES, "puck launches"),
            (SPEEDS_PUCK, "E8 puck launches"),
        ] {
            let x = experiment(&input, file);
            if let Some(o) = acc(v, file, 0.0) {
                let d = worst(
                    reference(x)
                        .iter()
                        .zip(o)
                        .map(|(a, b)| a.total_travel_m - b.total_travel_m),
                );
                let same = reference(x)
                    .iter()
                    .zip(o)
                    .filter(|(a, b)| same_as_pedimpact(a, b))
                    .count();
                println!("\nReplica check, {v}, {name}: max |total travel − pedimpact's| = {d:.3e} m; {same} of {} runs identical in every metric", x.runs.len());
            }
        }
    }

    println!("\n## Per launch: total travel (throw) of the centre of mass, m\n");
    let mut head = "| angle | closed form (eq. 48) | pedimpact |".to_string();
    let mut rule = "|---|---|---|".to_string();
    for v in &variants {
        head += &format!(" {v} |");
        rule += "---|";
        if !v.starts_with("f64") {
            head += &format!(
                " {} − f64 (mm) |",
                v.split(' ').take(2).collect::<Vec<_>>().join(" ")
            );
            rule += "---|";
        }
    }
    println!("{head}\n{rule}");
    for (k, r) in land.runs.iter().enumerate() {
        let mut line = format!(
            "| {:.0}° | {:.3} | {:.3} |",
            r.closed_form.angle_rad.to_degrees(),
            r.closed_form.total_travel_m,
            r.pedimpact.total_travel_m
        );
        for v in &variants {
            let o = acc(v, LANDINGS, 0.0).expect("pass");
            line += &format!(" {:.3} |", o[k].total_travel_m);
            if !v.starts_with("f64") {
                let o64 = acc(&f64_of(v), LANDINGS, 0.0).expect("f64 pass");
                line += &format!(
                    " {:+.1} |",
                    1e3 * (o[k].total_travel_m - o64[k].total_travel_m)
                );
            }
        }
        println!("{line}");
    }

    println!("\n## The landings shifted along x (a plane ground: the same physics further from the origin)\n");
    println!("| variant | offset (m) | max \\|throw − unshifted\\| (mm) | worst penetration (mm) | worst limit excess (deg) | worst gap (mm) |");
    println!("|---|---|---|---|---|---|");
    for v in &variants {
        let o0 = acc(v, LANDINGS, 0.0).expect("pass");
        for off in OFFSETS_M {
            if let Some(o) = acc(v, LANDINGS, off) {
                println!(
                    "| {v} | {off:.0} | {:.2} | {:.3} | {:.3} | {:.3} |",
                    1e3 * worst(
                        o.iter()
                            .zip(o0)
                            .map(|(a, b)| a.total_travel_m - b.total_travel_m)
                    ),
                    1e3 * worst(o.iter().map(|o| o.max_penetration_ground_m)),
                    worst(o.iter().map(|o| o.max_joint_limit_excess_rad)).to_degrees(),
                    1e3 * worst(o.iter().map(|o| o.max_joint_gap_m)),
                );
            }
        }
    }

    println!("\n## The puck against its closed forms (pedimpact's tests: E1 < 0.1 %, E3 < 0.05 %, E4 < 0.1 %, E6 < 0.05 %, E7 < 0.2 %)\n");
    println!("| variant | E1 worst slope error (%) | E1 max \\|Δx − f64 same build\\| (mm) | E1 max \\|Δx − v²/(2µg)\\| (mm) | E3 worst (%) | E4 worst (%) | E6 slope (%) | E7 worst (%) |");
    println!("|---|---|---|---|---|---|---|---|");
    let slides = experiment(&input, SLIDES);
    let launches = experiment(&input, PUCK_LAUNCHES);
    let row = |name: &str, s: &[Outcome], s64: Option<&[Outcome]>, l: &[Outcome]| {
        let [e3, e4, e6, e7] = launch_errors(&launches.runs, l);
        println!(
            "| {name} | {:.4} | {} | {:.2} | {:.4} | {:.4} | {:+.4} | {:.4} |",
            e1_worst(&slides.runs, s),
            s64.map_or("—".into(), |b| format!(
                "{:.2}",
                1e3 * worst(
                    s.iter()
                        .zip(b)
                        .map(|(a, b)| a.total_travel_m - b.total_travel_m)
                )
            )),
            1e3 * worst(
                s.iter()
                    .zip(&slides.runs)
                    .map(|(a, r)| a.total_travel_m - r.closed_form.total_travel_m)
            ),
            e3,
            e4,
            e6,
            e7
        );
    };
    row(
        "pedimpact itself",
        &reference(slides),
        None,
        &reference(launches),
    );
    for v in &variants {
        let (Some(s), Some(l)) = (acc(v, SLIDES, 0.0), acc(v, PUCK_LAUNCHES, 0.0)) else {
            continue;
        };
        let s64 = acc(&f64_of(v), SLIDES, 0.0).expect("f64 pass");
        row(v, s, Some(s64), l);
    }
    println!("\n## E1 per friction: the fitted slope's error (%) and the worst slide-distance difference from f64\n");
    let mut head = "| µ | longest slide, closed form (m) | pedimpact |".to_string();
    let mut rule = "|---|---|---|".to_string();
    for v in &variants {
        head += &format!(" {v} |");
        rule += "---|";
        if !v.starts_with("f64") {
            head += " max \\|Δx − f64\\| (mm) |";
            rule += "---|";
        }
    }
    println!("{head}\n{rule}");
    for k in 1..=10 {
        let mu = k as f64 / 10.0;
        let pick: Vec<usize> = (0..slides.runs.len())
            .filter(|&i| {
                (param(&slides.runs[i], "contact.pedestrian_ground.friction") - mu).abs() < 1e-9
            })
            .collect();
        let runs: Vec<Run> = pick.iter().map(|&i| slides.runs[i].clone()).collect();
        let sel = |o: &[Outcome]| pick.iter().map(|&i| o[i].clone()).collect::<Vec<_>>();
        let longest = runs
            .iter()
            .map(|r| r.closed_form.total_travel_m)
            .fold(0.0, f64::max);
        let mut line = format!(
            "| {mu:.1} | {longest:.1} | {:+.4} |",
            pct_slope(&runs, &sel(&reference(slides)), mu)
        );
        for v in &variants {
            let o = sel(acc(v, SLIDES, 0.0).expect("pass"));
            line += &format!(" {:+.4} |", pct_slope(&runs, &o, mu));
            if !v.starts_with("f64") {
                let o64 = sel(acc(&f64_of(v), SLIDES, 0.0).expect("f64 pass"));
                line += &format!(
                    " {:.1} |",
                    1e3 * worst(
                        o.iter()
                            .zip(&o64)
                            .map(|(a, b)| a.total_travel_m - b.total_travel_m)
                    )
                );
            }
        }
        println!("{line}");
    }

    println!("\n## E8: launch speed from total travel at 20°, 10–50 mph (pedimpact's tests: dummy < 3 %, puck < 0.5 %)\n");
    println!("| variant | dummy E8 worst (%) | dummy max \\|throw − f64 same build\\| (mm) | puck E8 worst (%) |");
    println!("|---|---|---|---|");
    let (sd, sp) = (
        experiment(&input, SPEEDS_DUMMY),
        experiment(&input, SPEEDS_PUCK),
    );
    println!(
        "| pedimpact itself | {:.3} | — | {:.4} |",
        e8_worst(&sd.runs, &reference(sd)),
        e8_worst(&sp.runs, &reference(sp))
    );
    for v in &variants {
        let (Some(d), Some(p)) = (acc(v, SPEEDS_DUMMY, 0.0), acc(v, SPEEDS_PUCK, 0.0)) else {
            continue;
        };
        let d64 = acc(&f64_of(v), SPEEDS_DUMMY, 0.0).expect("f64 pass");
        println!(
            "| {v} | {:.3} | {:.1} | {:.4} |",
            e8_worst(&sd.runs, d),
            1e3 * worst(
                d.iter()
                    .zip(d64)
                    .map(|(a, b)| a.total_travel_m - b.total_travel_m)
            ),
            e8_worst(&sp.runs, p)
        );
    }

    let longest = slides
        .runs
        .iter()
        .map(|r| r.closed_form.total_travel_m)
        .fold(0.0, f64::max);
    println!("\nLongest E1 slide (closed form): {longest:.1} m.");
    for x in [1.0f32, 10.0, 50.0, 90.0, 100.0] {
        println!(
            "f32 resolution at {x:>5.0} m: {:.2e} m (one ulp); f64: {:.2e} m",
            x.next_up() - x,
            (x as f64).next_up() - x as f64
        );
    }
}

/// `one INPUT.json ENGINE INDEX`: one landing (the sweep's INDEX-th launch) on the engine named `f64` or
/// `f32`, for callgrind (`--toggle-collect='*scene::simulate*'` counts the run alone, not the input's parse).
fn one(args: &[String]) {
    let [input, engine, index] = args else {
        panic!("usage: f32-simd-probe one INPUT.json f64|f32 INDEX")
    };
    let input: Input =
        serde_json::from_str(&std::fs::read_to_string(input).expect("read input")).expect("input");
    let run = &experiment(&input, LANDINGS).runs[index.parse::<usize>().expect("INDEX: a launch")];
    let e = engines()
        .into_iter()
        .find(|e| e.name.starts_with(engine.as_str()))
        .expect("ENGINE: f64 or f32");
    let o = (e.simulate)(run, 0.0);
    println!(
        "{} {}: {} steps, {:.4} s simulated, throw {:.6} m",
        e.name, run.run_id, o.steps, o.simulated_s, o.total_travel_m
    );
}

fn main() {
    let args: Vec<String> = std::env::args().skip(1).collect();
    match args.first().map(String::as_str) {
        Some("run") => run(&args[1..]),
        Some("summarize") => summarize(&args[1..]),
        Some("one") => one(&args[1..]),
        _ => {
            eprintln!("usage: f32-simd-probe run INPUT.json OUT.jsonl BUILD REPS all|timing | summarize INPUT.json OUT.jsonl | one INPUT.json f64|f32 INDEX");
            std::process::exit(2);
        }
    }
}

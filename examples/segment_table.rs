//! Prints the dummy's segment table — mass, de Leva length, centre of mass and principal inertia of every
//! segment, as the simulator builds it — for a stature, body mass and sex (markdown, SI units).
//!
//! `cargo run --release --example segment_table -- 1.75 75 male` (the default dummy);
//! `cargo run --release --example segment_table -- 1.777 22.226 male` (E9's 5.83 ft, 49 lb dummy).

use pedimpact::dummy::{Body, Sex};

fn main() {
    let args: Vec<String> = std::env::args().skip(1).collect();
    let number = |i: usize, default: f64| -> f64 {
        args.get(i).map_or(default, |s| {
            s.parse().unwrap_or_else(|_| {
                eprintln!(
                    "segment_table: argument {} must be a number (SI: m, kg), got {s:?}",
                    i + 1
                );
                std::process::exit(2)
            })
        })
    };
    let (height_m, mass_kg) = (number(0, 1.75), number(1, 75.0));
    let sex = match args.get(2).map(String::as_str) {
        None | Some("male") => Sex::Male,
        Some("female") => Sex::Female,
        Some(other) => {
            eprintln!("segment_table: sex must be male or female, got {other:?}");
            std::process::exit(2)
        }
    };
    let body = Body::new(sex, height_m, mass_kg);
    println!("{sex:?} dummy, stature {height_m} m, mass {mass_kg} kg (zero pose: standing, z up, x forward)");
    println!();
    println!("| segment | mass (kg) | length (m) | COM x, y, z (m) | I_xx, I_yy, I_zz (kg·m²) |");
    println!("|---|---|---|---|---|");
    let mut total = 0.0;
    for s in &body.segments {
        total += s.mass_kg;
        let [cx, cy, cz] = s.com_m;
        let [ix, iy, iz] = s.inertia_kg_m2;
        println!(
            "| {} | {:.4} | {:.4} | {cx:.4}, {cy:.4}, {cz:.4} | {ix:.5}, {iy:.5}, {iz:.5} |",
            s.name, s.mass_kg, s.length_m
        );
    }
    let [_, _, com_z] = body.com_zero_pose_m();
    println!();
    println!("total mass {total:.4} kg; whole-body COM height in the zero pose {com_z:.4} m ({:.4} of stature)", com_z / height_m);
}

//! How numbers meet people: the one home for the display units (`--units si|imperial`), the precision of
//! printed numbers, the names behind coded metrics (`outcome_class`, `*_region`, `*_body`) and which
//! metrics apply to a run's body kinds. Used by the text output of `check`, `inspect`, `diff`, `render`
//! and `report`; files (CSV, JSON, MCAP) stay in SI with the unit in the column or field name.
//!
//! Precision: four significant digits, never an exponent between 1e-4 and 1e6 (`13.61 m`, `0.7853 rad`
//! → `45 deg`, `0.000058 m` → `0.058 mm`); angles are shown in degrees in both systems.

use crate::core::trace::Parameter;

/// The unit system of text output.
#[derive(Clone, Copy, Debug, PartialEq, Eq, Default, clap::ValueEnum)]
pub enum Units {
    /// m, kg, m/s, m/s², s (angles in deg).
    #[default]
    Si,
    /// ft, lb, mph, g, s (angles in deg).
    Imperial,
    /// SI with speeds in km/h: m, kg, km/h, m/s², s (angles in deg): a file written in km/h.
    Metric,
}

/// A display unit: its symbol and its size in SI (`ft`, 0.3048 m): a value shown is `value_si / si`.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct Scale {
    pub symbol: &'static str,
    pub si: f64,
}

impl Scale {
    /// `value_si` in this unit.
    pub fn of(self, value_si: f64) -> f64 {
        value_si / self.si
    }
}

/// Unit symbols of scenario quantities that mark a file as written in US customary units.
const IMPERIAL_SYMBOLS: &[&str] = &["mph", "ft", "lb", "in", "mi", "ft/s", "slug"];

/// Unit symbols of scenario quantities that mark a file as metric with speeds in km/h.
const KMH_SYMBOLS: &[&str] = &["km/h", "kph"];

impl Units {
    /// The units a scenario text was written in: imperial if any quantity carries a US customary unit
    /// (`30 mph`, `5.83 ft`, `49 lb`), else metric (km/h speeds) if any carries km/h, else SI. Comments are
    /// ignored.
    pub fn of_scenario_text(yaml: &str) -> Units {
        let mut kmh = false;
        for line in yaml.lines() {
            let code = line.split('#').next().unwrap_or("");
            // A number followed by a unit symbol: "30 mph", "5.83ft", "0.5 ft".
            let mut prev_digit = false;
            for tok in code.split(|c: char| c.is_whitespace() || ",:{}[]'\"".contains(c)) {
                if tok.is_empty() {
                    continue;
                }
                let unit_start =
                    tok.find(|c: char| !(c.is_ascii_digit() || c == '.' || c == '-' || c == '+'));
                let (num, unit) = match unit_start {
                    Some(i) => tok.split_at(i),
                    None => (tok, ""),
                };
                let is_num = !num.is_empty() && num.chars().any(|c| c.is_ascii_digit());
                let quantity_with = |symbols: &[&str]| {
                    (is_num && symbols.contains(&unit))
                        || (prev_digit && num.is_empty() && symbols.contains(&unit))
                };
                if quantity_with(IMPERIAL_SYMBOLS) {
                    return Units::Imperial;
                }
                kmh |= quantity_with(KMH_SYMBOLS);
                prev_digit = is_num && unit.is_empty();
            }
        }
        if kmh {
            Units::Metric
        } else {
            Units::Si
        }
    }

    /// The unit lengths are shown in by figures and tables that keep one unit per column: m or ft.
    pub fn length(self) -> Scale {
        match self {
            Units::Si | Units::Metric => Scale {
                symbol: "m",
                si: 1.0,
            },
            Units::Imperial => Scale {
                symbol: "ft",
                si: crate::core::units::FT,
            },
        }
    }

    /// The unit speeds are shown in by figures and tables: m/s, mph or km/h.
    pub fn speed(self) -> Scale {
        match self {
            Units::Si => Scale {
                symbol: "m/s",
                si: 1.0,
            },
            Units::Metric => Scale {
                symbol: "km/h",
                si: crate::core::units::KMH,
            },
            Units::Imperial => Scale {
                symbol: "mph",
                si: crate::core::units::MPH,
            },
        }
    }

    /// `--units` if given, else the units of the scenario file at `scenario_path` if it can be read,
    /// else SI.
    pub fn resolve(flag: Option<Units>, scenario_path: &str) -> Units {
        flag.unwrap_or_else(|| {
            crate::input::read_text_bounded(
                std::path::Path::new(scenario_path),
                crate::input::MAX_SCENARIO_BYTES,
                "a scenario file",
            )
            .map(|t| Units::of_scenario_text(&t))
            .unwrap_or(Units::Si)
        })
    }
}

/// A number to four significant digits, without trailing zeros, in plain notation when
/// 1e-4 ≤ |v| < 1e6 (else `1.234e-7`).
pub fn number(v: f64) -> String {
    if !v.is_finite() {
        return format!("{v}");
    }
    if v == 0.0 {
        return "0".into();
    }
    let a = v.abs();
    if !(1e-4..1e6).contains(&a) {
        let s = format!("{v:.3e}");
        // 1.200e-7 → 1.2e-7
        if let Some((m, e)) = s.split_once('e') {
            let m = if m.contains('.') {
                m.trim_end_matches('0').trim_end_matches('.')
            } else {
                m
            };
            return format!("{m}e{e}");
        }
        return s;
    }
    let digits = 4_i32;
    let mag = a.log10().floor() as i32;
    let decimals = (digits - 1 - mag).clamp(0, 8) as usize;
    let s = format!("{v:.decimals$}");
    let s = if s.contains('.') {
        s.trim_end_matches('0').trim_end_matches('.').to_string()
    } else {
        s
    };
    if s == "-0" {
        "0".into()
    } else {
        s
    }
}

/// The sign and magnitude of a line's intercept for a label, to `decimals` places: `+ 0.120`, `− 0.120`
/// (never `+ -0.120`).
pub fn signed_term(b: f64, decimals: usize) -> String {
    let m = format!("{:.decimals$}", b.abs());
    if b < 0.0 && m.chars().any(|c| c.is_ascii_digit() && c != '0') {
        format!("− {m}")
    } else {
        format!("+ {m}")
    }
}

/// A value in SI unit `si_unit` converted for display: (value, unit symbol). Unknown units pass through.
pub fn convert(value_si: f64, si_unit: &str, units: Units) -> (f64, &'static str) {
    use crate::core::units::{FT, LB, MPH};
    const LBF: f64 = LB * crate::core::units::STANDARD_GRAVITY_MPS2;
    match (si_unit, units) {
        ("rad", _) => (value_si.to_degrees(), "deg"),
        ("rad/s", _) => (value_si.to_degrees(), "deg/s"),
        ("s", _) => (value_si, "s"),
        ("1", _) | ("", _) => (value_si, ""),
        ("m", Units::Si | Units::Metric) => {
            if (1e-6..0.01).contains(&value_si.abs()) {
                (value_si * 1e3, "mm")
            } else {
                (value_si, "m")
            }
        }
        ("m", Units::Imperial) => {
            if (1e-6..FT).contains(&value_si.abs()) {
                (value_si / 0.0254, "in")
            } else {
                (value_si / FT, "ft")
            }
        }
        ("kg", Units::Si | Units::Metric) => (value_si, "kg"),
        ("kg", Units::Imperial) => (value_si / LB, "lb"),
        ("m/s", Units::Si) => (value_si, "m/s"),
        ("m/s", Units::Metric) => (value_si / crate::core::units::KMH, "km/h"),
        ("m/s", Units::Imperial) => (value_si / MPH, "mph"),
        ("m/s^2", Units::Si | Units::Metric) => (value_si, "m/s²"),
        ("m/s^2", Units::Imperial) => (value_si / crate::core::units::STANDARD_GRAVITY_MPS2, "g"),
        ("N*s", Units::Si | Units::Metric) => (value_si, "N·s"),
        ("N*s", Units::Imperial) => (value_si / LBF, "lbf·s"),
        ("N", Units::Si | Units::Metric) => (value_si, "N"),
        ("N", Units::Imperial) => (value_si / LBF, "lbf"),
        ("Hz", _) => (value_si, "Hz"),
        ("N*m/rad", Units::Si | Units::Metric) => (value_si, "N·m/rad"),
        ("N*m*s/rad", Units::Si | Units::Metric) => (value_si, "N·m·s/rad"),
        ("kg*m^2", Units::Si | Units::Metric) => (value_si, "kg·m²"),
        (_, _) => (value_si, "?"),
    }
}

/// A quantity with its unit: `13.61 m`, `44.65 ft`, `45 deg`, `0.6`.
pub fn quantity(value_si: f64, si_unit: &str, units: Units) -> String {
    // Below 1e-12 of the SI unit is rounding noise of a quantity that is zero (a centred COM at 1e-16 m).
    let value_si = if si_unit != "1" && value_si.abs() < 1e-12 {
        0.0
    } else {
        value_si
    };
    let (v, u) = convert(value_si, si_unit, units);
    match u {
        "" => number(v),
        "?" => format!("{} {si_unit}", number(value_si)),
        _ => format!("{} {u}", number(v)),
    }
}

/// A parameter's value as people read it: `generic-suv`, `30 mph`, `45 deg`, `0.6`.
pub fn parameter(p: &Parameter, units: Units) -> String {
    if p.is_text() {
        p.value_text.clone()
    } else {
        quantity(p.value_si, &p.unit, units)
    }
}

/// The SI unit of a metric (`core::metrics`: the table, or the name's suffix for a metric it does not know),
/// or `1` for a count or ratio.
pub fn metric_unit(name: &str) -> &'static str {
    crate::core::metrics::unit(name)
}

pub use crate::core::results::{is_coded_metric, metric_name_value};

/// A metric's displayed name: its name, less the SI unit suffix when the value is shown converted
/// (`airborne_distance_m` → `airborne_distance` beside `60.17 ft`; `vehicle_max_pitch_rad` →
/// `vehicle_max_pitch` beside degrees), so that a line never names one unit and shows another. Files keep
/// the full name.
pub fn metric_label(name: &str, units: Units) -> &str {
    let si = metric_unit(name);
    if si == "1" || convert(1.0, si, units).0 == 1.0 {
        return name;
    }
    let suffix = crate::core::metrics::SUFFIXES
        .iter()
        .find(|(s, u)| *u == si && name.ends_with(s));
    match suffix {
        Some((s, _)) => &name[..name.len() - s.len()],
        None => name,
    }
}

/// A metric value as people read it: `13.61 m`, `thrown`, `pelvis`.
pub fn metric(name: &str, value: f64, units: Units, bodies: &[&str]) -> String {
    metric_name_value(name, value, bodies)
        .unwrap_or_else(|| quantity(value, metric_unit(name), units))
}

/// Events of the launch measurement that mean nothing in a vehicle strike (the standing foot's touch).
const LAUNCH_ONLY_EVENTS: &[&str] = &["first_ground_contact", "landing_end"];

/// Whether metric `name` applies to a run with (`has_vehicle`) or without a vehicle (`core::metrics`:
/// the launch measurements mean nothing in a vehicle strike, the vehicle's nothing without one).
pub fn metric_applies(name: &str, has_vehicle: bool) -> bool {
    crate::core::metrics::applies(name, has_vehicle)
}

/// The solver settings a run resolved to, for `check` (all but the prediction distance, which
/// [`prediction_distance`] shows, as it can vary with a run's speed): `dt 1 ms, substeps 4, PGS
/// iterations 8, stabilization iterations 1, contacts 4000 Hz at damping ratio 1, coulomb friction,
/// contact recycling off, duration 20 s`; with a vehicle also `, solver phases adaptive` (or `fixed`:
/// `src/run/phases.rs`; the phases do nothing without one).
pub fn integrator_settings(i: &crate::model::IntegratorModel, has_vehicle: bool) -> String {
    let contacts = match i.contact_softness {
        Some(c) => format!(
            "contacts {} Hz at damping ratio {}",
            number(c.natural_frequency_hz),
            number(c.damping_ratio)
        ),
        None => "contacts rapier's (30 Hz, 60 Hz against the ground, damping ratio 10)".into(),
    };
    format!(
        "dt {} ms, substeps {}, PGS iterations {}, stabilization iterations {}, {contacts}, {} friction, \
         contact recycling {}, duration {} s",
        number(i.dt_s * 1e3),
        i.substeps,
        i.pgs_iterations,
        i.stabilization_iterations,
        match i.friction_model {
            crate::scenario::FrictionModel::Coulomb => "coulomb",
            crate::scenario::FrictionModel::Simplified => "simplified",
        },
        if i.contact_recycling { "on" } else { "off" },
        number(i.duration_s)
    ) + match (has_vehicle, i.phases) {
        (false, _) => "",
        (true, crate::scenario::Phases::Adaptive) => ", solver phases adaptive",
        (true, crate::scenario::Phases::Fixed) => ", solver phases fixed",
    }
}

/// The prediction distance over a file's runs (least and most, m; None: rapier's 20 mm), for `check`:
/// `prediction 40 mm` or `prediction 40 mm … 44.7 mm`.
pub fn prediction_distance(range: Option<(f64, f64)>) -> String {
    match range {
        None => "prediction rapier's 20 mm".into(),
        Some((a, b)) if a == b => format!("prediction {} mm", number(a * 1e3)),
        Some((a, b)) => format!("prediction {} mm … {} mm", number(a * 1e3), number(b * 1e3)),
    }
}

/// Whether event `kind` applies to a run with or without a vehicle.
pub fn event_applies(kind: &str, has_vehicle: bool) -> bool {
    !(has_vehicle && LAUNCH_ONLY_EVENTS.contains(&kind))
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn numbers_have_four_significant_digits_and_no_noise() {
        assert_eq!(number(15.04123), "15.04");
        assert_eq!(number(0.7853981633974483), "0.7854");
        assert_eq!(number(8.333333333333334), "8.333");
        assert_eq!(number(12133.885621), "12134");
        assert_eq!(number(7.025455329634378e-14), "7.025e-14");
        assert_eq!(number(0.0), "0");
        assert_eq!(number(-0.00001), "-1e-5");
        assert_eq!(number(2.0), "2");
    }

    #[test]
    fn intercepts_never_read_plus_minus() {
        assert_eq!(signed_term(-0.0001, 4), "− 0.0001");
        assert_eq!(signed_term(0.5, 3), "+ 0.500");
        assert_eq!(signed_term(-0.00001, 4), "+ 0.0000");
    }

    #[test]
    fn quantities_in_both_systems() {
        assert_eq!(
            quantity(std::f64::consts::FRAC_PI_4, "rad", Units::Si),
            "45 deg"
        );
        assert_eq!(quantity(13.4112, "m/s", Units::Imperial), "30 mph");
        assert_eq!(quantity(13.4112, "m/s", Units::Si), "13.41 m/s");
        assert_eq!(quantity(8.3333333, "m/s", Units::Metric), "30 km/h");
        assert_eq!(
            metric_label("airborne_distance_m", Units::Imperial),
            "airborne_distance"
        );
        assert_eq!(
            metric_label("airborne_distance_m", Units::Si),
            "airborne_distance_m"
        );
        assert_eq!(
            metric_label("head_max_speed_mps", Units::Metric),
            "head_max_speed"
        );
        assert_eq!(
            metric_label("slide_decel_mps2", Units::Metric),
            "slide_decel_mps2"
        );
        assert_eq!(
            metric_label("vehicle_max_pitch_rad", Units::Si),
            "vehicle_max_pitch"
        );
        assert_eq!(metric_label("end_time_s", Units::Imperial), "end_time_s");
        assert_eq!(
            metric_label("outcome_class", Units::Imperial),
            "outcome_class"
        );
        assert_eq!(quantity(0.05, "m", Units::Metric), "0.05 m");
        assert_eq!(quantity(15.04, "m", Units::Imperial), "49.34 ft");
        assert_eq!(quantity(0.000058, "m", Units::Si), "0.058 mm");
        assert_eq!(quantity(0.1524, "m", Units::Imperial), "6 in");
        assert_eq!(quantity(22.226, "kg", Units::Imperial), "49 lb");
        assert_eq!(quantity(7.158, "m/s^2", Units::Imperial), "0.7299 g");
        assert_eq!(quantity(0.6, "1", Units::Imperial), "0.6");
        assert_eq!(quantity(-6.244e-19, "m", Units::Si), "0 m");
    }

    #[test]
    fn scenario_units_are_detected_from_the_quantities_not_the_comments() {
        assert_eq!(Units::of_scenario_text("speed: 30 mph\n"), Units::Imperial);
        assert_eq!(Units::of_scenario_text("height: 5.83ft\n"), Units::Imperial);
        assert_eq!(
            Units::of_scenario_text("m: {from: 10 mph, to: 50 mph}\n"),
            Units::Imperial
        );
        assert_eq!(
            Units::of_scenario_text("speed: 40 km/h  # about 25 mph\n"),
            Units::Metric
        );
        assert_eq!(
            Units::of_scenario_text("speed: {from: 20 kph, to: 40 kph}\n"),
            Units::Metric
        );
        assert_eq!(
            Units::of_scenario_text("speed: 40 km/h\nheight: 5.83 ft\n"),
            Units::Imperial
        );
        assert_eq!(
            Units::of_scenario_text("angle: 40 deg\nfriction: 0.6\n"),
            Units::Si
        );
        assert_eq!(Units::of_scenario_text("name: lift-in-ft\n"), Units::Si);
    }

    #[test]
    fn coded_metrics_read_as_names() {
        let bodies = ["ground", "vehicle", "pelvis"];
        assert_eq!(
            metric("first_vehicle_contact_body", 2.0, Units::Si, &bodies),
            "pelvis"
        );
        assert_eq!(metric("outcome_class", 0.0, Units::Si, &bodies), "thrown");
        assert_eq!(
            metric("throw_distance_m", 15.04, Units::Si, &bodies),
            "15.04 m"
        );
        assert!(!metric_applies("airborne_time_s", true));
        assert!(metric_applies("airborne_time_s", false));
        assert!(metric_applies("throw_distance_m", true));
        assert!(!event_applies("first_ground_contact", true));
    }
}

//! `pedimpact inspect LOG`: what a log holds, without Foxglove — run id, scenario, parameters, seed, tool
//! version, bodies, every topic with its message count and time span, events, status and metrics. Reads
//! the log with [`crate::log::read_log`], so it also validates it (CRCs, decoding) and fails cleanly.

use crate::log::LogContents;
use serde_json::json;
use std::fmt::Write as _;

fn status(l: &LogContents) -> String {
    match &l.status {
        crate::trace::RunStatus::Rest => "rest".into(),
        crate::trace::RunStatus::DurationLimit => "duration_limit".into(),
        crate::trace::RunStatus::Unstable(why) => format!("unstable: {why}"),
    }
}

/// The human-readable description.
pub fn render_text(l: &LogContents) -> String {
    let r = &l.run;
    let mut s = String::new();
    let _ = writeln!(s, "log:           {}", l.path.display());
    let _ = writeln!(s, "run id:        {}", r.run_id);
    let _ = writeln!(s, "scenario:      {}", r.scenario_path);
    let _ = writeln!(
        s,
        "tool version:  {}  (MCAP library: {})",
        r.tool_version, l.library
    );
    let _ = writeln!(s, "seed:          {}", r.seed);
    let _ = writeln!(s, "step:          {} s", r.dt_s);
    let _ = writeln!(
        s,
        "status:        {}  (last step at {:.6} s)",
        status(l),
        l.end_time_ns as f64 * 1e-9
    );
    if r.parameters.is_empty() {
        let _ = writeln!(s, "parameters:    (none swept)");
    } else {
        let _ = writeln!(s, "parameters:");
        for p in &r.parameters {
            let _ = writeln!(s, "  {:<40} {}", p.path, p.display());
        }
    }
    let _ = writeln!(s, "bodies:");
    for b in &r.bodies {
        let _ = writeln!(
            s,
            "  {:<20} {:<11} {:>10.4} kg",
            b.name,
            format!("{:?}", b.role).to_lowercase(),
            b.mass_kg
        );
    }
    let _ = writeln!(
        s,
        "{:<20} {:<26} {:>9} {:>12} {:>12}",
        "topic", "schema", "messages", "first (s)", "last (s)"
    );
    for t in &l.topics {
        let (a, b) = match t.span_ns {
            Some((a, b)) => (
                format!("{:.6}", a as f64 * 1e-9),
                format!("{:.6}", b as f64 * 1e-9),
            ),
            None => ("—".into(), "—".into()),
        };
        let _ = writeln!(
            s,
            "{:<20} {:<26} {:>9} {:>12} {:>12}",
            t.topic, t.schema_name, t.count, a, b
        );
    }
    if !l.events.is_empty() {
        let _ = writeln!(s, "events:");
        for e in &l.events {
            let body = r
                .bodies
                .get(e.event.body as usize)
                .map(|b| b.name.as_str())
                .unwrap_or("?");
            let _ = writeln!(
                s,
                "  {:>12.6} s  {:<22} {:<12} {}",
                e.event.time_s, e.event.kind, body, e.event.detail
            );
        }
    }
    let _ = writeln!(s, "metrics:");
    for m in &l.metrics {
        let _ = writeln!(s, "  {:<32} {}", m.name, m.value);
    }
    s
}

/// The same as JSON.
pub fn to_json(l: &LogContents) -> serde_json::Value {
    let r = &l.run;
    json!({
        "log": l.path.display().to_string(),
        "run_id": r.run_id,
        "scenario_path": r.scenario_path,
        "tool_version": r.tool_version,
        "mcap_library": l.library,
        "seed": r.seed,
        "dt_s": r.dt_s,
        "status": status(l),
        "end_time_s": l.end_time_ns as f64 * 1e-9,
        "parameters": r.parameters.iter().map(|p| json!({"path": p.path, "value_si": p.value_si, "unit": p.unit, "value_text": p.value_text})).collect::<Vec<_>>(),
        "bodies": r.bodies.iter().map(|b| json!({"name": b.name, "role": format!("{:?}", b.role).to_lowercase(), "mass_kg": b.mass_kg})).collect::<Vec<_>>(),
        "topics": l.topics.iter().map(|t| json!({
            "topic": t.topic, "schema": t.schema_name, "count": t.count,
            "first_s": t.span_ns.map(|s| s.0 as f64 * 1e-9), "last_s": t.span_ns.map(|s| s.1 as f64 * 1e-9),
        })).collect::<Vec<_>>(),
        "events": l.events.iter().map(|e| json!({
            "kind": e.event.kind, "time_s": e.event.time_s,
            "body": r.bodies.get(e.event.body as usize).map(|b| b.name.clone()), "detail": e.event.detail,
        })).collect::<Vec<_>>(),
        "metrics": l.metrics.iter().map(|m| (m.name.clone(), serde_json::Number::from_f64(m.value).map(serde_json::Value::Number).unwrap_or(serde_json::Value::Null))).collect::<serde_json::Map<_, _>>(),
        "resolved_scenario": serde_json::from_str::<serde_json::Value>(&r.resolved_scenario_json).unwrap_or(serde_json::Value::Null),
    })
}

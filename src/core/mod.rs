//! The shared vocabulary every stage and body kind speaks, importing nothing of the project: physical
//! quantities and their units ([`units`]), the closed set of pedestrian kinds ([`kind`]), a bad field's error ([`field`]), the records a run emits ([`trace`]), every metric with its unit ([`metrics`]), the names of a run's results ([`results`]: outcome, vehicle region, tool version), a point of the world
//! ([`position`]), a pair of surfaces in contact ([`surface`]), the rapier world of one run with its body
//! index and the ground ([`world`]), and the statistics measured while stepping ([`stats`]).
//!
//! `core` is the first layer: every module may import it, and it imports none of them (the order of the
//! others is in `docs/layers.md`, checked by `tests/layers.rs`).

pub mod clock;
pub mod field;
pub mod kind;
pub mod metrics;
pub mod position;
pub mod results;
pub mod stats;
pub mod surface;
pub mod trace;
pub mod units;
pub mod world;

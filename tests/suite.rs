//! Every integration test of pedimpact, in one test binary (`cargo test --release --test suite`; one
//! file's tests: `cargo test --release --test suite ledger::`). Each `tests/<name>.rs` is a module of
//! this crate and its own doc comment says what it checks; `common`, `batch_util` and `fuzz_gen` are the
//! helpers they share.
//!
//! One binary instead of one per file (Cargo.toml: `autotests = false`): the code the tests instantiate
//! from pedimpact and its dependencies is compiled and linked once, not once per file, and a shipped
//! scenario file that several files read unchanged (E1–E8, the side-on validation files) runs once per
//! `cargo test` ([`common::shipped`]).

mod batch_util;
mod common;
mod fuzz_gen;

mod batch_folder;
mod batch_limits;
mod batch_resume;
mod batch_shard;
mod cli_bad_input;
mod diff_logs;
mod dummy_closed_form;
mod dummy_fast_joints;
mod dummy_model;
mod e9_plausibility;
mod estimate_calibration;
mod estimate_examples;
mod front_zones;
mod head_strike_distribution;
mod head_strike_matrix;
mod hostile_inputs;
mod hostile_turn3;
mod inspect_log;
mod landing_spin;
mod layers;
mod ledger;
mod log_roundtrip;
mod metrics_table;
mod output_text;
mod puck_closed_form;
mod puck_log;
mod report_paper;
mod scenario_reference;
mod side_on_validation;
mod solver_phases;
mod vehicle_coasting;
mod vehicle_impact;

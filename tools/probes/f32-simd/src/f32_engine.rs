//! The scene (`scene.rs`) on rapier3d (f32): 4 SIMD lanes, or 8 with the crate's `simd8` feature.
pub use rapier3d as r;
pub type Real = f32;
#[path = "scene.rs"]
pub mod scene;

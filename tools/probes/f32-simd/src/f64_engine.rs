//! The scene (`scene.rs`) on rapier3d-f64, what pedimpact uses.
pub use rapier3d_f64 as r;
pub type Real = f64;
#[path = "scene.rs"]
pub mod scene;

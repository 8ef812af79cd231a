//! Integrators: what radiance a ray brings back from a scene.
//!
//! The [`Integrator`](crate::render::Integrator) trait lives with the render loop; this module
//! holds implementations. [`Whitted`] is the base the chapters start from: emission, point
//! lights with hard shadows, perfect mirrors and a background (Whitted 1980).

mod whitted;

pub use whitted::{MissingMaterial, Whitted};

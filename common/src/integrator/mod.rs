//! Integrators: what radiance a ray brings back from a scene.
//!
//! The [`Integrator`](crate::render::Integrator) trait lives with the render loop; this module
//! holds implementations, each borrowing a [`crate::world::World`]. [`Whitted`] is the base the
//! chapters start from: emission, point lights with hard shadows, perfect mirrors and a
//! background (Whitted 1980). Its direct light ([`direct_light`]) is shared by the integrators
//! the chapters add.

mod direct;
mod whitted;

pub use direct::direct_light;
pub use whitted::Whitted;

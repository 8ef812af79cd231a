//! The radiance arriving along a ray.

use glam::Vec3;

use crate::geometry::Ray;
use crate::rng::StreamRng;

/// An integrator: estimates the radiance `L` arriving at a ray's origin from its direction.
///
/// `rng` is the stream of the pixel sample being estimated; an integrator that needs random
/// numbers (soft shadows, glossy reflection, Russian roulette) draws them from it and from
/// nowhere else, so images stay reproducible.
pub trait Integrator: Sync {
    /// The radiance along `ray`; finite and non-negative.
    fn radiance(&self, ray: &Ray, rng: &mut StreamRng) -> Vec3;
}

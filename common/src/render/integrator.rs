//! The radiance arriving along a ray.

use glam::Vec3;

use crate::geometry::Ray;
use crate::sampler::SampleStream;

/// An integrator: estimates the radiance `L` arriving at a ray's origin from its direction.
///
/// `samples` holds the dimensions of the pixel sample being estimated that the camera did not
/// take: an integrator that needs random numbers (soft shadows, glossy reflection, Russian
/// roulette) asks it for the next 1-D or 2-D dimension, or draws from its stream, and from
/// nowhere else, so images stay reproducible.
pub trait Integrator: Sync {
    /// The radiance along `ray`; finite and non-negative.
    fn radiance(&self, ray: &Ray, samples: &mut SampleStream<'_>) -> Vec3;
}

impl<I: Integrator + ?Sized> Integrator for &I {
    fn radiance(&self, ray: &Ray, samples: &mut SampleStream<'_>) -> Vec3 {
        (**self).radiance(ray, samples)
    }
}

//! Where direct light comes from: lights that the integrator samples from a surface point
//! ([`Light`], [`PointLight`]), and the [`Background`] that rays leaving the scene see.
//!
//! The Whitted integrator (Whitted 1980) lights a diffuse surface by asking every light for the
//! light it sends to the surface point, then tracing a shadow ray toward it. The integrator is
//! generic over `L: Light` and keeps its lights in a `Vec<L>`: a scene without lights samples
//! none, and a chapter that adds area lights wraps [`PointLight`] in an enum of its own.

mod background;
mod error;
mod point;

pub use background::Background;
pub use error::LightError;
pub use point::PointLight;

use glam::Vec3;

use crate::geometry::{Hit, Ray, spawn_ray_to, spawn_ray_to_surface};
use crate::sampler::SampleStream;

/// The light one sample of a light brings to a surface point.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct LightSample {
    /// The sampled point on the light: the end of the shadow ray.
    pub point: Vec3,
    /// The unit direction from the surface point toward `point`.
    pub direction: Vec3,
    /// The incident radiance along `direction`; for a light that is a point (a delta
    /// distribution) the irradiance at normal incidence, `I / r²`.
    pub radiance: Vec3,
    /// The density the sample was drawn with, per unit solid angle; 1 for a point light, which
    /// has a single direction.
    pub pdf: f32,
    /// The unit normal of the light's surface at `point` (either side), for a light with an
    /// area; `None` for a point light.
    pub normal: Option<Vec3>,
}

impl LightSample {
    /// The shadow ray from `hit` to the sample's point, at time 0: it ends just off the light's
    /// surface, so that the light never occludes its own point, even seen at a grazing angle.
    #[must_use]
    pub fn shadow_ray(&self, hit: &Hit) -> Ray {
        match self.normal {
            Some(normal) => spawn_ray_to_surface(hit, self.point, normal),
            None => spawn_ray_to(hit, self.point),
        }
    }
}

/// A light that can be sampled from a surface point.
pub trait Light: Sync {
    /// How many samples, each with its shadow ray, the light takes per shading point; their
    /// mean is its estimate. 1 for a point light, whose one direction needs no more.
    fn sample_count(&self) -> u32;

    /// One sample of the light reaching `point`, drawing what it needs from the sample's next
    /// dimensions (a point light draws none, so a scene of point lights draws exactly what it
    /// drew before lights could be sampled); visibility is not tested.
    ///
    /// `None` when the light sends nothing to `point` (it is at the point itself, or its
    /// sample has zero density); a returned sample has a positive, finite `pdf`.
    fn sample_incident(&self, point: Vec3, samples: &mut SampleStream<'_>) -> Option<LightSample>;
}

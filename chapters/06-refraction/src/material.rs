//! The materials of a scene with glass: chapter 03's, and the dielectric.

use drt_common::geometry::Hit;
use drt_common::material::{Material, Scatter, WhittedMaterial};
use drt_common::rng::StreamRng;
use glam::Vec3;

use crate::dielectric::Dielectric;

/// A material of chapter 03 (emissive, Lambertian, mirror) or glass.
#[derive(Debug, Clone, Copy, PartialEq)]
pub enum GlassMaterial {
    /// Emissive, Lambertian or mirror.
    Whitted(WhittedMaterial),
    /// A dielectric.
    Dielectric(Dielectric),
}

/// As [`Material`] asks it. Glass emits nothing and light samples cannot reach it (a perfect
/// specular surface has no BRDF to evaluate); where a path goes after it is the integrator's
/// choice between its two rays ([`crate::integrator`]), so `scatter` has none to give.
impl Material for GlassMaterial {
    fn emitted(&self, hit: &Hit, wo: Vec3) -> Vec3 {
        match self {
            Self::Whitted(m) => m.emitted(hit, wo),
            Self::Dielectric(_) => Vec3::ZERO,
        }
    }

    fn gathers_light(&self) -> bool {
        match self {
            Self::Whitted(m) => m.gathers_light(),
            Self::Dielectric(_) => false,
        }
    }

    fn brdf(&self, hit: &Hit, wo: Vec3, wi: Vec3) -> Vec3 {
        match self {
            Self::Whitted(m) => m.brdf(hit, wo, wi),
            Self::Dielectric(_) => Vec3::ZERO,
        }
    }

    fn scatter(&self, hit: &Hit, wo: Vec3, rng: &mut StreamRng) -> Option<Scatter> {
        match self {
            Self::Whitted(m) => m.scatter(hit, wo, rng),
            Self::Dielectric(_) => None,
        }
    }
}

impl From<WhittedMaterial> for GlassMaterial {
    fn from(material: WhittedMaterial) -> Self {
        Self::Whitted(material)
    }
}

impl From<Dielectric> for GlassMaterial {
    fn from(material: Dielectric) -> Self {
        Self::Dielectric(material)
    }
}

//! The materials of the Whitted integrator in one enum, dispatched by `match`.

use glam::Vec3;

use super::{Emissive, Lambertian, Material, Mirror, Scatter};
use crate::geometry::Hit;
use crate::rng::StreamRng;

/// Any of the materials this module defines.
///
/// A scene keeps them in a `Vec<WhittedMaterial>`; a scene without mirrors never takes the
/// mirror's arm of a `match`, so it pays nothing for it.
#[derive(Debug, Clone, Copy, PartialEq)]
pub enum WhittedMaterial {
    /// A two-sided emitter.
    Emissive(Emissive),
    /// An ideal diffuse reflector.
    Lambertian(Lambertian),
    /// A perfect mirror.
    Mirror(Mirror),
}

impl Material for WhittedMaterial {
    #[inline]
    fn emitted(&self, hit: &Hit, wo: Vec3) -> Vec3 {
        match self {
            Self::Emissive(m) => m.emitted(hit, wo),
            Self::Lambertian(m) => m.emitted(hit, wo),
            Self::Mirror(m) => m.emitted(hit, wo),
        }
    }

    #[inline]
    fn gathers_light(&self) -> bool {
        matches!(self, Self::Lambertian(_))
    }

    #[inline]
    fn brdf(&self, hit: &Hit, wo: Vec3, wi: Vec3) -> Vec3 {
        match self {
            Self::Emissive(m) => m.brdf(hit, wo, wi),
            Self::Lambertian(m) => m.brdf(hit, wo, wi),
            Self::Mirror(m) => m.brdf(hit, wo, wi),
        }
    }

    #[inline]
    fn scatter(&self, hit: &Hit, wo: Vec3, rng: &mut StreamRng) -> Option<Scatter> {
        match self {
            Self::Emissive(m) => m.scatter(hit, wo, rng),
            Self::Lambertian(m) => m.scatter(hit, wo, rng),
            Self::Mirror(m) => m.scatter(hit, wo, rng),
        }
    }
}

impl From<Emissive> for WhittedMaterial {
    fn from(material: Emissive) -> Self {
        Self::Emissive(material)
    }
}

impl From<Lambertian> for WhittedMaterial {
    fn from(material: Lambertian) -> Self {
        Self::Lambertian(material)
    }
}

impl From<Mirror> for WhittedMaterial {
    fn from(material: Mirror) -> Self {
        Self::Mirror(material)
    }
}

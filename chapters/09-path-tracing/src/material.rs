//! The materials of a path-traced scene: chapter 07's, and each area light's surface, which knows
//! which light it is, so that a path's ray that finds it can be weighed against that light's
//! samples.

use ch06_refraction::choice::RayChoice;
use ch06_refraction::material::GlassMaterial;
use ch06_refraction::surface::{Onward, PathMaterial, Surface};
use ch07_fuzzy::material::{Fuzzy, FuzzyMaterial};
use drt_common::geometry::Hit;
use drt_common::material::{Material, Scatter, WhittedMaterial};
use drt_common::rng::StreamRng;
use drt_common::sampler::SampleStream;
use glam::Vec3;

use crate::light_surface::LightSurface;
use crate::lobes::{
    diffuse_density, glossy_density, glossy_reflectance, sample_diffuse, sample_glossy,
};
use crate::scattering::{Lobe, LobeSample, Scattering};

/// A material of chapter 07 (chapter 03's, glass or a fuzzy one), or an area light's surface.
#[derive(Debug, Clone, Copy, PartialEq)]
pub enum TracedMaterial {
    /// Any of chapter 07's.
    Surface(FuzzyMaterial),
    /// An area light's surface.
    Light(LightSurface),
}

/// As chapter 08's materials: a scene that is not path traced renders as there.
impl Material for TracedMaterial {
    fn emitted(&self, hit: &Hit, wo: Vec3) -> Vec3 {
        match self {
            Self::Surface(m) => m.emitted(hit, wo),
            Self::Light(m) => m.emitter.emitted(hit, wo),
        }
    }

    fn gathers_light(&self) -> bool {
        match self {
            Self::Surface(m) => m.gathers_light(),
            Self::Light(m) => m.emitter.gathers_light(),
        }
    }

    fn brdf(&self, hit: &Hit, wo: Vec3, wi: Vec3) -> Vec3 {
        match self {
            Self::Surface(m) => m.brdf(hit, wo, wi),
            Self::Light(m) => m.emitter.brdf(hit, wo, wi),
        }
    }

    fn scatter(&self, hit: &Hit, wo: Vec3, rng: &mut StreamRng) -> Option<Scatter> {
        match self {
            Self::Surface(m) => m.scatter(hit, wo, rng),
            Self::Light(m) => m.emitter.scatter(hit, wo, rng),
        }
    }
}

/// As chapter 08's materials: a light's surface is shaded, and the path ends there.
impl PathMaterial for TracedMaterial {
    fn sends_paths_on(&self) -> bool {
        match self {
            Self::Surface(m) => m.sends_paths_on(),
            Self::Light(_) => false,
        }
    }

    fn follow(
        &self,
        hit: &Hit,
        direction: Vec3,
        choice: RayChoice,
        samples: &mut SampleStream<'_>,
    ) -> Surface<Option<Onward>> {
        match self {
            Self::Surface(m) => m.follow(hit, direction, choice, samples),
            Self::Light(_) => Surface::Shaded,
        }
    }

    fn branches(
        &self,
        hit: &Hit,
        direction: Vec3,
        samples: &mut SampleStream<'_>,
    ) -> Surface<[Option<Onward>; 2]> {
        match self {
            Self::Surface(m) => m.branches(hit, direction, samples),
            Self::Light(_) => Surface::Shaded,
        }
    }
}

impl Fuzzy for TracedMaterial {
    fn is_fuzzy(&self) -> bool {
        matches!(self, Self::Surface(m) if m.is_fuzzy())
    }
}

/// Every material by its own lobe: the Lambertian and the GGX metal smooth, the mirror, glass
/// and the blur disc's surfaces singular, the emitters absorbing.
impl Scattering for TracedMaterial {
    fn lobe(&self) -> Lobe {
        match self {
            Self::Surface(FuzzyMaterial::Smooth(GlassMaterial::Whitted(m))) => match m {
                WhittedMaterial::Lambertian(_) => Lobe::Smooth,
                WhittedMaterial::Mirror(_) => Lobe::Singular,
                WhittedMaterial::Emissive(_) => Lobe::Absorbing,
            },
            Self::Surface(FuzzyMaterial::RoughMetal(_)) => Lobe::Smooth,
            Self::Surface(_) => Lobe::Singular,
            Self::Light(_) => Lobe::Absorbing,
        }
    }

    fn light(&self) -> Option<usize> {
        match self {
            Self::Light(surface) => Some(surface.light),
            Self::Surface(_) => None,
        }
    }

    fn reflectance(&self, hit: &Hit, wo: Vec3, wi: Vec3) -> Vec3 {
        match self {
            Self::Surface(FuzzyMaterial::RoughMetal(metal)) => {
                glossy_reflectance(metal, hit, wo, wi)
            }
            // Chapter 03's BRDF, so that a light sample weighs exactly as chapter 08's.
            _ => self.brdf(hit, wo, wi),
        }
    }

    fn lobe_density(&self, hit: &Hit, wo: Vec3, wi: Vec3) -> f32 {
        match self {
            Self::Surface(FuzzyMaterial::RoughMetal(metal)) => glossy_density(metal, hit, wo, wi),
            _ if self.lobe() == Lobe::Smooth => diffuse_density(hit, wi),
            _ => 0.0,
        }
    }

    fn sample_lobe(
        &self,
        hit: &Hit,
        wo: Vec3,
        samples: &mut SampleStream<'_>,
    ) -> Option<LobeSample> {
        match self {
            Self::Surface(FuzzyMaterial::RoughMetal(metal)) => {
                sample_glossy(metal, hit, wo, samples.next_2d())
            }
            Self::Surface(FuzzyMaterial::Smooth(GlassMaterial::Whitted(
                WhittedMaterial::Lambertian(lambertian),
            ))) => sample_diffuse(hit, lambertian.albedo(), samples.next_2d()),
            _ => None,
        }
    }

    fn follow_singular(
        &self,
        hit: &Hit,
        direction: Vec3,
        choice: RayChoice,
        samples: &mut SampleStream<'_>,
    ) -> Option<Onward> {
        match self.follow(hit, direction, choice, samples) {
            Surface::Onward(onward) => onward,
            // Chapter 03's mirror, which chapter 06 shades and sends on by its `scatter`.
            Surface::Shaded => self
                .scatter(&hit.oriented_towards(-direction), -direction, samples.rng())
                .map(|scatter| (scatter.direction, scatter.weight)),
        }
    }
}

impl From<FuzzyMaterial> for TracedMaterial {
    fn from(material: FuzzyMaterial) -> Self {
        Self::Surface(material)
    }
}

impl From<GlassMaterial> for TracedMaterial {
    fn from(material: GlassMaterial) -> Self {
        Self::Surface(material.into())
    }
}

impl From<WhittedMaterial> for TracedMaterial {
    fn from(material: WhittedMaterial) -> Self {
        Self::Surface(material.into())
    }
}

impl From<LightSurface> for TracedMaterial {
    fn from(material: LightSurface) -> Self {
        Self::Light(material)
    }
}

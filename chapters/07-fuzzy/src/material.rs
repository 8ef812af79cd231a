//! The materials of a scene with fuzzy surfaces: chapter 06's, and the three that blur.

use ch06_refraction::choice::RayChoice;
use ch06_refraction::material::GlassMaterial;
use ch06_refraction::surface::{Onward, PathMaterial, Surface};
use drt_common::geometry::Hit;
use drt_common::material::WhittedMaterial;
use drt_common::material::{Material, Scatter};
use drt_common::rng::StreamRng;
use drt_common::sampler::SampleStream;
use glam::Vec3;

use crate::fuzzy_glass::FuzzyGlass;
use crate::fuzzy_mirror::FuzzyMirror;
use crate::rough_metal::RoughMetal;

/// A material of chapter 06 (chapter 03's, or smooth glass), or a fuzzy one.
#[derive(Debug, Clone, Copy, PartialEq)]
pub enum FuzzyMaterial {
    /// Emissive, Lambertian, mirror or glass.
    Smooth(GlassMaterial),
    /// A mirror blurred by the lecture's disc.
    FuzzyMirror(FuzzyMirror),
    /// Glass blurred by the lecture's disc: frosted glass.
    FuzzyGlass(FuzzyGlass),
    /// A GGX rough metal.
    RoughMetal(RoughMetal),
}

/// As [`Material`] asks it. The fuzzy surfaces emit nothing and light samples cannot reach them
/// (the lecture's model has no BRDF to evaluate, only a way to send the ray on), so they are
/// traced as glass is, through [`PathMaterial`].
impl Material for FuzzyMaterial {
    fn emitted(&self, hit: &Hit, wo: Vec3) -> Vec3 {
        match self {
            Self::Smooth(m) => m.emitted(hit, wo),
            _ => Vec3::ZERO,
        }
    }

    fn gathers_light(&self) -> bool {
        match self {
            Self::Smooth(m) => m.gathers_light(),
            _ => false,
        }
    }

    fn brdf(&self, hit: &Hit, wo: Vec3, wi: Vec3) -> Vec3 {
        match self {
            Self::Smooth(m) => m.brdf(hit, wo, wi),
            _ => Vec3::ZERO,
        }
    }

    fn scatter(&self, hit: &Hit, wo: Vec3, rng: &mut StreamRng) -> Option<Scatter> {
        match self {
            Self::Smooth(m) => m.scatter(hit, wo, rng),
            _ => None,
        }
    }
}

impl PathMaterial for FuzzyMaterial {
    fn sends_paths_on(&self) -> bool {
        match self {
            Self::Smooth(m) => m.sends_paths_on(),
            _ => true,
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
            Self::Smooth(m) => m.follow(hit, direction, choice, samples),
            Self::FuzzyMirror(m) => Surface::Onward(m.follow(hit, direction, samples)),
            Self::FuzzyGlass(m) => Surface::Onward(m.follow(hit, direction, choice, samples)),
            Self::RoughMetal(m) => Surface::Onward(m.follow(hit, direction, samples)),
        }
    }

    fn branches(
        &self,
        hit: &Hit,
        direction: Vec3,
        samples: &mut SampleStream<'_>,
    ) -> Surface<[Option<Onward>; 2]> {
        match self {
            Self::Smooth(m) => m.branches(hit, direction, samples),
            Self::FuzzyMirror(m) => Surface::Onward([m.follow(hit, direction, samples), None]),
            Self::FuzzyGlass(m) => Surface::Onward(m.branches(hit, direction, samples)),
            Self::RoughMetal(m) => Surface::Onward([m.follow(hit, direction, samples), None]),
        }
    }
}

impl FuzzyMaterial {
    /// Whether the surface blurs (anything but chapter 06's materials).
    #[must_use]
    pub fn is_fuzzy(&self) -> bool {
        !matches!(self, Self::Smooth(_))
    }
}

/// A material set among which some surfaces are fuzzy: where a camera ray may split.
pub trait Fuzzy {
    /// Whether the surface blurs.
    fn is_fuzzy(&self) -> bool;
}

impl Fuzzy for FuzzyMaterial {
    fn is_fuzzy(&self) -> bool {
        FuzzyMaterial::is_fuzzy(self)
    }
}

impl From<GlassMaterial> for FuzzyMaterial {
    fn from(material: GlassMaterial) -> Self {
        Self::Smooth(material)
    }
}

impl From<WhittedMaterial> for FuzzyMaterial {
    fn from(material: WhittedMaterial) -> Self {
        Self::Smooth(material.into())
    }
}

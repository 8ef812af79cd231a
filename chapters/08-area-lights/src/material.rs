//! The materials of a scene with area lights: chapter 07's, and the lights' own surfaces.

use ch06_refraction::choice::RayChoice;
use ch06_refraction::material::GlassMaterial;
use ch06_refraction::surface::{Onward, PathMaterial, Surface};
use ch07_fuzzy::material::{Fuzzy, FuzzyMaterial};
use drt_common::geometry::Hit;
use drt_common::material::{Material, Scatter, WhittedMaterial};
use drt_common::rng::StreamRng;
use drt_common::sampler::SampleStream;
use glam::Vec3;

use crate::emitter::Emitter;

/// A material of chapter 07 (chapter 03's, glass or a fuzzy one), or an area light's surface.
#[derive(Debug, Clone, Copy, PartialEq)]
pub enum LitMaterial {
    /// Any of chapter 07's.
    Fuzzy(FuzzyMaterial),
    /// An area light's surface.
    Emitter(Emitter),
}

impl Material for LitMaterial {
    fn emitted(&self, hit: &Hit, wo: Vec3) -> Vec3 {
        match self {
            Self::Fuzzy(m) => m.emitted(hit, wo),
            Self::Emitter(m) => m.emitted(hit, wo),
        }
    }

    fn gathers_light(&self) -> bool {
        match self {
            Self::Fuzzy(m) => m.gathers_light(),
            Self::Emitter(m) => m.gathers_light(),
        }
    }

    fn brdf(&self, hit: &Hit, wo: Vec3, wi: Vec3) -> Vec3 {
        match self {
            Self::Fuzzy(m) => m.brdf(hit, wo, wi),
            Self::Emitter(m) => m.brdf(hit, wo, wi),
        }
    }

    fn scatter(&self, hit: &Hit, wo: Vec3, rng: &mut StreamRng) -> Option<Scatter> {
        match self {
            Self::Fuzzy(m) => m.scatter(hit, wo, rng),
            Self::Emitter(m) => m.scatter(hit, wo, rng),
        }
    }
}

/// An area light's surface is shaded: it emits, and the path ends there.
impl PathMaterial for LitMaterial {
    fn sends_paths_on(&self) -> bool {
        match self {
            Self::Fuzzy(m) => m.sends_paths_on(),
            Self::Emitter(_) => false,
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
            Self::Fuzzy(m) => m.follow(hit, direction, choice, samples),
            Self::Emitter(_) => Surface::Shaded,
        }
    }

    fn branches(
        &self,
        hit: &Hit,
        direction: Vec3,
        samples: &mut SampleStream<'_>,
    ) -> Surface<[Option<Onward>; 2]> {
        match self {
            Self::Fuzzy(m) => m.branches(hit, direction, samples),
            Self::Emitter(_) => Surface::Shaded,
        }
    }
}

impl Fuzzy for LitMaterial {
    fn is_fuzzy(&self) -> bool {
        matches!(self, Self::Fuzzy(m) if m.is_fuzzy())
    }
}

impl From<FuzzyMaterial> for LitMaterial {
    fn from(material: FuzzyMaterial) -> Self {
        Self::Fuzzy(material)
    }
}

impl From<GlassMaterial> for LitMaterial {
    fn from(material: GlassMaterial) -> Self {
        Self::Fuzzy(material.into())
    }
}

impl From<WhittedMaterial> for LitMaterial {
    fn from(material: WhittedMaterial) -> Self {
        Self::Fuzzy(material.into())
    }
}

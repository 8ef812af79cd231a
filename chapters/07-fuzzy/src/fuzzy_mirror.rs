//! The fuzzy mirror: chapter 03's mirror whose reflected ray is perturbed within the blur disc.

use drt_common::geometry::Hit;
use drt_common::material::{Mirror, reflect};
use drt_common::sampler::SampleStream;
use glam::Vec3;

use crate::fuzz::{Fuzz, WrongSide, perturb_on_side};

/// A mirror of reflectance `R` whose reflections are blurred by a disc of radius `g`.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct FuzzyMirror {
    /// The smooth mirror it blurs.
    pub mirror: Mirror,
    /// The blur disc.
    pub fuzz: Fuzz,
    /// What a perturbed ray below the surface does.
    pub wrong_side: WrongSide,
}

impl FuzzyMirror {
    // ANCHOR: follow
    /// The ray a path follows from `hit` for a ray arriving along the unit `direction`, with
    /// its weight `R`: the mirror direction about the shading normal, perturbed. `None` when the
    /// perturbed ray is ignored, or when, as at chapter 03's mirror, the direction lies below the
    /// geometric surface.
    pub fn follow(
        &self,
        hit: &Hit,
        direction: Vec3,
        samples: &mut SampleStream<'_>,
    ) -> Option<(Vec3, Vec3)> {
        let hit = hit.oriented_towards(-direction);
        let normal = hit.geometric_normal;
        let ideal = reflect(direction, hit.shading_normal).normalize_or_zero();
        perturb_on_side(ideal, normal, true, self.fuzz, self.wrong_side, samples)
            .filter(|d| d.dot(normal) > 0.0)
            .map(|d| (d, self.mirror.reflectance()))
    }
    // ANCHOR_END: follow
}

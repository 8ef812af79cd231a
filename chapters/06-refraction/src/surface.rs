//! What the glass integrator asks of a surface: is it shaded there, as chapter 03 shades it, or
//! does it only send the path on, as glass does?
//!
//! Glass gathers no light of its own: a path that meets it goes on along one of its two rays (or,
//! in the ray tree, along both). [`PathMaterial`] says which kind of surface a material is and
//! where its rays go, so the integrator's loop is written once for every material set that has
//! surfaces of both kinds: chapter 06's [`GlassMaterial`], and a later chapter's that adds more.

use drt_common::geometry::Hit;
use drt_common::material::Material;
use drt_common::sampler::SampleStream;
use glam::Vec3;

use crate::choice::RayChoice;
use crate::material::GlassMaterial;

/// A ray leaving a surface: its unit direction and the factor its radiance carries.
pub type Onward = (Vec3, Vec3);

/// What a path does at a surface.
#[derive(Debug, Clone, Copy, PartialEq)]
pub enum Surface<T> {
    /// It is shaded: it emits, gathers light samples and scatters as [`Material`] says.
    Shaded,
    /// It only sends the path on, along the rays `T`.
    Onward(T),
}

/// A material among which some surfaces are shaded and others only send rays on.
pub trait PathMaterial: Material {
    /// Whether the surface only sends paths on, as glass does: a scene with none is traced by
    /// Whitted's integrator, and pays nothing for paths.
    fn sends_paths_on(&self) -> bool;

    /// For a ray arriving along the unit `direction` at `hit` (unoriented), the one ray a single
    /// path follows, its branch chosen by `choice` from `samples`; `Onward(None)` ends the path
    /// there.
    fn follow(
        &self,
        hit: &Hit,
        direction: Vec3,
        choice: RayChoice,
        samples: &mut SampleStream<'_>,
    ) -> Surface<Option<Onward>>;

    /// The same for the ray tree: every ray the surface sends on (at most two).
    fn branches(
        &self,
        hit: &Hit,
        direction: Vec3,
        samples: &mut SampleStream<'_>,
    ) -> Surface<[Option<Onward>; 2]>;
}

/// Glass sends on its reflected and refracted rays; chapter 03's materials are shaded.
impl PathMaterial for GlassMaterial {
    fn sends_paths_on(&self) -> bool {
        matches!(self, Self::Dielectric(_))
    }

    fn follow(
        &self,
        hit: &Hit,
        direction: Vec3,
        choice: RayChoice,
        samples: &mut SampleStream<'_>,
    ) -> Surface<Option<Onward>> {
        match self {
            Self::Whitted(_) => Surface::Shaded,
            Self::Dielectric(glass) => {
                let sampled = glass.sample(hit, direction, choice, samples.next_1d());
                Surface::Onward(sampled.map(|(d, weight)| (d, Vec3::splat(weight))))
            }
        }
    }

    fn branches(
        &self,
        hit: &Hit,
        direction: Vec3,
        _samples: &mut SampleStream<'_>,
    ) -> Surface<[Option<Onward>; 2]> {
        match self {
            Self::Whitted(_) => Surface::Shaded,
            Self::Dielectric(glass) => {
                let split = glass.split(hit, direction);
                Surface::Onward([
                    Some((split.reflected, Vec3::splat(split.reflectance))),
                    split
                        .refracted
                        .map(|t| (t, Vec3::splat(1.0 - split.reflectance))),
                ])
            }
        }
    }
}

//! What a path tracer asks of a surface: how the path goes on from it, drawn from the surface's
//! own lobe, and, for a lobe with a density, the value and density of any other direction (a
//! light sample's), which multiple importance sampling weighs.
//!
//! Three kinds of surface, by what their lobe allows:
//!
//! - **smooth** ([`Lobe::Smooth`]): a density in closed form — the Lambertian surface's cosine
//!   lobe, the GGX metal's visible normals. Light samples are drawn there, and the two
//!   strategies weighed against each other.
//! - **singular** ([`Lobe::Singular`]): no density to weigh — a delta lobe (the mirror, glass,
//!   whose ray is one of two), or one whose density has no closed form (the lecture's
//!   perturbation in a blur disc, whose direction is a sum of two random steps). The path
//!   follows the surface's own ray, as chapter 06 follows it, and no light sample is drawn: a
//!   light sample could never land in a delta lobe, and one that could not be weighed against
//!   the lobe would count its light twice.
//! - **absorbing** ([`Lobe::Absorbing`]): an emitter, which reflects nothing; the path ends.

use ch06_refraction::choice::RayChoice;
use ch06_refraction::surface::Onward;
use drt_common::geometry::Hit;
use drt_common::material::Material;
use drt_common::sampler::SampleStream;
use glam::Vec3;

/// What a surface's lobe allows a path tracer to do.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub enum Lobe {
    /// A density in closed form: sampled by the lobe and by the lights, the two weighed.
    Smooth,
    /// A delta lobe, or one whose density has no closed form: followed along its own ray.
    Singular,
    /// Nothing reflected: the path ends.
    Absorbing,
}

/// A direction drawn from a smooth lobe.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct LobeSample {
    /// The unit direction the path goes on in.
    pub direction: Vec3,
    /// `f·cos θ / p`: what the radiance from `direction` is multiplied by.
    pub weight: Vec3,
    /// `p`, the density per unit solid angle the direction was drawn with; positive.
    pub density: f32,
}

/// A surface as a path tracer sees it.
///
/// The methods of a smooth lobe receive the hit oriented toward the viewer and `wo`, the unit
/// direction back along the incoming ray, as [`Material`]'s do.
pub trait Scattering: Material {
    /// What the lobe allows.
    fn lobe(&self) -> Lobe;

    /// The light whose surface this is, by its index among the world's lights: what a path's
    /// ray that finds it must be weighed against. `None` for every other surface, an emitter
    /// that no light sample draws included.
    fn light(&self) -> Option<usize>;

    /// The BRDF `f(wo, wi)` of a smooth lobe, for `wi` on the viewer's side.
    fn reflectance(&self, hit: &Hit, wo: Vec3, wi: Vec3) -> Vec3;

    /// The density per unit solid angle with which [`Scattering::sample_lobe`] draws `wi`.
    fn lobe_density(&self, hit: &Hit, wo: Vec3, wi: Vec3) -> f32;

    /// A direction drawn from a smooth lobe with the sample's next dimension; `None` when the
    /// draw carries nothing (it leaves below the surface).
    fn sample_lobe(
        &self,
        hit: &Hit,
        wo: Vec3,
        samples: &mut SampleStream<'_>,
    ) -> Option<LobeSample>;

    /// The ray a path follows from a singular surface, for a ray arriving along the unit
    /// `direction` at `hit` (unoriented), chosen at glass by `choice`, as chapter 06's
    /// [`PathMaterial::follow`](ch06_refraction::surface::PathMaterial::follow) draws it;
    /// `None` ends the path.
    fn follow_singular(
        &self,
        hit: &Hit,
        direction: Vec3,
        choice: RayChoice,
        samples: &mut SampleStream<'_>,
    ) -> Option<Onward>;
}

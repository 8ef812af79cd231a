//! What a surface does with light, as the Whitted integrator asks it (Whitted 1980, "An Improved
//! Illumination Model for Shaded Display", CACM 23(6)): it may emit, it may reflect the light
//! that light samples bring (a BRDF), and it may send the ray on in one new direction (a mirror;
//! later, glass and fuzzy reflection).
//!
//! [`Material`] is the interface; [`WhittedMaterial`] is the enum of the three materials this
//! module defines, each in its own file. The integrator is generic over `M: Material` and keeps
//! its materials in a `Vec<M>`, so a hit is shaded through a `match`, never a vtable; a chapter
//! that adds a material wraps [`WhittedMaterial`] in an enum of its own.

mod emissive;
mod error;
mod lambertian;
mod mirror;
mod whitted;

pub use emissive::Emissive;
pub use error::MaterialError;
pub use lambertian::Lambertian;
pub use mirror::{Mirror, reflect};
pub use whitted::WhittedMaterial;

use glam::Vec3;

use crate::geometry::Hit;
use crate::rng::StreamRng;

/// Where a path goes on after a surface, and what it carries back.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct Scatter {
    /// The new direction, of unit length, leaving the surface.
    pub direction: Vec3,
    /// The factor the radiance from `direction` is multiplied by: `f·cos θ / pdf` of the
    /// sampled direction, which for a perfect mirror is its reflectance.
    pub weight: Vec3,
}

/// A surface's response to light.
///
/// Every method but [`emitted`](Self::emitted) receives the hit *oriented toward the viewer*
/// (both normals on the side of `wo`, see [`Hit::oriented_towards`]) and `wo`, the unit
/// direction from the surface back along the incoming ray. Results are finite and non-negative.
pub trait Material: Sync {
    /// The radiance `L_e` the surface emits toward `wo`, for the hit as the ray found it: its
    /// geometric normal the shape's own, so that an emitter that shines from one face only can
    /// tell which face `wo` sees.
    fn emitted(&self, hit: &Hit, wo: Vec3) -> Vec3;

    /// Whether light samples can reach the surface: whether its BRDF is anywhere non-zero. An
    /// integrator draws no light sample where it is not (an emitter, a perfect mirror), which a
    /// light that must be sampled (an area light) would otherwise draw and throw away.
    fn gathers_light(&self) -> bool;

    /// The BRDF `f_r(wi → wo)` for a light sample arriving from the unit direction `wi`, which
    /// the caller guarantees lies on the viewer's side of the surface.
    ///
    /// Zero for a material that light samples cannot reach (an emitter, a perfect mirror): the
    /// integrator then traces no shadow ray.
    fn brdf(&self, hit: &Hit, wo: Vec3, wi: Vec3) -> Vec3;

    /// The one direction the path continues in, if any, drawing random numbers from `rng` alone
    /// (a perfect mirror draws none). `None` ends the path at this surface.
    fn scatter(&self, hit: &Hit, wo: Vec3, rng: &mut StreamRng) -> Option<Scatter>;
}

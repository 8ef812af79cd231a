//! The Lambertian lobe: directions drawn with the cosine-weighted density `cos θ / π` about the
//! shading normal (chapter 02's Malley's method), so that `f·cos θ / p = ρ`, the albedo: a
//! diffuse bounce never raises or lowers the throughput by chance.

use ch02_sampling::shapes::{cosine_hemisphere_pdf, sample_cosine_hemisphere};
use drt_common::geometry::Hit;
use glam::{Vec2, Vec3};

use crate::scattering::LobeSample;

/// A direction of the cosine lobe about `hit`'s shading normal (the hit oriented toward the
/// viewer), for a surface of albedo `albedo`, from `u ∈ [0, 1)²`; `None` when it leaves at or
/// below the horizon or the geometric surface (a shading normal tilted from it).
#[must_use]
pub fn sample_diffuse(hit: &Hit, albedo: Vec3, u: Vec2) -> Option<LobeSample> {
    let local = sample_cosine_hemisphere(u);
    let normal = hit.shading_normal;
    let (s, t) = normal.any_orthonormal_pair();
    let direction = (local.x * s + local.y * t + local.z * normal).normalize_or_zero();
    let density = diffuse_density(hit, direction);
    (density > 0.0 && direction.dot(hit.geometric_normal) > 0.0).then_some(LobeSample {
        direction,
        weight: albedo,
        density,
    })
}

/// The density of [`sample_diffuse`] drawing the unit `wi`: `cos θ / π` about the shading
/// normal, 0 at and below its horizon.
#[must_use]
pub fn diffuse_density(hit: &Hit, wi: Vec3) -> f32 {
    cosine_hemisphere_pdf(wi.dot(hit.shading_normal))
}

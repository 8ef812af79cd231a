//! The GGX metal's lobe (chapter 07's microfacets), with the density that chapter 07's traced
//! rays did not need: a reflection about a visible normal `h` drawn with density
//! `G1(wo)·max(0, wo·h)·D(h)/cos θ_o` per unit solid angle of `h`, and `dω_i = 4|wo·h|·dω_h`
//! for the reflected direction, so that `p(wi) = G1(wo)·D(h) / (4 cos θ_o)`. The BRDF times the
//! cosine is `R·D(h)·G2(wo, wi) / (4 cos θ_o)`; their ratio is chapter 07's weight `R·G2/G1`.

use ch07_fuzzy::microfacet::sample_reflection_about;
use ch07_fuzzy::rough_metal::RoughMetal;
use drt_common::geometry::Hit;
use glam::{Vec2, Vec3};

use crate::scattering::LobeSample;

/// `wo` and `wi` in the frame of `hit`'s shading normal, as chapter 07 builds it.
fn local(hit: &Hit, wo: Vec3, wi: Vec3) -> (Vec3, Vec3) {
    let normal = hit.shading_normal;
    let (s, t) = normal.any_orthonormal_pair();
    let to_local = |w: Vec3| Vec3::new(w.dot(s), w.dot(t), w.dot(normal));
    (to_local(wo), to_local(wi))
}

/// A reflection of the GGX metal `metal` at `hit` (oriented toward the viewer), from
/// `u ∈ [0, 1)²`; `None` when it leaves at or below the shading or the geometric surface.
#[must_use]
pub fn sample_glossy(metal: &RoughMetal, hit: &Hit, wo: Vec3, u: Vec2) -> Option<LobeSample> {
    let (direction, weight) = sample_reflection_about(&metal.ggx, hit.shading_normal, wo, u)?;
    let density = glossy_density(metal, hit, wo, direction);
    (density > 0.0 && direction.dot(hit.geometric_normal) > 0.0).then(|| LobeSample {
        direction,
        weight: weight * metal.mirror.reflectance(),
        density,
    })
}

/// The density of [`sample_glossy`] drawing the unit `wi`: `G1(wo)·D(h) / (4 cos θ_o)`, 0 when
/// either direction is at or below the shading surface.
#[must_use]
pub fn glossy_density(metal: &RoughMetal, hit: &Hit, wo: Vec3, wi: Vec3) -> f32 {
    let (wo, wi) = local(hit, wo, wi);
    if !(wo.z > 0.0 && wi.z > 0.0) {
        return 0.0;
    }
    let h = (wo + wi).normalize();
    let density = metal.ggx.masking(wo) * metal.ggx.distribution(h) / (4.0 * wo.z);
    if density.is_finite() { density } else { 0.0 }
}

/// The BRDF `f(wo, wi) = R·D(h)·G2(wo, wi) / (4 cos θ_o cos θ_i)` of the metal, 0 when either
/// direction is at or below the shading surface.
#[must_use]
pub fn glossy_reflectance(metal: &RoughMetal, hit: &Hit, wo: Vec3, wi: Vec3) -> Vec3 {
    let (wo, wi) = local(hit, wo, wi);
    if !(wo.z > 0.0 && wi.z > 0.0) {
        return Vec3::ZERO;
    }
    let value = metal.ggx.reflected_cosine(wo, wi) / wi.z;
    if value.is_finite() {
        value * metal.mirror.reflectance()
    } else {
        Vec3::ZERO
    }
}

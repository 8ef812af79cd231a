//! A sphere's light drawn over the cone of directions it fills as seen from the shading point,
//! rather than over its area.
//!
//! From a point `x` at distance `d > r` from the centre of a sphere of radius `r`, the sphere
//! fills a cone of half-angle `α`, `sin α = r/d`. Directions uniform in the cone have the density
//! `1 / (2π(1 − cos α))` per unit solid angle and all hit the sphere's near side, where area
//! sampling wastes half of its points on the far side and weights the rim heavily (Shirley, Wang
//! and Zimmerman, "Monte Carlo Techniques for Direct Lighting Calculations", 1996; pbrt-v4
//! §6.2.4).

use std::f32::consts::TAU;

use glam::{Vec2, Vec3};

/// A direction of the cone and where it meets the sphere.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct ConeSample {
    /// The point on the sphere's near side.
    pub point: Vec3,
    /// The sphere's outward unit normal there.
    pub normal: Vec3,
    /// The density per unit solid angle at `x`.
    pub density: f32,
}

// ANCHOR: cone
/// The direction of the cone that a sphere of `radius` fills from `distance > radius` to its
/// centre, for `u ∈ [0, 1)²`, uniform in the cone's solid angle: its `(cos θ, φ)` about the
/// axis toward the centre, and its density per unit solid angle.
#[must_use]
pub fn cone_direction(distance: f32, radius: f32, u: Vec2) -> (f32, f32, f32) {
    // SOLUTION: uniform directions in the cone a sphere fills: cos θ uniform between cos α and 1
    // sin α = r/d; the cone's solid angle is 2π(1 − cos α), the density its reciprocal; φ = 2π·ξ1.
    // Far away 1 − cos α cancels in f32: the tests check the density from d = 1.001r to 1000r.
    // DETAIL: sin α = r/d. cos θ = 1 − u.y·(1 − cos α) is uniform in the cone's solid angle
    // 2π(1 − cos α), φ = 2π·u.x, and the density is 1/(2π(1 − cos α)). Compute 1 − cos α as
    // r²/(d²(1 + cos α)): 1 − √(1 − r²/d²) cancels far from the sphere.
    let (r2, d2) = (radius * radius, distance * distance);
    let cos_alpha = (d2 - r2).max(0.0).sqrt() / distance;
    let one_minus_cos_alpha = r2 / (d2 * (1.0 + cos_alpha));
    let cos_theta = 1.0 - u.y * one_minus_cos_alpha;
    (cos_theta, TAU * u.x, 1.0 / (TAU * one_minus_cos_alpha))
    // END SOLUTION
}
// ANCHOR_END: cone

/// A direction uniform in the cone that the sphere of `centre` and `radius` fills from `x`, for
/// `u ∈ [0, 1)²`, and the point where it meets the sphere; `None` when `x` is on or inside the
/// sphere (no cone: the caller samples the area instead).
#[must_use]
pub fn sample_sphere_cone(centre: Vec3, radius: f32, x: Vec3, u: Vec2) -> Option<ConeSample> {
    let to_centre = centre - x;
    let d2 = to_centre.length_squared();
    let r2 = radius * radius;
    if d2 <= r2 {
        return None;
    }
    let d = d2.sqrt();
    let axis = to_centre / d;
    let (cos_theta, phi, density) = cone_direction(d, radius, u);
    let sin_theta = (1.0 - cos_theta * cos_theta).max(0.0).sqrt();
    let (s, t) = axis.any_orthonormal_pair();
    let w = (sin_theta * phi.cos()) * s + (sin_theta * phi.sin()) * t + cos_theta * axis;
    // The near root of |x + t·w − c|² = r².
    let distance = d * cos_theta - (r2 - d2 * sin_theta * sin_theta).max(0.0).sqrt();
    let point = x + distance * w;
    let normal = ((point - centre) / radius).normalize_or_zero();
    (density.is_finite() && normal != Vec3::ZERO).then_some(ConeSample {
        point,
        normal,
        density,
    })
}

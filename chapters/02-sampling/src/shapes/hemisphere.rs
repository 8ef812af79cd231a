//! Directions uniformly distributed over the upper unit hemisphere `z ≥ 0`.

use std::f32::consts::PI;

use glam::{Vec2, Vec3};

use super::{direction_at, turns_of};

// ANCHOR: hemisphere
/// A direction uniformly distributed over the hemisphere `z ≥ 0`, from `u ∈ [0, 1)²`: height
/// `z = ξ2`, angle `φ = 2π·ξ1` (pbrt-v4's `SampleUniformHemisphere`, with the lecture's roles of
/// ξ1 and ξ2).
#[must_use]
pub fn sample_uniform_hemisphere(u: Vec2) -> Vec3 {
    // SOLUTION: uniform on the upper hemisphere: a uniform height and angle (hat-box theorem)
    // z = ξ2 ∈ [0, 1) and φ = 2π·ξ1, on the ring of radius √(1 − z²) at that height.
    // The tests sample ξ = 0 and next to 1 and want unit, finite directions with z ≥ 0.
    // DETAIL: the upper half of the sphere's map: z = ξ2 ∈ [0, 1) uniformly (hat-box theorem),
    // ring radius √(1 − z²) clamped at 0 under the root, angle 2π·ξ1 via `direction_at`.
    let z = u.y;
    let r = (1.0 - z * z).max(0.0).sqrt();
    (r * direction_at(u.x)).extend(z)
    // END SOLUTION
}

/// The density of [`sample_uniform_hemisphere`] with respect to solid angle: `1/(2π)` per
/// steradian on the upper hemisphere.
#[must_use]
pub fn uniform_hemisphere_pdf() -> f32 {
    1.0 / (2.0 * PI)
}
// ANCHOR_END: hemisphere

/// The `u` with `sample_uniform_hemisphere(u) = w`, for a unit `w` with `z ≥ 0`: `(φ/2π, z)`.
#[must_use]
pub fn invert_uniform_hemisphere_sample(w: Vec3) -> Vec2 {
    Vec2::new(turns_of(w.truncate()), w.z)
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn hemisphere_samples_are_unit_upper_and_round_trip() {
        let n = 16;
        for j in 0..n {
            for i in 0..n {
                let u = Vec2::new((i as f32 + 0.5) / n as f32, (j as f32 + 0.5) / n as f32);
                let w = sample_uniform_hemisphere(u);
                assert!(
                    (w.length() - 1.0).abs() < 1e-6 && w.z >= 0.0,
                    "{u} -> {w}: expected length 1 ± 1e-6 and z ≥ 0, got length {}",
                    w.length()
                );
                let back = invert_uniform_hemisphere_sample(w);
                assert!(
                    (back - u).abs().max_element() < 1e-5,
                    "{u} -> {w} -> {back}: expected the inverse to give back {u} ± 1e-5, off by {}",
                    (back - u).abs().max_element()
                );
            }
        }
    }
}

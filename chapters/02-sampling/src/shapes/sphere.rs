//! Directions uniformly distributed over the unit sphere.
//!
//! Archimedes' hat-box theorem: the area of a sphere's zone between two heights is proportional
//! to their difference, so a uniform height `z` and a uniform angle give uniform directions.

use std::f32::consts::PI;

use glam::{Vec2, Vec3};

use super::{direction_at, turns_of};

// ANCHOR: sphere
/// A direction uniformly distributed over the unit sphere, from `u ∈ [0, 1)²`: height
/// `z = 1 − 2·ξ2`, angle `φ = 2π·ξ1` (pbrt-v4's `SampleUniformSphere`, with the lecture's roles
/// of ξ1 and ξ2).
#[must_use]
pub fn sample_uniform_sphere(u: Vec2) -> Vec3 {
    // SOLUTION: uniform on the sphere: a uniform height and angle (Archimedes' hat-box theorem)
    // z = 1 − 2ξ2 and φ = 2π·ξ1, on the ring of radius √(1 − z²) at height z.
    // At the poles 1 − z² may round below 0: the tests reach both poles and want no NaN.
    // DETAIL: z = 1 − 2ξ2 covers [−1, 1] uniformly; the ring at height z has radius
    // √(1 − z²) — clamp 1 − z² at 0 so that rounding never takes a root of a negative.
    let z = 1.0 - 2.0 * u.y;
    let r = (1.0 - z * z).max(0.0).sqrt();
    (r * direction_at(u.x)).extend(z)
    // END SOLUTION
}

/// The density of [`sample_uniform_sphere`] with respect to solid angle: `1/(4π)` per
/// steradian, everywhere on the sphere.
#[must_use]
pub fn uniform_sphere_pdf() -> f32 {
    1.0 / (4.0 * PI)
}
// ANCHOR_END: sphere

/// The `u` with `sample_uniform_sphere(u) = w`, for a unit `w`: `(φ/2π, (1 − z)/2)`.
#[must_use]
pub fn invert_uniform_sphere_sample(w: Vec3) -> Vec2 {
    Vec2::new(turns_of(w.truncate()), (1.0 - w.z) / 2.0)
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn sphere_samples_are_unit_and_round_trip() {
        let n = 16;
        for j in 0..n {
            for i in 0..n {
                let u = Vec2::new((i as f32 + 0.5) / n as f32, (j as f32 + 0.5) / n as f32);
                let w = sample_uniform_sphere(u);
                assert!(
                    (w.length() - 1.0).abs() < 1e-6,
                    "{u} -> {w}: expected length 1 ± 1e-6, got {}",
                    w.length()
                );
                let back = invert_uniform_sphere_sample(w);
                assert!(
                    (back - u).abs().max_element() < 1e-5,
                    "{u} -> {w} -> {back}: expected the inverse to give back {u} ± 1e-5, off by {}",
                    (back - u).abs().max_element()
                );
            }
        }
    }

    #[test]
    fn poles_are_reached_without_nan() {
        assert_eq!(
            sample_uniform_sphere(Vec2::ZERO),
            Vec3::Z,
            "sample at (0, 0): the north pole"
        );
        let south = sample_uniform_sphere(Vec2::new(0.0, super::super::ONE_MINUS_EPSILON));
        assert!(
            south.is_finite() && south.z < -0.999_999,
            "sample at (0, 1 − ε): expected the south pole, finite with z < −0.999999, got {south}"
        );
    }
}

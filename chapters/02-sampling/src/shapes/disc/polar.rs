//! The uniform polar disc map: radius `√ξ2`, angle `2π·ξ1`.

use std::f32::consts::FRAC_1_PI;

use glam::Vec2;

use crate::shapes::{direction_at, turns_of};

// ANCHOR: polar
/// A point uniformly distributed over the unit disc, at radius `r = √ξ2` and angle
/// `φ = 2π·ξ1`, from `u ∈ [0, 1)²` (pbrt-v4's `SampleUniformDiskPolar`, with the lecture's
/// roles of ξ1 and ξ2).
///
/// The fraction of the disc's area within radius `r` is `r²`; setting it to ξ2 and solving
/// gives the square root.
#[must_use]
pub fn sample_uniform_disk_polar(u: Vec2) -> Vec2 {
    // SOLUTION: uniform in area: choose the radius so that the enclosed area fraction r² is uniform
    // r = R·√ξ2, φ = 2π·ξ1; half the radius now holds a quarter of the samples, not half.
    // The tests check ξ2 = ¼ lands at radius ½, and that the inverse map gives back (ξ1, ξ2).
    // DETAIL: as the naive map, but the radius is the inverse of the enclosed-area fraction
    // r²: use u.y.sqrt() (ξ2 ≥ 0, so no NaN) times `direction_at(u.x)`.
    u.y.sqrt() * direction_at(u.x)
    // END SOLUTION
}

/// The density of the uniform disc samplers with respect to area: `1/π` at every point of the
/// unit disc.
#[must_use]
pub fn uniform_disk_pdf() -> f32 {
    FRAC_1_PI
}
// ANCHOR_END: polar

/// The `u` with `sample_uniform_disk_polar(u) = p`, for `p` in the unit disc: `(φ/2π, r²)`.
#[must_use]
pub fn invert_uniform_disk_polar_sample(p: Vec2) -> Vec2 {
    Vec2::new(turns_of(p), p.length_squared())
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn uniform_disk_polar_sample_round_trips() {
        let n = 16;
        for j in 0..n {
            for i in 0..n {
                let u = Vec2::new((i as f32 + 0.5) / n as f32, (j as f32 + 0.5) / n as f32);
                let back = invert_uniform_disk_polar_sample(sample_uniform_disk_polar(u));
                assert!(
                    (back - u).abs().max_element() < 1e-5,
                    "{u} -> {back}: expected the inverse to give back {u} ± 1e-5, off by {}",
                    (back - u).abs().max_element()
                );
            }
        }
    }

    #[test]
    fn half_the_radius_encloses_a_quarter_of_the_samples() {
        // ξ2 = 1/4 is the radius 1/2: the quarter of the area that the naive map fills with half.
        let p = sample_uniform_disk_polar(Vec2::new(0.0, 0.25));
        assert!(
            (p.length() - 0.5).abs() < 1e-7,
            "sample at ξ2 = 1/4: expected radius 0.5 ± 1e-7, got {p} (radius {})",
            p.length()
        );
    }
}

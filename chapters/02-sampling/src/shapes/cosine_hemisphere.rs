//! Cosine-weighted directions over the upper hemisphere by Malley's method: sample the unit
//! disc uniformly and project the point up onto the hemisphere.
//!
//! A uniform disc point has density `1/π` per unit of disc area, and the projection shrinks
//! solid angle onto disc area by `cos θ`, so the direction has density `cos θ / π` per steradian
//! (pbrt-v4, section A.5.3).

use std::f32::consts::FRAC_1_PI;

use glam::{Vec2, Vec3};

use super::{invert_uniform_disk_concentric_sample, sample_uniform_disk_concentric};

// ANCHOR: cosine
/// A direction on the hemisphere `z ≥ 0` with density `cos θ / π`, from `u ∈ [0, 1)²`
/// (pbrt-v4's `SampleCosineHemisphere`): the concentric disc point lifted to
/// `z = √(1 − x² − y²)`.
#[must_use]
pub fn sample_cosine_hemisphere(u: Vec2) -> Vec3 {
    // SOLUTION: Malley's method: a uniform disc point lifted straight up onto the hemisphere
    // The concentric disc point (x, y) with z = √(1 − x² − y²) has the density cos θ/π.
    // A point rounded past the rim must give the horizon, not NaN: the tests sample ξ1 next to 1.
    // DETAIL: Malley's method: d = sample_uniform_disk_concentric(u), then lift it with
    // z = √(1 − |d|²), clamping 1 − |d|² at 0 so that a point rounded past the rim gives the
    // horizon, not NaN.
    let d = sample_uniform_disk_concentric(u);
    d.extend((1.0 - d.length_squared()).max(0.0).sqrt())
    // END SOLUTION
}

/// The density of [`sample_cosine_hemisphere`] with respect to solid angle at a direction with
/// `cos θ = cos_theta`: `cos θ / π`, and exactly 0 at and below the horizon (`cos θ ≤ 0`, or
/// NaN), so that callers can test for zero before they divide by it.
#[must_use]
pub fn cosine_hemisphere_pdf(cos_theta: f32) -> f32 {
    // SOLUTION: the cosine-weighted density cos θ/π per steradian, exactly 0 from the horizon down
    // Callers test the density for 0 before they divide: cos θ = 0, −0, negative or NaN all give 0.
    // The tests check each of those, and that the density integrates to 1 over the hemisphere.
    // DETAIL: cos θ / π above the horizon; guard the horizon and below (and NaN) with 0 —
    // `f32::max` returns its other argument when one is NaN.
    cos_theta.max(0.0) * FRAC_1_PI
    // END SOLUTION
}
// ANCHOR_END: cosine

/// The `u` with `sample_cosine_hemisphere(u) = w`, for a unit `w` with `z ≥ 0`: the concentric
/// inverse of its projection `(x, y)`.
#[must_use]
pub fn invert_cosine_hemisphere_sample(w: Vec3) -> Vec2 {
    invert_uniform_disk_concentric_sample(w.truncate())
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn cosine_pdf_vanishes_at_and_below_the_horizon() {
        assert_eq!(cosine_hemisphere_pdf(0.0), 0.0, "pdf at cos θ = 0");
        assert_eq!(cosine_hemisphere_pdf(-0.0), 0.0, "pdf at cos θ = −0");
        assert_eq!(cosine_hemisphere_pdf(-0.5), 0.0, "pdf at cos θ = −0.5");
        assert_eq!(cosine_hemisphere_pdf(f32::NAN), 0.0, "pdf at cos θ = NaN");
        assert_eq!(
            cosine_hemisphere_pdf(1.0),
            FRAC_1_PI,
            "pdf at cos θ = 1: 1/π"
        );
    }

    #[test]
    fn cosine_samples_are_unit_upper_and_round_trip() {
        let n = 16;
        for j in 0..n {
            for i in 0..n {
                let u = Vec2::new((i as f32 + 0.5) / n as f32, (j as f32 + 0.5) / n as f32);
                let w = sample_cosine_hemisphere(u);
                assert!(
                    (w.length() - 1.0).abs() < 1e-6 && w.z >= 0.0,
                    "{u} -> {w}: expected length 1 ± 1e-6 and z ≥ 0, got length {}",
                    w.length()
                );
                let back = invert_cosine_hemisphere_sample(w);
                assert!(
                    (back - u).abs().max_element() < 1e-5,
                    "{u} -> {w} -> {back}: expected the inverse to give back {u} ± 1e-5, off by {}",
                    (back - u).abs().max_element()
                );
            }
        }
    }

    #[test]
    fn horizon_sample_is_finite_with_zero_pdf() {
        // The rim of the concentric square lifts to the horizon.
        let w = sample_cosine_hemisphere(Vec2::new(super::super::ONE_MINUS_EPSILON, 0.5));
        assert!(
            w.is_finite() && w.z >= 0.0 && w.z < 1e-3,
            "sample at the rim: expected a finite direction with 0 ≤ z < 1e-3, got {w}"
        );
        assert!(
            cosine_hemisphere_pdf(w.z).is_finite(),
            "pdf at the rim sample {w}: expected a finite value, got {}",
            cosine_hemisphere_pdf(w.z)
        );
        assert_eq!(cosine_hemisphere_pdf(Vec3::X.z), 0.0, "pdf on the horizon");
    }
}

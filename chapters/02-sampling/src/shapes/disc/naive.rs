//! The naive disc map: radius `ξ2`, angle `2π·ξ1`, as the lecture first writes it.

use std::f32::consts::PI;

use glam::Vec2;

use crate::shapes::{direction_at, turns_of};

// ANCHOR: naive
/// A point of the unit disc at radius `r = ξ2` and angle `φ = 2π·ξ1`, from `u ∈ [0, 1)²`.
///
/// Not uniform in area: half the samples fall inside `r < 1/2`, a quarter of the area. Its own
/// density is [`naive_disk_pdf`].
#[must_use]
pub fn sample_disk_naive(u: Vec2) -> Vec2 {
    // SOLUTION: the lecture's first disc map: radius ξ2, angle 2π·ξ1, not uniform in area
    // p = ξ2·(cos 2πξ1, sin 2πξ1) on the unit disc; half the samples fall within r < ½.
    // The tests invert it back to (ξ1, ξ2), so keep the lecture's roles of ξ1 and ξ2.
    // DETAIL: the lecture's polar_to_cartesian(R·v, 2π·u) with R = 1: scale the unit vector
    // at angle 2π·ξ1 (`direction_at(u.x)`) by the radius ξ2.
    u.y * direction_at(u.x)
    // END SOLUTION
}

/// The density of [`sample_disk_naive`] with respect to area at distance `r ≥ 0` from the
/// centre: `1/(2π·r)` for `0 < r ≤ 1`, infinite at `r = 0` (the samples pile up there, but the
/// density still integrates to 1), zero outside the disc.
///
/// It is uniform in `(r, φ)`: `p(r, φ) = pdf · r = 1/(2π)`; the missing Jacobian `r` is the
/// whole difference from a uniform sampler.
#[must_use]
pub fn naive_disk_pdf(r: f32) -> f32 {
    // SOLUTION: the naive map's density per unit area: uniform in (r, φ), divided by the Jacobian r
    // dA = r dr dφ turns the (r, φ) density 1/(2π) into 1/(2π·r) inside the disc, and 0 outside.
    // The tests want +∞ at r = 0 (never NaN), 0 past the rim, and a total of 1 over the disc.
    // DETAIL: the samples are uniform in (r, φ) with density 1/(2π); the area element is
    // dA = r dr dφ, so divide by r. Return 0 beyond r = 1, and let r = 0 give +∞, never NaN.
    if r > 1.0 { 0.0 } else { 1.0 / (2.0 * PI * r) }
    // END SOLUTION
}
// ANCHOR_END: naive

/// The `u` with `sample_disk_naive(u) = p`, for `p` in the unit disc: `(φ/2π, r)`.
#[must_use]
pub fn invert_disk_naive_sample(p: Vec2) -> Vec2 {
    Vec2::new(turns_of(p), p.length())
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn naive_pdf_is_infinite_at_the_centre_and_zero_outside() {
        assert_eq!(naive_disk_pdf(0.0), f32::INFINITY, "naive pdf at r = 0");
        assert_eq!(naive_disk_pdf(1.5), 0.0, "naive pdf at r = 1.5, outside");
        assert!(
            (naive_disk_pdf(0.5) - 1.0 / PI).abs() < 1e-7,
            "naive pdf at r = 0.5: expected 1/(2π · 0.5) = {} ± 1e-7, got {}",
            1.0 / PI,
            naive_disk_pdf(0.5)
        );
    }

    #[test]
    fn naive_disk_sample_round_trips() {
        let n = 16;
        for j in 0..n {
            for i in 0..n {
                let u = Vec2::new((i as f32 + 0.5) / n as f32, (j as f32 + 0.5) / n as f32);
                let back = invert_disk_naive_sample(sample_disk_naive(u));
                assert!(
                    (back - u).abs().max_element() < 1e-5,
                    "{u} -> {back}: expected the inverse to give back {u} ± 1e-5, off by {}",
                    (back - u).abs().max_element()
                );
            }
        }
    }
}

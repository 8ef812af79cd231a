//! Shirley & Chiu's concentric map from the square to the disc (1997, "A Low Distortion Map
//! Between Disk and Square", Journal of Graphics Tools 2(3)), as pbrt-v4 writes it.

use std::f32::consts::{FRAC_PI_2, FRAC_PI_4, PI};

use glam::Vec2;

// ANCHOR: concentric
/// A point uniformly distributed over the unit disc, from `u ∈ [0, 1)²`, by mapping the
/// concentric squares of `[−1, 1]²` onto concentric circles (pbrt-v4's
/// `SampleUniformDiskConcentric`).
///
/// The centre `u = (1/2, 1/2)` is handled first: there both offsets are zero and the angle
/// formulas would divide zero by zero.
#[must_use]
pub fn sample_uniform_disk_concentric(u: Vec2) -> Vec2 {
    // SOLUTION: Shirley–Chiu: map the concentric squares of [−1, 1]² onto concentric circles
    // After 2ξ − 1 the larger |coordinate| is the radius; the angle runs linearly along the edge.
    // The square's centre is 0/0 in the angle: the tests want exactly the origin there, and no NaN.
    // DETAIL: offset u to o = 2u − 1 ∈ [−1, 1)²; return the centre when o is exactly zero
    // (else 0/0 = NaN). In the wedges where |o.x| > |o.y| take r = o.x, θ = π/4 · o.y/o.x;
    // otherwise r = o.y, θ = π/2 − π/4 · o.x/o.y. The point is r·(cos θ, sin θ).
    let o = 2.0 * u - Vec2::ONE;
    if o == Vec2::ZERO {
        return Vec2::ZERO;
    }
    let (r, theta) = if o.x.abs() > o.y.abs() {
        (o.x, FRAC_PI_4 * (o.y / o.x))
    } else {
        (o.y, FRAC_PI_2 - FRAC_PI_4 * (o.x / o.y))
    };
    let (sin, cos) = theta.sin_cos();
    r * Vec2::new(cos, sin)
    // END SOLUTION
}
// ANCHOR_END: concentric

/// The `u` with `sample_uniform_disk_concentric(u) = p`, for `p` in the unit disc (pbrt-v4's
/// `InvertUniformDiskConcentricSample`): find the wedge from the angle, then undo its formula.
#[must_use]
pub fn invert_uniform_disk_concentric_sample(p: Vec2) -> Vec2 {
    // SOLUTION: the inverse concentric map: find the wedge from the angle, then undo its formula
    // Take θ in [−π/4, 7π/4) and the radius |p|: each quarter turn is one edge of the square.
    // The tests round-trip the forward map on a grid and send the centre back to (½, ½) exactly.
    // DETAIL: take θ = atan2(y, x) moved into [−π/4, 7π/4) and r = |p|. By the wedge
    // θ < π/4, < 3π/4, < 5π/4, else: o = (r, r·θ/(π/4)), (r·(π/2 − θ)/(π/4), r),
    // (−r, −r·(θ − π)/(π/4)), (−r·(3π/2 − θ)/(π/4), −r). Return (o + 1)/2.
    let mut theta = p.y.atan2(p.x);
    if theta < -FRAC_PI_4 {
        theta += 2.0 * PI;
    }
    let r = p.length();
    let o = if theta < FRAC_PI_4 {
        Vec2::new(r, r * theta / FRAC_PI_4)
    } else if theta < 3.0 * FRAC_PI_4 {
        Vec2::new(r * (FRAC_PI_2 - theta) / FRAC_PI_4, r)
    } else if theta < 5.0 * FRAC_PI_4 {
        Vec2::new(-r, -r * (theta - PI) / FRAC_PI_4)
    } else {
        Vec2::new(-r * (3.0 * FRAC_PI_2 - theta) / FRAC_PI_4, -r)
    };
    (o + Vec2::ONE) / 2.0
    // END SOLUTION
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn centre_of_the_square_maps_to_the_centre_without_nan() {
        assert_eq!(
            sample_uniform_disk_concentric(Vec2::splat(0.5)),
            Vec2::ZERO,
            "sample at the centre of the square"
        );
        assert_eq!(
            invert_uniform_disk_concentric_sample(Vec2::ZERO),
            Vec2::splat(0.5),
            "inverse at the centre of the disc"
        );
    }

    #[test]
    fn concentric_sample_round_trips() {
        let n = 16;
        for j in 0..n {
            for i in 0..n {
                let u = Vec2::new((i as f32 + 0.5) / n as f32, (j as f32 + 0.5) / n as f32);
                let p = sample_uniform_disk_concentric(u);
                let back = invert_uniform_disk_concentric_sample(p);
                assert!(
                    (back - u).abs().max_element() < 1e-5,
                    "{u} -> {p} -> {back}: expected the inverse to give back {u} ± 1e-5, off by {}",
                    (back - u).abs().max_element()
                );
            }
        }
    }

    #[test]
    fn square_rings_map_to_circles() {
        // Every point of the square ring max(|o.x|, |o.y|) = 1/2 lands on the circle r = 1/2.
        for k in 0..32 {
            let t = k as f32 / 32.0;
            for u in [
                Vec2::new(0.75, 0.25 + t / 2.0),
                Vec2::new(0.25 + t / 2.0, 0.75),
                Vec2::new(0.25, 0.25 + t / 2.0),
                Vec2::new(0.25 + t / 2.0, 0.25),
            ] {
                let p = sample_uniform_disk_concentric(u);
                assert!(
                    (p.length() - 0.5).abs() < 1e-6,
                    "{u} -> {p}: expected radius 0.5 ± 1e-6, got {}",
                    p.length()
                );
            }
        }
    }
}

//! Tests the instructor keeps: hand-outs leave this module out, and the grader runs it.

use std::f32::consts::PI;

use ch02_sampling::shapes::{Disc, naive_disk_pdf, sample_uniform_disk_concentric};
use glam::Vec2;

/// `naive_disk_pdf`. The plausible mistake: the rim left out, `if r >= 1.0 { 0.0 }` for
/// `if r > 1.0`, where the density is `1/(2π·r)` for `0 < r ≤ 1`. No visible check evaluates
/// it at `r = 1`, yet the sampler lands there: on a placed disc the largest ξ2 rounds to the rim
/// exactly (on the disc of radius 2 about (3, −1), the sample at (0, 1 − 2⁻²⁴) is (5, −1)), and
/// a density of 0 for a point that was drawn makes the estimate `f/pdf` infinite.
#[test]
fn the_naive_density_on_the_rim_is_one_over_two_pi() {
    let got = naive_disk_pdf(1.0);
    let want = 1.0 / (2.0 * PI);
    assert!(
        (got - want).abs() < 1e-7,
        "naive_disk_pdf(1), on the rim: expected 1/(2π) = {want} ± 1e-7, got {got}"
    );
    let disc = Disc::new(Vec2::new(3.0, -1.0), 2.0).expect("a disc");
    // Where the disc's own sample_naive((0, 1 − 2⁻²⁴)) lands: 3 + 2·(1 − 2⁻²⁴) rounds to 5.
    let rim = Vec2::new(5.0, -1.0);
    let got = disc.naive_pdf(rim);
    // 1/(2πR·ρ) per unit area at ρ = R = 2.
    let want = 1.0 / (8.0 * PI);
    assert!(
        (got - want).abs() < 1e-6 * want,
        "naive pdf of the disc of radius 2 about (3, −1) at its sample {rim}, drawn from \
         (0, 1 − 2⁻²⁴), on the rim: expected 1/(8π) = {want} ± 1e-6 relative, got {got}"
    );
}

/// `sample_uniform_disk_concentric`. The plausible mistake: the roles of x and y exchanged,
/// `o = 2·(ξ2, ξ1) − 1` (or the wedge tests and formulas written with `o.y` for `o.x`), with an
/// inverse derived to match. The map is then Shirley and Chiu's mirrored in the diagonal
/// `y = x`: still uniform (the χ² test passes), rings still go to circles, the centre to the
/// centre, and the pair round-trips; only the first-samples snapshot, eight points to four
/// decimals, tells. The map itself sends the square ring `max(|o.x|, |o.y|) = a` of `o = 2u − 1`
/// onto the circle of radius `a` with the polar angle proportional to the distance walked along
/// the ring, `φ = (π/4)·s/a` from `(a, 0)` counter-clockwise, and keeps the angle of `o` on the
/// axes and the diagonals; checked here on three rings, eight points per half edge.
#[test]
fn concentric_rings_map_to_circles_at_an_angle_proportional_to_the_arc_walked() {
    // Dyadic half-sides and steps: every o and u below is exact in f32.
    let steps_per_half_edge = 8;
    for a in [0.125_f32, 0.5, 0.875] {
        let step = a / steps_per_half_edge as f32;
        for j in 0..8 * steps_per_half_edge {
            let s = j as f32 * step;
            // The ring from (a, 0): up the right side, left along the top, down the left side,
            // right along the bottom, up the right side to the start.
            let o = if s <= a {
                Vec2::new(a, s)
            } else if s <= 3.0 * a {
                Vec2::new(2.0 * a - s, a)
            } else if s <= 5.0 * a {
                Vec2::new(-a, 4.0 * a - s)
            } else if s <= 7.0 * a {
                Vec2::new(s - 6.0 * a, -a)
            } else {
                Vec2::new(a, s - 8.0 * a)
            };
            let u = (o + Vec2::ONE) / 2.0;
            let phi = PI / 4.0 * (s / a);
            let want = a * Vec2::new(phi.cos(), phi.sin());
            let got = sample_uniform_disk_concentric(u);
            assert!(
                (got - want).length() < 2e-6,
                "concentric sample at u = {u} (o = {o}, on the ring of half-side {a}, {s} along \
                 it from (a, 0)): expected a·(cos φ, sin φ) at φ = (π/4)·s/a = {phi}, that is \
                 {want}, ± 2e-6, got {got} ({} away)",
                (got - want).length()
            );
        }
    }
}

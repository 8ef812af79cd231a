//! Tests the instructor keeps: hand-outs leave this module out, and the grader runs it.

use ch06_refraction::choice::{Branch, RayChoice, choose};
use ch06_refraction::roulette::survive;
use glam::Vec3;

/// `survive`. The plausible mistake: the survival probability taken from the throughput's size
/// rather than its largest channel, `q = min(1, |β|)` (or `min(1, β.x + β.y + β.z)`), or the
/// largest channel with a floor under it, `q = max(0.05, max β)`. Each keeps the expectation
/// `q·(1/q) = 1`, which is all the visible roulette test measures (at throughputs whose channels
/// are all equal or whose largest is at least 1): the length is caught by the glass scene's
/// snapshot alone, the floor by nothing. The module's `q = min(1, max β)` is exact here: a path
/// survives exactly when `ξ < q`, and then carries exactly `1/q`.
#[test]
fn roulette_survives_below_the_largest_channel_and_carries_its_reciprocal() {
    // (throughput, its largest channel): the length and the sum exceed the largest channel in
    // each, and reach 1 for the grey one; the dim one is below a 5 % floor.
    let cases = [
        (Vec3::new(0.1, 0.4, 0.2), 0.4_f32),
        (Vec3::new(0.6, 0.6, 0.6), 0.6),
        (Vec3::new(0.9, 0.05, 0.3), 0.9),
        (Vec3::new(0.02, 0.01, 0.03), 0.03),
    ];
    for (throughput, q) in cases {
        let factor = 1.0 / q;
        for xi in [0.0, 0.5 * q, q.next_down()] {
            assert_eq!(
                survive(throughput, xi),
                Some(factor),
                "roulette of throughput {throughput} at ξ = {xi}, below its largest channel {q}: \
                 expected survival with the factor 1/{q} exactly (tolerance 0), got the left"
            );
        }
        for xi in [q, q.next_up(), 0.5 * (1.0 + q), 0.99] {
            assert_eq!(
                survive(throughput, xi),
                None,
                "roulette of throughput {throughput} at ξ = {xi}, at or above its largest channel \
                 {q}: expected the path cut (None), got the left"
            );
        }
    }
}

/// `choose`. The plausible mistake: the lecture's `ξ < ½` written `ξ ≤ ½`, so that `ξ = ½`
/// reflects. The visible tests place ξ at 0.2 and 0.7 and at the midpoints of 10⁴ strata, none
/// of which is ½; on the grid of `unit_f32` (multiples of 2⁻²⁴) `ξ < ½` is exactly half of the
/// values, and `ξ ≤ ½` reflects with probability ½ + 2⁻²⁴ at the weight `2R` that assumes ½.
/// Exact: ½ is the first ξ that refracts, the largest f32 below it the last that reflects.
#[test]
fn the_lectures_choice_refracts_from_one_half_on() {
    let below = 0.5_f32.next_down();
    for reflectance in [0.0_f32, 0.04, 0.3, 0.5, 1.0] {
        let at_half = choose(RayChoice::Half, reflectance, 0.5);
        let expected = (Branch::Refract, 2.0 * (1.0 - reflectance));
        assert_eq!(
            at_half, expected,
            "the lecture's choice at R = {reflectance}, ξ = ½: expected {expected:?} exactly \
             (tolerance 0), got {at_half:?}"
        );
        let just_below = choose(RayChoice::Half, reflectance, below);
        let expected = (Branch::Reflect, 2.0 * reflectance);
        assert_eq!(
            just_below, expected,
            "the lecture's choice at R = {reflectance}, ξ = ½ − 2⁻²⁵ = {below}: expected \
             {expected:?} exactly (tolerance 0), got {just_below:?}"
        );
    }
}

//! The lecture's blur disc: its distribution before rejection, its hard cases and its side test.

use ch07_fuzzy::perturbation::{disc_point, on_its_side, perturb};
use drt_common::rng::{UnitInterval, stream_rng};
use drt_common::stats::{ChiSquare, chi_square_test};
use glam::{Vec2, Vec3};

/// What a χ² test at significance `alpha` expected and got: the statistic, the critical value it
/// must stay below, and the p-value.
fn chi_square_message(test: &ChiSquare, alpha: f64) -> String {
    use statrs::distribution::{ChiSquared, ContinuousCDF};
    let critical = ChiSquared::new(test.degrees_of_freedom as f64)
        .map_or(f64::NAN, |d| d.inverse_cdf(1.0 - alpha));
    format!(
        "χ² = {:.2} over {} degrees of freedom: expected below {critical:.2} (α = {alpha:.2e}), \
         got p = {:.2e} ({} cells pooled)",
        test.statistic, test.degrees_of_freedom, test.p_value, test.pooled_cells
    )
}

#[test]
fn the_offsets_in_the_disc_are_uniform_before_rejection() {
    // χ² over 8 rings of equal area and 8 sectors, 64 cells of expected count n/64, at the 0.001
    // level: the disc points recovered from the perturbed directions are uniform on the disc.
    let n = 64_000usize;
    let (ideal, g) = (Vec3::new(0.3, 0.8, -0.5), 0.4);
    let mut rng = stream_rng(1, &[0]);
    let mut counts = vec![0u64; 64];
    for _ in 0..n {
        let xi = Vec2::new(rng.unit_f32(), rng.unit_f32());
        let zeta = disc_point(ideal, perturb(ideal, g, xi), g);
        let r2 = zeta.length_squared().min(1.0 - 1e-7);
        let ring = (r2 * 8.0) as usize;
        let angle = zeta.y.atan2(zeta.x) + std::f32::consts::PI;
        let sector = ((angle / std::f32::consts::TAU * 8.0) as usize).min(7);
        counts[ring * 8 + sector] += 1;
    }
    let expected = vec![n as f64 / 64.0; 64];
    let test = chi_square_test(&counts, &expected).expect("a χ² test");
    assert!(
        test.accepts(1e-3),
        "disc points over rings and sectors: {}",
        chi_square_message(&test, 1e-3)
    );
}

#[test]
fn g_zero_is_the_ideal_direction_and_the_length_of_the_input_does_not_matter() {
    let ideal = Vec3::new(0.3, 0.8, -0.5).normalize();
    let mut rng = stream_rng(2, &[0]);
    for _ in 0..1000 {
        let xi = Vec2::new(rng.unit_f32(), rng.unit_f32());
        assert_eq!(
            perturb(ideal, 0.0, xi),
            ideal,
            "g = 0, ξ = {xi}: the ideal direction"
        );
        assert_eq!(
            perturb(3.0 * ideal, 0.0, xi),
            3.0 * ideal,
            "g = 0 leaves it as given"
        );
        let (short, long) = (
            perturb(ideal * 1e-3, 0.3, xi),
            perturb(ideal * 1e3, 0.3, xi),
        );
        assert!(
            (short - long).length() < 1e-6 && (short - perturb(ideal, 0.3, xi)).length() < 1e-6,
            "g = 0.3, ξ = {xi}: expected one direction (± 1e-6) from an ideal of any length, got \
             {short} (length 1e-3), {long} (length 1e3) and {} (length 1)",
            perturb(ideal, 0.3, xi)
        );
    }
}

#[test]
fn the_angle_to_the_ideal_direction_is_at_most_atan_g_even_past_one() {
    let ideal = Vec3::new(-0.2, 0.1, 0.9);
    let mut rng = stream_rng(3, &[0]);
    for g in [0.05f32, 0.5, 1.0, 3.0] {
        let mut widest = 0.0f32;
        for _ in 0..10_000 {
            let xi = Vec2::new(rng.unit_f32(), rng.unit_f32());
            let d = perturb(ideal, g, xi);
            assert!(
                d.is_finite() && (d.length() - 1.0).abs() < 1e-5,
                "g = {g}, ξ = {xi}: expected a finite unit direction (length 1 ± 1e-5), got {d} of \
                 length {}",
                d.length()
            );
            widest = widest.max(d.dot(ideal.normalize()).clamp(-1.0, 1.0).acos());
        }
        assert!(
            widest <= g.atan() + 1e-4,
            "g = {g}: expected the widest angle at most atan g = {} (+ 1e-4), got {widest}",
            g.atan()
        );
        assert!(
            widest > 0.95 * g.atan(),
            "g = {g}: expected the widest angle above 0.95·atan g = {} (the disc's rim is \
             reached), got {widest}",
            0.95 * g.atan()
        );
    }
    // ξ at the corners of its square: the disc's centre and rim, all finite.
    for xi in [
        Vec2::ZERO,
        Vec2::splat(0.5),
        Vec2::splat(drt_common::rng::ONE_MINUS_EPSILON),
    ] {
        assert!(
            perturb(ideal, 2.0, xi).is_finite(),
            "g = 2, ξ = {xi}: expected a finite direction, got {}",
            perturb(ideal, 2.0, xi)
        );
    }
    assert_eq!(
        perturb(ideal, 1.0, Vec2::splat(0.5)),
        ideal.normalize(),
        "the disc's centre"
    );
}

#[test]
fn the_side_test_keeps_reflections_above_and_refractions_below() {
    let n = Vec3::Y;
    assert!(
        on_its_side(Vec3::new(0.5, 0.1, 0.0), n, true),
        "a reflection toward (0.5, 0.1, 0) over the normal {n}: expected on its side, got off it"
    );
    assert!(
        !on_its_side(Vec3::new(0.5, -0.1, 0.0), n, true),
        "a reflection toward (0.5, -0.1, 0) over the normal {n}: expected off its side, got on it"
    );
    assert!(
        on_its_side(Vec3::new(0.5, -0.1, 0.0), n, false),
        "a refraction toward (0.5, -0.1, 0) under the normal {n}: expected on its side, got off it"
    );
    assert!(
        !on_its_side(Vec3::new(0.5, 0.1, 0.0), n, false),
        "a refraction toward (0.5, 0.1, 0) under the normal {n}: expected off its side, got on it"
    );
    // In the tangent plane: neither.
    assert!(
        !on_its_side(Vec3::X, n, true) && !on_its_side(Vec3::X, n, false),
        "a tangent direction: expected on neither side, got on the reflection's {}, on the \
         refraction's {}",
        on_its_side(Vec3::X, n, true),
        on_its_side(Vec3::X, n, false)
    );
    // A grazing ideal refraction perturbed widely: whatever survives the test is below.
    let ideal = Vec3::new(1.0, -0.05, 0.0);
    let mut rng = stream_rng(4, &[0]);
    let (mut kept, mut rejected) = (0, 0);
    for _ in 0..10_000 {
        let d = perturb(ideal, 0.5, Vec2::new(rng.unit_f32(), rng.unit_f32()));
        if on_its_side(d, n, false) {
            assert!(
                d.y < 0.0,
                "expected a kept refraction below the surface (y < 0), got {d}"
            );
            kept += 1;
        } else {
            rejected += 1;
        }
    }
    assert!(
        kept > 0 && rejected > 0,
        "expected some kept and some rejected, got {kept} kept, {rejected} rejected"
    );
}

//! Tests the instructor keeps: hand-outs leave this module out, and the grader runs it.

use ch02_sampling::shapes::sample_uniform_disk_concentric;
use ch07_fuzzy::perturbation::{on_its_side, perturb};
use glam::{Vec2, Vec3};

/// What a side test with `toward_normal` checks: a reflection's side, or a refraction's.
fn ray_kind(toward_normal: bool) -> &'static str {
    if toward_normal {
        "a reflection"
    } else {
        "a refraction"
    }
}

/// `on_its_side`. The plausible mistake: a band of tolerance around the tangent plane, `cos > ε`
/// and `cos < −ε` for the signs of the cosine (an ε against rounding, or against self-hits), so
/// that a perturbed ray grazing its side of the surface is rejected and, under the lecture's
/// rule, its path ends dark. The visible closed-form fraction of a fuzzy mirror catches ε = 10⁻⁴,
/// not ε = 10⁻⁶ or `f32::EPSILON`. Exact: the side is the sign of `d · n` however small the
/// cosine (down to the smallest normal f32), on both sides of normals along and across the
/// axes.
#[test]
fn a_direction_just_off_the_tangent_plane_is_on_the_side_its_cosine_says() {
    let frames = [
        (Vec3::Y, Vec3::X),
        (-Vec3::Z, Vec3::new(0.6, -0.8, 0.0)),
        (Vec3::new(0.6, 0.8, 0.0), Vec3::new(0.8, -0.6, 0.0)),
    ];
    let epsilons = [
        1e-4,
        1e-5,
        1e-6,
        f32::EPSILON,
        1e-9,
        1e-20,
        f32::MIN_POSITIVE,
    ];
    for (normal, tangent) in frames {
        for epsilon in epsilons {
            for sign in [1.0_f32, -1.0] {
                // Along the oblique normal an offset below 10⁻⁶ is lost to the rounding of
                // the tangent's coordinates; along an axis it is exact.
                let oblique = normal.abs().max_element() < 1.0;
                if oblique && epsilon < 1e-6 {
                    continue;
                }
                let direction = tangent + sign * epsilon * normal;
                let cos = direction.dot(normal);
                assert!(
                    cos * sign > 0.0,
                    "the test's own direction {direction} over the normal {normal}: expected a \
                     cosine of the sign of {sign}, got {cos:e}"
                );
                let above = cos > 0.0;
                for toward_normal in [true, false] {
                    let expected = above == toward_normal;
                    let got = on_its_side(direction, normal, toward_normal);
                    assert_eq!(
                        got,
                        expected,
                        "{} toward {direction} (cos = {cos:e}) with the normal {normal}: expected \
                         on its side = {expected} from the sign of the cosine (no tolerance band), \
                         got {got}",
                        ray_kind(toward_normal)
                    );
                }
            }
        }
    }
}

/// `on_its_side`. The plausible mistake: the refraction's side read off the sign bit of the
/// cosine, `cos.is_sign_negative()` or `cos.signum() < 0.0`, which is true for −0: a tangent
/// direction is then kept as a refraction. −0 is what a tangent direction's cosine is with the
/// normal a leaving ray sees, the outward normal negated, `(−0, −1, −0)` for the outward +y:
/// every product is −0. The visible tangent check has a cosine of +0 only. Exact: a cosine of
/// ±0 is on neither side.
#[test]
fn a_tangent_direction_whose_cosine_is_minus_zero_is_on_neither_side() {
    let cases = [
        (Vec3::new(1.0, 0.0, 1.0).normalize(), -Vec3::Y),
        (Vec3::new(-1.0, -0.0, -1.0).normalize(), Vec3::Y),
        (Vec3::new(0.0, 0.3, 0.7), -Vec3::X),
        (Vec3::X, Vec3::Y),
    ];
    for (direction, normal) in cases {
        let cos = direction.dot(normal);
        assert!(
            cos == 0.0,
            "the test's own tangent direction {direction} over {normal}: expected a cosine of \
             ±0, got {cos:e}"
        );
        for toward_normal in [true, false] {
            let got = on_its_side(direction, normal, toward_normal);
            assert!(
                !got,
                "{} along the tangent {direction} of the normal {normal} (cos = {}0): expected \
                 on neither side (false), got {got}",
                ray_kind(toward_normal),
                if cos.is_sign_negative() { "−" } else { "+" }
            );
        }
    }
    // The first three cosines are −0, the case the visible test does not reach.
    let negative = cases
        .iter()
        .filter(|(d, n)| d.dot(*n).is_sign_negative())
        .count();
    assert_eq!(negative, 3, "tangent cases whose cosine is −0");
}

/// `perturb`. The plausible mistake: the disc's frame built by crossing the ideal direction with
/// a fixed axis, `s = normalise(r × ŷ)`, `t = r × s`, instead of `any_orthonormal_pair`: exact
/// everywhere but along that axis, where `r × ŷ = 0` and every perturbed direction is NaN; a
/// mirror facing straight up reflects a ray coming straight down exactly along it. The visible
/// tests use oblique directions only (only the snapshot of the first perturbed directions,
/// which any other frame changes, tells). Exact: about every axis, and about oblique directions,
/// the perturbed direction is a finite unit vector whose angle to the ideal one has the tangent
/// `g·|ζ|`, `ζ` the concentric disc point of ξ.
#[test]
fn the_blur_disc_is_built_about_any_ideal_direction_even_along_an_axis() {
    let ideals = [
        Vec3::X,
        -Vec3::X,
        Vec3::Y,
        -Vec3::Y,
        Vec3::Z,
        -Vec3::Z,
        Vec3::new(0.3, 0.8, -0.5),
        Vec3::new(0.0, -1e-3, 1.0),
    ];
    let grid = 8;
    for ideal in ideals {
        let r = ideal.normalize();
        for g in [0.3_f32, 2.0] {
            for i in 0..grid {
                for j in 0..grid {
                    let xi = Vec2::new(
                        (i as f32 + 0.25) / grid as f32,
                        (j as f32 + 0.75) / grid as f32,
                    );
                    let d = perturb(ideal, g, xi);
                    assert!(
                        d.is_finite() && (d.length() - 1.0).abs() < 1e-5,
                        "ideal {ideal}, g = {g}, ξ = {xi}: expected a finite unit direction \
                         (length 1 ± 1e-5), got {d}"
                    );
                    let along = d.dot(r);
                    let tangent = (d - along * r).length() / along;
                    let expected = g * sample_uniform_disk_concentric(xi).length();
                    let tolerance = 1e-5 * expected.max(1.0);
                    assert!(
                        along > 0.0 && (tangent - expected).abs() <= tolerance,
                        "ideal {ideal}, g = {g}, ξ = {xi}: expected the tangent of the angle to \
                         the ideal direction g·|ζ| = {expected} ± {tolerance:e}, got {tangent} \
                         (cos = {along}) from {d}"
                    );
                }
            }
        }
    }
}

//! Tests the instructor keeps: hand-outs leave this module out, and the grader runs it.
//!
//! Both call `solid_angle_density` directly, as the visible tests never do: they reach it only
//! through an area light's sample, which is refused before it when the shading point is on the
//! light (a direction of 0/0) or sees it edge-on (a cosine of 0).

use ch08_area_lights::geometry_term::solid_angle_density;

/// `solid_angle_density`. The plausible mistake: the refusal tested on the inputs instead of
/// the result, `(cos_light > 0.0).then_some(density)`, or on finiteness alone,
/// `density.is_finite().then_some(density)`. Both hand back a density of 0 for a shading point
/// on the light (`|x − y|² = 0`) or for a product that underflows, and an estimate divided by
/// it is infinite. The doc asks for `None` unless the density is finite and positive.
#[test]
fn a_density_of_zero_is_refused() {
    let cases = [
        (1.0_f32, 0.0_f32, 1.0_f32, "on the light (|x − y|² = 0)"),
        (0.5, 0.0, 0.25, "on the light, tilted"),
        (1e-30, 1e-20, 1.0, "a product that underflows to 0"),
        (0.0, 4.0, 0.5, "an area density of 0"),
    ];
    for (area_density, distance_squared, cos_light, what) in cases {
        let got = solid_angle_density(area_density, distance_squared, cos_light);
        assert_eq!(
            got,
            None,
            "{what}: p_A = {area_density:e}, |x − y|² = {distance_squared:e}, cos θ_y = \
             {cos_light}: p_A·|x − y|²/cos θ_y = {:e}; expected None (no density of 0), got the \
             left",
            area_density * distance_squared / cos_light
        );
    }
}

/// `solid_angle_density`. The plausible mistake: the refusal tested on positivity alone,
/// `(density > 0.0).then_some(density)`, or on the cosine, `(cos_light > 0.0)…`: an infinite
/// density passes, for the light seen edge-on (`cos θ_y = 0`), for a cosine so small the
/// quotient overflows (the smallest f32, 2⁻¹⁴⁹, is positive), or for a product too large, and a
/// light sample is then no longer the finite positive density the integrator divides by. The
/// doc asks for `None` unless the density is finite and positive; NaN is refused too.
#[test]
fn an_infinite_or_nan_density_is_refused() {
    let smallest = f32::from_bits(1);
    let cases = [
        (1.0_f32, 1.0_f32, 0.0_f32, "edge-on (cos θ_y = 0)"),
        (1.0, 1.0, smallest, "edge-on to 2⁻¹⁴⁹"),
        (1.0, 4.0, 1e-39, "a cosine of 10⁻³⁹"),
        (1e20, 1e20, 1.0, "a product that overflows"),
        (1.0, f32::NAN, 1.0, "a NaN distance"),
        (1.0, 1.0, f32::NAN, "a NaN cosine"),
    ];
    for (area_density, distance_squared, cos_light, what) in cases {
        let got = solid_angle_density(area_density, distance_squared, cos_light);
        assert_eq!(
            got,
            None,
            "{what}: p_A = {area_density:e}, |x − y|² = {distance_squared:e}, cos θ_y = \
             {cos_light:e}: p_A·|x − y|²/cos θ_y = {:e}; expected None (no infinite or NaN \
             density), got the left",
            area_density * distance_squared / cos_light
        );
    }
}

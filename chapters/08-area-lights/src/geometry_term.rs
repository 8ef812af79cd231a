//! The lecture's estimator of the light from an area: a point `y` drawn on the light by area, its
//! density turned into one per unit solid angle at the shading point `x`.
//!
//! `E = ∫_A L · V(x, y) · cos θ_x · cos θ_y / |x − y|² dA`. Drawing `y` with density `p_A(y)` per
//! unit area estimates it by `L · V · cos θ_x · cos θ_y / (|x − y|² · p_A)`; for a uniform point,
//! `p_A = 1/A` and this is the lecture's `L·V·cos θ_x·cos θ_y·A / |x − y|²`. The integrator
//! divides by a density per unit solid angle and applies `cos θ_x` and `V` itself, so a light
//! gives it `p_ω = p_A · |x − y|² / cos θ_y`: the geometry term's other factors, inverted.

// ANCHOR: solid_angle_density
/// The density per unit solid angle at the shading point of a light point drawn with density
/// `area_density` per unit area, at squared distance `distance_squared`, whose surface makes the
/// angle `θ_y` (`cos_light > 0`) with the direction back to the shading point. `None` where it is
/// not finite and positive: the light seen edge-on, or the shading point on the light.
#[must_use]
pub fn solid_angle_density(
    area_density: f32,
    distance_squared: f32,
    cos_light: f32,
) -> Option<f32> {
    // SOLUTION: from a probability per unit area on the light to one per unit solid angle at x
    // dω = cos θ_y·dA / |x − y|², so p_ω = p_A·dA/dω.
    // Refuse what is not finite and positive: the tests see the light edge-on and x on the light.
    // DETAIL: p_ω = p_A · |x − y|² / cos θ_y, refused (None) unless finite and positive.
    let density = area_density * distance_squared / cos_light;
    (density.is_finite() && density > 0.0).then_some(density)
    // END SOLUTION
}
// ANCHOR_END: solid_angle_density

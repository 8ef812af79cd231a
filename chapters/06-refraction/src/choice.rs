//! Which ray to trace at a dielectric: the lecture's three answers, and their weights.
//!
//! The light leaving a point of glass along a ray is `R·L_r + (1 − R)·L_t`, the reflected and the
//! transmitted radiance weighted by the Fresnel reflectance. Tracing both makes a tree of rays that
//! doubles at every surface. Tracing one, chosen with probability `p` for the reflection, keeps the
//! estimate unbiased when the one traced is divided by the probability of choosing it: reflection
//! with weight `R/p`, refraction with weight `(1 − R)/(1 − p)`. The lecture's `ξ < ½` has `p = ½`
//! and the weights `2R` and `2(1 − R)`; choosing with `p = R` makes both weights 1.

/// The branch a path follows at a dielectric.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub enum Branch {
    /// The reflected ray.
    Reflect,
    /// The refracted ray.
    Refract,
}

/// How a path that meets a dielectric chooses the one ray it follows.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub enum RayChoice {
    /// The lecture's: reflect when `ξ < ½`, weight 2.
    Half,
    /// Reflect with probability `R`, weight 1.
    Fresnel,
}

// ANCHOR: choose
/// The branch for the uniform `xi ∈ [0, 1)` at an interface of reflectance `reflectance`, and the
/// weight its radiance carries.
#[must_use]
pub fn choose(choice: RayChoice, reflectance: f32, xi: f32) -> (Branch, f32) {
    // SOLUTION: trace one ray, chosen at random, and divide it by the probability of the choice
    // Reflect with probability P (½, or R for Fresnel): weights R/P and (1 − R)/(1 − P).
    // The tests check the weights 2R, 2(1 − R) and 1, and that R = 1 reflects even at ξ next to 1.
    // DETAIL: with p the probability of reflecting (½, or R), reflect when ξ < p with weight
    // R/p, else refract with weight (1 − R)/(1 − p). For p = R both weights are 1 (and R = 1
    // always reflects: ξ < 1).
    match choice {
        RayChoice::Half if xi < 0.5 => (Branch::Reflect, 2.0 * reflectance),
        RayChoice::Half => (Branch::Refract, 2.0 * (1.0 - reflectance)),
        RayChoice::Fresnel if xi < reflectance => (Branch::Reflect, 1.0),
        RayChoice::Fresnel => (Branch::Refract, 1.0),
    }
    // END SOLUTION
}
// ANCHOR_END: choose

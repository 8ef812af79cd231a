//! How much of the light a dielectric interface reflects: the exact unpolarised Fresnel
//! equations, and Schlick's approximation of them.
//!
//! For light arriving at `cos θ_i` from a medium of index `η_i` into one of `η_t`, with the
//! transmitted angle from Snell's law, the amplitudes of the two polarisations are
//! `r_s = (η_i cos θ_i − η_t cos θ_t)/(η_i cos θ_i + η_t cos θ_t)` and
//! `r_p = (η_t cos θ_i − η_i cos θ_t)/(η_t cos θ_i + η_i cos θ_t)`, and the reflectance of
//! unpolarised light is their mean power `R = (r_s² + r_p²)/2`; the rest, `T = 1 − R`, is
//! transmitted. Past the critical angle `R = 1`.
//!
//! Schlick ("An Inexpensive BRDF Model for Physically-based Rendering", Computer Graphics Forum
//! 13(3), 1994) approximates `R ≈ R_0 + (1 − R_0)(1 − cos θ)^5` with `R_0 = ((η_i − η_t)/(η_i +
//! η_t))²`, where `θ` must be the larger of the two angles: the transmitted one when leaving the
//! denser medium.

/// `cos θ_t` of the transmitted ray for light arriving at `cos_i` from index `eta_i` into
/// `eta_t`, or `None` past the critical angle.
fn transmitted_cosine(cos_i: f32, eta_i: f32, eta_t: f32) -> Option<f32> {
    let ratio = eta_i / eta_t;
    let sin2_t = ratio * ratio * (1.0 - cos_i * cos_i).max(0.0);
    (sin2_t < 1.0).then(|| (1.0 - sin2_t).sqrt())
}

// ANCHOR: fresnel
/// The exact reflectance of unpolarised light arriving at `cos_i ∈ [0, 1]` from a medium of
/// index `eta_i` into one of `eta_t`: 1 past the critical angle.
#[must_use]
pub fn fresnel_exact(cos_i: f32, eta_i: f32, eta_t: f32) -> f32 {
    // SOLUTION: the exact Fresnel reflectance: the mean power of the s and p amplitudes
    // cos θ_t from Snell's law η_i sin θ_i = η_t sin θ_t; with no transmitted ray, R = 1.
    // The tests check R + T = 1, Brewster's angle, and R = 1 at and past the critical angle.
    // DETAIL: cos θ_t from Snell's law (1 past the critical angle); then r_s, r_p as in the
    // module documentation and R = (r_s² + r_p²)/2.
    let cos_i = cos_i.clamp(0.0, 1.0);
    let Some(cos_t) = transmitted_cosine(cos_i, eta_i, eta_t) else {
        return 1.0;
    };
    let r_s = (eta_i * cos_i - eta_t * cos_t) / (eta_i * cos_i + eta_t * cos_t);
    let r_p = (eta_t * cos_i - eta_i * cos_t) / (eta_t * cos_i + eta_i * cos_t);
    0.5 * (r_s * r_s + r_p * r_p)
    // END SOLUTION
}
// ANCHOR_END: fresnel

// ANCHOR: schlick
/// Schlick's approximation of [`fresnel_exact`], with the larger of the two angles: 1 past the
/// critical angle.
#[must_use]
pub fn fresnel_schlick(cos_i: f32, eta_i: f32, eta_t: f32) -> f32 {
    let cos_i = cos_i.clamp(0.0, 1.0);
    let r0 = ((eta_i - eta_t) / (eta_i + eta_t)).powi(2);
    let cos = if eta_i > eta_t {
        match transmitted_cosine(cos_i, eta_i, eta_t) {
            Some(cos_t) => cos_t,
            None => return 1.0,
        }
    } else {
        cos_i
    };
    r0 + (1.0 - r0) * (1.0 - cos).powi(5)
}
// ANCHOR_END: schlick

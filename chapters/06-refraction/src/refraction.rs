//! Snell's law as a direction: the ray that crosses an interface between two media.
//!
//! A ray travelling along unit `d` meets a surface whose unit normal `n` faces it (`d · n < 0`),
//! from a medium of index `η_i` into one of `η_t`. With `r = η_i/η_t` and `c = −d · n = cos θ_i`,
//! Snell's law `η_i sin θ_i = η_t sin θ_t` gives `sin² θ_t = r² (1 − c²)`; when that exceeds 1
//! there is no transmitted ray (total internal reflection). Otherwise the transmitted direction,
//! in the plane of `d` and `n` and of unit length, is
//! `t = r·d + (r·c − cos θ_t)·n` with `cos θ_t = √(1 − sin² θ_t)`.

use glam::Vec3;

// ANCHOR: refract
/// The direction in which the unit direction `d`, arriving at a surface whose unit normal
/// `normal` faces it, continues into the medium beyond, for the ratio `eta_ratio = η_i/η_t` of
/// the index it comes from to the index it enters; `None` under total internal reflection.
#[must_use]
pub fn refract(d: Vec3, normal: Vec3, eta_ratio: f32) -> Option<Vec3> {
    // SOLUTION: Snell's law as a direction: the refracted ray, none under total internal reflection
    // η_i sin θ_i = η_t sin θ_t gives sin²θ_t from cos θ_i; at sin²θ_t ≥ 1 nothing is transmitted.
    // The tests check Snell, the plane of incidence, the way back, grazing and critical angles.
    // DETAIL: c = −d·n (clamped to [0, 1] against rounding), sin²θ_t = r²(1 − c²); None when it
    // reaches 1; else t = r·d + (r·c − cos θ_t)·n with cos θ_t = √(1 − sin²θ_t).
    let cos_i = (-d.dot(normal)).clamp(0.0, 1.0);
    let sin2_t = eta_ratio * eta_ratio * (1.0 - cos_i * cos_i);
    if sin2_t >= 1.0 {
        return None;
    }
    let cos_t = (1.0 - sin2_t).sqrt();
    Some(eta_ratio * d + (eta_ratio * cos_i - cos_t) * normal)
    // END SOLUTION
}
// ANCHOR_END: refract

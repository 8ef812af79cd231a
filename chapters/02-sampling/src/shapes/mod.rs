//! Samplers of the lecture's shapes, each a pure function of canonical uniforms `u ∈ [0, 1)²`
//! paired with its density, which states its measure (area or solid angle), and, where it is
//! cheap, with its inverse. Names follow pbrt-v4 (Pharr, Jakob & Humphreys, *Physically Based
//! Rendering*, 4th ed., `util/sampling.h`) in snake case.
//!
//! Angular samplers share one convention, the lecture's disc `polar_to_cartesian(R·v, 2π·u)`:
//! ξ1 turns (φ = 2π·ξ1), ξ2 moves out (radius or height).

mod cosine_hemisphere;
mod disc;
mod error;
mod hemisphere;
mod parallelogram;
mod sphere;
mod triangle;

pub use cosine_hemisphere::{
    cosine_hemisphere_pdf, invert_cosine_hemisphere_sample, sample_cosine_hemisphere,
};
pub use disc::{
    Disc, invert_disk_naive_sample, invert_uniform_disk_concentric_sample,
    invert_uniform_disk_polar_sample, naive_disk_pdf, sample_disk_naive,
    sample_uniform_disk_concentric, sample_uniform_disk_polar, uniform_disk_pdf,
};
pub use error::ShapeError;
pub use hemisphere::{
    invert_uniform_hemisphere_sample, sample_uniform_hemisphere, uniform_hemisphere_pdf,
};
pub use parallelogram::Parallelogram;
pub use sphere::{invert_uniform_sphere_sample, sample_uniform_sphere, uniform_sphere_pdf};
pub use triangle::{Triangle, sample_uniform_triangle};

use std::f32::consts::PI;

use glam::Vec2;

/// The largest f32 below 1, the largest ξ a sampler ever receives (defined with the bits-to-float
/// conversion in common).
pub use drt_common::rng::ONE_MINUS_EPSILON;

/// The lecture's parametric form `p(u, v) = (1 − u − v)·p0 + u·p1 + v·p2`, which the
/// parallelogram and the triangle share.
#[must_use]
#[inline]
fn parametric_point(p0: Vec2, p1: Vec2, p2: Vec2, uv: Vec2) -> Vec2 {
    (1.0 - uv.x - uv.y) * p0 + uv.x * p1 + uv.y * p2
}

/// The signed area of the parallelogram spanned by `p0 → p1` and `p0 → p2`, with an error
/// when it is zero, too small for its reciprocal (the density) to be finite, or not finite.
fn spanned_area(p0: Vec2, p1: Vec2, p2: Vec2) -> Result<f32, ShapeError> {
    for (name, p) in [("p0", p0), ("p1", p1), ("p2", p2)] {
        if !p.is_finite() {
            return Err(ShapeError::NotFinite { what: name });
        }
    }
    let area = (p1 - p0).perp_dot(p2 - p0).abs();
    if !area.is_finite() {
        return Err(ShapeError::NotFinite { what: "area" });
    }
    if !(1.0 / area).is_finite() {
        return Err(ShapeError::Degenerate { area });
    }
    Ok(area)
}

/// The unit vector at the angle `φ = 2π·turns`: the angular half of every polar map here.
#[must_use]
#[inline]
fn direction_at(turns: f32) -> Vec2 {
    let (sin, cos) = (2.0 * PI * turns).sin_cos();
    Vec2::new(cos, sin)
}

/// The polar angle of `p` in turns, in `[0, 1)`: the inverse of [`direction_at`].
#[must_use]
fn turns_of(p: Vec2) -> f32 {
    let turns = p.y.atan2(p.x) / (2.0 * PI);
    let turns = if turns < 0.0 { turns + 1.0 } else { turns };
    turns.clamp(0.0, ONE_MINUS_EPSILON)
}

//! Which side of a dielectric a ray meets: entering from outside or leaving from inside.
//!
//! A shape's geometric normal points outward (see `drt_common::geometry::Hit`), so a ray whose
//! direction has `d · n < 0` arrives from outside and enters; otherwise it leaves. The ray sees the
//! normal that faces it and the ratio of the index it comes from to the index beyond: `1/η`
//! entering, `η/1` leaving. The medium outside every object is vacuum (index 1): objects do not
//! nest, and one inside another sees vacuum between them.

use drt_common::geometry::Hit;
use glam::Vec3;

/// A dielectric interface as a ray arriving along `direction` sees it.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct Interface {
    /// Whether the ray arrives from outside (the side the shape's normal points to).
    pub entering: bool,
    /// The unit normal on the ray's side: `n · d < 0`.
    pub normal: Vec3,
    /// The index of the medium the ray comes from.
    pub eta_i: f32,
    /// The index of the medium beyond.
    pub eta_t: f32,
}

impl Interface {
    /// The interface of an object of index `eta` at `hit` for a ray arriving along `direction`.
    /// A ray exactly in the tangent plane counts as leaving, as [`Hit::faces`] says.
    #[must_use]
    pub fn at(hit: &Hit, direction: Vec3, eta: f32) -> Self {
        let n = hit.geometric_normal;
        if direction.dot(n) < 0.0 {
            Self {
                entering: true,
                normal: n,
                eta_i: 1.0,
                eta_t: eta,
            }
        } else {
            Self {
                entering: false,
                normal: -n,
                eta_i: eta,
                eta_t: 1.0,
            }
        }
    }

    /// `η_i/η_t`, the ratio [`crate::refraction::refract`] takes.
    #[must_use]
    pub fn eta_ratio(&self) -> f32 {
        self.eta_i / self.eta_t
    }

    /// `cos θ_i` of the unit `direction`, in `[0, 1]`.
    #[must_use]
    pub fn cos_incident(&self, direction: Vec3) -> f32 {
        (-direction.dot(self.normal)).clamp(0.0, 1.0)
    }
}

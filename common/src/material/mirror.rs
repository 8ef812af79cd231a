//! The perfect mirror: every ray leaves in the one direction of ideal reflection.

use glam::Vec3;

use super::error::MaterialError;
use super::{Material, Scatter};
use crate::geometry::Hit;
use crate::rng::StreamRng;

/// The direction `r = d − 2(d·n)·n` of ideal reflection of `d` about the unit normal `n`.
///
/// `r` has the length of `d`; it lies on the side of the surface that `d` came from when
/// `d·n < 0`. Either orientation of `n` gives the same `r`.
#[must_use]
#[inline]
pub fn reflect(d: Vec3, n: Vec3) -> Vec3 {
    d - 2.0 * d.dot(n) * n
}

/// A perfect mirror of reflectance `R`: it reflects the fraction `R` of the light arriving from
/// the mirror direction and nothing else, so light samples never reach it.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct Mirror {
    reflectance: Vec3,
}

impl Mirror {
    /// A mirror reflecting the fraction `reflectance` of the light, per channel.
    ///
    /// # Errors
    /// [`MaterialError`] when a component is outside `[0, 1]` or not finite.
    pub fn new(reflectance: Vec3) -> Result<Self, MaterialError> {
        Ok(Self {
            reflectance: super::error::reflectance("mirror", "reflectance", reflectance)?,
        })
    }

    /// Its reflectance `R`.
    #[must_use]
    pub fn reflectance(&self) -> Vec3 {
        self.reflectance
    }
}

impl Material for Mirror {
    fn emitted(&self, _hit: &Hit, _wo: Vec3) -> Vec3 {
        Vec3::ZERO
    }

    fn gathers_light(&self) -> bool {
        false
    }

    fn brdf(&self, _hit: &Hit, _wo: Vec3, _wi: Vec3) -> Vec3 {
        Vec3::ZERO
    }

    /// The mirror direction about the shading normal; `None` when an interpolated normal would
    /// send it below the geometric surface (the ray would leave through the mirror).
    fn scatter(&self, hit: &Hit, wo: Vec3, _rng: &mut StreamRng) -> Option<Scatter> {
        let direction = reflect(-wo, hit.shading_normal).normalize_or_zero();
        (direction.dot(hit.geometric_normal) > 0.0).then_some(Scatter {
            direction,
            weight: self.reflectance,
        })
    }
}

//! A surface that emits a constant radiance and reflects nothing.

use glam::Vec3;

use super::error::{MaterialError, non_negative};
use super::{Material, Scatter};
use crate::geometry::Hit;
use crate::rng::StreamRng;

/// A two-sided emitter of constant radiance `L_e`: it emits `L_e` toward every direction on
/// both sides of the surface (so a scene need not orient its lights' normals) and reflects no
/// light.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct Emissive {
    radiance: Vec3,
}

impl Emissive {
    /// An emitter of radiance `radiance`.
    ///
    /// # Errors
    /// [`MaterialError`] when a component is negative or not finite.
    pub fn new(radiance: Vec3) -> Result<Self, MaterialError> {
        Ok(Self {
            radiance: non_negative("emissive", "radiance", radiance)?,
        })
    }

    /// The radiance `L_e` it emits.
    #[must_use]
    pub fn radiance(&self) -> Vec3 {
        self.radiance
    }
}

impl Material for Emissive {
    fn emitted(&self, _hit: &Hit, _wo: Vec3) -> Vec3 {
        self.radiance
    }

    fn gathers_light(&self) -> bool {
        false
    }

    fn brdf(&self, _hit: &Hit, _wo: Vec3, _wi: Vec3) -> Vec3 {
        Vec3::ZERO
    }

    fn scatter(&self, _hit: &Hit, _wo: Vec3, _rng: &mut StreamRng) -> Option<Scatter> {
        None
    }
}

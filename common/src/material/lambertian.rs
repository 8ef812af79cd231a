//! The ideal diffuse surface: it reflects light equally in every direction (Lambert 1760).

use std::f32::consts::FRAC_1_PI;

use glam::Vec3;

use super::error::{MaterialError, reflectance};
use super::{Material, Scatter};
use crate::geometry::Hit;
use crate::rng::StreamRng;

/// A Lambertian surface of albedo `ρ`: BRDF `ρ/π` for every pair of directions on the lit side.
///
/// The Whitted integrator lights it by light samples only; it sends no ray on.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct Lambertian {
    albedo: Vec3,
}

impl Lambertian {
    /// A surface reflecting the fraction `albedo` of the light it receives, per channel.
    ///
    /// # Errors
    /// [`MaterialError`] when a component is outside `[0, 1]` or not finite.
    pub fn new(albedo: Vec3) -> Result<Self, MaterialError> {
        Ok(Self {
            albedo: reflectance("lambertian", "albedo", albedo)?,
        })
    }

    /// Its albedo `ρ`.
    #[must_use]
    pub fn albedo(&self) -> Vec3 {
        self.albedo
    }
}

impl Material for Lambertian {
    fn emitted(&self, _hit: &Hit, _wo: Vec3) -> Vec3 {
        Vec3::ZERO
    }

    fn gathers_light(&self) -> bool {
        true
    }

    fn brdf(&self, _hit: &Hit, _wo: Vec3, _wi: Vec3) -> Vec3 {
        self.albedo * FRAC_1_PI
    }

    fn scatter(&self, _hit: &Hit, _wo: Vec3, _rng: &mut StreamRng) -> Option<Scatter> {
        None
    }
}

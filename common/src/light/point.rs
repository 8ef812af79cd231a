//! A point light: all its power leaves one point, so it casts hard shadows.

use glam::Vec3;

use super::error::{LightError, non_negative};
use super::{Light, LightSample};
use crate::sampler::SampleStream;

/// A point light at `position` of radiant intensity `I` in every direction.
///
/// A surface at distance `r` whose normal makes the angle `θ` with the direction to the light
/// receives the irradiance `E = I·cos θ / r²`; the `cos θ` is the integrator's to apply.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct PointLight {
    position: Vec3,
    intensity: Vec3,
}

impl PointLight {
    /// A light at `position` of intensity `intensity` (per channel, power per steradian).
    ///
    /// # Errors
    /// [`LightError`] when the position is not finite or an intensity component is negative or
    /// not finite.
    pub fn new(position: Vec3, intensity: Vec3) -> Result<Self, LightError> {
        if !position.is_finite() {
            return Err(LightError::NonFinitePosition {
                light: "point light",
            });
        }
        Ok(Self {
            position,
            intensity: non_negative("point light", "intensity", intensity)?,
        })
    }

    /// Where it is.
    #[must_use]
    pub fn position(&self) -> Vec3 {
        self.position
    }

    /// Its intensity `I`.
    #[must_use]
    pub fn intensity(&self) -> Vec3 {
        self.intensity
    }
}

impl Light for PointLight {
    fn sample_count(&self) -> u32 {
        1
    }

    /// The single direction toward the light with `radiance = I / r²` and `pdf = 1`; `None`
    /// when `point` is the light's position (`r² = 0`) or so close that `I / r²` overflows.
    fn sample_incident(&self, point: Vec3, _samples: &mut SampleStream<'_>) -> Option<LightSample> {
        let to_light = self.position - point;
        let distance_squared = to_light.length_squared();
        let radiance = self.intensity / distance_squared;
        (distance_squared > 0.0 && radiance.is_finite()).then(|| LightSample {
            point: self.position,
            direction: to_light / distance_squared.sqrt(),
            radiance,
            pdf: 1.0,
            normal: None,
        })
    }
}

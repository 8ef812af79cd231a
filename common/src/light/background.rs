//! The radiance that rays leaving the scene see.

use glam::Vec3;

use super::error::{LightError, non_negative};

/// A constant radiance from every direction no surface covers; black by default.
#[derive(Debug, Clone, Copy, PartialEq, Default)]
pub struct Background {
    radiance: Vec3,
}

impl Background {
    /// Black: rays that leave the scene bring nothing back.
    pub const BLACK: Self = Self {
        radiance: Vec3::ZERO,
    };

    /// A background of constant radiance `radiance`.
    ///
    /// # Errors
    /// [`LightError`] when a component is negative or not finite.
    pub fn constant(radiance: Vec3) -> Result<Self, LightError> {
        Ok(Self {
            radiance: non_negative("background", "radiance", radiance)?,
        })
    }

    /// The radiance arriving from any direction that leaves the scene.
    #[must_use]
    #[inline]
    pub fn radiance(&self) -> Vec3 {
        self.radiance
    }
}

//! The lecture's thin lens, built on chapter 03's pinhole: the pinhole's parameters plus `r`, the
//! radius of the circle of confusion, as the lecture calls the lens disc around `o` (the scene
//! file's `aperture`).
//!
//! For the film point of a camera sample, the pinhole gives `h = o + d`, which lies on the focal
//! plane at distance `|f|` from `o`. The lens sample `(ξ1, ξ2)` becomes a point `(ζ1, ζ2)` of
//! the unit disc (chapter 02's samplers), the ray starts at
//! `o' = o + ζ1·r·s_x/|s_x| + ζ2·r·s_y/|s_y|` and aims at `h`: `d' = h − o'`. Every ray of one
//! film point meets the focal plane at the same `h`, so what lies on it is sharp; a point at depth
//! `s` spreads over a disc of diameter `2r·|s − s_f|/s` on the focal plane (the blur disc that
//! photography calls the circle of confusion): the lens disc scaled by `|s − s_f|/s`, growing
//! with `r` and with the point's distance from the focal plane.

use ch03_antialiasing::pinhole::Pinhole;
use drt_common::camera::{Camera, CameraDimensions, CameraSample};
use drt_common::geometry::Ray;
use glam::{Vec2, Vec3};

use crate::lens::LensSampler;

/// Why a thin lens cannot be built.
#[derive(Debug, Clone, PartialEq, thiserror::Error)]
pub enum LensError {
    /// The aperture radius is negative or not finite.
    #[error("the aperture radius must be finite and at least 0 (0 is the pinhole), not {radius}")]
    Aperture {
        /// The radius given.
        radius: f32,
    },
}

/// A thin lens of aperture radius `r` in front of a pinhole camera's film.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct ThinLens {
    pinhole: Pinhole,
    aperture: f32,
    sampler: LensSampler,
    /// `s_x/|s_x|` and `s_y/|s_y|`: the lens plane's axes.
    right: Vec3,
    down: Vec3,
}

impl ThinLens {
    /// The lens of radius `aperture` over `pinhole`, its points drawn with `sampler`.
    ///
    /// # Errors
    /// [`LensError::Aperture`] for a negative or non-finite radius.
    pub fn new(pinhole: Pinhole, aperture: f32, sampler: LensSampler) -> Result<Self, LensError> {
        if !(aperture >= 0.0 && aperture.is_finite()) {
            return Err(LensError::Aperture { radius: aperture });
        }
        Ok(Self {
            pinhole,
            aperture,
            sampler,
            right: pinhole.s_x().normalize(),
            down: pinhole.s_y().normalize(),
        })
    }

    /// The pinhole it is built on.
    #[must_use]
    pub fn pinhole(&self) -> &Pinhole {
        &self.pinhole
    }

    /// The aperture radius `r`.
    #[must_use]
    pub fn aperture(&self) -> f32 {
        self.aperture
    }

    /// The point `h = o + d` of the focal plane that every ray of film point `film` passes.
    #[must_use]
    pub fn focal_point(&self, film: Vec2) -> Vec3 {
        self.pinhole.origin() + self.pinhole.direction(film)
    }

    // ANCHOR: lens_point
    /// The ray origin `o'` on the lens for the lens sample `u ∈ [0, 1)²`.
    #[must_use]
    pub fn lens_point(&self, u: Vec2) -> Vec3 {
        // SOLUTION: the lens point: a unit-disc sample scaled to the aperture, in the lens plane
        // o' = o + ζ1·r·s_x/|s_x| + ζ2·r·s_y/|s_y|, with (ζ1, ζ2) from the lens's disc sampler.
        // The tests keep points within r and in the plane; concentric (½, ½) gives o itself.
        // DETAIL: (ζ1, ζ2) = self.sampler.sample(u), a point of the unit disc; then
        // o' = o + ζ1·r·s_x/|s_x| + ζ2·r·s_y/|s_y|, with the unit axes self.right and self.down.
        let zeta = self.sampler.sample(u);
        self.pinhole.origin() + self.aperture * (zeta.x * self.right + zeta.y * self.down)
        // END SOLUTION
    }
    // ANCHOR_END: lens_point

    // ANCHOR: ray
    /// The ray from the lens point of `sample.lens` toward the focal point of `sample.film`.
    fn lens_ray(&self, sample: &CameraSample) -> Ray {
        // SOLUTION: the thin-lens ray: from the lens point toward the film point's focal point h
        // d' = h − o', h = o + d on the focal plane, where all rays of a film point meet.
        // The tests check each ray meets the focal plane at h, finite at the disc's centre and rim.
        // DETAIL: o' = self.lens_point(sample.lens), h = self.focal_point(sample.film), and
        // the ray from o' with d' = h − o'.
        let origin = self.lens_point(sample.lens);
        Ray::new(origin, self.focal_point(sample.film) - origin)
        // END SOLUTION
    }
    // ANCHOR_END: ray
}

impl Camera for ThinLens {
    /// The lens ray; with `r = 0`, the pinhole's own ray (`(o + d) − o` would round `d`).
    fn generate_ray(&self, sample: &CameraSample) -> Ray {
        if self.aperture == 0.0 {
            return self.pinhole.generate_ray(sample);
        }
        self.lens_ray(sample)
    }

    /// The lens point, when the aperture is open.
    fn dimensions(&self) -> CameraDimensions {
        CameraDimensions {
            lens: self.aperture > 0.0,
            time: false,
        }
    }
}

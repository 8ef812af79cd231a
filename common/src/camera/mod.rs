//! The camera interface: how a point of the film (and, later, of the lens and the shutter
//! interval) becomes a ray.
//!
//! The random inputs of one camera ray travel together in [`CameraSample`] (as in pbrt-v4), with
//! neutral defaults, so each chapter gives one field its meaning without changing the render
//! loop: chapter 03 the film position, chapter 04 the lens point, chapter 05 the time. A camera
//! says which it uses ([`Camera::dimensions`]); the render loop draws only those.

use glam::Vec2;

use crate::geometry::Ray;

/// The random inputs of one camera ray.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct CameraSample {
    /// The point of the film, in pixels: `(x + 0.5, y + 0.5)` is the centre of pixel `(x, y)`,
    /// with `x` to the right and `y` down from the top-left corner.
    pub film: Vec2,
    /// The point of the lens as canonical uniforms in `[0, 1)²`; `(0.5, 0.5)` is its centre,
    /// which is all a pinhole camera has.
    pub lens: Vec2,
    /// The instant within the shutter interval as a canonical uniform in `[0, 1)`; 0 for a
    /// static scene.
    pub time: f32,
}

impl CameraSample {
    /// The sample at film point `film`, through the lens centre, at time 0.
    #[must_use]
    pub fn at_film(film: Vec2) -> Self {
        Self {
            film,
            lens: Vec2::splat(0.5),
            time: 0.0,
        }
    }
}

/// Which dimensions of a camera sample, besides the film point, a camera uses: the render loop
/// draws only these, so a camera that needs neither draws nothing for them.
#[derive(Debug, Clone, Copy, PartialEq, Eq, Default)]
pub struct CameraDimensions {
    /// Whether the lens point matters (a lens of non-zero aperture).
    pub lens: bool,
    /// Whether the time matters (a shutter that is open for a while on a scene that moves).
    pub time: bool,
}

/// A camera: turns a camera sample into a primary ray.
pub trait Camera: Sync {
    /// The ray for `sample`. Its direction need not be normalised.
    fn generate_ray(&self, sample: &CameraSample) -> Ray;

    /// The dimensions it uses besides the film point: none, unless it says otherwise.
    fn dimensions(&self) -> CameraDimensions {
        CameraDimensions::default()
    }
}

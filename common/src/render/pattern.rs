//! Where in its pixel each sample goes.

use glam::{UVec2, Vec2};

use crate::rng::StreamRng;

/// A pattern of sample positions within a pixel (the pixel centre, uniform random, jittered,
/// low-discrepancy, …).
pub trait PixelPattern: Sync {
    /// How many samples each pixel takes.
    fn samples_per_pixel(&self) -> u32;

    /// The position of sample `index` (`0..samples_per_pixel()`) of `pixel`, as an offset in
    /// `[0, 1)²` from the pixel's top-left corner. `rng` is the pixel's own stream, so the
    /// pattern is the same whichever thread renders the pixel.
    fn offset(&self, pixel: UVec2, index: u32, rng: &mut StreamRng) -> Vec2;
}

impl<P: PixelPattern + ?Sized> PixelPattern for &P {
    fn samples_per_pixel(&self) -> u32 {
        (**self).samples_per_pixel()
    }

    fn offset(&self, pixel: UVec2, index: u32, rng: &mut StreamRng) -> Vec2 {
        (**self).offset(pixel, index, rng)
    }
}

//! Where in its pixel each sample goes.

use glam::{UVec2, Vec2};

use crate::rng::StreamRng;

/// A pattern of sample positions within a pixel (the pixel centre, uniform random, jittered,
/// low-discrepancy, …).
pub trait PixelPattern: Sync {
    /// How many samples each pixel takes.
    fn samples_per_pixel(&self) -> u32;

    /// How many samples `pixel` takes: [`Self::samples_per_pixel`], unless the pattern spends
    /// more on some pixels than on others (chapter 03's refinement); then a power of four times
    /// it, so that a square count stays square.
    fn samples_in(&self, _pixel: UVec2) -> u32 {
        self.samples_per_pixel()
    }

    /// The position of sample `index` (`0..samples_in(pixel)`) of `pixel`, as an offset in
    /// `[0, 1)²` from the pixel's top-left corner. `rng` is the pixel's own stream, so the
    /// pattern is the same whichever thread renders the pixel.
    fn offset(&self, pixel: UVec2, index: u32, rng: &mut StreamRng) -> Vec2;
}

impl<P: PixelPattern + ?Sized> PixelPattern for &P {
    fn samples_per_pixel(&self) -> u32 {
        (**self).samples_per_pixel()
    }

    fn samples_in(&self, pixel: UVec2) -> u32 {
        (**self).samples_in(pixel)
    }

    fn offset(&self, pixel: UVec2, index: u32, rng: &mut StreamRng) -> Vec2 {
        (**self).offset(pixel, index, rng)
    }
}

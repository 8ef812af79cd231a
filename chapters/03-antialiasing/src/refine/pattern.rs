//! A pattern that takes more samples in some pixels.

use drt_common::render::PixelPattern;
use drt_common::rng::StreamRng;
use glam::{UVec2, Vec2};

use super::SampleMap;

/// `pattern` with each pixel's count multiplied by its factor in `map`. The pattern must extend
/// past its count (uniform, Halton, Sobol′): sample `i ≥ spp` is then the sequence's next point,
/// and Sobol′'s first `4^j·spp` points are again a (0, 2)-net, only finer.
#[derive(Debug, Clone, Copy)]
pub struct Refined<'m, P> {
    pattern: P,
    map: &'m SampleMap,
}

impl<'m, P: PixelPattern> Refined<'m, P> {
    /// `pattern` refined by `map`.
    #[must_use]
    pub fn new(pattern: P, map: &'m SampleMap) -> Self {
        Self { pattern, map }
    }
}

impl<P: PixelPattern> PixelPattern for Refined<'_, P> {
    fn samples_per_pixel(&self) -> u32 {
        self.pattern.samples_per_pixel()
    }

    fn samples_in(&self, pixel: UVec2) -> u32 {
        self.pattern.samples_per_pixel() * self.map.factor(pixel)
    }

    fn offset(&self, pixel: UVec2, index: u32, rng: &mut StreamRng) -> Vec2 {
        self.pattern.offset(pixel, index, rng)
    }
}

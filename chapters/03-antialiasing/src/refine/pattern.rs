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

#[cfg(test)]
mod tests {
    use super::*;
    use crate::pattern::Sobol;
    use drt_common::output::LinearImage;
    use glam::Vec3;

    #[test]
    fn a_refined_pattern_keeps_its_base_count_and_multiplies_each_pixels() {
        // Pilots that differ in pixel (1, 0) alone, of 20: it takes 16 times the samples.
        let a = LinearImage::new(20, 1);
        let mut b = LinearImage::new(20, 1);
        b.set(1, 0, Vec3::ONE);
        let map = SampleMap::from_pilots(&a, &b, 0, 16);
        let refined = Refined::new(Sobol::new(4, 1), &map);
        // The base count is what a stratified sampler checks for a square and the limits count.
        assert_eq!(refined.samples_per_pixel(), 4, "base samples per pixel");
        let counts = [0, 1, 2].map(|x| refined.samples_in(UVec2::new(x, 0)));
        assert_eq!(
            counts,
            [4, 64, 4],
            "samples in pixels (0, 0), (1, 0), (2, 0)"
        );
    }
}

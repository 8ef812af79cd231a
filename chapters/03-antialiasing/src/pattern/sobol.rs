//! The first two dimensions of Sobol′ (Sobol′ 1967) as the pixel's pattern: a (0, 2)-sequence,
//! Owen-scrambled per pixel (Owen 1995; pbrt-v4's `SobolSampler` with `FastOwen` is the cousin).
//!
//! Every `2^m` consecutive samples put exactly one in each elementary interval of area `2^−m`:
//! strata of every aspect ratio at once (`1 × 2^m`, `2 × 2^(m−1)`, …, `2^m × 1`), not only the
//! squares of the stratified grid. Owen scrambling keeps that property and makes each pixel's set
//! random, so the estimate is unbiased and pixels do not repeat one another's error.
//!
//! The scrambles must be the same for every sample of a pixel, so, as the Halton rotation, they
//! come from a key of their own, `stream_key(seed, [x, y, 2])`, which any thread rebuilds.

use drt_common::render::PixelPattern;
use drt_common::rng::{StreamRng, stream_key, unit_f32_from_u32};
use drt_common::sampler::{owen_scramble, sobol_0, sobol_1};
use glam::{UVec2, Vec2};

// ANCHOR: sobol
/// Sample `index` of the (0, 2)-sequence with the per-axis scrambles `scrambles`, in `[0, 1)²`.
#[must_use]
#[inline]
pub fn sample_sobol_scrambled(index: u32, scrambles: [u32; 2]) -> Vec2 {
    Vec2::new(
        unit_f32_from_u32(owen_scramble(sobol_0(index), scrambles[0])),
        unit_f32_from_u32(owen_scramble(sobol_1(index), scrambles[1])),
    )
}
// ANCHOR_END: sobol

/// The Sobol′ pattern: `spp` samples per pixel, each pixel scrambled by its own key.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub struct Sobol {
    spp: u32,
    seed: u64,
}

impl Sobol {
    /// The Sobol′ pattern with `spp` samples per pixel, its scrambles keyed by `seed`.
    #[must_use]
    pub fn new(spp: u32, seed: u64) -> Self {
        Self { spp, seed }
    }

    /// The scrambles of `pixel`'s two axes: the halves of its key.
    #[must_use]
    pub fn scrambles(&self, pixel: UVec2) -> [u32; 2] {
        let key = stream_key(self.seed, &[u64::from(pixel.x), u64::from(pixel.y), 2]);
        [key as u32, (key >> 32) as u32]
    }
}

impl PixelPattern for Sobol {
    fn samples_per_pixel(&self) -> u32 {
        self.spp
    }

    fn offset(&self, pixel: UVec2, index: u32, _rng: &mut StreamRng) -> Vec2 {
        sample_sobol_scrambled(index, self.scrambles(pixel))
    }
}

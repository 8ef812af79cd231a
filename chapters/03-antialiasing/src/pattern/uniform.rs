//! Independent uniform offsets `(x + ξ1, y + ξ2)`: Cook's stochastic sampling (Cook 1986), which
//! trades aliasing for noise.

use drt_common::render::PixelPattern;
use drt_common::rng::{StreamRng, UnitInterval};
use glam::{UVec2, Vec2};

// ANCHOR: uniform
/// The offset of a uniform sample: `(ξ1, ξ2)` itself, in `[0, 1)²` because `u` is.
#[must_use]
#[inline]
pub fn sample_uniform(u: Vec2) -> Vec2 {
    // SOLUTION: Cook's stochastic sampling: the lecture's (x + ξ1, y + ξ2), with ξ used as it comes
    // The tests want the offset to equal (ξ1, ξ2) and to stay in [0, 1)², even at ξ next to 1.
    // DETAIL: the lecture's (x + ξ1, y + ξ2): the offset is the pair of uniforms unchanged.
    u
    // END SOLUTION
}
// ANCHOR_END: uniform

/// `spp` independent uniform offsets per pixel, drawn from the pixel's stream.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub struct Uniform {
    spp: u32,
}

impl Uniform {
    /// The uniform pattern with `spp` samples per pixel.
    #[must_use]
    pub fn new(spp: u32) -> Self {
        Self { spp }
    }
}

impl PixelPattern for Uniform {
    fn samples_per_pixel(&self) -> u32 {
        self.spp
    }

    fn offset(&self, _pixel: UVec2, _index: u32, rng: &mut StreamRng) -> Vec2 {
        sample_uniform(rng.unit_pair())
    }
}

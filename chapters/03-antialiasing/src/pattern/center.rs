//! Every sample at the pixel centre: the lecture's `(x + 0.5, y + 0.5)`, one ray per pixel however
//! many are taken, and so the aliased image.

use drt_common::render::PixelPattern;
use drt_common::rng::StreamRng;
use glam::{UVec2, Vec2};

/// The pixel centre, `spp` times.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub struct Center {
    spp: u32,
}

impl Center {
    /// The centre pattern with `spp` (identical) samples per pixel.
    #[must_use]
    pub fn new(spp: u32) -> Self {
        Self { spp }
    }
}

impl PixelPattern for Center {
    fn samples_per_pixel(&self) -> u32 {
        self.spp
    }

    fn offset(&self, _pixel: UVec2, _index: u32, _rng: &mut StreamRng) -> Vec2 {
        // SOLUTION: the unperturbed sample: the pixel's centre, whatever the index or the stream
        // The lecture's (x + 0.5, y + 0.5) as an offset in the pixel; the tests check every index.
        // DETAIL: the lecture's unperturbed sample: the middle of the pixel, in both axes.
        Vec2::splat(0.5)
        // END SOLUTION
    }
}

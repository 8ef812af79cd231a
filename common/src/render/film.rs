//! Where samples go and how they become pixels.

use glam::{UVec2, Vec2, Vec3};

use crate::output::LinearImage;

/// A rectangle of pixels `[min, max)`: a tile of the image, or the whole image.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub struct PixelRect {
    /// The first pixel (column, row), inclusive.
    pub min: UVec2,
    /// One past the last pixel (column, row).
    pub max: UVec2,
}

impl PixelRect {
    /// The rectangle's width and height in pixels.
    #[must_use]
    pub fn size(&self) -> UVec2 {
        self.max.saturating_sub(self.min)
    }

    /// The number of pixels in it.
    #[must_use]
    pub fn area(&self) -> u64 {
        let s = self.size();
        u64::from(s.x) * u64::from(s.y)
    }

    /// Whether `pixel` lies in it.
    #[must_use]
    pub fn contains(&self, pixel: UVec2) -> bool {
        pixel.cmpge(self.min).all() && pixel.cmplt(self.max).all()
    }
}

/// The film: accumulates the samples of the render loop and turns them into an image (pbrt's
/// `Film`). The render loop gives every tile its own accumulator, fills them in parallel, and
/// merges them in a fixed order, so the image does not depend on the number of threads.
pub trait Film: Sync {
    /// The accumulator of one tile: holds whatever the tile's samples contribute, including to
    /// pixels outside the tile that a filter reaches.
    type Tile: Send;

    /// The image's size in pixels.
    fn resolution(&self) -> UVec2;

    /// A fresh accumulator for the samples taken in the pixels of `rect`.
    fn tile(&self, rect: PixelRect) -> Self::Tile;

    /// Adds the radiance `radiance` of a sample of `pixel` at film position `film` (in pixels,
    /// see [`crate::camera::CameraSample::film`]) to `tile`. `pixel` is the pixel the sample was
    /// drawn for: its film position can round onto the next pixel's edge, its pixel cannot.
    fn add_sample(&self, tile: &mut Self::Tile, pixel: UVec2, film: Vec2, radiance: Vec3);

    /// Adds a finished tile to the film. Called once per tile, in the same order every run.
    fn merge(&mut self, tile: Self::Tile);

    /// The image the merged samples make.
    fn image(&self) -> LinearImage;
}

//! What a render is asked to do besides its scene: the seed, the threads, the tiles, the region.

use glam::UVec2;

use super::PixelRect;

/// The tile edge the render loop uses unless told otherwise: pbrt-v3's 16 pixels, small enough
/// that two threads stay busy on small images and a tile's accumulator stays in cache.
pub const DEFAULT_TILE_SIZE: u32 = 16;

/// What the command line may change of a scene file's film and render.
#[derive(Debug, Clone, Copy, PartialEq, Eq, Default)]
pub struct RenderOverrides {
    /// Samples per pixel instead of the film's.
    pub spp: Option<u32>,
    /// The seed instead of the film's.
    pub seed: Option<u64>,
    /// The image size instead of the film's.
    pub resolution: Option<UVec2>,
    /// The number of render threads (the image does not depend on it); all cores when `None`.
    pub threads: Option<usize>,
}

/// How to run a render: which random numbers, on how many threads, in which tiles, over which
/// pixels. The image depends on `seed`, `crop` and (for films that spread samples across tiles)
/// `tile_size`, never on `threads`.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub struct RenderSettings {
    /// The seed of every pixel's stream `stream_rng(seed, &[x, y])`.
    pub seed: u64,
    /// The number of threads; `None` uses rayon's global pool (one thread per core).
    pub threads: Option<usize>,
    /// The tile edge in pixels; at least 1.
    pub tile_size: u32,
    /// Only the pixels of this rectangle are rendered (pbrt's crop window); `None` renders the
    /// whole image. Each pixel's value is the one it has in the whole image.
    pub crop: Option<PixelRect>,
}

impl RenderSettings {
    /// The whole image at `seed`, on every core, in tiles of [`DEFAULT_TILE_SIZE`].
    #[must_use]
    pub fn new(seed: u64) -> Self {
        Self {
            seed,
            threads: None,
            tile_size: DEFAULT_TILE_SIZE,
            crop: None,
        }
    }

    /// The same settings on a pool of `threads` threads of its own.
    #[must_use]
    pub fn with_threads(self, threads: usize) -> Self {
        Self {
            threads: Some(threads),
            ..self
        }
    }

    /// The same settings in tiles of `tile_size` × `tile_size` pixels.
    #[must_use]
    pub fn with_tile_size(self, tile_size: u32) -> Self {
        Self { tile_size, ..self }
    }

    /// The same settings over the pixels of `crop` only.
    #[must_use]
    pub fn with_crop(self, crop: PixelRect) -> Self {
        Self {
            crop: Some(crop),
            ..self
        }
    }

    /// The pixels to render in an image of `resolution` with `samples_per_pixel` samples each.
    ///
    /// # Errors
    /// When the image or the crop window is empty, the crop window leaves the image, there are
    /// no samples per pixel, the tiles are empty or no thread is asked for.
    pub(super) fn region(
        &self,
        resolution: UVec2,
        samples_per_pixel: u32,
    ) -> Result<PixelRect, RenderError> {
        if resolution.cmpeq(UVec2::ZERO).any() {
            return Err(RenderError::EmptyImage { resolution });
        }
        if samples_per_pixel == 0 {
            return Err(RenderError::NoSamples);
        }
        if self.tile_size == 0 {
            return Err(RenderError::EmptyTiles);
        }
        if self.threads == Some(0) {
            return Err(RenderError::NoThreads);
        }
        let image = PixelRect {
            min: UVec2::ZERO,
            max: resolution,
        };
        match self.crop {
            None => Ok(image),
            Some(crop) if crop.area() == 0 => Err(RenderError::EmptyCrop { crop }),
            Some(crop) if crop.max.cmpgt(resolution).any() => {
                Err(RenderError::CropOutsideImage { crop, resolution })
            }
            Some(crop) => Ok(crop),
        }
    }
}

/// Why a render could not start.
#[derive(Debug, thiserror::Error)]
pub enum RenderError {
    /// The film has no pixels.
    #[error("the image is {}×{} pixels: it needs at least one of each", resolution.x, resolution.y)]
    EmptyImage {
        /// The film's resolution.
        resolution: UVec2,
    },
    /// The pixel pattern takes no samples.
    #[error("the pixel pattern takes 0 samples per pixel: it needs at least 1")]
    NoSamples,
    /// The tile size is 0.
    #[error("the tile size is 0: a tile needs at least one pixel")]
    EmptyTiles,
    /// The thread count is 0.
    #[error("the render was asked for 0 threads: it needs at least 1")]
    NoThreads,
    /// The crop window has no pixels.
    #[error(
        "the crop window ({}, {})..({}, {}) has no pixels",
        crop.min.x, crop.min.y, crop.max.x, crop.max.y
    )]
    EmptyCrop {
        /// The crop window.
        crop: PixelRect,
    },
    /// The crop window reaches past the image.
    #[error(
        "the crop window ({}, {})..({}, {}) leaves the {}×{} image",
        crop.min.x, crop.min.y, crop.max.x, crop.max.y, resolution.x, resolution.y
    )]
    CropOutsideImage {
        /// The crop window.
        crop: PixelRect,
        /// The film's resolution.
        resolution: UVec2,
    },
    /// The render's own thread pool could not be started.
    #[error("cannot start {threads} render threads: {source}")]
    ThreadPool {
        /// The thread count asked for.
        threads: usize,
        /// Rayon's reason.
        source: rayon::ThreadPoolBuildError,
    },
}

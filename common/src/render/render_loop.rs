//! The render loop: every pixel's samples, from pattern to camera to integrator to film, with
//! tiles rendered in parallel.
//!
//! Distribution ray tracing (Cook, Porter & Carpenter 1984, "Distributed Ray Tracing") estimates
//! each pixel as an average of many rays; the loop's shape follows pbrt-v4's
//! `ImageTileIntegrator` (Pharr, Jakob & Humphreys, *Physically Based Rendering*, 4th ed.,
//! §1.3): the image is cut into tiles, each tile is one task, and a film gathers the samples.
//!
//! # Why the image does not depend on the thread count
//! Floating-point addition is not associative, so an image is reproducible only if every sum in
//! it is formed from the same terms in the same order, whatever thread computes it:
//! 1. **Random numbers belong to pixels, not threads.** Pixel `(x, y)` draws all of its random
//!    numbers from its own stream `stream_rng(seed, &[x, y])`, in a fixed order: for sample
//!    0, 1, …, first the pattern's offset, then the lens point and the time if the camera uses
//!    them, then whatever the integrator draws. The sampler's shuffles and scrambles are keyed by
//!    the seed and the pixel too. Which thread renders the pixel, or which pixel it rendered
//!    before, cannot change a single number.
//! 2. **A tile is rendered by one thread, in row-major pixel order,** into an accumulator of its
//!    own ([`Film::tile`]), so the sums inside a tile are formed in a fixed order.
//! 3. **Tiles are merged in row-major tile order.** Rayon's indexed `collect` puts the finished
//!    tiles back in the order of the tile list, whichever finished first, and [`Film::merge`]
//!    is then called on one thread, tile by tile. A film whose filter spreads samples into a
//!    neighbouring tile's pixels therefore adds those contributions in the same order every run.
//!
//! So the image is a function of the seed, the crop window and the tile size alone. The tile
//! size matters only for films that spread samples across tiles (regrouping the terms of a sum
//! changes its rounding); a film that adds each sample to its own pixel is independent of it too.
//!
//! # The camera sample's lens point and time
//! Each sample's dimensions come from the [`Sampler`]: the pixel offset from its pattern, then
//! [`CameraSample::lens`] (2-D) and [`CameraSample::time`] (1-D) only if the camera's
//! [`Camera::dimensions`] says it uses them, else the lens centre `(0.5, 0.5)` and time 0 without
//! drawing anything. The integrator then takes the sample's further dimensions. So a pinhole
//! camera over a static scene draws exactly what the pattern and the integrator draw, and its
//! image does not change when the camera learns of lenses and shutters.

use glam::UVec2;
use rayon::prelude::*;

use super::clock::Stopwatch;
use super::settings::{RenderError, RenderSettings};
use super::tiles::tiles;
use super::{Film, Integrator, PixelPattern, PixelRect};
use crate::camera::{Camera, CameraDimensions, CameraSample};
use crate::cli::Progress;
use crate::rng::stream_rng;
use crate::sampler::Sampler;

/// What a render did.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct RenderStats {
    /// The camera rays traced: the samples of every pixel rendered, dropped samples included.
    pub samples: u64,
    /// The samples whose radiance was NaN or infinite: dropped, never added to the film. Any
    /// non-zero count is a bug in the integrator or the scene, which this number makes visible.
    pub non_finite: u64,
    /// Wall-clock seconds from the start of the render to its last merged tile; 0 in a web
    /// page, which has no clock for it (the page times the render itself).
    pub seconds: f64,
}

/// The parts of the scene every tile reads.
struct Scene<'a, C, P, I> {
    camera: &'a C,
    dimensions: CameraDimensions,
    sampler: &'a Sampler<P>,
    integrator: &'a I,
    seed: u64,
}

/// Renders the image of `film` (or the crop window of `settings`) through `camera`: each pixel
/// takes `sampler`'s samples, each sample's ray gets its radiance from `integrator`, and
/// `film` gathers it. Tiles render in parallel (on a pool of their own when `settings.threads`
/// is given); the image is the same for any thread count (see the module documentation).
///
/// Adds the number of tiles to `progress`'s length and steps it once per finished tile, so
/// several renders can share one bar. Samples with non-finite radiance are dropped and counted
/// in the returned [`RenderStats`]. Allocates per tile (its accumulator), never per sample.
///
/// # Errors
/// When the image or crop window is empty or leaves the image, the pattern takes no samples, the
/// tile size or thread count is 0, or the thread pool cannot start. Nothing is rendered then.
pub fn render<P: PixelPattern>(
    camera: &impl Camera,
    sampler: &Sampler<P>,
    film: &mut impl Film,
    integrator: &impl Integrator,
    settings: &RenderSettings,
    progress: &Progress,
) -> Result<RenderStats, RenderError> {
    let stopwatch = Stopwatch::start();
    let spp = sampler.samples_per_pixel();
    let region = settings.region(film.resolution(), spp)?;
    let tiles = tiles(region, settings.tile_size);
    progress.extend(tiles.len() as u64);
    let scene = Scene {
        camera,
        dimensions: camera.dimensions(),
        sampler,
        integrator,
        seed: settings.seed,
    };
    // The tiles only read the film; it is written by the merge below, on this thread alone.
    let film_to_read: &_ = film;
    let render_all = || {
        tiles
            .par_iter()
            .map(|&rect| {
                let rendered = render_tile(&scene, film_to_read, rect);
                progress.step();
                rendered
            })
            .collect::<Vec<_>>()
    };
    let rendered = match settings.threads {
        None => render_all(),
        Some(threads) => rayon::ThreadPoolBuilder::new()
            .num_threads(threads)
            .build()
            .map_err(|source| RenderError::ThreadPool { threads, source })?
            .install(render_all),
    };
    let (mut samples, mut non_finite) = (0, 0);
    for (tile, counts) in rendered {
        film.merge(tile);
        samples += counts.samples;
        non_finite += counts.non_finite;
    }
    Ok(RenderStats {
        samples,
        non_finite,
        seconds: stopwatch.seconds(),
    })
}

/// What a tile counted: the samples it took, and those of them dropped for non-finite radiance.
#[derive(Debug, Clone, Copy, Default)]
struct TileCounts {
    samples: u64,
    non_finite: u64,
}

/// The samples of the pixels of `rect`, row by row, in a fresh accumulator of `film`; with
/// what the tile counted.
fn render_tile<C: Camera, P: PixelPattern, I: Integrator, F: Film>(
    scene: &Scene<'_, C, P, I>,
    film: &F,
    rect: PixelRect,
) -> (F::Tile, TileCounts) {
    let mut tile = film.tile(rect);
    let mut counts = TileCounts::default();
    for y in rect.min.y..rect.max.y {
        for x in rect.min.x..rect.max.x {
            let pixel = UVec2::new(x, y);
            let mut rng = stream_rng(scene.seed, &[u64::from(x), u64::from(y)]);
            let pixel_sampler = scene.sampler.for_pixel(pixel, scene.seed);
            let spp = pixel_sampler.samples();
            counts.samples += u64::from(spp);
            for index in 0..spp {
                let (offset, mut samples) = pixel_sampler.start(index, &mut rng);
                let mut sample = CameraSample::at_film(pixel.as_vec2() + offset);
                if scene.dimensions.lens {
                    sample.lens = samples.next_2d();
                }
                if scene.dimensions.time {
                    sample.time = samples.next_1d();
                }
                let ray = scene.camera.generate_ray(&sample);
                let radiance = scene.integrator.radiance(&ray, &mut samples);
                if radiance.is_finite() {
                    film.add_sample(&mut tile, pixel, sample.film, radiance);
                } else {
                    counts.non_finite += 1;
                }
            }
        }
    }
    (tile, counts)
}
